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

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
pub mod portable;

/// 1.5 * 2^52: (x + MAGIC) - MAGIC rounds x to the nearest integer (ties to even) for |x| < 2^51, and the low bits
/// of x + MAGIC hold that integer.
const MAGIC: f64 = 6755399441055744.0;

/// Number of lanes: 8 f64, one AVX-512 register, two AVX2 registers.
pub const W: usize = 8;
