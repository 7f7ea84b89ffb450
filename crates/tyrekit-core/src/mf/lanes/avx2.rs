//! The kernel over AVX2 registers (`simd::avx2`): only for code that runs after the CPU was found to have AVX2 and
//! FMA (`super::run`).

use crate::simd::avx2 as simd;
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
