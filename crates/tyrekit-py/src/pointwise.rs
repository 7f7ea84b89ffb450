//! What the bindings of curve.rs, similarity.rs and overturning.rs share: input columns of one length, a function
//! mapped over their points with the GIL released (into a 1-D or an (N, M) array), and the Python exceptions of a
//! core parameter error and of an option string not accepted.

use crate::contiguous;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use tyrekit_core::curve::ParamError;
use tyrekit_core::mf::OptionError;

/// The Python exception for a core parameter error.
pub(crate) fn param_error(e: &ParamError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The Python exception for an option string not among `valid`.
pub(crate) fn bad(option: &'static str, value: &str, valid: &'static [&'static str]) -> PyErr {
    crate::option_error(&OptionError::new(option, value, valid))
}

pub(crate) type In<'py> = PyReadonlyArray1<'py, f64>;

/// The slices of `K` named arrays, which must have one length.
pub(crate) fn columns<'a, const K: usize>(
    arrays: [(&str, &'a In<'_>); K],
) -> PyResult<[&'a [f64]; K]> {
    let mut out: [&[f64]; K] = [&[]; K];
    for (i, (name, a)) in arrays.iter().enumerate() {
        out[i] = contiguous(name, a)?;
        if out[i].len() != out[0].len() {
            return Err(PyValueError::new_err(format!(
                "input {name} has {} points, {} has {}",
                out[i].len(),
                arrays[0].0,
                out[0].len()
            )));
        }
    }
    Ok(out)
}

/// f at every point of the columns, with the GIL released; a 1-D array.
pub(crate) fn map1<'py, const K: usize>(
    py: Python<'py>,
    cols: [&[f64]; K],
    f: impl Fn([f64; K]) -> f64 + Send + Sync,
) -> Bound<'py, PyArray1<f64>> {
    let n = cols.first().map_or(0, |c| c.len());
    let out: Vec<f64> = py.detach(|| (0..n).map(|i| f(cols.map(|c| c[i]))).collect());
    out.into_pyarray(py)
}

/// f at every point of the columns, with the GIL released; an (N, M) array.
pub(crate) fn map_m<'py, const K: usize, const M: usize>(
    py: Python<'py>,
    cols: [&[f64]; K],
    f: impl Fn([f64; K]) -> [f64; M] + Send + Sync,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = cols.first().map_or(0, |c| c.len());
    let flat: Vec<f64> = py.detach(|| (0..n).flat_map(|i| f(cols.map(|c| c[i]))).collect());
    let table = Array2::from_shape_vec((n, M), flat)
        .map_err(|e| PyValueError::new_err(format!("output shape: {e}")))?;
    Ok(table.into_pyarray(py))
}
