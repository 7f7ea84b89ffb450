//! The Rust side of `tk_tyre` and `tk_options`: a property file's parameters, the options, and the model built
//! from them, always in step (a change the model cannot use is refused and leaves the tyre as it was).

use crate::boundary::Error;
use crate::{
    TK_CAMBER_VARIANT, TK_ERR_ARGUMENT, TK_ERR_FILE, TK_ERR_PARAMETER, TK_FORMULATION_FILE,
    TK_PLY_CONICITY_FITTED, TK_SLIP_ANGLE_VARIANT, TK_VARIANT_MF_TYRE,
};
use std::ffi::c_int;
use std::path::Path;
use tyrekit_core::mf::{
    evaluate_batch, BatchInput, Choice, Choices, Formulation, Model, Options, N_OUTPUTS,
};
use tyrekit_core::params::Params;
use tyrekit_core::tir::{parse_tir, read_tir};
use tyrekit_core::tyre::{FileFormat, Tyre};

/// Evaluation options (C `tk_options`); start from `tk_options_default()`. The defaults are those of Python's
/// `Tyre.steady_state`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TkOptions {
    /// Equation set: `TK_VARIANT_MF_TYRE` (default, the forms of TNO's MF-Tyre 6.1.2) or `TK_VARIANT_BOOK`.
    pub variant: c_int,
    /// How alpha enters: `TK_SLIP_ANGLE_VARIANT` (default: angle for mf-tyre, tangent for book),
    /// `TK_SLIP_ANGLE_ANGLE` or `TK_SLIP_ANGLE_TANGENT`.
    pub slip_angle: c_int,
    /// How gamma enters: `TK_CAMBER_VARIANT` (default: angle for mf-tyre, sine for book), `TK_CAMBER_ANGLE` or
    /// `TK_CAMBER_SINE`.
    pub camber: c_int,
    /// Clip the inputs to the file's ranges and use the low-speed model below VXLOW (default true).
    pub limits: bool,
    /// The turn-slip and spin extension (4.75)-(4.106) (default false).
    pub turn_slip: bool,
    /// Magic Formula version: `TK_FORMULATION_FILE` (default, the file's own), `TK_FORMULATION_MF61`,
    /// `TK_FORMULATION_MF62` or `TK_FORMULATION_MF52`.
    pub formulation: c_int,
    /// Ply-steer and conicity: `TK_PLY_CONICITY_FITTED` (default, the offsets as fitted),
    /// `TK_PLY_CONICITY_EFFECTIVE` or `TK_PLY_CONICITY_EFFECTIVE_MIRRORED` (the effective inputs of
    /// (4.118)-(4.121), for the tyre on the side it was measured on or on the other).
    pub ply_conicity: c_int,
}

impl Default for TkOptions {
    fn default() -> Self {
        TkOptions {
            variant: TK_VARIANT_MF_TYRE,
            slip_angle: TK_SLIP_ANGLE_VARIANT,
            camber: TK_CAMBER_VARIANT,
            limits: true,
            turn_slip: false,
            formulation: TK_FORMULATION_FILE,
            ply_conicity: TK_PLY_CONICITY_FITTED,
        }
    }
}

/// A loaded property file ready to evaluate (C `tk_tyre`, opaque). Shared read-only, it may be evaluated from
/// several threads at once.
#[derive(Debug, Clone)]
pub struct TkTyre {
    /// The parameters as read and set (the model may hold derived ones: effective ply-steer and conicity).
    params: Params,
    /// The file's Magic Formula version, which `TK_FORMULATION_FILE` stands for.
    format: FileFormat,
    options: TkOptions,
    model: Model,
}

fn bad_option(name: &str, value: c_int) -> Error {
    Error::new(
        TK_ERR_ARGUMENT,
        format!("options.{name} = {value} is not one of its TK_ constants"),
    )
}

/// The choice of C code `code`, the core's position of the choice from `first` on.
fn coded<C: Choice>(code: c_int, first: usize) -> Result<C, Error> {
    usize::try_from(code)
        .ok()
        .and_then(|c| c.checked_sub(first))
        .and_then(C::at)
        .ok_or_else(|| bad_option(C::FIELD, code))
}

/// The choice of a field whose code is the core's position (`TK_VARIANT_*`, `TK_PLY_CONICITY_*`).
fn chosen<C: Choice>(code: c_int) -> Result<C, Error> {
    coded(code, 0)
}

/// The choice of a field whose code 0 leaves it to [`Options::resolve`] (`TK_SLIP_ANGLE_VARIANT`,
/// `TK_CAMBER_VARIANT`, `TK_FORMULATION_FILE`), the others 1 + the core's position.
fn optional<C: Choice>(code: c_int) -> Result<Option<C>, Error> {
    match code {
        0 => Ok(None),
        _ => coded(code, 1).map(Some),
    }
}

/// The model of `params` with `options` for a file of `format`.
fn build(params: &Params, format: FileFormat, options: &TkOptions) -> Result<Model, Error> {
    let choices = Choices {
        variant: chosen(options.variant)?,
        slip_angle: optional(options.slip_angle)?,
        camber: optional(options.camber)?,
        limits: options.limits,
        turn_slip: options.turn_slip,
        formulation: optional(options.formulation)?,
        ply_conicity: Some(chosen(options.ply_conicity)?),
    };
    let opts = Options::resolve(&choices, Formulation::of(format));
    Model::new(params.clone(), opts).map_err(|e| Error::new(TK_ERR_PARAMETER, e.to_string()))
}

impl TkTyre {
    /// The tyre of a loaded property file, with the default options.
    fn new(tyre: Tyre) -> Result<TkTyre, Error> {
        let options = TkOptions::default();
        let model = build(&tyre.params, tyre.format, &options)?;
        Ok(TkTyre {
            params: tyre.params,
            format: tyre.format,
            options,
            model,
        })
    }

    /// Read the property file at `path`.
    pub fn open(path: &Path) -> Result<TkTyre, Error> {
        let tyre = read_tir(path).map_err(|e| Error::new(TK_ERR_FILE, e.to_string()))?;
        TkTyre::new(tyre)
    }

    /// Parse property-file text; `source` names it in errors.
    pub fn parse(text: &str, source: &str) -> Result<TkTyre, Error> {
        let tyre = parse_tir(text, source).map_err(|e| Error::new(TK_ERR_FILE, e.to_string()))?;
        TkTyre::new(tyre)
    }

    /// The options the tyre evaluates with.
    pub fn options(&self) -> TkOptions {
        self.options
    }

    /// Evaluate with `options` from now on; an option out of range or a model the options cannot build is
    /// refused, and the tyre keeps its options.
    pub fn set_options(&mut self, options: &TkOptions) -> Result<(), Error> {
        self.model = build(&self.params, self.format, options)?;
        self.options = *options;
        Ok(())
    }

    /// The value of the parameter with `.tir` key `key` (case-insensitive), SI units.
    pub fn param(&self, key: &str) -> Result<f64, Error> {
        self.params.get(key).ok_or_else(|| unknown(key))
    }

    /// Set the parameter with `.tir` key `key` (SI units); a value the model cannot use (e.g. FNOMIN <= 0) is
    /// refused, and the tyre keeps the value it had.
    pub fn set_param(&mut self, key: &str, value: f64) -> Result<(), Error> {
        let mut params = self.params.clone();
        if !params.set(key, value) {
            return Err(unknown(key));
        }
        self.model = build(&params, self.format, &self.options)?;
        self.params = params;
        Ok(())
    }

    /// The model the tyre evaluates.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The steady state at every point of `inputs` into the rows of `out` (`tyrekit_core::mf::evaluate_batch`).
    pub fn steady_state(
        &self,
        inputs: &BatchInput,
        out: &mut [[f64; N_OUTPUTS]],
    ) -> Result<(), Error> {
        evaluate_batch(&self.model, inputs, out)
            .map_err(|e| Error::new(TK_ERR_ARGUMENT, e.to_string()))
    }
}

fn unknown(key: &str) -> Error {
    Error::new(TK_ERR_PARAMETER, format!("unknown parameter {key:?}"))
}
