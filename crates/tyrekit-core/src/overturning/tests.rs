use super::*;

#[test]
fn side_slip_couple_changes_sign_with_load() {
    // Section 4.3.5 and Figure 4.26: with Table 4.3 a positive couple at low load for positive side slip,
    // turning negative at high load.
    let m = SideSlipCouple::table_4_3().checked().unwrap();
    let f = Table43SideForce::default();
    for deg in [1.0, 4.0, 8.0, 15.0] {
        let a = f64::to_radians(deg);
        assert!(m.mx(1000.0, f.fy(1000.0, a)) > 0.0 && m.mx(2000.0, f.fy(2000.0, a)) > 0.0);
        assert!(m.mx(8000.0, f.fy(8000.0, a)) < 0.0);
    }
    // "At moderate loads ... changing from positive to negative values at larger slip angles"
    let fz = 7000.0;
    assert!(m.mx(fz, f.fy(fz, 1f64.to_radians())) > 0.0);
    assert!(m.mx(fz, f.fy(fz, 8f64.to_radians())) < 0.0);
    // y_1 grows with F_y; y_2 with -F_y, fading with load
    let (y1, y2) = m.arms(2000.0, 1500.0);
    assert!(y1 > 0.0 && y2 < 0.0);
    assert!(m.arms(9000.0, 1500.0).1.abs() < y2.abs());
    assert_eq!(m.mx(3000.0, 0.0), 0.0);
}

#[test]
fn table_4_3_side_force_has_its_stiffness_and_peak() {
    let f = Table43SideForce::default();
    let h = 1e-7;
    let k = (f.fy(4400.0, h) - f.fy(4400.0, -h)) / (2.0 * h);
    assert!((k / (20.0 * 4400.0 * (2.0 * (1.0f64 / 1.5).atan()).sin()) - 1.0).abs() < 1e-7);
    let peak = (0..3000)
        .map(|i| f.fy(4400.0, i as f64 * 1e-4))
        .fold(f64::MIN, f64::max);
    assert!((peak - 4400.0).abs() < 1e-3);
}

#[test]
fn three_contact_centres_give_one_wheel_centre_moment() {
    // Section 4.3.5: the couples about C, C', C'' differ, the moment about the wheel centre does not.
    let circle = Circle {
        r_o: 0.3,
        r_c: 0.08,
    };
    let (rho, fz, fy) = (0.015, 1500.0, 1100.0);
    for deg in [5.0, 30.0, 50.0] {
        let g = f64::to_radians(deg);
        let c = standard_circular(&circle, rho, g, fz);
        let p = practical_circular(&circle, rho, g, fz, fy);
        let r = realistic_circular(&circle, rho, g);
        let m = c.moment_about_wheel_centre(g, fy, fz);
        assert!((p.moment_about_wheel_centre(g, fy, fz) - m).abs() < 1e-9);
        assert!((r.moment_about_wheel_centre(g, fy, fz) - m).abs() < 1e-9);
        assert!(c.mx != p.mx && r.mx == 0.0); // the couples themselves differ
                                              // r_l grows with camber beyond r_o - rho_z; r''_l stays below it (Figure 4.27)
        assert!(c.loaded_radius > p.loaded_radius && r.loaded_radius < p.loaded_radius);
        // C' lies at height -w' above the road on the wheel plane: (r_l - r'_l) cos gamma = -w'
        assert!(((c.loaded_radius - p.loaded_radius) * g.cos() + p.w).abs() < 1e-12);
    }
    // upright: all three coincide with r_o - rho_z and no couple
    let c = standard_circular(&circle, rho, 0.0, fz);
    assert_eq!((c.loaded_radius, c.mx), (0.3 - rho, -0.0));
}

#[test]
fn general_contour_reproduces_the_circle() {
    // (4.125), (4.126): "for general contour and for circular section"; dr_yo/dy_co = -tan gamma at contact.
    let circle = Circle {
        r_o: 0.3,
        r_c: 0.08,
    };
    for deg in [-40.0, 0.0, 10.0, 45.0] {
        let g = f64::to_radians(deg);
        let y = contact_lateral_position(&circle, g, 0.0799).unwrap();
        assert!((y - 0.08 * g.sin()).abs() < 1e-12);
        let a = standard_contour(&circle, 0.012, g, 1800.0, 0.0799).unwrap();
        let b = standard_circular(&circle, 0.012, g, 1800.0);
        assert!((a.loaded_radius - b.loaded_radius).abs() < 1e-12 && (a.mx - b.mx).abs() < 1e-9);
    }
    assert!(contact_lateral_position(&circle, 1.5, 0.05).is_err());
}

#[test]
fn axle_conversions_are_consistent() {
    // Road-system values at the contact centre, turned into what an axle-mounted transducer reads (rotation by
    // gamma about x, contact centre at r along the wheel plane): M_ya = M_y cos + M_z sin + r F_x,
    // M_za = M_z cos - M_y sin. (4.133) and (4.134) must return M_z, (4.135) F_x when M_ya = 0.
    let (r, mz, my) = (0.29, 35.0, -12.0);
    for deg in [0.0, 10.0, 40.0] {
        let g = f64::to_radians(deg);
        let (s, c) = g.sin_cos();
        let fx = -80.0;
        let m_ya = my * c + mz * s + r * fx;
        let m_za = mz * c - my * s;
        assert!((aligning_torque_from_axle(m_za, m_ya, fx, r, g) - mz).abs() < 1e-12);
        assert!((aligning_torque_from_axle_and_my(my, m_za, g) - mz).abs() < 1e-12);
        // free rolling: the F_x that makes M_ya vanish
        let fx_free = free_rolling_fx(mz, my, r, g);
        assert!((my * c + mz * s + r * fx_free).abs() < 1e-12);
    }
    // ignoring F_xa in (4.133) at camber gives a wrong M_z (the warning of Pacejka (2012))
    let g = 0.6f64;
    let fx = free_rolling_fx(mz, my, r, g);
    let m_za = mz * g.cos() - my * g.sin();
    assert!((aligning_torque_from_axle(m_za, 0.0, 0.0, r, g) - mz).abs() > 1.0);
    assert!((aligning_torque_from_axle(m_za, 0.0, fx, r, g) - mz).abs() < 1e-12);
}

#[test]
fn bad_input() {
    assert!(SideSlipCouple {
        fz0: 0.0,
        ..SideSlipCouple::table_4_3()
    }
    .checked()
    .is_err());
    assert!(SideSlipCouple::table_4_3().mx(f64::NAN, 100.0).is_nan());
    assert!(standard_circular(
        &Circle {
            r_o: 0.3,
            r_c: 0.08
        },
        0.01,
        f64::NAN,
        1000.0
    )
    .mx
    .is_nan());
}
