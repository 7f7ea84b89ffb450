//! [`Lanes`] as an array of [`W`] f64 (docs/simd.md#design): every operation written out lane by lane and marked
//! `#[inline(always)]`, which LLVM turns into vector instructions for the target's baseline (the kernel's entry for
//! CPUs without AVX2 or AVX-512, and for other architectures; docs/simd.md#dispatch). No
//! operation rounds differently from its f64 counterpart (`mul_add` is `f64::mul_add`).

use super::{MAGIC, W};
use std::ops::{Add, Div, Mul, Neg, Not, Sub};

lanes_of_the_equations!();

/// `[$e, ...]` with `$i` bound to each lane index in turn, written out: straight-line code that LLVM's SLP
/// vectoriser turns into vector instructions, without the thousands of eight-step loops that loop passes would
/// otherwise analyse one by one before unrolling them (docs/simd.md#design).
macro_rules! lanes {
    ($i:ident => $e:expr) => {
        [
            {
                let $i = 0;
                $e
            },
            {
                let $i = 1;
                $e
            },
            {
                let $i = 2;
                $e
            },
            {
                let $i = 3;
                $e
            },
            {
                let $i = 4;
                $e
            },
            {
                let $i = 5;
                $e
            },
            {
                let $i = 6;
                $e
            },
            {
                let $i = 7;
                $e
            },
        ]
    };
}
const _: () = assert!(W == 8, "lanes! writes out eight lanes");

/// [`W`] f64 values, one per operating point of a chunk.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes([f64; W]);

/// One truth value per lane, from a comparison of [`Lanes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mask([bool; W]);

impl Lanes {
    /// Every lane NaN.
    pub const NAN: Lanes = Lanes([f64::NAN; W]);

    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes {
        Lanes([x; W])
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; W] {
        self.0
    }

    /// Lanes from an array.
    #[inline(always)]
    pub fn from_array(x: [f64; W]) -> Lanes {
        Lanes(x)
    }

    /// Lanes from the first [`W`] values of `x`, or `x` padded with `pad` when it is shorter.
    #[inline(always)]
    pub fn load(x: &[f64], pad: f64) -> Lanes {
        match x.first_chunk::<W>() {
            Some(full) => Lanes(*full),
            None => {
                let mut v = [pad; W];
                v[..x.len()].copy_from_slice(x);
                Lanes(v)
            }
        }
    }

    /// `f` of every lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Lanes {
        Lanes(lanes!(i => f(self.0[i])))
    }

    /// `f` of every pair of lanes.
    #[inline(always)]
    pub fn zip(self, other: Lanes, f: impl Fn(f64, f64) -> f64) -> Lanes {
        Lanes(lanes!(i => f(self.0[i], other.0[i])))
    }

    /// The lane-wise truth of `f`.
    #[inline(always)]
    fn test(self, other: Lanes, f: impl Fn(f64, f64) -> bool) -> Mask {
        Mask(lanes!(i => f(self.0[i], other.0[i])))
    }

    #[inline(always)]
    pub fn abs(self) -> Lanes {
        self.map(f64::abs)
    }

    /// Lane-wise `self * b + c` with one rounding, `f64::mul_add` (vector instructions where the entry point
    /// has FMA, docs/simd.md#fma).
    #[inline(always)]
    pub fn mul_add(self, b: impl Into<Lanes>, c: impl Into<Lanes>) -> Lanes {
        let (b, c) = (b.into().0, c.into().0);
        Lanes(lanes!(i => self.0[i].mul_add(b[i], c[i])))
    }

    /// Lane-wise `f64::copysign`: the magnitude of `self` with the sign of `sign`.
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        self.zip(sign, f64::copysign)
    }

    /// (m, e) with every positive finite lane = m 2^e, 1/2 <= m < 1, subnormal lanes too; unspecified (but
    /// no panic) elsewhere.
    #[inline(always)]
    pub fn frexp(self) -> (Lanes, Lanes) {
        let scaled = self.map(|x| if x < f64::MIN_POSITIVE { x * TWO_54 } else { x });
        let m = scaled
            .map(|x| f64::from_bits((x.to_bits() & 0x000f_ffff_ffff_ffff) | 0x3fe0_0000_0000_0000));
        let e = scaled.zip(self, |x, v| {
            let shift = if v < f64::MIN_POSITIVE { 54 } else { 0 };
            (((x.to_bits() >> 52) & 0x7ff) as i64 - 1022 - shift) as f64
        });
        (m, e)
    }

    /// Lanes whose bit pattern has a bit of `bits` set.
    #[inline(always)]
    pub fn has_bits(self, bits: u64) -> Mask {
        self.test(self, |x, _| x.to_bits() & bits != 0)
    }

    /// Lane-wise `self * 2^n` for integer lanes `n` with |n| <= 2044, rounded once: the product with
    /// 2^floor(n/2), exact for the callers' `self` near 1, then with 2^(n - floor(n/2)), as `vscalefpd` does.
    #[inline(always)]
    pub fn scale(self, n: Lanes) -> Lanes {
        self.zip(n, |x, n| {
            let k = (n + MAGIC).to_bits() as i64 - MAGIC.to_bits() as i64;
            let half = k >> 1;
            x * pow2(half) * pow2(k - half)
        })
    }

    #[inline(always)]
    pub fn sqrt(self) -> Lanes {
        self.map(f64::sqrt)
    }

    /// Lane-wise `f64::min` (a NaN lane gives the other operand, as `f64::min`).
    #[inline(always)]
    pub fn min(self, other: impl Into<Lanes>) -> Lanes {
        self.zip(other.into(), f64::min)
    }

    /// Lane-wise `f64::max`.
    #[inline(always)]
    pub fn max(self, other: impl Into<Lanes>) -> Lanes {
        self.zip(other.into(), f64::max)
    }

    /// Lane-wise `f64::clamp` to `[lo, hi]`; the callers' bounds are ordered model constants
    /// (docs/inputs-and-limits.md#parameters), so this cannot panic.
    #[inline(always)]
    pub fn clamp(self, lo: f64, hi: f64) -> Lanes {
        self.map(|x| x.clamp(lo, hi))
    }

    #[inline(always)]
    pub fn lt(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x < y)
    }

    #[inline(always)]
    pub fn le(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x <= y)
    }

    #[inline(always)]
    pub fn gt(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x > y)
    }

    #[inline(always)]
    pub fn ge(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x >= y)
    }

    #[inline(always)]
    pub fn eq(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x == y)
    }

    #[inline(always)]
    pub fn ne(self, o: impl Into<Lanes>) -> Mask {
        self.test(o.into(), |x, y| x != y)
    }

    /// Lanes that are finite numbers.
    #[inline(always)]
    pub fn is_finite(self) -> Mask {
        self.test(self, |x, _| x.is_finite())
    }

    /// sgn x in {-1, 0, +1} (docs/model.md#notation): `sign::sgn` of every lane.
    #[inline(always)]
    pub fn sgn(self) -> Lanes {
        self.map(crate::sign::sgn)
    }

    /// sgn+ x: +1 for x >= 0, else -1 (docs/model.md#notation): `sign::sgn_plus` of every lane.
    #[inline(always)]
    pub fn sgn_plus(self) -> Lanes {
        self.map(crate::sign::sgn_plus)
    }
}

impl From<f64> for Lanes {
    #[inline(always)]
    fn from(x: f64) -> Lanes {
        Lanes::splat(x)
    }
}

impl Mask {
    /// The truth values as an array.
    #[inline(always)]
    pub fn to_array(self) -> [bool; W] {
        self.0
    }

    /// Every lane `b`.
    #[inline(always)]
    pub fn splat(b: bool) -> Mask {
        Mask([b; W])
    }

    /// Lane-wise `a` where the mask holds, `b` elsewhere.
    #[inline(always)]
    pub fn select(self, a: impl Into<Lanes>, b: impl Into<Lanes>) -> Lanes {
        let (a, b) = (a.into().0, b.into().0);
        Lanes(lanes!(i => if self.0[i] { a[i] } else { b[i] }))
    }

    #[inline(always)]
    pub fn and(self, o: Mask) -> Mask {
        Mask(lanes!(i => self.0[i] & o.0[i]))
    }

    #[inline(always)]
    pub fn or(self, o: Mask) -> Mask {
        Mask(lanes!(i => self.0[i] | o.0[i]))
    }

    /// Whether the mask holds in any lane.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0 != [false; W]
    }

    /// Whether the mask holds in every lane.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0 == [true; W]
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident $op:tt;)*) => {$(
        impl $trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: Lanes) -> Lanes {
                self.zip(o, |x, y| x $op y)
            }
        }
        impl $trait<f64> for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: f64) -> Lanes {
                self.map(|x| x $op o)
            }
        }
        impl $trait<Lanes> for f64 {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: Lanes) -> Lanes {
                o.map(|y| self $op y)
            }
        }
    )*};
}

binary_ops! {
    Add add +;
    Sub sub -;
    Mul mul *;
    Div div /;
}

impl Neg for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn neg(self) -> Lanes {
        self.map(|x| -x)
    }
}

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        Mask(lanes!(i => !self.0[i]))
    }
}

/// These lanes run on every CPU (the guard of the shared tests, `available` of `simd::avx512` and `simd::avx2` for
/// the other lanes).
#[cfg(test)]
fn available() -> bool {
    true
}

/// 2^54, which scales a subnormal into the normal range.
const TWO_54: f64 = 18014398509481984.0;

/// 2^k for -1022 <= k <= 1023.
#[inline(always)]
fn pow2(k: i64) -> f64 {
    f64::from_bits((k.wrapping_add(1023) as u64) << 52)
}
