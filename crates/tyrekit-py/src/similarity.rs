//! Bindings of the similarity method of Pacejka (2012), section 4.2 (`tyrekit_core::similarity`), used by
//! `tyrekit.similarity`.
//!
//! Same rules as lib.rs: arrays in, arrays out (contiguous float64 1-D arrays of one length, broadcast by the
//! Python layer), batches evaluated with the GIL released, core errors mapped in [`param_error`], option strings
//! mapped in [`similarity_options`], no panics.

use crate::pointwise::{bad, columns, map1, map_m, param_error, In};
use crate::{model_of, options_for, OptionFields, PyTyre};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use tyrekit_core::curve::Curve;
use tyrekit_core::similarity::exercises::{exercise_4_1, exercise_4_2};
use tyrekit_core::similarity::{
    Condition, CurveReference, LateralArgument, MfReference, MomentTerms, Options as SimOptions,
    Reference, SigmaAbscissa, Similarity, SlipQuantities, Table41,
};

/// Accepted values of `lateral_argument`.
const LATERAL_ARGUMENTS: &[&str] = &["angle", "tangent"];
/// Accepted values of `slip` (the slip quantities of 4.27).
const SLIP_QUANTITIES: &[&str] = &["theoretical", "practical"];
/// Accepted values of `abscissa` (how F_xo of kappa is read against sigma, 4.30 / 4.30a).
const SIGMA_ABSCISSAE: &[&str] = &["mirror", "inverse", "direct"];

/// The one mapping from option strings to similarity [`SimOptions`].
fn similarity_options(
    lateral: &str,
    slip: &str,
    abscissa: &str,
    lock_eps: f64,
    n: f64,
) -> PyResult<SimOptions> {
    let lateral_argument = match lateral {
        "angle" => LateralArgument::Angle,
        "tangent" => LateralArgument::Tangent,
        other => return Err(bad("lateral_argument", other, LATERAL_ARGUMENTS)),
    };
    let abscissa = match abscissa {
        "mirror" => SigmaAbscissa::Mirror,
        "inverse" => SigmaAbscissa::Inverse,
        "direct" => SigmaAbscissa::Direct,
        other => return Err(bad("abscissa", other, SIGMA_ABSCISSAE)),
    };
    let slip = match slip {
        "theoretical" => SlipQuantities::Theoretical { lock_eps, abscissa },
        "practical" => SlipQuantities::Practical,
        other => return Err(bad("slip", other, SLIP_QUANTITIES)),
    };
    Ok(SimOptions {
        lateral_argument,
        slip,
        n,
    })
}

/// The reference of a similarity model: the Magic Formula curves of Pacejka (2012), section 4.2, or an MF tyre.
#[derive(Debug, Clone)]
enum Model {
    Curves(Box<Similarity<CurveReference>>),
    Mf(Box<Similarity<MfReference>>),
}

/// Run `$body` with `$m` bound to the `Similarity<_>` of either reference.
macro_rules! with_model {
    ($self:expr, $m:ident => $body:expr) => {
        match &$self.inner {
            Model::Curves($m) => $body,
            Model::Mf($m) => $body,
        }
    };
}

/// One value per axis (x, y, z), e.g. the B or D factors of the curves of section 4.2.
type Triple = (f64, f64, f64);
/// What `exercise_4_1` returns: the model, part 1 (F_z, mu, gamma, F_x), part 2 (F_z, mu, gamma), part 2 slip
/// angles.
type Exercise41 = (PySimilarity, (f64, f64, f64, f64), Triple, [f64; 4]);
/// What `exercise_4_2` returns: the model, (B, C, D, E) of F_xo, F_yo, M_zo, part 2 loads, part 3 load, part 3
/// slip angles.
type Exercise42 = (PySimilarity, [[f64; 4]; 3], [f64; 3], f64, [f64; 2]);

/// A similarity model (section 4.2); use `tyrekit.similarity.Similarity`, which wraps this.
#[pyclass(name = "Similarity", module = "tyrekit._core", frozen)]
struct PySimilarity {
    inner: Model,
}

#[pymethods]
impl PySimilarity {
    /// The reference curves (4.6)-(4.14), (4.20) of Pacejka (2012) from Table 4.1 values (`c` = c_1 .. c_11).
    #[staticmethod]
    #[pyo3(signature = (fz0, a0, b, r_e, cy, ey, cz, ez, cx, ex, mu_y0, mu_x0, c, lateral_argument, slip,
                        abscissa, lock_eps, n))]
    #[allow(
        clippy::too_many_arguments,
        reason = "one argument per keyword of the Python function"
    )]
    fn table_4_1(
        fz0: f64,
        a0: f64,
        b: f64,
        r_e: f64,
        cy: f64,
        ey: f64,
        cz: f64,
        ez: f64,
        cx: f64,
        ex: f64,
        mu_y0: f64,
        mu_x0: f64,
        c: [f64; 11],
        lateral_argument: &str,
        slip: &str,
        abscissa: &str,
        lock_eps: f64,
        n: f64,
    ) -> PyResult<PySimilarity> {
        let opts = similarity_options(lateral_argument, slip, abscissa, lock_eps, n)?;
        let t = Table41 {
            fz0,
            a0,
            b,
            r_e,
            cy,
            ey,
            cz,
            ez,
            cx,
            ex,
            mu_y0,
            mu_x0,
            c,
        };
        let tyre = t.tyre().map_err(|e| param_error(&e))?;
        let model = Similarity::new(tyre, t.moment_terms(), opts).map_err(|e| param_error(&e))?;
        Ok(PySimilarity {
            inner: Model::Curves(Box::new(model)),
        })
    }

    /// An MF tyre evaluated with `options` (a `tyrekit.Options`) as the reference at FNOMIN and speed `vx`
    /// [m/s], with the aligning-torque terms of (4.32).
    #[staticmethod]
    #[pyo3(signature = (tyre, vx, options, c7, c9, c10, c11, a0, b, lateral_argument, slip, abscissa, lock_eps,
                        n))]
    #[allow(
        clippy::too_many_arguments,
        reason = "one argument per keyword of the Python function"
    )]
    fn mf(
        tyre: PyRef<'_, PyTyre>,
        vx: f64,
        options: OptionFields,
        c7: f64,
        c9: f64,
        c10: f64,
        c11: f64,
        a0: f64,
        b: f64,
        lateral_argument: &str,
        slip: &str,
        abscissa: &str,
        lock_eps: f64,
        n: f64,
    ) -> PyResult<PySimilarity> {
        let opts = similarity_options(lateral_argument, slip, abscissa, lock_eps, n)?;
        let model = model_of(&tyre.inner, options_for(&tyre.inner, &options)?)?;
        let reference = MfReference::new(model, vx).map_err(|e| param_error(&e))?;
        let terms = MomentTerms {
            c7,
            c9,
            c10,
            c11,
            a0,
            b,
        };
        let model = Similarity::new(reference, terms, opts).map_err(|e| param_error(&e))?;
        Ok(PySimilarity {
            inner: Model::Mf(Box::new(model)),
        })
    }

    /// Exercise 4.1's model and data: (model, part 1 (F_z, mu, gamma, F_x), part 2 (F_z, mu, gamma), part 2
    /// slip angles [rad]).
    #[staticmethod]
    fn exercise_4_1() -> PyResult<Exercise41> {
        let x = exercise_4_1().map_err(|e| param_error(&e))?;
        Ok((
            PySimilarity {
                inner: Model::Curves(Box::new(x.model)),
            },
            (x.part1.fz, x.part1.mu_y, x.part1.gamma, x.part1_fx),
            (x.part2.fz, x.part2.mu_y, x.part2.gamma),
            x.part2_alphas,
        ))
    }

    /// Exercise 4.2's model and data: (model, ((B, C, D, E) of F_xo, F_yo, M_zo), part 2 loads [N], part 3 load
    /// [N], part 3 slip angles [rad]).
    #[staticmethod]
    fn exercise_4_2() -> PyResult<Exercise42> {
        let x = exercise_4_2().map_err(|e| param_error(&e))?;
        let bcde = |k: &Curve| [k.b, k.c, k.d, k.e];
        Ok((
            PySimilarity {
                inner: Model::Curves(Box::new(x.model)),
            },
            [bcde(&x.fx), bcde(&x.fy), bcde(&x.mz)],
            x.loads,
            x.combined_load,
            x.combined_alphas,
        ))
    }

    /// "curves" (the Magic Formula curves of section 4.2) or "mf" (an MF tyre).
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner {
            Model::Curves(_) => "curves",
            Model::Mf(_) => "mf",
        }
    }

    /// (F_zo [N], mu_xo [-], mu_yo [-]) of the reference.
    #[getter]
    fn nominal(&self) -> (f64, f64, f64) {
        with_model!(self, m => (m.reference().fz0(), m.reference().mu_x0(), m.reference().mu_y0()))
    }

    /// (c_7, c_9, c_10, c_11, a_o, b) of the aligning-torque terms.
    #[getter]
    fn terms(&self) -> (f64, f64, f64, f64, f64, f64) {
        let t = with_model!(self, m => *m.terms());
        (t.c7, t.c9, t.c10, t.c11, t.a0, t.b)
    }

    /// ((B_xo, B_yo, B_zo), (D_xo, D_yo, D_zo)) of the curves of section 4.2 (4.7), (4.8), (4.11), (4.12); None
    /// for an MF reference.
    fn curve_factors(&self) -> Option<(Triple, Triple)> {
        match &self.inner {
            Model::Curves(m) => Some((
                m.reference().stiffness_factors(),
                m.reference().peak_factors(),
            )),
            Model::Mf(_) => None,
        }
    }

    /// The reference curves and laws: `quantity` one of "fx0", "fy0", "mz0" (of slip `x`), "c_f_kappa",
    /// "c_f_alpha", "c_m_alpha", "c_f_gamma", "c_m_gamma", "trail" (of load `x`).
    fn reference<'py>(
        &self,
        py: Python<'py>,
        quantity: &str,
        x: In<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let cols = columns([("x", &x)])?;
        with_model!(self, m => {
            let r = m.reference();
            let f: fn(&_, f64) -> f64 = match quantity {
                "fx0" => |r: &_, x| Reference::fx0(r, x),
                "fy0" => |r: &_, x| Reference::fy0(r, x),
                "mz0" => |r: &_, x| Reference::mz0(r, x),
                "c_f_kappa" => |r: &_, x| Reference::c_f_kappa(r, x),
                "c_f_alpha" => |r: &_, x| Reference::c_f_alpha(r, x),
                "c_m_alpha" => |r: &_, x| Reference::c_m_alpha(r, x),
                "c_f_gamma" => |r: &_, x| Reference::c_f_gamma(r, x),
                "c_m_gamma" => |r: &_, x| Reference::c_m_gamma(r, x),
                "trail" => |r: &_, x| Reference::c_m_alpha(r, x) / Reference::c_f_alpha(r, x),
                other => return Err(bad("quantity", other, REFERENCE_QUANTITIES)),
            };
            Ok(map1(py, cols, |[x]| f(r, x)))
        })
    }

    /// F_x at pure longitudinal slip (4.21), (4.22) [N].
    fn fx_pure<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu_x: In<'py>,
        mu_y: In<'py>,
        gamma: In<'py>,
        kappa: In<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let cols = columns([
            ("fz", &fz),
            ("mu_x", &mu_x),
            ("mu_y", &mu_y),
            ("gamma", &gamma),
            ("kappa", &kappa),
        ])?;
        with_model!(self, m => Ok(map1(py, cols, |[fz, mu_x, mu_y, gamma, k]| {
            m.fx_pure(&Condition { fz, mu_x, mu_y, gamma }, k)
        })))
    }

    /// F_y at pure side slip with camber (4.23), (4.24) [N].
    fn fy_pure<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu_x: In<'py>,
        mu_y: In<'py>,
        gamma: In<'py>,
        alpha: In<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let cols = columns([
            ("fz", &fz),
            ("mu_x", &mu_x),
            ("mu_y", &mu_y),
            ("gamma", &gamma),
            ("alpha", &alpha),
        ])?;
        with_model!(self, m => Ok(map1(py, cols, |[fz, mu_x, mu_y, gamma, a]| {
            m.fy_pure(&Condition { fz, mu_x, mu_y, gamma }, a)
        })))
    }

    /// M_z at pure side slip with camber (4.25), (4.26) [N m].
    fn mz_pure<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu_x: In<'py>,
        mu_y: In<'py>,
        gamma: In<'py>,
        alpha: In<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let cols = columns([
            ("fz", &fz),
            ("mu_x", &mu_x),
            ("mu_y", &mu_y),
            ("gamma", &gamma),
            ("alpha", &alpha),
        ])?;
        with_model!(self, m => Ok(map1(py, cols, |[fz, mu_x, mu_y, gamma, a]| {
            m.mz_pure(&Condition { fz, mu_x, mu_y, gamma }, a)
        })))
    }

    /// Combined slip (4.27)-(4.40): an (N, 3) array of (F_x [N], F_y [N], M_z [N m]).
    #[allow(
        clippy::too_many_arguments,
        reason = "one argument per keyword of the Python function"
    )]
    fn combined<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu_x: In<'py>,
        mu_y: In<'py>,
        gamma: In<'py>,
        kappa: In<'py>,
        alpha: In<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let cols = columns([
            ("fz", &fz),
            ("mu_x", &mu_x),
            ("mu_y", &mu_y),
            ("gamma", &gamma),
            ("kappa", &kappa),
            ("alpha", &alpha),
        ])?;
        with_model!(self, m => map_m(py, cols, |[fz, mu_x, mu_y, gamma, k, a]| {
            let f = m.combined(&Condition { fz, mu_x, mu_y, gamma }, k, a);
            [f.fx, f.fy, f.mz]
        }))
    }

    /// F_x as input (4.41)-(4.48): an (N, 2) array of (F_y [N], M_z [N m]); friction `mu` for both directions.
    fn fx_input<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu: In<'py>,
        gamma: In<'py>,
        fx: In<'py>,
        alpha: In<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let cols = columns([
            ("fz", &fz),
            ("mu", &mu),
            ("gamma", &gamma),
            ("fx", &fx),
            ("alpha", &alpha),
        ])?;
        with_model!(self, m => map_m(py, cols, |[fz, mu, gamma, fx, a]| {
            let c = Condition { fz, mu_x: mu, mu_y: mu, gamma };
            [m.fy_fx_input(&c, fx, a), m.mz_fx_input(&c, fx, a)]
        }))
    }

    /// Cornering stiffness under a longitudinal force (4.42), (4.42a) [N/rad].
    fn fx_input_cornering_stiffness<'py>(
        &self,
        py: Python<'py>,
        fz: In<'py>,
        mu: In<'py>,
        fx: In<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let cols = columns([("fz", &fz), ("mu", &mu), ("fx", &fx)])?;
        with_model!(self, m => Ok(map1(py, cols, |[fz, mu, fx]| m.fx_input_cornering_stiffness(fz, mu, fx))))
    }

    fn __repr__(&self) -> String {
        let (fz0, mu_x0, mu_y0) = self.nominal();
        format!(
            "Similarity(kind={:?}, F_zo={fz0}, mu_xo={mu_x0}, mu_yo={mu_y0})",
            self.kind()
        )
    }
}

/// Accepted values of the `quantity` of [`PySimilarity::reference`].
const REFERENCE_QUANTITIES: &[&str] = &[
    "fx0",
    "fy0",
    "mz0",
    "c_f_kappa",
    "c_f_alpha",
    "c_m_alpha",
    "c_f_gamma",
    "c_m_gamma",
    "trail",
];

/// Register the class `Similarity`, its option tuples and `TABLE_4_1` on `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PySimilarity>()?;
    m.add("LATERAL_ARGUMENTS", PyTuple::new(py, LATERAL_ARGUMENTS)?)?;
    m.add("SLIP_QUANTITIES", PyTuple::new(py, SLIP_QUANTITIES)?)?;
    m.add("SIGMA_ABSCISSAE", PyTuple::new(py, SIGMA_ABSCISSAE)?)?;
    m.add(
        "REFERENCE_QUANTITIES",
        PyTuple::new(py, REFERENCE_QUANTITIES)?,
    )?;
    let t = Table41::default();
    let table = PyDict::new(py);
    for (key, value) in [
        ("fz0", t.fz0),
        ("a0", t.a0),
        ("b", t.b),
        ("r_e", t.r_e),
        ("cy", t.cy),
        ("ey", t.ey),
        ("cz", t.cz),
        ("ez", t.ez),
        ("cx", t.cx),
        ("ex", t.ex),
        ("mu_y0", t.mu_y0),
        ("mu_x0", t.mu_x0),
    ] {
        table.set_item(key, value)?;
    }
    table.set_item("c", t.c.to_vec())?;
    m.add("TABLE_4_1", table)?;
    Ok(())
}
