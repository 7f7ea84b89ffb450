//! The chunk loop of the batch kernel over one implementation of the lanes (`super::simd`, docs/simd.md#design):
//! one source, compiled into each backend module of `mf::lanes`.

use super::chain::chunk;
use super::equations::Inputs;
use super::simd::{Lanes, Mask};
use crate::mf::lanes::{Job, Store};
use crate::mf::{OutputLanes, N_OUTPUTS};
use crate::simd::W;

/// The job's points, [`W`] at a time (the last chunk padded), each chunk's outputs handed to `store`. Inlined
/// into each entry point so that it is compiled for that entry's features; no closure of lanes in it, for a closure
/// is compiled without them (docs/simd.md#design).
#[allow(
    clippy::manual_map,
    reason = "`Option::map` would take a closure of lanes, its intrinsics calls (docs/simd.md#design)"
)]
#[inline(always)]
pub(in crate::mf::lanes) fn chunks(job: &Job, store: &mut Store) {
    let &Job {
        m,
        inputs,
        need,
        start,
        n,
    } = job;
    for from in (0..n).step_by(W) {
        let at = start + from;
        let to = start + n.min(from + W);
        let omega = match inputs.omega {
            Some(w) => Some(column(w, at, to)),
            None => None,
        };
        let x = Inputs {
            fz: column(inputs.fz, at, to),
            kappa: column(inputs.kappa, at, to),
            alpha: column(inputs.alpha, at, to),
            gamma: column(inputs.gamma, at, to),
            phit: column(inputs.phit, at, to),
            vx: column(inputs.vx, at, to),
            p: column(inputs.p, at, to),
            omega,
        };
        let mut valid = Mask::splat(true);
        for v in [x.fz, x.kappa, x.alpha, x.gamma, x.phit, x.vx, x.p] {
            valid = valid.and(v.is_finite());
        }
        if let Some(w) = omega {
            valid = valid.and(w.is_finite());
        }
        // A point that is no operating point is all NaN (docs/model.md#evaluation-order); it is evaluated at the
        // nominal state instead, so that it changes nothing for the other lanes.
        let (x, valid) = if valid.all() {
            (x, None)
        } else {
            let p = &m.p;
            let nominal = Inputs {
                fz: valid.select(x.fz, p.FNOMIN),
                kappa: valid.select(x.kappa, 0.0),
                alpha: valid.select(x.alpha, 0.0),
                gamma: valid.select(x.gamma, 0.0),
                phit: valid.select(x.phit, 0.0),
                vx: valid.select(x.vx, p.LONGVL),
                p: valid.select(x.p, p.NOMPRES),
                omega: match omega {
                    Some(w) => Some(valid.select(w, 0.0)),
                    None => None,
                },
            };
            (nominal, Some(valid))
        };
        store(from, &values(chunk(m, &x, need), valid));
    }
}

/// Points `at .. to` of an input column (`to - at` at most [`W`]), the last padded with the first; a constant
/// input is one value for every point (docs/simd.md#constant-inputs).
#[inline(always)]
fn column(x: &[f64], at: usize, to: usize) -> Lanes {
    match x {
        [constant] => Lanes::splat(*constant),
        _ => Lanes::load(&x[at..to], x[at]),
    }
}

/// The values of `outputs`, NaN where a `valid` mask does not hold. Loops rather than `array::map`, which LLVM may
/// leave a call compiled without the entry point's features.
#[inline(always)]
fn values(outputs: OutputLanes<Lanes>, valid: Option<Mask>) -> [[f64; W]; N_OUTPUTS] {
    let mut values = [[0.0; W]; N_OUTPUTS];
    for (value, output) in values.iter_mut().zip(outputs.to_array()) {
        *value = match valid {
            Some(valid) => valid.select(output, f64::NAN),
            None => output,
        }
        .to_array();
    }
    values
}
