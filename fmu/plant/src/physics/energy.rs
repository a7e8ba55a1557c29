//! Energy by subsystem and the figure of merit (docs/physics.md §7, seed 000 §3.4).
//!
//! Subsystems: buoyancy pump, solenoid valve, movable-mass motor, hotel (sensors + control,
//! `P_sensor` all the time) and communication (seed 000: 1.244 kJ per surfacing, spread over
//! the communication time). Pump, valve, motor and hotel energies are integrated with the
//! dynamics as ODE states (`W = ∫ P dt`); the figure of merit is `F = range / energy` per
//! completed cycle (seed 000's objective), both taken from the dynamics. The range is the signed
//! displacement along the track, so `F < 0` for a cycle that ends behind its start; a maximiser
//! of `F` ranks such a cycle below every one that makes way.

/// Energy used so far, by subsystem, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyBreakdown {
    pub pump_j: f64,
    pub valve_j: f64,
    pub movable_mass_j: f64,
    pub hotel_j: f64,
    pub communication_j: f64,
}

impl EnergyBreakdown {
    /// Total of all subsystems, J.
    pub fn total_j(&self) -> f64 {
        self.pump_j + self.valve_j + self.movable_mass_j + self.hotel_j + self.communication_j
    }
}

/// How pump and valve energy are booked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum EnergyBooking {
    /// What the engine actually pumps and vents.
    #[default]
    Physical,
    /// Seed 000's energy model: per cycle only `m_b1` through the valve and `m_b2` through the
    /// pump (an oil-balanced cycle really moves `m_b1 + m_b2` each way). Applies to the oil
    /// bladder only; the weight-varied engines always book physically.
    Paper,
}

/// Range per energy, m/J, signed like the range (negative for a glider set back by a current);
/// 0 when no energy was used.
pub fn range_per_energy_m_j(range_m: f64, energy_j: f64) -> f64 {
    if energy_j > 0.0 {
        range_m / energy_j
    } else {
        0.0
    }
}
