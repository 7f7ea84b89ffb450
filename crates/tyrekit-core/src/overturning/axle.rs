//! From forces and moments measured in the wheel-axle system (subscript a) to the aligning torque and
//! longitudinal force at the contact centre, at camber gamma (4.133)-(4.135). `r` is the distance from the wheel
//! centre to the contact centre [m] (the loaded radius of the definition in use, [`super::ContactCentre`]).

/// M_z = M_za cos gamma + M_ya sin gamma - F_xa r sin gamma (4.133) [N m]; moments [N m], `f_xa` [N].
pub fn aligning_torque_from_axle(m_za: f64, m_ya: f64, f_xa: f64, r: f64, gamma: f64) -> f64 {
    let (s, c) = gamma.sin_cos();
    m_za * c + m_ya * s - f_xa * r * s // (4.133)
}

/// M_z = M_y tan gamma + M_za/cos gamma (4.134) [N m], from the rolling-resistance moment M_y at the contact
/// centre and the measured M_za.
pub fn aligning_torque_from_axle_and_my(m_y: f64, m_za: f64, gamma: f64) -> f64 {
    m_y * gamma.tan() + m_za / gamma.cos() // (4.134)
}

/// Longitudinal force of a freely rolling wheel (M_ya = 0): F_x = -(M_z sin gamma + M_y cos gamma)/r (4.135) [N].
pub fn free_rolling_fx(m_z: f64, m_y: f64, r: f64, gamma: f64) -> f64 {
    let (s, c) = gamma.sin_cos();
    -(m_z * s + m_y * c) / r // (4.135)
}
