//! Physical kinds of `.tir` values and the `[UNITS]` conversion to SI (NOTES.md section 6.3).

/// What a parameter measures; decides how a `[UNITS]` section converts it to SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitKind {
    /// Dimensionless (every Magic Formula coefficient).
    None,
    /// Length [m].
    Length,
    /// Force [N].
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
