//! Vector math over [`Lanes`]: atan, acos, sin, cos, tan, exp, ln, pow and cbrt, branch-free, with the NaN and infinity
//! semantics of the f64 functions of `std` (libm); one source, compiled over each implementation of the lanes.
//! The forms are those of the Cephes library (S. L. Moshier, *Methods and Programs for Mathematical Functions*,
//! 1989): a range reduction, then a rational or polynomial approximation on the reduced range, every branch of
//! the scalar code a select. atan, sin, cos, tan and exp are written in lane operations, their polynomials and
//! reductions in fused multiply-adds (docs/simd.md#fma); ln and cbrt are element functions mapped over the lanes,
//! which LLVM vectorises. The measured accuracy against libm is in docs/simd.md#accuracy. sqrt is the hardware
//! instruction (correctly rounded).
//!
//! sin, cos and tan reduce by multiples of pi/2 in three parts, exact for |x| < [`TRIG_MAX`]; a lane beyond that
//! (or inf, NaN) takes the libm function, in a branch that a chunk of ordinary arguments never enters.
#![allow(
    clippy::excessive_precision,
    reason = "the Cephes coefficients as published; the compiler rounds them to the nearest f64"
)]

use super::Lanes;
use crate::simd::MAGIC;
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, FRAC_PI_4, FRAC_PI_8, LOG2_E};

/// sqrt(x^2 + y^2), as written: the lanes' arguments (speeds) are far from overflow.
#[inline(always)]
pub fn hypot(x: Lanes, y: Lanes) -> Lanes {
    (x * x + y * y).sqrt()
}

/// Largest |x| that sin, cos and tan reduce themselves (docs/simd.md#accuracy).
pub const TRIG_MAX: f64 = 1048576.0;

/// The polynomial with coefficients `c` (at most 16), highest first, by Estrin's scheme: neighbouring
/// coefficients paired as c_2i x + c_2i+1 from the constant term up, the pairs paired with x^2, and so on, a chain
/// of about log2(len) multiply-adds where Horner's scheme has len (docs/simd.md#polynomials). Cephes' p1evl, a
/// leading coefficient 1, is a `c` that starts with 1.
#[inline(always)]
fn poly(x: Lanes, c: &[f64]) -> Lanes {
    let x2 = x * x;
    let x4 = x2 * x2;
    estrin16(c, x, x2, x4, x4 * x4)
}

/// [`poly`] of up to 2 coefficients.
#[inline(always)]
fn estrin2(c: &[f64], x: Lanes) -> Lanes {
    match c {
        [k] => Lanes::splat(*k),
        [a, b] => x.mul_add(*a, *b),
        _ => unreachable!("estrin2 takes 1 or 2 coefficients"),
    }
}

/// [`poly`] of up to 4 coefficients: the high ones times x^2 plus the last two.
#[inline(always)]
fn estrin4(c: &[f64], x: Lanes, x2: Lanes) -> Lanes {
    if c.len() <= 2 {
        return estrin2(c, x);
    }
    let (high, low) = c.split_at(c.len() - 2);
    x2.mul_add(estrin2(high, x), estrin2(low, x))
}

/// [`poly`] of up to 8 coefficients: the high ones times x^4 plus the last four.
#[inline(always)]
fn estrin8(c: &[f64], x: Lanes, x2: Lanes, x4: Lanes) -> Lanes {
    if c.len() <= 4 {
        return estrin4(c, x, x2);
    }
    let (high, low) = c.split_at(c.len() - 4);
    x4.mul_add(estrin4(high, x, x2), estrin4(low, x, x2))
}

/// [`poly`] of up to 16 coefficients: the high ones times x^8 plus the last eight.
#[inline(always)]
fn estrin16(c: &[f64], x: Lanes, x2: Lanes, x4: Lanes, x8: Lanes) -> Lanes {
    if c.len() <= 8 {
        return estrin8(c, x, x2, x4);
    }
    let (high, low) = c.split_at(c.len() - 8);
    x8.mul_add(estrin8(high, x, x2, x4), estrin8(low, x, x2, x4))
}

/// The nearest integer to every lane (|x| < 2^51) as f64, and x + [`MAGIC`], whose low bits hold it.
#[inline(always)]
fn round_int(x: Lanes) -> (Lanes, Lanes) {
    let t = x + MAGIC;
    (t - MAGIC, t)
}

/// g(z) = (arctan(sqrt z)/sqrt z - 1)/z on 0 <= z <= tan^2(pi/16), highest power first: the interpolating
/// polynomial at 8 Chebyshev nodes, worked out in 60-digit arithmetic (docs/simd.md#atan-polynomial); it is
/// within the f64 rounding of its constant term (-1/3) of g, and z times that is below 1e-18.
const ATAN_G: [f64; 8] = [
    0.051157459679804666,
    -0.06618732486766643,
    0.07690724472468714,
    -0.0909087995193466,
    0.11111110818998077,
    -0.1428571428427355,
    0.1999999999999729,
    -0.3333333333333333,
];
/// tan((2k - 1) pi/16), k = 1 .. 4: the bounds of the intervals of |x| reduced about tan(k pi/8).
const ATAN_BOUNDS: [f64; 4] = [
    0.198912367379658,
    0.6681786379192989,
    1.496605762665489,
    5.027339492125848,
];
/// tan(pi/8) and tan(3 pi/8) rounded to f64, and the arctangents of those rounded values in two parts (the
/// first the nearest f64, the second the rest; the first of arctan(tan(pi/8)) is pi/8 rounded).
const TAN_PI_8: f64 = 0.41421356237309503;
const TAN_3PI_8: f64 = 2.414213562373095;
const ATAN_PI_8: [f64; 2] = [FRAC_PI_8, 3.060132146563891e-18];
const ATAN_3PI_8: [f64; 2] = [1.1780972450961724, 2.7563998718653792e-17];
/// pi/4 and pi/2 in two parts.
const PI_4: [f64; 2] = [FRAC_PI_4, 3.061616997868383e-17];
const PI_2: [f64; 2] = [FRAC_PI_2, 6.123233995736766e-17];

/// arctan of every lane: |x| between bounds k and k + 1 of [`ATAN_BOUNDS`] (k = 0 below the first) as
/// arctan c + arctan t about c = tan(k pi/8) rounded, t = (|x| - c)/(1 + c |x|), for k = 0 .. 3, and beyond the last
/// bound as pi/2 + arctan t, t = -1/|x|; so |t| <= tan(pi/16), and arctan t = t + t^3 g(t^2) with the polynomial
/// [`ATAN_G`]. One division, where Cephes' rational form takes two (docs/simd.md#atan-polynomial).
#[inline(always)]
pub fn atan(x: Lanes) -> Lanes {
    let a = x.abs();
    // The masks and parts written out: closures of lanes would be compiled without the entry point's features
    // (docs/simd.md#design).
    let (k1, k2, k3, k4) = (
        a.gt(ATAN_BOUNDS[0]),
        a.gt(ATAN_BOUNDS[1]),
        a.gt(ATAN_BOUNDS[2]),
        a.gt(ATAN_BOUNDS[3]),
    );
    let c = k3.select(TAN_3PI_8, k2.select(1.0, k1.select(TAN_PI_8, 0.0)));
    let t = k4.select(-1.0, a - c) / k4.select(a, a.mul_add(c, 1.0));
    let high = k4.select(
        PI_2[0],
        k3.select(
            ATAN_3PI_8[0],
            k2.select(PI_4[0], k1.select(ATAN_PI_8[0], 0.0)),
        ),
    );
    let low = k4.select(
        PI_2[1],
        k3.select(
            ATAN_3PI_8[1],
            k2.select(PI_4[1], k1.select(ATAN_PI_8[1], 0.0)),
        ),
    );
    let z = t * t;
    let r = t.mul_add(z * poly(z, &ATAN_G), t);
    (high + (r + low)).copysign(x)
}

/// arccos of every lane: 2 arctan(sqrt((1 - x)/(1 + x))), the half-angle form over [`atan`] (1 - x is exact where
/// the result is small, 1 + x where it is near pi); NaN outside [-1, 1] as in libm.
#[inline(always)]
pub fn acos(x: Lanes) -> Lanes {
    2.0 * atan(((1.0 - x) / (1.0 + x)).sqrt())
}

/// pi/4 in three parts (Cephes sin.c): the first two exact in a product with an integer below 2^27.
const PIO4_1: f64 = 7.85398125648498535156E-1;
const PIO4_2: f64 = 3.77489470793079817668E-8;
const PIO4_3: f64 = 2.69515142907905952645E-15;
const SIN_C: [f64; 6] = [
    1.58962301576546568060E-10,
    -2.50507477628578072866E-8,
    2.75573136213857245213E-6,
    -1.98412698295895385996E-4,
    8.33333333332211858878E-3,
    -1.66666666666666307295E-1,
];
const COS_C: [f64; 6] = [
    -1.13585365213876817300E-11,
    2.08757008419747316778E-9,
    -2.75573141792967388112E-7,
    2.48015872888517045348E-5,
    -1.38888888888730564116E-3,
    4.16666666666665929218E-2,
];

/// |x| = q pi/2 + z with |z| <= pi/4, for |x| < [`TRIG_MAX`]: z, and q + [`MAGIC`], whose bits 0 and 1 are those
/// of q.
#[inline(always)]
fn reduce_pio2(a: Lanes, pio4: [f64; 3]) -> (Lanes, Lanes) {
    let (q, bits) = round_int(a * FRAC_2_PI);
    let y = q * -2.0;
    let z = y.mul_add(pio4[0], a);
    let z = y.mul_add(pio4[1], z);
    (y.mul_add(pio4[2], z), bits)
}

/// sin z and cos z for |z| <= pi/4.
#[inline(always)]
fn sin_cos_kernel(z: Lanes) -> (Lanes, Lanes) {
    let zz = z * z;
    let s = (z * zz).mul_add(poly(zz, &SIN_C), z);
    let c = (zz * zz).mul_add(poly(zz, &COS_C), zz.mul_add(-0.5, 1.0));
    (s, c)
}

/// sin x for |x| < [`TRIG_MAX`] (Cephes sin).
#[inline(always)]
fn sin_reduced(x: Lanes) -> Lanes {
    let (z, q) = reduce_pio2(x.abs(), [PIO4_1, PIO4_2, PIO4_3]);
    let (s, c) = sin_cos_kernel(z);
    let r = q.has_bits(1).select(c, s);
    let r = q.has_bits(2).select(-r, r);
    Lanes::splat(1.0).copysign(x) * r
}

/// cos x for |x| < [`TRIG_MAX`] (Cephes cos).
#[inline(always)]
fn cos_reduced(x: Lanes) -> Lanes {
    let (z, q) = reduce_pio2(x.abs(), [PIO4_1, PIO4_2, PIO4_3]);
    let (s, c) = sin_cos_kernel(z);
    let r = q.has_bits(1).select(s, c);
    // Negative where q mod 4 is 1 or 2: where bit 1 of q + 1 is set (q + MAGIC + 1 is exact).
    (q + 1.0).has_bits(2).select(-r, r)
}

/// pi/4 in three parts for tan (Cephes tan.c).
const TAN_PIO4: [f64; 3] = [
    7.853981554508209228515625E-1,
    7.94662735614792836714E-9,
    3.06161699786838294307E-17,
];
const TAN_P: [f64; 3] = [
    -1.30936939181383777646E4,
    1.15351664838587416140E6,
    -1.79565251976484877988E7,
];
/// Cephes' TAN_Q after its leading coefficient 1.
const TAN_Q: [f64; 5] = [
    1.0,
    1.36812963470692954678E4,
    -1.32089234440210967447E6,
    2.50083801823357915839E7,
    -5.38695755929454629881E7,
];

/// tan x for |x| < [`TRIG_MAX`] (Cephes tan): z + z^3 P(z^2)/Q(z^2) on |z| <= pi/4, -1/that in odd quadrants.
#[inline(always)]
fn tan_reduced(x: Lanes) -> Lanes {
    let (z, q) = reduce_pio2(x.abs(), TAN_PIO4);
    let zz = z * z;
    let t = z.mul_add(zz * poly(zz, &TAN_P) / poly(zz, &TAN_Q), z);
    let r = q.has_bits(1).select(-1.0 / t, t);
    Lanes::splat(1.0).copysign(x) * r
}

/// The lanes clipped to |x| <= [`TRIG_MAX`], for the reduced forms (NaN lanes become TRIG_MAX).
#[inline(always)]
fn clipped(x: Lanes) -> Lanes {
    x.abs().min(TRIG_MAX).copysign(x)
}

/// `y`, a function of the [`clipped`] lanes, with libm's `exact` for the lanes of `x` beyond [`TRIG_MAX`] (and inf,
/// NaN). The reduced form is called before, not passed in: a function of lanes handed to a generic would be
/// compiled without the entry point's features, every intrinsic in it a call (docs/simd.md#design).
#[inline(always)]
fn trig(x: Lanes, y: Lanes, exact: impl Fn(f64) -> f64) -> Lanes {
    if x.abs().lt(TRIG_MAX).all() {
        return y;
    }
    x.zip(y, |v, reduced| {
        if v.abs() >= TRIG_MAX || v.is_nan() {
            exact(v)
        } else {
            reduced
        }
    })
}

/// sin of every lane.
#[inline(always)]
pub fn sin(x: Lanes) -> Lanes {
    trig(x, sin_reduced(clipped(x)), f64::sin)
}

/// cos of every lane.
#[inline(always)]
pub fn cos(x: Lanes) -> Lanes {
    trig(x, cos_reduced(clipped(x)), f64::cos)
}

/// tan of every lane.
#[inline(always)]
pub fn tan(x: Lanes) -> Lanes {
    trig(x, tan_reduced(clipped(x)), f64::tan)
}

/// ln 2 in two parts, the first exact in a product with an exponent (Cephes).
const LN2_HI: f64 = 6.93145751953125E-1;
const LN2_LO: f64 = 1.42860682030941723212E-6;
const EXP_P: [f64; 3] = [
    1.26177193074810590878E-4,
    3.02994407707441961300E-2,
    9.99999999999999999910E-1,
];
const EXP_Q: [f64; 4] = [
    3.00198505138664455042E-6,
    2.52448340349684104192E-3,
    2.27265548208155028766E-1,
    2.00000000000000000009E0,
];

/// e^x of every lane (Cephes exp): x = n ln 2 + r, |r| <= ln2/2, e^r = 1 + 2 r P(r^2)/(Q(r^2) - r P(r^2)), times
/// 2^n rounded once, so that the subnormal results round once.
#[inline(always)]
pub fn exp(x: Lanes) -> Lanes {
    let xc = x.clamp(-746.0, 710.0);
    let (n, _) = round_int(xc * LOG2_E);
    let r = n.mul_add(-LN2_HI, xc);
    let r = n.mul_add(-LN2_LO, r);
    let rr = r * r;
    let px = r * poly(rr, &EXP_P);
    let e = (px / (poly(rr, &EXP_Q) - px)).mul_add(2.0, 1.0);
    e.scale(n)
}

/// sqrt(1/2).
const SQRTH: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// ln 2 = LN_C1 - LN_C2, LN_C1 exact in a product with an exponent (Cephes log.c).
const LN_C1: f64 = 0.693359375;
const LN_C2: f64 = 2.121944400546905827679e-4;
const LN_P: [f64; 6] = [
    1.01875663804580931796E-4,
    4.97494994976747001425E-1,
    4.70579119878881725854E0,
    1.44989225341610930846E1,
    1.79368678507819816313E1,
    7.70838733755885391666E0,
];
/// Cephes' LN_Q after its leading coefficient 1.
const LN_Q: [f64; 6] = [
    1.0,
    1.12873587189167450590E1,
    4.52279145837532221105E1,
    8.29875266912776603211E1,
    7.11544750618563894466E1,
    2.31251620126765340583E1,
];

/// ln of every lane (Cephes log): x = 2^e (1 + f) with sqrt(1/2) <= 1 + f < sqrt 2,
/// ln x = f - f^2/2 + f^3 P(f)/Q(f) + e ln 2.
#[inline(always)]
pub fn ln(x: Lanes) -> Lanes {
    let (m, exponent) = x.frexp();
    let low = m.lt(SQRTH);
    let e = low.select(exponent - 1.0, exponent);
    let f = low.select(m + m - 1.0, m - 1.0);
    let z = f * f;
    let y = f.mul_add(z * poly(f, &LN_P) / poly(f, &LN_Q), e * -LN_C2);
    let y = z.mul_add(-0.5, y);
    let r = e.mul_add(LN_C1, f + y);
    let special = x
        .eq(0.0)
        .select(f64::NEG_INFINITY, x.eq(f64::INFINITY).select(x, f64::NAN));
    x.gt(0.0).and(x.lt(f64::INFINITY)).select(r, special)
}

/// Every lane to the power `y`, with the special cases of libm's pow: x^0 = 1 = 1^y, a negative x to an integer
/// power takes the sign of the power's parity, to any other power NaN; otherwise e^(y ln|x|). What depends on
/// `y` alone is decided once for all lanes, so that every lane takes the same lane operations; so is x = 1 in every
/// lane (a pressure at its nominal value, say), which needs no e^(y ln|x|).
#[inline(always)]
pub fn pow(x: Lanes, y: f64) -> Lanes {
    if y == 0.0 || x.eq(1.0).all() {
        return Lanes::splat(1.0);
    }
    let integer = y == y.trunc();
    let odd = integer && (y * 0.5) != (y * 0.5).trunc();
    let r = exp(y * ln(x.abs()));
    let r = if odd { r.copysign(x) } else { r };
    let r = if integer {
        r
    } else {
        x.lt(0.0).select(f64::NAN, r)
    };
    x.eq(1.0).select(1.0, r)
}

/// 2^600, 2^-600, 2^200 and 2^-200: the scaling of [`cbrt1`] into the range where y^3 neither overflows nor
/// loses bits.
const TWO_600: f64 = f64::from_bits(0x6570_0000_0000_0000);
const TWO_M600: f64 = f64::from_bits(0x1a70_0000_0000_0000);
const TWO_200: f64 = f64::from_bits(0x4c70_0000_0000_0000);
const TWO_M200: f64 = f64::from_bits(0x3370_0000_0000_0000);

/// Cube root: |x| scaled by 2^(+-600) into [2^-600, 2^600], an estimate from the exponent bits divided by 3, four
/// Newton steps, and the scale's cube root 2^(-+200) back.
#[inline(always)]
fn cbrt1(x: f64) -> f64 {
    let a = x.abs();
    let (scaled, back) = if a < TWO_M600 {
        (a * TWO_600, TWO_M200)
    } else if a > TWO_600 {
        (a * TWO_M600, TWO_200)
    } else {
        (a, 1.0)
    };
    let mut y = f64::from_bits(scaled.to_bits() / 3 + 0x2a9f_7893_0000_0000);
    for _ in 0..4 {
        y -= (y * y * y - scaled) / (3.0 * y * y);
    }
    if a > 0.0 && a < f64::INFINITY {
        (y * back).copysign(x)
    } else {
        x
    }
}

/// Cube root of every lane.
#[inline(always)]
pub fn cbrt(x: Lanes) -> Lanes {
    x.map(cbrt1)
}
