//! Magic Formula 6.1.2 steady-state model (Pacejka 2012, section 4.3.2, (4.E1)-(4.E78)) with the
//! outputs beyond those of Pacejka (2012) that MF-Tyre reports (docs/outputs.md).
//!
//! Inputs and outputs are ISO-W (TYDEX W-axis) at the contact point, SI units.

mod batch;
mod error;
mod inputs;
mod lanes;
mod model;
pub mod options;
mod outputs;
pub mod ply_conicity;
#[allow(
    clippy::duplicate_mod,
    reason = "one source compiled over each implementation of the lanes (docs/simd.md#design)"
)]
mod point;
#[cfg(test)]
mod tests;
pub mod variant;

/// The small quantity epsilon of the denominators of Pacejka (2012) (4.E6a, 4.E16, 4.E26, 4.E27, 4.E39); MF-Tyre
/// uses 1e-6 for all of them (docs/inputs-and-limits.md#epsilon).
pub(crate) const EPS: f64 = 1e-6;

pub(crate) use crate::sign::sgn_plus;

pub use batch::{evaluate_batch, evaluate_batch_parallel, evaluate_columns, evaluate_variants};
pub use error::{EvalError, InvalidParameter};
pub use inputs::BatchInput;
pub use model::Model;
pub use options::{Choice, Choices, OptionError};
pub use outputs::{Outputs, UnknownOutput};
pub use point::evaluate;
pub use variant::{CamberInput, Formulation, Options, PlyConicity, SlipAngleInput, Variant};

/// One operating point, ISO-W contact-point axes, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Input {
    /// Normal load F_z [N] (>= 0; negative is treated as 0, wheel lift-off).
    pub fz: f64,
    /// Longitudinal slip kappa = -V_sx/|V_x| [-] (4.E5).
    pub kappa: f64,
    /// Slip angle alpha [rad] (tan alpha = V_sy/|V_x| in ISO-W).
    pub alpha: f64,
    /// Inclination (camber) angle gamma [rad].
    pub gamma: f64,
    /// Turn slip phi_t [1/m] (4.75).
    pub phit: f64,
    /// Forward speed of the wheel centre V_x [m/s].
    pub vx: f64,
    /// Inflation pressure p_i [Pa].
    pub p: f64,
    /// Wheel spin rate Omega [rad/s]; `None` estimates it from (1 + kappa) V_x / R_e.
    pub omega: Option<f64>,
}

macro_rules! outputs {
    ($( $field:ident, $bit:ident, $name:literal, $unit:literal, $doc:literal; )*) => {
        /// Everything one evaluation gives, in MFeval's column order without iKya.
        #[repr(C)]
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct Output {
            $( #[doc = concat!($doc, " [", $unit, "]")] pub $field: f64, )*
        }

        /// Names of the [`Output`] fields, in order.
        pub const OUTPUT_NAMES: &[&str] = &[$( $name, )*];
        /// Units of the [`Output`] fields, in order.
        pub const OUTPUT_UNITS: &[&str] = &[$( $unit, )*];
        /// Number of [`Output`] fields.
        pub const N_OUTPUTS: usize = OUTPUT_NAMES.len();

        /// The position of each [`Output`] field in [`OUTPUT_NAMES`].
        #[allow(non_camel_case_types, reason = "one variant per output, named as the output")]
        #[derive(Clone, Copy)]
        enum Position {
            $( $field, )*
        }

        /// [`Output`] over [`Lanes`]: the outputs of one chunk of the batch kernel (docs/simd.md), a lane per
        /// point.
        #[derive(Debug, Clone, Copy)]
        pub(crate) struct OutputLanes<Lanes> {
            $( pub $field: Lanes, )*
        }

        impl<Lanes: Copy> OutputLanes<Lanes> {
            /// The fields in [`OUTPUT_NAMES`] order.
            pub(crate) fn to_array(self) -> [Lanes; N_OUTPUTS] {
                [$( self.$field, )*]
            }
        }

        impl Output {
            /// The fields in [`OUTPUT_NAMES`] order.
            pub fn to_array(&self) -> [f64; N_OUTPUTS] {
                [$( self.$field, )*]
            }

            /// Every field NaN: the answer for a point whose inputs are not numbers.
            pub fn nan() -> Self {
                Output { $( $field: f64::NAN, )* }
            }

            /// Every field outside `outputs` set to NaN.
            pub(crate) fn keep(&mut self, outputs: Outputs) {
                $( if !outputs.contains(Outputs::$bit) { self.$field = f64::NAN; } )*
            }
        }

        impl From<OutputLanes<f64>> for Output {
            /// The outputs of one point, worked out over one f64 (`point`).
            fn from(x: OutputLanes<f64>) -> Output {
                Output { $( $field: x.$field, )* }
            }
        }

        impl Outputs {
            $(
                #[doc = concat!("`", $name, "`: ", $doc, ".")]
                pub const $bit: Outputs = Outputs::at(Position::$field as usize);
            )*
        }
    };
}

outputs! {
    fx, FX, "fx", "N", "longitudinal force F_x";
    fy, FY, "fy", "N", "lateral force F_y";
    fz, FZ, "fz", "N", "normal load F_z (the input, >= 0)";
    mx, MX, "mx", "N m", "overturning couple M_x";
    my, MY, "my", "N m", "rolling resistance moment M_y";
    mz, MZ, "mz", "N m", "aligning torque M_z";
    kappa, KAPPA, "kappa", "-", "longitudinal slip used (after low-speed scaling)";
    alpha, ALPHA, "alpha", "rad", "slip angle (the input)";
    gamma, GAMMA, "gamma", "rad", "inclination angle (the input)";
    phit, PHIT, "phit", "1/m", "turn slip used";
    vx, VX, "vx", "m/s", "forward speed";
    p, P, "p", "Pa", "inflation pressure used";
    re, RE, "re", "m", "effective rolling radius R_e";
    rho, RHO, "rho", "m", "radial deflection rho_z";
    two_a, TWO_A, "two_a", "m", "contact patch length 2a";
    t, T, "t", "m", "pneumatic trail t";
    mux, MUX, "mux", "-", "longitudinal friction coefficient mu_x";
    muy, MUY, "muy", "-", "lateral friction coefficient mu_y";
    omega, OMEGA, "omega", "rad/s", "wheel spin rate";
    rl, RL, "rl", "m", "loaded radius R_l";
    two_b, TWO_B, "two_b", "m", "contact patch width 2b";
    mzr, MZR, "mzr", "N m", "residual aligning torque M_zr";
    cx, CX, "cx", "N/m", "longitudinal carcass stiffness";
    cy, CY, "cy", "N/m", "lateral carcass stiffness";
    cz, CZ, "cz", "N/m", "vertical stiffness";
    kya, KYA, "kya", "N/rad", "cornering stiffness K_y_alpha";
    sigmax, SIGMAX, "sigmax", "m", "longitudinal relaxation length";
    sigmay, SIGMAY, "sigmay", "m", "lateral relaxation length";
    kxk, KXK, "kxk", "N", "longitudinal slip stiffness K_x_kappa";
}
