//! Physical kinds of `.tir` values and the `[UNITS]` conversion to SI (docs/tir-format.md#units).

/// What a parameter measures; decides how a `[UNITS]` section converts it to SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitKind {
    /// Dimensionless (every Magic Formula coefficient).
    None,
    /// Length [m].
    Length,
    /// Force `[N]`.
    Force,
    /// Force per length [N/m].
    Stiffness,
    /// Force time per length [N s/m].
    Damping,
    /// Moment per angle [N m/rad].
    TorsionalStiffness,
    /// Pressure [Pa].
    Pressure,
    /// Speed [m/s].
    Speed,
    /// Angle [rad].
    Angle,
    /// Mass [kg].
    Mass,
    /// Moment of inertia [kg m^2].
    Inertia,
    /// Acceleration [m/s^2].
    Acceleration,
    /// Time [s].
    Time,
    /// Frequency [Hz].
    Frequency,
    /// Inverse length [1/m].
    InvLength,
    /// Inverse length squared [1/m^2].
    InvLength2,
}

/// The units a property file's `[UNITS]` section declares, as factors to SI (value in SI = value in file x factor).
///
/// Only the base quantities are declared in a file; every other [`UnitKind`] is composed from them. A file
/// without a `PRESSURE` key measures pressure in force/length^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitSystem {
    /// Metres per file length unit.
    pub length: f64,
    /// Newtons per file force unit.
    pub force: f64,
    /// Radians per file angle unit.
    pub angle: f64,
    /// Kilograms per file mass unit.
    pub mass: f64,
    /// Seconds per file time unit.
    pub time: f64,
    /// Pascals per file pressure unit; `None` means force/length^2.
    pub pressure: Option<f64>,
}

/// An unknown unit spelling, or a unit key that needs one of `expected`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownUnit {
    /// The spelling found.
    pub unit: String,
    /// The spellings accepted for this key.
    pub expected: &'static str,
}

impl std::fmt::Display for UnknownUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown unit '{}' (expected one of {})",
            crate::text::excerpt(&self.unit),
            self.expected
        )
    }
}

#[rustfmt::skip]
const LENGTH_UNITS: &[(&str, f64)] = &[
    ("meter", 1.0), ("meters", 1.0), ("metre", 1.0), ("metres", 1.0), ("m", 1.0),
    ("millimeter", 1e-3), ("millimeters", 1e-3), ("millimetre", 1e-3), ("mm", 1e-3),
    ("centimeter", 1e-2), ("centimeters", 1e-2), ("centimetre", 1e-2), ("cm", 1e-2),
    ("inch", 0.0254), ("inches", 0.0254), ("in", 0.0254),
    ("foot", 0.3048), ("feet", 0.3048), ("ft", 0.3048),
];
#[rustfmt::skip]
const FORCE_UNITS: &[(&str, f64)] = &[
    ("newton", 1.0), ("newtons", 1.0), ("n", 1.0),
    ("kilonewton", 1e3), ("kilonewtons", 1e3), ("kn", 1e3),
    ("lbf", 4.448_221_615_260_5), ("pound_force", 4.448_221_615_260_5),
    ("kgf", 9.806_65), ("kilogram_force", 9.806_65),
];
#[rustfmt::skip]
const ANGLE_UNITS: &[(&str, f64)] = &[
    ("radian", 1.0), ("radians", 1.0), ("rad", 1.0),
    ("degree", std::f64::consts::PI / 180.0), ("degrees", std::f64::consts::PI / 180.0),
    ("deg", std::f64::consts::PI / 180.0),
];
#[rustfmt::skip]
const MASS_UNITS: &[(&str, f64)] = &[
    ("kg", 1.0), ("kilogram", 1.0), ("kilograms", 1.0),
    ("gram", 1e-3), ("grams", 1e-3), ("g", 1e-3),
    ("tonne", 1e3), ("tonnes", 1e3), ("t", 1e3),
    ("lbm", 0.453_592_37), ("pound_mass", 0.453_592_37),
];
#[rustfmt::skip]
const TIME_UNITS: &[(&str, f64)] = &[
    ("second", 1.0), ("seconds", 1.0), ("sec", 1.0), ("s", 1.0),
    ("millisecond", 1e-3), ("milliseconds", 1e-3), ("ms", 1e-3),
];
#[rustfmt::skip]
const PRESSURE_UNITS: &[(&str, f64)] = &[
    ("pascal", 1.0), ("pascals", 1.0), ("pa", 1.0),
    ("kilopascal", 1e3), ("kpa", 1e3),
    ("megapascal", 1e6), ("mpa", 1e6),
    ("bar", 1e5),
    ("psi", 6_894.757_293_168_361),
];

/// Unit spellings (lower case) and their factors to SI.
type Spellings = &'static [(&'static str, f64)];

/// The spellings accepted for each `[UNITS]` key, case-insensitive.
const UNIT_KEYS: &[(&str, Spellings, &str)] = &[
    ("LENGTH", LENGTH_UNITS, "meter, mm, cm, inch, ft"),
    ("FORCE", FORCE_UNITS, "newton, kN, lbf, kgf"),
    ("ANGLE", ANGLE_UNITS, "radian(s), deg(rees)"),
    ("MASS", MASS_UNITS, "kg, gram, tonne, lbm"),
    ("TIME", TIME_UNITS, "second, millisecond"),
    ("PRESSURE", PRESSURE_UNITS, "pascal, kpa, bar, psi"),
];

impl UnitSystem {
    /// SI throughout: every factor 1.
    pub const SI: UnitSystem = UnitSystem {
        length: 1.0,
        force: 1.0,
        angle: 1.0,
        mass: 1.0,
        time: 1.0,
        pressure: None,
    };

    /// Whether `key` is one of the `[UNITS]` keys LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE (case-insensitive).
    pub fn is_unit_key(key: &str) -> bool {
        UNIT_KEYS
            .iter()
            .any(|(k, _, _)| k.eq_ignore_ascii_case(key))
    }

    /// Declare the unit of `[UNITS]` key `key` (e.g. LENGTH = 'mm'). Keys other than the base keys are
    /// ignored; an unknown spelling is an error.
    pub fn declare(&mut self, key: &str, unit: &str) -> Result<(), UnknownUnit> {
        let Some((name, units, expected)) = UNIT_KEYS
            .iter()
            .find(|(k, _, _)| k.eq_ignore_ascii_case(key))
        else {
            return Ok(());
        };
        let spelling = unit.trim();
        let factor = units
            .iter()
            .find(|(s, _)| s.eq_ignore_ascii_case(spelling))
            .map(|&(_, f)| f)
            .ok_or_else(|| UnknownUnit {
                unit: spelling.to_string(),
                expected,
            })?;
        match *name {
            "LENGTH" => self.length = factor,
            "FORCE" => self.force = factor,
            "ANGLE" => self.angle = factor,
            "MASS" => self.mass = factor,
            "TIME" => self.time = factor,
            _ => self.pressure = Some(factor),
        }
        Ok(())
    }

    /// The factor that takes a value of kind `kind` from these units to SI.
    pub fn factor(&self, kind: UnitKind) -> f64 {
        let (l, f, a, m, t) = (self.length, self.force, self.angle, self.mass, self.time);
        match kind {
            UnitKind::None => 1.0,
            UnitKind::Length => l,
            UnitKind::Force => f,
            UnitKind::Stiffness => f / l,
            UnitKind::Damping => f * t / l,
            UnitKind::TorsionalStiffness => f * l / a,
            UnitKind::Pressure => self.pressure.unwrap_or(f / (l * l)),
            UnitKind::Speed => l / t,
            UnitKind::Angle => a,
            UnitKind::Mass => m,
            UnitKind::Inertia => m * l * l,
            UnitKind::Acceleration => l / (t * t),
            UnitKind::Time => t,
            UnitKind::Frequency => 1.0 / t,
            UnitKind::InvLength => 1.0 / l,
            UnitKind::InvLength2 => 1.0 / (l * l),
        }
    }
}

impl Default for UnitSystem {
    fn default() -> Self {
        UnitSystem::SI
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_kinds_compose_from_the_base_factors() {
        let mut u = UnitSystem::SI;
        for (key, unit) in [
            ("LENGTH", "mm"),
            ("FORCE", "kN"),
            ("ANGLE", "deg"),
            ("TIME", "ms"),
        ] {
            u.declare(key, unit).unwrap();
        }
        assert_eq!(u.factor(UnitKind::Stiffness), 1e3 / 1e-3);
        assert_eq!(u.factor(UnitKind::Pressure), 1e3 / (1e-3 * 1e-3));
        assert_eq!(u.factor(UnitKind::Speed), 1e-3 / 1e-3);
        assert_eq!(u.factor(UnitKind::Angle), std::f64::consts::PI / 180.0);
        u.declare("pressure", "BAR").unwrap();
        assert_eq!(u.factor(UnitKind::Pressure), 1e5);
    }

    #[test]
    fn unknown_spelling_is_an_error_and_other_keys_are_ignored() {
        let mut u = UnitSystem::SI;
        assert_eq!(
            u.declare("LENGTH", "furlong").map_err(|e| e.unit),
            Err("furlong".to_string())
        );
        assert_eq!(u.declare("TEMPERATURE", "kelvin"), Ok(()));
        assert!(UnitSystem::is_unit_key("mass") && !UnitSystem::is_unit_key("TEMPERATURE"));
    }
}
