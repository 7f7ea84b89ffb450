//! Combined slip with the longitudinal force F_x as input (4.41)-(4.48). One friction coefficient mu for both
//! directions (the `mu_y` of the [`Condition`]); the reference's mu_yo is the mu_o.
//!
//! Deviation from the print: (4.42a) is evaluated with |F_x|/(mu F_z). For the even n the examples of Pacejka (2012)
//! use (n = 4 in Exercise 4.1) this is the printed formula; for odd n the printed one would give phi_x_alpha =
//! 2^(1/n) at wheel lock and break the property stated below (4.44) that the cornering stiffness equals mu F_z at
//! F_x = -mu F_z.
//!
//! OCR: the denominator of (4.48) prints "1 + c_gamma alpha^2"; it is the c_7 of (4.26) and (4.40).

use super::{outside, Condition, LateralArgument, Reference, Similarity};

impl<R: Reference> Similarity<R> {
    /// phi_x = sqrt(mu^2 F_z^2 - F_x^2)/(mu F_z) (4.41) [-]; NaN for |F_x| > mu F_z.
    fn phi_x(mu_fz: f64, fx: f64) -> f64 {
        (mu_fz * mu_fz - fx * fx).sqrt() / mu_fz // (4.41)
    }

    /// Cornering stiffness under a longitudinal force, C_F_alpha(mu, F_z, F_x) (4.42), (4.42a) [N/rad]:
    /// `fz` [N], `mu` [-], `fx` [N] with |F_x| <= mu F_z (NaN outside).
    pub fn fx_input_cornering_stiffness(&self, fz: f64, mu: f64, fx: f64) -> f64 {
        let mu_fz = mu * fz;
        let u = fx.abs() / mu_fz;
        if u > 1.0 {
            return f64::NAN;
        }
        let n = self.opts.n;
        let phi_xa = (1.0 - u.powf(n)).powf(1.0 / n); // (4.42a), with |F_x| (module note)
        phi_xa * (self.reference.c_f_alpha(fz) - 0.5 * mu_fz) + 0.5 * (mu_fz - fx)
        // (4.42)
    }

    /// The pieces shared by F_y and M_z: (phi_x, alpha_eq, scale mu F_z/(mu_o F_zo), C_F_alpha(mu, F_z, F_x)).
    fn fx_input_eq(&self, c: &Condition, fx: f64, alpha: f64) -> (f64, f64, f64, f64) {
        let r = &self.reference;
        let mu_fz = c.mu_y * c.fz;
        let phi_x = Self::phi_x(mu_fz, fx); // (4.41)
        let cfa = self.fx_input_cornering_stiffness(c.fz, c.mu_y, fx); // (4.42)
        let cfg = phi_x * phi_x * r.c_f_gamma(c.fz); // (4.44)
        let scale = mu_fz / (r.mu_y0() * r.fz0());
        let alpha_star = alpha + cfg / cfa * c.gamma; // (4.46), bracket
        let x = match self.opts.lateral_argument {
            LateralArgument::Angle => alpha_star,
            LateralArgument::Tangent => alpha_star.tan(),
        };
        let alpha_eq = cfa / r.c_f_alpha(r.fz0()) / scale / phi_x * x; // (4.46)
        (phi_x, alpha_eq, scale, cfa)
    }

    /// Side force F_y with imposed longitudinal force `fx` [N] and slip angle `alpha` [rad] (4.45), (4.46) [N].
    /// The friction is `c.mu_y`; F_x must lie within [-mu F_z, mu F_z] (Pacejka (2012) keeps it above -mu F_z
    /// cos alpha), NaN outside. At |F_x| = mu F_z the side force is 0.
    pub fn fy_fx_input(&self, c: &Condition, fx: f64, alpha: f64) -> f64 {
        if let Some(v) = outside(c.fz, c.mu_y) {
            return if fx.is_nan() { f64::NAN } else { v };
        }
        let (phi_x, alpha_eq, scale, _) = self.fx_input_eq(c, fx, alpha);
        if phi_x == 0.0 {
            return 0.0; // limit of (4.45): phi_x -> 0 with F_yo(alpha_eq) bounded
        }
        phi_x * scale * self.reference.fy0(alpha_eq) // (4.45)
    }

    /// Aligning torque M_z with imposed longitudinal force `fx` [N] and slip angle `alpha` [rad] (4.43),
    /// (4.47), (4.48) [N m]; same range as [`Similarity::fy_fx_input`].
    pub fn mz_fx_input(&self, c: &Condition, fx: f64, alpha: f64) -> f64 {
        if let Some(v) = outside(c.fz, c.mu_y) {
            return if fx.is_nan() { f64::NAN } else { v };
        }
        let r = &self.reference;
        let (phi_x, alpha_eq, scale, cfa) = self.fx_input_eq(c, fx, alpha);
        let fy = self.fy_fx_input(c, fx, alpha);
        let cma = phi_x * phi_x * r.c_m_alpha(c.fz); // (4.43)
        let side = if phi_x == 0.0 {
            0.0
        } else {
            phi_x * scale * cma / r.c_m_alpha(r.fz0()) * r.c_f_alpha(r.fz0()) / cfa
                * r.mz0(alpha_eq)
            // (4.47)
        };
        let mzr = phi_x * self.residual_at_zero_slip(c.fz, c.gamma)
            / (1.0 + self.terms.c7 * alpha * alpha); // (4.48)
        side + mzr + self.fx_moment(fx, fy, c.gamma) // (4.47)
    }
}
