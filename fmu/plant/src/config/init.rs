//! Initial state: where the run starts and whether on the trim of the first glide, validated
//! here (the start depth against the mission: [`super::cross::check`]).

use super::checks::{finite, in_range};
use super::cross::Operating;
use super::{AutopilotMode, ConfigError, Mission};
use crate::autopilot::{AutopilotState, Phase};
use crate::physics::dynamics::State;

/// Initial state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitConfig {
    pub start_x_m: f64,
    pub start_depth_m: f64,
    /// Start on the trim of the first glide (else at rest).
    pub on_trim: bool,
    /// Released this far off the trim pitch, rad.
    pub pitch_offset_rad: f64,
    /// Initial heading, rad (clockwise from north): the direction the cycles' range is measured
    /// along until the vehicle turns.
    pub heading_rad: f64,
}

impl Default for InitConfig {
    fn default() -> Self {
        InitConfig { start_x_m: 0.0, start_depth_m: 0.0, on_trim: true, pitch_offset_rad: 0.0, heading_rad: 0.0 }
    }
}

/// Check the start position and the release offset.
pub fn validate(ini: &InitConfig) -> Result<(), ConfigError> {
    finite("init.x", ini.start_x_m)?;
    in_range("init.pitch_offset", ini.pitch_offset_rad, -0.5, 0.5, "-0.5..=0.5 rad")?;
    in_range("init.heading", ini.heading_rad, -std::f64::consts::TAU, std::f64::consts::TAU, "-2π..=2π rad")?;
    Ok(())
}

/// The state the run starts in and the autopilot's phase: at the surface a CGSM/HGSM mission
/// starts communicating at neutral, below it diving; on the trim of the first glide (released
/// `pitch_offset` off its pitch) or at rest. A guided plant starts as a CGSM one would, its
/// phase external.
pub fn initial_state(ini: &InitConfig, mode: AutopilotMode, m: &Mission, op: &Operating) -> (State, AutopilotState) {
    let first = &op.first;
    let start_z = ini.start_depth_m;
    // the start position is known: the dead reckoning starts from it
    let mut s = State {
        x_m: ini.start_x_m,
        z_m: start_z,
        psi_rad: ini.heading_rad,
        dr_north_m: ini.start_x_m,
        ..Default::default()
    };
    let at_surface = start_z <= m.surface_depth_m;
    let phase = match mode {
        AutopilotMode::External | AutopilotMode::Guided => Phase::External,
        AutopilotMode::SteadyGlide => Phase::SteadyGlide,
        AutopilotMode::Cgsm | AutopilotMode::Hgsm => {
            if at_surface {
                Phase::Communication
            } else {
                Phase::Dive
            }
        }
    };
    if phase == Phase::Communication || (mode == AutopilotMode::Guided && at_surface) {
        s.theta_rad = first.theta_rad;
        s.r_p1_m = first.r_p1_m;
        s.engine = op.neutral_ref;
    } else if ini.on_trim {
        s.theta_rad = first.theta_rad + ini.pitch_offset_rad;
        s.v1_m_s = first.v1_m_s;
        s.v3_m_s = first.v3_m_s;
        s.r_p1_m = first.r_p1_m;
        s.engine = first.engine_state;
    } else {
        s.theta_rad = ini.pitch_offset_rad;
        s.engine = if phase == Phase::External { op.neutral_surface } else { first.engine_state };
    }
    let aps = AutopilotState {
        phase,
        cycle_start_x_m: s.x_m,
        cycle_heading_rad: s.psi_rad,
        waypoint_best_m: f64::INFINITY,
        ..Default::default()
    };
    (s, aps)
}
