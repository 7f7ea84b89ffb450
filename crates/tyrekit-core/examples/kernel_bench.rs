//! Cost per point of the batch entries from Rust, against the scalar path (`Model::evaluate`, one point at a
//! time) in the same run: all outputs and the forces and moments alone, one thread and two; and the same of the
//! MF 6.2 and MF 5.2 example files and of the MF 6.1 file with turn slip, one thread.
//!
//! Run: `cargo run --release -p tyrekit-core --example kernel_bench [-- POINTS]` (default 10^6).

mod support;

use std::time::Instant;
use support::{batch, Lcg};
use tyrekit_core::mf::{evaluate_columns, Formulation, Outputs, N_OUTPUTS, OUTPUT_NAMES};
use tyrekit_core::tir::read_tir;
use tyrekit_core::{Input, Model, Options};

/// Timed runs per case; the fastest counts.
const RUNS: usize = 5;

/// Nanoseconds a point of the fastest of [`RUNS`] runs of `f` over `n` points.
fn ns_per_point(n: usize, mut f: impl FnMut()) -> f64 {
    (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// The model of property file `path` (relative to this crate) with the file's formulation and default options,
/// turn slip on or off.
fn model_of(path: &str, turn_slip: bool) -> Result<Model, Box<dyn std::error::Error>> {
    let tyre = read_tir(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path))?;
    let opts = Options {
        formulation: Formulation::of(tyre.format),
        turn_slip,
        ..Options::default()
    };
    Ok(Model::new(tyre.params, opts)?)
}

/// `n` random combined-slip points for the tyre of `model`: (fz, kappa, alpha, gamma, phit, vx, p), the turn slip
/// phi_t random where the model has turn slip on, else 0.
fn points(model: &Model, n: usize) -> [Vec<f64>; 7] {
    let p = model.params();
    let mut rng = Lcg(20240611);
    let mut column =
        |lo: f64, hi: f64| -> Vec<f64> { (0..n).map(|_| rng.uniform(lo, hi)).collect() };
    [
        column(0.3 * p.FNOMIN, 1.5 * p.FNOMIN),
        column(-0.3, 0.3),
        column(-0.25, 0.25),
        column(-0.05, 0.05),
        if model.options().turn_slip {
            column(-0.5, 0.5)
        } else {
            vec![0.0; n]
        },
        vec![p.LONGVL; n],
        vec![p.INFLPRES; n],
    ]
}

/// Nanoseconds a point of the scalar path over the points `c`, one point at a time, working out `outputs`.
fn scalar_ns(model: &Model, c: &[Vec<f64>; 7], outputs: Outputs) -> f64 {
    let n = c[0].len();
    let mut sink = 0.0;
    let ns = ns_per_point(n, || {
        for (i, &fz) in c[0].iter().enumerate() {
            let input = Input {
                fz,
                kappa: c[1][i],
                alpha: c[2][i],
                gamma: c[3][i],
                phit: c[4][i],
                vx: c[5][i],
                p: c[6][i],
                omega: None,
            };
            sink += model.evaluate_outputs(&input, outputs).fx;
        }
    });
    std::hint::black_box(sink);
    ns
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = match std::env::args().nth(1) {
        Some(arg) => arg.parse()?,
        None => 1_000_000,
    };
    let path = "../../examples/MagicFormula61_Parameters.tir";
    let model = model_of(path, false)?;
    let c = points(&model, n);
    let inputs = batch(&c, None);
    let all: Vec<usize> = (0..N_OUTPUTS).collect();
    let forces: Vec<usize> = ["fx", "fy", "mz", "mx", "my"]
        .iter()
        .map(|name| Outputs::index_of(name))
        .collect::<Result<_, _>>()?;
    let mut out = vec![0.0; N_OUTPUTS * n];
    let scalar = scalar_ns(&model, &c, Outputs::ALL);
    println!("{n} combined-slip points of {path}, fastest of {RUNS} runs");
    println!("  scalar path (Model::evaluate per point), all {} outputs, 1 thread: {scalar:7.1} ns/point", OUTPUT_NAMES.len());
    for (what, columns) in [("all outputs", &all), ("forces only", &forces)] {
        for threads in [1, 2] {
            let out = &mut out[..columns.len() * n];
            let ns = ns_per_point(n, || {
                evaluate_columns(&model, &inputs, columns, out, threads)
                    .expect("inputs of equal length");
            });
            println!("  evaluate_columns, {what:11}, {threads} thread(s): {ns:7.1} ns/point ({:5.2} x scalar)", scalar / ns);
        }
    }
    // The other formulations, and turn slip, through the kernel (docs/simd.md#coverage)
    for (path, turn_slip) in [
        ("tests/data/tir/MagicFormula62_Parameters.tir", false),
        ("tests/data/tir/MagicFormula52_Parameters.tir", false),
        (path, true),
    ] {
        let model = model_of(path, turn_slip)?;
        let c = points(&model, n);
        let inputs = batch(&c, None);
        let file = path.rsplit('/').next().unwrap_or(path);
        let name = if turn_slip {
            format!("{file} with turn slip")
        } else {
            file.to_string()
        };
        for (what, columns, outputs) in [
            ("all outputs", &all, Outputs::ALL),
            ("forces only", &forces, Outputs::FORCES),
        ] {
            let scalar = scalar_ns(&model, &c, outputs);
            let out = &mut out[..columns.len() * n];
            let ns = ns_per_point(n, || {
                evaluate_columns(&model, &inputs, columns, out, 1).expect("inputs of equal length");
            });
            let ratio = scalar / ns;
            println!("  {name}, {what}, 1 thread: {ns:7.1} ns/point, scalar path {scalar:7.1} ({ratio:5.2} x)");
        }
    }
    Ok(())
}
