//! The study's tables, made from the per-case rows (`<out>/cases/<id>.json`, one
//! [`CaseResult`] each) by one piece of code, whoever ran the cases:
//!
//! - `summary.csv`: one row per case of the plan that has a row, in plan order: id, name,
//!   parameters, status, error, end, final time, steps, metrics. Deterministic: the same cases give
//!   the same bytes on 1 or 16 threads, on one machine or merged from N shards
//!   ([`super::merge`]), so it carries no wall time.
//! - `timing.csv` (`timing-<i>of<N>.csv` for shard `i/N`): id, status, wall_time_s per case, the
//!   runner's one non-deterministic file. Wall time lives beside the summary, not in it: users
//!   want the wall time of every case, and a merged summary equal byte for byte to a
//!   single-machine run's; both hold only this way.
//!
//! Rows are read back from the case records (not taken from memory) for every table, so a
//! single-machine run and a merge go through exactly the same bytes. The records keep metrics
//! exactly ([`exact_metrics`]): finite values as shortest round-trip JSON numbers (serde_json
//! with `float_roundtrip`), non-finite ones as the strings `inf`, `-inf`, `NaN`.
use std::borrow::Borrow;
use std::io::Write;
use std::path::Path;

use super::case::{mcap_path, record_path, temp_name, CaseResult, CaseStatus};
use crate::scenario::{Case, Plan};

/// Writes the summary table of `results` (no wall time: see the module docs; taken one at a time: a study's rows need not all be
/// in memory at once) to `out`.
pub fn write_summary_to<R: Borrow<CaseResult>>(
    plan: &Plan,
    results: impl IntoIterator<Item = R>,
    out: impl Write,
) -> Result<(), csv::Error> {
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<String> = vec!["id".into(), "name".into()];
    header.extend(plan.parameter_columns.iter().cloned());
    header.extend(["status", "error", "end", "final_time_s", "steps"].map(String::from));
    header.extend(plan.metrics.iter().map(|m| m.column.clone()));
    w.write_record(&header)?;
    for r in results {
        let r = r.borrow();
        let mut row: Vec<String> = vec![r.id.clone(), r.name.clone().unwrap_or_default()];
        for c in &plan.parameter_columns {
            row.push(r.parameters.iter().find(|p| &p.0 == c).map(|p| p.1.clone()).unwrap_or_default());
        }
        row.push(r.status.as_str().into());
        row.push(r.error.clone().unwrap_or_default());
        row.push(r.end.clone());
        row.push(format!("{:?}", r.final_time_s));
        row.push(r.steps.to_string());
        for m in &plan.metrics {
            row.push(r.metric(&m.column).map(|v| format!("{v:?}")).unwrap_or_default());
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// Writes the timing table of `results`: id, status, wall_time_s (µs resolution), in the given
/// order.
pub fn write_timing_to<R: Borrow<CaseResult>>(
    results: impl IntoIterator<Item = R>,
    out: impl Write,
) -> Result<(), csv::Error> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(["id", "status", "wall_time_s"])?;
    for r in results {
        let r = r.borrow();
        w.write_record([r.id.as_str(), r.status.as_str(), &format!("{:.6}", r.wall_time_s)])?;
    }
    w.flush()?;
    Ok(())
}

/// Writes `path` through `write` into a temporary file that is renamed into place when whole;
/// removed if anything fails.
fn write_file_atomic(
    path: &Path,
    write: impl FnOnce(&mut std::io::BufWriter<&std::fs::File>) -> Result<(), csv::Error>,
) -> std::io::Result<()> {
    let tmp = temp_name(path);
    let r = (|| {
        let file = std::fs::File::create(&tmp)?;
        let mut w = std::io::BufWriter::new(&file);
        write(&mut w).map_err(|e| match e.into_kind() {
            csv::ErrorKind::Io(io) => io,
            other => std::io::Error::other(format!("{other:?}")),
        })?;
        w.flush()?;
        drop(w);
        std::fs::rename(&tmp, path)
    })();
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    r
}

/// Writes `<out>/summary.csv` atomically, the rows taken one at a time.
pub fn write_summary<R: Borrow<CaseResult>>(
    plan: &Plan,
    results: impl IntoIterator<Item = R>,
    out: &Path,
) -> std::io::Result<()> {
    write_file_atomic(&out.join(SUMMARY), |w| write_summary_to(plan, results, w))
}

/// Writes `<out>/<name>` (`timing.csv`, `timing-<i>of<N>.csv`) atomically, the rows taken one at
/// a time.
pub fn write_timing<R: Borrow<CaseResult>>(
    results: impl IntoIterator<Item = R>,
    out: &Path,
    name: &str,
) -> std::io::Result<()> {
    write_file_atomic(&out.join(name), |w| write_timing_to(results, w))
}

/// `summary.csv`.
pub const SUMMARY: &str = "summary.csv";
/// `timing.csv`.
pub const TIMING: &str = "timing.csv";

/// The row of `case` in `out`, if its record belongs to this plan: it parses, names this case and
/// carries the plan's fingerprint, and a passed case's MCAP file is there. Anything else (no
/// record, a record of another plan, a passed record whose MCAP was lost) is no row: the case is
/// to be run (again).
pub fn case_row(plan: &Plan, case: &Case, out: &Path) -> Option<CaseResult> {
    let text = std::fs::read(record_path(out, &case.id)).ok()?;
    let r: CaseResult = serde_json::from_slice(&text).ok()?;
    let ok = r.fingerprint == plan.fingerprint
        && r.id == case.id
        && r.index == case.index
        && (r.status != CaseStatus::Passed || mcap_path(out, &case.id).is_file());
    ok.then_some(r)
}

/// The row of every case of the plan, in plan order (`None`: no row yet).
pub fn case_rows(plan: &Plan, out: &Path) -> Vec<Option<CaseResult>> {
    plan.cases.iter().map(|c| case_row(plan, c, out)).collect()
}

/// Serde for `CaseResult::metrics`: exact round trip, non-finite values included (a JSON number
/// cannot be `inf` or `NaN`; serde_json would write `null` and refuse to read it back).
pub mod exact_metrics {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(untagged)]
    enum Num {
        Finite(f64),
        Text(String),
    }

    fn to_num(v: f64) -> Num {
        if v.is_finite() {
            Num::Finite(v)
        } else {
            Num::Text(format!("{v:?}"))
        }
    }

    pub fn serialize<S: Serializer>(metrics: &[(String, f64)], s: S) -> Result<S::Ok, S::Error> {
        let v: Vec<(&str, Num)> = metrics.iter().map(|(k, v)| (k.as_str(), to_num(*v))).collect();
        v.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<(String, f64)>, D::Error> {
        let v: Vec<(String, Num)> = Vec::deserialize(d)?;
        v.into_iter()
            .map(|(k, n)| match n {
                Num::Finite(x) => Ok((k, x)),
                Num::Text(t) => match t.as_str() {
                    "inf" => Ok((k, f64::INFINITY)),
                    "-inf" => Ok((k, f64::NEG_INFINITY)),
                    "NaN" => Ok((k, f64::NAN)),
                    _ => Err(serde::de::Error::custom(format!(
                        "metric {k}: {t:?} is not a number (allowed: a JSON number, \"inf\", \"-inf\", \"NaN\")"
                    ))),
                },
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::exact_metrics;

    #[derive(serde::Serialize, serde::Deserialize)]
    struct M {
        #[serde(with = "exact_metrics")]
        m: Vec<(String, f64)>,
    }

    #[test]
    fn metrics_round_trip_exactly_including_non_finite() {
        let mut vals =
            vec![0.1, 1.0 / 3.0, -2.5e-300, 5e-324, f64::MAX, 123456789.12345678, f64::INFINITY, f64::NEG_INFINITY];
        // A spread of awkward doubles (the default serde_json parser is off by an ulp on some).
        let mut x = 0.7f64;
        for _ in 0..2000 {
            x = (x * 3.9 * (1.0 - x)).abs();
            vals.push(x * 1e-7);
            vals.push(x * 9.87654321e12);
        }
        let m = M { m: vals.iter().enumerate().map(|(i, v)| (format!("c{i}"), *v)).collect() };
        let text = serde_json::to_string(&m).unwrap();
        let back: M = serde_json::from_str(&text).unwrap();
        for ((_, a), (_, b)) in m.m.iter().zip(&back.m) {
            assert_eq!(a.to_bits(), b.to_bits(), "{a:?} came back as {b:?}");
        }
        let nan: M =
            serde_json::from_str(&serde_json::to_string(&M { m: vec![("n".into(), f64::NAN)] }).unwrap()).unwrap();
        assert!(nan.m[0].1.is_nan());
        let bad = serde_json::from_str::<M>(r#"{"m":[["x","lots"]]}"#).err().unwrap().to_string();
        assert!(bad.contains("metric x") && bad.contains("lots"), "{bad}");
    }
}
