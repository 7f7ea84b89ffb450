//! Longitudinal force: pure slip (4.E9)-(4.E18) and combined slip (4.E50)-(4.E57).

use super::inputs::Point;
use super::model::Model;
use super::zeta::Zeta;
use super::{sgn, sgn_plus, EPS};
use crate::curve;

/// Pure longitudinal slip results.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureLongitudinal {
    /// F_x0 (4.E9) [N].
    pub fx0: f64,
    /// mu_x (4.E13) [-], 0 at zero load.
    pub mux: f64,
    /// K_x_kappa (4.E15) [N].
    pub kxk: f64,
}

impl PureLongitudinal {
    /// Not worked out: the outputs asked for do not need it (docs/outputs.md#selection).
    pub const NAN: PureLongitudinal = PureLongitudinal {
        fx0: f64::NAN,
        mux: f64::NAN,
        kxk: f64::NAN,
    };
}

/// F_x0 with its friction coefficient and slip stiffness, (4.E9)-(4.E18).
pub(crate) fn pure(m: &Model, pt: &Point, z: &Zeta) -> PureLongitudinal {
    let p = &m.p;
    let (fz, dfz, dpi) = (pt.fz, pt.dfz, pt.dpi);
    let cx = p.PCX1 * p.LCX; // (4.E11)
    let mux = if fz == 0.0 {
        0.0 // docs/inputs-and-limits.md#zero-load
    } else {
        (p.PDX1 + p.PDX2 * dfz)
            * (1.0 + p.PPX3 * dpi + p.PPX4 * dpi * dpi)
            * (1.0 - p.PDX3 * pt.gamma * pt.gamma)
            * pt.lmux_star // (4.E13), gamma not gamma* (docs/mf-tyre-forms.md#camber-symbol)
    };
    let dx = mux * fz * z.z1; // (4.E12)
    let kxk = fz
        * (p.PKX1 + p.PKX2 * dfz)
        * (p.PKX3 * dfz).exp()
        * (1.0 + p.PPX1 * dpi + p.PPX2 * dpi * dpi)
        * p.LKX; // (4.E15)
    let bx = kxk / (cx * dx + EPS * sgn_plus(dx)); // (4.E16), sign-aware epsilon (docs/inputs-and-limits.md#epsilon)
                                                   // (4.E17), low-speed factor (docs/inputs-and-limits.md#low-speed)
    let shx = (p.PHX1 + p.PHX2 * dfz) * p.LHX * pt.ws;
    let svx = fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * pt.lmux_prime * z.z1 * pt.ws; // (4.E18)
    let kappa_x = pt.kappa + shx; // (4.E10)
    let mut ex =
        (p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz * dfz) * (1.0 - p.PEX4 * sgn(kappa_x)) * p.LEX; // (4.E14)
    if m.opts.limits {
        ex = ex.min(1.0); // (<= 1) of (4.E14), enforced with limit checks (docs/mf-tyre-forms.md#agree)
    }
    let mut fx0 = curve::sine(bx, cx, dx, ex, kappa_x) + svx; // (4.E9)
    if pt.vx < 0.0 && !m.forms.book_reverse {
        fx0 = -fx0; // MF-Tyre backward running (docs/mf-tyre-forms.md#reverse)
    }
    PureLongitudinal { fx0, mux, kxk }
}

/// Weighting G_x_alpha of the longitudinal force under side slip, (4.E51)-(4.E57).
pub(crate) fn g_x_alpha(m: &Model, pt: &Point) -> f64 {
    let p = &m.p;
    let c = p.RCX1; // (4.E55)
    let mut e = p.REX1 + p.REX2 * pt.dfz; // (4.E56)
    if m.opts.limits {
        e = e.min(1.0); // (<= 1) of (4.E56)
    }
    let shxa = p.RHX1; // (4.E57)
    let b =
        (p.RBX1 + p.RBX3 * pt.gamma_s * pt.gamma_s) * curve::cos_atan(p.RBX2 * pt.kappa) * p.LXAL; // (4.E54)
    curve::weighting(b, c, e, shxa, pt.alpha_s) // (4.E51)-(4.E53)
}
