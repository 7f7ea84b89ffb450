//! Ply-steer and conicity (Pacejka 2012, section 4.3.4, (4.107)-(4.121)), and the tyre pull of a vehicle.
//!
//! A tyre's side force and aligning torque at straight running come from ply-steer (which behaves as a small
//! slip angle alpha_ply and reverses with the rolling direction) and conicity (a small camber gamma_con, which
//! does not, and changes sign when the tyre is mounted on the other side of the car). The transcription of
//! Pacejka (2012) leaves out (4.112)-(4.114); the relations used here are those reconstructed in
//! docs/errata.md#ply-conicity (D1-D3) from (4.107)-(4.111) and (4.115)-(4.116).

pub use super::model::Equivalent;
use super::model::{Effective, Model};
use super::point::equations::{
    camber_stiffness, cornering_stiffness, lateral_curve, prepare, Inputs, Zeta,
};
use super::variant::PlyConicity;
use super::{sgn_plus, EPS};

/// The four near-origin stiffnesses of (4.107)-(4.111), signed as the model's (ISO-W for ISO files).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stiffnesses {
    /// C_F_alpha = K_y_alpha0, (4.E25) at gamma = 0 [N/rad].
    pub c_f_alpha: f64,
    /// C_F_gamma = K_y_gamma0 (4.E30) [N/rad].
    pub c_f_gamma: f64,
    /// C_M_alpha = D_t0 K_y_alpha0 (4.E48) [N m/rad].
    pub c_m_alpha: f64,
    /// C_M_gamma: the first term of (4.E49), the actual dM_z/dgamma of the model (docs/errata.md#eq-4e49)
    /// [N m/rad].
    pub c_m_gamma: f64,
}

/// What a tyre does at straight running: the offsets of its characteristics at alpha = gamma = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Offsets {
    /// Slip angle offset Delta alpha_o = S_Hf at gamma = phi = 0 (4.115): minus the slip angle of zero F_y [rad].
    pub delta_alpha0: f64,
    /// Residual torque at zero side force M_zr0 = D_r0 (4.117) [N m].
    pub mzr0: f64,
}

impl Stiffnesses {
    /// (alpha_ply, gamma_con) from the offsets, D3 of docs/errata.md#ply-conicity:
    /// gamma_con = M_zr0 / (C_Malpha C_Fgamma / C_Falpha + C_Mgamma), alpha_ply = Delta alpha_o - (C_Fgamma/C_Falpha) gamma_con.
    pub fn equivalent(&self, o: &Offsets) -> Equivalent {
        let ratio = self.c_f_gamma / self.c_f_alpha;
        let gamma_con = o.mzr0 / (self.c_m_alpha * ratio + self.c_m_gamma);
        Equivalent {
            alpha_ply: o.delta_alpha0 - ratio * gamma_con,
            gamma_con,
        }
    }

    /// The offsets that (alpha_ply, gamma_con) produce, D1 and (4.109) with D2 of docs/errata.md#ply-conicity.
    pub fn offsets(&self, e: &Equivalent) -> Offsets {
        let ratio = self.c_f_gamma / self.c_f_alpha;
        Offsets {
            delta_alpha0: e.alpha_ply + ratio * e.gamma_con,
            mzr0: e.gamma_con * (self.c_m_alpha * ratio + self.c_m_gamma),
        }
    }

    /// delta_o of (4.116), (4.109): the slip angle between zero M_z and zero F_y, delta_o = M_zr0 / C_M_alpha [rad].
    pub fn delta0(&self, o: &Offsets) -> f64 {
        o.mzr0 / self.c_m_alpha
    }
}

/// The straight-running behaviour of a tyre at one operating condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StraightRunning {
    pub stiffnesses: Stiffnesses,
    pub offsets: Offsets,
    pub equivalent: Equivalent,
}

impl Model {
    /// Stiffnesses, offsets and equivalent ply-steer and conicity at load `fz` [N], pressure `p` [Pa] and speed
    /// `vx` [m/s] (kappa = alpha = gamma = phi_t = 0).
    pub fn straight_running(&self, fz: f64, p: f64, vx: f64) -> StraightRunning {
        let prm = &self.p;
        let pt = prepare(
            self,
            &Inputs {
                fz,
                kappa: 0.0,
                alpha: 0.0,
                gamma: 0.0,
                phit: 0.0,
                vx,
                p,
                omega: None,
            },
        );
        // F_y0 at gamma* = 0 without spin, as far as its shifts (4.E27), (4.E29) and cornering stiffness (4.E25)
        let kya = cornering_stiffness(self, &pt, 0.0, 1.0);
        let flat = lateral_curve(self, &pt, true, &Zeta::none(), kya).rest;
        let dt0 = pt.fz_floor
            * (prm.UNLOADED_RADIUS / pt.fz0_adapted)
            * (prm.QDZ1 + prm.QDZ2 * pt.dfz)
            * (1.0 - prm.PPZ1 * pt.dpi)
            * prm.LTR; // (4.E42)
        let stiffnesses = Stiffnesses {
            c_f_alpha: flat.kya,
            c_f_gamma: camber_stiffness(self, &pt),
            c_m_alpha: dt0 * flat.kya, // (4.E48)
            c_m_gamma: pt.fz_floor
                * prm.UNLOADED_RADIUS
                * (prm.QDZ8 + prm.QDZ9 * pt.dfz)
                * (1.0 + prm.PPZ2 * pt.dpi)
                * prm.LKZC
                * pt.lmuy_star, // (4.E49), first term
        };
        let offsets = Offsets {
            delta_alpha0: flat.shy + flat.svy / (flat.kya + EPS * sgn_plus(flat.kya)), // (4.115), (4.E38)
            mzr0: pt.fz_floor * prm.UNLOADED_RADIUS * (prm.QDZ6 + prm.QDZ7 * pt.dfz) * prm.LRES, // (4.117)
        };
        StraightRunning {
            stiffnesses,
            offsets,
            equivalent: stiffnesses.equivalent(&offsets),
        }
    }

    /// The effective-input formulation of (4.118)-(4.121): the straight-running offsets at nominal load,
    /// pressure and speed become alpha_ply and gamma_con, which enter as effective slip angle and camber, while
    /// p_Hy1, p_Hy2, p_Vy1, p_Vy2, q_Dz6, q_Dz7 are set to 0. `mirrored`: the tyre runs on the other side of the
    /// car than the one it was measured on, so gamma_con changes sign.
    pub fn with_effective_ply_conicity(&self, mirrored: bool) -> Model {
        let p = &self.p;
        let mut eq = self
            .straight_running(p.FNOMIN, p.NOMPRES, p.LONGVL)
            .equivalent;
        if mirrored {
            eq.gamma_con = -eq.gamma_con;
        }
        let mut model = self.clone();
        model.opts.ply_conicity = if mirrored {
            PlyConicity::EffectiveMirrored
        } else {
            PlyConicity::Effective
        };
        model.ply = Some(Effective {
            eq,
            pvy1: p.PVY1,
            pvy2: p.PVY2,
        });
        let q = &mut model.p;
        (q.PHY1, q.PHY2, q.PVY1, q.PVY2, q.QDZ6, q.QDZ7) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        model
    }
}

/// One wheel of a vehicle for [`straight_ahead`].
#[derive(Debug, Clone, Copy)]
pub struct Corner<'a> {
    /// The tyre as measured.
    pub model: &'a Model,
    /// Mounted on the other side of the car than the one it was measured on (conicity reverses).
    pub mirrored: bool,
    /// Wheel load [N].
    pub fz: f64,
}

/// What running straight ahead asks of a vehicle (section 4.3.4, "Tire Pull").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pull {
    /// Steering torque about the vertical axis that holds the front wheels straight: minus the sum of their
    /// aligning torques [N m].
    pub steering_torque: f64,
    /// Front-wheel steer angle needed, counter-clockwise positive (about +z, ISO) [rad]: the difference of the
    /// ply-steer angles front and rear when conicity cancels.
    pub steer_angle: f64,
    /// Vehicle slip angle: that of the rear wheels [rad].
    pub slip_angle: f64,
}

/// Linear straight-running balance of a two-axle vehicle, `front` and `rear` = [left, right]: each axle's side
/// forces sum to zero, wheel slip angle alpha = beta - delta (ISO-W), F_y = C_Falpha (alpha + alpha_ply) +
/// C_Fgamma gamma_con and M_z = -C_Malpha (alpha + alpha_ply) + C_Mgamma gamma_con per wheel
/// (docs/errata.md#ply-conicity),
/// at each wheel's load and the file's nominal pressure and speed. The small couple of the opposite axle forces is
/// neglected, as in Pacejka (2012).
pub fn straight_ahead(front: [Corner; 2], rear: [Corner; 2]) -> Pull {
    let linear = |c: &Corner| {
        let p = &c.model.p;
        let s = c.model.straight_running(c.fz, p.NOMPRES, p.LONGVL);
        let side = if c.mirrored { -1.0 } else { 1.0 };
        (
            s.stiffnesses,
            s.equivalent.alpha_ply,
            side * s.equivalent.gamma_con,
        )
    };
    let axle_alpha = |axle: &[Corner; 2]| {
        let wheels = axle.map(|c| linear(&c));
        let stiffness: f64 = wheels.iter().map(|(k, _, _)| k.c_f_alpha).sum();
        let offset: f64 = wheels
            .iter()
            .map(|(k, ply, con)| k.c_f_alpha * ply + k.c_f_gamma * con)
            .sum();
        (-offset / stiffness, wheels)
    };
    let (alpha_front, wheels) = axle_alpha(&front);
    let (alpha_rear, _) = axle_alpha(&rear);
    let mz: f64 = wheels
        .iter()
        .map(|(k, ply, con)| -k.c_m_alpha * (alpha_front + ply) + k.c_m_gamma * con)
        .sum();
    Pull {
        steering_torque: -mz,
        steer_angle: alpha_rear - alpha_front,
        slip_angle: alpha_rear,
    }
}
