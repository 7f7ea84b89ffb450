//! The chunk loop of the batch kernel over one implementation of the lanes (`super::simd`, docs/simd.md#design):
//! one source, compiled into each backend module of `mf::lanes`.

use super::equations::{self, Inputs, Zeta};
use super::simd::{Lanes, Mask};
use crate::mf::lanes::{Job, Store};
use crate::mf::model::Model;
use crate::mf::point::Needs;
use crate::mf::{OutputLanes, Outputs, N_OUTPUTS};
use crate::simd::W;

/// The job's points, [`W`] at a time (the last chunk padded), each chunk's outputs handed to `store`. Inlined
/// into each entry point so that it is compiled for that entry's features; no closure of lanes in it, for a closure
/// is compiled without them (docs/simd.md#design).
#[allow(
    clippy::manual_map,
    reason = "`Option::map` would take a closure of lanes, its intrinsics calls (docs/simd.md#design)"
)]
#[inline(always)]
pub(in crate::mf::lanes) fn chunks(job: &Job, store: &mut Store) {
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
        let omega = match inputs.omega {
            Some(w) => Some(column(w, at, to)),
            None => None,
        };
        let x = Inputs {
            fz: column(inputs.fz, at, to),
            kappa: column(inputs.kappa, at, to),
            alpha: column(inputs.alpha, at, to),
            gamma: column(inputs.gamma, at, to),
            phit: column(inputs.phit, at, to),
            vx: column(inputs.vx, at, to),
            p: column(inputs.p, at, to),
            omega,
        };
        let mut valid = Mask::splat(true);
        for v in [x.fz, x.kappa, x.alpha, x.gamma, x.phit, x.vx, x.p] {
            valid = valid.and(v.is_finite());
        }
        if let Some(w) = omega {
            valid = valid.and(w.is_finite());
        }
        // A point that is no operating point is all NaN (docs/model.md#evaluation-order); it is evaluated at the
        // nominal state instead, so that it changes nothing for the other lanes.
        let (x, valid) = if valid.all() {
            (x, None)
        } else {
            let p = &m.p;
            let nominal = Inputs {
                fz: valid.select(x.fz, p.FNOMIN),
                kappa: valid.select(x.kappa, 0.0),
                alpha: valid.select(x.alpha, 0.0),
                gamma: valid.select(x.gamma, 0.0),
                phit: valid.select(x.phit, 0.0),
                vx: valid.select(x.vx, p.LONGVL),
                p: valid.select(x.p, p.NOMPRES),
                omega: match omega {
                    Some(w) => Some(valid.select(w, 0.0)),
                    None => None,
                },
            };
            (nominal, Some(valid))
        };
        store(from, &values(chunk(m, &x, need), valid));
    }
}

/// Points `at .. to` of an input column (`to - at` at most [`W`]), the last padded with the first; a constant
/// input is one value for every point (docs/simd.md#constant-inputs).
#[inline(always)]
fn column(x: &[f64], at: usize, to: usize) -> Lanes {
    match x {
        [constant] => Lanes::splat(*constant),
        _ => Lanes::load(&x[at..to], x[at]),
    }
}

/// The values of `outputs`, NaN where a `valid` mask does not hold. Loops rather than `array::map`, which LLVM may
/// leave a call compiled without the entry point's features.
#[inline(always)]
fn values(outputs: OutputLanes<Lanes>, valid: Option<Mask>) -> [[f64; W]; N_OUTPUTS] {
    let mut values = [[0.0; W]; N_OUTPUTS];
    for (value, output) in values.iter_mut().zip(outputs.to_array()) {
        *value = match valid {
            Some(valid) => valid.select(output, f64::NAN),
            None => output,
        }
        .to_array();
    }
    values
}

/// The values of the sine forms `forms`, NaN where there is none: those of two or more as one bundle
/// (docs/simd.md#bundles), the missing members standing in for by a present one.
#[inline(always)]
fn sine_values(forms: [Option<&equations::Sine>; 4]) -> [Lanes; 4] {
    let mut out = [Lanes::NAN; 4];
    let mut present = forms.iter().flatten();
    let (Some(&first), more) = (present.next(), present.next().is_some()) else {
        return out;
    };
    if more {
        let values = equations::sines([
            forms[0].unwrap_or(first),
            forms[1].unwrap_or(first),
            forms[2].unwrap_or(first),
            forms[3].unwrap_or(first),
        ]);
        for ((o, form), value) in out.iter_mut().zip(forms).zip(values) {
            if form.is_some() {
                *o = value;
            }
        }
    } else {
        for (o, form) in out.iter_mut().zip(forms) {
            if let Some(form) = form {
                *o = form.value();
            }
        }
    }
    out
}

/// `Model::work_out` of one chunk of operating points, a lane per point: what `need` asks for, the rest NaN.
#[inline(always)]
fn chunk(m: &Model, x: &Inputs, need: &Needs) -> OutputLanes<Lanes> {
    let nan = Lanes::NAN;
    let pt = equations::prepare(m, x);
    let cz0 = equations::pressure_stiffness(m, &pt);
    let (omega, re) = if need.omega {
        equations::rolling_radius(m, &pt, cz0, x.omega)
    } else {
        (nan, nan)
    };
    let mut z = if m.opts.turn_slip && (need.long || need.lat) {
        equations::spin(m, &pt, omega)
    } else {
        Zeta::none()
    };
    let long_curve = if need.long {
        Some(equations::longitudinal_curve(m, &pt, &z))
    } else {
        None
    };
    // F_y0 at gamma* = 0 for M_z, where it is not F_y0: with every zeta 1 in the book's F'_y (4.E74), with the spin
    // factors kept in MF-Tyre's (docs/mf-tyre-forms.md#fy-prime), for mu_y alone in MF 5.2's (docs/outputs.md#mf52)
    let flat_zeta = if m.forms.book_fy_prime && !m.forms.mz_52 {
        Zeta::none()
    } else {
        z
    };
    let upright = equations::upright(&pt).all();
    let same = upright && !(m.forms.book_fy_prime && !m.forms.mz_52 && m.opts.turn_slip);
    let flat_needed = need.torque && !same;
    // MF 5.2 takes only mu_y of the flat curve, which needs neither K_y_alpha nor the sine form
    let flat_sine_needed = flat_needed && !m.forms.mz_52;
    let (kya, kya_flat) = if flat_sine_needed {
        equations::cornering_stiffnesses(m, &pt, z.z3, flat_zeta.z3)
    } else if need.lat {
        (
            equations::cornering_stiffness(m, &pt, pt.gamma_s, z.z3),
            nan,
        )
    } else {
        (nan, nan)
    };
    let lat_curve = if need.lat {
        Some(equations::lateral_curve(m, &pt, false, &z, kya))
    } else {
        None
    };
    let flat_curve = if flat_needed {
        Some(equations::lateral_curve(m, &pt, true, &flat_zeta, kya_flat))
    } else {
        None
    };
    let kappa_curve = if need.fy {
        Some(equations::s_vy_kappa_curve(m, &pt))
    } else {
        None
    };
    let [long_sine, lat_sine, flat_sine, kappa_sine] = sine_values([
        long_curve.as_ref().map(|c| &c.curve),
        lat_curve.as_ref().map(|c| &c.curve),
        flat_curve
            .as_ref()
            .filter(|_| flat_sine_needed)
            .map(|c| &c.curve),
        kappa_curve.as_ref(),
    ]);
    let long = match &long_curve {
        Some(c) => equations::longitudinal_pure(m, &pt, c, long_sine),
        None => equations::PureLongitudinal::NAN,
    };
    let lat = match &lat_curve {
        Some(c) => equations::lateral_pure(m, &pt, c, lat_sine),
        None => equations::PureLateral::NAN,
    };
    let flat = match &flat_curve {
        Some(c) => equations::lateral_pure(m, &pt, c, flat_sine),
        None => lat,
    };
    let (gxa, gyk) = match (need.fx, need.fy) {
        (true, true) => equations::weightings(
            &equations::g_x_alpha(m, &pt),
            &equations::g_y_kappa(m, &pt, pt.gamma_s),
        ),
        (true, false) => (equations::weighting(&equations::g_x_alpha(m, &pt)), nan),
        (false, true) => (
            nan,
            equations::weighting(&equations::g_y_kappa(m, &pt, pt.gamma_s)),
        ),
        (false, false) => (nan, nan),
    };
    let fx = if need.fx {
        gxa * long.fx0 // (4.E50)
    } else {
        nan
    };
    let fy = if need.fy {
        gyk * lat.fy0 + equations::s_vy_kappa(m, &pt, lat.muy, &z, kappa_sine) // (4.E58)
    } else {
        nan
    };
    let torque = if need.torque {
        let fy_prime = if m.forms.mz_52 {
            // MF 5.2: F_y less its kappa-induced part, that part with mu_y at zero camber and no spin
            // (docs/outputs.md#mf52)
            fy - equations::s_vy_kappa(m, &pt, flat.muy, &Zeta::none(), kappa_sine)
        } else if m.forms.book_fy_prime {
            // (4.E74): G_y_kappa and F_y0 with gamma = phi_t = 0, where every zeta is 1
            equations::weighting(&equations::g_y_kappa(m, &pt, Lanes::splat(0.0))) * flat.fy0
        } else {
            // G_y_kappa at the actual camber, F_y0 at gamma* = 0 with the spin factors kept
            // (docs/mf-tyre-forms.md#fy-prime)
            gyk * flat.fy0
        };
        if m.opts.turn_slip {
            equations::spin_moment(m, &pt, &mut z, lat.muy, gyk);
        }
        equations::aligning(m, &pt, &z, &lat, fy_prime, long.kxk, fx, fy)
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
    let (rho, rl, cz) = if !need.vertical {
        (nan, nan, nan)
    } else if m.forms.vertical_62 {
        equations::loaded_radius_62(m, &pt, omega, fx, fy)
    } else {
        equations::deflection(m, &pt, omega, fx, fy)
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
        equations::relaxation_lengths(m, &pt, long.kxk, lat.kya, cx, cy)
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
