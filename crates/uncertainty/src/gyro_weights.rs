//! A gyro model's weights along a run (docs/model.md#gyro-survey-modes): the stationary
//! terms held from each initialisation, the continuous terms accumulated from station to
//! station, and how each term's errors combine at each station. The weights of a block
//! are evaluated as for any model and then set here, one block after another down the run.

use crate::UncertaintyError;
use crate::expr::{Expr, Fun1};
use crate::field::Field;
use crate::gyro::{GyroAxes, GyroMode, GyroRole, Plan, plan};
use crate::model::{ErrorModel, Propagation, Var};
use crate::survey::Survey;
use crate::weights::{BlockWeights, Bound, weights_at_station};

/// The cosine below which an angle counts as 90° or past it (`cos(π/2)` is 6e-17 in
/// floating point, not 0): 1e-9 is 90° less 2e-7 degrees.
const POLE_COS: f64 = 1e-9;

/// The gyro side of a walk over one run.
#[derive(Debug)]
pub(crate) struct GyroWeights {
    plan: Plan,
    /// `held[i][t]`: term t's six weights at initialisation i.
    held: Vec<Vec<[f64; 6]>>,
    roles: Vec<Option<GyroRole>>,
    /// The terms whose library propagation is random.
    random: Vec<bool>,
    /// The axes of each continuous range.
    axes: Vec<GyroAxes>,
    init_inc: Option<f64>,
    /// Per term and pole: the pole's angle is that of a tool that turns above 90°.
    turning_poles: Vec<Vec<bool>>,
}

/// The continuous terms' running values: each term's own value at the last station, and
/// what it would be had the run initialised at the last station at or below the
/// initialisation inclination (where an initialisation steps back to).
#[derive(Debug, Clone)]
pub(crate) struct Accumulators {
    h: Vec<f64>,
    since_low: Vec<f64>,
}

fn combine(walk: bool, h: f64, x: f64) -> f64 {
    if walk { (h * h + x).sqrt() } else { h + x }
}

impl GyroWeights {
    /// The run over `rows` of `survey` under `model`, `None` for a model without survey
    /// modes.
    pub(crate) fn new(
        model: &ErrorModel,
        field: &Field,
        survey: &Survey<'_>,
        rows: std::ops::Range<usize>,
    ) -> Result<Option<Self>, UncertaintyError> {
        let Some(modes) = &model.gyro else {
            return Ok(None);
        };
        let plan = plan(&model.id, modes, survey, rows)?;
        // The stationary terms at each initialisation: its station's values at the
        // initialisation inclination (C17, C22: the station's stored azimuth, even at
        // vertical), with the initialisation's noise reduction factor.
        let held = plan
            .inits
            .iter()
            .map(|init| {
                weights_at_station(
                    model,
                    field,
                    survey,
                    (init.station, init.inc),
                    modes.init_factor,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Some(GyroWeights {
            plan,
            held,
            roles: model.terms.iter().map(|t| t.gyro).collect(),
            random: model
                .terms
                .iter()
                .map(|t| t.propagation == Propagation::Random)
                .collect(),
            axes: modes.continuous.iter().map(|r| r.axes).collect(),
            init_inc: modes.init_inc,
            turning_poles: model
                .terms
                .iter()
                .map(|t| t.poles.iter().map(turns).collect())
                .collect(),
        }))
    }

    /// Whether the model has continuous ranges (whose terms depend on the stations above
    /// a point, not only on the point).
    pub(crate) fn has_continuous(model: &ErrorModel) -> bool {
        model
            .gyro
            .as_ref()
            .is_some_and(|g| !g.continuous.is_empty())
    }

    /// Accumulators at the start of the run.
    pub(crate) fn start(&self) -> Accumulators {
        Accumulators {
            h: vec![0.0; self.roles.len()],
            since_low: vec![0.0; self.roles.len()],
        }
    }

    /// Sets the gyro terms' weights of rows `start..end` (in `w`, as evaluated), in order
    /// down the run.
    pub(crate) fn apply(
        &self,
        bound: &[Bound],
        w: &mut BlockWeights,
        survey: &Survey<'_>,
        start: usize,
        end: usize,
        acc: &mut Accumulators,
    ) {
        // Where a term's pole is reached (an angle it divides the cosine of, or takes the
        // tangent of, at or past 90°) it has no value: its weights there are NaN, which
        // the walk refuses naming the term and the station.
        let mut arg = Vec::new();
        for (t, b) in bound.iter().enumerate() {
            for (pole, &turns) in b.poles.iter().zip(&self.turning_poles[t]) {
                arg.clear();
                arg.resize(end - start, 0.0);
                pole.eval(&w.cols, &mut arg, &mut w.pool);
                for (j, a) in arg.iter().enumerate() {
                    // A tool that turns 180° above horizontal (IncCant's k) never reaches
                    // its pole: only the pole itself counts there.
                    let c = if turns { a.cos().abs() } else { a.cos() };
                    if c < POLE_COS {
                        for f in 0..6 {
                            w.w[t][f][j] = f64::NAN;
                        }
                    }
                }
            }
        }
        for k in start.max(self.plan.start)..end {
            let j = k - start;
            let at = self.plan.at(k);
            let first = k == self.plan.start;
            let low = self.init_inc.is_some_and(|l| survey.inc[k] <= l);
            for (t, role) in self.roles.iter().enumerate() {
                let Some(role) = role else { continue };
                let set = |w: &mut BlockWeights, v: [f64; 6]| {
                    for (f, x) in v.into_iter().enumerate() {
                        w.w[t][f][j] = x;
                    }
                };
                match (*role, at.mode) {
                    (GyroRole::Stationary { .. }, GyroMode::Stationary) => {}
                    (GyroRole::Stationary { init }, GyroMode::Continuous(_)) => {
                        let held = match (init, at.init) {
                            (true, Some(i)) => self.held[i][t],
                            _ => [0.0; 6],
                        };
                        set(w, held);
                    }
                    (GyroRole::Continuous { axes, walk }, mode) => {
                        let x = if first { 0.0 } else { w.w[t][2][j] };
                        acc.since_low[t] = if first || low {
                            0.0
                        } else {
                            combine(walk, acc.since_low[t], x)
                        };
                        let h = match mode {
                            GyroMode::Stationary => 0.0,
                            GyroMode::Continuous(c) => {
                                let mine = self.axes[c] == axes;
                                match (at.fresh, mine) {
                                    (true, true) => acc.since_low[t],
                                    (true, false) => 0.0,
                                    (false, true) => combine(walk, acc.h[t], x),
                                    (false, false) => acc.h[t],
                                }
                            }
                        };
                        acc.h[t] = h;
                        set(w, [0.0, 0.0, h, 0.0, 0.0, 0.0]);
                    }
                }
            }
        }
    }

    /// Whether term `t`'s error at station `k` is independent of every other station's: a
    /// random stationary term held from an initialisation is systematic from there on.
    pub(crate) fn random(&self, t: usize, k: usize) -> bool {
        match self.roles[t] {
            Some(GyroRole::Stationary { init: true }) => {
                self.random[t] && self.plan.at(k).mode == GyroMode::Stationary
            }
            _ => self.random[t],
        }
    }

    /// Whether term `t` begins a new source at station `k`, independent of what it summed
    /// above: a held random term at each initialisation and where the run goes back to
    /// stationary mode, a random walk at each initialisation (C19).
    pub(crate) fn restarts(&self, t: usize, k: usize) -> bool {
        let at = self.plan.at(k);
        match self.roles[t] {
            Some(GyroRole::Stationary { init: true }) if self.random[t] => {
                let back_to_stationary = at.mode == GyroMode::Stationary
                    && k > self.plan.start
                    && matches!(self.plan.at(k - 1).mode, GyroMode::Continuous(_));
                at.fresh || back_to_stationary
            }
            Some(GyroRole::Continuous { walk: true, .. }) => at.fresh,
            _ => false,
        }
    }
}

/// Whether `e` holds the turn of a canted tool ([`Fun1::TurnSign`]).
fn turns(e: &Expr<Var>) -> bool {
    match e {
        Expr::Num(_) | Expr::Leaf(_) => false,
        Expr::Call1(f, a) => *f == Fun1::TurnSign || turns(a),
        Expr::Call2(_, a, b) => turns(a) || turns(b),
    }
}
