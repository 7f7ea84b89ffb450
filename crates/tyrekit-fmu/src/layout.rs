//! The FMU's variables: names, value references, start values, units. `tyrekit fmu` writes modelDescription.xml
//! from [`description`] (exported as `tyrekit_fmu_variables`), read from the very library it puts in the FMU, so
//! the two cannot disagree (docs/embedding.md#fmu-variables).

use std::ffi::c_int;
use tyrekit::TkOptions;
use tyrekit_core::mf::{OUTPUT_NAMES, OUTPUT_UNITS};
use tyrekit_core::params::{ParamInfo, PARAMS};

/// A start value: a number, or the value of a `.tir` parameter of the tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Value(f64),
    Param(&'static str),
}

/// An input of the FMU, named `<name>_in` (the outputs repeat the inputs under their plain names).
#[derive(Debug)]
pub struct InputVar {
    /// The quantity, as the output of the same name.
    pub name: &'static str,
    pub start: Start,
    pub description: &'static str,
}

/// The inputs, in the order of `tk_steady_state`'s arrays.
pub const INPUTS: [InputVar; 7] = [
    InputVar {
        name: "fz",
        start: Start::Param("FNOMIN"),
        description: "normal load F_z",
    },
    InputVar {
        name: "kappa",
        start: Start::Value(0.0),
        description: "longitudinal slip kappa",
    },
    InputVar {
        name: "alpha",
        start: Start::Value(0.0),
        description: "slip angle alpha",
    },
    InputVar {
        name: "gamma",
        start: Start::Value(0.0),
        description: "inclination angle gamma",
    },
    InputVar {
        name: "phit",
        start: Start::Value(0.0),
        description: "turn slip phi_t",
    },
    InputVar {
        name: "vx",
        start: Start::Param("LONGVL"),
        description: "forward speed V_x",
    },
    InputVar {
        name: "p",
        start: Start::Value(0.0),
        description: "inflation pressure; 0 stands for the parameter INFLPRES",
    },
];
/// Index of kappa in [`INPUTS`].
pub const KAPPA: usize = 1;
/// Index of alpha in [`INPUTS`].
pub const ALPHA: usize = 2;
/// Index of V_x in [`INPUTS`].
pub const VX: usize = 5;

/// A continuous state: a slip input after first-order relaxation (docs/embedding.md#relaxation).
#[derive(Debug)]
pub struct StateVar {
    pub name: &'static str,
    /// The input it relaxes, an index of [`INPUTS`].
    pub input: usize,
    /// The unit of its time derivative.
    pub derivative_unit: &'static str,
    pub description: &'static str,
}

/// The continuous states, kappa' and alpha'.
pub const STATES: [StateVar; 2] = [
    StateVar {
        name: "kappa_relaxed",
        input: KAPPA,
        derivative_unit: "1/s",
        description: "kappa', kappa relaxed over sigma_x (with relaxation; constant without)",
    },
    StateVar {
        name: "alpha_relaxed",
        input: ALPHA,
        derivative_unit: "rad/s",
        description: "alpha', alpha relaxed over sigma_y (with relaxation; constant without)",
    },
];

/// An Integer parameter: a field of `tk_options`, with the same values.
#[derive(Debug)]
pub struct IntegerOption {
    pub name: &'static str,
    pub description: &'static str,
    pub field: fn(&mut TkOptions) -> &mut c_int,
}

/// The Integer parameters.
pub const INTEGER_OPTIONS: [IntegerOption; 5] = [
    IntegerOption {
        name: "variant",
        description:
            "equations: 0 mf-tyre (TNO MF-Tyre 6.1.2 forms), 1 book (Pacejka 2012 as printed)",
        field: |o| &mut o.variant,
    },
    IntegerOption {
        name: "slip_angle",
        description: "alpha* of the equations: 0 the variant's, 1 alpha, 2 tan(alpha) sgn(V_x)",
        field: |o| &mut o.slip_angle,
    },
    IntegerOption {
        name: "camber",
        description: "gamma* of the equations: 0 the variant's, 1 gamma, 2 sin(gamma)",
        field: |o| &mut o.camber,
    },
    IntegerOption {
        name: "formulation",
        description: "Magic Formula version: 0 the file's own, 1 MF 6.1, 2 MF 6.2, 3 MF 5.2",
        field: |o| &mut o.formulation,
    },
    IntegerOption {
        name: "ply_conicity",
        description:
            "ply-steer and conicity: 0 as fitted, 1 effective inputs, 2 effective, tyre mirrored",
        field: |o| &mut o.ply_conicity,
    },
];

/// What a Boolean parameter switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flag {
    /// `tk_options.limits`.
    Limits,
    /// `tk_options.turn_slip`.
    TurnSlip,
    /// First-order relaxation of kappa and alpha (docs/embedding.md#relaxation).
    Relaxation,
}

/// A Boolean parameter.
#[derive(Debug)]
pub struct BooleanOption {
    pub name: &'static str,
    pub description: &'static str,
    pub flag: Flag,
}

/// The Boolean parameters.
pub const BOOLEAN_OPTIONS: [BooleanOption; 3] = [
    BooleanOption {
        name: "limits",
        description: "clip the inputs to the file's ranges, low-speed model below VXLOW",
        flag: Flag::Limits,
    },
    BooleanOption {
        name: "turn_slip",
        description: "turn-slip and spin extension (Pacejka 2012, 4.75-4.106)",
        flag: Flag::TurnSlip,
    },
    BooleanOption {
        name: "relaxation",
        description:
            "first-order relaxation of kappa and alpha over sigma_x, sigma_y; off: the steady state",
        flag: Flag::Relaxation,
    },
];

impl Flag {
    /// The field of `options` it is; None for relaxation, which is the FMU's own.
    pub fn field(self, options: &mut TkOptions) -> Option<&mut bool> {
        match self {
            Flag::Limits => Some(&mut options.limits),
            Flag::TurnSlip => Some(&mut options.turn_slip),
            Flag::Relaxation => None,
        }
    }

    /// Its default: that of `tk_options_default`, relaxation off.
    pub fn default(self) -> bool {
        self.field(&mut TkOptions::default()).is_some_and(|on| *on)
    }
}

/// First value reference of the outputs (Real), in `OUTPUT_NAMES` order; the inputs are 0 to 6.
const OUTPUT0: u32 = 100;
/// First value reference of the states (Real).
const STATE0: u32 = 200;
/// First value reference of the state derivatives (Real).
const DERIVATIVE0: u32 = 210;
/// Value reference of the first parameter of the tyre (Real): 1000 + its row in the parameter table.
const PARAM0: u32 = 1000;
/// First value reference of the Integer parameters.
const INTEGER0: u32 = 300;
/// First value reference of the Boolean parameters.
const BOOLEAN0: u32 = 400;

/// A Real variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RealVar {
    /// An index of [`INPUTS`].
    Input(usize),
    /// An index of `OUTPUT_NAMES`.
    Output(usize),
    /// An index of [`STATES`].
    State(usize),
    /// The derivative of a state, an index of [`STATES`].
    Derivative(usize),
    /// A parameter of the tyre, by `.tir` key.
    Param(&'static str),
}

/// The tyre's parameters that are FMU parameters: every one the equations use, FITTYP aside (the `formulation`
/// parameter stands for it), with its value reference.
pub fn params() -> impl Iterator<Item = (u32, &'static ParamInfo)> {
    (PARAM0..)
        .zip(PARAMS)
        .filter(|(_, p)| p.used && p.name != "FITTYP")
}

/// The Real variable of value reference `vr`.
pub fn real(vr: u32) -> Option<RealVar> {
    let index = |first: u32, n: usize| vr.checked_sub(first).map(|i| i as usize).filter(|&i| i < n);
    index(0, INPUTS.len())
        .map(RealVar::Input)
        .or_else(|| index(OUTPUT0, OUTPUT_NAMES.len()).map(RealVar::Output))
        .or_else(|| index(STATE0, STATES.len()).map(RealVar::State))
        .or_else(|| index(DERIVATIVE0, STATES.len()).map(RealVar::Derivative))
        .or_else(|| {
            params()
                .find(|&(r, _)| r == vr)
                .map(|(_, p)| RealVar::Param(p.name))
        })
}

/// The Integer parameter of value reference `vr`.
pub fn integer(vr: u32) -> Option<&'static IntegerOption> {
    INTEGER_OPTIONS.get(vr.checked_sub(INTEGER0)? as usize)
}

/// The Boolean parameter of value reference `vr`.
pub fn boolean(vr: u32) -> Option<&'static BooleanOption> {
    BOOLEAN_OPTIONS.get(vr.checked_sub(BOOLEAN0)? as usize)
}

/// The unit of the output named `name` ("-" for none).
fn unit_of(name: &str) -> &'static str {
    OUTPUT_NAMES
        .iter()
        .position(|n| *n == name)
        .map_or("-", |i| OUTPUT_UNITS[i])
}

/// The columns of [`description`].
const COLUMNS: &str =
    "vr\ttype\tcausality\tvariability\tname\tstart\tderivative\tunit\tdescription";

/// Every variable, one tab-separated line each after a header line naming the columns ([`COLUMNS`]): value
/// reference, type (Real, Integer, Boolean), causality, variability, name, start (a number, true/false, or the
/// `.tir` key whose value it is; empty for calculated variables), the value reference of the state a derivative
/// belongs to, the SI unit ("-" dimensionless; empty for the tyre's parameters, whose units are those of the
/// parameter table), and a description. In value-reference order within each type.
pub fn description() -> String {
    let mut lines = vec![COLUMNS.to_string()];
    let mut line = |fields: [&str; 9]| lines.push(fields.join("\t"));
    for (vr, input) in (0u32..).zip(&INPUTS) {
        let start = match input.start {
            Start::Value(v) => v.to_string(),
            Start::Param(key) => key.to_string(),
        };
        let name = format!("{}_in", input.name);
        let vr = vr.to_string();
        let unit = unit_of(input.name);
        line([
            &vr,
            "Real",
            "input",
            "continuous",
            &name,
            &start,
            "",
            unit,
            input.description,
        ]);
    }
    for (vr, (name, unit)) in (OUTPUT0..).zip(OUTPUT_NAMES.iter().zip(OUTPUT_UNITS)) {
        line([
            &vr.to_string(),
            "Real",
            "output",
            "continuous",
            name,
            "",
            "",
            unit,
            "",
        ]);
    }
    for (i, state) in (0u32..).zip(&STATES) {
        let unit = unit_of(INPUTS[state.input].name);
        let vr = (STATE0 + i).to_string();
        line([
            &vr,
            "Real",
            "local",
            "continuous",
            state.name,
            "",
            "",
            unit,
            state.description,
        ]);
        let der = format!("der({})", state.name);
        let dvr = (DERIVATIVE0 + i).to_string();
        line([
            &dvr,
            "Real",
            "local",
            "continuous",
            &der,
            "",
            &vr,
            state.derivative_unit,
            "",
        ]);
    }
    for (vr, option) in (INTEGER0..).zip(&INTEGER_OPTIONS) {
        let start = (option.field)(&mut TkOptions::default()).to_string();
        let vr = vr.to_string();
        line([
            &vr,
            "Integer",
            "parameter",
            "fixed",
            option.name,
            &start,
            "",
            "",
            option.description,
        ]);
    }
    for (vr, option) in (BOOLEAN0..).zip(&BOOLEAN_OPTIONS) {
        let start = option.flag.default().to_string();
        let vr = vr.to_string();
        line([
            &vr,
            "Boolean",
            "parameter",
            "fixed",
            option.name,
            &start,
            "",
            "",
            option.description,
        ]);
    }
    for (vr, p) in params() {
        line([
            &vr.to_string(),
            "Real",
            "parameter",
            "fixed",
            p.name,
            p.name,
            "",
            "",
            p.meaning,
        ]);
    }
    lines.join("\n") + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_name_one_variable_each() {
        assert_eq!(real(0), Some(RealVar::Input(0)));
        assert_eq!(real(6), Some(RealVar::Input(6)));
        assert_eq!(real(7), None);
        assert_eq!(real(100), Some(RealVar::Output(0)));
        assert_eq!(real(128), Some(RealVar::Output(28)));
        assert_eq!(real(129), None);
        assert_eq!(real(201), Some(RealVar::State(1)));
        assert_eq!(real(211), Some(RealVar::Derivative(1)));
        assert_eq!(real(212), None);
        let fnomin = params().find(|(_, p)| p.name == "FNOMIN").unwrap().0;
        assert_eq!(real(fnomin), Some(RealVar::Param("FNOMIN")));
        let fittyp = 1000 + PARAMS.iter().position(|p| p.name == "FITTYP").unwrap() as u32;
        assert_eq!(real(fittyp), None, "FITTYP is the formulation parameter");
        assert_eq!(integer(300).map(|o| o.name), Some("variant"));
        assert!(integer(305).is_none() && integer(0).is_none());
        assert_eq!(boolean(402).map(|o| o.flag), Some(Flag::Relaxation));
        assert!(boolean(403).is_none());
    }

    #[test]
    fn the_integer_options_list_the_codes_of_the_cores_choices() {
        use tyrekit_core::mf::{
            CamberInput, Choice, Formulation, PlyConicity, SlipAngleInput, Variant,
        };
        // (field, code of the first choice, names): the codes below the first leave the choice open.
        let cores: [(&str, usize, &[&str]); 5] = [
            (Variant::FIELD, 0, Variant::NAMES),
            (SlipAngleInput::FIELD, 1, SlipAngleInput::NAMES),
            (CamberInput::FIELD, 1, CamberInput::NAMES),
            (Formulation::FIELD, 1, Formulation::NAMES),
            (PlyConicity::FIELD, 0, PlyConicity::NAMES),
        ];
        for (option, (field, first, names)) in INTEGER_OPTIONS.iter().zip(cores) {
            assert_eq!(option.name, field);
            let text = option.description;
            let codes = first + names.len();
            for code in 0..codes {
                let at = if code == 0 {
                    ": 0 "
                } else {
                    &format!(", {code} ")
                };
                assert!(text.contains(at), "{text:?} lists {code}");
            }
            assert!(
                !text.contains(&format!(", {codes} ")),
                "{text:?} ends at {codes}"
            );
        }
        let variant = INTEGER_OPTIONS[0].description;
        for (code, name) in Variant::NAMES.iter().enumerate() {
            assert!(variant.contains(&format!("{code} {name} ")), "{variant:?}");
        }
    }

    #[test]
    fn the_description_has_a_line_per_variable_in_columns() {
        let text = description();
        let lines: Vec<&str> = text.lines().collect();
        let n = INPUTS.len() + OUTPUT_NAMES.len() + 2 * STATES.len() + 5 + 3 + params().count();
        assert_eq!(lines.len(), n + 1);
        assert!(
            lines.iter().all(|l| l.split('\t').count() == 9),
            "9 columns each"
        );
        assert_eq!(
            lines[1],
            "0\tReal\tinput\tcontinuous\tfz_in\tFNOMIN\t\tN\tnormal load F_z"
        );
        assert!(lines.contains(&"211\tReal\tlocal\tcontinuous\tder(alpha_relaxed)\t\t201\trad/s\t"));
        assert!(lines
            .iter()
            .any(|l| l.starts_with("402\tBoolean\tparameter\tfixed\trelaxation\tfalse\t")));
        assert!(lines
            .iter()
            .any(|l| l.starts_with("300\tInteger\tparameter\tfixed\tvariant\t0\t")));
        for key in ["FNOMIN", "LFZO", "LMUX", "LMUY", "LKX", "LKY", "INFLPRES"] {
            assert!(params().any(|(_, p)| p.name == key), "{key} is a parameter");
        }
    }
}
