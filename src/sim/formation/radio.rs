//! The radio: losses, delays, stale news, and the correction each vehicle flies.

use std::collections::VecDeque;

use crate::field::wrap_angle;

use super::*;

/// Whether message `index` from `sender` to `receiver` is lost: a
/// counter-based draw keyed by (seed, sender, receiver, index), so every
/// law (and every run) sees the same losses.
pub fn lost(seed: u64, sender: usize, receiver: usize, index: u64, loss: f64) -> bool {
    fn mix(mut z: u64) -> u64 {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    let mut h = mix(seed);
    h = mix(h ^ sender as u64);
    h = mix(h ^ receiver as u64);
    h = mix(h ^ index);
    let u = (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    u < loss
}

/// One message: a phase and when it was measured and sent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct News {
    /// The sender's phase λ_j at the send time.
    pub phase: f64,
    /// The send time.
    pub sent_s: f64,
}

/// How old a link's latest news is, as the app and the recordings colour it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, strum::VariantArray, strum::IntoStaticStr)]
#[strum(serialize_all = "kebab-case")]
pub enum NewsAge {
    /// No older than one broadcast period after the delay (and one step, as
    /// the radio is heard at the start of a step): nothing was lost since.
    Fresh,
    /// Older (a message or more was lost), but within the timeout: still used.
    Stale,
    /// None yet, or older than the timeout: not used.
    Dropped,
}

impl NewsAge {
    /// The class of news `age` seconds old (`None`: none arrived yet) on a
    /// `radio` heard every `dt_s`.
    pub fn of(age: Option<f64>, radio: &RadioSpec, dt_s: f64) -> Self {
        match age {
            Some(a) if a <= radio.delay_s + radio.period_s + dt_s + 1e-9 * dt_s => Self::Fresh,
            Some(a) if a <= radio.timeout_s => Self::Stale,
            _ => Self::Dropped,
        }
    }
}

/// One link's radio state: messages on their way, the latest arrived.
#[derive(Clone, Debug)]
struct Channel {
    in_flight: VecDeque<News>,
    latest: Option<News>,
}

/// What one vehicle flies this step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Correction {
    /// `Σ_j e_ij` over the neighbours with fresh news (radians).
    pub correction: f64,
    /// The radius flown (radius method; the path's r otherwise).
    pub radius: f64,
    /// The airspeed flown (speed method; v otherwise).
    pub speed: f64,
}

/// One law's formation in flight: the radio and each vehicle's command.
#[derive(Clone, Debug)]
pub struct Coordinator {
    channels: Vec<Channel>,
    next_broadcast: u64,
    commands: Vec<Correction>,
}

impl Coordinator {
    /// A formation of `plan.vehicles`, nothing sent yet.
    pub fn new(plan: &Plan) -> Self {
        Self {
            channels: plan
                .links
                .iter()
                .map(|_| Channel {
                    // Room for the messages of one delay, but never more
                    // than a few pages up front: a delay of 1e9 s asked for
                    // 80 GB here (the queue grows if it must).
                    in_flight: VecDeque::with_capacity(
                        ((plan.radio.delay_s / plan.radio.period_s).ceil() as usize)
                            .saturating_add(2)
                            .min(256),
                    ),
                    latest: None,
                })
                .collect(),
            next_broadcast: 0,
            commands: vec![
                Correction {
                    correction: 0.0,
                    radius: plan.radius,
                    speed: plan.speed,
                };
                plan.vehicles
            ],
        }
    }

    /// At time `t` with the vehicles' phases `phases` (as each vehicle
    /// sees itself): broadcast if one is due, deliver what has arrived,
    /// and compute each vehicle's command.
    pub fn update(&mut self, plan: &Plan, t: f64, phases: &[f64]) {
        let radio = &plan.radio;
        // A broadcast is due once t reaches its time (a hair of slack so
        // that 0.1 + 0.1 counts as 0.2).
        let slack = 1e-9 * radio.period_s;
        if self.next_broadcast as f64 * radio.period_s <= t + slack {
            let index = ((t + slack) / radio.period_s).floor() as u64;
            for (link, ch) in plan.links.iter().zip(&mut self.channels) {
                if !lost(radio.seed, link.sender, link.receiver, index, radio.loss) {
                    ch.in_flight.push_back(News {
                        phase: phases[link.sender],
                        sent_s: t,
                    });
                }
            }
            self.next_broadcast = index + 1;
        }
        let due = t + 1e-9 * radio.period_s.max(radio.delay_s);
        for ch in &mut self.channels {
            while let Some(n) = ch.in_flight.front().copied() {
                if n.sent_s + radio.delay_s > due {
                    break;
                }
                ch.latest = Some(n);
                ch.in_flight.pop_front();
            }
        }
        for c in &mut self.commands {
            c.correction = 0.0;
        }
        for (link, ch) in plan.links.iter().zip(&self.channels) {
            let Some(news) = ch.latest else { continue };
            let age = t - news.sent_s;
            if age > radio.timeout_s {
                continue;
            }
            let guess = if plan.extrapolate {
                news.phase + age * plan.nominal_rate
            } else {
                news.phase
            };
            self.commands[link.receiver].correction +=
                wrap_angle(phases[link.receiver] - guess - link.lead);
        }
        for c in &mut self.commands {
            match plan.method {
                Method::Radius => {
                    c.radius = (plan.radius + plan.gain * c.correction)
                        .clamp(plan.radius_limits.x, plan.radius_limits.y);
                }
                Method::Speed => {
                    c.speed = (plan.speed * (1.0 - plan.speed_gain * c.correction))
                        .clamp(plan.speed_limits.x, plan.speed_limits.y);
                }
            }
        }
    }

    /// Each vehicle's command after the last [`Coordinator::update`].
    pub fn commands(&self) -> &[Correction] {
        &self.commands
    }

    /// The age of the latest news on each link at `t` (`None`: none yet),
    /// in [`Plan::links`] order.
    pub fn news_ages(&self, t: f64) -> impl Iterator<Item = Option<f64>> + '_ {
        self.channels
            .iter()
            .map(move |c| c.latest.map(|n| t - n.sent_s))
    }
}
