//! The `.tir` reader and writer on the public property files in `tests/data/tir` and on malformed text.

use std::path::{Path, PathBuf};
use tyrekit_core::tir::{parse_tir, parse_tir_bytes, read_tir, write_tir, TirError};
use tyrekit_core::tyre::{Entry, FileFormat, Table, Tyre};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/tir")
        .join(name)
}

fn read(name: &str) -> Tyre {
    read_tir(&data(name)).unwrap_or_else(|e| panic!("{e}"))
}

const FILES: &[(&str, FileFormat)] = &[
    ("FSAE_Defaults.tir", FileFormat::Mf61),
    ("MagicFormula52_Parameters.tir", FileFormat::Mf52),
    ("MagicFormula61_Parameters.tir", FileFormat::Mf61),
    ("MagicFormula62_Parameters.tir", FileFormat::Mf62),
    ("Model_Unstable.tir", FileFormat::Mf61),
    ("PacejkaBook_App3_205_60R15.tir", FileFormat::Mf61),
    ("PacejkaBook_Defaults.tir", FileFormat::Mf61),
    ("chrono_335_65R22_5_G275MSA_60psi.tir", FileFormat::Mf50),
    ("chrono_CityBus_Pac02Tire.tir", FileFormat::Pac2002),
    ("chrono_HMMWV_pacejka.tir", FileFormat::Pac2002),
    ("chrono_Sedan_Pac02Tire.tir", FileFormat::Pac2002),
    ("chrono_mf_185_80R14.tir", FileFormat::Pac2002),
    ("teimorbit_mf61.tir", FileFormat::Mf61),
    ("teimorbit_pac2002.tir", FileFormat::Pac2002),
];

/// A small well-formed MF 6.1 file around `body`.
fn file(body: &str) -> String {
    format!("[MDI_HEADER]\nFILE_TYPE = 'tir'\n[MODEL]\nFITTYP = 61\n{body}")
}

fn error(text: &str) -> TirError {
    match parse_tir(text, "t.tir") {
        Err(e) => e,
        Ok(_) => panic!("no error for {text:?}"),
    }
}

fn assert_error(text: &str, line: Option<usize>, key: Option<&str>) -> TirError {
    let e = error(text);
    assert_eq!(
        (e.file.as_str(), e.line, e.key.as_deref()),
        ("t.tir", line, key),
        "{e}"
    );
    e
}

#[test]
fn every_file_loads_with_its_format_and_without_warnings() {
    for &(name, format) in FILES {
        let tyre = read(name);
        assert_eq!(tyre.format, format, "{name}");
        assert!(tyre.warnings.is_empty(), "{name}: {:?}", tyre.warnings);
    }
}

#[test]
fn mf61_values_match_the_file_text() {
    let t = read("MagicFormula61_Parameters.tir");
    let p = &t.params;
    assert_eq!(
        (p.PCX1, p.FNOMIN, p.MASS, p.UNLOADED_RADIUS),
        (1.457908, 6752.0, 10.0, 0.393581)
    );
    assert_eq!(
        (p.LONGVL, p.Q_FZ2, p.Q_FCX, p.FITTYP),
        (16.6, 29.19464, -0.13, 61.0)
    );
    assert_eq!(t.text("MASS"), Some("kg"));
    assert_eq!(t.text_in("units", "mass"), Some("kg"));
    assert_eq!(
        (t.text("TYRESIDE"), t.text("property_file_format")),
        (Some("RIGHT"), Some("USER"))
    );
    assert_eq!(t.text("FITTYP"), None);
}

#[test]
fn full_mf6_files_default_nothing_and_mf52_only_what_its_format_defines() {
    for name in [
        "MagicFormula61_Parameters.tir",
        "MagicFormula62_Parameters.tir",
        "FSAE_Defaults.tir",
    ] {
        assert_eq!(read(name).defaulted, Vec::<&str>::new(), "{name}");
    }
    // MF 5.2 files have no Q_A1/Q_A2 contact-length coefficients; the MF 6 additions are not reported.
    assert_eq!(
        read("MagicFormula52_Parameters.tir").defaulted,
        ["Q_A1", "Q_A2"]
    );
    let sedan = read("chrono_Sedan_Pac02Tire.tir");
    assert!(sedan.defaulted.contains(&"RBX1") && !sedan.defaulted.contains(&"FITTYP"));
}

#[test]
fn vendor_keys_texts_and_tables_are_kept() {
    let bus = read("chrono_CityBus_Pac02Tire.tir");
    let ip = bus.unknown.iter().find(|e| e.key == "IP").expect("IP kept");
    assert_eq!(
        (ip.section.as_str(), ip.value.as_str()),
        ("TIRE_CONDITIONS", "800000")
    );
    assert!(bus
        .unknown
        .iter()
        .any(|e| e.key == "LKG" && e.section == "SCALING_COEFFICIENTS"));
    assert_eq!(
        (bus.text("CONTACT_MODEL"), bus.text("PRESSURE")),
        (Some("DEFAULT"), Some("pascal"))
    );
    let gy = read("chrono_335_65R22_5_G275MSA_60psi.tir");
    assert_eq!(
        (
            gy.text("CONSTRUCTION"),
            gy.text("TEST_NUMBER"),
            gy.text("FE_METHOD")
        ),
        (Some("0L5001"), Some(""), Some("YES"))
    );
    let sections: Vec<_> = gy.tables.iter().map(|t| t.section.as_str()).collect();
    assert_eq!(
        sections,
        [
            "SHAPE",
            "DEFLECTION_LOAD_CURVE",
            "BOTTOMING_CURVE",
            "DEFLECTION_LOAD_CURVE"
        ]
    );
    assert_eq!(
        gy.tables[2].lines,
        [
            "{pen         fz}",
            "0.00000       0.0",
            "0.10546       0.0",
            "0.30546  563080.0"
        ]
    );
}

#[test]
fn teimorbit_sub_blocks_and_tables_are_kept_and_written_back() {
    let t = read("teimorbit_pac2002.tir");
    let comments = &t.tables[0];
    assert_eq!(
        (comments.section.as_str(), comments.block.as_deref()),
        ("MDI_HEADER", Some("COMMENTS"))
    );
    assert_eq!(comments.lines.len(), 6);
    assert_eq!(comments.lines[0], "{comment_string}");
    assert_eq!(
        comments.lines[4],
        "'A comment line may hold = and $ signs: FNOMIN = 4500 $ not a key'"
    );
    assert_eq!(t.params.FNOMIN, 4500.0, "the quoted row sets nothing");
    let sections: Vec<_> = t.tables.iter().map(|t| t.section.as_str()).collect();
    assert_eq!(sections, ["MDI_HEADER", "SHAPE", "DEFLECTION_LOAD_CURVE"]);
    assert_eq!(t.text("FILE_FORMAT"), Some("ASCII"));
    let text = write_tir(&t).unwrap();
    assert!(
        text.contains("[MDI_HEADER]\r\nFILE_VERSION             = 3 ")
            && text.contains("'ASCII'\r\n(COMMENTS)\r\n{comment_string}\r\n'Tire "),
        "{text}"
    );
    assert_eq!(parse_tir(&text, "again").unwrap().tables, t.tables);
}

#[test]
fn sub_blocks_keep_their_place_among_a_sections_tables() {
    let body = "[ODD]\n{a b}\n1 2\nNOTE = 'x'\n(EMPTY)\n(SUB)\n{c}\n'q = 1'\nAFTER = 2\n3\n";
    let t = parse_tir(&file(body), "t").unwrap();
    let blocks: Vec<_> = t.tables.iter().map(|t| t.block.as_deref()).collect();
    assert_eq!(blocks, [None, Some("EMPTY"), Some("SUB")]);
    assert_eq!(t.tables[2].lines, ["{c}", "'q = 1'", "3"]);
    assert_eq!(
        t.unknown
            .iter()
            .find(|e| e.key == "AFTER")
            .map(|e| e.section.as_str()),
        Some("ODD")
    );
    let again = parse_tir(&write_tir(&t).unwrap(), "again").unwrap();
    assert_eq!(again.tables, t.tables);
    assert_same(&t, &again, "sub-blocks");
    assert_error("(COMMENTS)\n[MODEL]\nFITTYP = 61\n", Some(1), None);
    assert_error(&file("[MODEL]\n'quoted row'\n"), Some(6), None);
}

#[test]
fn files_of_other_tyre_models_are_refused_naming_their_format() {
    let e = read_tir(&data("other/harty_like_motorcycle_user.tir")).unwrap_err();
    assert_eq!(
        (e.line, e.key.as_deref()),
        (Some(19), Some("PROPERTY_FILE_FORMAT")),
        "{e}"
    );
    assert!(
        e.message
            .starts_with("'USER' without FITTYP is a tyre model tyrekit does not read"),
        "{e}"
    );
    // A Magic Formula file with PROPERTY_FILE_FORMAT 'USER' and a bad FITTYP line gets the FITTYP error.
    let e = assert_error(
        "[MODEL]\nPROPERTY_FILE_FORMAT = 'USER'\nFITTYP = '61'\n",
        Some(3),
        Some("FITTYP"),
    );
    assert!(e.message.contains("quoted value"), "{e}");
}

#[test]
fn lf_cr_and_crlf_versions_read_the_same() {
    let text = std::fs::read_to_string(data("MagicFormula61_Parameters.tir")).unwrap();
    let lf = text.replace("\r\n", "\n");
    let cr = lf.replace('\n', "\r");
    let crlf = parse_tir(&text, "crlf").unwrap();
    for variant in [lf.as_str(), cr.as_str(), lf.trim_end()] {
        let tyre = parse_tir(variant, "crlf").unwrap();
        assert_eq!(tyre, crlf);
    }
}

/// Entries in a fixed order: the writer puts sections in table order, not file order (the order of tables
/// of one section is kept).
fn sorted(entries: &[Entry]) -> Vec<&Entry> {
    let mut sorted: Vec<_> = entries.iter().collect();
    sorted.sort_by(|a, b| (&a.section, &a.key).cmp(&(&b.section, &b.key)));
    sorted
}

fn assert_same(a: &Tyre, b: &Tyre, what: &str) {
    assert_eq!(a.params, b.params, "{what}: params");
    assert_eq!(a.defaulted, b.defaulted, "{what}: defaulted");
    assert_eq!(sorted(&a.texts), sorted(&b.texts), "{what}: texts");
    assert_eq!(sorted(&a.unknown), sorted(&b.unknown), "{what}: unknown");
    let tables = |t: &Tyre| {
        let mut tables = t.tables.clone();
        tables.sort_by(|a, b| a.section.cmp(&b.section));
        tables
    };
    assert_eq!(tables(a), tables(b), "{what}: tables");
    assert_eq!(
        (a.format, a.units),
        (b.format, b.units),
        "{what}: format, units"
    );
}

#[test]
fn write_then_read_gives_back_every_file() {
    for &(name, _) in FILES {
        let tyre = read(name);
        let text = write_tir(&tyre).unwrap();
        let again = parse_tir(&text, name).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_same(&tyre, &again, name);
        assert!(again.warnings.is_empty(), "{name}: {:?}", again.warnings);
        assert_eq!(write_tir(&again).unwrap(), text, "{name}: second write");
    }
}

#[test]
fn written_text_suits_crlf_line_readers() {
    let text = write_tir(&read("MagicFormula61_Parameters.tir")).unwrap();
    assert!(text.starts_with("[MDI_HEADER]\r\n") && text.ends_with("\r\n"));
    assert!(!text.replace("\r\n", "").contains(['\r', '\n']));
    assert!(
        text.split("\r\n")
            .all(|l| l.is_empty() || !l.trim().is_empty()),
        "whitespace-only line"
    );
    let units = text.find("[UNITS]").unwrap();
    assert!(
        units < text.find("[INERTIA]").unwrap(),
        "MFeval takes the first MASS as the unit"
    );
    assert!(text.contains("PCX1                     = 1.457908"));
    assert!(text.contains("TYRESIDE                 = 'RIGHT'"));
}

#[test]
fn a_defaulted_parameter_is_not_written_and_stays_defaulted() {
    let mut tyre = read("MagicFormula52_Parameters.tir");
    assert!(!write_tir(&tyre).unwrap().contains("Q_A1"));
    tyre.params.Q_A2 = 0.25;
    let again = parse_tir(&write_tir(&tyre).unwrap(), "changed").unwrap();
    assert_eq!(
        (again.params.Q_A2, again.defaulted.as_slice()),
        (0.25, ["Q_A1"].as_slice())
    );
}

#[test]
fn from_params_writes_a_complete_file() {
    let tyre = Tyre::from_params(tyrekit_core::Params::default());
    let again = parse_tir(&write_tir(&tyre).unwrap(), "defaults").unwrap();
    assert_eq!(
        (&again.params, again.defaulted.len(), again.format),
        (&tyre.params, 0, FileFormat::Mf61)
    );
    assert_eq!(
        (again.text("FILE_TYPE"), again.text("LENGTH")),
        (Some("tir"), Some("meter"))
    );
}

#[test]
fn values_a_file_cannot_hold_are_write_errors_naming_the_key() {
    let mut tyre = read("MagicFormula61_Parameters.tir");
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        tyre.params.PCX1 = value;
        let e = write_tir(&tyre).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("PCX1"), "{e}");
        assert!(e.message.contains("not a finite number"), "{e}");
    }
    // 1e306 m is 1e309 mm: finite in SI, infinite in the file's units.
    let mut mm = parse_tir(NON_SI, "mm.tir").unwrap();
    mm.params.UNLOADED_RADIUS = 1e306;
    let e = write_tir(&mm).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("UNLOADED_RADIUS"), "{e}");
    assert!(e.message.contains("overflows in the file's units"), "{e}");
    mm.params.UNLOADED_RADIUS = 1e300;
    let again = parse_tir(&write_tir(&mm).unwrap(), "again").unwrap();
    assert_eq!(again.params.UNLOADED_RADIUS, 1e300);
}

#[test]
fn text_the_reader_would_refuse_is_never_written() {
    let mut tyre = read("MagicFormula61_Parameters.tir");
    tyre.texts[0].value = "it's".to_string();
    let e = write_tir(&tyre).unwrap_err();
    assert!(e.message.contains("the reader would refuse"), "{e}");
    let mut tyre = read("MagicFormula61_Parameters.tir");
    tyre.unknown.push(Entry {
        section: "MODEL".to_string(),
        key: "BAD KEY".to_string(),
        value: "1".to_string(),
    });
    assert!(write_tir(&tyre).is_err());
    let mut tyre = read("MagicFormula61_Parameters.tir");
    tyre.tables.push(Table {
        section: "NOT_A_TABLE".to_string(),
        block: None,
        lines: vec!["1 2".to_string()],
    });
    let e = write_tir(&tyre).unwrap_err();
    assert!(e.message.contains("'1 2'"), "{e}");
}

const NON_SI: &str =
    "[MDI_HEADER]\r\nFILE_TYPE = 'tir'\r\nFILE_FORMAT = 'ASCII'\r\n[UNITS]\r\nLENGTH = 'mm'\r\nFORCE = 'kN'\r\n\
ANGLE = 'deg'\r\nMASS = 'gram'\r\nTIME = 'ms'\r\n[MODEL]\r\nFITTYP = 61\r\nLONGVL = 16.7\r\n\
[DIMENSION]\r\nUNLOADED_RADIUS = 313.5\r\n[OPERATING_CONDITIONS]\r\nNOMPRES = 0.00022\r\n[INERTIA]\r\nMASS = 9300\r\n\
[VERTICAL]\r\nFNOMIN = 4\r\nVERTICAL_STIFFNESS = 0.2\r\nQ_CAM1 = 2\r\n[SLIP_ANGLE_RANGE]\r\nALPMAX = 90\r\n\
[LONGITUDINAL_COEFFICIENTS]\r\nPCX1 = 1.65\r\n[SHAPE]\r\n{radial width}\r\n 1.0 0.0\r\n";

#[test]
fn non_si_units_convert_to_si_and_write_back_in_file_units() {
    let t = parse_tir(NON_SI, "mm.tir").unwrap();
    let p = &t.params;
    assert_eq!(
        (p.UNLOADED_RADIUS, p.FNOMIN, p.MASS),
        (313.5 * 1e-3, 4000.0, 9.3)
    );
    assert!((p.UNLOADED_RADIUS - 0.3135).abs() < 1e-15);
    assert!(
        (p.VERTICAL_STIFFNESS - 200_000.0).abs() < 1e-9,
        "kN/mm to N/m: {}",
        p.VERTICAL_STIFFNESS
    );
    assert!(
        (p.NOMPRES - 220_000.0).abs() < 1e-9,
        "kN/mm^2 to Pa: {}",
        p.NOMPRES
    );
    assert!((p.LONGVL - 16.7).abs() < 1e-12, "mm/ms is m/s");
    assert!((p.Q_CAM1 - 2000.0).abs() < 1e-9, "1/mm to 1/m");
    assert!((p.ALPMAX - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert_eq!(p.PCX1, 1.65);
    let text = write_tir(&t).unwrap();
    assert!(
        text.contains("UNLOADED_RADIUS          = 313.5 ")
            && text.contains("LENGTH                   = 'mm'"),
        "{text}"
    );
    assert!(
        text.contains("FNOMIN                   = 4 ")
            && text.contains("ALPMAX                   = 90 "),
        "{text}"
    );
    assert_same(&t, &parse_tir(&text, "again").unwrap(), "mm/kN/deg");
}

#[test]
fn pressure_unit_overrides_force_per_area() {
    let t = parse_tir(
        &file("[UNITS]\nPRESSURE = 'bar'\n[OPERATING_CONDITIONS]\nINFLPRES = 2.5\n"),
        "t",
    )
    .unwrap();
    assert_eq!(t.params.INFLPRES, 2.5e5);
}

#[test]
fn duplicate_keys_last_wins_with_a_warning_naming_both_lines() {
    let t = parse_tir(
        &file("[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.1\npcx1 = 1.2\n"),
        "t.tir",
    )
    .unwrap();
    assert_eq!(t.params.PCX1, 1.2);
    assert_eq!(
        t.warnings,
        ["t.tir:7: PCX1: also given on line 6; this line wins"]
    );
}

#[test]
fn empty_value_keeps_the_default_reports_it_and_warns() {
    for body in [
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 =   $ no value\n",
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = ",
    ] {
        let t = parse_tir(&file(body), "t.tir").unwrap();
        assert_eq!(t.params.PCX1, 1.65);
        assert!(t.defaulted.contains(&"PCX1"));
        assert_eq!(
            t.warnings,
            ["t.tir:6: PCX1: empty value ignored, the default is used"]
        );
    }
}

#[test]
fn tolerant_spellings_are_read() {
    let body = "[longitudinal_coefficients]   $ lower case\n\tpcx1\t=\t3.\t$tab\n  PDX1 = .5 ! note\n\
                PDX2 = -0.0000e+000\nPKX1 = 5.6519e+005\n   \t\n[ODD]\n{a b}\n1 2\n[ODD2]\nNOTE = 'a: b $c'\n";
    let t = parse_tir(&file(body), "t").unwrap();
    let p = &t.params;
    assert_eq!((p.PCX1, p.PDX1, p.PKX1), (3.0, 0.5, 565_190.0));
    assert!(p.PDX2 == 0.0 && p.PDX2.is_sign_negative());
    assert_eq!(
        (t.tables[0].section.as_str(), t.text("NOTE")),
        ("ODD", Some("a: b $c"))
    );
}

#[test]
fn no_fittyp_needs_a_pac2002_property_file_format() {
    let pac = "[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_05'\n[DIMENSION]\nWIDTH = 0.2\n";
    assert_eq!(parse_tir(pac, "t").unwrap().format, FileFormat::Pac2002);
    let e = assert_error(
        "[MODEL]\nPROPERTY_FILE_FORMAT = 'USER'\nLONGVL = 10\n",
        Some(2),
        Some("PROPERTY_FILE_FORMAT"),
    );
    assert!(e.message.contains("'USER' without FITTYP"), "{e}");
    assert_error("[MODEL]\nLONGVL = 10\n", None, Some("FITTYP"));
    assert_error(
        "[MODEL]\nLONGVL = 10\nFITTYP = 7\n",
        Some(3),
        Some("FITTYP"),
    );
}

#[test]
fn malformed_lines_are_errors_naming_line_and_key() {
    let at = |body: &str, line, key| assert_error(&file(body), Some(line), key);
    let e = at("[LONGITUDINAL_COEFFICIENTS]\nPCX1\n", 6, None);
    assert!(e.message.contains("expected KEY = value"), "{e}");
    assert!(
        e.to_string().starts_with("t.tir:6: expected KEY = value"),
        "{e}"
    );
    let e = at(
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.2.3\n",
        6,
        Some("PCX1"),
    );
    assert_eq!(
        e.to_string(),
        "t.tir:6: PCX1: '1.2.3' is not a finite number"
    );
    at("[LONGITUDINAL_COEFFICIENTS]\nPCX1 = NaN\n", 6, Some("PCX1"));
    at(
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = -inf\n",
        6,
        Some("PCX1"),
    );
    at(
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1e308\n[UNITS]\nFORCE = 'kN'\n[VERTICAL]\nFNOMIN = 1e308\n",
        10,
        Some("FNOMIN"),
    );
    at(
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = '1.5'\n",
        6,
        Some("PCX1"),
    );
    let e = at("[UNITS]\nLENGTH = 'furlong'\n", 6, Some("LENGTH"));
    assert!(e.message.contains("furlong"), "{e}");
    at("[UNITS]\nMASS = 10\n", 6, Some("MASS"));
    at("[LONGITUDINAL_COEFFICIENTS\nPCX1 = 1\n", 5, None);
    at("[MODEL]\nTYRESIDE = 'LEFT\n", 6, None);
    at("[MODEL]\nPC X1 = 1\n", 6, None);
    at("[MODEL]\nX = 1\u{0}\n", 6, None);
}

#[test]
fn other_keys_of_units_are_kept_as_values_and_only_the_model_format_counts() {
    let t = parse_tir(
        &file("[UNITS]\nNOTE = 'text'\nRAW = 8'x'\nFNOMIN = 5\n[VERTICAL]\nFNOMIN = 4500\n"),
        "t",
    )
    .unwrap();
    assert_eq!(t.text_in("UNITS", "NOTE"), Some("text"));
    let raw: Vec<_> = t
        .unknown
        .iter()
        .map(|e| (e.key.as_str(), e.value.as_str()))
        .collect();
    assert_eq!(raw, [("RAW", "8'x'"), ("FNOMIN", "5")]);
    assert_eq!(t.params.FNOMIN, 4500.0);
    let pac = "[DIMENSION]\nPROPERTY_FILE_FORMAT = 'USER'\nWIDTH = 0.2\n[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\n";
    assert_eq!(parse_tir(pac, "t").unwrap().format, FileFormat::Pac2002);
    let elsewhere = "[DIMENSION]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nWIDTH = 0.2\n";
    assert_error(elsewhere, None, Some("FITTYP"));
}

#[test]
fn errors_quote_at_most_200_characters_of_a_line() {
    let long = "x".repeat(1 << 20);
    let key = "K".repeat(1 << 20);
    for body in [
        format!("[MODEL]\n{long}\n"),
        format!("[LONGITUDINAL_COEFFICIENTS]\nPCX1 = {long}\n"),
        format!("[LONGITUDINAL_COEFFICIENTS]\nPCX1 = '{long}'\n"),
        format!("[{long}\n"),
        format!("[MODEL]\nX = 'a' {long}\n"),
        format!("[MODEL]\nX{long} Y = 1\n"),
        format!("[UNITS]\nLENGTH = '{long}'\n"),
        format!("[MODEL]\n{key} = 1\n[{key}\n"),
    ] {
        let e = error(&file(&body));
        let shown = e.to_string();
        assert!(
            shown.len() < 500,
            "{} characters: {}",
            shown.len(),
            &shown[..500]
        );
        assert!(shown.contains("(1048"), "{shown}");
    }
}

#[test]
fn a_unit_key_outside_units_is_kept_with_a_warning() {
    let t = parse_tir(&file("[DIMENSION]\nLENGTH = 'mm'\nWIDTH = 205\n"), "t.tir").unwrap();
    assert_eq!(t.params.WIDTH, 205.0, "no unit declared: SI");
    assert_eq!(t.text_in("DIMENSION", "LENGTH"), Some("mm"));
    assert_eq!(
        t.warnings,
        ["t.tir:6: LENGTH: a unit key outside [UNITS] does not declare a unit; kept as a value of [DIMENSION]"]
    );
}

#[test]
fn assignments_need_a_section() {
    assert_error("PCX1 = 1.5\n[MODEL]\nFITTYP = 61\n", Some(1), Some("PCX1"));
}

#[test]
fn empty_and_non_property_text_is_an_error() {
    for text in [
        "",
        "\r\n  \r\n$ only comments\n",
        "[MDI_HEADER]\nFILE_TYPE = 'tir'\n",
    ] {
        let e = assert_error(text, None, None);
        assert!(e.message.contains("no parameters"), "{e}");
    }
}

#[test]
fn binary_files_are_errors_naming_the_line() {
    let dir = std::env::temp_dir().join(format!("tyrekit-tir-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("garbage.tir");
    std::fs::write(&path, b"[MODEL]\r\nFITTYP = 61\r\nX = \xff\xfe\x00\r\n").unwrap();
    let e = read_tir(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!((e.line, e.key.as_deref()), (Some(3), None), "{e}");
    let missing = read_tir(&dir.join("none.tir")).unwrap_err();
    assert_eq!(missing.line, None);
}

#[test]
fn windows_text_is_read_as_cp1252_with_a_warning() {
    let text = std::fs::read_to_string(data("MagicFormula61_Parameters.tir")).unwrap();
    let utf8 = parse_tir(&text, "utf8").unwrap();
    let (head, tail) = text.split_at(text.find('\n').unwrap() + 1);
    // A comment and a text value as a Windows tool writes them: a degree sign 0xB0, an en dash 0x96.
    let mut bytes = head.as_bytes().to_vec();
    bytes.extend_from_slice(b"$ measured at 20\xb0C \x96 dry\r\n");
    bytes.extend_from_slice(tail.as_bytes());
    let windows = parse_tir_bytes(&bytes, "windows.tir").unwrap();
    assert_eq!(windows.params, utf8.params);
    assert_eq!(
        windows.warnings.first().map(String::as_str),
        Some("windows.tir:2: not UTF-8 (byte 0xb0); read as cp1252")
    );
    let titled = format!("{head}[X]\nNOTE = '20\u{b0}C \u{2013} dry'\n{tail}");
    let mut bytes = head.as_bytes().to_vec();
    bytes.extend_from_slice(b"[X]\nNOTE = '20\xb0C \x96 dry'\n");
    bytes.extend_from_slice(tail.as_bytes());
    assert_eq!(
        parse_tir_bytes(&bytes, "w").unwrap().text("NOTE"),
        parse_tir(&titled, "u").unwrap().text("NOTE")
    );
}

#[test]
fn no_input_panics() {
    let text = std::fs::read_to_string(data("chrono_335_65R22_5_G275MSA_60psi.tir")).unwrap();
    for cut in (0..text.len())
        .step_by(7)
        .filter(|&i| text.is_char_boundary(i))
    {
        let _ = parse_tir(&text[..cut], "cut");
    }
}
