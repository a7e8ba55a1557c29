//! Prints the Ocean FMU's modelDescription.xml, generated from its variable table:
//! `cargo run -p glider-ocean --bin gen-ocean-description > fmu/ocean/modelDescription.xml`.
use fmi2_export::Fmi2Slave;
fn main() {
    print!("{}", ocean::OceanSlave::model().xml());
}
