//! One f64 as the lanes of the equations (docs/simd.md#design): the implementation that `Model::evaluate` compiles
//! the equations over, one operating point at a time. A [`Lanes`] is an `f64` and a [`Mask`] a `bool`; the
//! operations the other implementations have as methods of their own come from [`Number`] and [`Truth`], and the
//! math functions are those of `std` (libm), so that every value is the f64 evaluation of the equation as written.
//! A select of one point takes one of two values already worked out; the equations keep what only some points need
//! behind `Mask::any`, which for one point is whether it needs it.

/// Whether chains of the equations that do not depend on each other are worth evaluating side by side (bundles of
/// lanes, blocks of the MF 6.2 scan; docs/simd.md#bundles): not for one point, where the CPU has no lanes to fill
/// and a bundle's spare members or a block's steps past the stop would be work for nothing.
pub const OVERLAP: bool = false;

/// One operating point's value.
pub type Lanes = f64;

/// One operating point's truth value.
pub type Mask = bool;

/// What the equations import of this implementation: the types, and the traits that give f64 and bool the lanes'
/// methods.
pub mod prelude {
    pub use super::{Lanes, Mask, Number, Truth};
}

/// The methods of the other implementations' `Lanes` that f64 does not have under the same name and form:
/// comparisons by value into a `bool`, signs, and `splat`.
pub trait Number: Copy {
    /// The value itself, as every lane of a `Lanes` is `x`.
    fn splat(x: f64) -> Self;
    /// `self < o`.
    fn lt(self, o: f64) -> bool;
    /// `self <= o`.
    fn le(self, o: f64) -> bool;
    /// `self > o`.
    fn gt(self, o: f64) -> bool;
    /// `self >= o`.
    fn ge(self, o: f64) -> bool;
    /// `self == o`.
    fn eq(self, o: f64) -> bool;
    /// `self != o`: true where either is NaN.
    fn ne(self, o: f64) -> bool;
    /// sgn x in {-1, 0, +1} (docs/model.md#notation): `sign::sgn`.
    fn sgn(self) -> Self;
    /// sgn+ x: +1 for x >= 0, else -1 (docs/model.md#notation): `sign::sgn_plus`.
    fn sgn_plus(self) -> Self;
}

impl Number for f64 {
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }

    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }

    #[inline(always)]
    fn le(self, o: f64) -> bool {
        self <= o
    }

    #[inline(always)]
    fn gt(self, o: f64) -> bool {
        self > o
    }

    #[inline(always)]
    fn ge(self, o: f64) -> bool {
        self >= o
    }

    #[inline(always)]
    fn eq(self, o: f64) -> bool {
        self == o
    }

    #[inline(always)]
    fn ne(self, o: f64) -> bool {
        self != o
    }

    #[inline(always)]
    fn sgn(self) -> f64 {
        crate::sign::sgn(self)
    }

    #[inline(always)]
    fn sgn_plus(self) -> f64 {
        crate::sign::sgn_plus(self)
    }
}

/// The methods of the other implementations' `Mask`, for one point's `bool`.
pub trait Truth: Copy {
    /// `a` if true, else `b`.
    fn select(self, a: impl Into<f64>, b: impl Into<f64>) -> f64;
    /// Both.
    fn and(self, o: bool) -> bool;
    /// Either.
    fn or(self, o: bool) -> bool;
    /// Whether it holds for some point: for one point, whether it holds.
    fn any(self) -> bool;
    /// Whether it holds for every point: for one point, whether it holds.
    fn all(self) -> bool;
}

impl Truth for bool {
    #[inline(always)]
    fn select(self, a: impl Into<f64>, b: impl Into<f64>) -> f64 {
        if self {
            a.into()
        } else {
            b.into()
        }
    }

    #[inline(always)]
    fn and(self, o: bool) -> bool {
        self && o
    }

    #[inline(always)]
    fn or(self, o: bool) -> bool {
        self || o
    }

    #[inline(always)]
    fn any(self) -> bool {
        self
    }

    #[inline(always)]
    fn all(self) -> bool {
        self
    }
}

/// The math functions of the equations: those of `std` (libm).
pub mod math {
    /// arccos x.
    #[inline(always)]
    pub fn acos(x: f64) -> f64 {
        x.acos()
    }

    /// arctan x.
    #[inline(always)]
    pub fn atan(x: f64) -> f64 {
        x.atan()
    }

    /// The cube root of x.
    #[inline(always)]
    pub fn cbrt(x: f64) -> f64 {
        x.cbrt()
    }

    /// cos x.
    #[inline(always)]
    pub fn cos(x: f64) -> f64 {
        x.cos()
    }

    /// e^x.
    #[inline(always)]
    pub fn exp(x: f64) -> f64 {
        x.exp()
    }

    /// sqrt(x^2 + y^2), without overflow or underflow on the way.
    #[inline(always)]
    pub fn hypot(x: f64, y: f64) -> f64 {
        x.hypot(y)
    }

    /// x^y.
    #[inline(always)]
    pub fn pow(x: f64, y: f64) -> f64 {
        x.powf(y)
    }

    /// sin x.
    #[inline(always)]
    pub fn sin(x: f64) -> f64 {
        x.sin()
    }

    /// tan x.
    #[inline(always)]
    pub fn tan(x: f64) -> f64 {
        x.tan()
    }
}

/// `N` values of one point, as the other implementations bundle `N` lanes: each member the f64 evaluation of its
/// own chain.
pub mod bundle {
    use std::ops::{Add, Mul, Sub};

    /// `N` values.
    #[derive(Debug, Clone, Copy)]
    pub struct Lanes<const N: usize>(pub [f64; N]);

    impl<const N: usize> Lanes<N> {
        /// `f` of each member.
        #[inline(always)]
        pub fn map(self, f: impl Fn(f64) -> f64) -> Lanes<N> {
            Lanes(self.0.map(f))
        }

        /// The square root of each member.
        #[inline(always)]
        pub fn sqrt(self) -> Lanes<N> {
            self.map(f64::sqrt)
        }
    }

    /// `$trait` member by member, and with an f64 on the left.
    macro_rules! members {
        ($($trait:ident $method:ident),*) => {$(
            impl<const N: usize> $trait for Lanes<N> {
                type Output = Lanes<N>;
                #[inline(always)]
                fn $method(self, o: Lanes<N>) -> Lanes<N> {
                    let mut out = self.0;
                    for (x, y) in out.iter_mut().zip(o.0) {
                        *x = x.$method(y);
                    }
                    Lanes(out)
                }
            }
            impl<const N: usize> $trait<Lanes<N>> for f64 {
                type Output = Lanes<N>;
                #[inline(always)]
                fn $method(self, o: Lanes<N>) -> Lanes<N> {
                    o.map(|y| self.$method(y))
                }
            }
        )*};
    }

    members!(Add add, Sub sub, Mul mul);
}

/// The math functions over bundles of two: those of `std` on each member.
pub mod pairs {
    /// Math over [`super::bundle::Lanes`], member by member.
    pub mod math {
        use super::super::bundle::Lanes;

        /// arctan of each member.
        #[inline(always)]
        pub fn atan<const N: usize>(x: Lanes<N>) -> Lanes<N> {
            x.map(f64::atan)
        }

        /// cos of each member.
        #[inline(always)]
        pub fn cos<const N: usize>(x: Lanes<N>) -> Lanes<N> {
            x.map(f64::cos)
        }

        /// sin of each member.
        #[inline(always)]
        pub fn sin<const N: usize>(x: Lanes<N>) -> Lanes<N> {
            x.map(f64::sin)
        }

        /// tan of each member.
        #[inline(always)]
        pub fn tan<const N: usize>(x: Lanes<N>) -> Lanes<N> {
            x.map(f64::tan)
        }
    }
}

/// The math functions over bundles of four: those of `std` on each member, as for two.
pub mod quads {
    pub use super::pairs::math;
}
