//! The batch kernel (docs/simd.md): [`W`] operating points at a time through the equations of
//! [`equations`], the scalar model over lanes, in the order of `Model::evaluate`.
//!
//! [`covers`] says which options it evaluates (docs/simd.md#coverage); the batch entries take the scalar path
//! for the others. The entries [`evaluate_rows`] (every output, a row per point) and [`evaluate_columns`] (the
//! outputs asked for, a column each, working out only what they need) pick the widest vector extension of the
//! CPU once per call (docs/simd.md#dispatch).

mod equations;
#[cfg(test)]
mod tests;

use super::evaluate::{BatchInput, Model, Needs};
use super::{OutputLanes, Outputs, N_OUTPUTS};
use crate::simd::{Lanes, Mask, W};
use equations::Inputs;

/// Whether the kernel evaluates `m`'s options: everything but turn slip and the MF 6.2 and MF 5.2 forms
/// (docs/simd.md#coverage).
pub(crate) fn covers(m: &Model) -> bool {
    let f = &m.forms;
    !m.opts.turn_slip && !f.vertical_62 && !f.shift_52 && !f.mz_52 && !f.my_52 && !f.geometry_52
}

/// Evaluate points `start .. start + out.len()` of `inputs` into `out`, one row of every output per point;
/// `m` must be [`covers`]ed and `inputs` at least `start + out.len()` long.
pub(crate) fn evaluate_rows(
    m: &Model,
    inputs: &BatchInput,
    start: usize,
    out: &mut [[f64; N_OUTPUTS]],
) {
    let need = Needs::of(m, Outputs::ALL);
    let job = Job {
        m,
        inputs,
        need: &need,
        start,
        n: out.len(),
    };
    run(&job, |from, chunk| {
        for (i, row) in out[from..].iter_mut().take(W).enumerate() {
            for (value, output) in row.iter_mut().zip(chunk) {
                *value = output.0[i];
            }
        }
    });
}

/// Evaluate outputs `columns` (positions in [`super::OUTPUT_NAMES`]) of points `start .. start + n` of
/// `inputs` into `parts`, one slice of n values per column, working out what `need` asks for and no more
/// (docs/outputs.md#selection); `m` must be [`covers`]ed, `need` cover `columns`, and `inputs` be at least
/// `start + n` long.
pub(crate) fn evaluate_columns(
    m: &Model,
    inputs: &BatchInput,
    need: &Needs,
    columns: &[usize],
    start: usize,
    parts: &mut [&mut [f64]],
) {
    let n = parts.first().map_or(0, |part| part.len());
    let job = Job {
        m,
        inputs,
        need,
        start,
        n,
    };
    run(&job, |from, chunk| {
        for (part, &c) in parts.iter_mut().zip(columns) {
            chunk[c].store(&mut part[from..]);
        }
    });
}

/// One call of the kernel: points `start .. start + n` of `inputs` through `m`, working out what `need` asks for.
#[derive(Clone, Copy)]
struct Job<'a> {
    m: &'a Model,
    inputs: &'a BatchInput<'a>,
    need: &'a Needs,
    start: usize,
    n: usize,
}

/// Where a chunk's outputs go: called with the position of the chunk's first point (counted from the job's
/// start) and one [`Lanes`] per output, in [`super::OUTPUT_NAMES`] order.
trait Store: FnMut(usize, &[Lanes; N_OUTPUTS]) {}

impl<F: FnMut(usize, &[Lanes; N_OUTPUTS])> Store for F {}

/// [`chunks`] compiled for the widest vector extension of the CPU (docs/simd.md#dispatch).
fn run(job: &Job, store: impl Store) {
    #[cfg(target_arch = "x86_64")]
    {
        if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512dq") {
            // SAFETY: the CPU has AVX-512F and AVX-512DQ, the features `chunks_avx512` is compiled for.
            return unsafe { chunks_avx512(job, store) };
        }
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has AVX2 and FMA, the features `chunks_avx2` is compiled for.
            return unsafe { chunks_avx2(job, store) };
        }
    }
    chunks(job, store);
}

/// [`chunks`] compiled for AVX-512 (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq")]
fn chunks_avx512(job: &Job, store: impl Store) {
    chunks(job, store);
}

/// [`chunks`] compiled for AVX2 (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn chunks_avx2(job: &Job, store: impl Store) {
    chunks(job, store);
}

/// The job's points, [`W`] at a time (the last chunk padded), each chunk's outputs handed to `store`. Inlined
/// into each entry point so that it is compiled for that entry's features.
#[inline(always)]
fn chunks(job: &Job, mut store: impl Store) {
    let &Job {
        m,
        inputs,
        need,
        start,
        n,
    } = job;
    for from in (0..n).step_by(W) {
        let at = start + from;
        let to = start + n.min(from + W);
        let column = |x: &[f64]| Lanes::load(&x[at..to], x[at]);
        let omega = inputs.omega.map(column);
        let x = Inputs {
            fz: column(inputs.fz),
            kappa: column(inputs.kappa),
            alpha: column(inputs.alpha),
            gamma: column(inputs.gamma),
            phit: column(inputs.phit),
            vx: column(inputs.vx),
            p: column(inputs.p),
            omega,
        };
        let mut valid = Mask::splat(true);
        for v in [x.fz, x.kappa, x.alpha, x.gamma, x.phit, x.vx, x.p] {
            valid = valid.and(v.is_finite());
        }
        if let Some(w) = omega {
            valid = valid.and(w.is_finite());
        }
        if valid.all() {
            store(from, &chunk(m, &x, need).to_array());
        } else {
            // A point that is no operating point is all NaN (docs/model.md#evaluation-order); it is evaluated
            // at the nominal state instead, so that it changes nothing for the other lanes.
            let at = |v: Lanes, nominal: f64| valid.select(v, nominal);
            let p = &m.p;
            let nominal = Inputs {
                fz: at(x.fz, p.FNOMIN),
                kappa: at(x.kappa, 0.0),
                alpha: at(x.alpha, 0.0),
                gamma: at(x.gamma, 0.0),
                phit: at(x.phit, 0.0),
                vx: at(x.vx, p.LONGVL),
                p: at(x.p, p.NOMPRES),
                omega: omega.map(|w| at(w, 0.0)),
            };
            let outputs = chunk(m, &nominal, need)
                .to_array()
                .map(|v| valid.select(v, f64::NAN));
            store(from, &outputs);
        }
    }
}

/// `Model::work_out` of one chunk of operating points, a lane per point: what `need` asks for, the rest NaN.
#[inline(always)]
fn chunk(m: &Model, x: &Inputs, need: &Needs) -> OutputLanes {
    let nan = Lanes::NAN;
    let pt = equations::prepare(m, x);
    let cz0 = equations::pressure_stiffness(m, &pt);
    let (omega, re) = if need.omega {
        equations::rolling_radius(m, &pt, cz0, x.omega)
    } else {
        (nan, nan)
    };
    let long = if need.long {
        equations::longitudinal_pure(m, &pt)
    } else {
        equations::PureLongitudinal::NAN
    };
    let lat = if need.lat {
        equations::lateral_pure(m, &pt, false)
    } else {
        equations::PureLateral::NAN
    };
    let fx = if need.fx {
        equations::g_x_alpha(m, &pt) * long.fx0 // (4.E50)
    } else {
        nan
    };
    let (gyk, fy) = if need.fy {
        let gyk = equations::g_y_kappa(m, &pt, pt.gamma_s);
        (gyk, gyk * lat.fy0 + equations::s_vy_kappa(m, &pt, lat.muy)) // (4.E58)
    } else {
        (nan, nan)
    };
    let torque = if need.torque {
        // F_y0 at gamma* = 0: F_y0 itself where every lane is upright (docs/mf-tyre-forms.md#fy-prime)
        let flat = if equations::upright(&pt).all() {
            lat
        } else {
            equations::lateral_pure(m, &pt, true)
        };
        let fy_prime = if m.forms.book_fy_prime {
            equations::g_y_kappa(m, &pt, Lanes::splat(0.0)) * flat.fy0 // (4.E74)
        } else {
            gyk * flat.fy0 // docs/mf-tyre-forms.md#fy-prime
        };
        equations::aligning(m, &pt, &lat, fy_prime, long.kxk, fx, fy)
    } else {
        equations::Aligning::NAN
    };
    let mx = if need.asked.contains(Outputs::MX) {
        equations::mx(m, &pt, fy)
    } else {
        nan
    };
    let my = if need.asked.contains(Outputs::MY) {
        equations::my(m, &pt, fx)
    } else {
        nan
    };
    let (rho, rl, cz) = if need.vertical {
        equations::deflection(m, &pt, omega, fx, fy)
    } else {
        (nan, nan, nan)
    };
    let (two_a, two_b) = if need.asked.intersects(Outputs::TWO_A | Outputs::TWO_B) {
        equations::contact_patch(m, &pt, cz0)
    } else {
        (nan, nan)
    };
    let (cx, cy) = if need.carcass {
        equations::carcass_stiffness(m, &pt)
    } else {
        (nan, nan)
    };
    let (sigmax, sigmay) = if need.asked.intersects(Outputs::SIGMAX | Outputs::SIGMAY) {
        ((long.kxk / cx).abs(), (lat.kya / cy).abs()) // docs/outputs.md#relaxation
    } else {
        (nan, nan)
    };
    let muy = if m.opts.limits {
        lat.muy.abs()
    } else {
        lat.muy
    }; // docs/outputs.md#force-extras
    OutputLanes {
        fx,
        fy,
        fz: pt.fz_raw,
        mx,
        my,
        mz: torque.mz,
        kappa: pt.kappa_out,
        alpha: x.vx.eq(0.0).select(0.0, x.alpha), // docs/outputs.md#outputs
        gamma: x.gamma,
        phit: pt.phit,
        vx: x.vx,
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
