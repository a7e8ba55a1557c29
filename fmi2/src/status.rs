//! The checked Rust view of `fmi2Status`.

use crate::types::*;

/// One of the six statuses of FMI 2.0 §2.1.3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

impl Status {
    pub const ALL: [Status; 6] =
        [Status::Ok, Status::Warning, Status::Discard, Status::Error, Status::Fatal, Status::Pending];

    /// The status an FMU returned; `Err` with the raw value when it is none of the six.
    pub fn from_c(s: fmi2Status) -> Result<Status, i32> {
        Status::ALL.into_iter().find(|k| k.to_c() == s).ok_or(s.0)
    }

    pub fn to_c(self) -> fmi2Status {
        match self {
            Status::Ok => fmi2OK,
            Status::Warning => fmi2Warning,
            Status::Discard => fmi2Discard,
            Status::Error => fmi2Error,
            Status::Fatal => fmi2Fatal,
            Status::Pending => fmi2Pending,
        }
    }

    /// The name without the `fmi2` prefix, as in `fmi2Discard` → `Discard`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
            Status::Pending => "Pending",
        }
    }

    /// The log category the standard suggests for messages of this status (FMI 2.0 §2.2.4).
    pub fn category(self) -> &'static str {
        match self {
            Status::Ok => "logCalls",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
            Status::Pending => "logStatusPending",
        }
    }

    /// OK and Warning: the call did what was asked.
    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> fmi2Status {
        s.to_c()
    }
}

impl fmi2Status {
    /// The suggested log category (see [`Status::category`]); `logStatusError` for a value
    /// outside the standard's six.
    pub fn category(self) -> &'static str {
        Status::from_c(self).map_or("logStatusError", Status::category)
    }
    /// `OK`, `Warning`, …; `status 7` for a value outside the standard's six.
    pub fn name(self) -> std::borrow::Cow<'static, str> {
        match Status::from_c(self) {
            Ok(s) => s.name().into(),
            Err(raw) => format!("status {raw}").into(),
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "fmi2{}", self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_status_round_trips_and_others_are_reported() {
        for (i, s) in Status::ALL.into_iter().enumerate() {
            assert_eq!(s.to_c(), fmi2Status(i as i32), "{s}: the C enumerators count from 0 in this order");
            assert_eq!(Status::from_c(s.to_c()), Ok(s));
        }
        assert_eq!(Status::from_c(fmi2Status(6)), Err(6));
        assert_eq!(Status::from_c(fmi2Status(-1)), Err(-1));
        assert_eq!(fmi2Status(9).name(), "status 9");
        assert_eq!(Status::Discard.to_string(), "fmi2Discard");
    }

    // FMI 2.0 §2.2.4: the log categories the standard suggests, written out.
    #[test]
    fn categories_and_success_are_the_standards() {
        let want = [
            "logCalls",
            "logStatusWarning",
            "logStatusDiscard",
            "logStatusError",
            "logStatusFatal",
            "logStatusPending",
        ];
        for (s, w) in Status::ALL.into_iter().zip(want) {
            assert_eq!(s.category(), w);
            assert_eq!(s.to_c().category(), w);
        }
        assert_eq!(fmi2Status(42).category(), "logStatusError", "an unknown status is logged as an error");
        let success: Vec<bool> = Status::ALL.iter().map(|s| s.is_success()).collect();
        assert_eq!(success, [true, true, false, false, false, false], "OK and Warning only");
    }
}
