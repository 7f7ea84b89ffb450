//! The batch kernel (docs/simd.md): [`W`] operating points at a time through the equations of `mf/equations.rs`
//! and the chain of `mf/chain.rs`, the source `Model::evaluate` compiles over one f64, compiled over lanes.
//!
//! It evaluates every formulation and option set; [`runs_here`] says whether the CPU runs it
//! (docs/simd.md#coverage), and the batch entries take the scalar path where it does not. The entries
//! [`evaluate_rows`] (every output, a row per point) and [`evaluate_columns`] (the outputs asked for, a column
//! each, working out only what they need) pick the widest vector extension of the CPU once per call
//! (docs/simd.md#dispatch). The chunk loop (`kernel.rs`), the chain and the
//! equations are one source compiled in three backend modules, one for each implementation of the lanes in
//! `crate::simd`.

#![allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]

#[cfg(test)]
mod tests;

use super::inputs::BatchInput;
use super::model::Model;
use super::point::Needs;
use super::{Outputs, N_OUTPUTS};
use crate::simd::W;

/// The kernel over the implementation of the lanes the module names `simd`: the chain, the equations and the chunk
/// loop compiled over it (docs/simd.md#design), and the chunk loop's entry.
macro_rules! kernel_over_simd {
    () => {
        #[path = "../chain.rs"]
        mod chain;
        #[path = "../equations.rs"]
        mod equations;
        #[path = "kernel.rs"]
        mod kernel;
        pub(super) use kernel::chunks;
    };
}

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;
mod portable;

/// Whether the kernel runs here (docs/simd.md#coverage): where `f64::mul_add` is an instruction rather than libm's
/// exact software form (docs/simd.md#fma), detected on x86-64, part of the architecture on AArch64, the
/// compile-time target features elsewhere. It then evaluates every formulation and option set.
pub(crate) fn runs_here() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        cfg!(any(target_arch = "aarch64", target_feature = "fma"))
    }
}

/// Evaluate points `start .. start + out.len()` of `inputs` into `out`, one row of every output per point;
/// [`runs_here`] must hold and `inputs` be at least `start + out.len()` long.
pub(crate) fn evaluate_rows(
    m: &Model,
    inputs: &BatchInput,
    start: usize,
    out: &mut [[f64; N_OUTPUTS]],
) {
    let need = Needs::of(m, Outputs::ALL);
    let job = Job {
        m,
        inputs,
        need: &need,
        start,
        n: out.len(),
    };
    run(&job, &mut |from, chunk| {
        for (i, row) in out[from..].iter_mut().take(W).enumerate() {
            for (value, output) in row.iter_mut().zip(chunk) {
                *value = output[i];
            }
        }
    });
}

/// Evaluate outputs `columns` (positions in [`super::OUTPUT_NAMES`]) of points `start .. start + n` of
/// `inputs` into `parts`, one slice of n values per column, working out what `need` asks for and no more
/// (docs/outputs.md#selection); [`runs_here`] must hold, `need` cover `columns`, and `inputs` be at least
/// `start + n` long.
pub(crate) fn evaluate_columns(
    m: &Model,
    inputs: &BatchInput,
    need: &Needs,
    columns: &[usize],
    start: usize,
    parts: &mut [&mut [f64]],
) {
    let n = parts.first().map_or(0, |part| part.len());
    let job = Job {
        m,
        inputs,
        need,
        start,
        n,
    };
    run(&job, &mut |from, chunk| {
        for (part, &c) in parts.iter_mut().zip(columns) {
            // A whole chunk as one fixed-size copy (a variable-length one is a call of memcpy).
            match part[from..].first_chunk_mut::<W>() {
                Some(whole) => *whole = chunk[c],
                None => {
                    let tail = &mut part[from..];
                    tail.copy_from_slice(&chunk[c][..tail.len()]);
                }
            }
        }
    });
}

/// One call of the kernel: points `start .. start + n` of `inputs` through `m`, working out what `need` asks for.
#[derive(Clone, Copy)]
struct Job<'a> {
    m: &'a Model,
    inputs: &'a BatchInput<'a>,
    need: &'a Needs,
    start: usize,
    n: usize,
}

/// Where a chunk's outputs go: called with the position of the chunk's first point (counted from the job's
/// start) and [`W`] values, a lane each, per output, in [`super::OUTPUT_NAMES`] order. A trait object, so that
/// each backend's chunk loop is compiled once whatever the store (docs/simd.md#design).
type Store<'a> = dyn FnMut(usize, &[[f64; W]; N_OUTPUTS]) + 'a;

/// The chunk loop compiled for the widest vector extension of the CPU (docs/simd.md#dispatch).
fn run(job: &Job, store: &mut Store) {
    #[cfg(target_arch = "x86_64")]
    {
        if crate::simd::avx512::available() {
            // SAFETY: the CPU has AVX-512F and AVX-512DQ, the features `chunks_avx512` is compiled for.
            return unsafe { chunks_avx512(job, store) };
        }
        if crate::simd::avx2::available() {
            // SAFETY: the CPU has AVX2 and FMA, the features `chunks_avx2` is compiled for.
            return unsafe { chunks_avx2(job, store) };
        }
    }
    portable::chunks(job, store);
}

/// The chunk loop over AVX-512 registers, compiled for AVX-512 (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq")]
fn chunks_avx512(job: &Job, store: &mut Store) {
    avx512::chunks(job, store);
}

/// The chunk loop over AVX2 registers, compiled for AVX2 and FMA (docs/simd.md#dispatch).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn chunks_avx2(job: &Job, store: &mut Store) {
    avx2::chunks(job, store);
}
