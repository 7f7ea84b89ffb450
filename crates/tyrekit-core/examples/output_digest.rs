//! A digest of the bits of every output of every option set, through the single-point path (`Model::evaluate`) and
//! the batch kernel (`evaluate_columns`), for the property files of `tests/data/tir`: one line per file and option
//! set. Two builds that print the same lines give the same bits (NaN counted as one value, whatever its payload),
//! which is what a change of structure must keep (docs/simd.md#design).
//!
//! Run: `cargo run --release -p tyrekit-core --example output_digest > digest.txt`, before and after, then `diff`.

mod support;

use std::path::Path;
use support::{batch, Lcg};
use tyrekit_core::mf::{evaluate_columns, Outputs, N_OUTPUTS};
use tyrekit_core::tir::read_tir;
use tyrekit_core::{Input, Model, Options};

/// Points per file and option set.
const POINTS: usize = 4000;

/// The property files, relative to this crate.
const FILES: [&str; 6] = [
    "tests/data/tir/MagicFormula61_Parameters.tir",
    "tests/data/tir/MagicFormula62_Parameters.tir",
    "tests/data/tir/MagicFormula52_Parameters.tir",
    "tests/data/tir/PacejkaBook_Defaults.tir",
    "tests/data/tir/chrono_HMMWV_pacejka.tir",
    "tests/data/tir/FSAE_Defaults.tir",
];

/// FNV-1a of 64-bit words.
struct Fnv(u64);

impl Fnv {
    fn add(&mut self, v: f64) {
        let bits = if v.is_nan() { u64::MAX } else { v.to_bits() };
        for byte in bits.to_le_bytes() {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// Points over the whole range of the tyre with nominal load `fz0`: lift-off, standstill, backward running, low
/// speed, large slips, turn slip, the wheel speed given or estimated, and a point that is not a number.
fn points(fz0: f64, pressure: f64, rng: &mut Lcg) -> Vec<Input> {
    (0..POINTS)
        .map(|i| Input {
            fz: if i % 97 == 5 {
                f64::NAN
            } else {
                rng.uniform(-0.1, 2.2) * fz0
            },
            kappa: rng.uniform(-0.8, 0.8),
            alpha: rng.uniform(-0.7, 0.7),
            gamma: rng.uniform(-0.2, 0.2),
            phit: if i % 2 == 0 {
                rng.uniform(-0.5, 0.5)
            } else {
                0.0
            },
            vx: match i % 6 {
                0 => 0.0,
                1 => rng.uniform(-1.5, 1.5),
                2 => rng.uniform(-30.0, 0.0),
                _ => rng.uniform(0.0, 40.0),
            },
            p: pressure * rng.uniform(0.7, 1.3),
            omega: (i % 3 == 0).then(|| rng.uniform(-150.0, 150.0)),
        })
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let all: Vec<usize> = (0..N_OUTPUTS).collect();
    for file in FILES {
        let tyre = read_tir(&Path::new(env!("CARGO_MANIFEST_DIR")).join(file))?;
        let mut rng = Lcg(20261224);
        let pressure = if tyre.params.INFLPRES > 0.0 {
            tyre.params.INFLPRES
        } else {
            2.2e5
        };
        let inputs = points(tyre.params.FNOMIN, pressure, &mut rng);
        for opts in Options::every_combination() {
            let Ok(model) = Model::new(tyre.params.clone(), opts) else {
                println!("{file} {opts:?}: refused");
                continue;
            };
            let mut point = Fnv(0xcbf2_9ce4_8422_2325);
            for input in &inputs {
                for v in model.evaluate(input).to_array() {
                    point.add(v);
                }
                for v in model.evaluate_outputs(input, Outputs::FORCES).to_array() {
                    point.add(v);
                }
            }
            // The kernel, twice: every point's wheel speed estimated, and given where the points give it.
            let mut kernel = Fnv(0xcbf2_9ce4_8422_2325);
            let column = |f: fn(&Input) -> f64| -> Vec<f64> { inputs.iter().map(f).collect() };
            let c = [
                column(|x| x.fz),
                column(|x| x.kappa),
                column(|x| x.alpha),
                column(|x| x.gamma),
                column(|x| x.phit),
                column(|x| x.vx),
                column(|x| x.p),
            ];
            let omega = column(|x| x.omega.unwrap_or(x.vx / 0.3));
            for omega in [None, Some(&omega[..])] {
                let mut out = vec![0.0; N_OUTPUTS * POINTS];
                evaluate_columns(&model, &batch(&c, omega), &all, &mut out, 1)?;
                for v in out {
                    kernel.add(v);
                }
            }
            println!(
                "{file} {opts:?}: point {:016x} kernel {:016x}",
                point.0, kernel.0
            );
        }
    }
    Ok(())
}
