//! Input processing (docs/inputs-and-limits.md#order) and the basic quantities (4.E1)-(4.E8).

use super::error::EvalError;
use super::model::Model;
use super::variant::{CamberInput, SlipAngleInput};
use super::{sgn, sgn_plus, Input};
use std::f64::consts::PI;

/// One operating point after limit checks and low-speed processing, with the quantities of (4.E1)-(4.E8).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Point {
    /// Input load after lift-off, F_z^u = max(F_z, 0) [N]; used by R_e, contact patch and M_y.
    pub fz_raw: f64,
    /// Load of the force equations: F_z^u, capped at FZMAX with limit checks [N].
    pub fz: f64,
    /// Load of the moment peaks D_t, D_r and of the deflection: F_z, raised to FZMIN with limit checks
    /// (0 at lift-off) [N] (docs/inputs-and-limits.md#loads).
    pub fz_floor: f64,
    /// Longitudinal slip as input [-] (wheel speed estimate, M_y).
    pub kappa_in: f64,
    /// Longitudinal slip after low-speed scaling, before clipping [-] (output 7).
    pub kappa_out: f64,
    /// Longitudinal slip of the force equations [-].
    pub kappa: f64,
    /// tan(alpha) of the processed slip angle [-].
    pub tan_alpha: f64,
    /// Inclination angle of the force equations [rad].
    pub gamma: f64,
    /// Turn slip after processing [1/m].
    pub phit: f64,
    /// Forward speed [m/s].
    pub vx: f64,
    /// Inflation pressure of the equations [Pa].
    pub p: f64,
    /// Low-speed factor w_s (docs/inputs-and-limits.md#low-speed); 1 above VXLOW or without limit checks.
    pub ws: f64,
    /// F'_zo (4.E1) [N].
    pub fz0_adapted: f64,
    /// df_z (4.E2a) [-].
    pub dfz: f64,
    /// dp_i (4.E2b) [-].
    pub dpi: f64,
    /// alpha* (4.E3) [-].
    pub alpha_s: f64,
    /// gamma* (4.E4) [-].
    pub gamma_s: f64,
    /// The camber of the shifts (4.E27), (4.E28), (4.E47): gamma*, or gamma*_eff = sin(gamma + gamma_con) (4.119)
    /// in the effective ply-steer and conicity formulation [-].
    pub gamma_shift: f64,
    /// cos'alpha (4.E6) [-].
    pub cos_prime_alpha: f64,
    /// lambda*_mux, lambda*_muy (4.E7).
    pub lmux_star: f64,
    pub lmuy_star: f64,
    /// lambda'_mux, lambda'_muy (4.E8).
    pub lmux_prime: f64,
    pub lmuy_prime: f64,
}

/// Whether any input is not a finite number (NaN or infinite): such a point is no operating point, and
/// evaluates to all-NaN outputs.
pub(crate) fn is_operating_point(input: &Input) -> bool {
    [
        input.fz,
        input.kappa,
        input.alpha,
        input.gamma,
        input.phit,
        input.vx,
        input.p,
        input.omega.unwrap_or(0.0),
    ]
    .iter()
    .all(|v| v.is_finite())
}

/// Process the inputs of one point (docs/inputs-and-limits.md#order) and work out (4.E1)-(4.E8).
pub(crate) fn prepare(m: &Model, input: &Input) -> Point {
    let p = &m.p;
    let fz_raw = input.fz.max(0.0);
    let vx = input.vx;
    let mut kappa = input.kappa;
    let mut alpha = input.alpha;
    let mut gamma = input.gamma;
    let mut phit = input.phit;
    let mut pressure = input.p;
    let mut fz = fz_raw;
    let mut fz_floor = fz_raw;
    let mut ws = 1.0;
    let tan_alpha_in = input.alpha.tan();
    if m.opts.limits {
        if phit != 0.0 {
            phit *= input.alpha.cos(); // MFeval's empirical turn-slip projection, docs/inputs-and-limits.md#order
        }
        if vx.abs() <= p.VXLOW {
            ws = 0.5 * (1.0 - (PI * vx / p.VXLOW).cos()); // docs/inputs-and-limits.md#low-speed
            let r = vx.abs() / p.VXLOW;
            kappa *= r;
            phit *= r;
        }
        if vx < 0.0 {
            phit = -phit;
        }
        let slip_speed = vx.abs() + (vx * tan_alpha_in).abs();
        if slip_speed < p.VXLOW {
            alpha *= slip_speed / p.VXLOW;
        }
        alpha = alpha.clamp(p.ALPMIN, p.ALPMAX);
        gamma = gamma.clamp(p.CAMMIN, p.CAMMAX);
        fz = fz_raw.min(p.FZMAX);
        fz_floor = if fz_raw > 0.0 { fz.max(p.FZMIN) } else { 0.0 };
        pressure = pressure.clamp(p.PRESMIN, p.PRESMAX);
    }
    let kappa_out = kappa;
    if m.opts.limits {
        kappa = kappa.clamp(p.KPUMIN, p.KPUMAX);
    }

    let fz0_adapted = p.LFZO * p.FNOMIN; // (4.E1)
    let dfz = (fz - fz0_adapted) / fz0_adapted; // (4.E2a)
    let dpi = (pressure - p.NOMPRES) / p.NOMPRES; // (4.E2b)
    let tan_alpha = if alpha == input.alpha {
        tan_alpha_in
    } else {
        alpha.tan()
    };
    let (ply, con) = m
        .ply
        .map_or((0.0, 0.0), |e| (e.eq.alpha_ply, e.eq.gamma_con));
    let alpha_s = match m.opts.slip_angle {
        SlipAngleInput::Angle => alpha + ply * sgn(vx), // ply-steer reverses with the rolling direction (4.118)
        SlipAngleInput::Tangent if m.forms.book_reverse => (tan_alpha + ply) * sgn(vx), // (4.E3), (4.118)
        // MF-Tyre's F_y0 sign change for V_x < 0 already reverses the ply-steer term (docs/mf-tyre-forms.md#reverse)
        SlipAngleInput::Tangent => tan_alpha * sgn(vx) + ply,
    };
    let (gamma_s, gamma_shift) = match m.opts.camber {
        CamberInput::Angle => (gamma, gamma + con),
        CamberInput::Sine => (gamma.sin(), (gamma + con).sin()), // (4.E4), (4.119)
    };
    // Slip and contact-centre velocities, ISO-W: V_sx = -kappa |V_x|, V_sy = tan(alpha) |V_x| (docs/errata.md#eq-4e3).
    let vsx = -kappa * vx.abs();
    let vsy = tan_alpha * vx.abs();
    let vs = (vsx * vsx + vsy * vsy).sqrt();
    let vc = (vx * vx + vsy * vsy).sqrt();
    let f = &m.forms;
    let cos_prime_alpha = vx / (vc + f.eps_v * sgn_plus(vc)); // (4.E6), (4.E6a)
    let lmuv = if f.use_lmuv { p.LMUV } else { 0.0 }; // docs/mf-tyre-forms.md#lambda-muv
    let lmux_star = p.LMUX / (1.0 + lmuv * vs / p.LONGVL); // (4.E7)
    let lmuy_star = p.LMUY / (1.0 + lmuv * vs / p.LONGVL); // (4.E7)
    let degressive = |l: f64| f.a_mu * l / (1.0 + (f.a_mu - 1.0) * l); // (4.E8)
    Point {
        fz_raw,
        fz,
        fz_floor,
        kappa_in: input.kappa,
        kappa_out,
        kappa,
        tan_alpha,
        gamma,
        phit,
        vx,
        p: pressure,
        ws,
        fz0_adapted,
        dfz,
        dpi,
        alpha_s,
        gamma_s,
        gamma_shift,
        cos_prime_alpha,
        lmux_star,
        lmuy_star,
        lmux_prime: degressive(lmux_star),
        lmuy_prime: degressive(lmuy_star),
    }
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
    pub(super) fn check(&self, n: usize) -> Result<(), EvalError> {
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
    pub(super) fn point(&self, i: usize) -> Input {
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
