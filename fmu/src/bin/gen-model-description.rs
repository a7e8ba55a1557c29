//! Prints the modelDescription.xml generated from the variable table (the one source of truth):
//! `cargo run -p glider --bin gen-model-description > modelDescription.xml`.
use fmi2_export::Fmi2Slave;
fn main() {
    print!("{}", glider::fmi::GliderSlave::model().xml());
}
