//! The kernel over AVX-512 registers (`simd::avx512`): only for code that runs after the CPU was found to have
//! AVX-512F and AVX-512DQ (`super::run`).

use crate::simd::avx512 as simd;
kernel_over_simd!();
