//! [`Lanes`] as an array of [`W`] f64 (docs/simd.md#design): every operation a short element loop marked
//! `#[inline(always)]`, which LLVM turns into vector instructions for the features of the entry point it is
//! inlined into (AVX2 on x86-64 without AVX-512, the baseline of any other target; docs/simd.md#dispatch). No
//! operation rounds differently from its f64 counterpart.

#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[path = "math.rs"]
pub mod math;
#[cfg(test)]
#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[path = "tests.rs"]
mod tests;

use super::W;
use std::ops::{Add, Div, Mul, Neg, Not, Sub};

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

    /// The first `out.len()` lanes (at most [`W`]) into `out`.
    #[inline(always)]
    pub fn store(self, out: &mut [f64]) {
        let n = out.len().min(W);
        out[..n].copy_from_slice(&self.0[..n]);
    }

    /// `f` of every lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Lanes {
        let mut v = self.0;
        for x in &mut v {
            *x = f(*x);
        }
        Lanes(v)
    }

    /// `f` of every pair of lanes.
    #[inline(always)]
    pub fn zip(self, other: Lanes, f: impl Fn(f64, f64) -> f64) -> Lanes {
        let mut v = self.0;
        for (x, y) in v.iter_mut().zip(other.0) {
            *x = f(*x, y);
        }
        Lanes(v)
    }

    /// The lane-wise truth of `f`.
    #[inline(always)]
    fn test(self, other: Lanes, f: impl Fn(f64, f64) -> bool) -> Mask {
        let mut m = [false; W];
        for ((b, x), y) in m.iter_mut().zip(self.0).zip(other.0) {
            *b = f(x, y);
        }
        Mask(m)
    }

    #[inline(always)]
    pub fn abs(self) -> Lanes {
        self.map(f64::abs)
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

    /// sgn x in {-1, 0, +1} (docs/model.md#notation), as `mf::sgn`.
    #[inline(always)]
    pub fn sgn(self) -> Lanes {
        self.map(|x| {
            if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }
        })
    }

    /// sgn+ x: +1 for x >= 0, else -1 (docs/model.md#notation), as `mf::sgn_plus`.
    #[inline(always)]
    pub fn sgn_plus(self) -> Lanes {
        self.map(|x| if x >= 0.0 { 1.0 } else { -1.0 })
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
        let (a, b) = (a.into(), b.into());
        let mut v = b.0;
        for ((x, y), m) in v.iter_mut().zip(a.0).zip(self.0) {
            if m {
                *x = y;
            }
        }
        Lanes(v)
    }

    #[inline(always)]
    pub fn and(self, o: Mask) -> Mask {
        let mut m = self.0;
        for (x, y) in m.iter_mut().zip(o.0) {
            *x &= y;
        }
        Mask(m)
    }

    #[inline(always)]
    pub fn or(self, o: Mask) -> Mask {
        let mut m = self.0;
        for (x, y) in m.iter_mut().zip(o.0) {
            *x |= y;
        }
        Mask(m)
    }

    /// Whether the mask holds in any lane.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().any(|&b| b)
    }

    /// Whether the mask holds in every lane.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.iter().all(|&b| b)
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
        let mut m = self.0;
        for x in &mut m {
            *x = !*x;
        }
        Mask(m)
    }
}

/// These lanes run on every CPU (the guard of the shared tests, `simd::avx512::available` for the other lanes).
#[cfg(test)]
fn available() -> bool {
    true
}
