//! PyO3 bindings of tyrekit-core, imported as `tyrekit._core`.
//!
//! Thin on purpose: arrays in, arrays out. Every core error is turned into a Python exception in one
//! place ([`tir_error`], [`eval_error`]), a `tyrekit.Options` is turned into core [`Options`] in one place
//! ([`parse_options`]), and nothing here panics across the boundary.

use numpy::{
    BorrowError, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyKeyError, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt, PyTuple};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};
use tyrekit_core::mf::ply_conicity::{straight_ahead, Corner, StraightRunning};
use tyrekit_core::mf::{
    evaluate_columns, evaluate_variants, BatchInput, CamberInput, Choice, Choices, EvalError,
    Formulation, Input, Model, OptionError, Options, Outputs, PlyConicity, SlipAngleInput, Variant,
    N_OUTPUTS, OUTPUT_NAMES, OUTPUT_UNITS,
};
use tyrekit_core::params::PARAMS;
use tyrekit_core::tir::{parse_tir, parse_tir_bytes, write_tir, TirError as CoreTirError};
use tyrekit_core::tyre::{FileFormat, Tyre};
use tyrekit_core::units::UnitKind;

mod curve;
mod overturning;
mod pointwise;
mod similarity;

pyo3::create_exception!(
    tyrekit,
    TirError,
    PyValueError,
    "A tyre property file that cannot be read; attributes `file`, `line` (1-based or None) and `key` (or None)."
);

/// Fewest points per thread when `evaluate` chooses the number of threads (a thread costs some 20 us to start,
/// a point about 1 us).
const POINTS_PER_THREAD: usize = 2_000;

/// The Python exception for a core reader error, with `file`, `line`, `key` set.
fn tir_error(py: Python<'_>, e: &CoreTirError) -> PyErr {
    let err = TirError::new_err(e.to_string());
    let value = err.value(py);
    let attrs = value
        .setattr("file", e.file.as_str())
        .and_then(|_| value.setattr("line", e.line))
        .and_then(|_| value.setattr("key", e.key.as_deref()))
        .and_then(|_| value.setattr("message", e.message.as_str()));
    match attrs {
        Ok(()) => err,
        Err(setattr_failed) => setattr_failed,
    }
}

/// The Python exception for a core evaluation error: ValueError naming the parameters or the input.
fn eval_error(e: &EvalError) -> PyErr {
    match e {
        EvalError::InvalidParameters(_)
        | EvalError::UnknownOutput { .. }
        | EvalError::LengthMismatch { .. } => PyValueError::new_err(e.to_string()),
    }
}

/// OSError (FileNotFoundError, PermissionError, ... by errno) naming the file.
fn io_error(path: &Path, e: &std::io::Error) -> PyErr {
    let file = path.display().to_string();
    match e.raw_os_error() {
        Some(errno) => {
            let text = e.to_string();
            let strerror = text.split(" (os error").next().unwrap_or(&text).to_owned();
            PyOSError::new_err((errno, strerror, file))
        }
        None => PyOSError::new_err(format!("{file}: {e}")),
    }
}

/// The fields of a `tyrekit.Options` (python/tyrekit/options.py), read by attribute name.
#[derive(FromPyObject)]
pub(crate) struct OptionFields {
    variant: String,
    slip_angle: Option<String>,
    camber: Option<String>,
    limits: bool,
    turn_slip: bool,
    formulation: Option<String>,
    ply_conicity: Option<String>,
    threads: Option<usize>,
}

/// The one mapping from a `tyrekit.Options` to core [`Options`]: each name parsed by the core, the choices left
/// None resolved by [`Options::resolve`] (`formulation` from `file_formulation`, the property file's own). Err
/// names the field, the value and the valid names.
fn parse_options(
    fields: &OptionFields,
    file_formulation: Formulation,
) -> Result<Options, OptionError> {
    let choices = Choices {
        variant: Variant::parse(&fields.variant)?,
        slip_angle: choice(fields.slip_angle.as_deref())?,
        camber: choice(fields.camber.as_deref())?,
        limits: fields.limits,
        turn_slip: fields.turn_slip,
        formulation: choice(fields.formulation.as_deref())?,
        ply_conicity: choice(fields.ply_conicity.as_deref())?,
    };
    Ok(Options::resolve(&choices, file_formulation))
}

/// The choice named `name`, or None for None.
fn choice<C: Choice>(name: Option<&str>) -> Result<Option<C>, OptionError> {
    name.map(C::parse).transpose()
}

/// The Python exception for an option's name not among its valid ones.
fn option_error(e: &OptionError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// [`Model::new`] for `tyre` with `opts`, errors as Python exceptions.
pub(crate) fn model_of(tyre: &Tyre, opts: Options) -> PyResult<Model> {
    Model::new(tyre.params.clone(), opts).map_err(|e| eval_error(&e))
}

/// [`parse_options`] for `tyre` (its own formulation by default), errors as Python exceptions.
pub(crate) fn options_for(tyre: &Tyre, fields: &OptionFields) -> PyResult<Options> {
    parse_options(fields, Formulation::of(tyre.format)).map_err(|e| option_error(&e))
}

/// The options of the straight-running figures and the tyre pull: MF-Tyre forms without limit checks, the
/// file's own formulation.
fn straight_running_options(tyre: &Tyre) -> Options {
    Options {
        limits: false,
        formulation: Formulation::of(tyre.format),
        ..Options::default()
    }
}

/// The data of a 1-D float64 array, or ValueError if it is not contiguous.
fn contiguous<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| {
        PyValueError::new_err(format!("input {name} must be a contiguous float64 array"))
    })
}

/// The positions in OUTPUT_NAMES of the outputs named (default all, in order); ValueError naming an unknown one
/// and listing the valid ones.
fn output_positions(outputs: Option<Vec<String>>) -> PyResult<Vec<usize>> {
    match outputs {
        None => Ok((0..N_OUTPUTS).collect()),
        Some(names) => names
            .iter()
            .map(|name| Outputs::index_of(name).map_err(|e| PyValueError::new_err(e.to_string())))
            .collect(),
    }
}

/// The input columns of a batch, borrowed from the arrays; ValueError if one is not contiguous.
struct Columns<'py> {
    fz: PyReadonlyArray1<'py, f64>,
    kappa: PyReadonlyArray1<'py, f64>,
    alpha: PyReadonlyArray1<'py, f64>,
    gamma: PyReadonlyArray1<'py, f64>,
    phit: PyReadonlyArray1<'py, f64>,
    vx: PyReadonlyArray1<'py, f64>,
    p: PyReadonlyArray1<'py, f64>,
    omega: Option<PyReadonlyArray1<'py, f64>>,
}

impl Columns<'_> {
    fn batch(&self) -> PyResult<BatchInput<'_>> {
        Ok(BatchInput {
            fz: contiguous("fz", &self.fz)?,
            kappa: contiguous("kappa", &self.kappa)?,
            alpha: contiguous("alpha", &self.alpha)?,
            gamma: contiguous("gamma", &self.gamma)?,
            phit: contiguous("phit", &self.phit)?,
            vx: contiguous("vx", &self.vx)?,
            p: contiguous("p", &self.p)?,
            omega: match &self.omega {
                Some(w) => Some(contiguous("omega", w)?),
                None => None,
            },
        })
    }
}

/// The threads of a batch of `n` points: the option's, or all cores for a large batch.
fn threads_for(threads: Option<usize>, n: usize) -> usize {
    threads.unwrap_or_else(|| match n / POINTS_PER_THREAD {
        0 | 1 => 1, // asking the system for its cores costs more than a small batch
        most => std::thread::available_parallelism()
            .map_or(1, |c| c.get())
            .min(most),
    })
}

/// Levenshtein distance, for suggesting parameter names.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != *cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

/// KeyError for an unknown parameter name, listing up to three close names.
fn unknown_parameter(name: &str) -> PyErr {
    let upper = name.to_ascii_uppercase();
    let mut close: Vec<(usize, &str)> = PARAMS
        .iter()
        .map(|p| (edit_distance(&upper, p.name), p.name))
        .filter(|(d, _)| *d <= 2)
        .collect();
    close.sort();
    let names: Vec<&str> = close.iter().take(3).map(|(_, n)| *n).collect();
    if names.is_empty() {
        PyKeyError::new_err(format!("unknown parameter {name:?}"))
    } else {
        PyKeyError::new_err(format!(
            "unknown parameter {name:?}; close names: {}",
            names.join(", ")
        ))
    }
}

fn format_name(format: FileFormat) -> &'static str {
    match format {
        FileFormat::Mf61 => "mf61",
        FileFormat::Mf62 => "mf62",
        FileFormat::Mf52 => "mf52",
        FileFormat::Mf50 => "mf50",
        FileFormat::Pac2002 => "pac2002",
    }
}

fn unit_name(unit: UnitKind) -> &'static str {
    match unit {
        UnitKind::None => "-",
        UnitKind::Length => "m",
        UnitKind::Force => "N",
        UnitKind::Stiffness => "N/m",
        UnitKind::Damping => "N s/m",
        UnitKind::TorsionalStiffness => "N m/rad",
        UnitKind::Pressure => "Pa",
        UnitKind::Speed => "m/s",
        UnitKind::Angle => "rad",
        UnitKind::Mass => "kg",
        UnitKind::Inertia => "kg m^2",
        UnitKind::Acceleration => "m/s^2",
        UnitKind::Time => "s",
        UnitKind::Frequency => "Hz",
        UnitKind::InvLength => "1/m",
        UnitKind::InvLength2 => "1/m^2",
    }
}

/// The model last built for a tyre: the `tyrekit.Options` object it was built with, those options, the threads
/// they ask for.
struct Cached {
    fields: Py<PyAny>,
    options: Options,
    threads: Option<usize>,
    model: Arc<Model>,
}

/// A loaded tyre property file (use `tyrekit.Tyre`, which wraps this).
#[pyclass(name = "Tyre", module = "tyrekit._core")]
struct PyTyre {
    inner: Tyre,
    /// The model of the last evaluation, reused while the options and the parameters stay the same.
    model: Mutex<Option<Cached>>,
}

impl From<Tyre> for PyTyre {
    fn from(inner: Tyre) -> PyTyre {
        PyTyre {
            inner,
            model: Mutex::new(None),
        }
    }
}

impl PyTyre {
    /// The model for the `tyrekit.Options` `fields` and the threads they ask for: the last one built when these
    /// are the options it was built with (the same object, or equal options), else a new one. The lock is never
    /// held while Python runs.
    fn model_for(&self, fields: &Bound<'_, PyAny>) -> PyResult<(Arc<Model>, Option<usize>)> {
        let last = |hit: &dyn Fn(&Cached) -> bool| {
            let cache = self.model.lock().unwrap_or_else(PoisonError::into_inner);
            cache
                .as_ref()
                .filter(|c| hit(c))
                .map(|c| (Arc::clone(&c.model), c.threads))
        };
        if let Some(found) = last(&|c| c.fields.is(fields)) {
            return Ok(found);
        }
        let read: OptionFields = fields.extract()?;
        let options = options_for(&self.inner, &read)?;
        if let Some(found) = last(&|c| c.options == options && c.threads == read.threads) {
            return Ok(found);
        }
        let model = Arc::new(model_of(&self.inner, options)?);
        *self.model.lock().unwrap_or_else(PoisonError::into_inner) = Some(Cached {
            fields: fields.clone().unbind(),
            options,
            threads: read.threads,
            model: Arc::clone(&model),
        });
        Ok((model, read.threads))
    }
}

#[pymethods]
impl PyTyre {
    /// Read the property file at `path`. OSError if it cannot be read (FileNotFoundError, IsADirectoryError,
    /// PermissionError, ... by errno), TirError if it cannot be parsed.
    #[staticmethod]
    fn from_path(py: Python<'_>, path: PathBuf) -> PyResult<PyTyre> {
        let bytes = std::fs::read(&path).map_err(|e| io_error(&path, &e))?;
        parse_tir_bytes(&bytes, &path.display().to_string())
            .map(PyTyre::from)
            .map_err(|e| tir_error(py, &e))
    }

    /// Parse property-file text; `source` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_text(py: Python<'_>, text: &str, source: &str) -> PyResult<PyTyre> {
        parse_tir(text, source)
            .map(PyTyre::from)
            .map_err(|e| tir_error(py, &e))
    }

    /// A tyre with every parameter at its table default.
    #[staticmethod]
    fn defaults() -> PyTyre {
        PyTyre::from(Tyre::from_params(Default::default()))
    }

    /// The value of parameter `name` (case-insensitive) in SI units; KeyError if unknown.
    fn get(&self, name: &str) -> PyResult<f64> {
        self.inner
            .params
            .get(name)
            .ok_or_else(|| unknown_parameter(name))
    }

    /// Set parameter `name` (case-insensitive) in SI units; KeyError if unknown.
    fn set(&mut self, name: &str, value: f64) -> PyResult<()> {
        *self.model.get_mut().unwrap_or_else(PoisonError::into_inner) = None;
        if self.inner.params.set(name, value) {
            Ok(())
        } else {
            Err(unknown_parameter(name))
        }
    }

    /// Names of the parameters the file lacked, which took their table default.
    #[getter]
    fn defaulted(&self) -> Vec<&'static str> {
        self.inner.defaulted.clone()
    }

    /// Keys of the parameters the file itself gave.
    #[getter]
    fn given(&self) -> Vec<&'static str> {
        self.inner.given.clone()
    }

    /// Non-fatal findings of the reader, each naming its line.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }

    /// Magic Formula version of the file: "mf61", "mf62", "mf52", "mf50" or "pac2002".
    #[getter]
    fn format(&self) -> &'static str {
        format_name(self.inner.format)
    }

    /// The value of a text-valued key such as TYRESIDE, without quotes, or None.
    fn text(&self, key: &str) -> Option<String> {
        self.inner.text(key).map(str::to_owned)
    }

    /// The property-file text of this tyre; ValueError naming the key of a value a file cannot hold.
    fn to_tir_string(&self) -> PyResult<String> {
        write_tir(&self.inner).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Write the property file to `path` (nothing is written if ValueError names a value a file cannot hold).
    fn write_tir(&self, path: PathBuf) -> PyResult<()> {
        let text = write_tir(&self.inner)
            .map_err(|e| PyValueError::new_err(format!("{}: {e}", path.display())))?;
        std::fs::write(&path, text).map_err(|e| io_error(&path, &e))
    }

    /// Evaluate the steady-state model at N points given as contiguous float64 1-D arrays of equal length, or of
    /// one value for every point (SI units, ISO-W axes), with `options` (a `tyrekit.Options`): the outputs named
    /// in `outputs` (default all, in OUTPUT_NAMES order), each worked out with only what it needs, as a (k, N)
    /// C-contiguous float64 array whose row j is output `outputs[j]`: `out` where given (a writeable one of that
    /// shape, sharing no memory with the inputs), else a new one.
    #[pyo3(signature = (fz, kappa, alpha, gamma, phit, vx, p, omega, options, outputs = None, out = None))]
    #[allow(
        clippy::too_many_arguments,
        reason = "one argument per input column of the batch, the options and the outputs"
    )]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        fz: PyReadonlyArray1<'py, f64>,
        kappa: PyReadonlyArray1<'py, f64>,
        alpha: PyReadonlyArray1<'py, f64>,
        gamma: PyReadonlyArray1<'py, f64>,
        phit: PyReadonlyArray1<'py, f64>,
        vx: PyReadonlyArray1<'py, f64>,
        p: PyReadonlyArray1<'py, f64>,
        omega: Option<PyReadonlyArray1<'py, f64>>,
        options: &Bound<'py, PyAny>,
        outputs: Option<Vec<String>>,
        out: Option<Bound<'py, PyArray2<f64>>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let columns = output_positions(outputs)?;
        let (model, threads) = self.model_for(options)?;
        let arrays = Columns {
            fz,
            kappa,
            alpha,
            gamma,
            phit,
            vx,
            p,
            omega,
        };
        let batch = arrays.batch()?;
        let n = batch.points();
        let threads = threads_for(threads, n);
        let shape = [columns.len(), n];
        let table = match out {
            Some(table) if table.shape() != shape => {
                return Err(PyValueError::new_err(format!(
                    "out has shape {:?}, the outputs asked for at these points need {shape:?}",
                    table.shape()
                )))
            }
            Some(table) => table,
            // numpy's allocation: large arrays get huge pages (docs/simd.md#speed)
            None => PyArray2::<f64>::zeros(py, shape, false),
        };
        let mut view = table.try_readwrite().map_err(|e| {
            PyValueError::new_err(match e {
                BorrowError::NotWriteable => "out is read-only",
                // the inputs are borrowed for reading: an out that overlaps one is refused here
                _ => "out shares memory with an input, or another call is writing it",
            })
        })?;
        let values = view
            .as_slice_mut()
            .map_err(|_| PyValueError::new_err("out is not C-contiguous"))?;
        py.detach(|| evaluate_columns(&model, &batch, &columns, values, threads))
            .map_err(|e| eval_error(&e))?;
        Ok(table)
    }

    /// One point of plain numbers (Python floats or ints), without arrays: the outputs named in `outputs`
    /// (default all, in OUTPUT_NAMES order) as a (k,) float64 array; `vx`, `p` default (None) to the file's
    /// LONGVL and INFLPRES, `omega` to the estimate. None when an input is not a plain number (an array, a numpy
    /// scalar, ...), for the caller to take the way of arrays.
    #[pyo3(signature = (fz, kappa, alpha, gamma, phit, vx, p, omega, options, outputs = None))]
    #[allow(
        clippy::too_many_arguments,
        reason = "one argument per input of the point, the options and the outputs"
    )]
    fn evaluate_point<'py>(
        &self,
        py: Python<'py>,
        fz: &Bound<'py, PyAny>,
        kappa: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        gamma: &Bound<'py, PyAny>,
        phit: &Bound<'py, PyAny>,
        vx: &Bound<'py, PyAny>,
        p: &Bound<'py, PyAny>,
        omega: &Bound<'py, PyAny>,
        options: &Bound<'py, PyAny>,
        outputs: Option<Vec<String>>,
    ) -> PyResult<Option<Bound<'py, PyArray1<f64>>>> {
        let number = |x: &Bound<'py, PyAny>| -> PyResult<Option<f64>> {
            if x.is_exact_instance_of::<PyFloat>() || x.is_exact_instance_of::<PyInt>() {
                x.extract().map(Some)
            } else {
                Ok(None)
            }
        };
        let or_default = |x: &Bound<'py, PyAny>, default: f64| {
            if x.is_none() {
                Ok(Some(default))
            } else {
                number(x)
            }
        };
        let params = &self.inner.params;
        let (
            Some(fz),
            Some(kappa),
            Some(alpha),
            Some(gamma),
            Some(phit),
            Some(vx),
            Some(p),
            Some(omega),
        ) = (
            number(fz)?,
            number(kappa)?,
            number(alpha)?,
            number(gamma)?,
            number(phit)?,
            or_default(vx, params.LONGVL)?,
            or_default(p, params.INFLPRES)?,
            if omega.is_none() {
                Some(None)
            } else {
                number(omega)?.map(Some)
            },
        )
        else {
            return Ok(None);
        };
        let (model, _) = self.model_for(options)?;
        let input = Input {
            fz,
            kappa,
            alpha,
            gamma,
            phit,
            vx,
            p,
            omega,
        };
        Ok(Some(match outputs {
            None => PyArray1::from_slice(py, &model.evaluate(&input).to_array()),
            Some(names) => {
                let columns = output_positions(Some(names))?;
                let out = model
                    .evaluate_outputs(&input, Outputs::from_indices(&columns))
                    .to_array();
                let values: Vec<f64> = columns.iter().map(|&c| out[c]).collect();
                PyArray1::from_slice(py, &values)
            }
        }))
    }

    /// The outputs named in `outputs` (default all) at N points, as `evaluate` gives them, for each of P variants
    /// of the tyre: variant v has the parameters `names` (case-insensitive) at `values[v]` (a (P, m) float64
    /// array) and the others as they are. Returns a (P, k, N) float64 array; the variants and their points are
    /// split over the threads together. KeyError for an unknown parameter name, ValueError for a variant whose
    /// parameters the equations cannot use.
    #[pyo3(signature = (names, values, fz, kappa, alpha, gamma, phit, vx, p, omega, options, outputs = None))]
    #[allow(
        clippy::too_many_arguments,
        reason = "the variants, one argument per input column of the batch, the options and the outputs"
    )]
    fn evaluate_variants<'py>(
        &self,
        py: Python<'py>,
        names: Vec<String>,
        values: PyReadonlyArray2<'py, f64>,
        fz: PyReadonlyArray1<'py, f64>,
        kappa: PyReadonlyArray1<'py, f64>,
        alpha: PyReadonlyArray1<'py, f64>,
        gamma: PyReadonlyArray1<'py, f64>,
        phit: PyReadonlyArray1<'py, f64>,
        vx: PyReadonlyArray1<'py, f64>,
        p: PyReadonlyArray1<'py, f64>,
        omega: Option<PyReadonlyArray1<'py, f64>>,
        options: &Bound<'py, PyAny>,
        outputs: Option<Vec<String>>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let columns = output_positions(outputs)?;
        let (model, threads) = self.model_for(options)?;
        let values = values.as_array();
        if values.ncols() != names.len() {
            return Err(PyValueError::new_err(format!(
                "values has {} columns for {} parameter names",
                values.ncols(),
                names.len()
            )));
        }
        let models = values
            .rows()
            .into_iter()
            .map(|row| {
                let mut params = model.params().clone();
                for (name, &value) in names.iter().zip(row) {
                    if !params.set(name, value) {
                        return Err(unknown_parameter(name));
                    }
                }
                Model::new(params, *model.options()).map_err(|e| eval_error(&e))
            })
            .collect::<PyResult<Vec<Model>>>()?;
        let arrays = Columns {
            fz,
            kappa,
            alpha,
            gamma,
            phit,
            vx,
            p,
            omega,
        };
        let batch = arrays.batch()?;
        let n = batch.points();
        let threads = threads_for(threads, n * models.len());
        let table = PyArray3::<f64>::zeros(py, [models.len(), columns.len(), n], false);
        let mut view = table.readwrite();
        let out = view.as_slice_mut()?;
        py.detach(|| evaluate_variants(&models, &batch, &columns, out, threads))
            .map_err(|e| eval_error(&e))?;
        Ok(table)
    }

    /// Stiffnesses, offsets and equivalent ply-steer slip angle and conicity camber at load `fz` [N], pressure
    /// `p` [Pa] and speed `vx` [m/s] (section 4.3.4, docs/errata.md#ply-conicity), MF-Tyre forms without
    /// limit checks.
    fn straight_running<'py>(
        &self,
        py: Python<'py>,
        fz: f64,
        p: f64,
        vx: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let model = model_of(&self.inner, straight_running_options(&self.inner))?;
        straight_running_dict(py, &model.straight_running(fz, p, vx))
    }

    fn __repr__(&self) -> String {
        format!(
            "Tyre(format={:?}, FNOMIN={})",
            format_name(self.inner.format),
            self.inner.params.FNOMIN
        )
    }
}

/// Check a `tyrekit.Options` as `evaluate` reads it, without a tyre (ValueError naming the field, the value
/// and the valid ones).
#[pyfunction]
fn check_options(options: OptionFields) -> PyResult<()> {
    parse_options(&options, Formulation::default())
        .map(|_| ())
        .map_err(|e| option_error(&e))
}

/// The straight-running figures of section 4.3.4 as a dict (see `Model::straight_running`).
fn straight_running_dict<'py>(
    py: Python<'py>,
    s: &StraightRunning,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let k = &s.stiffnesses;
    for (key, value) in [
        ("alpha_ply", s.equivalent.alpha_ply),
        ("gamma_con", s.equivalent.gamma_con),
        ("delta_alpha0", s.offsets.delta_alpha0),
        ("mzr0", s.offsets.mzr0),
        ("delta0", k.delta0(&s.offsets)),
        ("c_f_alpha", k.c_f_alpha),
        ("c_f_gamma", k.c_f_gamma),
        ("c_m_alpha", k.c_m_alpha),
        ("c_m_gamma", k.c_m_gamma),
    ] {
        d.set_item(key, value)?;
    }
    Ok(d)
}

/// Straight-ahead balance of a two-axle vehicle (section 4.3.4, tyre pull): each wheel is (tyre, mirrored, fz).
/// Returns (steering_torque [N m], steer_angle [rad], slip_angle [rad]).
#[pyfunction]
fn tyre_pull(
    front_left: (PyRef<'_, PyTyre>, bool, f64),
    front_right: (PyRef<'_, PyTyre>, bool, f64),
    rear_left: (PyRef<'_, PyTyre>, bool, f64),
    rear_right: (PyRef<'_, PyTyre>, bool, f64),
) -> PyResult<(f64, f64, f64)> {
    let wheels = [&front_left, &front_right, &rear_left, &rear_right];
    let models = wheels
        .iter()
        .map(|(t, _, _)| model_of(&t.inner, straight_running_options(&t.inner)))
        .collect::<PyResult<Vec<Model>>>()?;
    let corner = |i: usize| Corner {
        model: &models[i],
        mirrored: wheels[i].1,
        fz: wheels[i].2,
    };
    let pull = straight_ahead([corner(0), corner(1)], [corner(2), corner(3)]);
    Ok((pull.steering_torque, pull.steer_angle, pull.slip_angle))
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PyTyre>()?;
    m.add_function(wrap_pyfunction!(check_options, m)?)?;
    m.add_function(wrap_pyfunction!(tyre_pull, m)?)?;
    m.add("TirError", py.get_type::<TirError>())?;
    m.add("OUTPUT_NAMES", PyTuple::new(py, OUTPUT_NAMES)?)?;
    m.add("OUTPUT_UNITS", PyTuple::new(py, OUTPUT_UNITS)?)?;
    let forces = (0..N_OUTPUTS)
        .filter(|&i| Outputs::FORCES.contains(Outputs::at(i)))
        .map(|i| OUTPUT_NAMES[i])
        .collect::<Vec<_>>();
    m.add("FORCES", PyTuple::new(py, forces)?)?;
    m.add("VARIANTS", PyTuple::new(py, Variant::NAMES)?)?;
    m.add(
        "SLIP_ANGLE_INPUTS",
        PyTuple::new(py, SlipAngleInput::NAMES)?,
    )?;
    m.add("CAMBER_INPUTS", PyTuple::new(py, CamberInput::NAMES)?)?;
    m.add("FORMULATIONS", PyTuple::new(py, Formulation::NAMES)?)?;
    m.add("PLY_CONICITY", PyTuple::new(py, PlyConicity::NAMES)?)?;
    let rows = PARAMS
        .iter()
        .map(|r| {
            (
                r.name,
                r.section,
                r.default,
                unit_name(r.unit),
                r.used,
                r.meaning,
            )
                .into_pyobject(py)
        })
        .collect::<PyResult<Vec<_>>>()?;
    m.add("PARAMETERS", PyTuple::new(py, rows)?)?;
    curve::register(m)?;
    similarity::register(m)?;
    overturning::register(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fields of `tyrekit.Options()`.
    fn defaults() -> OptionFields {
        OptionFields {
            variant: "mf-tyre".to_owned(),
            slip_angle: None,
            camber: None,
            limits: true,
            turn_slip: false,
            formulation: None,
            ply_conicity: None,
            threads: None,
        }
    }

    fn some(s: &str) -> Option<String> {
        Some(s.to_owned())
    }

    #[test]
    fn option_fields_map_to_core_options() {
        let f61 = Formulation::Mf61;
        assert_eq!(
            parse_options(&defaults(), f61).ok(),
            Some(Options::default())
        );
        let book = OptionFields {
            variant: "book".to_owned(),
            ..defaults()
        };
        assert_eq!(
            parse_options(&book, f61).ok(),
            Some(Options {
                limits: true,
                ..Options::book()
            })
        );
        let tan = OptionFields {
            slip_angle: some("tangent"),
            camber: some("sine"),
            limits: false,
            ..defaults()
        };
        assert_eq!(
            parse_options(&tan, f61)
                .ok()
                .map(|o| (o.variant, o.slip_angle, o.camber, o.limits)),
            Some((
                Variant::MfTyre,
                SlipAngleInput::Tangent,
                CamberInput::Sine,
                false
            ))
        );
        let turn_slip = OptionFields {
            turn_slip: true,
            ..defaults()
        };
        assert_eq!(
            parse_options(&turn_slip, Formulation::Mf52)
                .ok()
                .map(|o| (o.formulation, o.turn_slip)),
            Some((Formulation::Mf52, true))
        );
        let chosen = OptionFields {
            formulation: some("mf62"),
            ply_conicity: some("effective-mirrored"),
            ..defaults()
        };
        assert_eq!(
            parse_options(&chosen, Formulation::Mf52)
                .ok()
                .map(|o| (o.formulation, o.ply_conicity)),
            Some((Formulation::Mf62, PlyConicity::EffectiveMirrored))
        );
        let bad = [
            OptionFields {
                variant: "tno".to_owned(),
                ..defaults()
            },
            OptionFields {
                slip_angle: some("tan"),
                ..defaults()
            },
            OptionFields {
                camber: some("sin"),
                ..defaults()
            },
            OptionFields {
                formulation: some("mf6"),
                ..defaults()
            },
            OptionFields {
                ply_conicity: some("mirrored"),
                ..defaults()
            },
        ];
        for fields in bad {
            assert!(parse_options(&fields, f61).is_err());
        }
    }

    #[test]
    fn edit_distance_counts_single_edits() {
        assert_eq!(edit_distance("PCY1", "PCY1"), 0);
        assert_eq!(edit_distance("PCY11", "PCY1"), 1);
        assert_eq!(edit_distance("PYC1", "PCY1"), 2);
        assert_eq!(edit_distance("", "ABC"), 3);
    }
}
