//! String variables of the export layer (FMI 2.0 §2.1.7, §2.2.7, §4.2.4), against the toy's
//! parameter `label`, input `note` and output `echo`, through the exported C functions.

use fmi2_export::model::STRING_MAX_BYTES;
use fmi2_export::types::*;
use fmi2_export::*;
use std::ffi::{c_char, CStr, CString};

mod common;
use common::*;

/// fmi2GetString of `vrs`: the status and the texts (None for a NULL pointer).
fn get_strings(h: &Host, vrs: &[u32]) -> (fmi2Status, Vec<Option<String>>) {
    let mut out: Vec<fmi2String> = vec![std::ptr::null(); vrs.len()];
    let s = unsafe { fmi2GetString(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
    let texts = out
        .iter()
        .map(|p| (!p.is_null()).then(|| unsafe { CStr::from_ptr(*p) }.to_str().unwrap().to_string()))
        .collect();
    (s, texts)
}

fn get_string(h: &Host, vr: u32) -> String {
    let (s, t) = get_strings(h, &[vr]);
    assert_eq!(s, fmi2OK, "fmi2GetString of vr {vr}");
    t[0].clone().unwrap()
}

/// fmi2SetString of raw byte strings (each is given a terminating NUL).
fn set_bytes(h: &Host, vrs: &[u32], values: &[&[u8]]) -> fmi2Status {
    let owned: Vec<Vec<u8>> = values.iter().map(|v| [*v, &[0u8]].concat()).collect();
    let ptrs: Vec<fmi2String> = owned.iter().map(|v| v.as_ptr() as *const c_char).collect();
    unsafe { fmi2SetString(h.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
}

fn set_string(h: &Host, vr: u32, value: &str) -> fmi2Status {
    set_bytes(h, &[vr], &[value.as_bytes()])
}

fn enter_init(h: &Host) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
    }
}

/// The start values read back; values set before and in initialization mode reach the slave
/// (the output sees both); an input is set after it, and the output follows at the next step.
#[test]
fn strings_are_set_and_read_back_through_initialisation_and_steps() {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(set_string(&h, VR_NOTE, "first"), fmi2OK);
    enter_init(&h);
    assert_eq!(get_string(&h, VR_LABEL), LABEL_START);
    assert_eq!(set_string(&h, VR_LABEL, "gl\u{fc}der \u{1f30a}"), fmi2OK);
    assert_eq!(get_string(&h, VR_ECHO), "gl\u{fc}der \u{1f30a}: first", "the output sees both values set");
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(set_string(&h, VR_NOTE, ""), fmi2OK);
    assert_eq!(get_string(&h, VR_NOTE), "");
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2OK);
    assert_eq!(get_string(&h, VR_ECHO), "gl\u{fc}der \u{1f30a}: ");
    // several in one call, in the order asked, one reference twice
    let (s, t) = get_strings(&h, &[VR_ECHO, VR_LABEL, VR_ECHO]);
    assert_eq!(s, fmi2OK);
    assert_eq!(
        t,
        [
            Some("gl\u{fc}der \u{1f30a}: ".into()),
            Some("gl\u{fc}der \u{1f30a}".into()),
            Some("gl\u{fc}der \u{1f30a}: ".into())
        ]
    );
}

/// The pointers fmi2GetString returns are the instance's: they stay valid and unchanged while
/// the host makes other calls that are not fmi2GetString (here a set of the same variable and a
/// step), and the host's own buffer may be freed right after fmi2SetString.
#[test]
fn returned_pointers_outlive_the_call_and_host_buffers_are_copied() {
    let h = instantiate(None, None, fmi2CoSimulation);
    {
        let temp = CString::new("copied at the call").unwrap();
        let p = temp.as_ptr();
        assert_eq!(unsafe { fmi2SetString(h.c, &VR_NOTE, 1, &p) }, fmi2OK);
    } // the host frees its buffer
    init(&h);
    let mut out: [fmi2String; 2] = [std::ptr::null(); 2];
    assert_eq!(unsafe { fmi2GetString(h.c, [VR_NOTE, VR_LABEL].as_ptr(), 2, out.as_mut_ptr()) }, fmi2OK);
    assert_eq!(set_string(&h, VR_NOTE, "changed after the get"), fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2OK);
    let read = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string();
    assert_eq!((read(out[0]), read(out[1])), ("copied at the call".to_string(), LABEL_START.to_string()));
    assert_eq!(get_string(&h, VR_NOTE), "changed after the get");
}

/// The set rules of the standard, as for the other types: a fixed parameter only before the
/// exit of initialization mode, an input in every state fmi2SetXXX is allowed in, an output
/// never; the refusal names the function, the variable and the state.
#[test]
fn the_set_rules_follow_causality_and_variability() {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(set_string(&h, VR_ECHO, "x"), fmi2Error);
    h.log.assert_has(&["fmi2SetString", "`echo`", "causality output", "cannot be set in state instantiated"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    init(&h);
    assert_eq!(set_string(&h, VR_NOTE, "an input"), fmi2OK);
    assert_eq!(set_string(&h, VR_LABEL, "too late"), fmi2Error);
    h.log.assert_has(&["fmi2SetString", "`label`", "variability fixed", "cannot be set in state stepComplete"]);
    // fmi2GetString is allowed in state error (to read what failed), fmi2SetString is not
    assert_eq!(get_string(&h, VR_LABEL), LABEL_START);
    assert_eq!(set_string(&h, VR_NOTE, "x"), fmi2Error);
    h.log.assert_has(&["fmi2SetString", "not allowed in state error"]);
    // before initialisation no get is allowed
    let h = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(get_strings(&h, &[VR_LABEL]).0, fmi2Error);
    h.log.assert_has(&["fmi2GetString", "not allowed in state instantiated"]);
}

/// NULL arrays and NULL elements, unknown references, non-UTF-8 bytes and a value over the
/// limit are refused with fmi2Error naming the function, the variable and the problem; a refused
/// call changes nothing (the good value before the bad one is not written).
#[test]
fn bad_strings_are_refused_naming_the_variable_and_change_nothing() {
    let h = instantiate(None, None, fmi2CoSimulation);
    let refused = |status: fmi2Status, words: &[&str]| {
        assert_eq!(status, fmi2Error, "{words:?}");
        h.log.assert_has(words);
        assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    };
    let null: *const fmi2String = std::ptr::null();
    refused(unsafe { fmi2SetString(h.c, &VR_NOTE, 1, null) }, &["fmi2SetString", "argument `value` is NULL"]);
    let one_null = [std::ptr::null::<c_char>()];
    refused(
        unsafe { fmi2SetString(h.c, &VR_NOTE, 1, one_null.as_ptr()) },
        &["fmi2SetString", "value[0] (for value reference 2) is NULL"],
    );
    refused(set_string(&h, 99, "x"), &["fmi2SetString", "no String variable with value reference 99"]);
    refused(
        set_bytes(&h, &[VR_NOTE, VR_LABEL], &[b"fine", b"caf\xe9"]),
        &["fmi2SetString", "`label`", "not UTF-8", "0xe9 at byte 3"],
    );
    let long = "w".repeat(STRING_MAX_BYTES + 1);
    refused(set_string(&h, VR_NOTE, &long), &["fmi2SetString", "`note`", "longer than the limit of 65536 bytes"]);
    // nothing was written by any of them
    enter_init(&h);
    assert_eq!((get_string(&h, VR_NOTE), get_string(&h, VR_LABEL)), (String::new(), LABEL_START.to_string()));
    // the limit itself is a value
    let h = instantiate(None, None, fmi2CoSimulation);
    let at_limit = "\u{e9}".repeat(STRING_MAX_BYTES / 2);
    assert_eq!(set_string(&h, VR_NOTE, &at_limit), fmi2OK);
    enter_init(&h);
    assert_eq!(get_string(&h, VR_NOTE), at_limit);
    // fmi2GetString: NULL output array, unknown reference
    let vr = VR_NOTE;
    assert_eq!(unsafe { fmi2GetString(h.c, &vr, 1, std::ptr::null_mut()) }, fmi2Error);
    h.log.assert_has(&["fmi2GetString", "argument `value` is NULL"]);
    let h = instantiate(None, None, fmi2CoSimulation);
    enter_init(&h);
    let (s, t) = get_strings(&h, &[VR_NOTE, 7]);
    assert_eq!(s, fmi2Error);
    assert_eq!(t, [None, None], "nothing is written unless every reference is a String");
    h.log.assert_has(&["fmi2GetString", "no String variable with value reference 7"]);
}

/// The values of String parameters and inputs are part of the FMU state: fmi2SetFMUstate
/// restores them, and a serialised state carries them into another instance, where the output
/// derived from them continues.
#[test]
fn fmu_state_carries_the_strings() {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(set_string(&h, VR_LABEL, "saved label"), fmi2OK);
    init(&h);
    assert_eq!(set_string(&h, VR_NOTE, "saved note"), fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2OK);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    assert_eq!(set_string(&h, VR_NOTE, "later note"), fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.1, 0.1, 1) }, fmi2OK);
    assert_eq!(get_string(&h, VR_ECHO), "saved label: later note");
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, st) }, fmi2OK);
    assert_eq!(
        (get_string(&h, VR_NOTE), get_string(&h, VR_ECHO)),
        ("saved note".into(), "saved label: saved note".into())
    );
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, fmi2OK);
    let mut buf = vec![0 as fmi2Byte; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, fmi2OK);
    let h2 = instantiate(None, None, fmi2CoSimulation);
    let mut st2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h2.c, buf.as_ptr(), n, &mut st2) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(h2.c, st2) }, fmi2OK);
    let all = [VR_LABEL, VR_NOTE, VR_ECHO];
    assert_eq!(get_strings(&h2, &all), get_strings(&h, &all));
    assert_eq!(get_string(&h2, VR_LABEL), "saved label");
    unsafe {
        fmi2FreeFMUstate(h.c, &mut st);
        fmi2FreeFMUstate(h2.c, &mut st2);
    }
}

/// A foreign buffer with a recomputed checksum cannot give the slave a String fmi2SetString
/// would refuse: a non-UTF-8 value, a NUL inside one, a length beyond the limit.
#[test]
fn deserialisation_checks_strings_like_fmi2_set_string() {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(set_string(&h, VR_LABEL, "abc"), fmi2OK);
    init(&h);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, fmi2OK);
    let mut good = vec![0u8; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, good.as_mut_ptr() as *mut fmi2Byte, n) }, fmi2OK);
    unsafe { fmi2FreeFMUstate(h.c, &mut st) };
    // the label's record: tag 3, vr 1, length 3, "abc"
    let record = [&[3u8][..], &VR_LABEL.to_le_bytes(), &3u32.to_le_bytes(), b"abc"].concat();
    let at = good.windows(record.len()).position(|w| w == record).expect("the label's record") + 9;
    let patched = |at: usize, bytes: &[u8]| {
        let mut b = good.clone();
        b[at..at + bytes.len()].copy_from_slice(bytes);
        let body = b.len() - 8;
        let sum = fmi2_export::model::fnv1a64(0xcbf2_9ce4_8422_2325, &b[..body]);
        b[body..].copy_from_slice(&sum.to_le_bytes());
        b
    };
    let outcome = |b: &[u8]| {
        let h2 = instantiate(None, None, fmi2CoSimulation);
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { fmi2DeSerializeFMUstate(h2.c, b.as_ptr() as *const fmi2Byte, b.len(), &mut s2) };
        if !s2.is_null() {
            unsafe { fmi2FreeFMUstate(h2.c, &mut s2) };
        }
        (s, h2)
    };
    assert_eq!(outcome(&patched(at, b"abc")).0, fmi2OK, "the unpatched buffer");
    for (bytes, words) in [
        (&b"a\xffc"[..], &["`label`", "not UTF-8"][..]),
        (&b"a\0c"[..], &["`label`", "NUL character at byte 1"][..]),
        (&(STRING_MAX_BYTES as u32 + 1).to_le_bytes()[..], &["`label`", "65537 bytes long", "65536"][..]),
    ] {
        let at = if bytes.len() == 4 { at - 4 } else { at };
        let (s, h2) = outcome(&patched(at, bytes));
        assert_eq!(s, fmi2Error, "{words:?}");
        h2.log.assert_has(&[&["fmi2DeSerializeFMUstate"][..], words].concat());
    }
}

/// modelDescription.xml declares each String with its start value, XML-escaped (a tab and a
/// line feed as character references, so a parser reads them back).
#[test]
fn the_description_declares_strings_with_escaped_starts() {
    let x = Toy::model().xml();
    assert!(
        x.contains(r#"<ScalarVariable name="label" valueReference="1" description="toy label" causality="parameter" variability="fixed" initial="exact">"#),
        "{x}"
    );
    assert!(x.contains(r#"<String start="toy &lt;&amp;&quot;&gt; label&#9;tab&#10;line"/>"#), "{x}");
    assert!(x.contains("<ScalarVariable name=\"note\" valueReference=\"2\" description=\"toy note\" causality=\"input\" variability=\"discrete\">\n      <String start=\"\"/>"), "{x}");
    assert!(x.contains("<ScalarVariable name=\"echo\" valueReference=\"3\" description=\"toy echo\" causality=\"output\" variability=\"discrete\" initial=\"calculated\">\n      <String/>"), "{x}");
}
