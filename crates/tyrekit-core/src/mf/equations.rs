//! The equations of the Magic Formula model (Pacejka 2012, section 4.3, (4.E1)-(4.E78) with turn slip (4.75)-(4.106)
//! and ply-steer and conicity (4.118)-(4.121)) and of the outputs MF-Tyre adds (docs/outputs.md), written once over
//! the lanes of `super::simd` (docs/simd.md#design): one source, compiled over one f64 for `Model::evaluate`
//! (`crate::simd::scalar`, `point`) and over the lanes of each vector implementation for the batch kernel
//! (`lanes`). Branches on a point's value are masks and selects, what only some points need is behind
//! `Mask::any`; branches on the model (`Forms`, `Options`) stay branches. The turn-slip factors zeta are values
//! too, every one 1 without turn slip (docs/errata.md#zeta-off), where a product with them is exact. Over one f64
//! every value is the f64 evaluation of the equation as written; over lanes each lane rounds alike except in the
//! transcendental functions (docs/simd.md#accuracy).

use super::simd::math::{self, acos, atan, cbrt, cos, exp, hypot, pow, sin, tan};
use super::simd::prelude::*;
use super::simd::quads::math as quads_math;
use super::simd::{bundle, pairs, OVERLAP};
use crate::mf::model::Model;
use crate::mf::variant::{CamberInput, SlipAngleInput};
use crate::mf::EPS;
use crate::params::Params;
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI};

/// epsilon_r of (4.98) and (4.104). MF-Tyre leaves it out and so divides 0 by 0 at phi_t = 0 and at zero load
/// (docs/mfeval.md#turn-slip-guards); the guard of Pacejka (2012) keeps those points finite.
const EPS_R: f64 = 1e-6;
/// Floor of the spin moment M_z_phi_inf where MF-Tyre finds it negative (docs/mf-tyre-forms.md#spin-moment).
const MZ_PHI_INF_FLOOR: f64 = 1e-6;
/// Deflection reported at zero load, so that the secant stiffness is 0 (docs/inputs-and-limits.md#zero-load) [m].
const RHO_AT_ZERO_LOAD: f64 = 1e-6;
/// Tolerance of the effective-rolling-radius iteration [m] (docs/outputs.md#rolling-radius).
const RE_TOL: f64 = 1e-9;
/// Cap on that iteration; it converges in a handful of steps for any physical Q_V1.
const RE_MAX_ITER: usize = 100;
/// Steps of the downward scan for the MF 6.2 loaded radius (each a quarter of the linear deflection).
const RL_SCAN_STEPS: usize = 400;
/// Refinement steps of the MF 6.2 loaded radius (converges to rounding in far fewer).
const RL_REFINE_STEPS: usize = 100;

/// The inputs, a lane per operating point (finite numbers; units as in `Input`).
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct Inputs {
    pub fz: Lanes,
    pub kappa: Lanes,
    pub alpha: Lanes,
    pub gamma: Lanes,
    pub phit: Lanes,
    pub vx: Lanes,
    pub p: Lanes,
    pub omega: Option<Lanes>,
}

/// The operating points after limit checks and low-speed processing, with the quantities of (4.E1)-(4.E8).
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct Point {
    /// Input load after lift-off, F_z^u = max(F_z, 0) [N]; used by R_e, contact patch and M_y.
    pub fz_raw: Lanes,
    /// Load of the force equations: F_z^u, capped at FZMAX with limit checks [N].
    pub fz: Lanes,
    /// Load of the moment peaks D_t, D_r and of the deflection: F_z, raised to FZMIN with limit checks
    /// (0 at lift-off) [N] (docs/inputs-and-limits.md#loads).
    pub fz_floor: Lanes,
    /// Longitudinal slip as input [-] (wheel speed estimate, M_y).
    pub kappa_in: Lanes,
    /// Longitudinal slip after low-speed scaling, before clipping [-] (output 7).
    pub kappa_out: Lanes,
    /// Longitudinal slip of the force equations [-].
    pub kappa: Lanes,
    /// Inclination angle of the force equations [rad].
    pub gamma: Lanes,
    /// Turn slip after processing [1/m].
    pub phit: Lanes,
    /// Forward speed [m/s].
    pub vx: Lanes,
    /// Inflation pressure of the equations [Pa].
    pub p: Lanes,
    /// Low-speed factor w_s (docs/inputs-and-limits.md#low-speed); 1 above VXLOW or without limit checks.
    pub ws: Lanes,
    /// tan(alpha) of the processed slip angle [-].
    pub tan_alpha: Lanes,
    /// F'_zo (4.E1) [N].
    pub fz0_adapted: f64,
    /// df_z (4.E2a) [-].
    pub dfz: Lanes,
    /// dp_i (4.E2b) [-].
    pub dpi: Lanes,
    /// alpha* (4.E3) [-].
    pub alpha_s: Lanes,
    /// gamma* (4.E4) [-].
    pub gamma_s: Lanes,
    /// The camber of the shifts (4.E27), (4.E28), (4.E47): gamma*, or gamma*_eff = sin(gamma + gamma_con) (4.119)
    /// in the effective ply-steer and conicity formulation [-].
    pub gamma_shift: Lanes,
    /// cos'alpha (4.E6) [-].
    pub cos_prime_alpha: Lanes,
    /// lambda*_mux, lambda*_muy (4.E7).
    pub lmux_star: Lanes,
    pub lmuy_star: Lanes,
    /// lambda'_mux, lambda'_muy (4.E8).
    pub lmux_prime: Lanes,
    pub lmuy_prime: Lanes,
}

/// `$trig`[C arctan{Bx - E(Bx - arctan Bx)}] with the functions of the vector math module `$math`, over its lanes
/// or bundles: the one source of the sine form (4.49) without D and the cosine form (4.58), alone and bundled
/// (docs/simd.md#bundles).
macro_rules! magic_formula {
    ($math:ident::$trig:ident, $b:expr, $c:expr, $e:expr, $x:expr) => {{
        let bx = $b * $x;
        $math::$trig($c * $math::atan(bx - $e * (bx - $math::atan(bx)))) // (4.49), (4.58)
    }};
}

/// The sine form D sin[C arctan{Bx - E(Bx - arctan Bx)}] (4.49), as `curve::sine`.
#[inline(always)]
fn sine(b: Lanes, c: f64, d: Lanes, e: Lanes, x: Lanes) -> Lanes {
    d * magic_formula!(math::sin, b, c, e, x) // (4.49)
}

/// The arguments of a [`sine`] form: B, C, D, E and x.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct Sine {
    b: Lanes,
    c: f64,
    d: Lanes,
    e: Lanes,
    x: Lanes,
}

impl Sine {
    /// The form's value, [`sine`].
    #[inline(always)]
    pub fn value(&self) -> Lanes {
        sine(self.b, self.c, self.d, self.e, self.x)
    }
}

/// The values of four [`Sine`] forms, as one bundle (docs/simd.md#bundles): each member's bits are those of
/// [`Sine::value`].
#[inline(always)]
pub(in crate::mf) fn sines(s: [&Sine; 4]) -> [Lanes; 4] {
    let b = bundle::Lanes([s[0].b, s[1].b, s[2].b, s[3].b]);
    let c = bundle::Lanes([
        Lanes::splat(s[0].c),
        Lanes::splat(s[1].c),
        Lanes::splat(s[2].c),
        Lanes::splat(s[3].c),
    ]);
    let d = bundle::Lanes([s[0].d, s[1].d, s[2].d, s[3].d]);
    let e = bundle::Lanes([s[0].e, s[1].e, s[2].e, s[3].e]);
    let x = bundle::Lanes([s[0].x, s[1].x, s[2].x, s[3].x]);
    (d * magic_formula!(quads_math::sin, b, c, e, x)).0 // (4.49)
}

/// cos[C arctan{Bx - E(Bx - arctan Bx)}], the cosine form (4.58) with D = 1, as `curve::cosine`.
#[inline(always)]
fn cosine_shape(b: Lanes, c: f64, e: Lanes, x: Lanes) -> Lanes {
    magic_formula!(math::cos, b, c, e, x) // (4.58)
}

/// cos(arctan x) = 1/sqrt(1 + x^2): the factor of (4.E54), (4.E62), (4.E67) without two transcendentals, as
/// `curve::cos_atan`.
#[inline(always)]
fn cos_atan(x: Lanes) -> Lanes {
    1.0 / (1.0 + x * x).sqrt()
}

/// The arguments of a weighting function (4.64), (4.66), (4.67): B, C, E, the shift S_H and the slip x.
#[derive(Clone, Copy)]
pub(in crate::mf) struct Weighting {
    b: Lanes,
    c: f64,
    e: Lanes,
    sh: Lanes,
    x: Lanes,
}

/// The weighting function (4.64), (4.66), (4.67), as `curve::weighting`.
#[inline(always)]
pub(in crate::mf) fn weighting(w: &Weighting) -> Lanes {
    cosine_shape(w.b, w.c, w.e, w.x + w.sh) / cosine_shape(w.b, w.c, w.e, w.sh) // (4.64), (4.66), (4.67)
}

/// [`weighting`] of `u` and of `v`, their four cosine forms as one bundle (docs/simd.md#bundles).
#[inline(always)]
pub(in crate::mf) fn weightings(u: &Weighting, v: &Weighting) -> (Lanes, Lanes) {
    let b = bundle::Lanes([u.b, u.b, v.b, v.b]);
    let c = bundle::Lanes([
        Lanes::splat(u.c),
        Lanes::splat(u.c),
        Lanes::splat(v.c),
        Lanes::splat(v.c),
    ]);
    let e = bundle::Lanes([u.e, u.e, v.e, v.e]);
    let x = bundle::Lanes([u.x + u.sh, u.sh, v.x + v.sh, v.sh]);
    let y = magic_formula!(quads_math::cos, b, c, e, x).0; // (4.58)
    (y[0] / y[1], y[2] / y[3]) // (4.64), (4.66), (4.67)
}

/// Process the inputs (docs/inputs-and-limits.md#order) and work out (4.E1)-(4.E8).
#[inline(always)]
pub(in crate::mf) fn prepare(m: &Model, x: &Inputs) -> Point {
    let p = &m.p;
    let fz_raw = x.fz.max(0.0);
    let vx = x.vx;
    let mut kappa = x.kappa;
    let mut alpha = x.alpha;
    let mut gamma = x.gamma;
    let mut phit = x.phit;
    let mut pressure = x.p;
    let mut fz = fz_raw;
    let mut fz_floor = fz_raw;
    let mut ws = Lanes::splat(1.0);
    let tan_alpha_in = tan(x.alpha);
    if m.opts.limits {
        let turning = phit.ne(0.0);
        if turning.any() {
            // MFeval's empirical turn-slip projection, docs/inputs-and-limits.md#order
            phit = turning.select(phit * cos(x.alpha), phit);
        }
        let low = vx.abs().le(p.VXLOW);
        if low.any() {
            ws = low.select(0.5 * (1.0 - cos(PI * vx / p.VXLOW)), ws); // docs/inputs-and-limits.md#low-speed
            let r = vx.abs() / p.VXLOW;
            kappa = low.select(kappa * r, kappa);
            phit = low.select(phit * r, phit);
        }
        phit = vx.lt(0.0).select(-phit, phit);
        let slip_speed = vx.abs() + (vx * tan_alpha_in).abs();
        alpha = slip_speed
            .lt(p.VXLOW)
            .select(alpha * (slip_speed / p.VXLOW), alpha);
        alpha = alpha.clamp(p.ALPMIN, p.ALPMAX);
        gamma = gamma.clamp(p.CAMMIN, p.CAMMAX);
        fz = fz_raw.min(p.FZMAX);
        fz_floor = fz_raw.gt(0.0).select(fz.max(p.FZMIN), 0.0);
        pressure = pressure.clamp(p.PRESMIN, p.PRESMAX);
    }
    let kappa_out = kappa;
    if m.opts.limits {
        kappa = kappa.clamp(p.KPUMIN, p.KPUMAX);
    }

    let fz0_adapted = p.LFZO * p.FNOMIN; // (4.E1)
    let dfz = (fz - fz0_adapted) / fz0_adapted; // (4.E2a)
    let dpi = (pressure - p.NOMPRES) / p.NOMPRES; // (4.E2b)
    let clipped = alpha.ne(x.alpha);
    let tan_alpha = if clipped.any() {
        clipped.select(tan(alpha), tan_alpha_in)
    } else {
        tan_alpha_in
    };
    let (ply, con) = m
        .ply
        .map_or((0.0, 0.0), |e| (e.eq.alpha_ply, e.eq.gamma_con));
    let alpha_s = match m.opts.slip_angle {
        SlipAngleInput::Angle => alpha + ply * vx.sgn(), // ply-steer reverses with the rolling direction (4.118)
        SlipAngleInput::Tangent if m.forms.book_reverse => (tan_alpha + ply) * vx.sgn(), // (4.E3), (4.118)
        // MF-Tyre's F_y0 sign change for V_x < 0 already reverses the ply-steer term (docs/mf-tyre-forms.md#reverse)
        SlipAngleInput::Tangent => tan_alpha * vx.sgn() + ply,
    };
    let (gamma_s, gamma_shift) = match m.opts.camber {
        CamberInput::Angle => (gamma, gamma + con),
        CamberInput::Sine => (sin(gamma), sin(gamma + con)), // (4.E4), (4.119)
    };
    // Slip and contact-centre velocities, ISO-W: V_sx = -kappa |V_x|, V_sy = tan(alpha) |V_x| (docs/errata.md#eq-4e3).
    let vsx = -kappa * vx.abs();
    let vsy = tan_alpha * vx.abs();
    let vs = (vsx * vsx + vsy * vsy).sqrt();
    let vc = (vx * vx + vsy * vsy).sqrt();
    let f = &m.forms;
    let cos_prime_alpha = vx / (vc + f.eps_v * vc.sgn_plus()); // (4.E6), (4.E6a)
    let lmuv = if f.use_lmuv { p.LMUV } else { 0.0 }; // docs/mf-tyre-forms.md#lambda-muv
    let lmux_star = p.LMUX / (1.0 + lmuv * vs / p.LONGVL); // (4.E7)
    let lmuy_star = p.LMUY / (1.0 + lmuv * vs / p.LONGVL); // (4.E7)
    Point {
        fz_raw,
        fz,
        fz_floor,
        kappa_in: x.kappa,
        kappa_out,
        kappa,
        gamma,
        phit,
        vx,
        p: pressure,
        ws,
        tan_alpha,
        fz0_adapted,
        dfz,
        dpi,
        alpha_s,
        gamma_s,
        gamma_shift,
        cos_prime_alpha,
        lmux_star,
        lmuy_star,
        lmux_prime: degressive(f.a_mu, lmux_star),
        lmuy_prime: degressive(f.a_mu, lmuy_star),
    }
}

/// The degressive friction scaling lambda'_mu of lambda*_mu, (4.E8).
#[inline(always)]
fn degressive(a_mu: f64, l: Lanes) -> Lanes {
    a_mu * l / (1.0 + (a_mu - 1.0) * l) // (4.E8)
}

/// Vertical stiffness at nominal load corrected for pressure, C_z = VERTICAL_STIFFNESS (1 + PFZ1 dp_i) [N/m].
#[inline(always)]
pub(in crate::mf) fn pressure_stiffness(m: &Model, pt: &Point) -> Lanes {
    m.p.VERTICAL_STIFFNESS * (1.0 + m.p.PFZ1 * pt.dpi)
}

/// Free-spinning radius R_Omega = R_o (q_re0 + q_V1 (Omega R_o / V_o)^2) [m] (Besselink et al. 2010 eq. 1).
#[inline(always)]
pub(in crate::mf) fn free_radius(m: &Model, omega: Lanes) -> Lanes {
    let p = &m.p;
    let w = omega * p.UNLOADED_RADIUS / p.LONGVL;
    p.UNLOADED_RADIUS * (p.Q_RE0 + p.Q_V1 * w * w)
}

/// Wheel spin rate and effective rolling radius (omega, R_e) [rad/s, m] (docs/outputs.md#rolling-radius).
///
/// With `omega` given, R_e is evaluated once; otherwise the rolling speed R_e omega = V_x + kappa |V_x| (from
/// (4.E5) with V_sx = V_x - R_e omega) is iterated on R_e until R_e changes by less than [`RE_TOL`], converged for
/// each point alone (docs/mfeval.md#omega-per-point): a lane that has converged stays put while the others go on.
/// MFeval's (1 + kappa) V_x is the same for V_x >= 0 and wrong backwards (docs/mfeval.md#omega-backwards).
#[inline(always)]
pub(in crate::mf) fn rolling_radius(
    m: &Model,
    pt: &Point,
    cz: Lanes,
    omega: Option<Lanes>,
) -> (Lanes, Lanes) {
    let p = &m.p;
    let fz_n = pt.fz_raw / p.FNOMIN;
    let compression = (p.FNOMIN / cz) * (p.DREFF * atan(p.BREFF * fz_n) + p.FREFF * fz_n);
    if let Some(w) = omega {
        return (w, free_radius(m, w) - compression);
    }
    let mut re = Lanes::splat(0.965 * p.UNLOADED_RADIUS);
    let mut re_prev = Lanes::splat(p.UNLOADED_RADIUS);
    let rolling_speed = (1.0 + pt.kappa_in * pt.vx.sgn()) * pt.vx;
    let mut w = rolling_speed / re;
    for _ in 0..RE_MAX_ITER {
        let going = !(re_prev - re).abs().le(RE_TOL);
        if !going.any() {
            break;
        }
        re_prev = going.select(re, re_prev);
        w = going.select(rolling_speed / re, w);
        re = going.select(free_radius(m, w) - compression, re);
    }
    (w, re)
}

/// The turn-slip factors zeta_0 ... zeta_8 that section 4.3.3 substitutes into (4.E9)-(4.E78), with the spin
/// quantities they are built from. Without turn slip every zeta is 1 (text below 4.E6a, docs/errata.md#zeta-off).
/// With it, [`spin`] works out the factors that depend on the spin alone before the forces, and [`spin_moment`]
/// the two (zeta_7, zeta_8) that need the side force's mu_y and G_y_kappa.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct Zeta {
    pub z0: Lanes,
    pub z1: Lanes,
    pub z2: Lanes,
    pub z3: Lanes,
    pub z5: Lanes,
    pub z6: Lanes,
    pub z7: Lanes,
    pub z8: Lanes,
    /// Side-force shift by spin S_Hy_phi (4.80) [-]; zeta_4 (4.84) follows from it in each F_y0 evaluation.
    pub s_hy_phi: Lanes,
    /// Spin phi (4.76) [1/m].
    pub phi: Lanes,
    /// Camber reduction factor epsilon_gamma (4.90) [-].
    pub eps_gamma: Lanes,
}

impl Zeta {
    /// No spin: every zeta is 1.
    #[inline(always)]
    pub fn none() -> Zeta {
        let one = Lanes::splat(1.0);
        let zero = Lanes::splat(0.0);
        Zeta {
            z0: one,
            z1: one,
            z2: one,
            z3: one,
            z5: one,
            z6: one,
            z7: one,
            z8: one,
            s_hy_phi: zero,
            phi: zero,
            eps_gamma: zero,
        }
    }
}

/// The spin factors zeta_0 ... zeta_6 and S_Hy_phi at wheel speed `omega` [rad/s], (4.75)-(4.91), (4.102),
/// (4.105), (4.106) (zeta_7 = zeta_8 = 1 until [`spin_moment`]).
#[inline(always)]
pub(in crate::mf) fn spin(m: &Model, pt: &Point, omega: Lanes) -> Zeta {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let dfz = pt.dfz;
    let eps_gamma = p.PECP1 * (1.0 + p.PECP2 * dfz); // (4.90)
    let lateral_speed = pt.vx * pt.tan_alpha;
    let vc = hypot(pt.vx, lateral_speed);
    let vc_prime = if m.forms.book_spin_speed {
        vc + m.forms.eps_v // (4.E6a)
    } else {
        // MF-Tyre below VXLOW (docs/mf-tyre-forms.md#spin-speed)
        pt.vx
            .abs()
            .lt(p.VXLOW)
            .select(p.VXLOW * pt.vx.sgn_plus(), vc)
    };
    // (4.76) in ISO-W: the book's z axis points down, so the spin changes sign (docs/errata.md#eq-4-76).
    let phi = -pt.phit - (1.0 - eps_gamma) * omega * sin(pt.gamma) / vc_prime;
    let r_phi = r0 * phi;

    let b_x_phi = p.PDXP1 * (1.0 + p.PDXP2 * dfz) * cos_atan(p.PDXP3 * pt.kappa); // (4.106)
    let z1 = cos_atan(b_x_phi * r_phi); // (4.105)
    let b_y_phi = p.PDYP1 * (1.0 + p.PDYP2 * dfz) * cos_atan(p.PDYP3 * pt.tan_alpha); // (4.78)
    let r_phi_abs = r_phi.abs();
    let z2 = cos_atan(b_y_phi * (r_phi_abs + p.PDYP4 * r_phi_abs.sqrt())); // (4.77), docs/errata.md#eq-4-77
    let z3 = cos_atan(p.PKYP1 * r_phi * r_phi); // (4.79)

    let c_hy_phi = p.PHYP1; // (4.85)
    let d_hy_phi = (p.PHYP2 + p.PHYP3 * dfz) * pt.vx.sgn(); // (4.86)
    let e_hy_phi = if m.opts.limits {
        p.PHYP4.min(1.0) // (<= 1) of (4.87)
    } else {
        p.PHYP4 // (4.87)
    };
    // K_y_alpha0 with zeta_3 (docs/errata.md#eq-4-88)
    let kya0 = cornering_stiffness(m, pt, Lanes::splat(0.0), z3);
    let kya0_prime = kya0 + EPS * kya0.sgn_plus(); // (4.E39)
    let ky_r_phi0 = camber_stiffness(m, pt) / (1.0 - eps_gamma); // (4.89)
    let b_hy_phi = ky_r_phi0 / (c_hy_phi * d_hy_phi * kya0_prime); // (4.88)
    let s_hy_phi = d_hy_phi.eq(0.0).select(
        0.0, // standing still: the shift's amplitude is 0 (MF-Tyre divides by it, docs/mfeval.md#turn-slip-guards)
        sine(b_hy_phi, c_hy_phi, d_hy_phi, Lanes::splat(e_hy_phi), r_phi) * pt.vx.sgn(), // (4.80)
    );
    let one = Lanes::splat(1.0);
    Zeta {
        z0: Lanes::splat(0.0), // (4.83)
        z1,
        z2,
        z3,
        z5: cos_atan(p.QDTP1 * r_phi), // (4.91)
        z6: cos_atan(p.QBRP1 * r_phi), // (4.102)
        z7: one,
        z8: one,
        s_hy_phi,
        phi,
        eps_gamma,
    }
}

/// Set zeta_7 (4.104) and zeta_8 (4.92) from the spin moment, with mu_y of F_y0 (4.E23) and G_y_kappa (4.E59).
#[inline(always)]
pub(in crate::mf) fn spin_moment(
    m: &Model,
    pt: &Point,
    z: &mut Zeta,
    muy: Lanes,
    g_y_kappa: Lanes,
) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz = pt.fz_floor;
    let forms = &m.forms;
    let mut mz_phi_inf = p.QCRP1 * r0 * fz * (fz / pt.fz0_adapted).sqrt() * p.LMP; // (4.95)
    if forms.book_spin_moment {
        mz_phi_inf *= muy;
    } else {
        // MF-Tyre: |mu_y|, and a floor for a negative result (docs/mf-tyre-forms.md#spin-moment)
        mz_phi_inf *= muy.abs();
        mz_phi_inf = mz_phi_inf.lt(0.0).select(MZ_PHI_INF_FLOOR, mz_phi_inf);
    }
    let c_dr_phi = p.QDRP1; // (4.96)
    let d_dr_phi = mz_phi_inf / (FRAC_PI_2 * c_dr_phi).sin(); // (4.94)
    let kz_gamma_r0 = fz
        * r0
        * (p.QDZ8 + p.QDZ9 * pt.dfz + (p.QDZ10 + p.QDZ11 * pt.dfz) * pt.gamma.abs())
        * p.LKZC; // (4.99) as printed: MFeval's form of it is a defect that makes M_z infinite at F_z = F_zo
                  // (docs/mfeval.md#kzgr0)
    let denominator = c_dr_phi * d_dr_phi * (1.0 - z.eps_gamma);
    let b_dr_phi = kz_gamma_r0 / (denominator + EPS_R * denominator.sgn_plus()); // (4.98)
    let d_r_phi = if forms.book_spin_moment {
        let e_dr_phi = if m.opts.limits {
            p.QDRP2.min(1.0)
        } else {
            p.QDRP2
        }; // (4.97)
        sine(
            b_dr_phi,
            c_dr_phi,
            d_dr_phi,
            Lanes::splat(e_dr_phi),
            r0 * z.phi,
        ) // (4.93)
    } else {
        // MF-Tyre: turn slip, no E (docs/mf-tyre-forms.md#spin-moment)
        sine(
            b_dr_phi,
            c_dr_phi,
            d_dr_phi,
            Lanes::splat(0.0),
            r0 * pt.phit,
        )
    };
    // (4.103)
    let mz_phi_90 = mz_phi_inf * FRAC_2_PI * atan(p.QCRP2 * r0 * pt.phit.abs()) * g_y_kappa;
    // (4.104); Pacejka (2012) asks the argument to stay below 1: held there (MF-Tyre goes complex,
    // docs/mfeval.md#turn-slip-guards).
    let ratio = (mz_phi_90 / (d_r_phi.abs() + EPS_R)).clamp(-1.0, 1.0);
    z.z7 = FRAC_2_PI * acos(ratio);
    z.z8 = 1.0 + d_r_phi; // (4.92)
}

/// Pure longitudinal slip results.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct PureLongitudinal {
    /// F_x0 (4.E9) [N].
    pub fx0: Lanes,
    /// mu_x (4.E13) [-], 0 at zero load.
    pub mux: Lanes,
    /// K_x_kappa (4.E15) [N].
    pub kxk: Lanes,
}

impl PureLongitudinal {
    /// Not worked out: the outputs asked for do not need it (docs/outputs.md#selection).
    pub const NAN: PureLongitudinal = PureLongitudinal {
        fx0: Lanes::NAN,
        mux: Lanes::NAN,
        kxk: Lanes::NAN,
    };
}

/// F_x0 up to its sine form: the form (4.E10)-(4.E16) of (4.E9), and what the rest takes.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct LongitudinalCurve {
    pub curve: Sine,
    svx: Lanes,
    mux: Lanes,
    kxk: Lanes,
}

/// Pure longitudinal slip up to the sine form of F_x0, (4.E10)-(4.E18).
#[inline(always)]
pub(in crate::mf) fn longitudinal_curve(m: &Model, pt: &Point, z: &Zeta) -> LongitudinalCurve {
    let p = &m.p;
    let (fz, dfz, dpi) = (pt.fz, pt.dfz, pt.dpi);
    let cx = p.PCX1 * p.LCX; // (4.E11)
    let mux = fz.eq(0.0).select(
        0.0, // docs/inputs-and-limits.md#zero-load
        (p.PDX1 + p.PDX2 * dfz)
            * (1.0 + p.PPX3 * dpi + p.PPX4 * dpi * dpi)
            * (1.0 - p.PDX3 * pt.gamma * pt.gamma)
            * pt.lmux_star, // (4.E13), docs/mf-tyre-forms.md#camber-symbol
    );
    let dx = mux * fz * z.z1; // (4.E12)
    let kxk = fz
        * (p.PKX1 + p.PKX2 * dfz)
        * exp(p.PKX3 * dfz)
        * (1.0 + p.PPX1 * dpi + p.PPX2 * dpi * dpi)
        * p.LKX; // (4.E15)
    let bx = kxk / (cx * dx + EPS * dx.sgn_plus()); // (4.E16), docs/inputs-and-limits.md#epsilon
    let shx = (p.PHX1 + p.PHX2 * dfz) * p.LHX * pt.ws; // (4.E17), docs/inputs-and-limits.md#low-speed
    let svx = fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * pt.lmux_prime * z.z1 * pt.ws; // (4.E18)
    let kappa_x = pt.kappa + shx; // (4.E10)
    let mut ex =
        (p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz * dfz) * (1.0 - p.PEX4 * kappa_x.sgn()) * p.LEX; // (4.E14)
    if m.opts.limits {
        ex = ex.min(1.0); // (<= 1) of (4.E14), enforced with limit checks (docs/mf-tyre-forms.md#agree)
    }
    LongitudinalCurve {
        curve: Sine {
            b: bx,
            c: cx,
            d: dx,
            e: ex,
            x: kappa_x,
        },
        svx,
        mux,
        kxk,
    }
}

/// Pure longitudinal slip from its curve `c` and the value `sine` of its sine form, (4.E9).
#[inline(always)]
pub(in crate::mf) fn longitudinal_pure(
    m: &Model,
    pt: &Point,
    c: &LongitudinalCurve,
    sine: Lanes,
) -> PureLongitudinal {
    let mut fx0 = sine + c.svx; // (4.E9)
    if !m.forms.book_reverse {
        fx0 = pt.vx.lt(0.0).select(-fx0, fx0); // MF-Tyre backward running (docs/mf-tyre-forms.md#reverse)
    }
    PureLongitudinal {
        fx0,
        mux: c.mux,
        kxk: c.kxk,
    }
}

/// The weighting G_x_alpha of the longitudinal force under side slip, (4.E51)-(4.E57).
#[inline(always)]
pub(in crate::mf) fn g_x_alpha(m: &Model, pt: &Point) -> Weighting {
    let p = &m.p;
    let c = p.RCX1; // (4.E55)
    let mut e = p.REX1 + p.REX2 * pt.dfz; // (4.E56)
    if m.opts.limits {
        e = e.min(1.0); // (<= 1) of (4.E56)
    }
    let shxa = Lanes::splat(p.RHX1); // (4.E57)
    let b = (p.RBX1 + p.RBX3 * pt.gamma_s * pt.gamma_s) * cos_atan(p.RBX2 * pt.kappa) * p.LXAL; // (4.E54)
    Weighting {
        b,
        c,
        e,
        sh: shxa,
        x: pt.alpha_s,
    } // (4.E51)-(4.E53)
}

/// Pure side-slip results at one gamma*.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct PureLateral {
    /// F_y0 (4.E19) [N].
    pub fy0: Lanes,
    /// mu_y (4.E23) [-], 0 at zero load.
    pub muy: Lanes,
    /// K_y_alpha (4.E25) [N/rad].
    pub kya: Lanes,
    /// B_y (4.E26), C_y (4.E21).
    pub by: Lanes,
    pub cy: f64,
    /// S_Hy (4.E27) [-], S_Vy (4.E29) [N].
    pub shy: Lanes,
    pub svy: Lanes,
}

impl PureLateral {
    /// Not worked out: the outputs asked for do not need it (docs/outputs.md#selection).
    pub const NAN: PureLateral = PureLateral {
        fy0: Lanes::NAN,
        muy: Lanes::NAN,
        kya: Lanes::NAN,
        by: Lanes::NAN,
        cy: f64::NAN,
        shy: Lanes::NAN,
        svy: Lanes::NAN,
    };
}

/// The argument of the arctangent in the cornering stiffness at camber `gamma_s` (4.E25).
#[inline(always)]
fn cornering_load(m: &Model, pt: &Point, gamma_s: Lanes) -> Lanes {
    let p = &m.p;
    (pt.fz / pt.fz0_adapted) / ((p.PKY2 + p.PKY5 * gamma_s * gamma_s) * (1.0 + p.PPY2 * pt.dpi))
    // (4.E25)
}

/// The cornering stiffness K_y_alpha (4.E25) [N/rad] at camber `gamma_s` with the turn-slip reduction `zeta3`
/// (4.79), from the value `sine` of its sin(p_Ky4 arctan(...)).
#[inline(always)]
fn cornering_stiffness_of(
    m: &Model,
    pt: &Point,
    gamma_s: Lanes,
    zeta3: Lanes,
    sine: Lanes,
) -> Lanes {
    let p = &m.p;
    p.PKY1
        * pt.fz0_adapted
        * (1.0 + p.PPY1 * pt.dpi)
        * (1.0 - p.PKY3 * gamma_s.abs())
        * sine
        * zeta3
        * p.LKY // (4.E25)
}

/// The cornering stiffness K_y_alpha (4.E25) [N/rad] at camber `gamma_s` with the turn-slip reduction `zeta3`
/// (4.79).
#[inline(always)]
pub(in crate::mf) fn cornering_stiffness(
    m: &Model,
    pt: &Point,
    gamma_s: Lanes,
    zeta3: Lanes,
) -> Lanes {
    let sine = sin(m.p.PKY4 * atan(cornering_load(m, pt, gamma_s))); // (4.E25)
    cornering_stiffness_of(m, pt, gamma_s, zeta3, sine)
}

/// [`cornering_stiffness`] at the actual camber with `zeta3` and at gamma* = 0 with `zeta3_flat`, their sines of
/// arctangents as one bundle (docs/simd.md#bundles).
#[inline(always)]
pub(in crate::mf) fn cornering_stiffnesses(
    m: &Model,
    pt: &Point,
    zeta3: Lanes,
    zeta3_flat: Lanes,
) -> (Lanes, Lanes) {
    let zero = Lanes::splat(0.0);
    let load = bundle::Lanes([
        cornering_load(m, pt, pt.gamma_s),
        cornering_load(m, pt, zero),
    ]);
    let [sine, sine_flat] = pairs::math::sin(m.p.PKY4 * pairs::math::atan(load)).0; // (4.E25)
    (
        cornering_stiffness_of(m, pt, pt.gamma_s, zeta3, sine),
        cornering_stiffness_of(m, pt, zero, zeta3_flat, sine_flat),
    )
}

/// The camber stiffness K_y_gamma0 (4.E30) [N/rad].
#[inline(always)]
pub(in crate::mf) fn camber_stiffness(m: &Model, pt: &Point) -> Lanes {
    let p = &m.p;
    if m.forms.shift_52 {
        // MF 5.2 has no p_Ky6, p_Ky7: the camber stiffness follows from p_Hy3 and p_Vy3, p_Vy4 with a pressure-free
        // K_y_alpha0 scaled by lambda_Kygamma, as MFeval evaluates it (docs/outputs.md#mf52).
        let kya0 = p.PKY1
            * pt.fz0_adapted
            * sin(p.PKY4 * atan(pt.fz / (p.PKY2 * pt.fz0_adapted)))
            * p.LKYC;
        return (p.PHY3 * kya0 + pt.fz * (p.PVY3 + p.PVY4 * pt.dfz)) * p.LKYC;
    }
    pt.fz * (p.PKY6 + p.PKY7 * pt.dfz) * (1.0 + p.PPY5 * pt.dpi) * p.LKYC // (4.E30)
}

/// F_y0 up to its sine form: the form (4.E20)-(4.E26) of (4.E19), and what the rest takes.
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct LateralCurve {
    pub curve: Sine,
    /// F_y0 less its sine form: S_Vy, and the other fields of [`PureLateral`].
    pub rest: PureLateral,
}

/// Pure side slip up to the sine form of F_y0, (4.E20)-(4.E30) (MF 5.2's S_Hy with `shift_52`), at the actual
/// camber, or with gamma* = 0 (`flat`) for F'_y of (4.E74), with the cornering stiffness `kya` there
/// ([`cornering_stiffness`]).
#[inline(always)]
pub(in crate::mf) fn lateral_curve(
    m: &Model,
    pt: &Point,
    flat: bool,
    z: &Zeta,
    kya: Lanes,
) -> LateralCurve {
    let p = &m.p;
    let (fz, dfz, dpi) = (pt.fz, pt.dfz, pt.dpi);
    let (gamma_s, gamma_shift) = if flat {
        (Lanes::splat(0.0), Lanes::splat(0.0))
    } else {
        (pt.gamma_s, pt.gamma_shift)
    };
    let g2 = gamma_s * gamma_s;
    let svyg = fz * (p.PVY3 + p.PVY4 * dfz) * gamma_shift * p.LKYC * pt.lmuy_prime * z.z2; // (4.E28), (4.119)
    let kya_prime = kya + EPS * kya.sgn_plus(); // (4.E39)
    let zeta4 = 1.0 + z.s_hy_phi - (1.0 - z.z0) * svyg / kya_prime; // (4.84); 1 without turn slip (zeta_0 = 1)
    let camber_shift = if m.forms.shift_52 {
        p.PHY3 * gamma_shift * p.LKYC // MF 5.2 (docs/outputs.md#mf52)
    } else {
        // (4.E27), zeta_0 on the fraction (docs/errata.md#eq-4e27)
        z.z0 * (camber_stiffness(m, pt) * gamma_shift - svyg) / kya_prime
    };
    // Effective ply-steer and conicity: the vertical shift moved back along the tangent at F_y = 0 (4.120), (4.121).
    let dsvy = match m.ply {
        Some(e) => fz * ((e.pvy1 + e.pvy2 * dfz) - (p.PVY3 + p.PVY4 * dfz) * e.eq.gamma_con),
        None => Lanes::splat(0.0),
    };
    // (4.E27), (4.81), (4.121); low-speed factor (docs/inputs-and-limits.md#low-speed)
    let shy =
        ((p.PHY1 + p.PHY2 * dfz) * p.LHY + camber_shift + zeta4 - 1.0 - dsvy / kya_prime) * pt.ws;
    let svy = (fz * (p.PVY1 + p.PVY2 * dfz) * p.LVY * pt.lmuy_prime * z.z2 + svyg + dsvy) * pt.ws; // (4.E29), (4.120)
    let alpha_y = pt.alpha_s + shy; // (4.E20)
    let cy = p.PCY1 * p.LCY; // (4.E21)
    let muy = (p.PDY1 + p.PDY2 * dfz)
        * (1.0 + p.PPY3 * dpi + p.PPY4 * dpi * dpi)
        * (1.0 - p.PDY3 * g2)
        * pt.lmuy_star; // (4.E23)
    let dy = muy * fz * z.z2; // (4.E22)
    let mut ey = (p.PEY1 + p.PEY2 * dfz)
        * (1.0 + p.PEY5 * g2 - (p.PEY3 + p.PEY4 * gamma_s) * alpha_y.sgn_plus())
        * p.LEY; // (4.E24)
    if m.opts.limits {
        ey = ey.min(1.0); // (<= 1) of (4.E24)
    }
    let by = kya / (cy * dy + EPS * dy.sgn_plus()); // (4.E26)
    LateralCurve {
        curve: Sine {
            b: by,
            c: cy,
            d: dy,
            e: ey,
            x: alpha_y,
        },
        rest: PureLateral {
            fy0: svy,
            muy: fz.eq(0.0).select(0.0, muy), // docs/inputs-and-limits.md#zero-load
            kya,
            by,
            cy,
            shy,
            svy,
        },
    }
}

/// Pure side slip from its curve `c` and the value `sine` of its sine form, (4.E19).
#[inline(always)]
pub(in crate::mf) fn lateral_pure(
    m: &Model,
    pt: &Point,
    c: &LateralCurve,
    sine: Lanes,
) -> PureLateral {
    let mut fy0 = sine + c.rest.svy; // (4.E19)
    if m.opts.slip_angle == SlipAngleInput::Tangent && !m.forms.book_reverse {
        fy0 = pt.vx.lt(0.0).select(-fy0, fy0); // docs/mf-tyre-forms.md#reverse
    }
    PureLateral { fy0, ..c.rest }
}

/// The weighting G_y_kappa of the side force under longitudinal slip at camber `gamma_s`, (4.E59)-(4.E65).
#[inline(always)]
pub(in crate::mf) fn g_y_kappa(m: &Model, pt: &Point, gamma_s: Lanes) -> Weighting {
    let p = &m.p;
    let c = p.RCY1; // (4.E63)
    let mut e = p.REY1 + p.REY2 * pt.dfz; // (4.E64)
    if m.opts.limits {
        e = e.min(1.0); // (<= 1) of (4.E64)
    }
    let shyk = p.RHY1 + p.RHY2 * pt.dfz; // (4.E65)
    let b =
        (p.RBY1 + p.RBY4 * gamma_s * gamma_s) * cos_atan(p.RBY2 * (pt.alpha_s - p.RBY3)) * p.LYKA; // (4.E62)
    Weighting {
        b,
        c,
        e,
        sh: shyk,
        x: pt.kappa,
    } // (4.E59)-(4.E61)
}

/// sin(r_Vy5 arctan(r_Vy6 kappa)) of (4.E66) as a [`Sine`] form: B = r_Vy6, C = r_Vy5, D = 1 and E = 0, whose
/// products and differences with 1 and 0 are exact.
#[inline(always)]
pub(in crate::mf) fn s_vy_kappa_curve(m: &Model, pt: &Point) -> Sine {
    Sine {
        b: Lanes::splat(m.p.RVY6),
        c: m.p.RVY5,
        d: Lanes::splat(1.0),
        e: Lanes::splat(0.0),
        x: pt.kappa,
    }
}

/// The kappa-induced side force S_Vy_kappa (4.E66), (4.E67) [N], with `muy` of F_y0 (4.E23) and `sine` the value
/// of [`s_vy_kappa_curve`].
#[inline(always)]
pub(in crate::mf) fn s_vy_kappa(m: &Model, pt: &Point, muy: Lanes, z: &Zeta, sine: Lanes) -> Lanes {
    let p = &m.p;
    let dvyk = muy
        * pt.fz
        * (p.RVY1 + p.RVY2 * pt.dfz + p.RVY3 * pt.gamma_s)
        * cos_atan(p.RVY4 * pt.alpha_s)
        * z.z2; // (4.E67)
    dvyk * sine * p.LVYKA * pt.ws // (4.E66), docs/errata.md#eq-4e66
}

/// Combined-slip aligning torque and its parts: M_z (4.E71) [N m], the pneumatic trail t (4.E73) [m] and the
/// residual torque M_zr (4.E75) [N m].
#[derive(Debug, Clone, Copy)]
pub(in crate::mf) struct Aligning {
    pub mz: Lanes,
    pub t: Lanes,
    pub mzr: Lanes,
}

impl Aligning {
    /// Not worked out.
    pub const NAN: Aligning = Aligning {
        mz: Lanes::NAN,
        t: Lanes::NAN,
        mzr: Lanes::NAN,
    };
}

/// M_z under combined slip, (4.E33)-(4.E47) and (4.E71)-(4.E78), from F_y0 at the actual camber (for B_r (4.E45)
/// and S_Hf (4.E38)), F'_y of (4.E74), K_x_kappa (4.E15) and the combined-slip forces F_x (4.E50), F_y (4.E58).
#[allow(
    clippy::too_many_arguments,
    reason = "the quantities of the force chain the torque is built from"
)]
#[inline(always)]
pub(in crate::mf) fn aligning(
    m: &Model,
    pt: &Point,
    z: &Zeta,
    fy0: &PureLateral,
    fy_prime: Lanes,
    kxk: Lanes,
    fx: Lanes,
    fy: Lanes,
) -> Aligning {
    let p = &m.p;
    let forms = &m.forms;
    let (dfz, dpi, gs) = (pt.dfz, pt.dpi, pt.gamma_s);
    let kya_prime = fy0.kya + EPS * fy0.kya.sgn_plus(); // (4.E39)
    let sht = p.QHZ1 + p.QHZ2 * dfz + (p.QHZ3 + p.QHZ4 * dfz) * gs; // (4.E35)
    let shf = fy0.shy + fy0.svy / kya_prime; // (4.E38)
    let alpha_r = pt.alpha_s + shf; // (4.E37)
    let alpha_t = pt.alpha_s + sht; // (4.E34)

    let dt0 = pt.fz_floor
        * (p.UNLOADED_RADIUS / pt.fz0_adapted)
        * (p.QDZ1 + p.QDZ2 * dfz)
        * (1.0 - p.PPZ1 * dpi)
        * p.LTR; // (4.E42)
    let dt = if forms.book_dt {
        dt0 * pt.vx.sgn() * (1.0 + p.QDZ3 * gs.abs() + p.QDZ4 * gs * gs) * z.z5 // (4.E42), (4.E43)
    } else {
        dt0 * (1.0 + p.QDZ3 * pt.gamma + p.QDZ4 * pt.gamma * pt.gamma) * z.z5 // docs/mf-tyre-forms.md#dt-camber
    };
    let bt_load = p.QBZ1 + p.QBZ2 * dfz + p.QBZ3 * dfz * dfz;
    let bt = if forms.book_bt {
        bt_load * (1.0 + p.QBZ5 * gs.abs() + p.QBZ6 * gs * gs) * p.LKY / pt.lmuy_prime
    // (4.E40)
    } else {
        // docs/mf-tyre-forms.md#bt-camber
        bt_load * (1.0 + p.QBZ4 * pt.gamma + p.QBZ5 * pt.gamma.abs()) * p.LKY / pt.lmuy_star
    };
    let ct = p.QCZ1; // (4.E41)
    let mut et = (p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz * dfz)
        * (1.0 + (p.QEZ4 + p.QEZ5 * gs) * FRAC_2_PI * atan(bt * ct * alpha_t)); // (4.E44)
    if m.opts.limits {
        et = et.min(1.0); // (<= 1) of (4.E44)
    }
    let br = (p.QBZ9 * p.LKY / pt.lmuy_star + p.QBZ10 * fy0.by * fy0.cy) * z.z6; // (4.E45)
    let cr = z.z7; // (4.E46)
    let dr_cos = if forms.dr_cos_prime {
        pt.cos_prime_alpha
    } else {
        cos(pt.alpha_s)
    }; // docs/mf-tyre-forms.md#dr-cos
    let dr = pt.fz_floor
        * p.UNLOADED_RADIUS
        * ((p.QDZ6 + p.QDZ7 * dfz) * p.LRES * z.z2
            + ((p.QDZ8 + p.QDZ9 * dfz) * (1.0 + p.PPZ2 * dpi)
                + (p.QDZ10 + p.QDZ11 * dfz) * pt.gamma_shift.abs())
                * pt.gamma_shift
                * p.LKZC
                * z.z0)
        * pt.lmuy_star
        * pt.vx.sgn()
        * dr_cos
        + z.z8
        - 1.0; // (4.E47), zeta_8 - 1 outside the product (docs/errata.md#eq-4e47)

    let ratio = kxk / kya_prime;
    let kappa_term = ratio * ratio * pt.kappa * pt.kappa;
    let (alpha_t_eq, alpha_r_eq) = if forms.book_alpha_eq {
        (
            (alpha_t * alpha_t + kappa_term).sqrt() * alpha_t.sgn(), // (4.E77), docs/errata.md#eq-4e77
            (alpha_r * alpha_r + kappa_term).sqrt() * alpha_r.sgn(), // (4.E78)
        )
    } else {
        // docs/mf-tyre-forms.md#alpha-eq
        alpha_eqs(alpha_t, alpha_r, kappa_term)
    };
    let s = if forms.book_s {
        p.UNLOADED_RADIUS
            * (p.SSZ1 + p.SSZ2 * (fy / pt.fz0_adapted) + (p.SSZ3 + p.SSZ4 * dfz) * gs)
            * p.LS // (4.E76)
    } else {
        // docs/mf-tyre-forms.md#s-arm
        p.UNLOADED_RADIUS
            * (p.SSZ1 + p.SSZ2 * (fy / p.FNOMIN) + (p.SSZ3 + p.SSZ4 * dfz) * pt.gamma)
            * p.LS
    };
    // (4.E75), docs/mf-tyre-forms.md#mzr-cos; cos(arctan x) = 1/sqrt(1 + x^2) where C_r = zeta_7 = 1
    let unit = cr.eq(1.0);
    let shape = if unit.all() {
        cos_atan(br * alpha_r_eq)
    } else {
        unit.select(cos_atan(br * alpha_r_eq), cos(cr * atan(br * alpha_r_eq)))
    };
    let mzr = if forms.mzr_cos_prime {
        dr * shape * pt.cos_prime_alpha * pt.ws
    } else {
        dr * shape * pt.ws
    };
    let trail_scale = if forms.trail_lfzo { p.LFZO } else { 1.0 }; // docs/mf-tyre-forms.md#trail-lfzo
    let t = dt * cosine_shape(bt, ct, et, alpha_t_eq) * pt.cos_prime_alpha * trail_scale * pt.ws; // (4.E73)
    let mz = -t * fy_prime + mzr + s * fx; // (4.E71), (4.E72)
    Aligning { mz, t, mzr }
}

/// MF-Tyre's equivalent slip angles arctan(sqrt(tan^2 a + (K_x/K_y)^2 kappa^2)) sgn a (Besselink et al. 2010
/// A54-A55, docs/mf-tyre-forms.md#alpha-eq) of a = `alpha_t` and a = `alpha_r`, as one bundle
/// (docs/simd.md#bundles).
#[inline(always)]
fn alpha_eqs(alpha_t: Lanes, alpha_r: Lanes, kappa_term: Lanes) -> (Lanes, Lanes) {
    let ta = pairs::math::tan(bundle::Lanes([alpha_t, alpha_r]));
    let k = bundle::Lanes([kappa_term, kappa_term]);
    let [t, r] = pairs::math::atan((ta * ta + k).sqrt()).0;
    (t * alpha_t.sgn(), r * alpha_r.sgn())
}

/// M_x (4.E69) [N m] from the combined side force `fy` [N].
///
/// MF-Tyre adds q_sx12 gamma|gamma| and R_o F_y (q_sx13 + q_sx14 |gamma|), and tapers the load below FZMIN
/// (docs/mf-tyre-forms.md#mx); the book form is (4.E69) as printed with the square inside the arctan
/// (docs/errata.md#eq-4e69). F_zo is the unscaled nominal load.
#[inline(always)]
pub(in crate::mf) fn mx(m: &Model, pt: &Point, fy: Lanes) -> Lanes {
    let p = &m.p;
    let book = m.forms.book_mx;
    let fz = if book {
        pt.fz
    } else {
        let r = pt.fz / p.FZMIN;
        pt.fz.ge(p.FZMIN).select(pt.fz, pt.fz * (r * r))
    };
    let g = pt.gamma;
    let fz_n = fz / p.FNOMIN;
    let fy_n = fy / p.FNOMIN;
    let q6 = p.QSX6 * fz_n;
    // the arctangents as one bundle (docs/simd.md#bundles)
    let [load_angle, force_angle] = pairs::math::atan(bundle::Lanes([q6 * q6, p.QSX9 * fy_n])).0;
    let mut bracket = p.QSX1 * p.LVMX - p.QSX2 * g * (1.0 + p.PPMX1 * pt.dpi)
        + p.QSX3 * fy_n
        + p.QSX4 * cos(p.QSX5 * load_angle) * sin(p.QSX7 * g + p.QSX8 * force_angle)
        + p.QSX10 * atan(p.QSX11 * fz_n) * g; // (4.E69)
    if book {
        return p.UNLOADED_RADIUS * fz * bracket * p.LMX; // (4.E69)
    }
    bracket -= p.QSX12 * g * g.abs();
    p.UNLOADED_RADIUS * fz * p.LMX * bracket
        + p.UNLOADED_RADIUS * fy * p.LMX * (p.QSX13 + p.QSX14 * g.abs())
}

/// M_y (4.E70) [N m] from the combined longitudinal force `fx` [N]; negative for forward rolling in ISO-W.
///
/// Both variants use the leading factor F_zo R_o and the ISO-W minus sign (docs/errata.md#eq-4e70). MF-Tyre also
/// takes the raw (unclipped) load with a quadratic taper below FZMIN, flips the sign for backward running and
/// follows the wheel's rolling speed near wheel lock and at low speed (docs/mf-tyre-forms.md#my).
#[inline(always)]
pub(in crate::mf) fn my(m: &Model, pt: &Point, fx: Lanes) -> Lanes {
    let p = &m.p;
    let fz0 = p.FNOMIN;
    let v = pt.vx / p.LONGVL;
    let book = m.forms.book_my;
    let fz = if book {
        pt.fz
    } else {
        pt.fz_raw
            .ge(p.FZMIN)
            .select(pt.fz_raw, pt.fz_raw * pt.fz_raw / p.FZMIN)
    };
    let v2 = v * v;
    let speed_terms = p.QSY1 + p.QSY2 * fx / fz0 + p.QSY3 * v.abs() + p.QSY4 * (v2 * v2);
    let mut my = if m.forms.my_52 {
        -p.UNLOADED_RADIUS * fz * p.LMY * speed_terms // MF 5.2 (docs/outputs.md#mf52)
    } else {
        -p.UNLOADED_RADIUS
            * fz0
            * p.LMY
            * (speed_terms + (p.QSY5 + p.QSY6 * fz / fz0) * pt.gamma * pt.gamma)
            * pow(fz / fz0, p.QSY7)
            * pow(pt.p / p.NOMPRES, p.QSY8) // (4.E70)
    };
    if book {
        return my;
    }
    my = pt.vx.lt(0.0).select(-my, my);
    let speed = pt.vx.abs();
    let high = p.VXLOW / speed - 1.0;
    let low = -1.0 - p.VXLOW - high; // docs/mf-tyre-forms.md#my
    let band = pt.kappa_in.ge(low).and(pt.kappa_in.le(high));
    if band.any() {
        my = band.select(
            my * sin(FRAC_PI_2 * (1.0 + pt.kappa_in) * speed / p.VXLOW),
            my,
        );
    }
    my = pt.kappa_in.lt(low).and(!band).select(-my, my);
    speed.eq(0.0).select(0.0, my)
}

/// Deflection, loaded radius and secant vertical stiffness (rho_z, R_l, C_z) [m, m, N/m] by inverting (4.E68)
/// for the MF 6.1 load model (docs/outputs.md#vertical-61). The book variant keeps the camber term q_Fz3 gamma^2
/// of (4.E68) (docs/mf-tyre-forms.md#fz-camber).
#[inline(always)]
pub(in crate::mf) fn deflection(
    m: &Model,
    pt: &Point,
    omega: Lanes,
    fx: Lanes,
    fy: Lanes,
) -> (Lanes, Lanes, Lanes) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz0 = p.FNOMIN;
    let qfz1 = if m.forms.fz_camber_term {
        m.qfz1 + p.Q_FZ3 * pt.gamma * pt.gamma
    } else {
        Lanes::splat(m.qfz1)
    }; // (4.E68), docs/mf-tyre-forms.md#fz-camber
    let cx = p.Q_FCX * fx / fz0;
    let cy = p.Q_FCY * fy / fz0;
    let speed_force = (1.0 + p.Q_V2 * (r0 / p.LONGVL) * omega.abs() - cx * cx - cy * cy)
        * (1.0 + p.PFZ1 * pt.dpi)
        * fz0; // (4.E68)
    let target = pt.fz_floor;
    let x = if p.Q_FZ2 == 0.0 {
        target / (speed_force * qfz1)
    } else {
        (-qfz1 + (qfz1 * qfz1 + 4.0 * p.Q_FZ2 * target / speed_force).sqrt()) / (2.0 * p.Q_FZ2)
    };
    let rho = target.eq(0.0).select(RHO_AT_ZERO_LOAD, (x * r0).max(0.0));
    let rl = (free_radius(m, omega) - rho).max(0.0);
    (rho, rl, target / rho)
}

/// What the MF 6.2 load model takes of a point besides the loaded radius ([`load_62`]).
#[derive(Clone, Copy)]
pub(in crate::mf) struct Vertical62 {
    /// The free radius R_Omega at `omega` [m].
    pub r_omega: Lanes,
    /// Wheel spin rate [rad/s].
    pub omega: Lanes,
    /// Combined-slip forces F_x, F_y [N].
    pub fx: Lanes,
    pub fy: Lanes,
    /// |tan gamma|, the same at every loaded radius.
    pub tan_gamma: Lanes,
}

/// The MF 6.2 load F_z(R_l) and deflection rho_z at loaded radius `rl` (TNO MF-Tyre/MF-Swift 6.2 equation manual
/// via MFeval; docs/outputs.md#vertical-62).
#[inline(always)]
pub(in crate::mf) fn load_62(m: &Model, pt: &Point, v: &Vertical62, rl: Lanes) -> (Lanes, Lanes) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz0 = p.FNOMIN;
    let g = pt.gamma;
    let r_omega = v.r_omega;
    let ratio = rl / r_omega;
    let s_fy_gamma = (p.Q_FYS1 + p.Q_FYS2 * ratio + p.Q_FYS3 * ratio * ratio) * g;
    let rho_free = (r_omega - rl).max(0.0);
    let tread_width = (1.075 - 0.5 * p.ASPECT_RATIO) * p.WIDTH;
    let reach = p.Q_CAM1 * r_omega + p.Q_CAM2 * r_omega * r_omega;
    let lift = (p.Q_CAM1 * rl + p.Q_CAM2 * rl * rl) / reach;
    let camber_lift = g
        .eq(0.0)
        .or(reach.eq(0.0))
        .select(0.0, lift * lift * (tread_width / 8.0) * v.tan_gamma); // the 0/0 of the manual's form at zero camber
    let rho = (rho_free + camber_lift - p.Q_CAM3 * rho_free * g.abs()).max(0.0);
    let x = rho / r0;
    let lateral = pow(x, p.Q_FCY2) * p.Q_FCY * (v.fy - s_fy_gamma) / fz0;
    let cx = p.Q_FCX * v.fx / fz0;
    let correction = (1.0 + p.Q_V2 * (r0 / p.LONGVL) * v.omega.abs() - cx * cx - lateral * lateral)
        * (1.0 + p.PFZ1 * pt.dpi);
    let fz = correction * (m.qfz1 * x + p.Q_FZ2 * x * x) * fz0;
    let none = rho.eq(0.0);
    (none.select(0.0, fz), none.select(0.0, rho))
}

/// Steps of the MF 6.2 loaded radius's downward scan evaluated together: four over lanes, one for one point
/// ([`OVERLAP`]).
const SCAN_BLOCK: usize = if OVERLAP { 4 } else { 1 };

/// Deflection, loaded radius and secant vertical stiffness (rho_z, R_l, C_z) [m, m, N/m] of the MF 6.2 vertical
/// model (docs/outputs.md#vertical-62): R_l is the physical root of F_z(R_l) = F_z, the largest R_l below the free
/// radius, found by stepping down from R_Omega to a sign change and refining within that bracket (Illinois regula
/// falsi). Each lane stops where its own stopping rule holds and stays put while the others go on, so that it
/// takes the steps one point alone takes. MFeval's Nelder-Mead search stops at 5e-7 m and can land on the spurious
/// branch above R_Omega (docs/mfeval.md#mf62-root).
#[inline(always)]
pub(in crate::mf) fn loaded_radius_62(
    m: &Model,
    pt: &Point,
    omega: Lanes,
    fx: Lanes,
    fy: Lanes,
) -> (Lanes, Lanes, Lanes) {
    let v = Vertical62 {
        r_omega: free_radius(m, omega),
        omega,
        fx,
        fy,
        tan_gamma: tan(pt.gamma).abs(),
    };
    let target = pt.fz;
    let step = 0.25 * target / m.p.VERTICAL_STIFFNESS;
    let (f_omega, rho_omega) = load_62(m, pt, &v, v.r_omega);
    let (mut hi, mut g_hi) = (v.r_omega, f_omega - target);
    // docs/inputs-and-limits.md#zero-load
    let zero = target.eq(0.0);
    // Camber alone already deflects the tyre beyond the target at R_Omega (or the model is degenerate).
    let at_r_omega = !g_hi.lt(0.0).and(step.gt(0.0));
    let (mut lo, mut g_lo) = (hi, g_hi);
    let mut scanning = !zero.or(at_r_omega);
    let searching = scanning;
    // The scan takes SCAN_BLOCK steps at a time: their loads do not depend on each other, so the CPU overlaps
    // them, where one step after another waits for each (docs/outputs.md#vertical-62). Each lane then takes
    // them in order and stops where one point alone stops, so that the bracket is that point's.
    let mut steps = 0;
    while steps < RL_SCAN_STEPS && scanning.any() {
        let mut next = [hi; SCAN_BLOCK];
        let mut at = hi;
        for point in &mut next {
            at = (at - step).max(0.0);
            *point = at;
        }
        let mut excess = [Lanes::splat(0.0); SCAN_BLOCK];
        for (g, &point) in excess.iter_mut().zip(&next) {
            *g = load_62(m, pt, &v, point).0 - target;
        }
        for (&point, &g) in next.iter().zip(&excess) {
            if steps == RL_SCAN_STEPS {
                break;
            }
            lo = scanning.select(point, lo);
            g_lo = scanning.select(g, g_lo);
            let on = scanning.and(!g.ge(0.0).or(point.eq(0.0)));
            hi = on.select(point, hi);
            g_hi = on.select(g, g_hi);
            scanning = on;
            steps += 1;
        }
    }
    let reached = g_lo.ge(0.0);
    let mut refining = searching.and(reached);
    let mut side = Lanes::splat(0.0);
    // Illinois regula falsi on [lo, hi], g(lo) >= 0 > g(hi), until the bracket is a few ulps wide; a secant point
    // that rounds onto an end (that end's residual all but zero) becomes a point 2 ulps inside it, not the
    // midpoint (docs/outputs.md#vertical-62).
    for _ in 0..RL_REFINE_STEPS {
        refining = refining.and(!(hi - lo).le(4.0 * f64::EPSILON * hi));
        if !refining.any() {
            break;
        }
        let rl = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        let inside = 2.0 * f64::EPSILON * hi;
        let rl = rl.gt(lo).and(rl.lt(hi)).select(
            rl,
            rl.ge(hi)
                .select(hi - inside, rl.le(lo).select(lo + inside, 0.5 * (lo + hi))),
        );
        let g = load_62(m, pt, &v, rl).0 - target;
        let up = refining.and(g.ge(0.0));
        let down = refining.and(!g.ge(0.0));
        g_hi = up.and(side.eq(1.0)).select(g_hi * 0.5, g_hi);
        lo = up.select(rl, lo);
        g_lo = up.select(g, g_lo);
        g_lo = down.and(side.eq(-1.0)).select(g_lo * 0.5, g_lo);
        hi = down.select(rl, hi);
        g_hi = down.select(g, g_hi);
        side = up.select(1.0, down.select(-1.0, side));
    }
    let (f_lo, rho_lo) = load_62(m, pt, &v, lo);
    let (f_hi, rho_hi) = load_62(m, pt, &v, hi);
    let closer = (f_lo - target).abs().le((f_hi - target).abs());
    let rl = closer.select(lo, hi);
    let rho = closer.select(rho_lo, rho_hi);
    // No load as high as the target above the rim: not a tyre state.
    let (rho, rl) = (reached.select(rho, f64::NAN), reached.select(rl, f64::NAN));
    let rho = at_r_omega.select(rho_omega, rho);
    let rl = at_r_omega.select(v.r_omega, rl);
    let cz = target / rho;
    (
        zero.select(RHO_AT_ZERO_LOAD, rho),
        zero.select(v.r_omega, rl),
        zero.select(0.0, cz),
    )
}

/// Contact patch length and width (2a, 2b) [m] (docs/outputs.md#contact-patch).
#[inline(always)]
pub(in crate::mf) fn contact_patch(m: &Model, pt: &Point, cz: Lanes) -> (Lanes, Lanes) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let bottom = r0 - p.RIM_RADIUS - p.BOTTOM_OFFST;
    let fz = (r0 - pt.fz_raw / cz)
        .lt(p.RIM_RADIUS + p.BOTTOM_OFFST)
        .select(bottom * cz, pt.fz_raw);
    if m.forms.geometry_52 {
        let (q_a1, q_a2) = length_coefficients_52(p);
        let load = fz / p.FNOMIN;
        return (
            2.0 * r0 * (q_a2 * load + q_a1 * load.sqrt()),
            Lanes::splat(p.WIDTH),
        );
    }
    let q = fz / (cz * r0);
    let a = r0 * (p.Q_RA2 * q + p.Q_RA1 * q.sqrt());
    let b = p.WIDTH * (p.Q_RB2 * q + p.Q_RB1 * cbrt(q));
    (2.0 * a, 2.0 * b)
}

/// Longitudinal and lateral carcass stiffness (C_x, C_y) [N/m] (Besselink et al. 2010 eqs. 17-18,
/// docs/outputs.md#carcass).
#[inline(always)]
pub(in crate::mf) fn carcass_stiffness(m: &Model, pt: &Point) -> (Lanes, Lanes) {
    let p = &m.p;
    let (dfz, dpi) = (pt.dfz, pt.dpi);
    let cx = p.LONGITUDINAL_STIFFNESS
        * (1.0 + p.PCFX1 * dfz + p.PCFX2 * dfz * dfz)
        * (1.0 + p.PCFX3 * dpi);
    let cy =
        p.LATERAL_STIFFNESS * (1.0 + p.PCFY1 * dfz + p.PCFY2 * dfz * dfz) * (1.0 + p.PCFY3 * dpi);
    (cx, cy)
}

/// Longitudinal and lateral relaxation lengths (sigma_x, sigma_y) [m] (docs/outputs.md#relaxation): from the slip
/// and carcass stiffnesses for MF 6.x (Besselink et al. 2010 eq. 19), from PTX1..3, PTY1..2 for MF 5.2.
#[inline(always)]
pub(in crate::mf) fn relaxation_lengths(
    m: &Model,
    pt: &Point,
    kxk: Lanes,
    kya: Lanes,
    cx: Lanes,
    cy: Lanes,
) -> (Lanes, Lanes) {
    let p = &m.p;
    if m.forms.geometry_52 {
        let r0 = p.UNLOADED_RADIUS;
        let load = pt.fz / p.FNOMIN;
        let sigma_x = (p.PTX1 + p.PTX2 * pt.dfz) * exp(-p.PTX3 * pt.dfz) * p.LSGKP * r0 * load;
        let sigma_y = p.PTY1
            * sin(2.0 * atan(pt.fz / (p.PTY2 * pt.fz0_adapted)))
            * (1.0 - p.PKY3 * pt.gamma.abs())
            * r0
            * p.LFZO
            * p.LSGAL;
        return (sigma_x, sigma_y);
    }
    ((kxk / cx).abs(), (kya / cy).abs())
}

/// Whether every lane of `pt` has gamma* = 0 and a zero camber shift, where F_y0 at gamma* = 0 is F_y0.
#[inline(always)]
pub(in crate::mf) fn upright(pt: &Point) -> Mask {
    pt.gamma_s.eq(0.0).and(pt.gamma_shift.eq(0.0))
}

/// MF 5.2's contact length coefficients (Q_A1, Q_A2) of `p`; for a file without them, MF-Tyre's empirical fit
/// (docs/outputs.md#contact-patch).
fn length_coefficients_52(p: &Params) -> (f64, f64) {
    if p.Q_A1 == 0.0 && p.Q_A2 == 0.0 {
        let y = (p.UNLOADED_RADIUS * p.VERTICAL_STIFFNESS / p.FNOMIN).log10();
        let q_a1 = -0.0388 * y.powi(3) + 0.2509 * y * y - 0.6283 * y + 0.6279;
        (q_a1, 1.693 * q_a1 * q_a1)
    } else {
        (p.Q_A1, p.Q_A2)
    }
}
