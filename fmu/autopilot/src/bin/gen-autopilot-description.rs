//! Prints the Autopilot FMU's modelDescription.xml, generated from its variable table:
//! `cargo run -p glider-autopilot --bin gen-autopilot-description > fmu/autopilot/modelDescription.xml`.
use fmi2_export::Fmi2Slave;
fn main() {
    print!("{}", autopilot::AutopilotSlave::model().xml());
}
