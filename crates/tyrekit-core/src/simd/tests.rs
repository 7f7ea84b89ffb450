//! The vector math against libm (the f64 functions of `std`) over the whole domain: dense sweeps of the ranges
//! the model uses, logarithmic sweeps over every binade of both signs, random bit patterns, and the special
//! values. The maximum errors found are those of docs/simd.md#accuracy. One source, compiled for each
//! implementation of the lanes; a test of lanes the CPU cannot run says so and checks nothing.

use super::math;
use super::{available, Lanes, W};
use crate::test_rng::Rng;

/// Distance in units in the last place between `ours` and the libm value `exact`: NaN must meet NaN, an
/// infinity the same infinity; finite values count the representable numbers between them.
fn ulps(ours: f64, exact: f64) -> f64 {
    if exact.is_nan() || ours.is_nan() {
        return if exact.is_nan() && ours.is_nan() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if exact.is_infinite() || ours.is_infinite() {
        return if ours == exact { 0.0 } else { f64::INFINITY };
    }
    let key = |x: f64| {
        let b = x.to_bits() as i64;
        if b < 0 {
            i64::MIN.wrapping_sub(b)
        } else {
            b
        }
    };
    (i128::from(key(ours)) - i128::from(key(exact))).abs() as f64
}

/// Arguments: dense over `dense`, logarithmic over every binade of both signs, random bit patterns, specials.
fn arguments(dense: (f64, f64)) -> Vec<f64> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut xs: Vec<f64> = (0..400_000)
        .map(|i| dense.0 + (dense.1 - dense.0) * i as f64 / 400_000.0)
        .collect();
    for _ in 0..400_000 {
        let x = 2f64.powf(rng.uniform(-1074.0, 1024.0));
        xs.push(if rng.next() & 1 == 0 { x } else { -x });
    }
    xs.extend((0..400_000).map(|_| f64::from_bits(rng.next())));
    xs.extend([
        0.0,
        -0.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        f64::MAX,
        -f64::MAX,
        1.0,
        -1.0,
        math::TRIG_MAX,
        -math::TRIG_MAX,
    ]);
    xs
}

/// The largest error of `ours` against `exact` over `xs`, evaluated through [`Lanes`] in chunks of [`W`].
fn max_ulps(xs: &[f64], ours: impl Fn(Lanes) -> Lanes, exact: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut worst = (0.0, f64::NAN);
    for chunk in xs.chunks(W) {
        let y = ours(Lanes::load(chunk, 0.5));
        for (&x, &v) in chunk.iter().zip(&y.to_array()) {
            let e = ulps(v, exact(x));
            if e > worst.0 || worst.1.is_nan() && e == worst.0 {
                worst = (e, x);
            }
        }
    }
    worst
}

fn check(
    name: &str,
    bound: f64,
    dense: (f64, f64),
    ours: impl Fn(Lanes) -> Lanes,
    exact: impl Fn(f64) -> f64,
) {
    check_at(name, bound, &arguments(dense), ours, exact);
}

/// [`check`] over the arguments `xs`.
fn check_at(
    name: &str,
    bound: f64,
    xs: &[f64],
    ours: impl Fn(Lanes) -> Lanes,
    exact: impl Fn(f64) -> f64,
) {
    if !runs() {
        return;
    }
    let (e, at) = max_ulps(xs, ours, exact);
    eprintln!("{name}: max {e} ulp at {at:e}");
    assert!(e <= bound, "{name}: {e} ulp at {at:e}");
}

/// Whether the CPU runs the lanes under test; if not, says so.
fn runs() -> bool {
    let yes = available();
    if !yes {
        eprintln!(
            "{}: this CPU cannot run these lanes, not tested",
            module_path!()
        );
    }
    yes
}

#[test]
fn atan_is_within_its_bound_of_libm() {
    check("atan", 2.0, (-20.0, 20.0), math::atan, f64::atan);
    // Densely about the bounds of its reduction, tan((2k - 1) pi/16), where the reduced argument is largest and,
    // above each bound, the sum arctan c + arctan t cancels most.
    let near: Vec<f64> = (1..=4)
        .flat_map(|k| {
            let bound = (f64::from(2 * k - 1) * std::f64::consts::PI / 16.0).tan();
            (0..100_000).map(move |i| bound * (1.0 + (f64::from(i) - 50_000.0) * 2e-8))
        })
        .flat_map(|x| [x, -x])
        .collect();
    check_at("atan about its bounds", 2.0, &near, math::atan, f64::atan);
}

#[test]
fn acos_is_within_its_bound_of_libm() {
    check("acos", 2.0, (-1.0, 1.0), math::acos, f64::acos);
}

#[test]
fn sin_cos_tan_are_within_their_bounds_of_libm() {
    let d = (-20.0, 20.0);
    check("sin", 2.0, d, math::sin, f64::sin);
    check("cos", 2.0, d, math::cos, f64::cos);
    check("tan", 2.0, d, math::tan, f64::tan);
}

#[test]
fn exp_and_ln_are_within_their_bounds_of_libm() {
    check("exp", 2.0, (-745.0, 710.0), math::exp, f64::exp);
    check("ln", 2.0, (0.0, 4.0), math::ln, f64::ln);
    check("cbrt", 2.0, (-8.0, 8.0), math::cbrt, f64::cbrt);
}

#[test]
fn pow_is_within_its_bound_of_libm() {
    if !runs() {
        return;
    }
    let mut rng = Rng(12345);
    let mut worst = 0.0f64;
    for _ in 0..200_000 {
        let y = rng.uniform(-4.0, 4.0);
        let x = Lanes::from_array(std::array::from_fn(|_| rng.uniform(0.0, 3.0)));
        let ours = math::pow(x, y);
        for (&a, &v) in x.to_array().iter().zip(&ours.to_array()) {
            let e = ulps(v, a.powf(y));
            let allowed = 2.0 + 2.0 * (y * a.ln()).abs();
            assert!(e <= allowed, "pow({a}, {y}): {e} ulp");
            worst = worst.max(e / allowed);
        }
    }
    eprintln!("pow: max {worst} of the bound 2 + 2|y ln x| ulp");
    let specials = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        -2.0,
        -0.5,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        5e-324,
    ];
    for y in [0.0, 1.0, 2.0, 3.0, -1.0, -2.0, -3.0, 0.5, -0.5, 0.85, 1e300] {
        for chunk in specials.chunks(W) {
            let ours = math::pow(Lanes::load(chunk, 1.0), y);
            for (&a, &v) in chunk.iter().zip(&ours.to_array()) {
                let exact = a.powf(y);
                let allowed = 2.0 + 2.0 * (y * a.abs().ln()).abs();
                let e = ulps(v, exact);
                assert!(
                    e == 0.0 || e <= allowed,
                    "pow({a}, {y}) = {v}, libm {exact}"
                );
            }
        }
    }
}

#[test]
fn masks_select_lane_by_lane() {
    if !runs() {
        return;
    }
    let a = Lanes::from_array(std::array::from_fn(|i| i as f64));
    let m = a.lt(3.0);
    assert_eq!(m.to_array(), std::array::from_fn(|i| i < 3));
    let s = m.select(a, -1.0);
    assert_eq!(
        s.to_array(),
        std::array::from_fn(|i| if i < 3 { i as f64 } else { -1.0 })
    );
    assert!(m.any() && !m.all() && m.or(!m).all() && !m.and(!m).any());
}

#[test]
fn loads_take_only_the_slice() {
    if !runs() {
        return;
    }
    let x: Vec<f64> = (0..11).map(f64::from).collect();
    assert_eq!(
        Lanes::load(&x, -1.0).to_array(),
        std::array::from_fn(|i| i as f64)
    );
    let tail = Lanes::load(&x[8..], -1.0).to_array();
    assert_eq!(tail, [8.0, 9.0, 10.0, -1.0, -1.0, -1.0, -1.0, -1.0]);
}

#[test]
fn comparisons_min_max_and_signs_treat_nan_as_f64_does() {
    if !runs() {
        return;
    }
    let specials = [
        f64::NAN,
        -1.5,
        -0.0,
        0.0,
        2.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e-310,
    ];
    let x = Lanes::from_array(specials);
    for y in specials {
        let yl = Lanes::splat(y);
        let pairs = [
            (x.min(y).to_array(), specials.map(|v| v.min(y))),
            (x.max(y).to_array(), specials.map(|v| v.max(y))),
            (yl.min(x).to_array(), specials.map(|v| y.min(v))),
            (yl.max(x).to_array(), specials.map(|v| y.max(v))),
            (
                x.clamp(-1.0, 1.0).to_array(),
                specials.map(|v| v.clamp(-1.0, 1.0)),
            ),
            (
                x.sgn().to_array(),
                specials.map(|v| {
                    if v > 0.0 {
                        1.0
                    } else if v < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                }),
            ),
            (
                x.sgn_plus().to_array(),
                specials.map(|v| if v >= 0.0 { 1.0 } else { -1.0 }),
            ),
            ((-x).to_array(), specials.map(|v| -v)),
            (x.abs().to_array(), specials.map(f64::abs)),
        ];
        for (ours, exact) in pairs {
            for (a, b) in ours.iter().zip(&exact) {
                assert!(
                    a == b || a.is_nan() && b.is_nan(),
                    "{ours:?} against {exact:?}"
                );
            }
        }
        let masks = [
            (x.lt(y), specials.map(|v| v < y)),
            (x.le(y), specials.map(|v| v <= y)),
            (x.gt(y), specials.map(|v| v > y)),
            (x.ge(y), specials.map(|v| v >= y)),
            (x.eq(y), specials.map(|v| v == y)),
            (x.ne(y), specials.map(|v| v != y)),
            (x.is_finite(), specials.map(f64::is_finite)),
        ];
        for (ours, exact) in masks {
            assert_eq!(ours.to_array(), exact, "against {y}");
        }
    }
    let neg = (-x).to_array();
    assert!(
        neg[2].is_sign_positive() && neg[3].is_sign_negative(),
        "-(+-0) flips the sign bit"
    );
}
