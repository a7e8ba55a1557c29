//! The glider FMU: the plant model of the `glider-plant` crate exported as the FMI 2.0
//! Co-Simulation FMU `Glider` (the `fmi2*` symbols of this cdylib, in [`fmi`]), and the FMU tools
//! (pack-fmu, gen-model-description, drive-fmu). Every module of the plant is re-exported here,
//! so `glider::model::Glider` and the rest keep their paths.

pub use glider_plant::*;

/// The FMI slave of the plant and the `fmi2*` functions this library exports for it.
pub mod fmi {
    pub use glider_plant::fmi::*;

    fmi2_export::fmi2_export!(GliderSlave);
}
