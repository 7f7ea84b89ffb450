use super::exercises::{exercise_4_1, exercise_4_2};
use super::*;
use crate::curve::sine;

fn table() -> Similarity<CurveReference> {
    let t = Table41::default();
    Similarity::new(t.tyre().unwrap(), t.moment_terms(), Options::default()).unwrap()
}

fn with(opts: Options) -> Similarity<CurveReference> {
    let t = Table41::default();
    Similarity::new(t.tyre().unwrap(), t.moment_terms(), opts).unwrap()
}

fn at(fz: f64, mu_x: f64, mu_y: f64, gamma: f64) -> Condition {
    Condition {
        fz,
        mu_x,
        mu_y,
        gamma,
    }
}

fn slope(f: impl Fn(f64) -> f64) -> f64 {
    let h = 1e-7;
    (f(h) - f(-h)) / (2.0 * h)
}

#[test]
fn table_4_1_reference_values() {
    // (4.9) with c_1 = 8, c_2 = 1.33, F_zo = 3000 N: C_F_alpha_o = 30664.596 N/rad (hand-computed);
    // (4.12): D_zo = c_3 a_o mu_yo F_zo = 0.25 * 0.08 * 3000 = 60 N m; (4.20b): C_F_kappa_o = 15 * 3000 N.
    let s = table();
    let r = s.reference();
    assert!((r.c_f_alpha(3000.0) - 30664.596048972515).abs() < 1e-8);
    assert!((r.peak_factors().2 - 60.0).abs() < 1e-12);
    assert_eq!(r.c_f_kappa(3000.0), 45000.0);
    // (4.13), (4.14): t = c_4 a_o at F_zo = 0.04 m, and a grows with sqrt(F_z)
    assert!((s.trail(3000.0) - 0.04).abs() < 1e-15);
    assert!((s.trail(12000.0) - 0.08).abs() < 1e-15);
    // (4.7), (4.11): the curves' slopes at the origin are the stiffnesses
    assert!((slope(|a| r.fy0(a)) / 30664.596048972515 - 1.0).abs() < 1e-7);
    assert!((slope(|a| r.mz0(a)) / (-0.04 * 30664.596048972515) - 1.0).abs() < 1e-7);
    assert!((slope(|k| r.fx0(k)) / 45000.0 - 1.0).abs() < 1e-7);
}

#[test]
fn manipulations_keep_the_slope_at_the_origin() {
    // (4.3) and its generalisation: after stretching, dF_y/dalpha at 0 is C_F_alpha(F_z) whatever mu.
    for opts in [
        Options::default(),
        Options {
            lateral_argument: LateralArgument::Tangent,
            ..Options::default()
        },
    ] {
        let s = with(opts);
        let r = s.reference();
        for (fz, mu) in [(1500.0, 1.0), (3000.0, 0.6), (6000.0, 1.2)] {
            let c = at(fz, mu * 1.26, mu, 0.0);
            assert!((slope(|a| s.fy_pure(&c, a)) / r.c_f_alpha(fz) - 1.0).abs() < 1e-6);
            assert!((slope(|k| s.fx_pure(&c, k)) / r.c_f_kappa(fz) - 1.0).abs() < 1e-6);
            assert!((-slope(|a| s.mz_pure(&c, a)) / r.c_m_alpha(fz) - 1.0).abs() < 1e-6);
        }
    }
}

#[test]
fn pure_slip_is_the_reference_at_the_reference_condition() {
    let s = table();
    let r = s.reference();
    let c = at(3000.0, 1.26, 1.0, 0.0);
    for x in [-0.3, -0.05, 0.0, 0.02, 0.2, 1.0] {
        assert!((s.fy_pure(&c, x) - r.fy0(x)).abs() < 1e-9);
        assert!((s.mz_pure(&c, x) - r.mz0(x)).abs() < 1e-9);
        assert!((s.fx_pure(&c, x) - r.fx0(x)).abs() < 1e-9);
    }
}

#[test]
fn peak_follows_friction_and_load() {
    // (4.1), (4.15): the curve is stretched by mu_y F_z/(mu_yo F_zo); with D_yo = mu_yo F_zo the new peak is
    // mu_y F_z (Figure 4.3: F_z = 1500 N, mu = 1 -> 1500 N).
    let s = table();
    for (fz, mu) in [(1500.0, 1.0), (4500.0, 0.7)] {
        let c = at(fz, 1.26, mu, 0.0);
        let peak = (0..20000)
            .map(|i| s.fy_pure(&c, i as f64 * 2e-5))
            .fold(f64::MIN, f64::max);
        assert!((peak / (mu * fz) - 1.0).abs() < 1e-6, "{peak}");
    }
}

#[test]
fn camber_shifts_the_side_force_and_adds_the_residual_torque() {
    let s = table();
    let r = s.reference();
    let gamma = 2f64.to_radians();
    for fz in [1500.0, 3000.0] {
        let c = at(fz, 1.26, 1.0, gamma);
        // (4.17), (4.18): F_y vanishes at alpha = -S_Hy = -(C_F_gamma/C_F_alpha) gamma
        let shy = r.c_f_gamma(fz) / r.c_f_alpha(fz) * gamma;
        assert!(s.fy_pure(&c, -shy).abs() < 1e-9);
        // text above (4.19): at alpha = 0 the moment equals C_M_gamma gamma (the shifted curve is linear only to
        // first order: the gap is of order gamma^3 and shrinks 8-fold when gamma is halved)
        let gap = |g: f64| s.mz_pure(&at(fz, 1.26, 1.0, g), 0.0) - r.c_m_gamma(fz) * g;
        assert!(
            gap(gamma).abs() < 1e-3 * (r.c_m_gamma(fz) * gamma).abs(),
            "{}",
            gap(gamma)
        );
        assert!(
            (gap(gamma) / gap(0.5 * gamma) - 8.0).abs() < 0.1,
            "{}",
            gap(gamma) / gap(0.5 * gamma)
        );
        // (4.19): where F_y = 0 what remains is the residual torque (C_M_gamma + t C_F_gamma) gamma, decayed (4.26)
        let mzr =
            (r.c_m_gamma(fz) + s.trail(fz) * r.c_f_gamma(fz)) * gamma / (1.0 + 100.0 * shy * shy);
        assert!((s.mz_pure(&c, -shy) - mzr).abs() < 1e-9);
        // (4.20a): C_F_gamma = c_5 F_z, C_M_gamma = c_6 b^2/r_e c_8 F_z
        assert!((r.c_m_gamma(fz) - 0.3 * 0.07 * 0.07 / 0.3 * 15.0 * fz).abs() < 1e-9);
    }
    // F_x is not affected by camber (section 4.2.1)
    assert_eq!(
        s.fx_pure(&at(2000.0, 1.26, 1.0, 0.1), 0.1),
        s.fx_pure(&at(2000.0, 1.26, 1.0, 0.0), 0.1)
    );
}

#[test]
fn combined_slip_recovers_pure_slip() {
    // Section 4.2.2, extreme case (1). With the Tangent abscissa the pure-slip curves take tan alpha*, as the
    // combined model does. Camber is left out of M_z: (4.26) decays the residual torque with alpha^2 while
    // (4.40) uses (sigma_eq^y)^2, so the two differ by design of Pacejka (2012).
    let slips = [
        SlipQuantities::Practical,
        SlipQuantities::Theoretical {
            lock_eps: 1e-3,
            abscissa: SigmaAbscissa::Direct,
        },
        SlipQuantities::Theoretical {
            lock_eps: 1e-3,
            abscissa: SigmaAbscissa::Mirror,
        },
    ];
    for slip in slips {
        let s = with(Options {
            lateral_argument: LateralArgument::Tangent,
            slip,
            n: 4.0,
        });
        for (fz, gamma) in [(3000.0, 0.0), (1800.0, 0.0), (4200.0, 0.03)] {
            let c = at(fz, 1.1, 0.9, gamma);
            for alpha in [-0.2, 0.01, 0.1, 0.5] {
                let f = s.combined(&c, 0.0, alpha);
                let tol = 1e-3 * fz; // the lock protection enters (4.27) at kappa = 0 as 1/(1 + 1e-3)
                assert!(
                    (f.fy - s.fy_pure(&c, alpha)).abs() < tol,
                    "{slip:?} {fz} {alpha}"
                );
                assert_eq!(f.fx, 0.0);
                if gamma == 0.0 {
                    assert!((f.mz - s.mz_pure(&c, alpha)).abs() < 1e-4 * fz);
                }
            }
        }
    }
    // pure longitudinal slip, practical quantities: exactly (4.21)
    let s = with(Options {
        slip: SlipQuantities::Practical,
        ..Options::default()
    });
    let c = at(2500.0, 1.0, 0.9, 0.0);
    for k in [-0.9, -0.1, 0.05, 0.4] {
        let f = s.combined(&c, k, 0.0);
        assert_eq!((f.fx, f.fy), (s.fx_pure(&c, k), 0.0));
    }
    // theoretical quantities with (4.30a): the braking side is the reference curve itself (section 4.2.2); at the
    // reference load and mu_x = mu_xo (and for any load with the linear C_F_kappa of 4.20b)
    let s = with(Options {
        slip: SlipQuantities::Theoretical {
            lock_eps: 1e-12,
            abscissa: SigmaAbscissa::Mirror,
        },
        ..Options::default()
    });
    for fz in [3000.0, 5000.0] {
        let c = at(fz, 1.26, 1.0, 0.0);
        for k in [-0.9, -0.3, -0.02] {
            assert!((s.combined(&c, k, 0.0).fx - s.fx_pure(&c, k)).abs() < 1e-6);
        }
    }
}

#[test]
fn locked_wheel_force_opposes_the_slip_velocity() {
    // Sections 4.2.2 and 4.3.1: at wheel lock the force opposes V_s when mu_yo sin(pi C_y/2) = mu_xo sin(pi C_x/2).
    // Table 4.1 nearly satisfies it (1.26 sin(0.75 pi) = 0.89095 vs sin(0.65 pi) = 0.89101); make it exact.
    let mu_x0 = (0.65 * std::f64::consts::PI).sin() / (0.75 * std::f64::consts::PI).sin();
    let build = |mu_x0: f64| {
        let t = Table41 {
            mu_x0,
            ..Table41::default()
        };
        let slip = SlipQuantities::Theoretical {
            lock_eps: 1e-9,
            abscissa: SigmaAbscissa::Direct,
        };
        Similarity::new(
            t.tyre().unwrap(),
            t.moment_terms(),
            Options {
                slip,
                ..Options::default()
            },
        )
        .unwrap()
    };
    let misalignment = |s: &Similarity<CurveReference>, mu_x: f64, alpha: f64| {
        let f = s.combined(&at(3000.0, mu_x, 1.0, 0.0), -1.0, alpha);
        // slip vector (kappa, tan alpha) = (-1, tan alpha); F parallel to it means opposite to V_s (book axes)
        let (fa, sa) = (f.fy.atan2(f.fx), alpha.tan().atan2(-1.0));
        (fa - sa).abs()
    };
    let s = build(mu_x0);
    for alpha in [0.05, 0.2, 0.6, 1.2] {
        assert!(misalignment(&s, mu_x0, alpha) < 1e-6, "{alpha}");
    }
    // and it does not when the asymptotes differ (mu_xo = 1.0)
    let s = build(1.0);
    assert!(misalignment(&s, 1.0, 0.2) > 1e-2);
    // (4.30) has no abscissa for sigma >= 1: NaN, not a wrong number
    let t = Table41::default();
    let slip = SlipQuantities::Theoretical {
        lock_eps: 1e-3,
        abscissa: SigmaAbscissa::Inverse,
    };
    let s = Similarity::new(
        t.tyre().unwrap(),
        t.moment_terms(),
        Options {
            slip,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(s
        .combined(&at(3000.0, 1.26, 1.0, 0.0), -1.0, 0.1)
        .fx
        .is_nan());
    assert!(s
        .combined(&at(3000.0, 1.26, 1.0, 0.0), -0.1, 0.1)
        .fx
        .is_finite());
}

#[test]
fn combined_moment_terms_of_fx() {
    // (4.32), (4.39): with camber and friction terms off, c_9 a_o F_x F_y/F_zo is the only change
    let t = Table41::default();
    let base = Similarity::new(
        t.tyre().unwrap(),
        MomentTerms {
            c9: 0.0,
            ..t.moment_terms()
        },
        Options::default(),
    )
    .unwrap();
    let with_c9 = table();
    let c = at(3000.0, 1.26, 1.0, 0.0);
    let (a, b) = (
        base.combined(&c, -0.1, 0.05),
        with_c9.combined(&c, -0.1, 0.05),
    );
    assert_eq!((a.fx, a.fy), (b.fx, b.fy));
    assert!((a.mz - 0.3 * 0.08 * b.fx * b.fy / 3000.0 - b.mz).abs() < 1e-9);
}

#[test]
fn fx_input_stiffness_limits() {
    // Section 4.2.3 below (4.44): C_F_alpha vanishes as F_x -> mu F_z and equals mu F_z at F_x = -mu F_z;
    // with F_x = 0 it is the free-rolling C_F_alpha(F_z).
    let s = table();
    for n in [2.0, 3.0, 4.0, 8.0] {
        let s = with(Options {
            n,
            ..Options::default()
        });
        let (fz, mu) = (2500.0, 0.9);
        assert!(s.fx_input_cornering_stiffness(fz, mu, mu * fz).abs() < 1e-9);
        assert!((s.fx_input_cornering_stiffness(fz, mu, -mu * fz) - mu * fz).abs() < 1e-9);
        assert!(
            (s.fx_input_cornering_stiffness(fz, mu, 0.0) - s.reference().c_f_alpha(fz)).abs()
                < 1e-9
        );
        let near: Vec<f64> = (1..8)
            .map(|k| s.fx_input_cornering_stiffness(fz, mu, (1.0 - 0.1f64.powi(k)) * mu * fz))
            .collect();
        assert!(near.windows(2).all(|w| w[1] < w[0] && w[1] > 0.0));
    }
    assert!(s.fx_input_cornering_stiffness(2500.0, 0.9, 2300.0).is_nan());
}

#[test]
fn fx_input_side_force() {
    let s = table();
    let (fz, mu) = (3500.0, 0.85);
    for fx in [-2000.0, -500.0, 0.0, 1500.0, 2900.0] {
        let c = at(fz, mu, mu, 0.0);
        // the phi_x operation leaves the slope at the origin at (4.42)
        let k = slope(|a| s.fy_fx_input(&c, fx, a));
        assert!(
            (k / s.fx_input_cornering_stiffness(fz, mu, fx) - 1.0).abs() < 1e-6,
            "{fx}"
        );
        // the peak is lowered by phi_x (4.41): phi_x mu F_z, as D_yo = mu_o F_zo
        let peak = (0..20000)
            .map(|i| s.fy_fx_input(&c, fx, i as f64 * 1e-4))
            .fold(f64::MIN, f64::max);
        let phi = (mu * mu * fz * fz - fx * fx).sqrt() / (mu * fz);
        assert!((peak / (phi * mu * fz) - 1.0).abs() < 1e-6);
    }
    // F_x = 0 at the reference condition: the reference curve and moment
    let c = at(3000.0, 1.0, 1.0, 0.0);
    for a in [0.02, 0.1, 0.4] {
        assert!((s.fy_fx_input(&c, 0.0, a) - s.reference().fy0(a)).abs() < 1e-9);
        assert!((s.mz_fx_input(&c, 0.0, a) - s.reference().mz0(a)).abs() < 1e-9);
    }
    // at full braking or driving there is no side force left; beyond it no answer
    assert_eq!(s.fy_fx_input(&c, -3000.0, 0.1), 0.0);
    assert_eq!(s.fy_fx_input(&c, 3000.0, 0.1), 0.0);
    assert!(s.fy_fx_input(&c, 3100.0, 0.1).is_nan());
    // (4.48): camber residual torque scaled by phi_x at alpha = 0 (no F_x moment terms: c_10 = 0, and F_y(0) = 0
    // needs no camber: use gamma with F_x = 0)
    let g = 0.02;
    let cg = at(3000.0, 1.0, 1.0, g);
    assert!((s.mz_fx_input(&cg, 0.0, 0.0) - s.mz_pure(&cg, 0.0)).abs() < 1e-9);
    assert!((s.fy_fx_input(&cg, 0.0, 0.1) - s.fy_pure(&cg, 0.1)).abs() < 1e-9);
}

#[test]
fn exercise_4_2_coefficients() {
    // Part 1 from Figures 4.36, 4.37 with (4.52), (4.53), (4.56); hand-computed values.
    let ex = exercise_4_2().unwrap();
    let close = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs().max(1.0);
    assert!(
        close(ex.fx.b, 25.291444266799182)
            && close(ex.fx.c, 1.4377840972637523)
            && ex.fx.d == 4400.0
    );
    assert!(close(ex.fx.e, -0.22204768200338412));
    assert!(
        close(ex.fy.b, 16.257715250452566)
            && close(ex.fy.c, 1.353203673522796)
            && ex.fy.d == 4000.0
    );
    assert!(close(ex.fy.e, 0.10966059581870825));
    assert!(
        close(ex.mz.b, -8.269944390881854) && close(ex.mz.c, 2.12818843369795) && ex.mz.d == 100.0
    );
    assert!(close(ex.mz.e, -6.108354906256711));
    // the curves have the features the figures give
    let r = ex.model.reference();
    assert!(close(r.fx0(0.07), 4400.0) && close(r.fy0(0.15), 4000.0) && close(r.mz0(0.07), -100.0));
    assert!((r.fx0(1e7) - 3400.0).abs() < 1e-3 && (r.fy0(1e7) - 3400.0).abs() < 1e-3);
    assert!((r.mz0(1e7) - 20.0).abs() < 1e-3);
    assert!(close(slope(|k| r.fx0(k)), 160e3) && close(slope(|a| r.fy0(a)), 88e3));
    assert!((slope(|a| r.mz0(a)) + 1760.0).abs() < 1e-4);
    // the reference curve is (4.49) with these coefficients
    assert_eq!(r.fy0(0.1), sine(ex.fy.b, ex.fy.c, ex.fy.d, ex.fy.e, 0.1));
    // part 2: peaks mu F_z and the cornering stiffness of (4.56) at each load
    for fz in ex.loads {
        let c = at(fz, 1.1, 1.0, 0.0);
        let peak = (1..4000)
            .map(|i| ex.model.fy_pure(&c, (i as f64 * 1e-4).atan()))
            .fold(f64::MIN, f64::max);
        assert!((peak / fz - 1.0).abs() < 1e-6);
        let cfa = crate::curve::cornering_stiffness(110e3, 8000.0, 0.0, fz, 0.0);
        assert!((slope(|a| ex.model.fy_pure(&c, a)) / cfa - 1.0).abs() < 1e-6);
    }
    // part 3: combined curves are computable over kappa in [-1, 1], including the locked wheel
    let c = at(ex.combined_load, 1.1, 1.0, 0.0);
    for alpha in ex.combined_alphas {
        for i in 0..=200 {
            let f = ex.model.combined(&c, -1.0 + i as f64 * 0.01, alpha);
            assert!(f.fx.is_finite() && f.fy.is_finite() && f.mz.is_finite());
            assert!(f.fx.hypot(f.fy) <= 1.1 * 6000.0 * 1.0001);
        }
    }
}

#[test]
fn exercise_4_1_data() {
    // C_F_alpha_o = 400 N/deg, C_F_gamma_o = 50 N/deg, converted to N/rad (the exercise's note).
    let ex = exercise_4_1().unwrap();
    let r = ex.model.reference();
    let per_deg = 180.0 / std::f64::consts::PI;
    assert!((r.c_f_alpha(3000.0) - 400.0 * per_deg).abs() < 1e-8);
    assert!((r.c_f_gamma(3000.0) - 50.0 * per_deg).abs() < 1e-9);
    assert!((r.c_f_gamma(4000.0) - 50.0 * per_deg * 4.0 / 3.0).abs() < 1e-9); // linear in F_z
                                                                              // part 1: mu = 0.9, F_z = 4000 N, F_x = 2000 N: peak of F_y = phi_x mu F_z = sqrt(3600^2 - 2000^2)
    let c = ex.part1;
    let peak = (0..20000)
        .map(|i| {
            ex.model
                .fy_fx_input(&c, ex.part1_fx, -0.2 + i as f64 * 5e-5)
        })
        .fold(f64::MIN, f64::max);
    assert!((peak - (3600f64.powi(2) - 2000f64.powi(2)).sqrt()).abs() < 1e-3);
    // part 2: F_y(F_x) single valued between -mu F_z cos alpha and mu F_z, zero at full drive
    let c = ex.part2;
    for alpha in ex.part2_alphas {
        let lo = -0.8 * 3000.0 * alpha.cos();
        let ys: Vec<f64> = (0..=100)
            .map(|i| (lo + (2400.0 - lo) * i as f64 / 100.0).min(2400.0))
            .map(|fx| ex.model.fy_fx_input(&c, fx, alpha))
            .collect();
        assert!(ys.iter().all(|y| y.is_finite() && *y >= 0.0), "{ys:?}");
        assert_eq!(*ys.last().unwrap(), 0.0);
    }
}

#[test]
fn invalid_parameters_are_refused_and_nan_propagates() {
    let t = Table41 {
        fz0: -1.0,
        ..Table41::default()
    };
    assert_eq!(t.tyre().unwrap_err().name, "F_zo");
    let t = Table41 {
        ey: 1.5,
        ..Table41::default()
    };
    assert_eq!(t.tyre().unwrap_err().name, "E_y");
    let t = Table41::default();
    let bad = Options {
        slip: SlipQuantities::Theoretical {
            lock_eps: 0.0,
            abscissa: SigmaAbscissa::Direct,
        },
        ..Options::default()
    };
    assert!(Similarity::new(t.tyre().unwrap(), t.moment_terms(), bad).is_err());
    assert!(Similarity::new(
        t.tyre().unwrap(),
        t.moment_terms(),
        Options {
            n: f64::NAN,
            ..Options::default()
        }
    )
    .is_err());
    let s = table();
    assert!(s.fy_pure(&at(f64::NAN, 1.0, 1.0, 0.0), 0.1).is_nan());
    assert!(s.fy_pure(&at(3000.0, 1.0, 1.0, 0.0), f64::NAN).is_nan());
    assert!(s
        .combined(&at(3000.0, 1.0, 1.0, 0.0), f64::NAN, 0.1)
        .fy
        .is_nan());
    assert!(s
        .fy_fx_input(&at(3000.0, 1.0, 1.0, 0.0), f64::NAN, 0.1)
        .is_nan());
    assert!(s.fx_pure(&at(3000.0, -1.0, 1.0, 0.0), 0.1).is_nan());
    assert_eq!(
        s.combined(&at(0.0, 1.0, 1.0, 0.0), 0.1, 0.1),
        Forces {
            fx: 0.0,
            fy: 0.0,
            mz: 0.0
        }
    );
}

#[test]
fn mf_tyre_as_reference() {
    // Reference curves from an MF 6.1 tyre at FNOMIN: pure slip there is the MF curve itself, and at other loads
    // the slope at the origin follows the MF cornering stiffness of that load (4.3); the MF curve's own slope at
    // alpha = 0 is not exactly K_y_alpha (shifts S_Hy, S_Vy), so the ratios are compared.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/tir/PacejkaBook_App3_205_60R15.tir");
    let tyre = crate::tir::read_tir(&path).unwrap();
    let model = crate::mf::Model::new(tyre.params.clone(), crate::mf::Options::default()).unwrap();
    let mf = MfReference::new(model.clone(), 16.7).unwrap();
    let fz0 = mf.fz0();
    let terms = MomentTerms {
        c7: 0.0,
        c9: 0.0,
        c10: 0.0,
        c11: 0.0,
        a0: 0.0,
        b: 0.0,
    };
    let (mux, muy) = (mf.mu_x0(), mf.mu_y0());
    let s = Similarity::new(mf, terms, Options::default()).unwrap();
    let p = tyre.params.INFLPRES;
    let eval = |fz: f64, kappa: f64, alpha: f64| {
        model.evaluate(&crate::mf::Input {
            fz,
            kappa,
            alpha,
            gamma: 0.0,
            phit: 0.0,
            vx: 16.7,
            p,
            omega: None,
        })
    };
    let c = at(fz0, mux, muy, 0.0);
    for a in [-0.1, 0.03, 0.2] {
        assert!((s.fy_pure(&c, a) - eval(fz0, 0.0, a).fy).abs() < 1e-9);
        assert!((s.mz_pure(&c, a) - eval(fz0, 0.0, a).mz).abs() < 1e-9);
        assert!((s.fx_pure(&c, a) - eval(fz0, a, 0.0).fx).abs() < 1e-9);
    }
    let h = 1e-6;
    let k0 = (eval(fz0, 0.0, h).fy - eval(fz0, 0.0, -h).fy) / (2.0 * h);
    for fz in [0.5 * fz0, 1.5 * fz0] {
        let c = at(fz, mux, muy, 0.0);
        let k = (s.fy_pure(&c, h) - s.fy_pure(&c, -h)) / (2.0 * h);
        assert!(
            (k / k0 - eval(fz, 0.0, 0.0).kya / eval(fz0, 0.0, 0.0).kya).abs() < 1e-6,
            "{fz}"
        );
    }
    assert!(MfReference::new(model, 0.0).is_err());
}
