//! Prints the C header of the test fixtures (tests/fixtures/fmi2_min.h), generated from the
//! crate's definitions.
fn main() {
    print!("{}", fmi2::c_header());
}
