//! The batch kernel (docs/simd.md): [`W`] operating points at a time through the equations of
//! [`equations`], the scalar model over lanes, in the order of `Model::evaluate`.
//!
//! [`covers`] says which options it evaluates (docs/simd.md#coverage); the batch entries take the scalar path
//! for the others. The entry [`evaluate_rows`] picks the widest vector extension of the CPU once per call
//! (docs/simd.md#dispatch).

mod equations;
#[cfg(test)]
mod tests;

use super::evaluate::{BatchInput, Model};
use super::{Output, N_OUTPUTS};
use crate::simd::{Lanes, Mask, W};
use equations::Inputs;

/// Whether the kernel evaluates `m`'s options: everything but turn slip and the MF 6.2 and MF 5.2 forms
/// (docs/simd.md#coverage).
pub(crate) fn covers(m: &Model) -> bool {
    let f = &m.forms;
    !m.opts.turn_slip && !f.vertical_62 && !f.shift_52 && !f.mz_52 && !f.my_52 && !f.geometry_52
}

/// Evaluate points `start .. start + out.len()` of `inputs` into `out`, the last chunk padded; `m` must be
/// [`covers`]ed and `inputs` as long as `start + out.len()`.
pub(crate) fn evaluate_rows(
    m: &Model,
    inputs: &BatchInput,
    start: usize,
    out: &mut [[f64; N_OUTPUTS]],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512dq") {
            // SAFETY: the CPU has AVX-512F and AVX-512DQ, the features `rows_avx512` is compiled for.
            return unsafe { rows_avx512(m, inputs, start, out) };
        }
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has AVX2 and FMA, the features `rows_avx2` is compiled for.
            return unsafe { rows_avx2(m, inputs, start, out) };
        }
    }
    rows(m, inputs, start, out);
}

/// [`rows`] compiled for AVX-512 (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq")]
fn rows_avx512(m: &Model, inputs: &BatchInput, start: usize, out: &mut [[f64; N_OUTPUTS]]) {
    rows(m, inputs, start, out);
}

/// [`rows`] compiled for AVX2 (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn rows_avx2(m: &Model, inputs: &BatchInput, start: usize, out: &mut [[f64; N_OUTPUTS]]) {
    rows(m, inputs, start, out);
}

/// The chunks of [`evaluate_rows`], inlined into each entry point so that it is compiled for that entry's
/// features.
#[inline(always)]
fn rows(m: &Model, inputs: &BatchInput, start: usize, out: &mut [[f64; N_OUTPUTS]]) {
    for (k, rows) in out.chunks_mut(W).enumerate() {
        let from = start + k * W;
        let to = from + rows.len();
        let column = |x: &[f64]| Lanes::load(&x[from..to], x[from]);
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
            chunk(m, &x, rows);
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
            chunk(m, &nominal, rows);
            for (row, ok) in rows.iter_mut().zip(valid.0) {
                if !ok {
                    *row = Output::nan().to_array();
                }
            }
        }
    }
}

/// `Model::evaluate` of one chunk of operating points into `rows`, one per lane (at most [`W`]).
#[inline(always)]
fn chunk(m: &Model, x: &Inputs, rows: &mut [[f64; N_OUTPUTS]]) {
    let pt = equations::prepare(m, x);
    let cz0 = equations::pressure_stiffness(m, &pt);
    let (omega, re) = equations::rolling_radius(m, &pt, cz0, x.omega);
    let long = equations::longitudinal_pure(m, &pt);
    let lat = equations::lateral_pure(m, &pt, false);
    let fx = equations::g_x_alpha(m, &pt) * long.fx0; // (4.E50)
    let gyk = equations::g_y_kappa(m, &pt, pt.gamma_s);
    let fy = gyk * lat.fy0 + equations::s_vy_kappa(m, &pt, lat.muy); // (4.E58)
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
    let torque = equations::aligning(m, &pt, &lat, fy_prime, long.kxk, fx, fy);
    let mx = equations::mx(m, &pt, fy);
    let my = equations::my(m, &pt, fx);
    let (rho, rl, cz) = equations::deflection(m, &pt, omega, fx, fy);
    let (two_a, two_b) = equations::contact_patch(m, &pt, cz0);
    let (cx, cy) = equations::carcass_stiffness(m, &pt);
    let sigmax = (long.kxk / cx).abs(); // docs/outputs.md#relaxation
    let sigmay = (lat.kya / cy).abs();
    let muy = if m.opts.limits {
        lat.muy.abs()
    } else {
        lat.muy
    }; // docs/outputs.md#force-extras
    let alpha = x.vx.eq(0.0).select(0.0, x.alpha); // docs/outputs.md#outputs
    for (j, row) in rows.iter_mut().enumerate() {
        *row = Output {
            fx: fx.0[j],
            fy: fy.0[j],
            fz: pt.fz_raw.0[j],
            mx: mx.0[j],
            my: my.0[j],
            mz: torque.mz.0[j],
            kappa: pt.kappa_out.0[j],
            alpha: alpha.0[j],
            gamma: x.gamma.0[j],
            phit: pt.phit.0[j],
            vx: x.vx.0[j],
            p: pt.p.0[j],
            re: re.0[j],
            rho: rho.0[j],
            two_a: two_a.0[j],
            t: torque.t.0[j],
            mux: long.mux.0[j],
            muy: muy.0[j],
            omega: omega.0[j],
            rl: rl.0[j],
            two_b: two_b.0[j],
            mzr: torque.mzr.0[j],
            cx: cx.0[j],
            cy: cy.0[j],
            cz: cz.0[j],
            kya: lat.kya.0[j],
            sigmax: sigmax.0[j],
            sigmay: sigmay.0[j],
            kxk: long.kxk.0[j],
        }
        .to_array();
    }
}
