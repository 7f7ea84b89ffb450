//! [`Model`]: the parameters and options of a tyre checked once, with the load-independent constants worked out.
//! The equations that evaluate it are in the other modules of `mf`, the point evaluation in `point`, the batch
//! and thread loop in `batch`; none of them is imported here.

use super::error::{EvalError, InvalidParameter};
use super::variant::{Forms, Options, PlyConicity};
use crate::params::{Params, PARAMS};

/// Parameters and options, checked once, with the load-independent constants worked out.
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) p: Params,
    pub(crate) opts: Options,
    pub(crate) forms: Forms,
    /// q_Fz1 of (4.E68), from VERTICAL_STIFFNESS and q_Fz2 (docs/outputs.md#vertical-61).
    pub(crate) qfz1: f64,
    /// Ply-steer and conicity as effective inputs (4.118)-(4.121), when asked for.
    pub(crate) ply: Option<Effective>,
}

impl Model {
    /// Check `params` and `opts` and build the model (with the effective ply-steer and conicity inputs of
    /// [`Model::with_effective_ply_conicity`] when `opts.ply_conicity` asks for them).
    ///
    /// Every parameter the equations use must be a finite number, those they divide by positive, and with limit
    /// checks each range ordered (docs/inputs-and-limits.md#parameters); otherwise the error lists every
    /// offending key. A file without a usable VERTICAL_STIFFNESS still gives forces and moments; its R_e, rho,
    /// R_l, C_z and contact patch are NaN or infinite.
    pub fn new(params: Params, opts: Options) -> Result<Model, EvalError> {
        let bad = invalid_parameters(&params, opts.limits);
        if !bad.is_empty() {
            return Err(EvalError::InvalidParameters(bad));
        }
        let qfz1 = stiffness_coefficient(&params);
        let model = Model {
            p: params,
            opts,
            forms: Forms::of(opts.variant, opts.formulation),
            qfz1,
            ply: None,
        };
        Ok(match opts.ply_conicity {
            PlyConicity::AsFitted => model,
            PlyConicity::Effective => model.with_effective_ply_conicity(false),
            PlyConicity::EffectiveMirrored => model.with_effective_ply_conicity(true),
        })
    }

    /// The parameters the model evaluates.
    pub fn params(&self) -> &Params {
        &self.p
    }

    /// The options the model evaluates with.
    pub fn options(&self) -> &Options {
        &self.opts
    }
}

/// q_Fz1 = sqrt((C_z0 R_o / F_zo)^2 - 4 q_Fz2), so that dF_z/drho = C_z0 at F_zo (docs/outputs.md#vertical-61).
fn stiffness_coefficient(p: &Params) -> f64 {
    ((p.VERTICAL_STIFFNESS * p.UNLOADED_RADIUS / p.FNOMIN).powi(2) - 4.0 * p.Q_FZ2).sqrt()
}

/// The equivalent ply-steer slip angle and conicity camber.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equivalent {
    /// alpha_ply of (4.107), (4.108) [rad].
    pub alpha_ply: f64,
    /// gamma_con of (4.110), (4.111), for the tyre on the side it was measured on [rad].
    pub gamma_con: f64,
}

/// The effective-input state of a model: the equivalents, and the vertical-shift parameters (4.120) restores.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Effective {
    pub eq: Equivalent,
    pub pvy1: f64,
    pub pvy2: f64,
}

/// What [`Model::new`] refuses in `p` (docs/inputs-and-limits.md#parameters): a used parameter that is not a
/// finite number, a divisor that is not positive, and, with `limits`, a range whose lower end exceeds its upper
/// end (these ends are the bounds of the clipping in `prepare`, which needs them ordered).
fn invalid_parameters(p: &Params, limits: bool) -> Vec<InvalidParameter> {
    let one = |key, value, why| InvalidParameter {
        values: vec![(key, value)],
        why,
    };
    let mut bad: Vec<InvalidParameter> = PARAMS
        .iter()
        .zip(p.values())
        .filter(|(info, value)| info.used && !value.is_finite())
        .map(|(info, value)| one(info.name, value, "must be a finite number"))
        .collect();
    let mut divisors = vec![
        ("FNOMIN", p.FNOMIN),
        ("LFZO", p.LFZO),
        ("UNLOADED_RADIUS", p.UNLOADED_RADIUS),
        ("LONGVL", p.LONGVL),
        ("NOMPRES", p.NOMPRES),
        ("PKY2", p.PKY2),
        ("LMUY", p.LMUY),
    ];
    if limits {
        divisors.push(("VXLOW", p.VXLOW)); // the low-speed factors (docs/inputs-and-limits.md#low-speed)
    }
    bad.extend(
        divisors
            .into_iter()
            .filter(|(_, value)| *value <= 0.0)
            .map(|(key, value)| one(key, value, "must be positive")),
    );
    if limits {
        let ranges = [
            (("FZMIN", p.FZMIN), ("FZMAX", p.FZMAX)),
            (("KPUMIN", p.KPUMIN), ("KPUMAX", p.KPUMAX)),
            (("ALPMIN", p.ALPMIN), ("ALPMAX", p.ALPMAX)),
            (("CAMMIN", p.CAMMIN), ("CAMMAX", p.CAMMAX)),
            (("PRESMIN", p.PRESMIN), ("PRESMAX", p.PRESMAX)),
        ];
        bad.extend(
            ranges
                .into_iter()
                .filter(|(low, high)| low.1 > high.1)
                .map(|(low, high)| InvalidParameter {
                    values: vec![low, high],
                    why: "the lower end of the range exceeds the upper end",
                }),
        );
    }
    bad
}
