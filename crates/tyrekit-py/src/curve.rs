//! Bindings of the Magic Formula curve toolkit of Pacejka (2012), section 4.3.1 (`tyrekit_core::curve`), used by
//! `tyrekit.curve`.
//!
//! Same rules as lib.rs: arrays in, arrays out (contiguous float64 1-D arrays of one length, broadcast by the
//! Python layer), batches evaluated with the GIL released, core errors mapped in [`param_error`], the `branch`
//! option mapped in [`peak_branch`], no panics.

use crate::pointwise::{bad, columns, map1, map_m, param_error, In};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use tyrekit_core::curve::{self, CosineFeatures, Curve, PeakBranch, SineFeatures};

/// Accepted values of `branch` (the sign of 4.52).
const PEAK_BRANCHES: &[&str] = &["peaked", "monotonic"];

/// The one mapping of the `branch` option.
fn peak_branch(branch: &str) -> PyResult<PeakBranch> {
    match branch {
        "peaked" => Ok(PeakBranch::Peaked),
        "monotonic" => Ok(PeakBranch::Monotonic),
        other => Err(bad("branch", other, PEAK_BRANCHES)),
    }
}

/// Sine form with shifts and split curvature, Y(X) = D sin[C arctan{Bx - E(Bx - arctan Bx)}] + S_V,
/// x = X + S_H, E = e + delta_e sgn x (4.49)-(4.51), (4.54).
#[pyfunction]
#[allow(
    clippy::too_many_arguments,
    reason = "one argument per keyword of the Python function"
)]
fn curve_sine<'py>(
    py: Python<'py>,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    sh: f64,
    sv: f64,
    delta_e: f64,
    x: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let k = Curve { b, c, d, e, sh, sv };
    Ok(map1(py, columns([("x", &x)])?, |[x]| {
        k.sine_split(delta_e, x)
    }))
}

/// Cosine form Y(X) = D cos[C arctan{Bx - E(Bx - arctan Bx)}] + S_V, x = X + S_H (4.58), (4.59).
#[pyfunction]
#[allow(
    clippy::too_many_arguments,
    reason = "one argument per keyword of the Python function"
)]
fn curve_cosine<'py>(
    py: Python<'py>,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    sh: f64,
    sv: f64,
    x: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let k = Curve { b, c, d, e, sh, sv };
    Ok(map1(py, columns([("x", &x)])?, |[x]| k.cosine(x)))
}

/// Sine form with the sharpness term H (4.55).
#[pyfunction]
fn curve_sine_sharp<'py>(
    py: Python<'py>,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    h: f64,
    x: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(map1(py, columns([("x", &x)])?, |[x]| {
        curve::sine_sharp(b, c, d, e, h, x)
    }))
}

/// Sine form (4.49) with psatan in place of arctan (section 4.3.1).
#[pyfunction]
fn curve_sine_psatan<'py>(
    py: Python<'py>,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    x: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(map1(py, columns([("x", &x)])?, |[x]| {
        curve::sine_psatan(b, c, d, e, x)
    }))
}

/// Pseudo-arctan (section 4.3.1, below 4.55).
#[pyfunction]
fn psatan<'py>(py: Python<'py>, x: In<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(map1(py, columns([("x", &x)])?, |[x]| curve::psatan(x)))
}

/// Combined-slip weighting function normalised to 1 at x = 0 (4.64), (4.66), (4.67).
#[pyfunction]
fn curve_weighting<'py>(
    py: Python<'py>,
    b: f64,
    c: f64,
    e: f64,
    sh: f64,
    x: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    Ok(map1(py, columns([("x", &x)])?, |[x]| {
        curve::weighting(b, c, e, sh, x)
    }))
}

/// Cornering stiffness against load and camber (4.56).
#[pyfunction]
fn cornering_stiffness<'py>(
    py: Python<'py>,
    p1: f64,
    p2: f64,
    p3: f64,
    fz: In<'py>,
    gamma: In<'py>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let cols = columns([("fz", &fz), ("gamma", &gamma)])?;
    Ok(map1(py, cols, |[fz, g]| {
        curve::cornering_stiffness(p1, p2, p3, fz, g)
    }))
}

/// Forces at wheel lock (4.70)-(4.72): an (N, 2) array of (F_x, F_y).
#[pyfunction]
fn lock_forces<'py>(
    py: Python<'py>,
    fx0_locked: f64,
    alpha: In<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    map_m(py, columns([("alpha", &alpha)])?, |[a]| {
        let (fx, fy) = curve::lock_forces(fx0_locked, a);
        [fx, fy]
    })
}

/// (peak, asymptote, peak_position, slope) of the sine form (4.52), (4.53) inverted.
#[pyfunction]
fn sine_features(b: f64, c: f64, d: f64, e: f64) -> PyResult<(f64, f64, f64, f64)> {
    let f = curve::sine_features(b, c, d, e).map_err(|e| param_error(&e))?;
    Ok((f.peak, f.asymptote, f.peak_position, f.slope))
}

/// (B, C, D, E) of the sine form from its features (4.52), (4.53).
#[pyfunction]
#[pyo3(signature = (peak, asymptote, peak_position, slope, branch = "peaked"))]
fn sine_coefficients(
    peak: f64,
    asymptote: f64,
    peak_position: f64,
    slope: f64,
    branch: &str,
) -> PyResult<(f64, f64, f64, f64)> {
    let f = SineFeatures {
        peak,
        asymptote,
        peak_position,
        slope,
    };
    curve::sine_coefficients(&f, peak_branch(branch)?).map_err(|e| param_error(&e))
}

/// (peak, asymptote, zero_crossing, peak_curvature) of the cosine form (4.62), (4.63) inverted.
#[pyfunction]
fn cosine_features(b: f64, c: f64, d: f64, e: f64) -> PyResult<(f64, f64, f64, f64)> {
    let f = curve::cosine_features(b, c, d, e).map_err(|e| param_error(&e))?;
    Ok((f.peak, f.asymptote, f.zero_crossing, f.peak_curvature))
}

/// (B, C, D, E) of the cosine form from its features (4.62), (4.63).
#[pyfunction]
fn cosine_coefficients(
    peak: f64,
    asymptote: f64,
    zero_crossing: f64,
    peak_curvature: f64,
) -> PyResult<(f64, f64, f64, f64)> {
    let f = CosineFeatures {
        peak,
        asymptote,
        zero_crossing,
        peak_curvature,
    };
    curve::cosine_coefficients(&f).map_err(|e| param_error(&e))
}

/// Register the curve functions and `PEAK_BRANCHES` on `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    for f in [
        wrap_pyfunction!(curve_sine, m)?,
        wrap_pyfunction!(curve_cosine, m)?,
        wrap_pyfunction!(curve_sine_sharp, m)?,
        wrap_pyfunction!(curve_sine_psatan, m)?,
        wrap_pyfunction!(psatan, m)?,
        wrap_pyfunction!(curve_weighting, m)?,
        wrap_pyfunction!(cornering_stiffness, m)?,
        wrap_pyfunction!(lock_forces, m)?,
        wrap_pyfunction!(sine_features, m)?,
        wrap_pyfunction!(sine_coefficients, m)?,
        wrap_pyfunction!(cosine_features, m)?,
        wrap_pyfunction!(cosine_coefficients, m)?,
    ] {
        m.add_function(f)?;
    }
    m.add("PEAK_BRANCHES", PyTuple::new(m.py(), PEAK_BRANCHES)?)?;
    Ok(())
}
