//! The batch API: slices of operating points evaluated in chunks, on threads, through the lanes kernel where it
//! runs (docs/simd.md#dispatch).

use super::error::EvalError;
use super::inputs::BatchInput;
use super::model::Model;
use super::point::Needs;
use super::{lanes, Outputs, N_OUTPUTS};
use crate::simd::W;
use std::sync::{Mutex, PoisonError};

/// Evaluate every point of `inputs` into the rows of `out` (one row of [`N_OUTPUTS`] per point, in
/// [`super::OUTPUT_NAMES`] order). No allocation per point. The points go through the batch kernel, eight at a
/// time, where the CPU runs it (docs/simd.md#coverage): the answers are
/// [`Model::evaluate`]'s to 1e-13 (docs/simd.md#agreement, which says where and why that is relaxed).
pub fn evaluate_batch(
    model: &Model,
    inputs: &BatchInput,
    out: &mut [[f64; N_OUTPUTS]],
) -> Result<(), EvalError> {
    inputs.check(out.len())?;
    evaluate_rows(model, inputs, 0, out);
    Ok(())
}

/// Points `start .. start + rows.len()` of `inputs` into `rows`: through the batch kernel where the CPU runs it
/// (docs/simd.md#coverage), else one at a time.
fn evaluate_rows(model: &Model, inputs: &BatchInput, start: usize, rows: &mut [[f64; N_OUTPUTS]]) {
    if lanes::runs_here() {
        lanes::evaluate_rows(model, inputs, start, rows);
    } else {
        for (j, row) in rows.iter_mut().enumerate() {
            *row = model.evaluate(&inputs.point(start + j)).to_array();
        }
    }
}

/// [`evaluate_batch`] split over `threads` threads in contiguous chunks (on the calling thread for `threads` <= 1).
/// Every point is evaluated on its own, so the answers are those of [`evaluate_batch`] whatever the split (the
/// chunks are whole multiples of the kernel's eight lanes, docs/simd.md#dispatch). The
/// calling thread takes chunks too, so a thread the system refuses to start only slows the batch down.
pub fn evaluate_batch_parallel(
    model: &Model,
    inputs: &BatchInput,
    out: &mut [[f64; N_OUTPUTS]],
    threads: usize,
) -> Result<(), EvalError> {
    if threads <= 1 {
        return evaluate_batch(model, inputs, out);
    }
    inputs.check(out.len())?;
    let chunk = chunk_len(out.len(), threads);
    in_parallel(out.chunks_mut(chunk).enumerate(), threads, |(k, rows)| {
        evaluate_rows(model, inputs, k * chunk, rows);
    });
    Ok(())
}

/// Evaluate the outputs `columns` (positions in [`super::OUTPUT_NAMES`], in the order wanted) of every point of
/// `inputs` into the column-major (k, N) buffer `out`: `out[j * N + i]` is output `columns[j]` of point `i`.
/// Where the CPU runs the batch kernel (docs/simd.md#coverage) the points go through it, eight at a
/// time, and each value is [`evaluate_batch`]'s; elsewhere only what those outputs need is worked out
/// (docs/outputs.md#selection), each value to the bit that of [`Model::evaluate`]. Threads as
/// [`evaluate_batch_parallel`], the answers independent of the split.
pub fn evaluate_columns(
    model: &Model,
    inputs: &BatchInput,
    columns: &[usize],
    out: &mut [f64],
    threads: usize,
) -> Result<(), EvalError> {
    evaluate_variants(std::slice::from_ref(model), inputs, columns, out, threads)
}

/// [`evaluate_columns`] for each of `models` (the same tyre with other parameter values, say) at the same
/// inputs, into the (P, k, N) buffer `out`: block `v` of k N values is that of `models[v]`. The points of every
/// model are split in contiguous chunks over `threads` threads together.
pub fn evaluate_variants(
    models: &[Model],
    inputs: &BatchInput,
    columns: &[usize],
    out: &mut [f64],
    threads: usize,
) -> Result<(), EvalError> {
    let n = inputs.points();
    inputs.check(n)?;
    if let Some(&index) = columns.iter().find(|&&c| c >= N_OUTPUTS) {
        return Err(EvalError::UnknownOutput { index });
    }
    let k = columns.len();
    if out.len() != models.len() * k * n {
        return Err(EvalError::LengthMismatch {
            expected: models.len() * k * n,
            name: "out",
            got: out.len(),
        });
    }
    if k == 0 || n == 0 {
        return Ok(());
    }
    let asked = Outputs::from_indices(columns);
    let chunk = chunk_len(n, threads.div_ceil(models.len()));
    let mut pieces = Vec::new();
    for (model, block) in models.iter().zip(out.chunks_mut(k * n)) {
        let need = Needs::of(model, asked);
        let mut parts: Vec<Vec<&mut [f64]>> = Vec::new();
        for column in block.chunks_mut(n) {
            for (c, part) in column.chunks_mut(chunk).enumerate() {
                match parts.get_mut(c) {
                    Some(piece) => piece.push(part),
                    None => parts.push(vec![part]),
                }
            }
        }
        pieces.extend(
            parts
                .into_iter()
                .enumerate()
                .map(|(c, piece)| (model, need, c * chunk, piece)),
        );
    }
    in_parallel(
        pieces.into_iter(),
        threads,
        |(model, need, start, mut piece)| {
            if lanes::runs_here() {
                lanes::evaluate_columns(model, inputs, &need, columns, start, &mut piece);
            } else {
                for i in 0..piece.first().map_or(0, |part| part.len()) {
                    let row = model.work_out(&inputs.point(start + i), &need).to_array();
                    for (part, &c) in piece.iter_mut().zip(columns) {
                        part[i] = row[c];
                    }
                }
            }
        },
    );
    Ok(())
}

/// Chunks per thread of a batch split over threads: smaller chunks than one per thread, so that a thread the
/// system holds up (the machine shared) leaves its work to the others.
const CHUNKS_PER_THREAD: usize = 8;
/// Fewest points in such a chunk, so that taking one costs little beside evaluating it.
const MIN_CHUNK: usize = 256;

/// The points in each chunk of `n` points split over `threads` threads (at least 1): whole multiples of the
/// kernel's [`W`] lanes, so that only a batch's last chunk is padded (docs/simd.md#dispatch).
fn chunk_len(n: usize, threads: usize) -> usize {
    if threads <= 1 {
        return n.max(1);
    }
    n.div_ceil(threads * CHUNKS_PER_THREAD)
        .max(MIN_CHUNK)
        .next_multiple_of(W)
}

/// Run `work` on every item of `items`, on the calling thread and up to `threads - 1` more, each taking the
/// next item until none is left. No work runs under the lock, so it is never poisoned; a thread the system
/// refuses to start only slows the work down.
fn in_parallel<T, I>(items: I, threads: usize, work: impl Fn(T) + Sync)
where
    T: Send,
    I: ExactSizeIterator<Item = T> + Send,
{
    let helpers = threads.min(items.len()).saturating_sub(1);
    let items = Mutex::new(items);
    let take = || loop {
        let next = items.lock().unwrap_or_else(PoisonError::into_inner).next();
        let Some(item) = next else { break };
        work(item);
    };
    std::thread::scope(|scope| {
        for _ in 0..helpers {
            if std::thread::Builder::new()
                .spawn_scoped(scope, take)
                .is_err()
            {
                break;
            }
        }
        take();
    });
}
