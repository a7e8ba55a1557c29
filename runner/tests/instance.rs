//! `fmu::Instance` against the `mixed` fixture FMU: buffers whose length differs from the
//! value references are refused before the FMU is called (it would read or write past them).
mod common;

use fmu_runner::fmu::{FmiError, Fmu, Instance};

#[test]
fn value_buffers_of_another_length_are_refused_before_the_call() {
    let fmu = Fmu::open(&common::fmu("mixed")).unwrap();
    let lib = fmu.load().unwrap();
    let mut inst = Instance::new(lib, "lengths", false).unwrap();
    let usage = |r: Result<(), FmiError>, function: &str| match r {
        Err(FmiError::Usage { function: f, message }) => {
            assert_eq!(f, function);
            assert!(message.contains("2 value references but 1 values"), "{message}");
        }
        other => panic!("{function}: expected a usage error, got {other:?}"),
    };
    // vr 1 and 2 are the Real parameters k and x0; Integer vr 1 is offset, Boolean vr 1 frozen,
    // String vr 0 label.
    usage(inst.set_real(&[1, 2], &[1.0]), "fmi2SetReal");
    usage(inst.set_integer(&[1, 1], &[0]), "fmi2SetInteger");
    usage(inst.set_boolean(&[1, 1], &[false]), "fmi2SetBoolean");
    usage(inst.set_string(&[0, 0], &["a".to_string()]), "fmi2SetString");
    // Values of the right length still go through.
    inst.set_real(&[1, 2], &[1.5, 0.5]).unwrap();
    inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    usage(inst.get_real(&[0, 4], &mut [0.0]), "fmi2GetReal");
    usage(inst.get_integer(&[0, 0], &mut [0]), "fmi2GetInteger");
    usage(inst.get_boolean(&[0, 0], &mut [false]), "fmi2GetBoolean");
    usage(inst.get_string(&[1, 1], &mut [String::new()]), "fmi2GetString");
    let mut x = [0.0; 2];
    inst.get_real(&[2, 1], &mut x).unwrap();
    assert_eq!(x, [0.5, 1.5]);
    inst.do_step(0.0, 0.1).unwrap();
    inst.terminate().unwrap();
}
