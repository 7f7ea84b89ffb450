//! The kernel over arrays (`simd::portable`), vectorised for the features of the entry point it is inlined into
//! (`super::run`).

use crate::simd::portable as simd;
kernel_over_simd!();
