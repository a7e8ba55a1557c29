//! The range checks of every subsystem's configuration. Each names the configuration path it
//! checks (`vehicle.overrides.hull_mass_kg`, `engine.tau_s`, ...); the FMI layer maps that path
//! to the FMI parameter in its messages.

use super::ConfigError;

pub(crate) fn in_range(name: &'static str, v: f64, lo: f64, hi: f64, allowed: &str) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: allowed.to_string() })
    }
}

pub(crate) fn positive(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value > 0".into() })
    }
}

pub(crate) fn non_negative(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value >= 0".into() })
    }
}

pub(crate) fn finite(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value".into() })
    }
}

/// `|v| <= max` and finite: a coefficient that may have either sign, bounded where the model
/// stops computing (`allowed` names the unit and the reason).
pub(crate) fn magnitude(name: &'static str, v: f64, max: f64, allowed: &str) -> Result<f64, ConfigError> {
    if v.is_finite() && v.abs() <= max {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: format!("|x| <= {max:e} {allowed}") })
    }
}

/// `0 < v <= max` and finite.
pub(crate) fn positive_at_most(name: &'static str, v: f64, max: f64, allowed: &str) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: format!("0 < x <= {max:e} {allowed}") })
    }
}

/// The override if given, else the default.
pub(crate) fn ov(o: Option<f64>, d: f64) -> f64 {
    o.unwrap_or(d)
}

/// The number of rows of a depth table: `1..=max`.
pub(crate) fn table_rows(name: &'static str, n: usize, max: usize) -> Result<usize, ConfigError> {
    if (1..=max).contains(&n) {
        Ok(n)
    } else {
        Err(ConfigError::OutOfRange { name, value: n as f64, allowed: format!("1..={max}") })
    }
}

/// Row `i` of a depth table's depths: in `0..=11000 m` and deeper than row `i − 1`.
pub(crate) fn table_depth(name: &'static str, depths_m: &[f64], i: usize) -> Result<f64, ConfigError> {
    in_range(name, depths_m[i], 0.0, 11000.0, "0..=11000 m, strictly increasing")?;
    if i > 0 && depths_m[i] <= depths_m[i - 1] {
        return Err(ConfigError::OutOfRange {
            name,
            value: depths_m[i],
            allowed: format!("strictly increasing (row {i} must exceed {})", depths_m[i - 1]),
        });
    }
    Ok(depths_m[i])
}
