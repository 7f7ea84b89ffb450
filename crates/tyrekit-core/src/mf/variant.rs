//! Evaluation options, and the one place where the `book` and `mf-tyre` equation variants differ.
//!
//! The `mf-tyre` variant is the equation set TNO's MF-Tyre 6.1.2 solver uses (as reproduced by MFeval 4.0);
//! `book` is the printed set of Pacejka (2012) with the errata of docs/errata.md applied. Every difference
//! between them, listed in docs/mf-tyre-forms.md#differences, is a field of [`Forms`], built in [`Forms::of`]; so
//! are the differences between the Magic Formula versions (MF 6.1, 6.2, 5.2: docs/mf-tyre-forms.md#versions). The
//! equations branch on those fields and nowhere else on the variant or the version.

use super::options::Choice;
use crate::tyre::FileFormat;

/// Which equation set to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Variant {
    /// The forms of TNO's MF-Tyre 6.1.2 solver, which real `.tir` files were fitted with (docs/mf-tyre-forms.md).
    #[default]
    MfTyre,
    /// The printed equations (4.E1)-(4.E78) of Pacejka (2012), errata of docs/errata.md applied.
    Book,
}

/// How the slip-angle input enters the equations as alpha*.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SlipAngleInput {
    /// alpha* = alpha, as TNO's solver does.
    #[default]
    Angle,
    /// alpha* = tan(alpha) sgn(V_x), (4.E3).
    Tangent,
}

/// How the camber input enters the equations as gamma*.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CamberInput {
    /// gamma* = gamma, as TNO's solver does.
    #[default]
    Angle,
    /// gamma* = sin(gamma), (4.E4).
    Sine,
}

/// Which Magic Formula version's equations to evaluate (docs/mf-tyre-forms.md#versions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// MF 6.1 (FITTYP 61).
    #[default]
    Mf61,
    /// MF 6.2 (FITTYP 62): the MF 6.1 forces and moments with the MF 6.2 vertical model.
    Mf62,
    /// MF 5.2 (FITTYP 6) and the older MF-Tyre 5.0 / PAC2002 files: the MF 6.1 chain with the MF 5.2 forms of
    /// S_Hy, M_z, M_y, contact patch and relaxation lengths, and the MF 6.2 vertical model, as MFeval evaluates
    /// FITTYP 6 (docs/outputs.md#mf52).
    Mf52,
}

impl Formulation {
    /// The formulation a property file of `format` was fitted with.
    pub fn of(format: FileFormat) -> Formulation {
        match format {
            FileFormat::Mf61 => Formulation::Mf61,
            FileFormat::Mf62 => Formulation::Mf62,
            FileFormat::Mf52 | FileFormat::Mf50 | FileFormat::Pac2002 => Formulation::Mf52,
        }
    }
}

/// How ply-steer and conicity enter the equations (section 4.3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlyConicity {
    /// The straight-running offsets as fitted (the S_Hy, S_Vy and residual-torque terms of the file).
    #[default]
    AsFitted,
    /// Ply-steer and conicity as the effective slip angle and camber of (4.118)-(4.121), worked out at
    /// nominal conditions, for the tyre on the side it was measured on.
    Effective,
    /// The same for the tyre mounted on the other side of the car than it was measured on: gamma_con changes
    /// sign.
    EffectiveMirrored,
}

/// Named evaluation settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Equation variant.
    pub variant: Variant,
    /// Slip-angle input form.
    pub slip_angle: SlipAngleInput,
    /// Camber input form.
    pub camber: CamberInput,
    /// Clip inputs to the file's ranges and use the low-speed model below VXLOW (docs/inputs-and-limits.md).
    pub limits: bool,
    /// Turn-slip and spin extension of section 4.3.3 (the zeta factors); off means every zeta is 1.
    pub turn_slip: bool,
    /// Magic Formula version (a property file's own: [`Formulation::of`] its format).
    pub formulation: Formulation,
    /// Ply-steer and conicity as fitted or as effective inputs ([`Model::new`](super::Model::new) applies it).
    pub ply_conicity: PlyConicity,
}

impl Default for Options {
    /// MF-Tyre forms, alpha* = alpha, gamma* = gamma, limits on, no turn slip: MFeval's mode 111.
    fn default() -> Self {
        Options {
            variant: Variant::MfTyre,
            slip_angle: SlipAngleInput::Angle,
            camber: CamberInput::Angle,
            limits: true,
            turn_slip: false,
            formulation: Formulation::Mf61,
            ply_conicity: PlyConicity::AsFitted,
        }
    }
}

impl Options {
    /// Every combination of the options: variant, input forms, limits, turn slip, formulation, ply-steer and
    /// conicity, the last varying fastest.
    pub fn every_combination() -> Vec<Options> {
        let mut all = Vec::new();
        for &variant in Variant::ALL {
            for &slip_angle in SlipAngleInput::ALL {
                for &camber in CamberInput::ALL {
                    for limits in [true, false] {
                        for turn_slip in [true, false] {
                            for &formulation in Formulation::ALL {
                                for &ply_conicity in PlyConicity::ALL {
                                    all.push(Options {
                                        variant,
                                        slip_angle,
                                        camber,
                                        limits,
                                        turn_slip,
                                        formulation,
                                        ply_conicity,
                                    });
                                }
                            }
                        }
                    }
                }
            }
        }
        all
    }

    /// Pacejka (2012) as printed: book forms with alpha* = tan(alpha) sgn(V_x) (4.E3) and gamma* = sin(gamma) (4.E4),
    /// no limit checks.
    pub fn book() -> Self {
        Options {
            variant: Variant::Book,
            slip_angle: SlipAngleInput::Tangent,
            camber: CamberInput::Sine,
            limits: false,
            turn_slip: false,
            formulation: Formulation::Mf61,
            ply_conicity: PlyConicity::AsFitted,
        }
    }
}

/// The equation forms of one variant: every book / mf-tyre difference the engine implements, each an item of
/// docs/mf-tyre-forms.md#differences, and the Magic Formula version's forms (docs/mf-tyre-forms.md#versions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Forms {
    /// A_mu of (4.E8): 10 (book suggestion) or 1 (MF-Tyre, so lambda' = lambda*); docs/mf-tyre-forms.md#a-mu.
    pub a_mu: f64,
    /// lambda_muV of (4.E7) is read (book) or taken as 0 (MF-Tyre ignores LMUV); docs/mf-tyre-forms.md#lambda-muv.
    pub use_lmuv: bool,
    /// epsilon_V of (4.E6a): 0.1 (book) or 1e-6 (MF-Tyre); docs/mf-tyre-forms.md#epsilon.
    pub eps_v: f64,
    /// Backward running: the book puts sgn V_cx into alpha* (4.E3), D_t0 (4.E42) and D_r (4.E47); MF-Tyre
    /// instead negates F_x0 (and F_y0 when alpha* = tan alpha sgn V_x) and drops sgn V_x from D_t;
    /// docs/mf-tyre-forms.md#reverse.
    pub book_reverse: bool,
    /// B_t camber factor: (1 + q_Bz5|g*| + q_Bz6 g*^2)/lambda'_muy (book 4.E40) or (1 + q_Bz4 g + q_Bz5|g|)/lambda*_muy
    /// with the camber gamma (MF-Tyre, Besselink et al. 2010 A58); docs/mf-tyre-forms.md#bt-camber.
    pub book_bt: bool,
    /// D_t camber factor: (1 + q_Dz3|g*| + q_Dz4 g*^2) (book 4.E43) or (1 + q_Dz3 g + q_Dz4 g^2) (MF-Tyre);
    /// docs/mf-tyre-forms.md#dt-camber.
    pub book_dt: bool,
    /// Trail t times LFZO (MF-Tyre) or not (book 4.E73); docs/mf-tyre-forms.md#trail-lfzo.
    pub trail_lfzo: bool,
    /// D_r with cos'alpha (book 4.E47) or cos(alpha*) (MF-Tyre); docs/mf-tyre-forms.md#dr-cos.
    pub dr_cos_prime: bool,
    /// M_zr of (4.E75) with the factor cos'alpha (book) or without (MF-Tyre); docs/mf-tyre-forms.md#mzr-cos.
    pub mzr_cos_prime: bool,
    /// alpha_eq = sqrt(a^2 + (Kx/Ky)^2 k^2) sgn a (book 4.E77-78) or arctan(sqrt(tan^2 a + (Kx/Ky)^2 k^2)) sgn a
    /// (MF-Tyre, Besselink et al. 2010 A54-55); docs/mf-tyre-forms.md#alpha-eq.
    pub book_alpha_eq: bool,
    /// s of (4.E76): F_y/F'_zo and gamma* (book) or F_y/F_zo and gamma (MF-Tyre); docs/mf-tyre-forms.md#s-arm.
    pub book_s: bool,
    /// F'_y of (4.E74): G_ykappa and F_y0 both at gamma = phi_t = 0, i.e. without spin (book), or G_ykappa at
    /// the actual gamma* and F_y0 at gamma* = 0 with the turn-slip factors kept (MF-Tyre);
    /// docs/mf-tyre-forms.md#fy-prime.
    pub book_fy_prime: bool,
    /// M_x: (4.E69) as printed (book) or with q_sx12..14 and the F_z taper below FZMIN (MF-Tyre);
    /// docs/mf-tyre-forms.md#mx.
    pub book_mx: bool,
    /// M_y: (4.E70) of the force equations' load (book) or of the raw load tapered below FZMIN, with reverse and
    /// low-speed handling (MF-Tyre); docs/mf-tyre-forms.md#my.
    pub book_my: bool,
    /// (4.E68) with the camber term q_Fz3 gamma^2 (book) or without (MF-Tyre 6.1); docs/mf-tyre-forms.md#fz-camber.
    pub fz_camber_term: bool,
    /// V'_c of the spin (4.76): V_c + epsilon_V (book 4.E6a) or V_c above VXLOW and VXLOW sgn+(V_x) below
    /// (MF-Tyre); docs/mf-tyre-forms.md#spin-speed.
    pub book_spin_speed: bool,
    /// Peak spin torque: (4.93) of the spin phi with E_Drphi and mu_y in (4.95) (book), or of the turn slip phi_t
    /// without E and with |mu_y| (MF-Tyre); docs/mf-tyre-forms.md#spin-moment.
    pub book_spin_moment: bool,
    /// MF 6.2 vertical model: R_l the root of F_z(R_l) with camber deflection (docs/outputs.md#vertical-62); MF 6.1
    /// inverts (4.E68) for the deflection (docs/outputs.md#vertical-61). MF 5.2 files take the MF 6.2 model, as in
    /// MFeval; docs/mf-tyre-forms.md#v-vertical.
    pub vertical_62: bool,
    /// MF 5.2: S_Hy = (p_Hy1 + p_Hy2 df_z) lambda_Hy + p_Hy3 gamma* lambda_Kyg instead of (4.E27), and the
    /// K_yg0 of turn slip from p_Hy3 (docs/outputs.md#mf52); docs/mf-tyre-forms.md#v-shift.
    pub shift_52: bool,
    /// MF 5.2: M_z = -t (F_y - S'_Vykappa) + M_zr + s F_x instead of F'_y of (4.E74); docs/mf-tyre-forms.md#v-mz.
    pub mz_52: bool,
    /// MF 5.2: M_y = -R_o F_z lambda_My (q_sy1 + q_sy2 F_x/F_zo + q_sy3 |V_x/V_o| + q_sy4 (V_x/V_o)^4)
    /// docs/mf-tyre-forms.md#v-my.
    pub my_52: bool,
    /// MF 5.2: contact length from Q_A1, Q_A2 and width WIDTH (docs/outputs.md#contact-patch); relaxation lengths
    /// from PTX1..3, PTY1..2 (docs/outputs.md#relaxation); docs/mf-tyre-forms.md#v-geometry.
    pub geometry_52: bool,
}

impl Forms {
    /// The forms of `variant` for the equations of `formulation`.
    pub fn of(variant: Variant, formulation: Formulation) -> Forms {
        let book = variant == Variant::Book;
        let mf52 = formulation == Formulation::Mf52;
        Forms {
            a_mu: if book { 10.0 } else { 1.0 },
            use_lmuv: book,
            eps_v: if book { 0.1 } else { 1e-6 },
            book_reverse: book,
            book_bt: book,
            book_dt: book,
            trail_lfzo: !book,
            dr_cos_prime: book,
            mzr_cos_prime: book,
            book_alpha_eq: book,
            book_s: book,
            book_fy_prime: book,
            book_mx: book,
            book_my: book,
            fz_camber_term: book,
            book_spin_speed: book,
            book_spin_moment: book,
            vertical_62: formulation != Formulation::Mf61,
            shift_52: mf52,
            mz_52: mf52,
            my_52: mf52,
            geometry_52: mf52,
        }
    }
}
