//! The kernel over arrays (`simd::portable`), vectorised for the features of the entry point it is inlined into
//! (`super::run`).

use crate::simd::portable as simd;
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
