//! One operating point to [`Output`], and the batch loop over slices.

use super::aligning::{self, Aligning, Forces};
use super::inputs::{is_operating_point, prepare, Point};
use super::lateral::PureLateral;
use super::longitudinal::PureLongitudinal;
use super::ply_conicity::Effective;
use super::turn_slip::Zeta;
use super::variant::{Forms, Options, PlyConicity};
use super::{
    carcass, contact_patch, lanes, lateral, longitudinal, overturning, rolling, rolling_radius,
    turn_slip, vertical, vertical_62, Input, Output, Outputs, N_OUTPUTS,
};
use crate::params::{Params, PARAMS};
use crate::simd::W;
use std::sync::{Mutex, PoisonError};

/// Why a model cannot be built or a batch cannot be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Parameter values the equations cannot use (docs/inputs-and-limits.md#parameters), every one found.
    InvalidParameters(Vec<InvalidParameter>),
    /// An output position past the end of [`super::OUTPUT_NAMES`].
    UnknownOutput { index: usize },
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
            EvalError::UnknownOutput { index } => {
                write!(f, "no output at position {index}: there are {N_OUTPUTS}")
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

    /// Evaluate one operating point: every output ([`Model::evaluate_outputs`] of [`Outputs::ALL`]).
    ///
    /// Every input must be a finite number: a NaN or infinite input makes every output of that point NaN (and
    /// only of that point in a batch). A negative load is lift-off (treated as 0: forces and moments vanish);
    /// V_x = 0 and huge slips give finite outputs (with limit checks, slips are clipped to the file's ranges).
    pub fn evaluate(&self, input: &Input) -> Output {
        self.evaluate_outputs(input, Outputs::ALL)
    }

    /// Evaluate the outputs in `outputs` of one operating point, working out only what they need
    /// (docs/outputs.md#selection); the others are NaN. Each output asked for is, to the bit, that of
    /// [`Model::evaluate`].
    pub fn evaluate_outputs(&self, input: &Input, outputs: Outputs) -> Output {
        let mut out = self.work_out(input, &Needs::of(self, outputs));
        if outputs != Outputs::ALL {
            out.keep(outputs);
        }
        out
    }

    /// The outputs of one point as far as `need` asks: what it does not need is NaN, what it needs (the
    /// outputs asked for and those they are built from) is worked out.
    fn work_out(&self, input: &Input, need: &Needs) -> Output {
        if !is_operating_point(input) {
            return Output::nan();
        }
        let pt = prepare(self, input);
        let cz0 = vertical::pressure_stiffness(self, &pt);
        let (omega, re) = if need.omega {
            rolling_radius::rolling_radius(self, &pt, cz0, input.omega)
        } else {
            (f64::NAN, f64::NAN)
        };
        let mut z = if self.opts.turn_slip && (need.long || need.lat) {
            turn_slip::spin(self, &pt, omega)
        } else {
            Zeta::NONE
        };
        let long = if need.long {
            longitudinal::pure(self, &pt, &z)
        } else {
            PureLongitudinal::NAN
        };
        let lat = if need.lat {
            lateral::pure(self, &pt, false, &z)
        } else {
            PureLateral::NAN
        };
        let fx = if need.fx {
            longitudinal::g_x_alpha(self, &pt) * long.fx0 // (4.E50)
        } else {
            f64::NAN
        };
        let (gyk, fy) = if need.fy {
            let gyk = lateral::g_y_kappa(self, &pt, pt.gamma_s);
            let fy = gyk * lat.fy0 + lateral::s_vy_kappa(self, &pt, lat.muy, &z); // (4.E58)
            (gyk, fy)
        } else {
            (f64::NAN, f64::NAN)
        };
        let torque = if need.torque {
            self.aligning_torque(&pt, &mut z, &long, &lat, gyk, fx, fy)
        } else {
            Aligning::NAN
        };
        let mx = if need.asked.contains(Outputs::MX) {
            overturning::mx(self, &pt, fy)
        } else {
            f64::NAN
        };
        let my = if need.asked.contains(Outputs::MY) {
            rolling::my(self, &pt, fx)
        } else {
            f64::NAN
        };
        let (rho, rl, cz) = if !need.vertical {
            (f64::NAN, f64::NAN, f64::NAN)
        } else if self.forms.vertical_62 {
            vertical_62::loaded_radius(self, &pt, omega, fx, fy)
        } else {
            vertical::deflection(self, &pt, omega, fx, fy)
        };
        let (two_a, two_b) = if need.asked.intersects(Outputs::TWO_A | Outputs::TWO_B) {
            contact_patch::contact_patch(self, &pt, cz0)
        } else {
            (f64::NAN, f64::NAN)
        };
        let (cx, cy) = if need.carcass {
            carcass::stiffness(self, &pt)
        } else {
            (f64::NAN, f64::NAN)
        };
        let (sigmax, sigmay) = if need.asked.intersects(Outputs::SIGMAX | Outputs::SIGMAY) {
            carcass::relaxation_lengths(self, &pt, long.kxk, lat.kya, cx, cy)
        } else {
            (f64::NAN, f64::NAN)
        };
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

    /// M_z with t and M_zr (4.E71)-(4.E78) from the pure-slip results, G_y_kappa and the combined forces; with
    /// turn slip it first sets zeta_7, zeta_8 in `z`.
    #[allow(
        clippy::too_many_arguments,
        reason = "the quantities of the force chain the torque is built from"
    )]
    fn aligning_torque(
        &self,
        pt: &Point,
        z: &mut Zeta,
        long: &PureLongitudinal,
        lat: &PureLateral,
        gyk: f64,
        fx: f64,
        fy: f64,
    ) -> Aligning {
        let fy_prime = if self.forms.mz_52 {
            // MF 5.2: F_y less its kappa-induced part, that part with mu_y at zero camber and no spin
            // (docs/outputs.md#mf52)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                *lat
            } else {
                lateral::pure(self, pt, true, z)
            };
            fy - lateral::s_vy_kappa(self, pt, flat.muy, &Zeta::NONE)
        } else if self.forms.book_fy_prime {
            // (4.E74): G_y_kappa and F_y0 with gamma = phi_t = 0, where every zeta is 1
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 && !self.opts.turn_slip {
                *lat
            } else {
                lateral::pure(self, pt, true, &Zeta::NONE)
            };
            lateral::g_y_kappa(self, pt, 0.0) * flat.fy0
        } else {
            // MF-Tyre: G_y_kappa at the actual camber, F_y0 at gamma* = 0 with the spin factors kept
            // (docs/mf-tyre-forms.md#fy-prime)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                *lat
            } else {
                lateral::pure(self, pt, true, z)
            };
            gyk * flat.fy0
        };
        if self.opts.turn_slip {
            turn_slip::spin_moment(self, pt, z, lat.muy, gyk);
        }
        aligning::combined(
            self,
            pt,
            z,
            &Forces {
                fy0: lat,
                fy_prime,
                kxk: long.kxk,
                fx,
                fy,
            },
        )
    }
}

/// What a selection of outputs needs worked out: the dependency graph of docs/outputs.md#selection.
#[derive(Debug, Clone, Copy)]
pub(super) struct Needs {
    /// The outputs asked for.
    pub asked: Outputs,
    /// Wheel speed and effective rolling radius.
    pub omega: bool,
    /// Pure longitudinal slip: F_x0, mu_x, K_x_kappa.
    pub long: bool,
    /// Pure side slip: F_y0, mu_y, K_y_alpha.
    pub lat: bool,
    /// Combined-slip F_x and F_y.
    pub fx: bool,
    pub fy: bool,
    /// M_z, t and M_zr.
    pub torque: bool,
    /// Deflection, loaded radius and vertical stiffness.
    pub vertical: bool,
    /// Carcass stiffnesses.
    pub carcass: bool,
}

impl Needs {
    pub(super) fn of(m: &Model, asked: Outputs) -> Needs {
        let torque = asked.intersects(Outputs::MZ | Outputs::T | Outputs::MZR);
        let vertical = asked.intersects(Outputs::RHO | Outputs::RL | Outputs::CZ);
        // MF 6.x relaxation lengths from the slip and carcass stiffnesses, MF 5.2's from the load alone
        let slip_relaxation =
            asked.intersects(Outputs::SIGMAX | Outputs::SIGMAY) && !m.forms.geometry_52;
        let fx = asked.intersects(Outputs::FX | Outputs::MY) || torque || vertical;
        let fy = asked.intersects(Outputs::FY | Outputs::MX) || torque || vertical;
        let long = fx || asked.intersects(Outputs::MUX | Outputs::KXK) || slip_relaxation;
        let lat = fy || asked.intersects(Outputs::MUY | Outputs::KYA) || slip_relaxation;
        Needs {
            asked,
            omega: asked.intersects(Outputs::RE | Outputs::OMEGA)
                || vertical
                || (m.opts.turn_slip && (long || lat)),
            long,
            lat,
            fx,
            fy,
            torque,
            vertical,
            carcass: asked.intersects(Outputs::CX | Outputs::CY) || slip_relaxation,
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

/// A batch of operating points as parallel slices of equal length (see [`Input`] for units); a slice of one value
/// stands for that value at every point (a constant input, docs/simd.md#constant-inputs).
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
/// time, where the CPU runs it (docs/simd.md#coverage): the answers are
/// [`Model::evaluate`]'s to 1e-13 (docs/simd.md#agreement, which says where and why that is relaxed).
pub fn evaluate_batch(
    model: &Model,
    inputs: &BatchInput,
    out: &mut [[f64; N_OUTPUTS]],
) -> Result<(), EvalError> {
    inputs.check(out.len())?;
    evaluate_rows(model, inputs, 0, out);
    Ok(())
}

/// Points `start .. start + rows.len()` of `inputs` into `rows`: through the batch kernel where the CPU runs it
/// (docs/simd.md#coverage), else one at a time.
fn evaluate_rows(model: &Model, inputs: &BatchInput, start: usize, rows: &mut [[f64; N_OUTPUTS]]) {
    if lanes::runs_here() {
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
    let chunk = chunk_len(out.len(), threads);
    in_parallel(out.chunks_mut(chunk).enumerate(), threads, |(k, rows)| {
        evaluate_rows(model, inputs, k * chunk, rows);
    });
    Ok(())
}

/// Evaluate the outputs `columns` (positions in [`super::OUTPUT_NAMES`], in the order wanted) of every point of
/// `inputs` into the column-major (k, N) buffer `out`: `out[j * N + i]` is output `columns[j]` of point `i`.
/// Where the CPU runs the batch kernel (docs/simd.md#coverage) the points go through it, eight at a
/// time, and each value is [`evaluate_batch`]'s; elsewhere only what those outputs need is worked out
/// (docs/outputs.md#selection), each value to the bit that of [`Model::evaluate`]. Threads as
/// [`evaluate_batch_parallel`], the answers independent of the split.
pub fn evaluate_columns(
    model: &Model,
    inputs: &BatchInput,
    columns: &[usize],
    out: &mut [f64],
    threads: usize,
) -> Result<(), EvalError> {
    evaluate_variants(std::slice::from_ref(model), inputs, columns, out, threads)
}

/// [`evaluate_columns`] for each of `models` (the same tyre with other parameter values, say) at the same
/// inputs, into the (P, k, N) buffer `out`: block `v` of k N values is that of `models[v]`. The points of every
/// model are split in contiguous chunks over `threads` threads together.
pub fn evaluate_variants(
    models: &[Model],
    inputs: &BatchInput,
    columns: &[usize],
    out: &mut [f64],
    threads: usize,
) -> Result<(), EvalError> {
    let n = inputs.points();
    inputs.check(n)?;
    if let Some(&index) = columns.iter().find(|&&c| c >= N_OUTPUTS) {
        return Err(EvalError::UnknownOutput { index });
    }
    let k = columns.len();
    if out.len() != models.len() * k * n {
        return Err(EvalError::LengthMismatch {
            expected: models.len() * k * n,
            name: "out",
            got: out.len(),
        });
    }
    if k == 0 || n == 0 {
        return Ok(());
    }
    let asked = Outputs::from_indices(columns);
    let chunk = chunk_len(n, threads.div_ceil(models.len()));
    let mut pieces = Vec::new();
    for (model, block) in models.iter().zip(out.chunks_mut(k * n)) {
        let need = Needs::of(model, asked);
        let mut parts: Vec<Vec<&mut [f64]>> = Vec::new();
        for column in block.chunks_mut(n) {
            for (c, part) in column.chunks_mut(chunk).enumerate() {
                match parts.get_mut(c) {
                    Some(piece) => piece.push(part),
                    None => parts.push(vec![part]),
                }
            }
        }
        pieces.extend(
            parts
                .into_iter()
                .enumerate()
                .map(|(c, piece)| (model, need, c * chunk, piece)),
        );
    }
    in_parallel(
        pieces.into_iter(),
        threads,
        |(model, need, start, mut piece)| {
            if lanes::runs_here() {
                lanes::evaluate_columns(model, inputs, &need, columns, start, &mut piece);
            } else {
                for i in 0..piece.first().map_or(0, |part| part.len()) {
                    let row = model.work_out(&inputs.point(start + i), &need).to_array();
                    for (part, &c) in piece.iter_mut().zip(columns) {
                        part[i] = row[c];
                    }
                }
            }
        },
    );
    Ok(())
}

/// Chunks per thread of a batch split over threads: smaller chunks than one per thread, so that a thread the
/// system holds up (the machine shared) leaves its work to the others.
const CHUNKS_PER_THREAD: usize = 8;
/// Fewest points in such a chunk, so that taking one costs little beside evaluating it.
const MIN_CHUNK: usize = 256;

/// The points in each chunk of `n` points split over `threads` threads (at least 1): whole multiples of the
/// kernel's [`W`] lanes, so that only a batch's last chunk is padded (docs/simd.md#dispatch).
fn chunk_len(n: usize, threads: usize) -> usize {
    if threads <= 1 {
        return n.max(1);
    }
    n.div_ceil(threads * CHUNKS_PER_THREAD)
        .max(MIN_CHUNK)
        .next_multiple_of(W)
}

/// Run `work` on every item of `items`, on the calling thread and up to `threads - 1` more, each taking the
/// next item until none is left. No work runs under the lock, so it is never poisoned; a thread the system
/// refuses to start only slows the work down.
fn in_parallel<T, I>(items: I, threads: usize, work: impl Fn(T) + Sync)
where
    T: Send,
    I: ExactSizeIterator<Item = T> + Send,
{
    let helpers = threads.min(items.len()).saturating_sub(1);
    let items = Mutex::new(items);
    let take = || loop {
        let next = items.lock().unwrap_or_else(PoisonError::into_inner).next();
        let Some(item) = next else { break };
        work(item);
    };
    std::thread::scope(|scope| {
        for _ in 0..helpers {
            if std::thread::Builder::new()
                .spawn_scoped(scope, take)
                .is_err()
            {
                break;
            }
        }
        take();
    });
}

impl BatchInput<'_> {
    /// The number of points: the length of the longest slice (1 if every input is a constant).
    pub fn points(&self) -> usize {
        self.slices()
            .iter()
            .map(|(_, s)| s.len())
            .max()
            .unwrap_or(0)
    }

    /// The inputs by name, omega (when given) last.
    fn slices(&self) -> [(&'static str, &[f64]); 8] {
        [
            ("fz", self.fz),
            ("kappa", self.kappa),
            ("alpha", self.alpha),
            ("gamma", self.gamma),
            ("phit", self.phit),
            ("vx", self.vx),
            ("p", self.p),
            ("omega", self.omega.unwrap_or(self.fz)),
        ]
    }

    /// Every slice must have `n` points, or one value for all of them.
    fn check(&self, n: usize) -> Result<(), EvalError> {
        match self
            .slices()
            .iter()
            .find(|(_, s)| s.len() != n && s.len() != 1)
        {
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
            fz: at(self.fz, i),
            kappa: at(self.kappa, i),
            alpha: at(self.alpha, i),
            gamma: at(self.gamma, i),
            phit: at(self.phit, i),
            vx: at(self.vx, i),
            p: at(self.p, i),
            omega: self.omega.map(|w| at(w, i)),
        }
    }
}

/// Point `i` of an input: `x[i]`, or the one value of a constant input.
fn at(x: &[f64], i: usize) -> f64 {
    if x.len() == 1 {
        x[0]
    } else {
        x[i]
    }
}
