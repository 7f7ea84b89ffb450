//! Lanes of f64 for the batch kernel (docs/simd.md#design): a `Lanes` of [`W`] values with element-wise
//! arithmetic, comparisons into a `Mask`, and lane-wise selects, plus vector math functions of measured
//! accuracy (`math`, docs/simd.md#accuracy), in three implementations of one interface:
//!
//! - [`avx512`]: one AVX-512 register per `Lanes`, one mask register per `Mask`, each operation one intrinsic,
//!   for code that runs once the CPU was found to have AVX-512F and AVX-512DQ (docs/simd.md#dispatch);
//! - [`avx2`]: two AVX2 registers per `Lanes` and per `Mask`, each operation one intrinsic per half, for code
//!   that runs once the CPU was found to have AVX2 and FMA;
//! - [`portable`]: a `[f64; W]` per `Lanes`, each operation written out lane by lane, which LLVM vectorises for
//!   the target's baseline (any CPU, any architecture).
//!
//! The three fuse the multiply-adds written as `mul_add` (docs/simd.md#fma) and round every other operation as
//! f64 does, and `math` is one source compiled over each, so that all give the same bits.

#![allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]

/// The operations that the two register implementations of the lanes (`avx512`, `avx2`) build alike from their
/// primitives, written once: element maps, the comparisons (through the module's `compare!`), the signs, and the
/// operators and conversion with an f64 (through `Lanes::splat` and the operators of two `Lanes`).
#[cfg(target_arch = "x86_64")]
macro_rules! register_lanes_common {
    () => {
        impl Lanes {
            /// `f` of every lane. A loop rather than `array::map`, which LLVM may leave a call compiled without
            /// the entry point's features.
            #[inline(always)]
            pub fn map(self, f: impl Fn(f64) -> f64) -> Lanes {
                let mut v = self.to_array();
                for x in &mut v {
                    *x = f(*x);
                }
                Lanes::from_array(v)
            }

            /// `f` of every pair of lanes.
            #[inline(always)]
            pub fn zip(self, other: Lanes, f: impl Fn(f64, f64) -> f64) -> Lanes {
                let mut v = self.to_array();
                for (x, y) in v.iter_mut().zip(other.to_array()) {
                    *x = f(*x, y);
                }
                Lanes::from_array(v)
            }

            #[inline(always)]
            pub fn lt(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_LT_OQ, self, o.into())
            }

            #[inline(always)]
            pub fn le(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_LE_OQ, self, o.into())
            }

            #[inline(always)]
            pub fn gt(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_GT_OQ, self, o.into())
            }

            #[inline(always)]
            pub fn ge(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_GE_OQ, self, o.into())
            }

            #[inline(always)]
            pub fn eq(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_EQ_OQ, self, o.into())
            }

            /// Lane-wise `!=`: true where either lane is NaN, as for f64.
            #[inline(always)]
            pub fn ne(self, o: impl Into<Lanes>) -> Mask {
                compare!(_CMP_NEQ_UQ, self, o.into())
            }

            /// Lanes that are finite numbers: |x| < inf, false for NaN.
            #[inline(always)]
            pub fn is_finite(self) -> Mask {
                self.abs().lt(f64::INFINITY)
            }

            /// sgn x in {-1, 0, +1} (docs/model.md#notation), as `sign::sgn`: 0 for NaN.
            #[inline(always)]
            pub fn sgn(self) -> Lanes {
                self.gt(0.0).select(1.0, self.lt(0.0).select(-1.0, 0.0))
            }

            /// sgn+ x: +1 for x >= 0, else -1 (docs/model.md#notation), as `sign::sgn_plus`.
            #[inline(always)]
            pub fn sgn_plus(self) -> Lanes {
                self.ge(0.0).select(1.0, -1.0)
            }
        }

        impl From<f64> for Lanes {
            #[inline(always)]
            fn from(x: f64) -> Lanes {
                Lanes::splat(x)
            }
        }

        register_lanes_common!(@with_f64 Add add, Sub sub, Mul mul, Div div);
    };
    (@with_f64 $($trait:ident $method:ident),*) => {$(
        impl std::ops::$trait<f64> for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: f64) -> Lanes {
                self.$method(Lanes::splat(o))
            }
        }
        impl std::ops::$trait<Lanes> for f64 {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: Lanes) -> Lanes {
                Lanes::splat(self).$method(o)
            }
        }
    )*};
}

/// What each register or array implementation of the lanes has besides its own types and their methods
/// (docs/simd.md#design): the sources compiled over it (bundles, the vector math, over lanes and bundles, and
/// their tests), whether the equations overlap independent chains, the prelude they import and the compound
/// assignments.
macro_rules! lanes_of_the_equations {
    () => {
        #[path = "bundle.rs"]
        pub mod bundle;
        #[path = "math.rs"]
        pub mod math;
        #[path = "pairs.rs"]
        pub mod pairs;
        #[path = "quads.rs"]
        pub mod quads;
        #[cfg(test)]
        #[path = "tests.rs"]
        mod tests;

        /// Whether chains of the equations that do not depend on each other are worth evaluating side by side
        /// (bundles of lanes, blocks of the MF 6.2 scan; docs/simd.md#bundles): yes, for the CPU overlaps their
        /// dependent steps.
        pub const OVERLAP: bool = true;

        /// What the equations import of this implementation.
        pub mod prelude {
            pub use super::{Lanes, Mask};
        }

        lanes_of_the_equations!(@assign AddAssign add_assign Add +, SubAssign sub_assign Sub -, MulAssign mul_assign Mul *);
    };
    (@assign $($trait:ident $method:ident $binary:ident $op:tt),*) => {$(
        /// The compound assignment of the operator, as f64 has it.
        impl<T> std::ops::$trait<T> for Lanes
        where
            Lanes: std::ops::$binary<T, Output = Lanes>,
        {
            #[inline(always)]
            fn $method(&mut self, o: T) {
                *self = *self $op o;
            }
        }
    )*};
}

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
pub mod portable;
pub(crate) mod scalar;

/// 1.5 * 2^52: (x + MAGIC) - MAGIC rounds x to the nearest integer (ties to even) for |x| < 2^51, and the low bits
/// of x + MAGIC hold that integer.
const MAGIC: f64 = 6755399441055744.0;

/// Number of lanes: 8 f64, one AVX-512 register, two AVX2 registers.
pub const W: usize = 8;
