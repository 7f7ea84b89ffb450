//! The one table of every numeric `.tir` parameter tyrekit knows: MF 6.1.2 (Pacejka 2012, section 4.3.2;
//! TNO MF-Tyre/MF-Swift 6.1.2), the MF 6.2 additions, and the MF 5.2 / PAC2002 names (docs/parameters.md).
//!
//! Each row gives the `.tir` key, its section, the value taken when a file lacks it (docs/parameters.md#defaults:
//! the defaults MFeval uses, so that its reference outputs can be reproduced), its unit kind (for `[UNITS]`
//! conversion), whether the steady-state equations use it, and its meaning with the equation number of Pacejka (2012).
//! Reading, writing, defaults and documentation all come from this table.

use crate::units::UnitKind;
use std::collections::HashMap;
use std::sync::OnceLock;

/// One row of the parameter table.
#[derive(Debug, Clone, Copy)]
pub struct ParamInfo {
    /// `.tir` key, upper case.
    pub name: &'static str,
    /// `.tir` section the key is written to, without brackets.
    pub section: &'static str,
    /// Value used when a file lacks the key (reported in `defaulted`).
    pub default: f64,
    /// Physical kind of the value, for unit conversion.
    pub unit: UnitKind,
    /// Whether the steady-state equations read this parameter.
    pub used: bool,
    /// What the parameter means, with the equation of Pacejka (2012) it enters.
    pub meaning: &'static str,
}

macro_rules! param_table {
    ($( $section:literal { $( $name:ident = $default:expr, $unit:ident, $used:literal, $meaning:literal; )* } )*) => {
        /// Every numeric parameter of a tyre property file, one field per `.tir` key, in SI units.
        #[allow(non_snake_case, reason = "one field per .tir key, spelled as the key")]
        #[derive(Debug, Clone, PartialEq)]
        pub struct Params {
            $( $( #[doc = $meaning] pub $name: f64, )* )*
        }

        /// The parameter table, in `.tir` section order.
        pub static PARAMS: &[ParamInfo] = &[
            $( $( ParamInfo {
                name: stringify!($name),
                section: $section,
                default: $default,
                unit: UnitKind::$unit,
                used: $used,
                meaning: $meaning,
            }, )* )*
        ];

        impl Default for Params {
            /// Every parameter at its table default.
            fn default() -> Self {
                Params { $( $( $name: $default, )* )* }
            }
        }

        impl Params {
            /// Every value, in [`PARAMS`] order.
            pub fn values(&self) -> impl Iterator<Item = f64> {
                [$( $( self.$name, )* )*].into_iter()
            }

            /// Mutable access to every value, in [`PARAMS`] order.
            pub fn values_mut(&mut self) -> impl Iterator<Item = &mut f64> {
                [$( $( &mut self.$name, )* )*].into_iter()
            }
        }
    };
}

param_table! {
    "MDI_HEADER" {
        FILE_VERSION = 3.0, None, false, "version of the .tir file layout";
    }
    "MODEL" {
        FITTYP            = 61.0, None, true, "Magic Formula version of the fit: 61 = MF 6.1, 62 = MF 6.2, 6 = MF 5.2, 5 = MF-Tyre 5.0";
        LONGVL            = 16.7, Speed, true, "reference speed V_o of the fit (4.E7, 4.E68, 4.E70) and default forward speed";
        VXLOW             = 1.0, Speed, true, "speed below which the low-speed model acts (limit checks on)";
        ROAD_INCREMENT    = 0.01, Length, false, "road sampling increment (dynamic solvers)";
        ROAD_DIRECTION    = 1.0, None, false, "direction of travelled distance (dynamic solvers)";
        USER_SUB_ID       = 815.0, None, false, "Adams user subroutine id";
        N_TIRE_STATES     = 4.0, None, false, "number of tyre states (dynamic solvers)";
        USE_MODE          = 124.0, None, false, "Adams/TNO run-mode switch (not MFeval's useMode)";
        HMAX_LOCAL        = 0.00025, Time, false, "local integration time step (Adams)";
        TIME_SWITCH_INTEG = 0.1, Time, false, "time at which the local integrator starts (Adams)";
        SWITCH_INTEG      = 0.0, None, false, "integration switch (MF 6.2)";
        MFSAFE1           = 0.0, None, false, "MF-Tyre internal check value";
        MFSAFE2           = 0.0, None, false, "MF-Tyre internal check value";
        MFSAFE3           = 0.0, None, false, "MF-Tyre internal check value";
    }
    "DIMENSION" {
        UNLOADED_RADIUS  = 0.3135, Length, true, "free tyre radius R_o";
        WIDTH            = 0.205, Length, true, "nominal section width w (contact width, MF 6.2 camber deflection)";
        ASPECT_RATIO     = 0.6, None, true, "nominal aspect ratio (MF 6.2 camber deflection)";
        RIM_RADIUS       = 0.1905, Length, true, "nominal rim radius (bottoming guard of the contact patch)";
        RIM_WIDTH        = 0.0, Length, false, "rim width";
        BOTTOMING_RADIUS = 0.0, Length, false, "radius at which the rim hits the road";
    }
    "OPERATING_CONDITIONS" {
        INFLPRES = 220000.0, Pressure, true, "inflation pressure p_i used when no pressure input is given";
        NOMPRES  = 220000.0, Pressure, true, "nominal inflation pressure p_io of the fit (4.E2b)";
    }
    "INERTIA" {
        MASS      = 9.3, Mass, false, "tyre mass";
        IXX       = 0.0, Inertia, false, "tyre diametral moment of inertia";
        IYY       = 0.0, Inertia, false, "tyre polar moment of inertia";
        BELT_MASS = 0.0, Mass, false, "belt mass";
        BELT_IXX  = 0.0, Inertia, false, "belt diametral moment of inertia";
        BELT_IYY  = 0.0, Inertia, false, "belt polar moment of inertia";
        GRAVITY   = -9.81, Acceleration, false, "gravity acting on the belt, z direction";
    }
    "VERTICAL" {
        FNOMIN             = 4000.0, Force, true, "nominal (rated) load F_zo (4.E1)";
        VERTICAL_STIFFNESS = 200000.0, Stiffness, true, "vertical stiffness C_z0 at nominal load; sets q_Fz1 of (4.E68)";
        VERTICAL_DAMPING   = 0.0, Damping, false, "vertical damping";
        MC_CONTOUR_A       = 0.0, None, false, "motorcycle contour ellipse A";
        MC_CONTOUR_B       = 0.0, None, false, "motorcycle contour ellipse B";
        BREFF              = 8.4, None, true, "low-load stiffness term of the effective rolling radius";
        DREFF              = 0.27, None, true, "peak value term of the effective rolling radius";
        FREFF              = 0.07, None, true, "high-load stiffness term of the effective rolling radius";
        Q_RE0              = 1.0, None, true, "ratio of free-spinning radius to R_o";
        Q_V1               = 0.0, None, true, "radius growth with speed";
        Q_V2               = 0.0, None, true, "q_V2 of (4.E68): vertical stiffness increase with wheel speed";
        Q_FZ1              = 0.0, None, false, "q_Fz1 of (4.E68); derived from VERTICAL_STIFFNESS, a file value is not used";
        Q_FZ2              = 0.0001, None, true, "q_Fz2 of (4.E68): quadratic term of load against deflection";
        Q_FZ3              = 0.0, None, true, "q_Fz3 of (4.E68): stiffness change with camber squared (book variant)";
        Q_FCX              = 0.0, None, true, "q_Fcx of (4.E68): longitudinal force influence on vertical stiffness";
        Q_FCY              = 0.0, None, true, "q_Fcy of (4.E68): lateral force influence on vertical stiffness";
        Q_FCY2             = 0.0, None, true, "MF 6.2: deflection exponent of the lateral force influence on vertical stiffness";
        Q_CAM              = 0.0, None, false, "stiffness reduction due to camber (MF 6.1 files; not used by MF-Tyre 6.1)";
        Q_CAM1             = 0.0, InvLength, true, "MF 6.2: linear load change with deflection and camber";
        Q_CAM2             = 0.0, InvLength2, true, "MF 6.2: quadratic load change with deflection and camber";
        Q_CAM3             = 0.0, None, true, "MF 6.2: load change with deflection and camber";
        Q_FYS1             = 0.0, Force, true, "MF 6.2: camber-induced lateral force influence on vertical stiffness";
        Q_FYS2             = 0.0, Force, true, "MF 6.2: idem, with loaded radius";
        Q_FYS3             = 0.0, Force, true, "MF 6.2: idem, with loaded radius squared";
        PFZ1               = 0.0, None, true, "p_pFz1 of (4.E68): pressure effect on vertical stiffness";
        BOTTOM_OFFST       = 0.01, Length, true, "distance to the rim at which bottoming starts";
        BOTTOM_STIFF       = 0.0, Stiffness, false, "vertical stiffness of the bottomed tyre";
        DYNAMIC_STIFFNESS  = 0.0, Stiffness, false, "dynamic stiffness rate";
        DYNAMIC_DAMPING    = 0.0, Damping, false, "dynamic damping";
        Q_A1               = 0.0, None, true, "MF 5.2: square-root term of the contact length";
        Q_A2               = 0.0, None, true, "MF 5.2: linear term of the contact length";
    }
    "STRUCTURAL" {
        LONGITUDINAL_STIFFNESS = 300000.0, Stiffness, true, "overall longitudinal carcass stiffness c_x0";
        LATERAL_STIFFNESS      = 100000.0, Stiffness, true, "overall lateral carcass stiffness c_y0";
        YAW_STIFFNESS          = 0.0, TorsionalStiffness, false, "overall yaw stiffness";
        FREQ_LONG              = 0.0, Frequency, false, "undamped frequency, fore-aft and vertical mode";
        FREQ_LAT               = 0.0, Frequency, false, "undamped frequency, lateral mode";
        FREQ_YAW               = 0.0, Frequency, false, "undamped frequency, yaw and camber mode";
        FREQ_WINDUP            = 0.0, Frequency, false, "undamped frequency, wind-up mode";
        DAMP_LONG              = 0.0, None, false, "dimensionless damping, fore-aft and vertical mode";
        DAMP_LAT               = 0.0, None, false, "dimensionless damping, lateral mode";
        DAMP_YAW               = 0.0, None, false, "dimensionless damping, yaw and camber mode";
        DAMP_WINDUP            = 0.0, None, false, "dimensionless damping, wind-up mode";
        DAMP_RESIDUAL          = 0.0, None, false, "residual damping, proportional to stiffness";
        DAMP_VLOW              = 0.0, None, false, "additional low-speed damping, proportional to stiffness";
        Q_BVX                  = 0.0, None, false, "load and speed influence on in-plane translation stiffness";
        Q_BVT                  = 0.0, None, false, "load and speed influence on in-plane rotation stiffness";
        PCFX1                  = 0.0, None, true, "longitudinal carcass stiffness: linear load dependency";
        PCFX2                  = 0.0, None, true, "longitudinal carcass stiffness: quadratic load dependency";
        PCFX3                  = 0.0, None, true, "longitudinal carcass stiffness: pressure dependency";
        PCFY1                  = 0.0, None, true, "lateral carcass stiffness: linear load dependency";
        PCFY2                  = 0.0, None, true, "lateral carcass stiffness: quadratic load dependency";
        PCFY3                  = 0.0, None, true, "lateral carcass stiffness: pressure dependency";
        PCMZ1                  = 0.0, None, false, "yaw stiffness: pressure dependency";
    }
    "CONTACT_PATCH" {
        Q_RA1           = 0.5, None, true, "square-root term of the contact length";
        Q_RA2           = 1.0, None, true, "linear term of the contact length";
        Q_RB1           = 1.0, None, true, "root term of the contact width";
        Q_RB2           = -1.0, None, true, "linear term of the contact width";
        ELLIPS_SHIFT    = 0.0, None, false, "enveloping: distance between front and rear ellipsoid";
        ELLIPS_LENGTH   = 0.0, None, false, "enveloping: semi-major axis of the ellipsoid";
        ELLIPS_HEIGHT   = 0.0, None, false, "enveloping: semi-minor axis of the ellipsoid";
        ELLIPS_ORDER    = 0.0, None, false, "enveloping: order of the ellipsoid";
        ELLIPS_MAX_STEP = 0.0, Length, false, "enveloping: largest road step";
        ELLIPS_NWIDTH   = 0.0, None, false, "enveloping: number of parallel ellipsoids";
        ELLIPS_NLENGTH  = 0.0, None, false, "enveloping: number of ellipsoids at the sides of the patch";
        ENV_C1          = 0.0, None, false, "enveloping: effective height attenuation (MF 6.2)";
        ENV_C2          = 0.0, None, false, "enveloping: effective plane angle attenuation (MF 6.2)";
    }
    "INFLATION_PRESSURE_RANGE" {
        PRESMIN = 10000.0, Pressure, true, "lowest valid inflation pressure";
        PRESMAX = 1000000.0, Pressure, true, "highest valid inflation pressure";
    }
    "VERTICAL_FORCE_RANGE" {
        FZMIN = 100.0, Force, true, "lowest valid load";
        FZMAX = 10000.0, Force, true, "highest valid load";
    }
    "LONG_SLIP_RANGE" {
        KPUMIN = -1.5, None, true, "lowest valid longitudinal slip";
        KPUMAX = 1.5, None, true, "highest valid longitudinal slip";
    }
    "SLIP_ANGLE_RANGE" {
        ALPMIN = -1.5, Angle, true, "lowest valid slip angle";
        ALPMAX = 1.5, Angle, true, "highest valid slip angle";
    }
    "INCLINATION_ANGLE_RANGE" {
        CAMMIN = -0.175, Angle, true, "lowest valid inclination angle";
        CAMMAX = 0.175, Angle, true, "highest valid inclination angle";
    }
    "SCALING_COEFFICIENTS" {
        LFZO  = 1.0, None, true, "lambda_Fzo: nominal load (4.E1)";
        LCX   = 1.0, None, true, "lambda_Cx: Fx shape factor (4.E11)";
        LMUX  = 1.0, None, true, "lambda_mux: Fx peak friction (4.E7, 4.E13)";
        LEX   = 1.0, None, true, "lambda_Ex: Fx curvature (4.E14)";
        LKX   = 1.0, None, true, "lambda_Kxkappa: longitudinal slip stiffness (4.E15)";
        LHX   = 1.0, None, true, "lambda_Hx: Fx horizontal shift (4.E17)";
        LVX   = 1.0, None, true, "lambda_Vx: Fx vertical shift (4.E18)";
        LCY   = 1.0, None, true, "lambda_Cy: Fy shape factor (4.E21)";
        LMUY  = 1.0, None, true, "lambda_muy: Fy peak friction (4.E7, 4.E23)";
        LEY   = 1.0, None, true, "lambda_Ey: Fy curvature (4.E24)";
        LKY   = 1.0, None, true, "lambda_Kyalpha: cornering stiffness (4.E25)";
        LKYC  = 1.0, None, true, "lambda_Kygamma: camber force stiffness (4.E28, 4.E30)";
        LKZC  = 1.0, None, true, "lambda_Kzgamma: camber torque stiffness (4.E47)";
        LHY   = 1.0, None, true, "lambda_Hy: Fy horizontal shift (4.E27)";
        LVY   = 1.0, None, true, "lambda_Vy: Fy vertical shift (4.E29)";
        LTR   = 1.0, None, true, "lambda_t: pneumatic trail (4.E42)";
        LRES  = 1.0, None, true, "lambda_Mr: residual torque (4.E47)";
        LXAL  = 1.0, None, true, "lambda_xalpha: alpha influence on Fx (4.E54)";
        LYKA  = 1.0, None, true, "lambda_ykappa: kappa influence on Fy (4.E62)";
        LVYKA = 1.0, None, true, "lambda_Vykappa: kappa-induced side force (4.E66)";
        LS    = 1.0, None, true, "lambda_s: moment arm of Fx (4.E76)";
        LMX   = 1.0, None, true, "lambda_Mx: overturning couple stiffness (4.E69)";
        LVMX  = 1.0, None, true, "lambda_VMx: overturning couple vertical shift (4.E69)";
        LMY   = 1.0, None, true, "lambda_My: rolling resistance moment (4.E70)";
        LMP   = 1.0, None, true, "lambda_Mphi: parking (spin) moment (4.95)";
        LMUV  = 0.0, None, true, "lambda_muV: friction decay with slip speed (4.E7; book variant only, MF-Tyre ignores it)";
        LCZ   = 1.0, None, false, "lambda_Cz: radial stiffness";
        LGAX  = 1.0, None, false, "MF 5.2 / PAC2002: camber scaling of Fx (not applied: MFeval ignores it too)";
        LGAY  = 1.0, None, false, "MF 5.2 / PAC2002: camber scaling of Fy (not applied: MFeval ignores it too)";
        LGAZ  = 1.0, None, false, "MF 5.2 / PAC2002: camber scaling of Mz (not applied: MFeval ignores it too)";
        LGYR  = 1.0, None, false, "MF 5.2 / PAC2002: gyroscopic torque scaling";
        LSGKP = 1.0, None, true, "MF 5.2: longitudinal relaxation length scaling";
        LSGAL = 1.0, None, true, "MF 5.2: lateral relaxation length scaling";
    }
    "LONGITUDINAL_COEFFICIENTS" {
        PCX1 = 1.65, None, true, "C_x shape factor (4.E11)";
        PDX1 = 1.3, None, true, "mu_x at nominal load (4.E13)";
        PDX2 = -0.15, None, true, "variation of mu_x with load (4.E13)";
        PDX3 = 0.0, None, true, "variation of mu_x with camber squared (4.E13)";
        PEX1 = 0.0, None, true, "E_x at nominal load (4.E14)";
        PEX2 = 0.0, None, true, "variation of E_x with load (4.E14)";
        PEX3 = 0.0, None, true, "variation of E_x with load squared (4.E14)";
        PEX4 = 0.0, None, true, "E_x asymmetry between driving and braking (4.E14)";
        PKX1 = 20.0, None, true, "K_xkappa/F_z at nominal load (4.E15)";
        PKX2 = 0.0, None, true, "variation of K_xkappa/F_z with load (4.E15)";
        PKX3 = 0.0, None, true, "exponent of K_xkappa/F_z with load (4.E15)";
        PHX1 = 0.0, None, true, "S_Hx at nominal load (4.E17)";
        PHX2 = 0.0, None, true, "variation of S_Hx with load (4.E17)";
        PVX1 = 0.0, None, true, "S_Vx/F_z at nominal load (4.E18)";
        PVX2 = 0.0, None, true, "variation of S_Vx/F_z with load (4.E18)";
        PPX1 = 0.0, None, true, "linear pressure influence on K_xkappa (4.E15)";
        PPX2 = 0.0, None, true, "quadratic pressure influence on K_xkappa (4.E15)";
        PPX3 = 0.0, None, true, "linear pressure influence on mu_x (4.E13)";
        PPX4 = 0.0, None, true, "quadratic pressure influence on mu_x (4.E13)";
        RBX1 = 20.0, None, true, "B_xalpha slope factor (4.E54)";
        RBX2 = 15.0, None, true, "variation of B_xalpha with kappa (4.E54)";
        RBX3 = 0.0, None, true, "variation of B_xalpha with camber squared (4.E54)";
        RCX1 = 1.0, None, true, "C_xalpha shape factor (4.E55)";
        REX1 = 0.0, None, true, "E_xalpha curvature (4.E56)";
        REX2 = 0.0, None, true, "variation of E_xalpha with load (4.E56)";
        RHX1 = 0.0, None, true, "S_Hxalpha shift (4.E57)";
        PTX1 = 0.0, None, true, "MF 5.2: longitudinal relaxation length at nominal load";
        PTX2 = 0.0, None, true, "MF 5.2: variation of longitudinal relaxation length with load";
        PTX3 = 0.0, None, true, "MF 5.2: exponent of longitudinal relaxation length with load";
    }
    "OVERTURNING_COEFFICIENTS" {
        QSX1  = 0.0, None, true, "M_x vertical shift (4.E69)";
        QSX2  = 0.0, None, true, "camber-induced M_x (4.E69)";
        QSX3  = 0.0, None, true, "F_y-induced M_x (4.E69)";
        QSX4  = 5.0, None, true, "mixed load, lateral force and camber term of M_x (4.E69)";
        QSX5  = 1.0, None, true, "load effect on M_x with lateral force and camber (4.E69)";
        QSX6  = 10.0, None, true, "B factor of load in M_x (4.E69)";
        QSX7  = 0.0, None, true, "camber with load in M_x (4.E69)";
        QSX8  = 0.0, None, true, "lateral force with load in M_x (4.E69)";
        QSX9  = 0.4, None, true, "B factor of lateral force in M_x (4.E69)";
        QSX10 = 0.0, None, true, "vertical force with camber in M_x (4.E69)";
        QSX11 = 5.0, None, true, "B factor of vertical force with camber in M_x (4.E69)";
        QSX12 = 0.0, None, true, "camber-squared M_x (MF-Tyre 6.1)";
        QSX13 = 0.0, None, true, "lateral-force-induced M_x (MF-Tyre 6.1)";
        QSX14 = 0.0, None, true, "lateral-force-induced M_x with camber (MF-Tyre 6.1)";
        PPMX1 = 0.0, None, true, "pressure influence on camber-induced M_x (4.E69)";
    }
    "LATERAL_COEFFICIENTS" {
        PCY1 = 1.3, None, true, "C_y shape factor (4.E21)";
        PDY1 = 1.1, None, true, "mu_y at nominal load (4.E23)";
        PDY2 = -0.15, None, true, "variation of mu_y with load (4.E23)";
        PDY3 = 0.0, None, true, "variation of mu_y with camber squared (4.E23)";
        PEY1 = 0.0, None, true, "E_y at nominal load (4.E24)";
        PEY2 = 0.0, None, true, "variation of E_y with load (4.E24)";
        PEY3 = 0.0, None, true, "E_y asymmetry (4.E24)";
        PEY4 = 0.0, None, true, "E_y asymmetry with camber (4.E24)";
        PEY5 = 0.0, None, true, "variation of E_y with camber squared (4.E24)";
        PKY1 = -20.0, None, true, "peak of K_yalpha/F'_zo (4.E25)";
        PKY2 = 1.0, None, true, "load (per F'_zo) at the peak of K_yalpha (4.E25)";
        PKY3 = 0.0, None, true, "variation of K_yalpha with camber (4.E25)";
        PKY4 = 2.0, None, true, "curvature of K_yalpha against load (4.E25)";
        PKY5 = 0.0, None, true, "variation of the K_yalpha peak load with camber squared (4.E25)";
        PKY6 = -1.0, None, true, "camber stiffness K_ygamma0/F_z (4.E30)";
        PKY7 = 0.0, None, true, "variation of camber stiffness with load (4.E30)";
        PHY1 = 0.0, None, true, "S_Hy at nominal load (4.E27)";
        PHY2 = 0.0, None, true, "variation of S_Hy with load (4.E27)";
        PHY3 = 0.0, None, true, "MF 5.2: variation of S_Hy with camber";
        PVY1 = 0.0, None, true, "S_Vy/F_z at nominal load (4.E29)";
        PVY2 = 0.0, None, true, "variation of S_Vy/F_z with load (4.E29)";
        PVY3 = 0.0, None, true, "variation of S_Vy/F_z with camber (4.E28)";
        PVY4 = 0.0, None, true, "variation of S_Vy/F_z with camber and load (4.E28)";
        PPY1 = 0.0, None, true, "pressure influence on K_yalpha (4.E25)";
        PPY2 = 0.0, None, true, "pressure influence on the K_yalpha peak load (4.E25)";
        PPY3 = 0.0, None, true, "linear pressure influence on mu_y (4.E23)";
        PPY4 = 0.0, None, true, "quadratic pressure influence on mu_y (4.E23)";
        PPY5 = 0.0, None, true, "pressure influence on camber stiffness (4.E30)";
        RBY1 = 10.0, None, true, "B_ykappa slope factor (4.E62)";
        RBY2 = 10.0, None, true, "variation of B_ykappa with alpha (4.E62)";
        RBY3 = 0.0, None, true, "alpha shift in B_ykappa (4.E62)";
        RBY4 = 0.0, None, true, "variation of B_ykappa with camber squared (4.E62)";
        RCY1 = 1.0, None, true, "C_ykappa shape factor (4.E63)";
        REY1 = 0.0, None, true, "E_ykappa curvature (4.E64)";
        REY2 = 0.0, None, true, "variation of E_ykappa with load (4.E64)";
        RHY1 = 0.0, None, true, "S_Hykappa shift (4.E65)";
        RHY2 = 0.0, None, true, "variation of S_Hykappa with load (4.E65)";
        RVY1 = 0.0, None, true, "kappa-induced side force S_Vykappa/(mu_y F_z) at nominal load (4.E67)";
        RVY2 = 0.0, None, true, "variation of S_Vykappa/(mu_y F_z) with load (4.E67)";
        RVY3 = 0.0, None, true, "variation of S_Vykappa/(mu_y F_z) with camber (4.E67)";
        RVY4 = 20.0, None, true, "variation of S_Vykappa/(mu_y F_z) with alpha (4.E67)";
        RVY5 = 2.0, None, true, "variation of S_Vykappa/(mu_y F_z) with kappa (4.E66)";
        RVY6 = 10.0, None, true, "variation of S_Vykappa/(mu_y F_z) with arctan(kappa) (4.E66)";
        PTY1 = 0.0, None, true, "MF 5.2: peak lateral relaxation length per R_o";
        PTY2 = 0.0, None, true, "MF 5.2: load at the peak of the lateral relaxation length";
    }
    "ROLLING_COEFFICIENTS" {
        QSY1 = 0.01, None, true, "rolling resistance coefficient (4.E70)";
        QSY2 = 0.0, None, true, "rolling resistance depending on F_x (4.E70)";
        QSY3 = 0.0004, None, true, "rolling resistance depending on speed (4.E70)";
        QSY4 = 0.00004, None, true, "rolling resistance depending on speed to the fourth (4.E70)";
        QSY5 = 0.0, None, true, "rolling resistance depending on camber squared (4.E70)";
        QSY6 = 0.0, None, true, "rolling resistance depending on load and camber squared (4.E70)";
        QSY7 = 0.85, None, true, "load exponent of the rolling resistance (4.E70)";
        QSY8 = -0.4, None, true, "pressure exponent of the rolling resistance (4.E70)";
    }
    "ALIGNING_COEFFICIENTS" {
        QBZ1  = 10.0, None, true, "trail slope B_t at nominal load (4.E40)";
        QBZ2  = 0.0, None, true, "variation of B_t with load (4.E40)";
        QBZ3  = 0.0, None, true, "variation of B_t with load squared (4.E40)";
        QBZ4  = 0.0, None, true, "variation of B_t with camber (4.E40, MF-Tyre form)";
        QBZ5  = 0.0, None, true, "variation of B_t with absolute camber (4.E40)";
        QBZ6  = 0.0, None, true, "variation of B_t with camber squared (4.E40 as printed; book variant only)";
        QBZ9  = 10.0, None, true, "scaling-factor term of the residual torque slope B_r (4.E45)";
        QBZ10 = 0.0, None, true, "cornering-stiffness term of the residual torque slope B_r (4.E45)";
        QCZ1  = 1.1, None, true, "trail shape factor C_t (4.E41)";
        QDZ1  = 0.12, None, true, "peak trail D_t0 F'_zo/(F_z R_o) (4.E42)";
        QDZ2  = 0.0, None, true, "variation of peak trail with load (4.E42)";
        QDZ3  = 0.0, None, true, "variation of peak trail with camber (4.E43)";
        QDZ4  = 0.0, None, true, "variation of peak trail with camber squared (4.E43)";
        QDZ6  = 0.0, None, true, "peak residual torque D_r/(F_z R_o) (4.E47)";
        QDZ7  = 0.0, None, true, "variation of peak residual torque with load (4.E47)";
        QDZ8  = -0.05, None, true, "variation of peak residual torque with camber (4.E47)";
        QDZ9  = 0.0, None, true, "variation of peak residual torque with camber and load (4.E47)";
        QDZ10 = 0.0, None, true, "variation of peak residual torque with camber squared (4.E47)";
        QDZ11 = 0.0, None, true, "variation of peak residual torque with camber squared and load (4.E47)";
        QEZ1  = 0.0, None, true, "trail curvature E_t at nominal load (4.E44)";
        QEZ2  = 0.0, None, true, "variation of E_t with load (4.E44)";
        QEZ3  = 0.0, None, true, "variation of E_t with load squared (4.E44)";
        QEZ4  = 0.0, None, true, "variation of E_t with the sign of alpha_t (4.E44)";
        QEZ5  = 0.0, None, true, "variation of E_t with camber and the sign of alpha_t (4.E44)";
        QHZ1  = 0.0, None, true, "trail horizontal shift S_Ht at nominal load (4.E35)";
        QHZ2  = 0.0, None, true, "variation of S_Ht with load (4.E35)";
        QHZ3  = 0.0, None, true, "variation of S_Ht with camber (4.E35)";
        QHZ4  = 0.0, None, true, "variation of S_Ht with camber and load (4.E35)";
        PPZ1  = 0.0, None, true, "pressure influence on the pneumatic trail (4.E42)";
        PPZ2  = 0.0, None, true, "pressure influence on the residual torque (4.E47)";
        SSZ1  = 0.0, None, true, "moment arm s/R_o of F_x (4.E76)";
        SSZ2  = 0.0, None, true, "variation of s/R_o with F_y/F_zo (4.E76)";
        SSZ3  = 0.0, None, true, "variation of s/R_o with camber (4.E76)";
        SSZ4  = 0.0, None, true, "variation of s/R_o with camber and load (4.E76)";
        QTZ1  = 0.0, None, false, "MF 5.2 / PAC2002: gyroscopic torque constant";
        MBELT = 0.0, Mass, false, "MF 5.2 / PAC2002: belt mass";
    }
    "TURNSLIP_COEFFICIENTS" {
        PDXP1 = 0.4, None, true, "p_Dxphi1: peak F_x reduction by spin (4.106)";
        PDXP2 = 0.0, None, true, "p_Dxphi2: idem, with load (4.106)";
        PDXP3 = 0.0, None, true, "p_Dxphi3: idem, with kappa (4.106)";
        PKYP1 = 1.0, None, true, "p_Kyphi1: cornering stiffness reduction by spin (4.79)";
        PDYP1 = 0.4, None, true, "p_Dyphi1: peak F_y reduction by spin (4.78)";
        PDYP2 = 0.0, None, true, "p_Dyphi2: idem, with load (4.78)";
        PDYP3 = 0.0, None, true, "p_Dyphi3: idem, with slip angle (4.78)";
        PDYP4 = 0.0, None, true, "p_Dyphi4: idem, with the square root of spin (4.77)";
        PHYP1 = 1.0, None, true, "p_Hyphi1: C_Hyphi, limit of the lateral shift (4.85)";
        PHYP2 = 0.15, None, true, "p_Hyphi2: maximum lateral shift (4.86)";
        PHYP3 = 0.0, None, true, "p_Hyphi3: maximum lateral shift with load (4.86)";
        PHYP4 = -4.0, None, true, "p_Hyphi4: E_Hyphi, curvature of the lateral shift (4.87)";
        PECP1 = 0.5, None, true, "p_epsgammaphi1: camber reduction factor of the spin (4.90)";
        PECP2 = 0.0, None, true, "p_epsgammaphi2: idem, with load (4.90)";
        QDTP1 = 10.0, None, true, "q_Dtphi1: pneumatic trail reduction by turn slip (4.91)";
        QCRP1 = 0.2, None, true, "q_Crphi1: spin moment at standstill (4.95)";
        QCRP2 = 0.1, None, true, "q_Crphi2: spin moment at 90 deg slip angle (4.103)";
        QBRP1 = 0.1, None, true, "q_Brphi1: residual spin torque reduction by side slip (4.102)";
        QDRP1 = 1.0, None, true, "q_Drphi1: peak of the spin moment, C_Drphi (4.96)";
        QDRP2 = 0.0, None, true, "q_Drphi2: curvature E_Drphi of the spin moment (4.97; book variant only)";
    }
}

/// The position in [`PARAMS`] of `.tir` key `name` (case-insensitive), by hash lookup.
pub fn index(name: &str) -> Option<usize> {
    static INDEX: OnceLock<HashMap<&'static str, usize>> = OnceLock::new();
    let index = INDEX.get_or_init(|| {
        PARAMS
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name, i))
            .collect()
    });
    match index.get(name) {
        Some(&i) => Some(i),
        None => index.get(name.to_ascii_uppercase().as_str()).copied(),
    }
}

/// The table row of `.tir` key `name` (case-insensitive).
pub fn info(name: &str) -> Option<&'static ParamInfo> {
    index(name).and_then(|i| PARAMS.get(i))
}

impl Params {
    /// The value of the parameter with `.tir` key `name` (case-insensitive).
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values().nth(index(name)?)
    }

    /// Mutable access to the parameter with `.tir` key `name` (case-insensitive).
    pub fn get_mut(&mut self, name: &str) -> Option<&mut f64> {
        let i = index(name)?;
        self.values_mut().nth(i)
    }

    /// Set the parameter with `.tir` key `name`; returns `false` (and changes nothing) for an unknown key.
    pub fn set(&mut self, name: &str, value: f64) -> bool {
        match self.get_mut(name) {
            Some(slot) => {
                *slot = value;
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_has_a_field_and_names_are_unique() {
        let p = Params::default();
        let mut seen = std::collections::HashSet::new();
        assert_eq!(p.values().count(), PARAMS.len());
        for (row, value) in PARAMS.iter().zip(p.values()) {
            assert_eq!(p.get(row.name), Some(row.default), "{}", row.name);
            assert_eq!(value.to_bits(), row.default.to_bits(), "{}", row.name);
            assert!(seen.insert(row.name), "duplicate key {}", row.name);
        }
    }

    #[test]
    fn set_by_name_is_case_insensitive_and_rejects_unknown_keys() {
        let mut p = Params::default();
        assert!(p.set("pcy1", 1.7));
        assert_eq!(p.PCY1, 1.7);
        assert!(!p.set("NOT_A_KEY", 1.0));
    }

    #[test]
    fn defaults_follow_mfeval() {
        // docs/parameters.md#defaults singles out PKY4 = 2; Q_FZ2, FNOMIN, LONGVL are MFeval's vertical defaults.
        let p = Params::default();
        assert_eq!(
            (p.PKY4, p.Q_FZ2, p.FNOMIN, p.LONGVL),
            (2.0, 1e-4, 4000.0, 16.7)
        );
        assert_eq!(info("LMUV").map(|r| r.default), Some(0.0));
        assert_eq!(info("lmuv").map(|r| r.name), Some("LMUV"));
        assert_eq!(index("PCX1").map(|i| PARAMS[i].name), Some("PCX1"));
        assert_eq!(index("NOT_A_KEY"), None);
    }
}
