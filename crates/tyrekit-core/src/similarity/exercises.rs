//! The data of Exercises 4.1 and 4.2 (end of section 4.3) as ready models, so that example scripts can print
//! and plot the results. Angles in the exercises are given in degrees; they are converted to rad here.

use super::{
    Condition, CurveReference, Laws, MomentTerms, Options, Shape, Similarity, SlipQuantities,
    Table41, TrailLaw,
};
use super::{LateralArgument, SigmaAbscissa};
use crate::curve::{sine_coefficients, Curve, ParamError, PeakBranch, SineFeatures};

/// Exercise 4.1: side force with F_x as input (4.41)-(4.46).
#[derive(Debug, Clone)]
pub struct Exercise41 {
    /// The model, n = 4 in (4.42a).
    pub model: Similarity<CurveReference>,
    /// Part 1 condition: F_z = 4000 N, mu = 0.9 (as `mu_y`), gamma = 4 deg.
    pub part1: Condition,
    /// Part 1 longitudinal force F_x = 2000 N.
    pub part1_fx: f64,
    /// Part 2 condition: mu = mu_o, F_z = F_zo, gamma = 0.
    pub part2: Condition,
    /// Part 2 slip angles 2, 4, 6, 8 deg [rad].
    pub part2_alphas: [f64; 4],
}

/// Exercise 4.1 with F_zo = 3000 N, mu_o = 0.8, C_F_alpha_o = 400 N/deg, C_F_gamma_o = 50 N/deg.
///
/// Figure 4.35, which holds the rest of the data (C_y, E_y and the shape of C_F_alpha(F_z)), is not in the
/// transcription of Pacejka (2012) used here. Stand-ins from Table 4.1: C_y = 1.3, E_y = -1 and c_2 = 1.33 in
/// (4.9), with c_1 chosen so that C_F_alpha(F_zo) = 400 N/deg (c_1 = 5.979). C_F_gamma = c_5 F_z is linear as the
/// exercise says. The M_z parts (not asked for) keep Table 4.1.
pub fn exercise_4_1() -> Result<Exercise41, ParamError> {
    let deg = 1f64.to_radians();
    let t = Table41 {
        fz0: 3000.0,
        mu_x0: 0.8,
        mu_y0: 0.8,
        ..Table41::default()
    };
    let c2 = t.c[1];
    let p2 = c2 * t.fz0; // (4.9)
    let p1 = 400.0 / deg / (2.0 * (t.fz0 / p2).atan()).sin(); // (4.9) at F_z = F_zo equal to 400 N/deg
    let mut c = t.c;
    c[0] = p1 / (c2 * t.fz0);
    c[4] = 50.0 / deg / t.fz0; // C_F_gamma = c_5 F_z, 50 N/deg at F_zo
    let t = Table41 { c, ..t };
    let opts = Options {
        lateral_argument: LateralArgument::Angle,
        n: 4.0,
        ..Options::default()
    };
    let model = Similarity::new(t.tyre()?, t.moment_terms(), opts)?;
    Ok(Exercise41 {
        model,
        part1: Condition {
            fz: 4000.0,
            mu_x: 0.9,
            mu_y: 0.9,
            gamma: 4.0 * deg,
        },
        part1_fx: 2000.0,
        part2: Condition {
            fz: 3000.0,
            mu_x: 0.8,
            mu_y: 0.8,
            gamma: 0.0,
        },
        part2_alphas: [2.0 * deg, 4.0 * deg, 6.0 * deg, 8.0 * deg],
    })
}

/// Exercise 4.2: Magic Formula reference curves from their features, then the similarity method.
#[derive(Debug, Clone)]
pub struct Exercise42 {
    /// Part 1: F_xo(kappa) coefficients, x = kappa.
    pub fx: Curve,
    /// Part 1: F_yo coefficients, x = tan alpha.
    pub fy: Curve,
    /// Part 1: M_zo coefficients, x = tan alpha (B < 0 as in 4.11).
    pub mz: Curve,
    /// The similarity model with these curves (abscissa tan alpha; theoretical slip with (4.30a)).
    pub model: Similarity<CurveReference>,
    /// Part 2 loads 2000, 4000, 6000 N (mu = mu_o, gamma = 0).
    pub loads: [f64; 3],
    /// Part 3 load 6000 N.
    pub combined_load: f64,
    /// Part 3 slip angles 2 and 8 deg [rad]; kappa from -1 to 1.
    pub combined_alphas: [f64; 2],
}

/// Exercise 4.2 from the data of Figures 4.36 and 4.37: F_zo = 4000 N; F_x: mu_xo = 1.1, peak 4400 N,
/// asymptote 3400 N at kappa_m = 0.07, C_F_kappa = 40 F_z; F_y: mu_yo = 1, peak 4000 N, asymptote 3400 N,
/// tan alpha_m = 0.15, C_F_alpha by (4.56) with p_1 = 110 kN/rad, p_2 = 8000 N; -M_z: peak 100 N m,
/// asymptote -20 N m, tan alpha_m = 0.07, t = 0.5e-5 F_z, C_M_alpha = t C_F_alpha; c_9 a_o = 2e-5 F_zo,
/// c_10 = 0.
///
/// Not given and irrelevant at gamma = 0: c_5, c_6, c_7, c_11 (set to 0); a_o = 0.08 m and b = 0.07 m from
/// Table 4.1 (only the product c_9 a_o enters). The lock protection of (4.27a) is 1e-3.
pub fn exercise_4_2() -> Result<Exercise42, ParamError> {
    let fz0 = 4000.0;
    let laws = Laws {
        p1: 110e3,
        p2: 8000.0,
        trail: TrailLaw::Proportional { per_newton: 0.5e-5 },
        c5: 0.0,
        c6: 0.0,
        c8: 40.0,
        b: 0.07,
        r_e: 0.3,
    };
    let t0 = 0.5e-5 * fz0;
    let cfa0 = crate::curve::cornering_stiffness(laws.p1, laws.p2, 0.0, fz0, 0.0); // (4.56)
    let fx = SineFeatures {
        peak: 4400.0,
        asymptote: 3400.0,
        peak_position: 0.07,
        slope: laws.c8 * fz0,
    };
    let fy = SineFeatures {
        peak: 4000.0,
        asymptote: 3400.0,
        peak_position: 0.15,
        slope: cfa0,
    };
    let minus_mz = SineFeatures {
        peak: 100.0,
        asymptote: -20.0,
        peak_position: 0.07,
        slope: t0 * cfa0,
    };
    let (bx, cx, dx, ex) = sine_coefficients(&fx, PeakBranch::Peaked)?; // (4.52), (4.53)
    let (by, cy, dy, ey) = sine_coefficients(&fy, PeakBranch::Peaked)?; // (4.52), (4.53)
    let (bz, cz, dz, ez) = sine_coefficients(&minus_mz, PeakBranch::Peaked)?; // (4.52), (4.53)
    let tyre = CurveReference::new(
        fz0,
        dx / fz0,
        dy / fz0,
        Shape { c: cx, e: ex },
        Shape { c: cy, e: ey },
        Shape { c: cz, e: ez },
        dz,
        laws,
    )?;
    let a0 = 0.08;
    let terms = MomentTerms {
        c7: 0.0,
        c9: 2e-5 * fz0 / a0,
        c10: 0.0,
        c11: 0.0,
        a0,
        b: 0.07,
    };
    let opts = Options {
        lateral_argument: LateralArgument::Tangent,
        slip: SlipQuantities::Theoretical {
            lock_eps: 1e-3,
            abscissa: SigmaAbscissa::Mirror,
        },
        n: 4.0,
    };
    let deg = 1f64.to_radians();
    Ok(Exercise42 {
        fx: Curve::new(bx, cx, dx, ex),
        fy: Curve::new(by, cy, dy, ey),
        mz: Curve::new(-bz, cz, dz, ez), // (4.11): B_zo = -C_M_alpha_o/(C_z D_zo)
        model: Similarity::new(tyre, terms, opts)?,
        loads: [2000.0, 4000.0, 6000.0],
        combined_load: 6000.0,
        combined_alphas: [2.0 * deg, 8.0 * deg],
    })
}
