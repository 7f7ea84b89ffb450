//! The Magic Formula curve itself (Pacejka 2012, section 4.3.1).

/// Sine form without shifts, y = D sin[C arctan{Bx - E(Bx - arctan Bx)}] (4.49 with S_H = S_V = 0).
#[inline]
pub fn sine(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

/// Cosine form without shifts, y = D cos[C arctan{Bx - E(Bx - arctan Bx)}] (4.58, 4.64).
#[inline]
pub fn cosine(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).cos()
}

/// cos(arctan x) = 1/sqrt(1 + x^2): the factor of (4.E54), (4.E62), (4.E67) without two transcendentals.
#[inline]
pub fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_at_origin_is_bcd() {
        // Section 4.3.1: the slope of the sine form at x = 0 is BCD.
        let (b, c, d, e) = (10.0, 1.3, 4000.0, -0.5);
        let h = 1e-7;
        let slope = (sine(b, c, d, e, h) - sine(b, c, d, e, -h)) / (2.0 * h);
        assert!((slope - b * c * d).abs() < 1e-6 * b * c * d);
    }

    #[test]
    fn peak_is_d_and_cosine_starts_at_d() {
        // With C > 1 the sine form reaches D; the cosine form equals D at x = 0.
        let (b, c, d) = (8.0, 1.6, 3.0);
        let peak = (0..20000).map(|i| sine(b, c, d, 0.0, i as f64 * 1e-4)).fold(f64::MIN, f64::max);
        assert!((peak - d).abs() < 1e-6);
        assert_eq!(cosine(b, c, d, 0.3, 0.0), d);
    }

    #[test]
    fn cos_atan_matches_the_composition() {
        for x in [-1e3, -3.0, -0.2, 0.0, 0.7, 50.0] {
            assert!((cos_atan(x) - f64::atan(x).cos()).abs() < 1e-15);
        }
    }
}
