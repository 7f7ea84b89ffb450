//! Aligning torque: the pure-slip ingredients (4.E33)-(4.E47) and the combined-slip torque (4.E71)-(4.E78).

use super::inputs::Point;
use super::lateral::PureLateral;
use super::model::Model;
use super::zeta::Zeta;
use super::{sgn, sgn_plus, EPS};
use crate::curve;
use std::f64::consts::FRAC_2_PI;

/// Combined-slip aligning torque and its parts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Aligning {
    /// M_z (4.E71) [N m].
    pub mz: f64,
    /// Pneumatic trail t (4.E73) [m].
    pub t: f64,
    /// Residual torque M_zr (4.E75) [N m].
    pub mzr: f64,
}

impl Aligning {
    /// Not worked out: the outputs asked for do not need it (docs/outputs.md#selection).
    pub const NAN: Aligning = Aligning {
        mz: f64::NAN,
        t: f64::NAN,
        mzr: f64::NAN,
    };
}

/// The slip and force quantities the aligning torque is built from.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Forces<'a> {
    /// F_y0 at the actual camber, for B_r (4.E45) and S_Hf (4.E38).
    pub fy0: &'a PureLateral,
    /// F'_y of (4.E74) [N].
    pub fy_prime: f64,
    /// K_x_kappa (4.E15) [N].
    pub kxk: f64,
    /// Combined-slip forces F_x (4.E50) and F_y (4.E58) [N].
    pub fx: f64,
    pub fy: f64,
}

/// M_z under combined slip, (4.E33)-(4.E47) and (4.E71)-(4.E78).
pub(crate) fn combined(m: &Model, pt: &Point, z: &Zeta, f: &Forces) -> Aligning {
    let p = &m.p;
    let forms = &m.forms;
    let (dfz, dpi, gs) = (pt.dfz, pt.dpi, pt.gamma_s);
    let kya_prime = f.fy0.kya + EPS * sgn_plus(f.fy0.kya); // (4.E39)
    let sht = p.QHZ1 + p.QHZ2 * dfz + (p.QHZ3 + p.QHZ4 * dfz) * gs; // (4.E35)
    let shf = f.fy0.shy + f.fy0.svy / kya_prime; // (4.E38)
    let alpha_r = pt.alpha_s + shf; // (4.E37)
    let alpha_t = pt.alpha_s + sht; // (4.E34)

    let dt0 = pt.fz_floor
        * (p.UNLOADED_RADIUS / pt.fz0_adapted)
        * (p.QDZ1 + p.QDZ2 * dfz)
        * (1.0 - p.PPZ1 * dpi)
        * p.LTR; // (4.E42)
    let dt = if forms.book_dt {
        dt0 * sgn(pt.vx) * (1.0 + p.QDZ3 * gs.abs() + p.QDZ4 * gs * gs) * z.z5 // (4.E42), (4.E43)
    } else {
        // MF-Tyre: camber gamma without abs and no sgn V_x (docs/mf-tyre-forms.md#dt-camber)
        dt0 * (1.0 + p.QDZ3 * pt.gamma + p.QDZ4 * pt.gamma * pt.gamma) * z.z5
    };
    let bt_load = p.QBZ1 + p.QBZ2 * dfz + p.QBZ3 * dfz * dfz;
    let bt = if forms.book_bt {
        bt_load * (1.0 + p.QBZ5 * gs.abs() + p.QBZ6 * gs * gs) * p.LKY / pt.lmuy_prime
    // (4.E40)
    } else {
        // MF-Tyre form, Besselink et al. 2010 A58 (docs/mf-tyre-forms.md#bt-camber)
        bt_load * (1.0 + p.QBZ4 * pt.gamma + p.QBZ5 * pt.gamma.abs()) * p.LKY / pt.lmuy_star
    };
    let ct = p.QCZ1; // (4.E41)
    let mut et = (p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz * dfz)
        * (1.0 + (p.QEZ4 + p.QEZ5 * gs) * FRAC_2_PI * (bt * ct * alpha_t).atan()); // (4.E44)
    if m.opts.limits {
        et = et.min(1.0); // (<= 1) of (4.E44)
    }
    let br = (p.QBZ9 * p.LKY / pt.lmuy_star + p.QBZ10 * f.fy0.by * f.fy0.cy) * z.z6; // (4.E45)
    let cr = z.z7; // (4.E46)
    let dr_cos = if forms.dr_cos_prime {
        pt.cos_prime_alpha
    } else {
        pt.alpha_s.cos()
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
        * sgn(pt.vx)
        * dr_cos
        + z.z8
        - 1.0; // (4.E47), zeta_8 - 1 outside the product (docs/errata.md#eq-4e47)

    let ratio = f.kxk / kya_prime;
    let kappa_term = ratio * ratio * pt.kappa * pt.kappa;
    let (alpha_t_eq, alpha_r_eq) = if forms.book_alpha_eq {
        (
            // (4.E77), kappa^2 inside the root (docs/errata.md#eq-4e77)
            (alpha_t * alpha_t + kappa_term).sqrt() * sgn(alpha_t),
            (alpha_r * alpha_r + kappa_term).sqrt() * sgn(alpha_r), // (4.E78)
        )
    } else {
        // MF-Tyre, Besselink et al. 2010 A54-A55 (docs/mf-tyre-forms.md#alpha-eq)
        let eq = |a: f64| {
            let ta = a.tan();
            (ta * ta + kappa_term).sqrt().atan() * sgn(a)
        };
        (eq(alpha_t), eq(alpha_r))
    };
    let s = if forms.book_s {
        p.UNLOADED_RADIUS
            * (p.SSZ1 + p.SSZ2 * (f.fy / pt.fz0_adapted) + (p.SSZ3 + p.SSZ4 * dfz) * gs)
            * p.LS // (4.E76)
    } else {
        // MF-Tyre: F_y/F_zo with the unscaled F_zo and gamma (docs/mf-tyre-forms.md#s-arm)
        p.UNLOADED_RADIUS
            * (p.SSZ1 + p.SSZ2 * (f.fy / p.FNOMIN) + (p.SSZ3 + p.SSZ4 * dfz) * pt.gamma)
            * p.LS
    };
    let mzr_cos = if forms.mzr_cos_prime {
        pt.cos_prime_alpha
    } else {
        1.0
    }; // docs/mf-tyre-forms.md#mzr-cos
       // (4.E75); C_r = zeta_7 = 1 without turn slip, where cos(arctan x) = 1/sqrt(1 + x^2) saves two calls
    let shape = if cr == 1.0 {
        curve::cos_atan(br * alpha_r_eq)
    } else {
        (cr * (br * alpha_r_eq).atan()).cos()
    };
    let mzr = dr * shape * mzr_cos * pt.ws;
    let trail_scale = if forms.trail_lfzo { p.LFZO } else { 1.0 }; // docs/mf-tyre-forms.md#trail-lfzo
    let t = curve::cosine(bt, ct, dt, et, alpha_t_eq) * pt.cos_prime_alpha * trail_scale * pt.ws; // (4.E73)
    let mz = -t * f.fy_prime + mzr + s * f.fx; // (4.E71), (4.E72)
    Aligning { mz, t, mzr }
}
