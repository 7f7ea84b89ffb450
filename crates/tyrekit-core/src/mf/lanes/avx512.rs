//! The kernel over AVX-512 registers (`simd::avx512`): only for code that runs after the CPU was found to have
//! AVX-512F and AVX-512DQ (`super::run`).

use crate::simd::avx512 as simd;
#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[path = "../chain.rs"]
mod chain;
#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[path = "../equations.rs"]
mod equations;
#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[path = "kernel.rs"]
mod kernel;
pub(super) use kernel::chunks;
