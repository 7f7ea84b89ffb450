//! Contact centre, loaded radius and overturning couple of a wheel at large camber (4.125)-(4.132),
//! Figure 4.27. The normal force acts through the lowest point of the cross section; the lateral-compliance
//! shift is disregarded (as in Pacejka (2012)). Lateral positions y are positive on the side to which the contact
//! centre C lies from the wheel centre for gamma > 0.

use crate::curve::ParamError;

/// A contact centre with its loaded radius and overturning couple.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactCentre {
    /// Distance from the wheel centre along the wheel plane, r_l, r'_l or r''_l [m].
    pub loaded_radius: f64,
    /// Overturning couple about the centre, M_x, M'_x or M''_x [N m].
    pub mx: f64,
    /// Effective road-plane rise w' [m] (C', 4.129; 0 otherwise; negative is a rise).
    pub w: f64,
    /// Lateral shift of the effective wheel plane y_c [m] (C'', 4.132; 0 otherwise).
    pub y_c: f64,
}

impl ContactCentre {
    /// The moment about the longitudinal axis through the wheel centre [N m], for inclination `gamma` [rad],
    /// side force `fy` [N] acting in the road plane and normal load `fz` [N]: the same for all three
    /// definitions (section 4.3.5). The centre sits at `loaded_radius` along the wheel plane and `y_c`
    /// perpendicular to it.
    pub fn moment_about_wheel_centre(&self, gamma: f64, fy: f64, fz: f64) -> f64 {
        let (s, c) = gamma.sin_cos();
        let dy = self.loaded_radius * s - self.y_c * c;
        let dz = -self.loaded_radius * c - self.y_c * s;
        self.mx + fz * dy + fy * dz
    }
}

/// An undeformed cross-section contour: free radius r_yo against distance y_co to the wheel centre plane.
pub trait Contour {
    /// r_yo(y) [m].
    fn radius(&self, y: f64) -> f64;
    /// dr_yo/dy [-], decreasing in y (a convex section).
    fn slope(&self, y: f64) -> f64;
}

/// Circular cross section of radius `r_c` [m] on a tyre of free radius `r_o` [m] (Figure 4.27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Free radius r_o [m].
    pub r_o: f64,
    /// Cross-section radius r_c [m].
    pub r_c: f64,
}

impl Contour for Circle {
    fn radius(&self, y: f64) -> f64 {
        self.r_o - self.r_c + (self.r_c * self.r_c - y * y).sqrt()
    }
    fn slope(&self, y: f64) -> f64 {
        -y / (self.r_c * self.r_c - y * y).sqrt()
    }
}

/// The lateral position y_co of the point of contact with the undeformed tyre, where dr_yo/dy_co = -tan gamma
/// (section 4.3.5), searched in [-`half_width`, `half_width`] [m] by bisection.
pub fn contact_lateral_position(
    contour: &impl Contour,
    gamma: f64,
    half_width: f64,
) -> Result<f64, ParamError> {
    let target = -gamma.tan();
    let g = |y: f64| contour.slope(y) - target;
    let (mut lo, mut hi) = (-half_width, half_width);
    if !(g(lo) >= 0.0 && g(hi) <= 0.0) {
        return Err(ParamError {
            name: "gamma",
            value: gamma,
            why: "the contour has no point within the half width where dr_yo/dy = -tan gamma",
        });
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Standard definition (contact centre C on the line of intersection) for a general contour: r_l =
/// r_yo + y_co tan gamma - rho_z/cos gamma (4.125), M_x = -F_z(y_co/cos gamma - rho_z tan gamma) (4.126).
/// `rho_z` normal deflection [m], `gamma` [rad], `fz` [N], `half_width` of the section [m].
pub fn standard_contour(
    contour: &impl Contour,
    rho_z: f64,
    gamma: f64,
    fz: f64,
    half_width: f64,
) -> Result<ContactCentre, ParamError> {
    let y = contact_lateral_position(contour, gamma, half_width)?;
    let (t, c) = (gamma.tan(), gamma.cos());
    Ok(ContactCentre {
        loaded_radius: contour.radius(y) + y * t - rho_z / c, // (4.125)
        mx: -fz * (y / c - rho_z * t),                        // (4.126)
        w: 0.0,
        y_c: 0.0,
    })
}

/// Standard definition, circular section: r_l = r_o - r_c + (r_c - rho_z)/cos gamma (4.125),
/// M_x = -F_z(r_c - rho_z) tan gamma (4.126). Lengths [m], `gamma` [rad], `fz` [N].
pub fn standard_circular(circle: &Circle, rho_z: f64, gamma: f64, fz: f64) -> ContactCentre {
    let arm = circle.r_c - rho_z;
    ContactCentre {
        loaded_radius: circle.r_o - circle.r_c + arm / gamma.cos(), // (4.125)
        mx: -fz * arm * gamma.tan(),                                // (4.126)
        w: 0.0,
        y_c: 0.0,
    }
}

/// Practical definition (C'), circular section: r'_l = r_lo = r_o - rho_z (4.127), M'_x = -F_z(r_c - rho_z)
/// sin gamma + F_y w' (4.128), w' = -(r_c - rho_z)(1 - cos gamma) (4.129). `fy` [N].
pub fn practical_circular(
    circle: &Circle,
    rho_z: f64,
    gamma: f64,
    fz: f64,
    fy: f64,
) -> ContactCentre {
    let arm = circle.r_c - rho_z;
    let w = -arm * (1.0 - gamma.cos()); // (4.129)
    ContactCentre {
        loaded_radius: circle.r_o - rho_z,    // (4.127)
        mx: -fz * arm * gamma.sin() + fy * w, // (4.128)
        w,
        y_c: 0.0,
    }
}

/// Physically more realistic definition (C''), circular section: r''_l = r_y = r_o - r_c + (r_c - rho_z)
/// cos gamma (4.130), M''_x = 0 (4.131), y_c = (r_c - rho_z) sin gamma (4.132).
pub fn realistic_circular(circle: &Circle, rho_z: f64, gamma: f64) -> ContactCentre {
    let arm = circle.r_c - rho_z;
    ContactCentre {
        loaded_radius: circle.r_o - circle.r_c + arm * gamma.cos(), // (4.130)
        mx: 0.0,                                                    // (4.131)
        w: 0.0,
        y_c: arm * gamma.sin(), // (4.132)
    }
}
