//! One operating point to [`Output`]: the chain of equations over one f64 (`crate::simd::scalar`), and what a
//! selection of outputs needs of it.

use super::error::EvalError;
use super::inputs::is_operating_point;
use super::model::Model;
use super::variant::Options;
use super::{Input, Output, Outputs};
use crate::params::Params;
use crate::simd::scalar as simd;
#[path = "chain.rs"]
mod chain;
#[path = "equations.rs"]
pub(super) mod equations;
use equations::Inputs;

impl Model {
    /// Evaluate one operating point: every output ([`Model::evaluate_outputs`] of [`Outputs::ALL`]).
    ///
    /// Every input must be a finite number: a NaN or infinite input makes every output of that point NaN (and
    /// only of that point in a batch). A negative load is lift-off (treated as 0: forces and moments vanish);
    /// V_x = 0 and huge slips give finite outputs (with limit checks, slips are clipped to the file's ranges).
    pub fn evaluate(&self, input: &Input) -> Output {
        self.evaluate_outputs(input, Outputs::ALL)
    }

    /// Evaluate the outputs in `outputs` of one operating point, working out only what they need
    /// (docs/outputs.md#selection); the others are NaN. Each output asked for is, to the bit, that of
    /// [`Model::evaluate`].
    pub fn evaluate_outputs(&self, input: &Input, outputs: Outputs) -> Output {
        let mut out = self.work_out(input, &Needs::of(self, outputs));
        if outputs != Outputs::ALL {
            out.keep(outputs);
        }
        out
    }

    /// The outputs of one point as far as `need` asks: what it does not need is NaN, what it needs (the
    /// outputs asked for and those they are built from) is worked out.
    pub(super) fn work_out(&self, input: &Input, need: &Needs) -> Output {
        if !is_operating_point(input) {
            return Output::nan();
        }
        chain::chunk(self, &inputs(input), need).into()
    }
}

/// `input` as the equations take it.
pub(super) fn inputs(input: &Input) -> Inputs {
    Inputs {
        fz: input.fz,
        kappa: input.kappa,
        alpha: input.alpha,
        gamma: input.gamma,
        phit: input.phit,
        vx: input.vx,
        p: input.p,
        omega: input.omega,
    }
}

/// What a selection of outputs needs worked out: the dependency graph of docs/outputs.md#selection.
#[derive(Debug, Clone, Copy)]
pub(super) struct Needs {
    /// The outputs asked for.
    pub asked: Outputs,
    /// Wheel speed and effective rolling radius.
    pub omega: bool,
    /// Pure longitudinal slip: F_x0, mu_x, K_x_kappa.
    pub long: bool,
    /// Pure side slip: F_y0, mu_y, K_y_alpha.
    pub lat: bool,
    /// Combined-slip F_x and F_y.
    pub fx: bool,
    pub fy: bool,
    /// M_z, t and M_zr.
    pub torque: bool,
    /// Deflection, loaded radius and vertical stiffness.
    pub vertical: bool,
    /// Carcass stiffnesses.
    pub carcass: bool,
}

impl Needs {
    pub(super) fn of(m: &Model, asked: Outputs) -> Needs {
        let torque = asked.intersects(Outputs::MZ | Outputs::T | Outputs::MZR);
        let vertical = asked.intersects(Outputs::RHO | Outputs::RL | Outputs::CZ);
        // MF 6.x relaxation lengths from the slip and carcass stiffnesses, MF 5.2's from the load alone
        let slip_relaxation =
            asked.intersects(Outputs::SIGMAX | Outputs::SIGMAY) && !m.forms.geometry_52;
        let fx = asked.intersects(Outputs::FX | Outputs::MY) || torque || vertical;
        let fy = asked.intersects(Outputs::FY | Outputs::MX) || torque || vertical;
        let long = fx || asked.intersects(Outputs::MUX | Outputs::KXK) || slip_relaxation;
        let lat = fy || asked.intersects(Outputs::MUY | Outputs::KYA) || slip_relaxation;
        Needs {
            asked,
            omega: asked.intersects(Outputs::RE | Outputs::OMEGA)
                || vertical
                || (m.opts.turn_slip && (long || lat)),
            long,
            lat,
            fx,
            fy,
            torque,
            vertical,
            carcass: asked.intersects(Outputs::CX | Outputs::CY) || slip_relaxation,
        }
    }
}

/// Evaluate one point: `Model::new(params, opts)?.evaluate(input)`.
pub fn evaluate(params: &Params, opts: &Options, input: &Input) -> Result<Output, EvalError> {
    Ok(Model::new(params.clone(), *opts)?.evaluate(input))
}
