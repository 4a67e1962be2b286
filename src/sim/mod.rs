//! The simulation (maths §5–7): pure and fixed-step; it reads no clock.
//!
//! A [`Scenario`] says what is flown; a [`World`] flies one Dubins vehicle per
//! law side by side and accumulates each one's [`LawMetrics`];
//! [`feasibility_warnings`] says when the scenario cannot be flown.

pub mod basin;
pub mod batch;
pub mod estimate;
pub mod feasibility;
pub mod formation;
pub mod ghosts;
pub mod metrics;
pub mod params;
pub mod path;
pub mod sanity;
pub mod scenario;
pub mod target;
pub mod vehicle;
pub mod world;

pub use estimate::{EstimateConfig, SplitMix64};
pub use feasibility::{Warning, WarningKind, feasibility_warnings, feasibility_warnings_on};
pub use metrics::{LawMetrics, ObstacleClearance};
pub use scenario::{Scenario, ScenarioError, VehicleConfig, Wind};
pub use target::{AfterLastLeg, Leg, TargetPath, TargetTrack};
pub use vehicle::{HeadingMode, Vehicle};
pub use world::{Flight, FlightId, PARALLEL_CHUNK, RunEnd, Sample, World};
