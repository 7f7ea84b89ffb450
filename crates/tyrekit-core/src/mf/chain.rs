//! The chain of the equations from the inputs to the outputs (docs/outputs.md#selection), over the lanes of
//! `super::simd`: one source, compiled over one f64 for `Model::evaluate` (`point`) and over the lanes of each
//! vector implementation for the batch kernel (`lanes`), as the equations it calls (docs/simd.md#design).

use super::equations::{self, Inputs, Zeta};
use super::simd::prelude::*;
use super::simd::OVERLAP;
use crate::mf::model::Model;
use crate::mf::point::Needs;
use crate::mf::{OutputLanes, Outputs};

/// The values of the sine forms `forms`, NaN where there is none: over lanes, those of two or more as one bundle
/// (docs/simd.md#bundles), the missing members standing in for by a present one; for one point, each alone.
#[inline(always)]
fn sine_values(forms: [Option<&equations::Sine>; 4]) -> [Lanes; 4] {
    let mut out = [Lanes::NAN; 4];
    let mut present = forms.iter().flatten();
    let (Some(&first), more) = (present.next(), present.next().is_some()) else {
        return out;
    };
    if more && OVERLAP {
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

/// The outputs of operating points `x`, a lane per point: what `need` asks for and what that is built from, the
/// rest NaN.
#[inline(always)]
pub(in crate::mf) fn chunk(m: &Model, x: &Inputs, need: &Needs) -> OutputLanes<Lanes> {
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
