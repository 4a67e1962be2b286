//! The grid: each point's values and the scenario they give.

use crate::decl::fmt_num;
use crate::sim::Scenario;

use super::*;

impl Sweep {
    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Whether the grid is empty (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis values of point `i` (row-major, first axis outer).
    pub fn point(&self, i: usize) -> Vec<f64> {
        let mut rest = i;
        let mut out = vec![0.0; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev() {
            out[k] = a.values[rest % a.values.len()];
            rest /= a.values.len();
        }
        out
    }

    /// The scenario flown at point `i`, validated.
    pub fn scenario(&self, i: usize) -> Result<Scenario, SweepError> {
        let values = self.point(i);
        let mut s = self.base.clone();
        // Seeds first (they replace the target), the standoff ratio last of
        // the axes (it reads the vehicle's speed and turn rate), then links.
        let mut order: Vec<usize> = (0..self.axes.len()).collect();
        order.sort_by_key(|&k| match &self.axes[k].param {
            Swept::Seed => 0,
            Swept::Param(p) if p.is_derived() => 2,
            Swept::Param(_) => 1,
        });
        for k in order {
            let (param, v) = (&self.axes[k].param, values[k]);
            let point_error = |message: String| SweepError::Invalid {
                file: self.source.clone(),
                field: format!("axes[{k}].param"),
                message,
            };
            if let Swept::Param(p) = param {
                p.set(&mut s, v).map_err(point_error)?;
            } else {
                let seed = v as u64;
                if let Some(rt) = &self.random_target {
                    s.target = rt.path(seed, s.target.start);
                }
                if let Some(e) = &mut s.estimate {
                    // 63 bits: a scenario file's seed is a TOML integer ≥ 0,
                    // so the point's scenario can be written and read back.
                    e.seed = e
                        .seed
                        .wrapping_add(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15))
                        & MAX_SEED;
                }
            }
            s.validate(&self.source)
                .map_err(|source| SweepError::Point {
                    file: self.source.clone(),
                    axis: k.to_string(),
                    param: param.to_string(),
                    value: fmt_num(v),
                    source: Box::new(source),
                })?;
        }
        for (k, l) in self.links.iter().enumerate() {
            let link_error = |message: String| SweepError::Invalid {
                file: self.source.clone(),
                field: format!("links[{k}]"),
                message,
            };
            let v = l.offset + l.scale * l.from.get(&s).map_err(link_error)?;
            l.param.set(&mut s, v).map_err(link_error)?;
            s.validate(&self.source)
                .map_err(|source| SweepError::Point {
                    file: self.source.clone(),
                    axis: format!("links[{k}]"),
                    param: l.param.to_string(),
                    value: fmt_num(v),
                    source: Box::new(source),
                })?;
        }
        Ok(s)
    }
}
