//! Vector math over [`Lanes`] (one source, compiled over each implementation of the lanes): atan, sin, cos, tan, exp, ln, pow and cbrt, branch-free, with the NaN and
//! infinity semantics of the f64 functions of `std` (libm). The forms are those of the Cephes library
//! (S. L. Moshier, *Methods and Programs for Mathematical Functions*, 1989): a range reduction, then a rational
//! or polynomial approximation on the reduced range; every branch of the scalar code is a select, so one
//! element function serves all lanes and LLVM vectorises it. The measured accuracy against libm is in
//! docs/simd.md#accuracy. sqrt is the hardware instruction (correctly rounded).
//!
//! sin, cos and tan reduce by multiples of pi/2 in three parts, exact for |x| < [`TRIG_MAX`]; a lane beyond that
//! (or inf, NaN) takes the libm function, in a branch that a chunk of ordinary arguments never enters.
#![allow(
    clippy::excessive_precision,
    reason = "the Cephes coefficients as published; the compiler rounds them to the nearest f64"
)]

use super::Lanes;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, LOG2_E};

/// 1.5 * 2^52: (x + MAGIC) - MAGIC rounds x to the nearest integer (ties to even) for |x| < 2^51, and the low bits
/// of x + MAGIC hold that integer.
const MAGIC: f64 = 6755399441055744.0;

/// Largest |x| that sin, cos and tan reduce themselves (docs/simd.md#accuracy).
pub const TRIG_MAX: f64 = 1048576.0;

/// The polynomial with coefficients `c`, highest first, by Estrin's scheme: neighbouring coefficients paired as
/// c_2i + c_2i+1 x, the pairs paired with x^2, and so on, a chain of about log2(len) multiply-adds where Horner's
/// scheme has len (docs/simd.md#polynomials). With `monic`, a leading coefficient 1 precedes `c` (Cephes' p1evl).
#[inline(always)]
fn estrin(x: f64, c: &[f64], monic: bool) -> f64 {
    let mut t = [0.0; 16];
    let mut len = 0;
    for &k in c.iter().rev() {
        t[len] = k;
        len += 1;
    }
    if monic {
        t[len] = 1.0;
        len += 1;
    }
    let mut power = x;
    while len > 1 {
        let half = len.div_ceil(2);
        for i in 0..half {
            t[i] = if 2 * i + 1 < len {
                t[2 * i] + power * t[2 * i + 1]
            } else {
                t[2 * i]
            };
        }
        len = half;
        power = power * power;
    }
    t[0]
}

/// The polynomial with coefficients `c`, highest first.
#[inline(always)]
fn poly(x: f64, c: &[f64]) -> f64 {
    estrin(x, c, false)
}

/// The polynomial with a leading coefficient 1, then `c` highest first (Cephes' p1evl).
#[inline(always)]
fn poly1(x: f64, c: &[f64]) -> f64 {
    estrin(x, c, true)
}

/// The nearest integer to `x` (|x| < 2^51) as f64 and as i64.
#[inline(always)]
fn round_int(x: f64) -> (f64, i64) {
    let t = x + MAGIC;
    let n = (t.to_bits() as i64).wrapping_sub(MAGIC.to_bits() as i64);
    (t - MAGIC, n)
}

/// 2^k for -1022 <= k <= 1023.
#[inline(always)]
fn pow2(k: i64) -> f64 {
    f64::from_bits((k.wrapping_add(1023) as u64) << 52)
}

/// `magnitude` with the sign of `sign`.
#[inline(always)]
fn with_sign(magnitude: f64, sign: f64) -> f64 {
    magnitude.copysign(sign)
}

/// g(z) = (arctan(sqrt z)/sqrt z - 1)/z on 0 <= z <= tan^2(pi/8), highest power first: the interpolating
/// polynomial at 12 Chebyshev nodes, worked out in 60-digit arithmetic (docs/simd.md#atan-polynomial); it is
/// within 1.2e-18 of g, far below the rounding of the f64 evaluation.
const ATAN_G: [f64; 12] = [
    0.016285756855221028,
    -0.034570561981427744,
    0.04551593220626549,
    -0.05230454270650244,
    0.05878928997834775,
    -0.06666424885738255,
    0.07692296375032143,
    -0.09090908753500877,
    0.11111111105155447,
    -0.14285714285659828,
    0.19999999999999804,
    -0.3333333333333333,
];
/// tan(3 pi/8) and tan(pi/8).
const T3P8: f64 = 2.41421356237309504880;
const TP8: f64 = 0.41421356237309504880;
/// pi/2 - FRAC_PI_2: the bits of pi/2 beyond the f64.
const MOREBITS: f64 = 6.123233995736765886130E-17;

/// arctan x: reduced to |t| <= tan(pi/8) as in Cephes atan, by t = -1/x above tan(3 pi/8) and t = (x-1)/(x+1)
/// above tan(pi/8) (Cephes: 0.66), then t + t^3 g(t^2) with the polynomial [`ATAN_G`] (one division in all, where Cephes' rational form
/// takes two).
#[inline(always)]
fn atan1(x: f64) -> f64 {
    let a = x.abs();
    let big = a > T3P8;
    let mid = !big && a > TP8;
    let num = if big {
        -1.0
    } else if mid {
        a - 1.0
    } else {
        a
    };
    let den = if big {
        a
    } else if mid {
        a + 1.0
    } else {
        1.0
    };
    let t = num / den;
    let (base, more) = if big {
        (FRAC_PI_2, MOREBITS)
    } else if mid {
        (FRAC_PI_4, 0.5 * MOREBITS)
    } else {
        (0.0, 0.0)
    };
    let z = t * t;
    let r = t * (z * poly(z, &ATAN_G)) + t;
    with_sign(base + (r + more), x)
}

/// arctan of every lane.
#[inline(always)]
pub fn atan(x: Lanes) -> Lanes {
    x.map(atan1)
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

/// |x| = q pi/2 + z with |z| <= pi/4: (z, q mod 4), for |x| < [`TRIG_MAX`].
#[inline(always)]
fn reduce_pio2(a: f64, pio4: [f64; 3]) -> (f64, i64) {
    let (q, qi) = round_int(a * std::f64::consts::FRAC_2_PI);
    let y = q + q;
    let z = ((a - y * pio4[0]) - y * pio4[1]) - y * pio4[2];
    (z, qi & 3)
}

/// sin z and cos z for |z| <= pi/4.
#[inline(always)]
fn sin_cos_kernel(z: f64) -> (f64, f64) {
    let zz = z * z;
    let s = z + z * zz * poly(zz, &SIN_C);
    let c = 1.0 - 0.5 * zz + zz * zz * poly(zz, &COS_C);
    (s, c)
}

/// sin x for |x| < [`TRIG_MAX`] (Cephes sin).
#[inline(always)]
fn sin1(x: f64) -> f64 {
    let (z, q) = reduce_pio2(x.abs(), [PIO4_1, PIO4_2, PIO4_3]);
    let (s, c) = sin_cos_kernel(z);
    let r = if q & 1 == 1 { c } else { s };
    let r = if q & 2 == 2 { -r } else { r };
    with_sign(1.0, x) * r
}

/// cos x for |x| < [`TRIG_MAX`] (Cephes cos).
#[inline(always)]
fn cos1(x: f64) -> f64 {
    let (z, q) = reduce_pio2(x.abs(), [PIO4_1, PIO4_2, PIO4_3]);
    let (s, c) = sin_cos_kernel(z);
    let r = if q & 1 == 1 { s } else { c };
    if (q + 1) & 2 == 2 {
        -r
    } else {
        r
    }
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
const TAN_Q: [f64; 4] = [
    1.36812963470692954678E4,
    -1.32089234440210967447E6,
    2.50083801823357915839E7,
    -5.38695755929454629881E7,
];

/// tan x for |x| < [`TRIG_MAX`] (Cephes tan): z + z^3 P(z^2)/Q(z^2) on |z| <= pi/4, -1/that in odd quadrants.
#[inline(always)]
fn tan1(x: f64) -> f64 {
    let (z, q) = reduce_pio2(x.abs(), TAN_PIO4);
    let zz = z * z;
    let t = z + z * (zz * poly(zz, &TAN_P) / poly1(zz, &TAN_Q));
    let r = if q & 1 == 1 { -1.0 / t } else { t };
    with_sign(1.0, x) * r
}

/// `f` of the lanes, with libm's `exact` for those beyond [`TRIG_MAX`] (and inf, NaN).
#[inline(always)]
fn trig(x: Lanes, f: impl Fn(f64) -> f64, exact: impl Fn(f64) -> f64) -> Lanes {
    let y = x.map(|v| f(v.abs().min(TRIG_MAX).copysign(v)));
    if x.abs().lt(TRIG_MAX).all() {
        return y;
    }
    let mut y = y.to_array();
    for (out, v) in y.iter_mut().zip(x.to_array()) {
        if v.abs() >= TRIG_MAX || v.is_nan() {
            *out = exact(v);
        }
    }
    Lanes::from_array(y)
}

/// sin of every lane.
#[inline(always)]
pub fn sin(x: Lanes) -> Lanes {
    trig(x, sin1, f64::sin)
}

/// cos of every lane.
#[inline(always)]
pub fn cos(x: Lanes) -> Lanes {
    trig(x, cos1, f64::cos)
}

/// tan of every lane.
#[inline(always)]
pub fn tan(x: Lanes) -> Lanes {
    trig(x, tan1, f64::tan)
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

/// e^x (Cephes exp): x = n ln 2 + r, |r| <= ln2/2, e^r = 1 + 2 r P(r^2)/(Q(r^2) - r P(r^2)), times 2^n in two
/// exact steps so that the subnormal results round once.
#[inline(always)]
fn exp1(x: f64) -> f64 {
    let xc = x.clamp(-746.0, 710.0);
    let (n, ni) = round_int(xc * LOG2_E);
    let r = (xc - n * LN2_HI) - n * LN2_LO;
    let rr = r * r;
    let px = r * poly(rr, &EXP_P);
    let e = 1.0 + 2.0 * (px / (poly(rr, &EXP_Q) - px));
    let n1 = ni >> 1;
    e * pow2(n1) * pow2(ni.wrapping_sub(n1))
}

/// e^x of every lane.
#[inline(always)]
pub fn exp(x: Lanes) -> Lanes {
    x.map(exp1)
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
const LN_Q: [f64; 5] = [
    1.12873587189167450590E1,
    4.52279145837532221105E1,
    8.29875266912776603211E1,
    7.11544750618563894466E1,
    2.31251620126765340583E1,
];

/// ln x (Cephes log): x = 2^e (1 + f) with sqrt(1/2) <= 1 + f < sqrt 2, ln x = f - f^2/2 + f^3 P(f)/Q(f) + e ln 2.
#[inline(always)]
fn ln1(x: f64) -> f64 {
    let subnormal = x < f64::MIN_POSITIVE;
    let xs = if subnormal {
        x * 18014398509481984.0
    } else {
        x
    }; // 2^54
    let bits = xs.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64 - 1022 - if subnormal { 54 } else { 0 };
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3fe0_0000_0000_0000); // [0.5, 1)
    let low = m < SQRTH;
    let e = (exponent - i64::from(low)) as f64;
    let f = if low { m + m - 1.0 } else { m - 1.0 };
    let z = f * f;
    let y = f * (z * poly(f, &LN_P) / poly1(f, &LN_Q)) - e * LN_C2 - 0.5 * z;
    let r = (f + y) + e * LN_C1;
    if x > 0.0 && x < f64::INFINITY {
        r
    } else if x == 0.0 {
        f64::NEG_INFINITY
    } else if x == f64::INFINITY {
        x
    } else {
        f64::NAN
    }
}

/// ln of every lane.
#[inline(always)]
pub fn ln(x: Lanes) -> Lanes {
    x.map(ln1)
}

/// Every lane to the power `y`, with the special cases of libm's pow: x^0 = 1 = 1^y, a negative x to an integer
/// power takes the sign of the power's parity, to any other power NaN; otherwise e^(y ln|x|). What depends on
/// `y` alone is decided once, so that the lanes are three vectorised loops (ln, exp, the signs).
#[inline(always)]
pub fn pow(x: Lanes, y: f64) -> Lanes {
    if y == 0.0 {
        return Lanes::splat(1.0);
    }
    let integer = y == y.trunc();
    let odd = integer && (y * 0.5) != (y * 0.5).trunc();
    let r = exp(y * ln(x.abs()));
    let r = if odd {
        x.zip(r, |v, r| if v.is_sign_negative() { -r } else { r })
    } else {
        r
    };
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
        with_sign(y * back, x)
    } else {
        x
    }
}

/// Cube root of every lane.
#[inline(always)]
pub fn cbrt(x: Lanes) -> Lanes {
    x.map(cbrt1)
}
