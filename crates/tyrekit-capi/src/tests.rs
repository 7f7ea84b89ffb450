//! The C functions called as C would call them.

use super::*;
use std::ffi::CStr;
use tyrekit_core::mf::{evaluate_batch, Model, Options};
use tyrekit_core::tir::parse_tir;

const MF61: &str = include_str!("../../tyrekit-core/tests/data/tir/MagicFormula61_Parameters.tir");
const MF52: &str = include_str!("../../tyrekit-core/tests/data/tir/MagicFormula52_Parameters.tir");

/// A tyre parsed from `text` through the C function, or the message.
fn parse(text: &str) -> Result<*mut TkTyre, String> {
    let text = CString::new(text).unwrap();
    let mut err = [0 as c_char; 256];
    let tyre = unsafe {
        tk_tyre_parse(
            text.as_ptr(),
            c"test.tir".as_ptr(),
            err.as_mut_ptr(),
            err.len(),
        )
    };
    if tyre.is_null() {
        Err(message(&err))
    } else {
        Ok(tyre)
    }
}

fn message(err: &[c_char]) -> String {
    unsafe { CStr::from_ptr(err.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// A sweep of operating points as seven columns: loads, combined slips, camber, one NaN point.
fn points() -> Vec<Vec<f64>> {
    let n = 40;
    let mut cols = vec![Vec::new(); 7];
    for i in 0..n {
        let s = i as f64 / (n - 1) as f64 * 2.0 - 1.0;
        let row = [
            2000.0 + 150.0 * i as f64,
            0.2 * s,
            0.25 * s * s.abs(),
            0.05 * s,
            if i == 7 { f64::NAN } else { 0.0 },
            if i == 3 { 0.0 } else { 16.7 + s },
            220_000.0 + 10_000.0 * s,
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
    }
    cols
}

/// `tk_steady_state` of `tyre` at `cols`: the status, the rows and the message.
fn steady_state(tyre: *const TkTyre, cols: &[Vec<f64>]) -> (c_int, Vec<f64>, String) {
    let n = cols[0].len();
    let mut out = vec![0.0; n * TK_N_OUTPUTS];
    let mut err = [0 as c_char; 256];
    let status = unsafe {
        tk_steady_state(
            tyre,
            n,
            cols[0].as_ptr(),
            cols[1].as_ptr(),
            cols[2].as_ptr(),
            cols[3].as_ptr(),
            cols[4].as_ptr(),
            cols[5].as_ptr(),
            cols[6].as_ptr(),
            out.as_mut_ptr(),
            err.as_mut_ptr(),
            err.len(),
        )
    };
    (status, out, message(&err))
}

/// The core's `evaluate_batch` at `cols` with `opts`, flattened.
fn core_rows(text: &str, opts: Options, cols: &[Vec<f64>]) -> Vec<f64> {
    core_rows_with(text, &[], opts, cols)
}

/// [`core_rows`] with the parameters `changed` (key, value).
fn core_rows_with(
    text: &str,
    changed: &[(&str, f64)],
    opts: Options,
    cols: &[Vec<f64>],
) -> Vec<f64> {
    let mut params = parse_tir(text, "test.tir").unwrap().params;
    for &(key, value) in changed {
        assert!(params.set(key, value));
    }
    let model = Model::new(params, opts).unwrap();
    let batch = BatchInput {
        fz: &cols[0],
        kappa: &cols[1],
        alpha: &cols[2],
        gamma: &cols[3],
        phit: &cols[4],
        vx: &cols[5],
        p: &cols[6],
        omega: None,
    };
    let mut rows = vec![[0.0; N_OUTPUTS]; cols[0].len()];
    evaluate_batch(&model, &batch, &mut rows).unwrap();
    rows.into_flattened()
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn steady_state_is_the_cores_to_the_last_bit() {
    let tyre = parse(MF61).unwrap();
    let cols = points();
    let (status, out, _) = steady_state(tyre, &cols);
    assert_eq!(status, TK_OK);
    assert!(same_bits(&out, &core_rows(MF61, Options::default(), &cols)));
    assert!(out[7 * TK_N_OUTPUTS..8 * TK_N_OUTPUTS]
        .iter()
        .all(|v| v.is_nan()));
    assert!(out[8 * TK_N_OUTPUTS].is_finite());
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn options_choose_the_cores_options() {
    let tyre = parse(MF61).unwrap();
    let cols = points();
    let book = TkOptions {
        variant: TK_VARIANT_BOOK,
        limits: false,
        ..tk_options_default()
    };
    let mut err = [0 as c_char; 256];
    let set = |o: &TkOptions, err: &mut [c_char]| unsafe {
        tk_tyre_set_options(tyre, o, err.as_mut_ptr(), err.len())
    };
    assert_eq!(set(&book, &mut err), TK_OK);
    assert!(same_bits(
        &steady_state(tyre, &cols).1,
        &core_rows(MF61, Options::book(), &cols)
    ));
    let angle = TkOptions {
        slip_angle: TK_SLIP_ANGLE_ANGLE,
        turn_slip: true,
        ..book
    };
    assert_eq!(set(&angle, &mut err), TK_OK);
    let expected = Options {
        slip_angle: tyrekit_core::mf::SlipAngleInput::Angle,
        turn_slip: true,
        ..Options::book()
    };
    assert!(same_bits(
        &steady_state(tyre, &cols).1,
        &core_rows(MF61, expected, &cols)
    ));
    let bad = TkOptions { camber: 9, ..book };
    assert_eq!(set(&bad, &mut err), TK_ERR_ARGUMENT);
    assert_eq!(
        message(&err),
        "options.camber = 9 is not one of its TK_ constants"
    );
    assert_eq!(
        unsafe { (*tyre).options() },
        angle,
        "a refused change keeps the options"
    );
    assert_eq!(
        unsafe { tk_tyre_set_options(tyre, std::ptr::null(), err.as_mut_ptr(), err.len()) },
        TK_ERR_ARGUMENT
    );
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn each_tk_constant_is_the_cores_choice_at_its_position() {
    use tyrekit_core::mf::{
        CamberInput, Choice, Formulation, PlyConicity, SlipAngleInput, Variant,
    };
    let tyre = parse(MF52).unwrap();
    let chosen = |o: TkOptions| unsafe {
        assert_eq!(
            tk_tyre_set_options(tyre, &o, std::ptr::null_mut(), 0),
            TK_OK
        );
        *(*tyre).model().options()
    };
    let book = TkOptions {
        variant: TK_VARIANT_BOOK,
        ..tk_options_default()
    };
    for (code, variant) in [
        (TK_VARIANT_MF_TYRE, Variant::MfTyre),
        (TK_VARIANT_BOOK, Variant::Book),
    ] {
        assert_eq!(code as usize, variant.position());
        let variant_of = |code| {
            chosen(TkOptions {
                variant: code,
                ..book
            })
            .variant
        };
        assert_eq!(variant_of(code), variant);
    }
    for (code, form) in [
        (TK_SLIP_ANGLE_ANGLE, SlipAngleInput::Angle),
        (TK_SLIP_ANGLE_TANGENT, SlipAngleInput::Tangent), // (4.E3)
    ] {
        assert_eq!(code as usize, 1 + form.position());
        let form_of = |code| {
            chosen(TkOptions {
                slip_angle: code,
                ..book
            })
            .slip_angle
        };
        assert_eq!(form_of(code), form);
    }
    for (code, form) in [
        (TK_CAMBER_ANGLE, CamberInput::Angle),
        (TK_CAMBER_SINE, CamberInput::Sine), // (4.E4)
    ] {
        assert_eq!(code as usize, 1 + form.position());
        assert_eq!(
            chosen(TkOptions {
                camber: code,
                ..book
            })
            .camber,
            form
        );
    }
    for (code, formulation) in [
        (TK_FORMULATION_MF61, Formulation::Mf61),
        (TK_FORMULATION_MF62, Formulation::Mf62),
        (TK_FORMULATION_MF52, Formulation::Mf52),
    ] {
        assert_eq!(code as usize, 1 + formulation.position());
        let formulation_of = |code| {
            chosen(TkOptions {
                formulation: code,
                ..book
            })
            .formulation
        };
        assert_eq!(formulation_of(code), formulation);
    }
    for (code, ply_conicity) in [
        (TK_PLY_CONICITY_FITTED, PlyConicity::AsFitted),
        (TK_PLY_CONICITY_EFFECTIVE, PlyConicity::Effective), // (4.118)-(4.121)
        (
            TK_PLY_CONICITY_EFFECTIVE_MIRRORED,
            PlyConicity::EffectiveMirrored,
        ),
    ] {
        assert_eq!(code as usize, ply_conicity.position());
        let ply_of = |code| {
            chosen(TkOptions {
                ply_conicity: code,
                ..book
            })
            .ply_conicity
        };
        assert_eq!(ply_of(code), ply_conicity);
    }
    let open = chosen(book);
    assert_eq!(
        (open.slip_angle, open.camber, open.formulation),
        (
            SlipAngleInput::Tangent,
            CamberInput::Sine,
            Formulation::Mf52
        ),
        "0 leaves the choice to the variant and the file"
    );
    let mut err = [0 as c_char; 256];
    let past_the_end = [
        TkOptions {
            variant: Variant::ALL.len() as c_int,
            ..book
        },
        TkOptions {
            slip_angle: 1 + SlipAngleInput::ALL.len() as c_int,
            ..book
        },
        TkOptions { camber: -1, ..book },
        TkOptions {
            formulation: 1 + Formulation::ALL.len() as c_int,
            ..book
        },
        TkOptions {
            ply_conicity: PlyConicity::ALL.len() as c_int,
            ..book
        },
    ];
    for o in past_the_end {
        let code = unsafe { tk_tyre_set_options(tyre, &o, err.as_mut_ptr(), err.len()) };
        assert_eq!(code, TK_ERR_ARGUMENT, "{o:?}");
        assert!(message(&err).ends_with("is not one of its TK_ constants"));
    }
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn the_files_formulation_is_the_default() {
    let tyre = parse(MF52).unwrap();
    let cols = points();
    let mf52 = Options {
        formulation: tyrekit_core::mf::Formulation::Mf52,
        ..Options::default()
    };
    assert!(same_bits(
        &steady_state(tyre, &cols).1,
        &core_rows(MF52, mf52, &cols)
    ));
    let mf61 = TkOptions {
        formulation: TK_FORMULATION_MF61,
        ..tk_options_default()
    };
    assert_eq!(
        unsafe { tk_tyre_set_options(tyre, &mf61, std::ptr::null_mut(), 0) },
        TK_OK
    );
    assert!(same_bits(
        &steady_state(tyre, &cols).1,
        &core_rows(MF52, Options::default(), &cols)
    ));
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn parameters_are_read_and_set_by_key() {
    let tyre = parse(MF61).unwrap();
    let mut err = [0 as c_char; 256];
    let mut value = 0.0;
    let get = |key: &CStr, value: &mut f64, err: &mut [c_char]| unsafe {
        tk_param_get(tyre, key.as_ptr(), value, err.as_mut_ptr(), err.len())
    };
    assert_eq!(get(c"fnomin", &mut value, &mut err), TK_OK);
    assert_eq!(value, 6752.0);
    assert_eq!(
        unsafe { tk_param_set(tyre, c"LMUY".as_ptr(), 0.5, std::ptr::null_mut(), 0) },
        TK_OK
    );
    assert_eq!(get(c"LMUY", &mut value, &mut err), TK_OK);
    assert_eq!(value, 0.5);
    let cols = points();
    let changed = core_rows_with(MF61, &[("LMUY", 0.5)], Options::default(), &cols);
    assert!(same_bits(&steady_state(tyre, &cols).1, &changed));

    assert_eq!(get(c"NOT_A_KEY", &mut value, &mut err), TK_ERR_PARAMETER);
    assert_eq!(message(&err), "unknown parameter \"NOT_A_KEY\"");
    let set = unsafe { tk_param_set(tyre, c"FNOMIN".as_ptr(), 0.0, err.as_mut_ptr(), err.len()) };
    assert_eq!(set, TK_ERR_PARAMETER);
    assert_eq!(
        message(&err),
        "invalid parameters: FNOMIN = 0: must be positive"
    );
    assert_eq!(get(c"FNOMIN", &mut value, &mut err), TK_OK);
    assert_eq!(
        value, 6752.0,
        "a refused value leaves the parameter as it was"
    );
    assert_eq!(
        unsafe {
            tk_param_get(
                tyre,
                c"FNOMIN".as_ptr(),
                std::ptr::null_mut(),
                err.as_mut_ptr(),
                err.len(),
            )
        },
        TK_ERR_ARGUMENT
    );
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn a_missing_or_broken_file_gives_null_and_a_message() {
    let mut err = [0 as c_char; 256];
    let path = c"/nonexistent/tyre.tir";
    let tyre = unsafe { tk_tyre_open(path.as_ptr(), err.as_mut_ptr(), err.len()) };
    assert!(tyre.is_null());
    let msg = message(&err);
    assert!(
        msg.starts_with("/nonexistent/tyre.tir: ") && msg.contains("No such file"),
        "{msg}"
    );
    let broken = parse("[MODEL]\nFNOMIN = x\n").unwrap_err();
    assert!(broken.starts_with("test.tir:2: FNOMIN: "), "{broken}");
    let null = unsafe { tk_tyre_open(std::ptr::null(), err.as_mut_ptr(), err.len()) };
    assert!(null.is_null());
    assert_eq!(message(&err), "path is NULL");
    assert!(unsafe { tk_tyre_open(path.as_ptr(), std::ptr::null_mut(), 0) }.is_null());
    unsafe { tk_tyre_free(std::ptr::null_mut()) };
}

#[test]
fn bad_arguments_are_errors_not_crashes() {
    let cols = points();
    let (status, _, msg) = steady_state(std::ptr::null(), &cols);
    assert_eq!((status, msg.as_str()), (TK_ERR_ARGUMENT, "tyre is NULL"));
    let tyre = parse(MF61).unwrap();
    let mut err = [0 as c_char; 64];
    let mut out = [0.0; TK_N_OUTPUTS];
    let null = std::ptr::null();
    let x = [0.0];
    let status = unsafe {
        tk_steady_state(
            tyre,
            1,
            x.as_ptr(),
            x.as_ptr(),
            null,
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            out.as_mut_ptr(),
            err.as_mut_ptr(),
            err.len(),
        )
    };
    assert_eq!(
        (status, message(&err).as_str()),
        (TK_ERR_ARGUMENT, "alpha is NULL")
    );
    let none = unsafe {
        tk_steady_state(
            tyre,
            0,
            null,
            null,
            null,
            null,
            null,
            null,
            null,
            std::ptr::null_mut(),
            err.as_mut_ptr(),
            err.len(),
        )
    };
    assert_eq!(none, TK_OK);
    let huge = unsafe {
        tk_steady_state(
            tyre,
            usize::MAX / 8,
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            x.as_ptr(),
            out.as_mut_ptr(),
            err.as_mut_ptr(),
            err.len(),
        )
    };
    assert_eq!(huge, TK_ERR_ARGUMENT);
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn one_tyre_is_evaluated_by_several_threads_at_once() {
    let tyre = parse(MF61).unwrap();
    let cols = points();
    let serial = steady_state(tyre, &cols).1;
    let shared = tyre as usize; // a `*const` is not Send; the address is, and the tyre is Sync
    let results: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                let cols = &cols;
                scope.spawn(move || {
                    (0..50)
                        .map(|_| steady_state(shared as *const TkTyre, cols).1)
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(results.len(), 200);
    assert!(results.iter().all(|r| same_bits(r, &serial)));
    unsafe { tk_tyre_free(tyre) };
}

#[test]
fn tk_tyre_is_send_and_sync() {
    fn shareable<T: Send + Sync>() {}
    shareable::<TkTyre>();
}

#[test]
fn output_names_and_units_are_the_cores() {
    let name = |i| {
        unsafe { CStr::from_ptr(tk_output_name(i)) }
            .to_str()
            .unwrap()
    };
    let unit = |i| {
        unsafe { CStr::from_ptr(tk_output_unit(i)) }
            .to_str()
            .unwrap()
    };
    assert_eq!((name(0), unit(0)), ("fx", "N"));
    assert_eq!((name(TK_N_OUTPUTS - 1), unit(5)), ("kxk", "N m"));
    assert!(tk_output_name(TK_N_OUTPUTS).is_null() && tk_output_unit(usize::MAX).is_null());
    assert_eq!(
        unsafe { CStr::from_ptr(tk_version()) }.to_str(),
        Ok(env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn a_panic_inside_a_c_function_becomes_tk_err_internal() {
    let mut err = [0 as c_char; 256];
    let code = unsafe { status(err.as_mut_ptr(), err.len(), || panic!("deliberate")) };
    assert_eq!(code, TK_ERR_INTERNAL);
    assert!(message(&err).contains("deliberate"));
    let tyre = unsafe { new_tyre(err.as_mut_ptr(), err.len(), || panic!("in open")) };
    assert!(tyre.is_null() && message(&err).contains("in open"));
}
