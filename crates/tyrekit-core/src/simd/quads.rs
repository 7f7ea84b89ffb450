//! The vector math over bundles of four lanes of the enclosing implementation (`bundle`, docs/simd.md#bundles).

#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
#[allow(
    dead_code,
    reason = "the kernel bundles some of the functions, not all (docs/simd.md#bundles)"
)]
#[path = "math.rs"]
pub mod math;

/// A bundle of four lanes.
pub type Lanes = super::bundle::Lanes<4>;
