//! The MF 6.2 vertical model: the load as a function of the loaded radius, with camber deflection, and the
//! loaded radius at a load (docs/outputs.md#vertical-62).

use super::inputs::Point;
use super::model::Model;
use super::rolling_radius::free_radius;
use super::vertical::RHO_AT_ZERO_LOAD;

/// Deflection, loaded radius and secant vertical stiffness (rho_z, R_l, C_z) [m, m, N/m] of the MF 6.2 vertical
/// model (docs/outputs.md#vertical-62): R_l is the physical root of F_z(R_l) = F_z, the largest R_l below the
/// free radius, found by stepping down from R_Omega to a sign change and refining within that bracket. MFeval's
/// Nelder-Mead search stops at 5e-7 m and can land on the spurious branch above R_Omega
/// (docs/mfeval.md#mf62-root).
pub(crate) fn loaded_radius(
    m: &Model,
    pt: &Point,
    omega: f64,
    fx: f64,
    fy: f64,
) -> (f64, f64, f64) {
    let r_omega = free_radius(m, omega);
    let target = pt.fz;
    if target == 0.0 {
        return (RHO_AT_ZERO_LOAD, r_omega, 0.0); // docs/inputs-and-limits.md#zero-load
    }
    let excess = |rl: f64| {
        let (fz, rho) = load(m, pt, r_omega, rl, omega, fx, fy);
        (fz - target, rho)
    };
    let step = 0.25 * target / m.p.VERTICAL_STIFFNESS;
    let (mut hi, mut g_hi) = (r_omega, excess(r_omega).0);
    let below_target = g_hi < 0.0;
    if !below_target || step.is_nan() || step <= 0.0 {
        // Camber alone already deflects the tyre beyond the target at R_Omega (or the model is degenerate).
        let rho = excess(r_omega).1;
        return (rho, r_omega, target / rho);
    }
    let (mut lo, mut g_lo) = (hi, g_hi);
    for _ in 0..RL_SCAN_STEPS {
        lo = (hi - step).max(0.0);
        g_lo = excess(lo).0;
        if g_lo >= 0.0 || lo == 0.0 {
            break;
        }
        hi = lo;
        g_hi = g_lo;
    }
    let reached = g_lo >= 0.0;
    if !reached {
        return (f64::NAN, f64::NAN, f64::NAN); // no load as high as the target above the rim: not a tyre state
    }
    // Illinois regula falsi on [lo, hi], g(lo) >= 0 > g(hi), until the bracket is a few ulps wide; a secant point
    // that rounds onto an end (that end's residual all but zero) becomes a point 2 ulps inside it, not the
    // midpoint (docs/outputs.md#vertical-62).
    let mut side = 0;
    for _ in 0..RL_REFINE_STEPS {
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
        let rl = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        let inside = 2.0 * f64::EPSILON * hi;
        let rl = if rl > lo && rl < hi {
            rl
        } else if rl >= hi {
            hi - inside
        } else if rl <= lo {
            lo + inside
        } else {
            0.5 * (lo + hi)
        };
        let g = excess(rl).0;
        if g >= 0.0 {
            lo = rl;
            g_lo = g;
            if side == 1 {
                g_hi *= 0.5;
            }
            side = 1;
        } else {
            hi = rl;
            g_hi = g;
            if side == -1 {
                g_lo *= 0.5;
            }
            side = -1;
        }
    }
    let (g_lo_true, rho_lo) = excess(lo);
    let (g_hi_true, rho_hi) = excess(hi);
    let (rl, rho) = if g_lo_true.abs() <= g_hi_true.abs() {
        (lo, rho_lo)
    } else {
        (hi, rho_hi)
    };
    (rho, rl, target / rho)
}

/// Steps of the downward scan for the MF 6.2 loaded radius (each a quarter of the linear deflection).
pub(crate) const RL_SCAN_STEPS: usize = 400;
/// Refinement steps of the MF 6.2 loaded radius (converges to rounding in far fewer).
pub(crate) const RL_REFINE_STEPS: usize = 100;

/// The MF 6.2 load F_z(R_l) and deflection rho_z at loaded radius `rl` (TNO MF-Tyre/MF-Swift 6.2 equation manual
/// via MFeval; docs/outputs.md#vertical-62).
pub(crate) fn load(
    m: &Model,
    pt: &Point,
    r_omega: f64,
    rl: f64,
    omega: f64,
    fx: f64,
    fy: f64,
) -> (f64, f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz0 = p.FNOMIN;
    let g = pt.gamma;
    let ratio = rl / r_omega;
    let s_fy_gamma = (p.Q_FYS1 + p.Q_FYS2 * ratio + p.Q_FYS3 * ratio * ratio) * g;
    let rho_free = (r_omega - rl).max(0.0);
    let tread_width = (1.075 - 0.5 * p.ASPECT_RATIO) * p.WIDTH;
    let reach = p.Q_CAM1 * r_omega + p.Q_CAM2 * r_omega * r_omega;
    let camber_lift = if g == 0.0 || reach == 0.0 {
        0.0 // the 0/0 of the manual's form at zero camber
    } else {
        ((p.Q_CAM1 * rl + p.Q_CAM2 * rl * rl) / reach).powi(2) * (tread_width / 8.0) * g.tan().abs()
    };
    let rho = (rho_free + camber_lift - p.Q_CAM3 * rho_free * g.abs()).max(0.0);
    if rho == 0.0 {
        return (0.0, 0.0);
    }
    let x = rho / r0;
    let lateral = x.powf(p.Q_FCY2) * p.Q_FCY * (fy - s_fy_gamma) / fz0;
    let correction = (1.0 + p.Q_V2 * (r0 / p.LONGVL) * omega.abs()
        - (p.Q_FCX * fx / fz0).powi(2)
        - lateral * lateral)
        * (1.0 + p.PFZ1 * pt.dpi);
    (correction * (m.qfz1 * x + p.Q_FZ2 * x * x) * fz0, rho)
}
