//! The kernel over AVX2 registers (`simd::avx2`): only for code that runs after the CPU was found to have AVX2 and
//! FMA (`super::run`).

use crate::simd::avx2 as simd;
kernel_over_simd!();
