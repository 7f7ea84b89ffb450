//! The Magic Formula curve itself (Pacejka 2012, section 4.3.1): sine and cosine forms with shifts, split
//! curvature, the sharpness term H, the pseudo-arctan, coefficients from curve features, the load dependence
//! of the cornering stiffness, the combined-slip weighting functions and the wheel-lock conditions.
//!
//! The abscissa x is whatever slip quantity the curve is fitted against (kappa [-], tan alpha [-], or alpha [rad]);
//! the ordinate y has the unit of D.

mod combined;
mod features;

pub use combined::{lock_forces, weighting, AlphaOnFx, KappaOnFy};
pub use features::{
    cosine_coefficients, cosine_features, sine_coefficients, sine_features, stiffness_factor,
    CosineFeatures, PeakBranch, SineFeatures,
};

use crate::sign::sgn;
use std::f64::consts::FRAC_2_PI;

/// Why a set of coefficients or curve features cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// The symbol of the offending quantity in Pacejka (2012).
    pub name: &'static str,
    /// Its value.
    pub value: f64,
    /// What the equations need.
    pub why: &'static str,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.name, self.value, self.why)
    }
}

impl std::error::Error for ParamError {}

/// The sine form with the arctan supplied, so that [`sine`] and [`sine_psatan`] share one expression.
#[inline(always)]
fn sine_with(atan: impl Fn(f64) -> f64, b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * atan(bx - e * (bx - atan(bx)))).sin() // (4.49)
}

/// Sine form without shifts, y = D sin[C arctan{Bx - E(Bx - arctan Bx)}] (4.49 with S_H = S_V = 0).
#[inline]
pub fn sine(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    sine_with(f64::atan, b, c, d, e, x)
}

/// Cosine form without shifts, y = D cos[C arctan{Bx - E(Bx - arctan Bx)}] (4.58, 4.64).
#[inline]
pub fn cosine(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).cos()
}

/// cos(arctan x) = 1/sqrt(1 + x^2): the factor of (4.E54), (4.E62), (4.E67) without two transcendentals.
#[inline]
pub fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// The sine form (4.49) with both arctans replaced by [`psatan`] (section 4.3.1, below 4.55).
#[inline]
pub fn sine_psatan(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    sine_with(psatan, b, c, d, e, x)
}

/// Pseudo-arctan psatan(x) = x(1 + a|x|)/{1 + 2(b|x| + a x^2)/pi}, a = 1.1, b = 1.6 (section 4.3.1, below 4.55).
///
/// Odd, slope 1 at the origin, tends to +-pi/2; its largest deviation from arctan is 0.0145 rad near |x| = 1.31
/// (test `psatan_error_against_arctan`).
#[inline]
pub fn psatan(x: f64) -> f64 {
    const A: f64 = 1.1;
    const B: f64 = 1.6;
    let ax = x.abs();
    x * (1.0 + A * ax) / (1.0 + FRAC_2_PI * (B * ax + A * x * x))
}

/// Sine form with the sharpness term, y = D sin[C arctan{Bx - E(Bx - arctan Bx) + H arctan^7 Bx}] (4.55).
///
/// arctan^7 Bx is read as (arctan Bx)^7, the usual meaning of a power written on a function name.
#[inline]
pub fn sine_sharp(b: f64, c: f64, d: f64, e: f64, h: f64, x: f64) -> f64 {
    let bx = b * x;
    let atan_bx = bx.atan();
    d * (c * (bx - e * (bx - atan_bx) + h * atan_bx.powi(7)).atan()).sin() // (4.55)
}

/// Split curvature factor E = E_o + Delta E sgn(x) (4.54); sgn 0 = 0.
#[inline]
pub fn split_e(e0: f64, delta_e: f64, x: f64) -> f64 {
    e0 + delta_e * sgn(x) // (4.54)
}

/// Cornering stiffness against load, BCD_y = p_1 sin[2 arctan(F_z/p_2)]/(1 + p_3 gamma^2) (4.56) [N/rad].
///
/// `p1` [N/rad] is the maximum, reached at `fz` = `p2` [N]; `p3` [1/rad^2]; `fz` [N]; `gamma` [rad].
/// (4.9) of the similarity method is the same law with p_1 = c_1 c_2 F_zo, p_2 = c_2 F_zo, p_3 = 0.
#[inline]
pub fn cornering_stiffness(p1: f64, p2: f64, p3: f64, fz: f64, gamma: f64) -> f64 {
    p1 * (2.0 * (fz / p2).atan()).sin() / (1.0 + p3 * gamma * gamma) // (4.56)
}

/// One Magic Formula curve with its shifts: Y(X) = y(x) + S_V, x = X + S_H (4.49)-(4.51).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve {
    /// Stiffness factor B [1/unit of x].
    pub b: f64,
    /// Shape factor C [-].
    pub c: f64,
    /// Peak value D [unit of y].
    pub d: f64,
    /// Curvature factor E [-].
    pub e: f64,
    /// Horizontal shift S_H [unit of x].
    pub sh: f64,
    /// Vertical shift S_V [unit of y].
    pub sv: f64,
}

impl Curve {
    /// A curve through the origin (S_H = S_V = 0).
    pub fn new(b: f64, c: f64, d: f64, e: f64) -> Curve {
        Curve {
            b,
            c,
            d,
            e,
            sh: 0.0,
            sv: 0.0,
        }
    }

    /// Sine form Y(X) (4.49)-(4.51).
    pub fn sine(&self, big_x: f64) -> f64 {
        let x = big_x + self.sh; // (4.51)
        sine(self.b, self.c, self.d, self.e, x) + self.sv // (4.49), (4.50)
    }

    /// Sine form Y(X) with the curvature split by the sign of x: E = e + `delta_e` sgn x (4.49)-(4.51), (4.54).
    pub fn sine_split(&self, delta_e: f64, big_x: f64) -> f64 {
        let x = big_x + self.sh; // (4.51)
        sine(self.b, self.c, self.d, split_e(self.e, delta_e, x), x) + self.sv // (4.49), (4.50), (4.54)
    }

    /// Cosine form Y(X) = D cos[C arctan{Bx - E(Bx - arctan Bx)}] + S_V with x = X + S_H (4.58, 4.59).
    pub fn cosine(&self, big_x: f64) -> f64 {
        let x = big_x + self.sh; // (4.59)
        cosine(self.b, self.c, self.d, self.e, x) + self.sv // (4.58)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn slope_at_origin_is_bcd() {
        // Section 4.3.1: the slope of the sine form at x = 0 is BCD.
        let (b, c, d, e) = (10.0, 1.3, 4000.0, -0.5);
        let h = 1e-7;
        let slope = (sine(b, c, d, e, h) - sine(b, c, d, e, -h)) / (2.0 * h);
        assert!((slope - b * c * d).abs() < 1e-6 * b * c * d);
    }

    #[test]
    fn peak_is_d_and_cosine_starts_at_d() {
        // With C > 1 the sine form reaches D; the cosine form equals D at x = 0.
        let (b, c, d) = (8.0, 1.6, 3.0);
        let peak = (0..20000)
            .map(|i| sine(b, c, d, 0.0, i as f64 * 1e-4))
            .fold(f64::MIN, f64::max);
        assert!((peak - d).abs() < 1e-6);
        assert_eq!(cosine(b, c, d, 0.3, 0.0), d);
    }

    #[test]
    fn cos_atan_matches_the_composition() {
        for x in [-1e3, -3.0, -0.2, 0.0, 0.7, 50.0] {
            assert!((cos_atan(x) - f64::atan(x).cos()).abs() < 1e-15);
        }
    }

    #[test]
    fn sine_is_bit_identical_to_the_printed_expression() {
        // The MF engine depends on these exact results; (4.49) written out literally.
        for &(b, c, d, e) in &[
            (10.0, 1.3, 4000.0, -0.5),
            (25.3, 1.44, -4400.0, 0.7),
            (0.3, 2.1, 1.0, -6.0),
        ] {
            for x in [-1.0, -0.13, -0.0, 0.0, 1e-9, 0.07, 0.5, 30.0] {
                let bx: f64 = b * x;
                let printed = d * (c * (bx - e * (bx - bx.atan())).atan()).sin();
                assert_eq!(sine(b, c, d, e, x).to_bits(), printed.to_bits());
            }
        }
    }

    #[test]
    fn psatan_error_against_arctan() {
        // Section 4.3.1: psatan is "almost identical" to arctan. Measured on [0, 1000] in steps of 5e-5 (odd
        // function, so the negative half is the same): the largest error is 0.014498 rad, at x = 1.312.
        let (mut worst, mut at) = (0.0f64, 0.0);
        for i in 0..=20_000_000u32 {
            let x = i as f64 * 5e-5;
            let err = (psatan(x) - x.atan()).abs();
            if err > worst {
                worst = err;
                at = x;
            }
        }
        assert!(
            (worst - 0.014498).abs() < 1e-6,
            "max |psatan - arctan| = {worst}"
        );
        assert!((at - 1.312).abs() < 1e-3, "at x = {at}");
        // odd, slope 1 at the origin, limit pi/2 as arctan
        assert_eq!(psatan(-0.7), -psatan(0.7));
        assert!((psatan(1e-8) / 1e-8 - 1.0).abs() < 1e-7);
        assert!((psatan(1e9) - std::f64::consts::FRAC_PI_2).abs() < 1e-8);
        // the psatan curve therefore stays within a few per cent of D of the exact one
        let gap = (0..4000)
            .map(|i| i as f64 * 1e-3)
            .map(|x| (sine_psatan(10.0, 1.3, 1.0, -1.0, x) - sine(10.0, 1.3, 1.0, -1.0, x)).abs());
        assert!(gap.fold(0.0, f64::max) < 0.05);
    }

    #[test]
    fn sharpness_term_vanishes_at_h_zero_and_keeps_the_slope() {
        let (b, c, d, e) = (8.0, 1.5, 2.0, 0.2);
        for x in [-0.4, 0.01, 0.2, 1.0] {
            assert_eq!(sine_sharp(b, c, d, e, 0.0, x), sine(b, c, d, e, x));
        }
        // (arctan Bx)^7 is of seventh order: the slope BCD at the origin is untouched (Figure 4.9).
        let h = 1e-6;
        let slope = (sine_sharp(b, c, d, e, 0.5, h) - sine_sharp(b, c, d, e, 0.5, -h)) / (2.0 * h);
        assert!((slope / (b * c * d) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn split_curvature_and_shifts() {
        let k = Curve {
            b: 9.0,
            c: 1.4,
            d: 3.0,
            e: 0.1,
            sh: 0.02,
            sv: -0.3,
        };
        // (4.54): E = E_o + dE right of x = 0, E_o - dE left of it
        assert_eq!(k.sine_split(0.5, 0.3), sine(9.0, 1.4, 3.0, 0.6, 0.32) - 0.3);
        assert_eq!(
            k.sine_split(0.5, -0.3),
            sine(9.0, 1.4, 3.0, -0.4, -0.28) - 0.3
        );
        // (4.50), (4.51): the curve's centre sits at X = -S_H, Y = S_V
        assert_eq!(k.sine(-0.02), -0.3);
        assert_eq!(k.cosine(-0.02), 3.0 - 0.3);
    }

    #[test]
    fn shape_factor_from_table_values() {
        // Table 4.1: C_y = 1.3. Its asymptote is D sin(0.65 pi); (4.52) "+" must give 1.3 back.
        let f = SineFeatures {
            peak: 3000.0,
            asymptote: 3000.0 * (0.65 * PI).sin(),
            peak_position: 0.1,
            slope: 1e5,
        };
        let (_, c, _, _) = sine_coefficients(&f, PeakBranch::Peaked).unwrap();
        assert!((c - 1.3).abs() < 1e-14);
        // A monotonic curve, C = 0.8 < 1, from the "-" sign.
        let f = SineFeatures {
            peak: 1.0,
            asymptote: (0.4 * PI).sin(),
            peak_position: f64::NAN,
            slope: 5.0,
        };
        let (b, c, d, e) = sine_coefficients(&f, PeakBranch::Monotonic).unwrap();
        assert!((c - 0.8).abs() < 1e-14);
        assert_eq!((d, e), (1.0, 0.0));
        assert!((b * c * d - 5.0).abs() < 1e-14);
    }

    #[test]
    fn features_round_trip() {
        for &(b, c, d, e) in &[
            (10.0, 1.3, 3000.0, -1.0),
            (25.3, 1.44, 4400.0, -0.22),
            (7.9, 1.9, 1.0, 0.6),
            (8.3, 2.13, 100.0, -6.0),
        ] {
            let f = sine_features(b, c, d, e).unwrap();
            // the peak is where it should be: y(x_m) = D
            assert!((sine(b, c, d, e, f.peak_position) - d).abs() < 1e-9 * d);
            let (b2, c2, d2, e2) = sine_coefficients(&f, PeakBranch::Peaked).unwrap();
            assert!(
                (b2 - b).abs() < 1e-10 * b
                    && (c2 - c).abs() < 1e-12
                    && d2 == d
                    && (e2 - e).abs() < 1e-9,
                "{b2} {c2} {d2} {e2}"
            );
            if c >= 2.0 {
                continue; // (4.62) returns C in [0, 2]: cos(pi C/2) does not tell C = 2.13 from 1.87
            }
            let f = cosine_features(b, c, d, e).unwrap();
            assert!(cosine(b, c, d, e, f.zero_crossing).abs() < 1e-9 * d);
            let h = 1e-4;
            let curv = (cosine(b, c, d, e, h) - 2.0 * d + cosine(b, c, d, e, -h)) / (h * h);
            assert!((curv / f.peak_curvature - 1.0).abs() < 1e-4);
            let (b2, c2, d2, e2) = cosine_coefficients(&f).unwrap();
            assert!(
                (b2 - b).abs() < 1e-10 * b
                    && (c2 - c).abs() < 1e-12
                    && d2 == d
                    && (e2 - e).abs() < 1e-9,
                "{b2} {c2} {d2} {e2}"
            );
        }
    }

    #[test]
    fn features_refuse_what_the_formulas_cannot_use() {
        let f = SineFeatures {
            peak: 1.0,
            asymptote: 1.2,
            peak_position: 0.1,
            slope: 10.0,
        };
        assert_eq!(
            sine_coefficients(&f, PeakBranch::Peaked).unwrap_err().name,
            "y_a/D"
        );
        let f = SineFeatures {
            peak: 1.0,
            asymptote: 0.5,
            peak_position: f64::NAN,
            slope: 10.0,
        };
        assert_eq!(
            sine_coefficients(&f, PeakBranch::Peaked).unwrap_err().name,
            "x_m"
        );
        assert!(sine_features(10.0, 0.9, 1.0, 0.0).is_err()); // no peak below C = 1
        assert!(sine_features(10.0, 1.3, 1.0, 1.0).is_err()); // E = 1: no asymptote
        assert!(cosine_coefficients(&CosineFeatures {
            peak: 1.0,
            asymptote: -0.2,
            zero_crossing: 0.3,
            peak_curvature: 2.0
        })
        .is_err());
        assert!(stiffness_factor(1.0, 0.0, 1.0).is_err());
    }

    #[test]
    fn cornering_stiffness_peaks_at_p2() {
        // Section 4.3.1 below (4.56): the maximum p_1 is attained at F_z = p_2; camber lowers it.
        let (p1, p2) = (110e3, 8000.0);
        assert_eq!(cornering_stiffness(p1, p2, 0.0, p2, 0.0), p1);
        assert!(
            cornering_stiffness(p1, p2, 0.0, 0.9 * p2, 0.0) < p1
                && cornering_stiffness(p1, p2, 0.0, 1.1 * p2, 0.0) < p1
        );
        assert!(cornering_stiffness(p1, p2, 5.0, p2, 0.1) < p1);
        // Exercise 4.2 data: C_F_alpha(4000) = 110e3 sin(2 arctan 0.5) = 110e3 * 0.8
        assert!((cornering_stiffness(p1, p2, 0.0, 4000.0, 0.0) - 88e3).abs() < 1e-9);
    }

    #[test]
    fn weighting_functions_behave_as_the_text_says() {
        let w = KappaOnFy {
            r_by1: 10.0,
            r_by2: 10.0,
            r_by3: 0.0,
            r_cy1: 1.0,
            e: 0.0,
            r_hy1: 0.02,
            r_hy2: 0.0,
            r_vy1: 0.0,
            r_vy2: 0.0,
            r_vy3: 0.0,
            r_vy4: 0.0,
            r_vy5: 0.0,
            r_vy6: 0.0,
        };
        // (4.66): unity at kappa = 0, i.e. pure side slip
        assert!((w.g(0.0, 0.1, 0.3) - 1.0).abs() < 1e-15);
        // positive, and with C = 1 tending to zero as kappa -> +-infinity
        for k in [-1e6, -1.0, -0.1, 0.3, 1e6] {
            assert!(w.g(k, 0.1, 0.0) > 0.0);
        }
        assert!(w.g(1e9, 0.1, 0.0) < 1e-7 && w.g(-1e9, 0.1, 0.0) < 1e-7);
        // a slight rise at moderate braking thanks to S_Hy_kappa, before the decay
        assert!(w.g(-0.02, 0.1, 0.0) > 1.0);
        // alpha -> 90 deg: B_y_kappa -> 0 and G stays 1
        assert!((w.g(0.5, 1e12, 0.0) - 1.0).abs() < 1e-9);
        // without the vertical shift, pure side slip returns F_yo
        assert_eq!(w.fy(1234.0, 0.0, 0.1, 0.0, 0.0, 1.0, 4000.0), 1234.0);
        // S_Vy_kappa: D_Vy_kappa sin[r_Vy5 arctan(r_Vy6 kappa)], odd in kappa, D at alpha = 0 = mu F_z r_Vy1
        let v = KappaOnFy {
            r_vy1: 0.05,
            r_vy5: 1.9,
            r_vy6: 10.0,
            ..w
        };
        assert!(
            (v.sv(0.3, 0.0, 0.0, 0.0, 1.0, 4000.0) - 200.0 * (1.9 * 3.0f64.atan()).sin()).abs()
                < 1e-9
        );
        let x = AlphaOnFx {
            r_bx1: 12.0,
            r_bx2: 8.0,
            r_cx1: 1.0,
            e: 0.0,
            r_hx1: 0.0,
        };
        assert_eq!(x.g(0.2, 0.0), 1.0);
        assert!(x.fx(-3000.0, -0.2, 0.3).abs() < 3000.0);
    }

    #[test]
    fn wheel_lock_forces_are_colinear_with_the_slip_velocity() {
        // (4.70): F_x/F_y = kappa/tan alpha = -1/tan alpha at kappa = -1; magnitude |F_xo(-1)|.
        for alpha in [0.05, 0.3, 1.2] {
            let (fx, fy) = lock_forces(-3500.0, alpha);
            assert!((fx / fy + 1.0 / f64::tan(alpha)).abs() < 1e-12 / alpha);
            assert!((fx.hypot(fy) - 3500.0).abs() < 1e-9);
        }
    }

    #[test]
    fn nan_in_nan_out() {
        assert!(sine(f64::NAN, 1.0, 1.0, 0.0, 0.1).is_nan());
        assert!(psatan(f64::NAN).is_nan());
        assert!(sine_sharp(1.0, 1.0, 1.0, 0.0, 1.0, f64::NAN).is_nan());
        assert!(weighting(1.0, 1.0, 0.0, 0.0, f64::NAN).is_nan());
    }
}
