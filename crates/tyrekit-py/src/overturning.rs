//! Bindings of the overturning couple at large camber of Pacejka (2012), section 4.3.5
//! (`tyrekit_core::overturning`), used by `tyrekit.overturning`.
//!
//! Same rules as lib.rs: arrays in, arrays out (contiguous float64 1-D arrays of one length, broadcast by the
//! Python layer), batches evaluated with the GIL released, core errors mapped in [`param_error`], no panics.

use crate::pointwise::{bad, columns, map1, map_m, param_error, In};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use tyrekit_core::overturning::{self, Circle, ContactCentre, SideSlipCouple, Table43SideForce};

/// Overturning couple due to side slip (4.122)-(4.124): an (N, 3) array of (M_x [N m], y_1 [m], y_2 [m]).
#[pyfunction]
fn side_slip_couple<'py>(
    py: Python<'py>,
    fz0: f64,
    r0: f64,
    q: [f64; 6],
    fz: In<'py>,
    fy: In<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = SideSlipCouple { fz0, r0, q }
        .checked()
        .map_err(|e| param_error(&e))?;
    map_m(py, columns([("fz", &fz), ("fy", &fy)])?, |[fz, fy]| {
        let (y1, y2) = m.arms(fz, fy);
        [m.mx(fz, fy), y1, y2]
    })
}

/// The side force assumed with Table 4.3, (4.E19)-(4.E26) reduced [N].
#[pyfunction]
#[allow(
    clippy::too_many_arguments,
    reason = "one argument per keyword of the Python function"
)]
fn table43_side_force<'py>(
    py: Python<'py>,
    fz0: f64,
    mu_y: f64,
    cy: f64,
    ey: f64,
    pky1: f64,
    pky2: f64,
    pky4: f64,
    fz: In<'py>,
    alpha: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = Table43SideForce {
        fz0,
        mu_y,
        cy,
        ey,
        pky1,
        pky2,
        pky4,
    };
    Ok(map1(
        py,
        columns([("fz", &fz), ("alpha", &alpha)])?,
        |[fz, a]| s.fy(fz, a),
    ))
}

fn centre_row(c: ContactCentre, gamma: f64, fy: f64, fz: f64) -> [f64; 5] {
    [
        c.loaded_radius,
        c.mx,
        c.w,
        c.y_c,
        c.moment_about_wheel_centre(gamma, fy, fz),
    ]
}

/// Contact centres of a circular section at camber (4.125)-(4.132): `definition` "standard" (C), "practical"
/// (C') or "realistic" (C''); an (N, 5) array of (loaded radius [m], M_x [N m], w' [m], y_c [m], moment about
/// the wheel centre [N m]).
#[pyfunction]
#[allow(
    clippy::too_many_arguments,
    reason = "one argument per keyword of the Python function"
)]
fn circular_contact<'py>(
    py: Python<'py>,
    definition: &str,
    r_o: f64,
    r_c: f64,
    rho_z: In<'py>,
    gamma: In<'py>,
    fz: In<'py>,
    fy: In<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let circle = Circle { r_o, r_c };
    let cols = columns([
        ("rho_z", &rho_z),
        ("gamma", &gamma),
        ("fz", &fz),
        ("fy", &fy),
    ])?;
    match definition {
        "standard" => map_m(py, cols, |[rho, g, fz, fy]| {
            centre_row(
                overturning::standard_circular(&circle, rho, g, fz),
                g,
                fy,
                fz,
            )
        }),
        "practical" => map_m(py, cols, |[rho, g, fz, fy]| {
            centre_row(
                overturning::practical_circular(&circle, rho, g, fz, fy),
                g,
                fy,
                fz,
            )
        }),
        "realistic" => map_m(py, cols, |[rho, g, fz, fy]| {
            centre_row(overturning::realistic_circular(&circle, rho, g), g, fy, fz)
        }),
        other => Err(bad("definition", other, CONTACT_DEFINITIONS)),
    }
}

/// Accepted values of `definition` of [`circular_contact`].
const CONTACT_DEFINITIONS: &[&str] = &["standard", "practical", "realistic"];

/// M_z from wheel-axle measurements (4.133) [N m].
#[pyfunction]
fn aligning_torque_from_axle<'py>(
    py: Python<'py>,
    m_za: In<'py>,
    m_ya: In<'py>,
    f_xa: In<'py>,
    r: In<'py>,
    gamma: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let cols = columns([
        ("m_za", &m_za),
        ("m_ya", &m_ya),
        ("f_xa", &f_xa),
        ("r", &r),
        ("gamma", &gamma),
    ])?;
    Ok(map1(py, cols, |[mz, my, fx, r, g]| {
        overturning::aligning_torque_from_axle(mz, my, fx, r, g)
    }))
}

/// M_z from M_y at the contact centre and M_za (4.134) [N m].
#[pyfunction]
fn aligning_torque_from_axle_and_my<'py>(
    py: Python<'py>,
    m_y: In<'py>,
    m_za: In<'py>,
    gamma: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let cols = columns([("m_y", &m_y), ("m_za", &m_za), ("gamma", &gamma)])?;
    Ok(map1(py, cols, |[my, mz, g]| {
        overturning::aligning_torque_from_axle_and_my(my, mz, g)
    }))
}

/// F_x of a freely rolling wheel (4.135) [N].
#[pyfunction]
fn free_rolling_fx<'py>(
    py: Python<'py>,
    m_z: In<'py>,
    m_y: In<'py>,
    r: In<'py>,
    gamma: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let cols = columns([("m_z", &m_z), ("m_y", &m_y), ("r", &r), ("gamma", &gamma)])?;
    Ok(map1(py, cols, |[mz, my, r, g]| {
        overturning::free_rolling_fx(mz, my, r, g)
    }))
}

/// Register the overturning functions, `CONTACT_DEFINITIONS` and the Table 4.3 values on `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    for f in [
        wrap_pyfunction!(side_slip_couple, m)?,
        wrap_pyfunction!(table43_side_force, m)?,
        wrap_pyfunction!(circular_contact, m)?,
        wrap_pyfunction!(aligning_torque_from_axle, m)?,
        wrap_pyfunction!(aligning_torque_from_axle_and_my, m)?,
        wrap_pyfunction!(free_rolling_fx, m)?,
    ] {
        m.add_function(f)?;
    }
    m.add(
        "CONTACT_DEFINITIONS",
        PyTuple::new(py, CONTACT_DEFINITIONS)?,
    )?;
    let s = SideSlipCouple::table_4_3();
    m.add(
        "TABLE_4_3_COUPLE",
        (s.fz0, s.r0, s.q.to_vec()).into_pyobject(py)?,
    )?;
    let f = Table43SideForce::default();
    m.add(
        "TABLE_4_3_SIDE_FORCE",
        (f.fz0, f.mu_y, f.cy, f.ey, f.pky1, f.pky2, f.pky4).into_pyobject(py)?,
    )?;
    Ok(())
}
