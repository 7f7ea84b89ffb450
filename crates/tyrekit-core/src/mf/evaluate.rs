//! One operating point to [`Output`], and the batch loop over slices.

use super::aligning::{self, Forces};
use super::inputs::{is_operating_point, prepare};
use super::ply_conicity::Effective;
use super::turn_slip::Zeta;
use super::variant::{Forms, Options, PlyConicity};
use super::{
    carcass, contact_patch, lanes, lateral, longitudinal, overturning, rolling, rolling_radius,
    turn_slip, vertical, vertical_62, Input, Output, N_OUTPUTS,
};
use crate::params::{Params, PARAMS};
use std::sync::{Mutex, PoisonError};

/// Why a model cannot be built or a batch cannot be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Parameter values the equations cannot use (docs/inputs-and-limits.md#parameters), every one found.
    InvalidParameters(Vec<InvalidParameter>),
    /// Batch slices of different lengths.
    LengthMismatch {
        expected: usize,
        name: &'static str,
        got: usize,
    },
}

/// One parameter value, or one range of the limit checks, that the equations cannot use.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// The keys concerned with their values: one parameter, or the lower and the upper end of a range.
    pub values: Vec<(&'static str, f64)>,
    /// What is wrong.
    pub why: &'static str,
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, (key, value)) in self.values.iter().enumerate() {
            let separator = if i == 0 { "" } else { ", " };
            write!(f, "{separator}{key} = {value}")?;
        }
        write!(f, ": {}", self.why)
    }
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::InvalidParameters(bad) => {
                write!(f, "invalid parameters: ")?;
                for (i, b) in bad.iter().enumerate() {
                    let separator = if i == 0 { "" } else { "; " };
                    write!(f, "{separator}{b}")?;
                }
                Ok(())
            }
            EvalError::LengthMismatch {
                expected,
                name,
                got,
            } => {
                write!(f, "input {name} has {got} points, expected {expected}")
            }
        }
    }
}

impl std::error::Error for EvalError {}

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
        let qfz1 = vertical::stiffness_coefficient(&params);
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

    /// Evaluate one operating point.
    ///
    /// Every input must be a finite number: a NaN or infinite input makes every output of that point NaN (and
    /// only of that point in a batch). A negative load is lift-off (treated as 0: forces and moments vanish);
    /// V_x = 0 and huge slips give finite outputs (with limit checks, slips are clipped to the file's ranges).
    pub fn evaluate(&self, input: &Input) -> Output {
        if !is_operating_point(input) {
            return Output::nan();
        }
        let pt = prepare(self, input);
        let cz0 = vertical::pressure_stiffness(self, &pt);
        let (omega, re) = rolling_radius::rolling_radius(self, &pt, cz0, input.omega);
        let mut z = if self.opts.turn_slip {
            turn_slip::spin(self, &pt, omega)
        } else {
            Zeta::NONE
        };
        let long = longitudinal::pure(self, &pt, &z);
        let lat = lateral::pure(self, &pt, false, &z);
        let fx = longitudinal::g_x_alpha(self, &pt) * long.fx0; // (4.E50)
        let gyk = lateral::g_y_kappa(self, &pt, pt.gamma_s);
        let fy = gyk * lat.fy0 + lateral::s_vy_kappa(self, &pt, lat.muy, &z); // (4.E58)
        let fy_prime = if self.forms.mz_52 {
            // MF 5.2: F_y less its kappa-induced part, that part with mu_y at zero camber and no spin
            // (docs/outputs.md#mf52)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                lat
            } else {
                lateral::pure(self, &pt, true, &z)
            };
            fy - lateral::s_vy_kappa(self, &pt, flat.muy, &Zeta::NONE)
        } else if self.forms.book_fy_prime {
            // (4.E74): G_y_kappa and F_y0 with gamma = phi_t = 0, where every zeta is 1
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 && !self.opts.turn_slip {
                lat
            } else {
                lateral::pure(self, &pt, true, &Zeta::NONE)
            };
            lateral::g_y_kappa(self, &pt, 0.0) * flat.fy0
        } else {
            // MF-Tyre: G_y_kappa at the actual camber, F_y0 at gamma* = 0 with the spin factors kept
            // (docs/mf-tyre-forms.md#fy-prime)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                lat
            } else {
                lateral::pure(self, &pt, true, &z)
            };
            gyk * flat.fy0
        };
        if self.opts.turn_slip {
            turn_slip::spin_moment(self, &pt, &mut z, lat.muy, gyk);
        }
        let torque = aligning::combined(
            self,
            &pt,
            &z,
            &Forces {
                fy0: &lat,
                fy_prime,
                kxk: long.kxk,
                fx,
                fy,
            },
        );
        let mx = overturning::mx(self, &pt, fy);
        let my = rolling::my(self, &pt, fx);

        let (rho, rl, cz) = if self.forms.vertical_62 {
            vertical_62::loaded_radius(self, &pt, omega, fx, fy)
        } else {
            vertical::deflection(self, &pt, omega, fx, fy)
        };
        let (two_a, two_b) = contact_patch::contact_patch(self, &pt, cz0);
        let (cx, cy) = carcass::stiffness(self, &pt);
        let (sigmax, sigmay) = carcass::relaxation_lengths(self, &pt, long.kxk, lat.kya, cx, cy);
        let muy = if self.opts.limits {
            lat.muy.abs()
        } else {
            lat.muy
        }; // docs/outputs.md#force-extras
        Output {
            fx,
            fy,
            fz: pt.fz_raw,
            mx,
            my,
            mz: torque.mz,
            kappa: pt.kappa_out,
            alpha: if input.vx == 0.0 { 0.0 } else { input.alpha }, // docs/outputs.md#outputs
            gamma: input.gamma,
            phit: pt.phit,
            vx: input.vx,
            p: pt.p,
            re,
            rho,
            two_a,
            t: torque.t,
            mux: long.mux,
            muy,
            omega,
            rl,
            two_b,
            mzr: torque.mzr,
            cx,
            cy,
            cz,
            kya: lat.kya,
            sigmax,
            sigmay,
            kxk: long.kxk,
        }
    }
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

/// Evaluate one point: `Model::new(params, opts)?.evaluate(input)`.
pub fn evaluate(params: &Params, opts: &Options, input: &Input) -> Result<Output, EvalError> {
    Ok(Model::new(params.clone(), *opts)?.evaluate(input))
}

/// A batch of operating points as parallel slices of equal length (see [`Input`] for units).
#[derive(Debug, Clone, Copy)]
pub struct BatchInput<'a> {
    pub fz: &'a [f64],
    pub kappa: &'a [f64],
    pub alpha: &'a [f64],
    pub gamma: &'a [f64],
    pub phit: &'a [f64],
    pub vx: &'a [f64],
    pub p: &'a [f64],
    /// Wheel spin rates, or `None` to estimate every point's.
    pub omega: Option<&'a [f64]>,
}

/// Evaluate every point of `inputs` into the rows of `out` (one row of [`N_OUTPUTS`] per point, in
/// [`super::OUTPUT_NAMES`] order). No allocation per point. The points go through the batch kernel, eight at a
/// time, where it covers the model's options (docs/simd.md#coverage): the answers are
/// [`Model::evaluate`]'s to 1e-13 (docs/simd.md#agreement).
pub fn evaluate_batch(
    model: &Model,
    inputs: &BatchInput,
    out: &mut [[f64; N_OUTPUTS]],
) -> Result<(), EvalError> {
    inputs.check(out.len())?;
    evaluate_rows(model, inputs, 0, out);
    Ok(())
}

/// Points `start .. start + rows.len()` of `inputs` into `rows`: through the batch kernel where it covers the
/// model's options (docs/simd.md#coverage), else one at a time.
fn evaluate_rows(model: &Model, inputs: &BatchInput, start: usize, rows: &mut [[f64; N_OUTPUTS]]) {
    if lanes::covers(model) {
        lanes::evaluate_rows(model, inputs, start, rows);
    } else {
        for (j, row) in rows.iter_mut().enumerate() {
            *row = model.evaluate(&inputs.point(start + j)).to_array();
        }
    }
}

/// [`evaluate_batch`] split over `threads` threads in contiguous chunks (on the calling thread for `threads` <= 1).
/// Every point is evaluated on its own, so the answers are those of [`evaluate_batch`] whatever the split (the
/// chunks are whole multiples of the kernel's eight lanes, docs/simd.md#dispatch). The
/// calling thread takes chunks too, so a thread the system refuses to start only slows the batch down.
pub fn evaluate_batch_parallel(
    model: &Model,
    inputs: &BatchInput,
    out: &mut [[f64; N_OUTPUTS]],
    threads: usize,
) -> Result<(), EvalError> {
    if threads <= 1 {
        return evaluate_batch(model, inputs, out);
    }
    inputs.check(out.len())?;
    let chunk = out
        .len()
        .div_ceil(threads)
        .next_multiple_of(crate::simd::W)
        .max(1);
    let helpers = out.len().div_ceil(chunk).saturating_sub(1);
    let chunks = Mutex::new(out.chunks_mut(chunk).enumerate());
    let work = || loop {
        // No evaluation runs under the lock, so it is never poisoned; take it back if it were.
        let next = chunks.lock().unwrap_or_else(PoisonError::into_inner).next();
        let Some((k, rows)) = next else { break };
        evaluate_rows(model, inputs, k * chunk, rows);
    };
    std::thread::scope(|scope| {
        for _ in 0..helpers {
            if std::thread::Builder::new()
                .spawn_scoped(scope, work)
                .is_err()
            {
                break;
            }
        }
        work();
    });
    Ok(())
}

impl BatchInput<'_> {
    /// Every slice must have `n` points.
    fn check(&self, n: usize) -> Result<(), EvalError> {
        let slices = [
            ("fz", self.fz),
            ("kappa", self.kappa),
            ("alpha", self.alpha),
            ("gamma", self.gamma),
            ("phit", self.phit),
            ("vx", self.vx),
            ("p", self.p),
            ("omega", self.omega.unwrap_or(self.fz)),
        ];
        match slices.iter().find(|(_, s)| s.len() != n) {
            Some(&(name, s)) => Err(EvalError::LengthMismatch {
                expected: n,
                name,
                got: s.len(),
            }),
            None => Ok(()),
        }
    }

    /// Point `i`.
    fn point(&self, i: usize) -> Input {
        Input {
            fz: self.fz[i],
            kappa: self.kappa[i],
            alpha: self.alpha[i],
            gamma: self.gamma[i],
            phit: self.phit[i],
            vx: self.vx[i],
            p: self.p[i],
            omega: self.omega.map(|w| w[i]),
        }
    }
}
