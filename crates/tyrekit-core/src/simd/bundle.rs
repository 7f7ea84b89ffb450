//! [`Lanes`]: `N` lanes of the enclosing implementation stepped together, for independent chains of vector math
//! that the kernel evaluates side by side (docs/simd.md#bundles). Every operation is that of the enclosing lanes on
//! each member in turn, so that each member gives the bits it would alone; the vector math over bundles of two
//! (`pairs`) and four (`quads`), the same source as over the lanes, then interleaves the members' dependent steps,
//! which a chain alone leaves idle.

use super::{Lanes as One, Mask as OneMask};
use std::ops::{Add, Div, Mul, Neg, Not, Sub};

/// `N` members of the enclosing implementation's lanes.
#[derive(Debug, Clone, Copy)]
pub struct Lanes<const N: usize>(pub [One; N]);

/// One mask of the enclosing implementation per member of a [`Lanes`].
#[derive(Debug, Clone, Copy)]
pub struct Mask<const N: usize>(pub [OneMask; N]);

/// `$f` of each member (or pair of members) in turn, a loop rather than `array::map` or `from_fn`, whose closure
/// would be compiled without the entry point's features (docs/simd.md#design).
macro_rules! each {
    ($ty:ident, $zero:expr, |$i:ident| $f:expr) => {{
        let mut out = [$zero; N];
        for ($i, o) in out.iter_mut().enumerate() {
            *o = $f;
        }
        $ty(out)
    }};
}

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes<N> {
        Lanes([One::splat(x); N])
    }

    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64 + Copy) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].map(f))
    }

    #[inline(always)]
    pub fn zip(self, other: Lanes<N>, f: impl Fn(f64, f64) -> f64 + Copy) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].zip(other.0[i], f))
    }

    #[inline(always)]
    pub fn abs(self) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].abs())
    }

    #[inline(always)]
    pub fn sqrt(self) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].sqrt())
    }

    #[inline(always)]
    pub fn mul_add(self, b: impl Into<Lanes<N>>, c: impl Into<Lanes<N>>) -> Lanes<N> {
        let (b, c) = (b.into(), c.into());
        each!(Lanes, One::splat(0.0), |i| self.0[i]
            .mul_add(b.0[i], c.0[i]))
    }

    #[inline(always)]
    pub fn copysign(self, sign: Lanes<N>) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].copysign(sign.0[i]))
    }

    #[inline(always)]
    pub fn frexp(self) -> (Lanes<N>, Lanes<N>) {
        let mut m = [One::splat(0.0); N];
        let mut e = m;
        for i in 0..N {
            (m[i], e[i]) = self.0[i].frexp();
        }
        (Lanes(m), Lanes(e))
    }

    #[inline(always)]
    pub fn has_bits(self, bits: u64) -> Mask<N> {
        each!(Mask, OneMask::splat(false), |i| self.0[i].has_bits(bits))
    }

    #[inline(always)]
    pub fn scale(self, n: Lanes<N>) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].scale(n.0[i]))
    }

    #[inline(always)]
    pub fn min(self, other: impl Into<Lanes<N>>) -> Lanes<N> {
        let o = other.into();
        each!(Lanes, One::splat(0.0), |i| self.0[i].min(o.0[i]))
    }

    #[inline(always)]
    pub fn clamp(self, lo: f64, hi: f64) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| self.0[i].clamp(lo, hi))
    }

    #[inline(always)]
    pub fn lt(self, o: impl Into<Lanes<N>>) -> Mask<N> {
        let o = o.into();
        each!(Mask, OneMask::splat(false), |i| self.0[i].lt(o.0[i]))
    }

    #[inline(always)]
    pub fn gt(self, o: impl Into<Lanes<N>>) -> Mask<N> {
        let o = o.into();
        each!(Mask, OneMask::splat(false), |i| self.0[i].gt(o.0[i]))
    }

    #[inline(always)]
    pub fn eq(self, o: impl Into<Lanes<N>>) -> Mask<N> {
        let o = o.into();
        each!(Mask, OneMask::splat(false), |i| self.0[i].eq(o.0[i]))
    }
}

impl<const N: usize> From<f64> for Lanes<N> {
    #[inline(always)]
    fn from(x: f64) -> Lanes<N> {
        Lanes::splat(x)
    }
}

impl<const N: usize> Mask<N> {
    #[inline(always)]
    pub fn select(self, a: impl Into<Lanes<N>>, b: impl Into<Lanes<N>>) -> Lanes<N> {
        let (a, b) = (a.into(), b.into());
        each!(Lanes, One::splat(0.0), |i| self.0[i].select(a.0[i], b.0[i]))
    }

    #[inline(always)]
    pub fn and(self, o: Mask<N>) -> Mask<N> {
        each!(Mask, OneMask::splat(false), |i| self.0[i].and(o.0[i]))
    }

    /// Whether the mask holds in every lane of every member.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.iter().all(|m| m.all())
    }
}

impl<const N: usize> Not for Mask<N> {
    type Output = Mask<N>;
    #[inline(always)]
    fn not(self) -> Mask<N> {
        each!(Mask, OneMask::splat(false), |i| !self.0[i])
    }
}

impl<const N: usize> Neg for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn neg(self) -> Lanes<N> {
        each!(Lanes, One::splat(0.0), |i| -self.0[i])
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident),*) => {$(
        impl<const N: usize> $trait for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, o: Lanes<N>) -> Lanes<N> {
                each!(Lanes, One::splat(0.0), |i| self.0[i].$method(o.0[i]))
            }
        }
        impl<const N: usize> $trait<f64> for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, o: f64) -> Lanes<N> {
                self.$method(Lanes::splat(o))
            }
        }
        impl<const N: usize> $trait<Lanes<N>> for f64 {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, o: Lanes<N>) -> Lanes<N> {
                Lanes::splat(self).$method(o)
            }
        }
    )*};
}

binary_ops!(Add add, Sub sub, Mul mul, Div div);
