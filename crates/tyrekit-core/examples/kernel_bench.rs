//! Cost per point of the batch entries from Rust, against the scalar path (`Model::evaluate`, one point at a
//! time) in the same run: all outputs and the forces and moments alone, one thread and two.
//!
//! Run: `cargo run --release -p tyrekit-core --example kernel_bench [-- POINTS]` (default 10^6).

use std::time::Instant;
use tyrekit_core::mf::{
    evaluate_columns, BatchInput, Formulation, Outputs, N_OUTPUTS, OUTPUT_NAMES,
};
use tyrekit_core::tir::read_tir;
use tyrekit_core::{Input, Model, Options};

/// Timed runs per case; the fastest counts.
const RUNS: usize = 5;

/// A deterministic stream of numbers in [0, 1) (a 64-bit linear congruential generator).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = match std::env::args().nth(1) {
        Some(arg) => arg.parse()?,
        None => 1_000_000,
    };
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/MagicFormula61_Parameters.tir"
    );
    let tyre = read_tir(std::path::Path::new(path))?;
    let opts = Options {
        formulation: Formulation::of(tyre.format),
        ..Options::default()
    };
    let model = Model::new(tyre.params.clone(), opts)?;
    let p = model.params();
    let mut rng = Lcg(20240611);
    let mut column =
        |lo: f64, hi: f64| -> Vec<f64> { (0..n).map(|_| lo + (hi - lo) * rng.next()).collect() };
    let fz = column(0.3 * p.FNOMIN, 1.5 * p.FNOMIN);
    let kappa = column(-0.3, 0.3);
    let alpha = column(-0.25, 0.25);
    let gamma = column(-0.05, 0.05);
    let phit = vec![0.0; n];
    let vx = vec![p.LONGVL; n];
    let pressure = vec![p.INFLPRES; n];
    let inputs = BatchInput {
        fz: &fz,
        kappa: &kappa,
        alpha: &alpha,
        gamma: &gamma,
        phit: &phit,
        vx: &vx,
        p: &pressure,
        omega: None,
    };
    let all: Vec<usize> = (0..N_OUTPUTS).collect();
    let forces: Vec<usize> = ["fx", "fy", "mz", "mx", "my"]
        .iter()
        .map(|name| Outputs::index_of(name))
        .collect::<Result<_, _>>()?;
    let mut out = vec![0.0; N_OUTPUTS * n];
    let scalar = ns_per_point(n, || {
        for i in 0..n {
            let row = model.evaluate(&Input {
                fz: fz[i],
                kappa: kappa[i],
                alpha: alpha[i],
                gamma: gamma[i],
                phit: 0.0,
                vx: p.LONGVL,
                p: p.INFLPRES,
                omega: None,
            });
            out[i] = row.fx;
        }
    });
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
    Ok(())
}
