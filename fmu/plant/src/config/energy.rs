//! Energy model options (docs/physics.md §7): hotel load, communication, booking, validated here.

use super::checks::{in_range, non_negative, positive};
use super::ConfigError;
pub use crate::physics::energy::EnergyBooking;

/// How the movable-mass energy is booked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AttitudeEnergy {
    /// `∫ P_mm |r_p1'|/v_mm dt` from the dynamics.
    #[default]
    Motor,
    /// A fixed charge per completed cycle (seed 000: 3.08 kJ per 1000 m cycle).
    PerCycle,
}

/// Energy model options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyConfig {
    /// Sensors + control, W (seed 000 sea trial: 0.75 W; sweeps 0.2–3.4 W).
    pub sensor_power_w: f64,
    /// Communication per surfacing, J (seed 000: 1.244 kJ) and its duration, s (designer: 300 s).
    pub communication_energy_j: f64,
    pub communication_time_s: f64,
    pub booking: EnergyBooking,
    pub attitude: AttitudeEnergy,
    pub attitude_energy_per_cycle_j: f64,
}

impl Default for EnergyConfig {
    fn default() -> Self {
        EnergyConfig {
            sensor_power_w: 0.75,
            communication_energy_j: 1244.0,
            communication_time_s: 300.0,
            booking: EnergyBooking::Physical,
            attitude: AttitudeEnergy::Motor,
            attitude_energy_per_cycle_j: 3080.0,
        }
    }
}

/// Check the energy options.
pub fn validate(en: &EnergyConfig) -> Result<(), ConfigError> {
    in_range("energy.sensor_power", en.sensor_power_w, 0.0, 1000.0, "0..=1000 W")?;
    non_negative("energy.communication_energy", en.communication_energy_j)?;
    positive("energy.communication_time", en.communication_time_s)?;
    non_negative("energy.attitude_per_cycle", en.attitude_energy_per_cycle_j)?;
    Ok(())
}
