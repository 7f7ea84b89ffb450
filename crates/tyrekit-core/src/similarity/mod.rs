//! The similarity method (Pacejka 2012, section 4.2): off-nominal pure slip (4.1)-(4.26), combined slip
//! (4.27)-(4.40) and combined slip with the longitudinal force as input (4.41)-(4.48), all obtained by
//! stretching and shifting reference pure-slip curves taken at the nominal load.
//!
//! Sign convention: whatever the reference uses, provided the stiffnesses are its derivatives at zero slip:
//! C_F_kappa = dF_x/dkappa, C_F_alpha = dF_y/dalpha, C_M_alpha = -dM_z/dalpha (so that t = C_M_alpha/C_F_alpha,
//! 4.13), C_F_gamma = dF_y/dgamma, C_M_gamma = dM_z/dgamma. The curves of Table 4.1 of Pacejka (2012) are in
//! the book's axes (F_y > 0 and M_z < 0 for alpha > 0); an MF 6.1 tyre through [`MfReference`] is in ISO-W.

mod combined;
pub mod exercises;
mod fx_input;
mod mf_reference;
mod pure;
#[cfg(test)]
mod tests;

pub use combined::{Forces, SigmaAbscissa, SlipQuantities};
pub use mf_reference::MfReference;
pub use pure::LateralArgument;

use crate::curve::{cornering_stiffness, sine, ParamError};

/// The reference pure-slip characteristics at the nominal load F_zo, zero camber and friction mu_o, and the
/// load dependence of the slip stiffnesses (the ingredients of section 4.2).
pub trait Reference {
    /// Nominal load F_zo [N].
    fn fz0(&self) -> f64;
    /// Longitudinal friction coefficient mu_xo of the reference curve [-].
    fn mu_x0(&self) -> f64;
    /// Lateral friction coefficient mu_yo of the reference curve [-] (the mu_o of section 4.2.3).
    fn mu_y0(&self) -> f64;
    /// F_xo(kappa) [N] at pure longitudinal slip `kappa` [-].
    fn fx0(&self, kappa: f64) -> f64;
    /// F_yo(alpha) [N] at pure side slip `alpha` [rad] (the combined model passes a tan-like slip instead,
    /// "probably acceptable approximation", section 4.2.2).
    fn fy0(&self, alpha: f64) -> f64;
    /// M_zo(alpha) [N m], as [`Reference::fy0`].
    fn mz0(&self, alpha: f64) -> f64;
    /// Longitudinal slip stiffness C_F_kappa(F_z) [N].
    fn c_f_kappa(&self, fz: f64) -> f64;
    /// Cornering stiffness C_F_alpha(F_z) [N/rad].
    fn c_f_alpha(&self, fz: f64) -> f64;
    /// Aligning stiffness C_M_alpha(F_z) [N m/rad].
    fn c_m_alpha(&self, fz: f64) -> f64;
    /// Camber stiffness C_F_gamma(F_z) [N/rad].
    fn c_f_gamma(&self, fz: f64) -> f64;
    /// Camber moment stiffness C_M_gamma(F_z) [N m/rad].
    fn c_m_gamma(&self, fz: f64) -> f64;
}

/// The load law of the pneumatic trail t(F_z) = C_M_alpha/C_F_alpha.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrailLaw {
    /// t = c_4 a with a = a_o sqrt(F_z/F_zo) (4.13), (4.14); `c4` [-], `a0` half the contact length at F_zo [m].
    ContactLength { c4: f64, a0: f64 },
    /// t = `per_newton` F_z [m/N] (Exercise 4.2: t = 0.5e-5 F_z).
    Proportional { per_newton: f64 },
}

/// The stiffness laws of Pacejka (2012) (4.9), (4.13), (4.14), (4.20a), (4.20b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Laws {
    /// Maximum cornering stiffness p_1 = c_1 c_2 F_zo [N/rad] of C_F_alpha = p_1 sin{2 arctan(F_z/p_2)} (4.9, 4.56).
    pub p1: f64,
    /// Load p_2 = c_2 F_zo [N] at which C_F_alpha peaks (4.9, 4.56).
    pub p2: f64,
    /// The pneumatic trail against load.
    pub trail: TrailLaw,
    /// c_5 [1/rad]: C_F_gamma = c_5 F_z (4.20a).
    pub c5: f64,
    /// c_6 [1/rad]: C_M_gamma = c_6 (b^2/r_e) C_F_kappa (4.20a).
    pub c6: f64,
    /// c_8 [-]: C_F_kappa = c_8 F_z (4.20b).
    pub c8: f64,
    /// Half the contact-patch width b [m] (4.20a).
    pub b: f64,
    /// Effective rolling radius r_e [m] (4.20a).
    pub r_e: f64,
}

impl Laws {
    fn c_f_kappa(&self, fz: f64) -> f64 {
        self.c8 * fz // (4.20b)
    }

    fn c_f_alpha(&self, fz: f64) -> f64 {
        cornering_stiffness(self.p1, self.p2, 0.0, fz, 0.0) // (4.9)
    }

    fn trail(&self, fz: f64, fz0: f64) -> f64 {
        match self.trail {
            TrailLaw::ContactLength { c4, a0 } => c4 * a0 * (fz / fz0).sqrt(), // (4.13), (4.14)
            TrailLaw::Proportional { per_newton } => per_newton * fz,
        }
    }
}

/// Shape factor C and curvature factor E of one reference curve (4.6), (4.10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// Shape factor C [-].
    pub c: f64,
    /// Curvature factor E [-].
    pub e: f64,
}

/// Reference curves of the Magic Formula type (4.6)-(4.12) with the stiffness laws of [`Laws`]. The stiffness
/// factors follow from the laws at F_zo, (4.7) and (4.11), so the slope at the origin always agrees with them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveReference {
    fz0: f64,
    mu_x0: f64,
    mu_y0: f64,
    fx: Shape,
    fy: Shape,
    mz: Shape,
    d_z0: f64,
    laws: Laws,
    b_x0: f64,
    b_y0: f64,
    b_z0: f64,
}

fn check(name: &'static str, value: f64, ok: bool, why: &'static str) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError { name, value, why })
    }
}

impl CurveReference {
    /// Build the reference from nominal load `fz0` [N], friction `mu_x0`, `mu_y0` [-], the shapes of F_xo, F_yo,
    /// M_zo, the aligning-torque peak D_zo `d_z0` [N m] and the stiffness laws.
    #[allow(
        clippy::too_many_arguments,
        reason = "the reference quantities of Pacejka (2012), one argument each"
    )]
    pub fn new(
        fz0: f64,
        mu_x0: f64,
        mu_y0: f64,
        fx: Shape,
        fy: Shape,
        mz: Shape,
        d_z0: f64,
        laws: Laws,
    ) -> Result<CurveReference, ParamError> {
        check("F_zo", fz0, fz0 > 0.0, "must be a positive load")?;
        check("mu_xo", mu_x0, mu_x0 > 0.0, "must be positive")?;
        check("mu_yo", mu_y0, mu_y0 > 0.0, "must be positive")?;
        for (name, s) in [("C_x", fx), ("C_y", fy), ("C_z", mz)] {
            check(name, s.c, s.c > 0.0, "must be positive")?;
        }
        for (name, s) in [("E_x", fx), ("E_y", fy), ("E_z", mz)] {
            check(name, s.e, s.e <= 1.0, "must not exceed 1 (Figure 4.10)")?;
        }
        check("D_zo", d_z0, d_z0 != 0.0, "must be non-zero")?;
        check("p_2", laws.p2, laws.p2 > 0.0, "must be a positive load")?;
        check("p_1", laws.p1, laws.p1 != 0.0, "must be non-zero")?;
        check("c_8", laws.c8, laws.c8 != 0.0, "must be non-zero")?;
        check("r_e", laws.r_e, laws.r_e > 0.0, "must be a positive radius")?;
        for (name, v) in [("c_5", laws.c5), ("c_6", laws.c6), ("b", laws.b)] {
            check(name, v, true, "must be a finite number")?;
        }
        match laws.trail {
            TrailLaw::ContactLength { c4, a0 } => {
                check("c_4", c4, c4 != 0.0, "must be non-zero")?;
                check("a_o", a0, a0 > 0.0, "must be a positive length")?;
            }
            TrailLaw::Proportional { per_newton } => {
                check("t/F_z", per_newton, per_newton != 0.0, "must be non-zero")?
            }
        }
        let d_x0 = mu_x0 * fz0; // (4.8) for F_x
        let d_y0 = mu_y0 * fz0; // (4.8)
        let b_x0 = laws.c_f_kappa(fz0) / (fx.c * d_x0); // (4.7) for F_x
        let b_y0 = laws.c_f_alpha(fz0) / (fy.c * d_y0); // (4.7)
        let b_z0 = -laws.trail(fz0, fz0) * laws.c_f_alpha(fz0) / (mz.c * d_z0); // (4.11), (4.13)
        Ok(CurveReference {
            fz0,
            mu_x0,
            mu_y0,
            fx,
            fy,
            mz,
            d_z0,
            laws,
            b_x0,
            b_y0,
            b_z0,
        })
    }

    /// The stiffness factors (B_xo, B_yo, B_zo) of (4.7), (4.11) [1/unit of slip].
    pub fn stiffness_factors(&self) -> (f64, f64, f64) {
        (self.b_x0, self.b_y0, self.b_z0)
    }

    /// The peak factors (D_xo, D_yo, D_zo) [N, N, N m] (4.8), (4.12).
    pub fn peak_factors(&self) -> (f64, f64, f64) {
        (self.mu_x0 * self.fz0, self.mu_y0 * self.fz0, self.d_z0)
    }

    /// The stiffness laws.
    pub fn laws(&self) -> &Laws {
        &self.laws
    }
}

impl Reference for CurveReference {
    fn fz0(&self) -> f64 {
        self.fz0
    }
    fn mu_x0(&self) -> f64 {
        self.mu_x0
    }
    fn mu_y0(&self) -> f64 {
        self.mu_y0
    }
    fn fx0(&self, kappa: f64) -> f64 {
        sine(
            self.b_x0,
            self.fx.c,
            self.mu_x0 * self.fz0,
            self.fx.e,
            kappa,
        ) // (4.6) for F_x
    }
    fn fy0(&self, alpha: f64) -> f64 {
        sine(
            self.b_y0,
            self.fy.c,
            self.mu_y0 * self.fz0,
            self.fy.e,
            alpha,
        ) // (4.6)
    }
    fn mz0(&self, alpha: f64) -> f64 {
        sine(self.b_z0, self.mz.c, self.d_z0, self.mz.e, alpha) // (4.10)
    }
    fn c_f_kappa(&self, fz: f64) -> f64 {
        self.laws.c_f_kappa(fz) // (4.20b)
    }
    fn c_f_alpha(&self, fz: f64) -> f64 {
        self.laws.c_f_alpha(fz) // (4.9)
    }
    fn c_m_alpha(&self, fz: f64) -> f64 {
        self.laws.trail(fz, self.fz0) * self.laws.c_f_alpha(fz) // (4.13)
    }
    fn c_f_gamma(&self, fz: f64) -> f64 {
        self.laws.c5 * fz // (4.20a)
    }
    fn c_m_gamma(&self, fz: f64) -> f64 {
        self.laws.c6 * self.laws.b * self.laws.b / self.laws.r_e * self.laws.c_f_kappa(fz)
        // (4.20a)
    }
}

/// The parameters of Table 4.1 ("Parameter Values used in Section 4.2"); `Default` gives the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table41 {
    /// F_zo [N].
    pub fz0: f64,
    /// a_o [m].
    pub a0: f64,
    /// b [m].
    pub b: f64,
    /// r_e [m].
    pub r_e: f64,
    /// C_y [-].
    pub cy: f64,
    /// E_y [-].
    pub ey: f64,
    /// C_z [-].
    pub cz: f64,
    /// E_z [-].
    pub ez: f64,
    /// C_x [-].
    pub cx: f64,
    /// E_x [-].
    pub ex: f64,
    /// mu_yo [-].
    pub mu_y0: f64,
    /// mu_xo [-].
    pub mu_x0: f64,
    /// c_1 .. c_11 (units as their equations: c_5, c_6 [1/rad], c_7 [1/rad^2], the others [-]).
    pub c: [f64; 11],
}

impl Default for Table41 {
    fn default() -> Table41 {
        Table41 {
            fz0: 3000.0,
            a0: 0.08,
            b: 0.07,
            r_e: 0.30,
            cy: 1.3,
            ey: -1.0,
            cz: 2.3,
            ez: -2.0,
            cx: 1.5,
            ex: -1.0,
            mu_y0: 1.0,
            mu_x0: 1.26,
            c: [8.0, 1.33, 0.25, 0.5, 1.0, 0.3, 100.0, 15.0, 0.3, 0.0, 4.0],
        }
    }
}

impl Table41 {
    /// The reference curves and laws of section 4.2.1: (4.6)-(4.14), (4.20a), (4.20b).
    pub fn tyre(&self) -> Result<CurveReference, ParamError> {
        let c = &self.c;
        let laws = Laws {
            p1: c[0] * c[1] * self.fz0, // (4.9)
            p2: c[1] * self.fz0,        // (4.9)
            trail: TrailLaw::ContactLength {
                c4: c[3],
                a0: self.a0,
            },
            c5: c[4],
            c6: c[5],
            c8: c[7],
            b: self.b,
            r_e: self.r_e,
        };
        let d_z0 = c[2] * self.a0 * self.mu_y0 * self.fz0; // (4.12), (4.8)
        CurveReference::new(
            self.fz0,
            self.mu_x0,
            self.mu_y0,
            Shape {
                c: self.cx,
                e: self.ex,
            },
            Shape {
                c: self.cy,
                e: self.ey,
            },
            Shape {
                c: self.cz,
                e: self.ez,
            },
            d_z0,
            laws,
        )
    }

    /// The aligning-torque terms c_7, c_9, c_10, c_11 with a_o and b.
    pub fn moment_terms(&self) -> MomentTerms {
        MomentTerms {
            c7: self.c[6],
            c9: self.c[8],
            c10: self.c[9],
            c11: self.c[10],
            a0: self.a0,
            b: self.b,
        }
    }
}

/// The aligning-torque terms of (4.26), (4.32), (4.39), (4.40), (4.47), (4.48).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MomentTerms {
    /// c_7 [1/rad^2]: decay of the residual torque with slip, 1/(1 + c_7 alpha^2) (4.26, 4.40, 4.48).
    pub c7: f64,
    /// c_9 [-]: moment arm c_9 a_o F_y/F_zo of F_x (4.32).
    pub c9: f64,
    /// c_10 [-]: moment arm c_10 a_o of F_x (4.32).
    pub c10: f64,
    /// c_11 [1/rad]: moment arm c_11 b gamma of F_x (4.32).
    pub c11: f64,
    /// Half the contact length at F_zo, a_o [m].
    pub a0: f64,
    /// Half the contact width, b [m].
    pub b: f64,
}

/// Options of a [`Similarity`] model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// The abscissa handed to F_yo and M_zo in pure slip and in the F_x-input model.
    pub lateral_argument: LateralArgument,
    /// Slip quantities of the combined-slip model (4.27).
    pub slip: SlipQuantities,
    /// Exponent n of (4.42a) (Pacejka (2012) suggests 2-8) [-].
    pub n: f64,
}

impl Default for Options {
    /// Slip angle as printed in (4.24), theoretical slip with lock protection 1e-3 and the (4.30a) abscissa,
    /// n = 4 (Exercise 4.1).
    fn default() -> Options {
        Options {
            lateral_argument: LateralArgument::Angle,
            slip: SlipQuantities::Theoretical {
                lock_eps: 1e-3,
                abscissa: SigmaAbscissa::Mirror,
            },
            n: 4.0,
        }
    }
}

/// The operating condition away from the reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// Normal load F_z [N] (<= 0: lift-off, all forces 0).
    pub fz: f64,
    /// Longitudinal friction coefficient mu_x [-] (the mu of section 4.2.3 is `mu_y`).
    pub mu_x: f64,
    /// Lateral friction coefficient mu_y [-].
    pub mu_y: f64,
    /// Camber angle gamma [rad].
    pub gamma: f64,
}

/// A similarity model: a reference, the aligning-torque terms and the options.
#[derive(Debug, Clone)]
pub struct Similarity<R> {
    reference: R,
    terms: MomentTerms,
    opts: Options,
}

impl<R: Reference> Similarity<R> {
    /// Check the terms and options and build the model.
    pub fn new(
        reference: R,
        terms: MomentTerms,
        opts: Options,
    ) -> Result<Similarity<R>, ParamError> {
        check(
            "F_zo",
            reference.fz0(),
            reference.fz0() > 0.0,
            "the reference load must be positive",
        )?;
        for (name, v) in [
            ("c_7", terms.c7),
            ("c_9", terms.c9),
            ("c_10", terms.c10),
            ("c_11", terms.c11),
        ] {
            check(name, v, true, "must be a finite number")?;
        }
        check("a_o", terms.a0, terms.a0 >= 0.0, "must be a length >= 0")?;
        check("b", terms.b, terms.b >= 0.0, "must be a length >= 0")?;
        check(
            "n",
            opts.n,
            opts.n > 0.0,
            "exponent of (4.42a) must be positive",
        )?;
        if let SlipQuantities::Theoretical { lock_eps, .. } = opts.slip {
            check(
                "lock epsilon",
                lock_eps,
                lock_eps > 0.0,
                "must be a small positive number (4.27a)",
            )?;
        }
        Ok(Similarity {
            reference,
            terms,
            opts,
        })
    }

    /// The reference characteristics.
    pub fn reference(&self) -> &R {
        &self.reference
    }

    /// The aligning-torque terms.
    pub fn terms(&self) -> &MomentTerms {
        &self.terms
    }

    /// The options.
    pub fn options(&self) -> &Options {
        &self.opts
    }

    /// Pneumatic trail t(F_z) = C_M_alpha/C_F_alpha (4.13) [m].
    pub fn trail(&self, fz: f64) -> f64 {
        self.reference.c_m_alpha(fz) / self.reference.c_f_alpha(fz) // (4.13)
    }

    /// (C_M_gamma + t C_F_gamma) gamma, the residual torque at zero slip (4.19), (4.26) [N m].
    fn residual_at_zero_slip(&self, fz: f64, gamma: f64) -> f64 {
        (self.reference.c_m_gamma(fz) + self.trail(fz) * self.reference.c_f_gamma(fz)) * gamma
        // (4.26)
    }

    /// The moment terms of F_x, -c_9 a_o F_x F_y/F_zo - c_10 a_o F_x - c_11 b gamma F_x (4.32) [N m].
    fn fx_moment(&self, fx: f64, fy: f64, gamma: f64) -> f64 {
        let t = &self.terms;
        -t.c9 * t.a0 * fx * fy / self.reference.fz0() - t.c10 * t.a0 * fx - t.c11 * t.b * gamma * fx
        // (4.32)
    }
}

/// Early answer for a load or friction the stretching cannot use: NaN for NaN or negative friction, 0 for
/// lift-off (F_z <= 0) or zero friction; `None` when the formulas apply.
fn outside(fz: f64, mu: f64) -> Option<f64> {
    if fz.is_nan() || mu.is_nan() || mu < 0.0 {
        Some(f64::NAN)
    } else if fz <= 0.0 || mu == 0.0 {
        Some(0.0)
    } else {
        None
    }
}
