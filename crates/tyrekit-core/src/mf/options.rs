//! The options' vocabulary: the name and the position of every choice of [`Options`], the parser from a name, and
//! the one rule that turns choices left open into options ([`Options::resolve`]). The bindings only encode: Python
//! passes the names, C and the FMU the positions.

use super::variant::{CamberInput, Formulation, Options, PlyConicity, SlipAngleInput, Variant};

/// A name that is not one of an option's names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OptionError {
    /// The option, as the field of `tyrekit.Options` (`"variant"`, `"slip_angle"`, ...).
    pub field: &'static str,
    /// The name given.
    pub value: String,
    /// The names the option accepts, in order.
    pub valid: &'static [&'static str],
}

impl OptionError {
    /// `value` is not among the names `valid` of the option `field`.
    pub fn new(field: &'static str, value: &str, valid: &'static [&'static str]) -> OptionError {
        OptionError {
            field,
            value: value.to_owned(),
            valid,
        }
    }
}

impl std::fmt::Display for OptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}={:?} is not one of ", self.field, self.value)?;
        for (i, name) in self.valid.iter().enumerate() {
            let separator = if i == 0 { "" } else { ", " };
            write!(f, "{separator}{name:?}")?;
        }
        Ok(())
    }
}

impl std::error::Error for OptionError {}

/// One option of [`Options`] with a fixed set of choices: their names, in the order of their positions.
pub trait Choice: Copy + PartialEq + Sized + 'static {
    /// The option's field of [`Options`] (and of `tyrekit.Options`).
    const FIELD: &'static str;
    /// Every choice, at its position.
    const ALL: &'static [Self];
    /// The name of each choice of [`Choice::ALL`].
    const NAMES: &'static [&'static str];

    /// Its position in [`Choice::ALL`] (the order of the enum's declaration).
    fn position(self) -> usize;

    /// The choice at `position`, if there is one.
    fn at(position: usize) -> Option<Self> {
        Self::ALL.get(position).copied()
    }

    /// Its name.
    fn name(self) -> &'static str {
        Self::NAMES[self.position()]
    }

    /// The choice named `name`; the error names the field, the value and the valid names.
    fn parse(name: &str) -> Result<Self, OptionError> {
        match Self::NAMES.iter().position(|n| *n == name) {
            Some(i) => Ok(Self::ALL[i]),
            None => Err(OptionError::new(Self::FIELD, name, Self::NAMES)),
        }
    }
}

/// [`Choice`] for an enum of variants without fields, each with its name, listed in the order of declaration.
macro_rules! choice {
    ($enum:ident, $field:literal, [$( $choice:ident => $name:literal, )*]) => {
        impl Choice for $enum {
            const FIELD: &'static str = $field;
            const ALL: &'static [Self] = &[$( $enum::$choice, )*];
            const NAMES: &'static [&'static str] = &[$( $name, )*];

            fn position(self) -> usize {
                self as usize
            }
        }
    };
}

choice!(Variant, "variant", [
    MfTyre => "mf-tyre",
    Book => "book",
]);
choice!(SlipAngleInput, "slip_angle", [
    Angle => "angle",
    Tangent => "tangent", // (4.E3)
]);
choice!(CamberInput, "camber", [
    Angle => "angle",
    Sine => "sine", // (4.E4)
]);
choice!(Formulation, "formulation", [
    Mf61 => "mf61",
    Mf62 => "mf62",
    Mf52 => "mf52",
]);
choice!(PlyConicity, "ply_conicity", [
    AsFitted => "as-fitted",
    Effective => "effective", // (4.118)-(4.121)
    EffectiveMirrored => "effective-mirrored",
]);

/// The options as a caller chooses them: a choice left `None` is resolved by [`Options::resolve`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Choices {
    /// Equation variant.
    pub variant: Variant,
    /// Slip-angle input form; `None`: the variant's own.
    pub slip_angle: Option<SlipAngleInput>,
    /// Camber input form; `None`: the variant's own.
    pub camber: Option<CamberInput>,
    /// Clip inputs to the file's ranges and use the low-speed model below VXLOW.
    pub limits: bool,
    /// Turn-slip and spin extension of section 4.3.3.
    pub turn_slip: bool,
    /// Magic Formula version; `None`: the property file's own.
    pub formulation: Option<Formulation>,
    /// Ply-steer and conicity; `None`: as fitted.
    pub ply_conicity: Option<PlyConicity>,
}

impl Default for Choices {
    /// The choices of `tyrekit.Options()` and `tk_options_default()`: mf-tyre, limits on, no turn slip, every other
    /// choice left open.
    fn default() -> Self {
        Choices {
            variant: Variant::MfTyre,
            slip_angle: None,
            camber: None,
            limits: true,
            turn_slip: false,
            formulation: None,
            ply_conicity: None,
        }
    }
}

impl Options {
    /// The options of `choices` for a property file fitted with `file_formulation`: a slip-angle or camber form
    /// left open is the variant's own (alpha* = alpha, gamma* = gamma for mf-tyre as [`Options::default`];
    /// alpha* = tan(alpha) sgn(V_x) (4.E3), gamma* = sin(gamma) (4.E4) for book as [`Options::book`]), a
    /// formulation left open the file's own, ply-steer and conicity left open as fitted.
    pub fn resolve(choices: &Choices, file_formulation: Formulation) -> Options {
        let own = match choices.variant {
            Variant::MfTyre => Options::default(),
            Variant::Book => Options::book(),
        };
        Options {
            variant: choices.variant,
            slip_angle: choices.slip_angle.unwrap_or(own.slip_angle),
            camber: choices.camber.unwrap_or(own.camber),
            limits: choices.limits,
            turn_slip: choices.turn_slip,
            formulation: choices.formulation.unwrap_or(file_formulation),
            ply_conicity: choices.ply_conicity.unwrap_or(PlyConicity::AsFitted),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every choice of `C` has its position and its name, and is parsed back from it.
    fn round_trip<C: Choice + std::fmt::Debug>() {
        assert_eq!(C::ALL.len(), C::NAMES.len(), "{}", C::FIELD);
        for (i, &choice) in C::ALL.iter().enumerate() {
            assert_eq!(choice.position(), i, "{choice:?}");
            assert_eq!(C::at(i), Some(choice));
            assert_eq!(choice.name(), C::NAMES[i]);
            assert_eq!(C::parse(choice.name()), Ok(choice));
        }
        assert_eq!(C::at(C::ALL.len()), None);
    }

    #[test]
    fn every_choice_round_trips_through_its_name_and_position() {
        round_trip::<Variant>();
        round_trip::<SlipAngleInput>();
        round_trip::<CamberInput>();
        round_trip::<Formulation>();
        round_trip::<PlyConicity>();
        assert_eq!(Variant::default().name(), "mf-tyre");
        assert_eq!(SlipAngleInput::Tangent.name(), "tangent");
        assert_eq!(CamberInput::Sine.name(), "sine");
        assert_eq!(Formulation::Mf52.name(), "mf52");
        assert_eq!(PlyConicity::EffectiveMirrored.name(), "effective-mirrored");
    }

    #[test]
    fn an_unknown_name_is_refused_naming_the_field_and_the_valid_names() {
        let e = Formulation::parse("mf6").unwrap_err();
        assert_eq!(
            e,
            OptionError::new("formulation", "mf6", Formulation::NAMES)
        );
        assert_eq!(
            e.to_string(),
            r#"formulation="mf6" is not one of "mf61", "mf62", "mf52""#
        );
        assert_eq!(
            Variant::parse("Book").unwrap_err().to_string(),
            r#"variant="Book" is not one of "mf-tyre", "book""#
        );
        assert!(SlipAngleInput::parse("tan").is_err());
        assert!(CamberInput::parse("sin").is_err());
        assert!(PlyConicity::parse("mirrored").is_err());
    }

    #[test]
    fn choices_left_open_are_the_variants_the_files_and_as_fitted() {
        assert_eq!(
            Options::resolve(&Choices::default(), Formulation::Mf61),
            Options::default()
        );
        let book = Choices {
            variant: Variant::Book,
            limits: false,
            ..Choices::default()
        };
        assert_eq!(Options::resolve(&book, Formulation::Mf61), Options::book());
        let file = Options::resolve(&Choices::default(), Formulation::Mf52);
        assert_eq!(
            (file.formulation, file.ply_conicity),
            (Formulation::Mf52, PlyConicity::AsFitted)
        );
        let chosen = Choices {
            variant: Variant::Book,
            slip_angle: Some(SlipAngleInput::Angle),
            camber: Some(CamberInput::Angle),
            turn_slip: true,
            formulation: Some(Formulation::Mf62),
            ply_conicity: Some(PlyConicity::Effective),
            ..Choices::default()
        };
        assert_eq!(
            Options::resolve(&chosen, Formulation::Mf52),
            Options {
                variant: Variant::Book,
                slip_angle: SlipAngleInput::Angle,
                camber: CamberInput::Angle,
                limits: true,
                turn_slip: true,
                formulation: Formulation::Mf62,
                ply_conicity: PlyConicity::Effective,
            }
        );
    }
}
