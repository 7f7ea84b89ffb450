//! One operating point to [`Output`]: the chain of equations, and what a selection of outputs needs of it.

use super::aligning::{self, Aligning, Forces};
use super::error::EvalError;
use super::inputs::{is_operating_point, prepare, Point};
use super::lateral::PureLateral;
use super::longitudinal::PureLongitudinal;
use super::model::Model;
use super::variant::Options;
use super::zeta::Zeta;
use super::{
    carcass, contact_patch, lateral, longitudinal, overturning, rolling, rolling_radius, turn_slip,
    vertical, vertical_62, Input, Output, Outputs,
};
use crate::params::Params;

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
        let pt = prepare(self, input);
        let cz0 = vertical::pressure_stiffness(self, &pt);
        let (omega, re) = if need.omega {
            rolling_radius::rolling_radius(self, &pt, cz0, input.omega)
        } else {
            (f64::NAN, f64::NAN)
        };
        let mut z = if self.opts.turn_slip && (need.long || need.lat) {
            turn_slip::spin(self, &pt, omega)
        } else {
            Zeta::NONE
        };
        let long = if need.long {
            longitudinal::pure(self, &pt, &z)
        } else {
            PureLongitudinal::NAN
        };
        let lat = if need.lat {
            lateral::pure(self, &pt, false, &z)
        } else {
            PureLateral::NAN
        };
        let fx = if need.fx {
            longitudinal::g_x_alpha(self, &pt) * long.fx0 // (4.E50)
        } else {
            f64::NAN
        };
        let (gyk, fy) = if need.fy {
            let gyk = lateral::g_y_kappa(self, &pt, pt.gamma_s);
            let fy = gyk * lat.fy0 + lateral::s_vy_kappa(self, &pt, lat.muy, &z); // (4.E58)
            (gyk, fy)
        } else {
            (f64::NAN, f64::NAN)
        };
        let torque = if need.torque {
            self.aligning_torque(&pt, &mut z, &long, &lat, gyk, fx, fy)
        } else {
            Aligning::NAN
        };
        let mx = if need.asked.contains(Outputs::MX) {
            overturning::mx(self, &pt, fy)
        } else {
            f64::NAN
        };
        let my = if need.asked.contains(Outputs::MY) {
            rolling::my(self, &pt, fx)
        } else {
            f64::NAN
        };
        let (rho, rl, cz) = if !need.vertical {
            (f64::NAN, f64::NAN, f64::NAN)
        } else if self.forms.vertical_62 {
            vertical_62::loaded_radius(self, &pt, omega, fx, fy)
        } else {
            vertical::deflection(self, &pt, omega, fx, fy)
        };
        let (two_a, two_b) = if need.asked.intersects(Outputs::TWO_A | Outputs::TWO_B) {
            contact_patch::contact_patch(self, &pt, cz0)
        } else {
            (f64::NAN, f64::NAN)
        };
        let (cx, cy) = if need.carcass {
            carcass::stiffness(self, &pt)
        } else {
            (f64::NAN, f64::NAN)
        };
        let (sigmax, sigmay) = if need.asked.intersects(Outputs::SIGMAX | Outputs::SIGMAY) {
            carcass::relaxation_lengths(self, &pt, long.kxk, lat.kya, cx, cy)
        } else {
            (f64::NAN, f64::NAN)
        };
        let muy = if self.opts.limits {
            lat.muy.abs()
        } else {
            lat.muy
        }; // docs/outputs.md#force-extras
        Output {
            fx,
            fy,
            fz: pt.fz_raw,
            mx,
            my,
            mz: torque.mz,
            kappa: pt.kappa_out,
            alpha: if input.vx == 0.0 { 0.0 } else { input.alpha }, // docs/outputs.md#outputs
            gamma: input.gamma,
            phit: pt.phit,
            vx: input.vx,
            p: pt.p,
            re,
            rho,
            two_a,
            t: torque.t,
            mux: long.mux,
            muy,
            omega,
            rl,
            two_b,
            mzr: torque.mzr,
            cx,
            cy,
            cz,
            kya: lat.kya,
            sigmax,
            sigmay,
            kxk: long.kxk,
        }
    }

    /// M_z with t and M_zr (4.E71)-(4.E78) from the pure-slip results, G_y_kappa and the combined forces; with
    /// turn slip it first sets zeta_7, zeta_8 in `z`.
    #[allow(
        clippy::too_many_arguments,
        reason = "the quantities of the force chain the torque is built from"
    )]
    fn aligning_torque(
        &self,
        pt: &Point,
        z: &mut Zeta,
        long: &PureLongitudinal,
        lat: &PureLateral,
        gyk: f64,
        fx: f64,
        fy: f64,
    ) -> Aligning {
        let fy_prime = if self.forms.mz_52 {
            // MF 5.2: F_y less its kappa-induced part, that part with mu_y at zero camber and no spin
            // (docs/outputs.md#mf52)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                *lat
            } else {
                lateral::pure(self, pt, true, z)
            };
            fy - lateral::s_vy_kappa(self, pt, flat.muy, &Zeta::NONE)
        } else if self.forms.book_fy_prime {
            // (4.E74): G_y_kappa and F_y0 with gamma = phi_t = 0, where every zeta is 1
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 && !self.opts.turn_slip {
                *lat
            } else {
                lateral::pure(self, pt, true, &Zeta::NONE)
            };
            lateral::g_y_kappa(self, pt, 0.0) * flat.fy0
        } else {
            // MF-Tyre: G_y_kappa at the actual camber, F_y0 at gamma* = 0 with the spin factors kept
            // (docs/mf-tyre-forms.md#fy-prime)
            let flat = if pt.gamma_s == 0.0 && pt.gamma_shift == 0.0 {
                *lat
            } else {
                lateral::pure(self, pt, true, z)
            };
            gyk * flat.fy0
        };
        if self.opts.turn_slip {
            turn_slip::spin_moment(self, pt, z, lat.muy, gyk);
        }
        aligning::combined(
            self,
            pt,
            z,
            &Forces {
                fy0: lat,
                fy_prime,
                kxk: long.kxk,
                fx,
                fy,
            },
        )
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
