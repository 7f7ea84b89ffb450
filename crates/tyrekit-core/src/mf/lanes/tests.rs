//! The kernel against the scalar reference path (`Model::evaluate`): random operating points, with zero,
//! negative and huge loads, standstill, backward and low speeds, huge slips and points that are no operating
//! points, for every option set (turn slip included), on the property files of the reference tests and real ones.

use super::super::point::Needs;
use super::super::variant::{Formulation, SlipAngleInput};
use super::super::{BatchInput, Input, Model, Options, Outputs, N_OUTPUTS, OUTPUT_NAMES};
use super::{evaluate_columns, evaluate_rows, Job, Store};
use crate::params::Params;
use crate::simd::W;
use crate::test_rng::Rng;
use crate::tir::parse_tir;

/// Relative tolerance of every kernel output against the scalar path (docs/simd.md#agreement).
const REL: f64 = 1e-13;
/// The same where the polynomials in df_z and dp_i are extrapolated far beyond the file's ranges, without limit
/// checks, or the slip angle is next to pi/2 as a tangent (docs/simd.md#agreement).
const REL_FAR: f64 = 1e-9;
/// The far cases with turn slip, where C_r = zeta_7 next to 1 or the arccosine next to +-1 is ill-conditioned
/// (docs/simd.md#agreement).
const REL_FAR_SPIN: f64 = 1e-6;

/// The property files of the MFeval reference tests.
fn files() -> Vec<(&'static str, Params)> {
    [
        (
            "MagicFormula61_Parameters.tir",
            include_str!("../../../../../tests/data/MagicFormula61_Parameters.tir"),
        ),
        (
            "PacejkaBook_App3_205_60R15.tir",
            include_str!("../../../../../tests/data/PacejkaBook_App3_205_60R15.tir"),
        ),
    ]
    .into_iter()
    .map(|(name, text)| {
        (
            name,
            parse_tir(text, name).expect("reference file parses").params,
        )
    })
    .collect()
}

/// Every option set of a formulation: both variants, both input forms, limits on and off, turn slip on and off,
/// every ply-steer and conicity form (MF 6.1).
fn every_option_set() -> Vec<Options> {
    Options::every_combination()
        .into_iter()
        .filter(|opts| opts.formulation == Formulation::Mf61)
        .collect()
}

/// `n` operating points of every kind, as columns (fz, kappa, alpha, gamma, phit, vx, p, omega).
fn points(p: &Params, n: usize, rng: &mut Rng) -> [Vec<f64>; 8] {
    let f0 = p.FNOMIN;
    let mut c: [Vec<f64>; 8] = Default::default();
    for _ in 0..n {
        let row = [
            rng.pick(
                0.8,
                (0.0, 2.5 * f0),
                &[0.0, -100.0, 1e-3, 1e6, 5.0 * f0, p.FZMIN, p.FZMAX],
            ),
            rng.pick(0.7, (-0.4, 0.4), &[0.0, -1.0, 1.0, -25.0, 80.0, 1e-9]),
            rng.pick(
                0.7,
                (-0.5, 0.5),
                &[
                    0.0,
                    1.5,
                    -1.57,
                    std::f64::consts::FRAC_PI_2 - 3e-8,
                    7.0,
                    -40.0,
                    1e-9,
                ],
            ),
            rng.pick(0.7, (-0.1, 0.1), &[0.0, 0.5, -0.6, 1e-9]),
            rng.pick(0.3, (-1.0, 1.0), &[0.0]),
            rng.pick(
                0.6,
                (0.0, 40.0),
                &[0.0, -10.0, -0.5, 0.3, p.VXLOW, -p.VXLOW, 1e-9, 300.0],
            ),
            rng.pick(
                0.7,
                (0.6 * p.NOMPRES, 1.4 * p.NOMPRES),
                &[p.NOMPRES, 0.0, -1e5, 1e7],
            ),
            rng.pick(0.7, (-50.0, 150.0), &[0.0, -400.0, 1e4]),
        ];
        for (col, v) in c.iter_mut().zip(row) {
            col.push(v);
        }
    }
    // Some points that are no operating points: one input NaN or infinite.
    for i in (0..n).step_by(37) {
        let k = (rng.next() % 8) as usize;
        c[k][i] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][i % 3];
    }
    c
}

fn batch<'a>(c: &'a [Vec<f64>; 8], omega: bool) -> BatchInput<'a> {
    BatchInput {
        fz: &c[0],
        kappa: &c[1],
        alpha: &c[2],
        gamma: &c[3],
        phit: &c[4],
        vx: &c[5],
        p: &c[6],
        omega: omega.then_some(&c[7][..]),
    }
}

/// The physical scale of output `name` at a point of load `fz` [N] on a tyre of `p`, whose carcass stiffnesses
/// there are `cx`, `cy` [N/m]: the absolute floor of the comparison is a hundredth of it (so that a force near zero
/// is compared to 1e-15 of the load). A relaxation length K/C takes the scale of K over C where that is the larger.
fn scale(name: &str, p: &Params, fz: f64, cx: f64, cy: f64) -> f64 {
    let load = fz.abs().max(p.FNOMIN);
    match name {
        "fx" | "fy" | "fz" => load,
        "mx" | "my" | "mz" | "mzr" => load * p.UNLOADED_RADIUS,
        "sigmax" => p.UNLOADED_RADIUS.max(10.0 * load / cx.abs()),
        "sigmay" => p.UNLOADED_RADIUS.max(10.0 * load / cy.abs()),
        "re" | "rho" | "two_a" | "t" | "rl" | "two_b" => p.UNLOADED_RADIUS,
        "p" => p.NOMPRES,
        "omega" => p.LONGVL / p.UNLOADED_RADIUS,
        "cx" | "cy" | "cz" => p.VERTICAL_STIFFNESS,
        "kya" | "kxk" => 10.0 * load,
        _ => 1.0,
    }
}

/// (|kernel - scalar| - noise) / (|scalar| + floor), at least 0; 0 when both are the same NaN or infinity,
/// infinite when only one is.
fn deviation(k: f64, s: f64, noise: f64, floor: f64) -> f64 {
    if !k.is_finite() || !s.is_finite() {
        let same = k.is_nan() && s.is_nan() || k == s;
        return if same { 0.0 } else { f64::INFINITY };
    }
    ((k - s).abs() - noise).max(0.0) / (s.abs() + floor)
}

/// The parameter sets of the agreement test, each with its formulation: the two reference files as MF 6.1 and as
/// MF 6.2, and real MF 6.2, MF 5.2 and PAC2002 files.
fn agreement_cases() -> Vec<(&'static str, Params, Formulation)> {
    let mut cases = Vec::new();
    for (file, params) in files() {
        cases.push((file, params.clone(), Formulation::Mf61));
        cases.push((file, params, Formulation::Mf62));
    }
    let real = [
        (
            "MagicFormula62_Parameters.tir",
            include_str!("../../../tests/data/tir/MagicFormula62_Parameters.tir"),
        ),
        (
            "MagicFormula52_Parameters.tir",
            include_str!("../../../tests/data/tir/MagicFormula52_Parameters.tir"),
        ),
        (
            "chrono_HMMWV_pacejka.tir",
            include_str!("../../../tests/data/tir/chrono_HMMWV_pacejka.tir"),
        ),
        (
            "chrono_335_65R22_5_G275MSA_60psi.tir",
            include_str!("../../../tests/data/tir/chrono_335_65R22_5_G275MSA_60psi.tir"),
        ),
    ];
    for (file, text) in real {
        let tyre = parse_tir(text, file).expect("test file parses");
        cases.push((file, tyre.params, Formulation::of(tyre.format)));
    }
    cases
}

#[test]
fn kernel_matches_the_scalar_path_for_every_option_set() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    // not a multiple of the lane count: the last chunk is padded
    let n = 403;
    // the largest deviation found near, far, and far with turn slip
    let mut worst: [(f64, String); 3] = Default::default();
    for (file, params, formulation) in agreement_cases() {
        for opts in every_option_set() {
            let opts = Options {
                formulation,
                ..opts
            };
            let model = Model::new(params.clone(), opts)
                .unwrap_or_else(|e| panic!("{file}, {opts:?}: {e}"));
            for given_omega in [false, true] {
                let c = points(&params, n, &mut rng);
                let inputs = batch(&c, given_omega);
                let mut out = vec![[0.0; N_OUTPUTS]; n];
                evaluate_rows(&model, &inputs, 0, &mut out);
                for (i, row) in out.iter().enumerate() {
                    let input = Input {
                        fz: c[0][i],
                        kappa: c[1][i],
                        alpha: c[2][i],
                        gamma: c[3][i],
                        phit: c[4][i],
                        vx: c[5][i],
                        p: c[6][i],
                        omega: given_omega.then_some(c[7][i]),
                    };
                    let reference = model.evaluate(&input).to_array();
                    let pressures = 0.5 * params.NOMPRES..=2.0 * params.NOMPRES;
                    let far = !opts.limits
                        && (input.fz.abs() > 3.0 * params.FNOMIN || !pressures.contains(&input.p));
                    // A slip angle next to pi/2 (ALPMAX = 1.5708 in some files) as a tangent input: the slip angle
                    // taken is of order 1e5 and an argument of tan again (MF-Tyre's alpha_eq), ill-conditioned.
                    let alpha = if opts.limits {
                        input.alpha.clamp(params.ALPMIN, params.ALPMAX)
                    } else {
                        input.alpha
                    };
                    let steep =
                        opts.slip_angle == SlipAngleInput::Tangent && alpha.tan().abs() > 1e3;
                    let bound = match (far || steep, opts.turn_slip) {
                        (false, _) => 0,
                        (true, false) => 1,
                        (true, true) => 2,
                    };
                    // The MF 6.2 vertical model takes rho_z = R_Omega - R_l from the root R_l, so one ulp of R_l is
                    // ulp(R_l)/rho_z of rho_z and C_z = F_z/rho_z: these two are compared relative to R_l where it
                    // is the larger (a small load, or a wheel speed of 1e4 rad/s growing R_Omega to metres).
                    let (rl, rho) = (
                        reference[Outputs::index_of("rl").expect("an output")],
                        reference[Outputs::index_of("rho").expect("an output")],
                    );
                    let complement = (rho / rl).min(1.0);
                    // The printed (4.84) and (4.E27) add S_Hy's parts to 1 in zeta_4 and take the 1 away again, so
                    // S_Hy carries a rounding to the ulp of 1 on either path, which F_y takes times K_y_alpha.
                    let at = |name| reference[Outputs::index_of(name).expect("an output")];
                    let (kya, cx, cy) = (at("kya"), at("cx"), at("cy"));
                    for (j, (&k, &s)) in row.iter().zip(&reference).enumerate() {
                        let name = OUTPUT_NAMES[j];
                        let noise = if name == "fy" {
                            4.0 * f64::EPSILON * kya.abs()
                        } else {
                            0.0
                        };
                        let floor = 1e-2 * scale(name, &params, input.fz, cx, cy);
                        let mut err = deviation(k, s, noise, floor);
                        let vertical_62 =
                            formulation != Formulation::Mf61 && matches!(name, "rho" | "cz");
                        if vertical_62 && err.is_finite() && rho > 0.0 {
                            err *= complement;
                        }
                        let w = &mut worst[bound];
                        if err > w.0 {
                            *w = (
                                err,
                                format!(
                                    "{name}, {file}, {opts:?}, {input:?}: kernel {k}, scalar {s}"
                                ),
                            );
                        }
                    }
                }
            }
        }
    }
    for ((err, at), bound) in worst.iter().zip([REL, REL_FAR, REL_FAR_SPIN]) {
        eprintln!("largest deviation {err:e} (bound {bound:e}) at {at}");
        assert!(*err <= bound, "{err:e} at {at}");
    }
}

/// Every output of points `0 .. n` of `inputs` through `entry` (one of the kernel's compiled forms of the chunk
/// loop), a row per point.
fn rows_through(
    entry: impl Fn(&Job, &mut Store),
    model: &Model,
    inputs: &BatchInput,
    n: usize,
) -> Vec<[f64; N_OUTPUTS]> {
    let mut rows = vec![[0.0; N_OUTPUTS]; n];
    let need = Needs::of(model, Outputs::ALL);
    let job = Job {
        m: model,
        inputs,
        need: &need,
        start: 0,
        n,
    };
    entry(&job, &mut |from, chunk| {
        for (i, row) in rows[from..].iter_mut().take(W).enumerate() {
            for (value, output) in row.iter_mut().zip(chunk) {
                *value = output[i];
            }
        }
    });
    rows
}

/// The bits of every value (NaN as 0, whatever its payload).
fn bits<const K: usize>(rows: &[[f64; K]]) -> Vec<u64> {
    rows.iter()
        .flatten()
        .map(|v| if v.is_nan() { 0 } else { v.to_bits() })
        .collect()
}

#[test]
fn every_dispatch_path_gives_the_same_bits() {
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    let n = 203;
    for (_, params, formulation) in agreement_cases() {
        let spinning = |opts: Options| Options {
            turn_slip: true,
            ..opts
        };
        for opts in [
            Options::default(),
            Options::book(),
            spinning(Options::default()),
            spinning(Options::book()),
        ] {
            let opts = Options {
                formulation,
                ..opts
            };
            let model = Model::new(params.clone(), opts).expect("test parameters are usable");
            let c = points(&params, n, &mut rng);
            let inputs = batch(&c, false);
            let mut dispatched = vec![[0.0; N_OUTPUTS]; n];
            evaluate_rows(&model, &inputs, 0, &mut dispatched);
            let portable = rows_through(
                |job, store| super::portable::chunks(job, store),
                &model,
                &inputs,
                n,
            );
            assert!(
                bits(&dispatched) == bits(&portable),
                "{opts:?}: portable path"
            );
            #[cfg(target_arch = "x86_64")]
            if crate::simd::avx512::available() {
                let avx512 = rows_through(
                    // SAFETY: the CPU has AVX-512F and AVX-512DQ, checked just above.
                    |job, store| unsafe { super::chunks_avx512(job, store) },
                    &model,
                    &inputs,
                    n,
                );
                assert!(bits(&dispatched) == bits(&avx512), "{opts:?}: AVX-512 path");
            }
            #[cfg(target_arch = "x86_64")]
            if crate::simd::avx2::available() {
                let avx2 = rows_through(
                    // SAFETY: the CPU has AVX2 and FMA, checked just above.
                    |job, store| unsafe { super::chunks_avx2(job, store) },
                    &model,
                    &inputs,
                    n,
                );
                assert!(bits(&dispatched) == bits(&avx2), "{opts:?}: AVX2 path");
            }
        }
    }
}

#[test]
fn a_selection_gives_the_bits_of_every_output() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let n = 101;
    let selections: [&[&str]; 5] = [
        &["fx", "fy", "mz", "mx", "my"],
        &["fy"],
        &["my", "fx"],
        &["rl", "two_b", "sigmay", "omega"],
        &["mzr", "cz", "kxk", "muy"],
    ];
    for (_, params, formulation) in agreement_cases() {
        for opts in every_option_set() {
            let opts = Options {
                formulation,
                ..opts
            };
            let model = Model::new(params.clone(), opts).expect("test parameters are usable");
            let c = points(&params, n, &mut rng);
            let inputs = batch(&c, false);
            let mut every = vec![[0.0; N_OUTPUTS]; n];
            evaluate_rows(&model, &inputs, 0, &mut every);
            for names in selections {
                let columns: Vec<usize> = names
                    .iter()
                    .map(|name| Outputs::index_of(name).expect("an output name"))
                    .collect();
                let need = Needs::of(&model, Outputs::from_indices(&columns));
                let mut values = vec![0.0; columns.len() * n];
                let mut parts: Vec<&mut [f64]> = values.chunks_mut(n).collect();
                evaluate_columns(&model, &inputs, &need, &columns, 0, &mut parts);
                for (j, &c) in columns.iter().enumerate() {
                    let alone: Vec<[f64; 1]> =
                        values[j * n..(j + 1) * n].iter().map(|&v| [v]).collect();
                    let all: Vec<[f64; 1]> = every.iter().map(|row| [row[c]]).collect();
                    assert!(
                        bits(&alone) == bits(&all),
                        "{} asked with {names:?}, {opts:?}",
                        OUTPUT_NAMES[c]
                    );
                }
            }
        }
    }
}
