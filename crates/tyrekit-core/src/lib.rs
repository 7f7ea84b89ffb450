//! tyrekit-core: the semi-empirical tyre models of Pacejka, *Tire and Vehicle Dynamics* (3rd ed.), chapter 4.
//!
//! Pure Rust with no Python dependency, so that C, WASM and FMU callers get the same numbers as Python.
//! Axes are ISO-W (TYDEX W-axis, contact point), units SI, throughout. Units are written in brackets after each
//! quantity, `[N m]`, which rustdoc would otherwise take for links.
#![allow(
    rustdoc::broken_intra_doc_links,
    reason = "units in brackets, [N m], are not links"
)]

pub mod curve;
pub mod mf;
pub mod overturning;
pub mod params;
mod sign;
pub mod simd;
pub mod similarity;
#[cfg(test)]
mod test_rng;
mod text;
pub mod tir;
pub mod tyre;
pub mod units;

pub use mf::{Input, Model, Options, Output};
pub use params::Params;
pub use tyre::Tyre;
