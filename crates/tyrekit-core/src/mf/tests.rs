//! Engine tests against values computed elsewhere: hand-worked book values and the limiting cases Pacejka (2012)
//! states.
//! (The MFeval reference outputs are checked by the Python test suite, tests/test_reference_mfeval.py.)

use super::point::equations::{self as eq, Point, PureLateral, Vertical62, Zeta};
use super::point::inputs;
use super::*;
use crate::params::Params;
use crate::test_rng::Rng;

/// A round-number parameter set for working the printed equations by hand.
fn hand_params() -> Params {
    let mut p = Params::default();
    for (name, value) in [
        ("FNOMIN", 4000.0),
        ("LFZO", 1.0),
        ("UNLOADED_RADIUS", 0.3),
        ("LONGVL", 16.0),
        ("NOMPRES", 200000.0),
        ("PCX1", 1.6),
        ("PDX1", 1.0),
        ("PDX2", -0.1),
        ("PDX3", 2.0),
        ("PEX1", 0.2),
        ("PEX2", 0.0),
        ("PEX3", 0.0),
        ("PEX4", 0.1),
        ("PKX1", 20.0),
        ("PKX2", 0.0),
        ("PKX3", 0.0),
        ("PHX1", 0.001),
        ("PHX2", 0.0),
        ("PVX1", 0.01),
        ("PVX2", 0.0),
        ("PPX1", 0.0),
        ("PPX2", 0.0),
        ("PPX3", 0.0),
        ("PPX4", 0.0),
        ("RBX1", 12.0),
        ("RBX2", 10.0),
        ("RBX3", 0.0),
        ("RCX1", 1.0),
        ("REX1", 0.0),
        ("REX2", 0.0),
        ("RHX1", 0.0),
        ("PCY1", 1.3),
        ("PDY1", 0.9),
        ("PDY2", -0.1),
        ("PDY3", 1.0),
        ("PEY1", -0.5),
        ("PEY2", 0.0),
        ("PEY3", 0.1),
        ("PEY4", 0.0),
        ("PEY5", 0.0),
        ("PKY1", -15.0),
        ("PKY2", 1.5),
        ("PKY3", 0.2),
        ("PKY4", 2.0),
        ("PKY5", 0.0),
        ("PKY6", -1.0),
        ("PKY7", 0.0),
        ("PHY1", 0.002),
        ("PHY2", 0.0),
        ("PVY1", 0.01),
        ("PVY2", 0.0),
        ("PVY3", -0.2),
        ("PVY4", 0.0),
        ("PPY1", 0.0),
        ("PPY2", 0.0),
        ("PPY3", 0.0),
        ("PPY4", 0.0),
        ("PPY5", 0.0),
        ("RBY1", 10.0),
        ("RBY2", 8.0),
        ("RBY3", 0.0),
        ("RBY4", 0.0),
        ("RCY1", 1.0),
        ("REY1", 0.0),
        ("REY2", 0.0),
        ("RHY1", 0.0),
        ("RHY2", 0.0),
        ("RVY1", 0.05),
        ("RVY2", 0.0),
        ("RVY3", 0.0),
        ("RVY4", 10.0),
        ("RVY5", 2.0),
        ("RVY6", 10.0),
        ("QBZ1", 10.0),
        ("QBZ2", 0.0),
        ("QBZ3", 0.0),
        ("QBZ4", 0.7),
        ("QBZ5", 0.5),
        ("QBZ6", 2.0),
        ("QBZ9", 0.0),
        ("QBZ10", 0.5),
        ("QCZ1", 1.1),
        ("QDZ1", 0.1),
        ("QDZ2", 0.0),
        ("QDZ3", 0.5),
        ("QDZ4", 1.0),
        ("QDZ6", 0.002),
        ("QDZ7", 0.0),
        ("QDZ8", -0.1),
        ("QDZ9", 0.0),
        ("QDZ10", 0.0),
        ("QDZ11", 0.0),
        ("QEZ1", -1.0),
        ("QEZ2", 0.0),
        ("QEZ3", 0.0),
        ("QEZ4", 0.2),
        ("QEZ5", 0.0),
        ("QHZ1", 0.001),
        ("QHZ2", 0.0),
        ("QHZ3", 0.0),
        ("QHZ4", 0.0),
        ("PPZ1", 0.0),
        ("PPZ2", 0.0),
        ("SSZ1", 0.02),
        ("SSZ2", 0.01),
        ("SSZ3", 0.1),
        ("SSZ4", 0.0),
        ("QSX1", 0.01),
        ("QSX2", 0.5),
        ("QSX3", 0.05),
        ("QSX4", 0.0),
        ("QSX5", 0.0),
        ("QSX6", 0.0),
        ("QSX7", 0.0),
        ("QSX8", 0.0),
        ("QSX9", 0.0),
        ("QSX10", 0.0),
        ("QSX11", 0.0),
        ("PPMX1", 0.0),
        ("QSY1", 0.01),
        ("QSY2", 0.0),
        ("QSY3", 0.001),
        ("QSY4", 0.0),
        ("QSY5", 0.0),
        ("QSY6", 0.0),
        ("QSY7", 0.85),
        ("QSY8", -0.4),
        ("LMUX", 0.9),
        ("LMUY", 0.8),
        ("LMUV", 0.1),
        ("LKX", 1.0),
        ("LKY", 1.0),
        ("LCX", 1.0),
        ("LCY", 1.0),
        ("LEX", 1.0),
        ("LEY", 1.0),
        ("LHX", 1.0),
        ("LHY", 1.0),
        ("LVX", 1.0),
        ("LVY", 1.0),
        ("LKYC", 1.0),
        ("LKZC", 1.0),
        ("LTR", 1.0),
        ("LRES", 1.0),
        ("LXAL", 1.0),
        ("LYKA", 1.0),
        ("LVYKA", 1.0),
        ("LS", 1.0),
        ("LMX", 1.0),
        ("LVMX", 1.0),
        ("LMY", 1.0),
    ] {
        assert!(p.set(name, value), "{name}");
    }
    p
}

/// The equations' processing of `input` (docs/inputs-and-limits.md#order), (4.E1)-(4.E8).
fn prepare(m: &Model, input: &Input) -> Point {
    eq::prepare(m, &inputs(input))
}

/// F_x0 (4.E9) at `pt` without spin.
fn pure_fx0(m: &Model, pt: &Point) -> f64 {
    let c = eq::longitudinal_curve(m, pt, &Zeta::none());
    eq::longitudinal_pure(m, pt, &c, c.curve.value()).fx0
}

/// F_y0 (4.E19) at `pt`, at the actual camber or with gamma* = 0 (`flat`), with the spin factors `z`.
fn pure_lateral(m: &Model, pt: &Point, flat: bool, z: &Zeta) -> PureLateral {
    let gamma_s = if flat { 0.0 } else { pt.gamma_s };
    let kya = eq::cornering_stiffness(m, pt, gamma_s, z.z3);
    let c = eq::lateral_curve(m, pt, flat, z, kya);
    eq::lateral_pure(m, pt, &c, c.curve.value())
}

fn point(fz: f64, kappa: f64, alpha: f64, gamma: f64) -> Input {
    Input {
        fz,
        kappa,
        alpha,
        gamma,
        phit: 0.0,
        vx: 20.0,
        p: 230000.0,
        omega: None,
    }
}

fn close(ours: f64, hand: f64, what: &str) {
    assert!(
        (ours - hand).abs() <= 1e-12 * hand.abs() + 1e-12,
        "{what}: ours {ours}, by hand {hand}"
    );
}

// The hand values below were worked from the printed equations (4.E1)-(4.E78), errata of docs/errata.md applied,
// with A_mu = 10, epsilon_V = 0.1, alpha* = tan(alpha) sgn V_x, gamma* = sin(gamma), lambda_muV = 0.1, in a
// separate transcription written for this purpose (not by this engine). E.g. for Fx0 at kappa = 0.08, alpha = 0:
// df_z = 0.25, mu_x = (1.0 - 0.1*0.25)*0.9/(1 + 0.1*1.6/16) = 0.86881188..., D_x = 4344.06, K_x = 100000,
// B_x = K_x/(1.6 D_x) = 14.387..., kappa_x = 0.081, E_x = 0.2*(1 - 0.1) = 0.18, S_Vx = 5000*0.01*lambda'_mux.

#[test]
fn book_pure_slip_matches_hand_worked_values() {
    let model = Model::new(hand_params(), Options::book()).unwrap();
    let fx0 = model.evaluate(&point(5000.0, 0.08, 0.0, 0.0)).fx; // G_x_alpha = 1 at alpha = 0
    close(fx0, 4278.748837657933, "Fx0");
    let pure_lat = model.evaluate(&point(5000.0, 0.0, 0.05, 0.03));
    close(pure_lat.fy, -2546.6283466667082, "Fy0"); // G_y_kappa = 1, S_Vy_kappa = 0 at kappa = 0
    close(pure_lat.t, 0.0317329922836046, "t0");
    close(pure_lat.mzr, -1.0720135739552958, "Mzr0");
    let mut p = hand_params();
    for s in ["SSZ1", "SSZ2", "SSZ3"] {
        p.set(s, 0.0);
    }
    let mz0 = Model::new(p, Options::book())
        .unwrap()
        .evaluate(&point(5000.0, 0.0, 0.05, 0.03))
        .mz;
    close(mz0, 77.18284384565618, "Mz0 (4.E31)"); // s = 0 removes s F_x, leaving -t0 F_y0(gamma = 0) + M_zr0
}

#[test]
fn book_combined_slip_and_moments_match_hand_worked_values() {
    let model = Model::new(hand_params(), Options::book()).unwrap();
    let o = model.evaluate(&point(5000.0, 0.08, 0.05, 0.03));
    close(o.fx, 3862.6870061187865, "Fx");
    close(o.fy, -1889.357039061593, "Fy");
    close(o.mz, 45.00359225064107, "Mz");
    close(o.t, 0.01243006977063019, "t");
    close(o.mzr, -0.73350250058246, "Mzr");
    close(o.mx, -42.92544448240487, "Mx");
    close(o.my, -15.43221067150899, "My");
    let o = model.evaluate(&point(3000.0, -0.05, -0.1, 0.0));
    close(o.fx, -1466.7593849701236, "Fx braking");
    close(o.fy, 1987.8830995892988, "Fy braking");
    close(o.mz, -31.65282988355726, "Mz braking");
    close(
        o.my,
        -10.571481214224216 * (230000.0f64 / 200000.0).powf(-0.4),
        "My",
    ); // hand value at p = p_io
}

fn reference_like() -> Params {
    // Non-trivial MF 6.1 values (of the order of a car tyre's), with every asymmetry present.
    let mut p = hand_params();
    for (name, value) in [
        ("RHX1", 0.003),
        ("RHY1", 0.002),
        ("RHY2", 0.001),
        ("REX1", -0.5),
        ("REY1", 0.3),
        ("RBY3", 0.01),
    ] {
        p.set(name, value);
    }
    p
}

fn all_options() -> Vec<Options> {
    vec![
        Options::default(),
        Options {
            limits: false,
            ..Options::default()
        },
        Options::book(),
    ]
}

#[test]
fn combined_slip_reduces_to_pure_slip() {
    // (4.E50), (4.E58): G_x_alpha = 1 at alpha* = 0 and G_y_kappa = 1, S_Vy_kappa = 0 at kappa = 0.
    for opts in all_options() {
        let m = Model::new(reference_like(), opts).unwrap();
        for i in 0..41 {
            let kappa = -0.4 + 0.02 * i as f64;
            let input = point(4500.0, kappa, 0.0, 0.02);
            let pure = pure_fx0(&m, &prepare(&m, &input));
            assert_eq!(m.evaluate(&input).fx, pure, "{opts:?} kappa {kappa}");
            let alpha = -0.3 + 0.015 * i as f64;
            let input = point(4500.0, 0.0, alpha, 0.02);
            let pt = prepare(&m, &input);
            let pure = pure_lateral(&m, &pt, false, &Zeta::none()).fy0;
            assert_eq!(m.evaluate(&input).fy, pure, "{opts:?} alpha {alpha}");
        }
    }
}

#[test]
fn slopes_at_the_curve_centre_are_the_slip_stiffnesses() {
    // (4.E15) K_x = dF_x0/dkappa_x and (4.E25) K_y = dF_y0/dalpha_y at the centre of the curve.
    let opts = Options {
        limits: false,
        ..Options::default()
    };
    let m = Model::new(reference_like(), opts).unwrap();
    let h = 1e-6;
    for fz in [2000.0, 4000.0, 7000.0] {
        let at = |kappa: f64, alpha: f64| m.evaluate(&point(fz, kappa, alpha, 0.0));
        let centre = -m.p.PHX1; // kappa_x = 0 (4.E10); S_Hx = p_Hx1 with p_Hx2 = 0
        let slope = (at(centre + h, 0.0).fx - at(centre - h, 0.0).fx) / (2.0 * h);
        let kxk = at(centre, 0.0).kxk;
        assert!(
            (slope - kxk).abs() < 1e-5 * kxk.abs(),
            "Fz {fz}: dFx/dkappa {slope} vs K_xkappa {kxk}"
        );
        let pt = prepare(&m, &point(fz, 0.0, 0.0, 0.0));
        let centre = -pure_lateral(&m, &pt, true, &Zeta::none()).shy; // alpha_y = 0 (4.E20)
        let slope = (at(0.0, centre + h).fy - at(0.0, centre - h).fy) / (2.0 * h);
        let kya = at(0.0, centre).kya;
        assert!(
            (slope - kya).abs() < 1e-5 * kya.abs(),
            "Fz {fz}: dFy/dalpha {slope} vs K_yalpha {kya}"
        );
    }
}

#[test]
fn a_tyre_without_asymmetry_terms_is_odd_in_slip_angle() {
    let mut p = reference_like();
    for name in [
        "PHY1", "PHY2", "PVY1", "PVY2", "PEY3", "PEY4", "QHZ1", "QHZ2", "QDZ6", "QDZ7", "RHY1",
        "RHY2", "RBY3", "PHX1", "PVX1", "SSZ1", "RHX1", "QEZ4",
    ] {
        p.set(name, 0.0);
    }
    for opts in all_options() {
        let m = Model::new(p.clone(), opts).unwrap();
        for i in 1..30 {
            let alpha = 0.01 * i as f64;
            let left = m.evaluate(&point(5000.0, 0.0, alpha, 0.0));
            let right = m.evaluate(&point(5000.0, 0.0, -alpha, 0.0));
            assert!(
                (left.fy + right.fy).abs() <= 1e-9 * left.fy.abs(),
                "{opts:?} Fy at {alpha}"
            );
            assert!(
                (left.mz + right.mz).abs() <= 1e-9 * left.mz.abs(),
                "{opts:?} Mz at {alpha}"
            );
            assert!((left.fx - right.fx).abs() <= 1e-9, "{opts:?} Fx at {alpha}");
        }
    }
}

#[test]
fn bad_inputs_give_nan_or_documented_values_for_that_point_only() {
    let m = Model::new(reference_like(), Options::default()).unwrap();
    let nan = m.evaluate(&point(f64::NAN, 0.1, 0.0, 0.0));
    assert!(nan.to_array().iter().all(|v| v.is_nan()));
    // Lift-off: zero load gives zero forces and moments (docs/inputs-and-limits.md#zero-load).
    let lift = m.evaluate(&point(-100.0, 0.1, 0.1, 0.0));
    assert_eq!(
        (lift.fz, lift.mux, lift.muy, lift.mx, lift.my),
        (0.0, 0.0, 0.0, 0.0, 0.0)
    );
    assert!(lift.fx.abs() < 1e-3 && lift.fy.abs() < 1e-3 && lift.mz.abs() < 1e-3);
    for opts in all_options() {
        let m = Model::new(reference_like(), opts).unwrap();
        for input in [
            point(f64::INFINITY, 0.1, 0.1, 0.0),
            point(f64::NEG_INFINITY, 0.1, 0.1, 0.0),
            point(4000.0, f64::INFINITY, 0.1, 0.0),
            Input {
                vx: f64::NEG_INFINITY,
                ..point(4000.0, 0.1, 0.1, 0.0)
            },
            Input {
                omega: Some(f64::INFINITY),
                ..point(4000.0, 0.1, 0.1, 0.0)
            },
        ] {
            assert!(
                m.evaluate(&input).to_array().iter().all(|v| v.is_nan()),
                "{opts:?} {input:?}"
            );
        }
        for input in [
            point(4000.0, 1e12, -1e12, 1e3),
            Input {
                vx: 0.0,
                ..point(4000.0, 0.1, 0.1, 0.0)
            },
            Input {
                vx: -10.0,
                ..point(4000.0, 0.1, 0.1, 0.0)
            },
        ] {
            let o = m.evaluate(&input);
            assert!(
                o.fx.is_finite() && o.fy.is_finite() && o.mz.is_finite() && o.my.is_finite(),
                "{opts:?} {input:?}"
            );
        }
        let standstill = m.evaluate(&Input {
            vx: 0.0,
            ..point(4000.0, 0.1, 0.1, 0.0)
        });
        assert!(
            standstill.fx.is_finite() && standstill.fy.is_finite() && standstill.mz.is_finite(),
            "{opts:?}"
        );
    }
}

#[test]
fn batch_gives_the_single_point_answers_and_checks_lengths() {
    let m = Model::new(reference_like(), Options::default()).unwrap();
    let fz = [3000.0, f64::NAN, 6000.0];
    let kappa = [0.05, 0.1, -0.2];
    let alpha = [0.02, 0.0, -0.1];
    let zero = [0.0; 3];
    let vx = [20.0; 3];
    let p = [230000.0; 3];
    let batch = BatchInput {
        fz: &fz,
        kappa: &kappa,
        alpha: &alpha,
        gamma: &zero,
        phit: &zero,
        vx: &vx,
        p: &p,
        omega: None,
    };
    let mut out = vec![[0.0; N_OUTPUTS]; 3];
    evaluate_batch(&m, &batch, &mut out).unwrap();
    for i in [0, 2] {
        let single = m.evaluate(&point(fz[i], kappa[i], alpha[i], 0.0));
        for (b, s) in out[i].iter().zip(single.to_array()) {
            // the batch kernel's agreement with the scalar path (docs/simd.md#agreement)
            assert!(
                (b - s).abs() <= 1e-13 * s.abs(),
                "batch {b}, single point {s}"
            );
        }
    }
    assert!(out[1].iter().all(|v| v.is_nan()));
    for threads in [1, 2, 5] {
        let mut split = vec![[0.0; N_OUTPUTS]; 3];
        evaluate_batch_parallel(&m, &batch, &mut split, threads).unwrap();
        assert!(split
            .iter()
            .flatten()
            .zip(out.iter().flatten())
            .all(|(a, b)| a == b || a.is_nan() && b.is_nan()));
    }
    let short = BatchInput {
        fz: &fz[..2],
        ..batch
    };
    assert!(matches!(
        evaluate_batch(&m, &short, &mut out),
        Err(EvalError::LengthMismatch { name: "fz", .. })
    ));
    assert!(matches!(
        evaluate_batch_parallel(&m, &short, &mut out, 2),
        Err(EvalError::LengthMismatch { .. })
    ));
}

#[test]
fn a_constant_input_is_its_value_at_every_point() {
    let n = 37; // not a multiple of the lanes: the last chunk is padded
    let fz: Vec<f64> = (0..n).map(|i| 1000.0 + 150.0 * i as f64).collect();
    let kappa: Vec<f64> = (0..n).map(|i| -0.2 + 0.011 * i as f64).collect();
    let alpha: Vec<f64> = (0..n).map(|i| 0.15 - 0.008 * i as f64).collect();
    let (gamma, phit, vx, p, omega) = ([0.03], [0.0], [16.0], [210000.0], [55.0]);
    let spread = |x: &[f64]| vec![x[0]; n];
    let (gammas, phits, vxs, ps, omegas) = (
        spread(&gamma),
        spread(&phit),
        spread(&vx),
        spread(&p),
        spread(&omega),
    );
    let base = BatchInput {
        fz: &fz,
        kappa: &kappa,
        alpha: &alpha,
        gamma: &gamma,
        phit: &phit,
        vx: &vx,
        p: &p,
        omega: None,
    };
    for opts in [
        Options::default(),
        Options {
            turn_slip: true,
            ..Options::default()
        },
    ] {
        let m = Model::new(reference_like(), opts).unwrap();
        for given_omega in [false, true] {
            let constants = BatchInput {
                omega: given_omega.then_some(&omega[..]),
                ..base
            };
            let full = BatchInput {
                gamma: &gammas,
                phit: &phits,
                vx: &vxs,
                p: &ps,
                omega: given_omega.then_some(&omegas[..]),
                ..constants
            };
            assert_eq!(constants.points(), n);
            let mut ours = vec![[0.0; N_OUTPUTS]; n];
            let mut theirs = vec![[0.0; N_OUTPUTS]; n];
            evaluate_batch(&m, &constants, &mut ours).unwrap();
            evaluate_batch(&m, &full, &mut theirs).unwrap();
            let bits = |rows: &[[f64; N_OUTPUTS]]| -> Vec<u64> {
                rows.iter().flatten().map(|v| v.to_bits()).collect()
            };
            assert_eq!(
                bits(&ours),
                bits(&theirs),
                "{opts:?}, omega given: {given_omega}"
            );
            let mut columns = vec![0.0; 2 * n];
            evaluate_columns(&m, &constants, &[0, 1], &mut columns, 2).unwrap();
            for (i, row) in theirs.iter().enumerate() {
                assert_eq!(columns[i].to_bits(), row[0].to_bits());
                assert_eq!(columns[n + i].to_bits(), row[1].to_bits());
            }
        }
    }
    let one_point = BatchInput {
        fz: &fz[..1],
        kappa: &kappa[..1],
        alpha: &alpha[..1],
        ..base
    };
    assert_eq!(one_point.points(), 1);
}

/// The keys named by a [`Model::new`] error, each problem's keys joined by '/'.
fn refused(p: &Params, opts: Options) -> Vec<String> {
    match Model::new(p.clone(), opts) {
        Err(EvalError::InvalidParameters(bad)) => bad
            .iter()
            .map(|b| {
                let keys: Vec<&str> = b.values.iter().map(|(k, _)| *k).collect();
                keys.join("/")
            })
            .collect(),
        _ => Vec::new(),
    }
}

#[test]
fn parameters_the_equations_cannot_use_are_refused_by_key() {
    let limits = Options::default();
    let bad = |key: &str, value: f64| {
        let mut p = Params::default();
        p.set(key, value);
        p
    };
    assert_eq!(refused(&bad("FNOMIN", 0.0), limits), ["FNOMIN"]);
    assert_eq!(refused(&bad("VXLOW", f64::NAN), limits), ["VXLOW"]);
    assert_eq!(refused(&bad("PCX1", f64::INFINITY), limits), ["PCX1"]);
    assert_eq!(refused(&bad("ALPMIN", 2.0), limits), ["ALPMIN/ALPMAX"]);
    assert_eq!(refused(&bad("FZMIN", 2e4), limits), ["FZMIN/FZMAX"]);
    // Without limit checks the ranges and VXLOW are not used as bounds or divisors.
    let no_limits = Options {
        limits: false,
        ..limits
    };
    assert!(refused(&bad("ALPMIN", 2.0), no_limits).is_empty());
    assert!(refused(&bad("VXLOW", 0.0), no_limits).is_empty());
    // An unused parameter may be anything; every problem is listed, with its values.
    assert!(refused(&bad("MASS", f64::NAN), limits).is_empty());
    let mut p = bad("CAMMAX", -1.0);
    p.LONGVL = -16.7;
    assert_eq!(refused(&p, limits), ["LONGVL", "CAMMIN/CAMMAX"]);
    let message = Model::new(p, limits).map(|_| ()).unwrap_err().to_string();
    assert_eq!(
        message,
        "invalid parameters: LONGVL = -16.7: must be positive; \
         CAMMIN = -0.175, CAMMAX = -1: the lower end of the range exceeds the upper end"
    );
}

/// Options that reach every branch on the parameters: limits on and off, book, turn slip, MF 6.2 and MF 5.2.
fn every_branch() -> Vec<Options> {
    let mut options = all_options();
    options.extend([
        turn_slip(true),
        turn_slip(false),
        Options {
            formulation: Formulation::Mf62,
            ..Options::default()
        },
        Options {
            formulation: Formulation::Mf52,
            limits: false,
            ..Options::default()
        },
    ]);
    options
}

#[test]
fn no_parameter_value_panics() {
    let values = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        -1.0,
        1e300,
        -1e300,
        f64::MIN_POSITIVE,
    ];
    let inputs = [
        point(4000.0, 0.1, 0.1, 0.05),
        point(0.0, 0.0, 0.0, 0.0),
        point(1e9, -1.0, 1.5, -1.0),
        Input {
            vx: 0.0,
            ..point(4000.0, 0.3, -0.2, 0.0)
        },
        Input {
            vx: -5.0,
            phit: 0.1,
            omega: Some(3.0),
            ..point(2000.0, -0.2, 0.3, 0.1)
        },
    ];
    let mut panicked = Vec::new();
    let mut built = 0;
    for info in crate::params::PARAMS {
        for value in values {
            let mut p = reference_like();
            p.set(info.name, value);
            for opts in every_branch() {
                let run = std::panic::catch_unwind(|| {
                    let Ok(model) = Model::new(p.clone(), opts) else {
                        return false;
                    };
                    for m in [model.with_effective_ply_conicity(true), model] {
                        m.straight_running(4000.0, 2e5, 10.0);
                        for input in &inputs {
                            m.evaluate(input);
                        }
                    }
                    true
                });
                match run {
                    Ok(ok) => built += usize::from(ok),
                    Err(_) => panicked.push(format!("{} = {value} {opts:?}", info.name)),
                }
            }
        }
    }
    assert!(panicked.is_empty(), "panicked: {panicked:?}");
    assert!(built > 0);
}

#[test]
fn batches_on_more_threads_than_points_give_the_single_thread_answers() {
    let m = Model::new(reference_like(), Options::default()).unwrap();
    let fz = [1000.0, 4000.0, 7000.0];
    let zeros = [0.0; 3];
    let batch = BatchInput {
        fz: &fz,
        kappa: &[0.1, -0.1, 0.0],
        alpha: &[0.0, 0.1, -0.2],
        gamma: &zeros,
        phit: &zeros,
        vx: &[20.0; 3],
        p: &[2e5; 3],
        omega: None,
    };
    let mut one = vec![[0.0; N_OUTPUTS]; 3];
    evaluate_batch(&m, &batch, &mut one).unwrap();
    for threads in [2, 3, 64, 10_000] {
        let mut split = vec![[0.0; N_OUTPUTS]; 3];
        evaluate_batch_parallel(&m, &batch, &mut split, threads).unwrap();
        assert_eq!(split, one, "{threads} threads");
    }
    let mut none: Vec<[f64; N_OUTPUTS]> = Vec::new();
    let empty = BatchInput {
        fz: &[],
        kappa: &[],
        alpha: &[],
        gamma: &[],
        phit: &[],
        vx: &[],
        p: &[],
        omega: None,
    };
    assert_eq!(evaluate_batch_parallel(&m, &empty, &mut none, 4), Ok(()));
}

#[test]
fn wheel_speed_follows_the_rolling_speed_in_both_directions() {
    // V_sx = V_x - R_e omega and kappa = -V_sx/|V_x| (4.E5): R_e omega = V_x + kappa |V_x|.
    let m = Model::new(
        reference_like(),
        Options {
            limits: false,
            ..Options::default()
        },
    )
    .unwrap();
    for vx in [15.0, -15.0] {
        let o = m.evaluate(&Input {
            vx,
            ..point(4000.0, 0.1, 0.0, 0.0)
        });
        let vsx = vx - o.re * o.omega;
        assert!(
            (-vsx / vx.abs() - 0.1).abs() < 1e-8,
            "V_x {vx}: kappa from omega {}",
            -vsx / vx.abs()
        );
    }
}

#[test]
fn a_linear_load_deflection_law_needs_no_quadratic_term() {
    // q_Fz2 = 0 makes (4.E68) linear: rho = F_z / C_z0 at nominal conditions (MFeval divides by 0,
    // docs/mfeval.md#qfz2-zero).
    let mut p = reference_like();
    p.Q_FZ2 = 0.0;
    p.VERTICAL_STIFFNESS = 250000.0;
    let m = Model::new(
        p,
        Options {
            limits: false,
            ..Options::default()
        },
    )
    .unwrap();
    let o = m.evaluate(&Input {
        p: 200000.0,
        ..point(4000.0, 0.0, 0.0, 0.0)
    });
    assert!((o.rho - 4000.0 / 250000.0).abs() < 1e-12, "rho {}", o.rho);
    assert!((o.cz - 250000.0).abs() < 1e-6, "C_z {}", o.cz);
}

fn turn_slip(limits: bool) -> Options {
    Options {
        turn_slip: true,
        limits,
        ..Options::default()
    }
}

#[test]
fn without_spin_turn_slip_changes_nothing() {
    // Section 4.3.3: at phi = 0 every zeta is 1 (gamma = phi_t = 0 gives phi = 0 in (4.76)).
    for variant in [Variant::MfTyre, Variant::Book] {
        let off = Model::new(
            reference_like(),
            Options {
                variant,
                ..Options::default()
            },
        )
        .unwrap();
        let on = Model::new(
            reference_like(),
            Options {
                variant,
                turn_slip: true,
                ..Options::default()
            },
        )
        .unwrap();
        for (kappa, alpha) in [(0.0, 0.0), (0.1, 0.0), (0.0, -0.1), (-0.2, 0.15)] {
            let a = off.evaluate(&point(4500.0, kappa, alpha, 0.0)).to_array();
            let b = on.evaluate(&point(4500.0, kappa, alpha, 0.0)).to_array();
            for (i, (x, y)) in a.iter().zip(&b).enumerate() {
                assert!(
                    y.is_finite() && (x - y).abs() <= 1e-12 * x.abs() + 1e-12,
                    "{variant:?} {}: {x} vs {y}",
                    OUTPUT_NAMES[i]
                );
            }
        }
    }
}

#[test]
fn side_force_vanishes_as_the_path_radius_goes_to_zero() {
    // (4.77), (4.79): zeta_2 and zeta_3 fall to 0 as phi grows without bound, so F_y vanishes.
    let m = Model::new(reference_like(), turn_slip(false)).unwrap();
    for alpha in [-0.1, 0.05, 0.2] {
        let straight = m.evaluate(&point(4500.0, 0.0, alpha, 0.0)).fy;
        let tight = m
            .evaluate(&Input {
                phit: 1e7,
                ..point(4500.0, 0.0, alpha, 0.0)
            })
            .fy;
        assert!(
            tight.abs() < 1e-3 * straight.abs(),
            "alpha {alpha}: {tight} vs {straight}"
        );
    }
}

#[test]
fn peak_spin_torque_tends_to_its_asymptote_and_starts_with_the_camber_torque_stiffness() {
    let m = Model::new(reference_like(), turn_slip(false)).unwrap();
    let p = &m.p;
    let d_r_phi = |phit: f64| {
        let input = Input {
            phit,
            ..point(4500.0, 0.0, 0.0, 0.0)
        };
        let pt = prepare(&m, &input);
        let mut z = eq::spin(&m, &pt, 0.0);
        let muy = pure_lateral(&m, &pt, true, &z).muy;
        eq::spin_moment(&m, &pt, &mut z, muy, 1.0);
        (z.z8 - 1.0, muy, pt.dfz) // (4.92)
    };
    // (4.95): M_z_phi_inf = q_Crphi1 mu_y R_o F_z sqrt(F_z/F'_zo) lambda_Mphi, reached as R -> 0 (phi_t -> inf).
    let (peak, muy, _) = d_r_phi(1e9);
    let fz = 4500.0;
    let asymptote = p.QCRP1 * muy * p.UNLOADED_RADIUS * fz * (fz / p.FNOMIN).sqrt() * p.LMP;
    assert!(
        (peak.abs() - asymptote).abs() < 1e-6 * asymptote,
        "{peak} vs {asymptote}"
    ); // sign of K_zgammar0 phi
       // (4.93), (4.98), (4.99): slope at phi_t = 0 is B C D = K_zgammar0 / (1 - eps_gamma), K_zgammar0 as printed.
    let (small, _, dfz) = d_r_phi(1e-7);
    let kz_gamma_r0 = fz * p.UNLOADED_RADIUS * (p.QDZ8 + p.QDZ9 * dfz) * p.LKZC; // (4.99) at gamma = 0
    let expected = kz_gamma_r0 / (1.0 - p.PECP1 * (1.0 + p.PECP2 * dfz));
    let slope = small / (p.UNLOADED_RADIUS * 1e-7);
    assert!(
        (slope - expected).abs() < 1e-5 * expected.abs(),
        "{slope} vs {expected}"
    );
}

#[test]
fn turn_slip_stays_finite_where_mfeval_divides_by_zero() {
    // MFeval: NaN at V_x = 0 (sgn 0 in D_Hyphi), at zero load, and a complex arccos when the argument of (4.104)
    // exceeds 1 (docs/mfeval.md#turn-slip-guards). The epsilon_r of Pacejka (2012) and its "argument < 1" keep
    // these finite.
    for variant in [Variant::MfTyre, Variant::Book] {
        for limits in [true, false] {
            let m = Model::new(
                reference_like(),
                Options {
                    variant,
                    limits,
                    turn_slip: true,
                    ..Options::default()
                },
            )
            .unwrap();
            for vx in [0.0, 0.3, 20.0, -5.0] {
                for phit in [-10.0, -0.5, 0.0, 0.02, 3.0, 1e3] {
                    for (fz, alpha) in [(0.0, 0.1), (4500.0, 0.0), (4500.0, 1.2), (8000.0, -0.3)] {
                        let o = m.evaluate(&Input {
                            vx,
                            phit,
                            ..point(fz, 0.05, alpha, 0.03)
                        });
                        for (i, v) in o.to_array().iter().enumerate() {
                            let vertical = matches!(OUTPUT_NAMES[i], "cz" | "rho" | "rl");
                            assert!(
                                v.is_finite() || vertical,
                                "{variant:?} {limits} vx {vx} phit {phit} fz {fz}: {}",
                                OUTPUT_NAMES[i]
                            );
                        }
                    }
                }
            }
        }
    }
}

fn mf62_like() -> Params {
    // The MF 6.2 vertical parameters of the MFeval 4.0 MF 6.2 example file on the car-like set.
    let mut p = reference_like();
    for (name, value) in [
        ("VERTICAL_STIFFNESS", 322913.0),
        ("Q_FZ2", 29.19464),
        ("Q_FCX", -0.13),
        ("Q_FCY", 0.23),
        ("Q_FCY2", -0.4751),
        ("Q_CAM1", 85.19),
        ("Q_CAM2", 257.4),
        ("Q_CAM3", 0.5119),
        ("Q_FYS1", -20496.4),
        ("Q_FYS2", -60000.0),
        ("Q_FYS3", 88211.7),
        ("WIDTH", 0.255),
        ("ASPECT_RATIO", 0.55),
        ("CAMMAX", 0.105),
    ] {
        p.set(name, value);
    }
    p
}

#[test]
fn mf62_vertical_model_without_camber_and_side_force_term_is_the_mf61_one() {
    // With gamma = 0 and q_Fcy = 0 the MF 6.2 load law is (4.E68) of MF 6.1 in rho = R_Omega - R_l
    // (docs/outputs.md#vertical-62).
    let mut p = mf62_like();
    p.Q_FCY = 0.0;
    let f61 = Model::new(p.clone(), Options::default()).unwrap();
    let f62 = Model::new(
        p,
        Options {
            formulation: Formulation::Mf62,
            ..Options::default()
        },
    )
    .unwrap();
    for (fz, kappa) in [(1500.0, 0.0), (4000.0, 0.1), (9000.0, -0.05)] {
        let (a, b) = (
            f61.evaluate(&point(fz, kappa, 0.03, 0.0)),
            f62.evaluate(&point(fz, kappa, 0.03, 0.0)),
        );
        assert!(
            (a.rho - b.rho).abs() < 1e-12 && (a.rl - b.rl).abs() < 1e-12,
            "{fz}: {} {} / {} {}",
            a.rho,
            b.rho,
            a.rl,
            b.rl
        );
        assert!(
            (a.cz - b.cz).abs() < 1e-8 * a.cz,
            "{fz}: C_z {} {}",
            a.cz,
            b.cz
        );
        assert_eq!((a.fx, a.fy, a.mz), (b.fx, b.fy, b.mz)); // forces and moments as MF 6.1 (docs/outputs.md#mf62)
    }
}

#[test]
fn mf62_loaded_radius_is_the_physical_root_below_the_free_radius() {
    let m = Model::new(
        mf62_like(),
        Options {
            formulation: Formulation::Mf62,
            ..Options::default()
        },
    )
    .unwrap();
    for gamma in [-0.1, -0.03, 0.0, 0.05, 0.1] {
        for fz in [2000.0, 4500.0, 9000.0] {
            let input = point(fz, 0.02, -0.05, gamma);
            let o = m.evaluate(&input);
            let pt = prepare(&m, &input);
            let v = Vertical62 {
                r_omega: eq::free_radius(&m, o.omega),
                omega: o.omega,
                fx: o.fx,
                fy: o.fy,
                tan_gamma: pt.gamma.tan().abs(),
            };
            let r_omega = v.r_omega;
            let (load, rho) = eq::load_62(&m, &pt, &v, o.rl);
            assert!(
                (load - fz).abs() < 1e-9 * fz,
                "gamma {gamma} Fz {fz}: F_z(R_l) = {load}"
            );
            assert!(
                o.rl < r_omega && (rho - o.rho).abs() < 1e-15 && o.cz > 0.0,
                "gamma {gamma} Fz {fz}: {o:?}"
            );
            // No root between R_l and R_Omega: the load stays below the target there.
            for k in 1..50 {
                let rl = o.rl + (r_omega - o.rl) * k as f64 / 50.0;
                assert!(eq::load_62(&m, &pt, &v, rl).0 < fz);
            }
        }
    }
}

#[test]
fn mf52_forms_replace_the_mf61_ones() {
    // docs/outputs.md#mf52: S_Hy from p_Hy3, M_y without camber and pressure, contact width = WIDTH.
    let mut p = reference_like();
    p.PHY3 = 0.02;
    p.Q_A1 = 0.6;
    p.Q_A2 = 1.1;
    let m = Model::new(
        p.clone(),
        Options {
            formulation: Formulation::Mf52,
            limits: false,
            ..Options::default()
        },
    )
    .unwrap();
    let o = m.evaluate(&point(4000.0, 0.0, 0.0, 0.05));
    let pt = prepare(&m, &point(4000.0, 0.0, 0.0, 0.05));
    let lat = pure_lateral(&m, &pt, false, &Zeta::none());
    assert!(
        (lat.shy - (p.PHY1 + p.PHY3 * 0.05)).abs() < 1e-15,
        "S_Hy {}",
        lat.shy
    );
    assert_eq!(o.two_b, p.WIDTH);
    let load = 4000.0 / p.FNOMIN;
    assert!((o.two_a - 2.0 * p.UNLOADED_RADIUS * (1.1 * load + 0.6 * load.sqrt())).abs() < 1e-15);
    let my = -p.UNLOADED_RADIUS
        * 4000.0
        * p.LMY
        * (p.QSY1 + p.QSY2 * o.fx / p.FNOMIN + p.QSY3 * 20.0 / p.LONGVL);
    assert!((o.my - my).abs() < 1e-12 * my.abs(), "M_y {} vs {my}", o.my);
}

fn with_offsets() -> Params {
    // Straight-running offsets (p_Hy1, p_Vy1, q_Dz6) on a set without longitudinal offsets, so that F_x = 0 at kappa = 0.
    let mut p = reference_like();
    for (name, value) in [
        ("PHY1", 0.003),
        ("PVY1", 0.02),
        ("QDZ6", 0.004),
        ("PHX1", 0.0),
        ("PVX1", 0.0),
    ] {
        p.set(name, value);
    }
    p
}

#[test]
fn ply_steer_and_conicity_round_trip_through_their_equivalents() {
    let m = Model::new(with_offsets(), Options::default()).unwrap();
    let s = m.straight_running(4000.0, 230000.0, 20.0);
    let back = s.stiffnesses.offsets(&s.equivalent);
    assert!(
        (back.delta_alpha0 - s.offsets.delta_alpha0).abs() <= 1e-16,
        "{back:?} vs {:?}",
        s.offsets
    );
    assert!(
        (back.mzr0 - s.offsets.mzr0).abs() <= 1e-14 * s.offsets.mzr0.abs(),
        "{back:?} vs {:?}",
        s.offsets
    );
    // (4.109), (4.116): delta_o = M_zr0 / C_Malpha, and D2 of docs/errata.md#ply-conicity:
    // delta_o = gamma_con (C_Fg/C_Fa + C_Mg/C_Ma).
    let k = s.stiffnesses;
    let d2 = s.equivalent.gamma_con * (k.c_f_gamma / k.c_f_alpha + k.c_m_gamma / k.c_m_alpha);
    assert!((k.delta0(&s.offsets) - d2).abs() <= 1e-14 * d2.abs());
    assert!(s.equivalent.alpha_ply != 0.0 && s.equivalent.gamma_con != 0.0);
}

#[test]
fn effective_characteristics_pass_through_the_origin_at_zero_effective_camber() {
    // Figure 4.24: with (4.118)-(4.121), F_y and M_z vanish at alpha_eff = gamma_eff = 0.
    for opts in [
        Options {
            limits: false,
            ..Options::default()
        },
        Options::book(),
    ] {
        let base = Model::new(with_offsets(), opts).unwrap();
        let eff = base.with_effective_ply_conicity(false);
        let eq = base
            .straight_running(base.p.FNOMIN, base.p.NOMPRES, base.p.LONGVL)
            .equivalent;
        let alpha = if opts.slip_angle == SlipAngleInput::Tangent {
            (-eq.alpha_ply).atan()
        } else {
            -eq.alpha_ply
        };
        let input = Input {
            vx: base.p.LONGVL,
            p: base.p.NOMPRES,
            ..point(base.p.FNOMIN, 0.0, alpha, -eq.gamma_con)
        };
        let o = eff.evaluate(&input);
        // (to the curvature of F_y over the small shift (4.121): 0.008 N here against an 80 N offset)
        assert!(o.fy.abs() < 1e-5 * base.p.FNOMIN, "{opts:?}: F_y {}", o.fy);
        assert!(
            o.mz.abs() < 1e-5 * base.p.FNOMIN * base.p.UNLOADED_RADIUS,
            "{opts:?}: M_z {}",
            o.mz
        );
        // and the original model has its offsets there
        let straight = base.evaluate(&Input {
            alpha: 0.0,
            gamma: 0.0,
            ..input
        });
        assert!(straight.fy.abs() > 10.0 && straight.mz.abs() > 1.0);
    }
}

#[test]
fn backward_rolling_reverses_the_ply_steer_force_but_not_the_conicity_force() {
    // Figure 4.20, with the effective inputs of (4.118), (4.119), in both variants.
    for opts in [
        Options {
            limits: false,
            ..Options::default()
        },
        Options::book(),
    ] {
        let base = Model::new(with_offsets(), opts).unwrap();
        let s = base.straight_running(base.p.FNOMIN, base.p.NOMPRES, base.p.LONGVL);
        let eff = base.with_effective_ply_conicity(false);
        let at = |vx: f64| {
            eff.evaluate(&Input {
                vx,
                p: base.p.NOMPRES,
                ..point(base.p.FNOMIN, 0.0, 0.0, 0.0)
            })
            .fy
        };
        let (forward, backward) = (at(base.p.LONGVL), at(-base.p.LONGVL));
        let conicity = 0.5 * (forward + backward);
        let ply = 0.5 * (forward - backward);
        let k = s.stiffnesses;
        // near the origin F_ply = C_Falpha alpha_ply (4.108), F_con = C_Fgamma gamma_con (4.111)
        let (f_ply, f_con) = (
            k.c_f_alpha * s.equivalent.alpha_ply,
            k.c_f_gamma * s.equivalent.gamma_con,
        );
        assert!(
            (ply - f_ply).abs() < 0.02 * f_ply.abs(),
            "{opts:?}: ply {ply} vs {f_ply}"
        );
        assert!(
            (conicity - f_con).abs() < 0.02 * f_con.abs(),
            "{opts:?}: conicity {conicity} vs {f_con}"
        );
    }
}

#[test]
fn tyre_pull_follows_pacejka_2012() {
    use ply_conicity::{straight_ahead, Corner};
    let m = Model::new(with_offsets(), Options::default()).unwrap();
    let s = m.straight_running(4000.0, m.p.NOMPRES, m.p.LONGVL);
    let wheel = |mirrored| Corner {
        model: &m,
        mirrored,
        fz: 4000.0,
    };
    // Identical tyres, the right ones turned around: conicity forces and moments cancel, no steer needed, and the
    // vehicle runs at the rear wheels' slip angle -alpha_ply.
    let pull = straight_ahead([wheel(false), wheel(true)], [wheel(false), wheel(true)]);
    assert!(
        pull.steering_torque.abs() < 1e-9 && pull.steer_angle.abs() < 1e-15,
        "{pull:?}"
    );
    assert!((pull.slip_angle + s.equivalent.alpha_ply).abs() < 1e-15);
    // Conicity pointing the same way on both front wheels: the steering torque opposes their residual torques.
    let pull = straight_ahead([wheel(false), wheel(false)], [wheel(false), wheel(true)]);
    assert!(
        (pull.steering_torque + 2.0 * s.offsets.mzr0).abs() < 1e-9 * s.offsets.mzr0.abs(),
        "{pull:?}"
    );
    // Different ply-steer front and rear: the front wheels steer by the difference of the ply-steer angles.
    let mut p = with_offsets();
    p.PHY1 = -0.004;
    let other = Model::new(p, Options::default()).unwrap();
    let rear = other
        .straight_running(4000.0, m.p.NOMPRES, m.p.LONGVL)
        .equivalent
        .alpha_ply;
    let back = |mirrored| Corner {
        model: &other,
        mirrored,
        fz: 4000.0,
    };
    let pull = straight_ahead([wheel(false), wheel(true)], [back(false), back(true)]);
    assert!(
        (pull.steer_angle - (s.equivalent.alpha_ply - rear)).abs() < 1e-15,
        "{pull:?}"
    );
}

#[test]
fn the_ply_conicity_option_builds_the_effective_model() {
    // Options::ply_conicity is the same model as with_effective_ply_conicity, on either side of the car.
    let base = Model::new(with_offsets(), Options::default()).unwrap();
    let input = Input {
        vx: base.p.LONGVL,
        p: base.p.NOMPRES,
        ..point(base.p.FNOMIN, 0.02, 0.03, 0.01)
    };
    for (choice, mirrored) in [
        (PlyConicity::Effective, false),
        (PlyConicity::EffectiveMirrored, true),
    ] {
        let opts = Options {
            ply_conicity: choice,
            ..Options::default()
        };
        let built = Model::new(with_offsets(), opts).unwrap();
        let derived = base.with_effective_ply_conicity(mirrored);
        assert_eq!(built.evaluate(&input), derived.evaluate(&input));
        assert_eq!(derived.options().ply_conicity, choice);
    }
    assert_ne!(
        base.evaluate(&input),
        base.with_effective_ply_conicity(false).evaluate(&input)
    );
}

/// Random operating points over the whole range: lift-off, standstill and backward running, large slips,
/// turn slip, the wheel speed given or estimated.
fn random_points(draw: &mut Rng, n: usize) -> Vec<Input> {
    (0..n)
        .map(|i| Input {
            fz: draw.uniform(-500.0, 9000.0),
            kappa: draw.uniform(-0.6, 0.6),
            alpha: draw.uniform(-0.6, 0.6),
            gamma: draw.uniform(-0.2, 0.2),
            phit: draw.uniform(-0.5, 0.5),
            vx: match i % 5 {
                0 => 0.0,
                1 => draw.uniform(-1.0, 1.0),
                2 => draw.uniform(-30.0, 0.0),
                _ => draw.uniform(0.0, 40.0),
            },
            p: draw.uniform(1.5e5, 3.0e5),
            omega: (i % 3 == 0).then(|| draw.uniform(-100.0, 100.0)),
        })
        .collect()
}

/// The outputs of random sets: each one alone, the forces, and random subsets.
fn selections(draw: &mut Rng) -> Vec<Outputs> {
    let mut sets: Vec<Outputs> = (0..N_OUTPUTS).map(Outputs::at).collect();
    sets.push(Outputs::FORCES);
    sets.push(Outputs::NONE);
    for _ in 0..10 {
        let picked: Vec<usize> = (0..N_OUTPUTS)
            .filter(|_| draw.uniform(0.0, 1.0) < 0.2)
            .collect();
        sets.push(Outputs::from_indices(&picked));
    }
    sets
}

#[test]
fn selected_outputs_are_bit_identical_to_the_full_evaluation() {
    let mut draw = Rng(0x9e37_79b9_7f4a_7c15);
    let sets = selections(&mut draw);
    let mut params = mf62_like();
    for (name, value) in [("PHY1", 0.003), ("PVY1", 0.02), ("QDZ6", 0.004)] {
        params.set(name, value);
    }
    for opts in Options::every_combination() {
        let m = Model::new(params.clone(), opts).unwrap();
        for input in random_points(&mut draw, 24) {
            let full = m.evaluate(&input).to_array();
            for &set in &sets {
                let some = m.evaluate_outputs(&input, set).to_array();
                for (i, name) in OUTPUT_NAMES.iter().enumerate() {
                    if set.contains(Outputs::at(i)) {
                        assert_eq!(
                            some[i].to_bits(),
                            full[i].to_bits(),
                            "{name} of {set:?} at {input:?} with {opts:?}"
                        );
                    } else {
                        assert!(some[i].is_nan(), "{name} not asked for in {set:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn columns_hold_the_selected_outputs_of_every_point_whatever_the_split() {
    let mut draw = Rng(12345);
    let points = random_points(&mut draw, 1100); // more than one chunk of 256 on 2 or 3 threads
    let column = |f: fn(&Input) -> f64| points.iter().map(f).collect::<Vec<f64>>();
    let (fz, kappa, alpha, gamma) = (
        column(|i| i.fz),
        column(|i| i.kappa),
        column(|i| i.alpha),
        column(|i| i.gamma),
    );
    let (phit, vx, p) = (column(|i| i.phit), column(|i| i.vx), column(|i| i.p));
    let omega = column(|i| i.omega.unwrap_or(50.0));
    let batch = BatchInput {
        fz: &fz,
        kappa: &kappa,
        alpha: &alpha,
        gamma: &gamma,
        phit: &phit,
        vx: &vx,
        p: &p,
        omega: Some(&omega),
    };
    // mz, fx, kxk, rho, re, sigmax, fy: outputs of every stage of the model (docs/outputs.md#selection)
    let columns = [5, 0, 28, 13, 12, 26, 1];
    let n = points.len();
    for opts in every_branch() {
        let m = Model::new(reference_like(), opts).unwrap();
        let mut rows = vec![[0.0; N_OUTPUTS]; n];
        evaluate_batch(&m, &batch, &mut rows).unwrap();
        for threads in [1, 2, 3, 200] {
            let mut out = vec![0.0; columns.len() * n];
            evaluate_columns(&m, &batch, &columns, &mut out, threads).unwrap();
            for (j, &c) in columns.iter().enumerate() {
                for (i, row) in rows.iter().enumerate() {
                    assert_eq!(
                        out[j * n + i].to_bits(),
                        row[c].to_bits(),
                        "{threads} threads"
                    );
                }
            }
        }
    }
    let m = Model::new(reference_like(), Options::default()).unwrap();
    let mut short = vec![0.0; n];
    assert_eq!(
        evaluate_columns(&m, &batch, &[0, 1], &mut short, 1),
        Err(EvalError::LengthMismatch {
            expected: 2 * n,
            name: "out",
            got: n
        })
    );
    assert_eq!(
        evaluate_columns(&m, &batch, &[N_OUTPUTS], &mut short, 1),
        Err(EvalError::UnknownOutput { index: N_OUTPUTS })
    );
}

#[test]
fn variants_are_the_models_evaluated_one_by_one() {
    let fz = [1000.0, 4000.0, 7000.0, 5000.0, 3000.0];
    let zeros = [0.0; 5];
    let batch = BatchInput {
        fz: &fz,
        kappa: &[0.1, -0.1, 0.0, 0.05, 0.2],
        alpha: &[0.0, 0.1, -0.2, 0.05, 0.01],
        gamma: &zeros,
        phit: &zeros,
        vx: &[20.0; 5],
        p: &[2e5; 5],
        omega: None,
    };
    let models: Vec<Model> = [1.2, 1.3, 1.4]
        .iter()
        .map(|&pcy1| {
            let mut p = reference_like();
            p.set("PCY1", pcy1);
            Model::new(p, Options::default()).unwrap()
        })
        .collect();
    let columns = [1, 5];
    for threads in [1, 2, 7] {
        let mut all = vec![0.0; models.len() * columns.len() * fz.len()];
        evaluate_variants(&models, &batch, &columns, &mut all, threads).unwrap();
        for (m, block) in models.iter().zip(all.chunks(columns.len() * fz.len())) {
            let mut one = vec![0.0; columns.len() * fz.len()];
            evaluate_columns(m, &batch, &columns, &mut one, 1).unwrap();
            assert_eq!(block, &one[..]);
        }
    }
}

#[test]
fn outputs_are_named_as_the_output_names() {
    assert_eq!(
        Outputs::from_names(&["fx", "fy", "mz", "mx", "my"]),
        Ok(Outputs::FORCES)
    );
    assert_eq!(Outputs::from_names(OUTPUT_NAMES), Ok(Outputs::ALL));
    assert_eq!(Outputs::from_names::<&str>(&[]), Ok(Outputs::NONE));
    let unknown = Outputs::from_names(&["fx", "Fy"]).unwrap_err();
    assert_eq!(unknown.name, "Fy");
    assert!(unknown
        .to_string()
        .starts_with("unknown output \"Fy\"; outputs: fx, fy, fz"));
    assert_eq!(Outputs::at(N_OUTPUTS), Outputs::NONE);
}
