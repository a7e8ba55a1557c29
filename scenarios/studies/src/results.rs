//! The committed result rows of the studies, `scenarios/studies/results/`: what a full run
//! (`glider-studies run --docs`) gave, kept so that the test command can check the studies in
//! seconds (`glider-studies check`) instead of re-running all of them.
//!
//! - `<study>.csv`: the runner's `summary.csv` of each study (deterministic: no wall time, every
//!   metric as its shortest round-trip decimal), `optimize-<strategy>.optimum.csv` and
//!   `optimize-<strategy>.summary.csv`: each optimisation's optima and the runs at them.
//! - `report.yaml`: the derived [`Report`] (the rows docs/studies.md and the README's section are
//!   written from, some taken from the cases' traces), without its wall times. YAML keeps every
//!   finite f64 bit for bit (shortest round-trip decimals) and writes non-finite values as `.nan`,
//!   `.inf`, `-.inf`, which JSON cannot.
//!
//! The check re-runs cases with the current FMU and compares each fresh row with the committed
//! row of the same id, column by column, byte for byte ([`row_differences`]).
use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context, Result};

use crate::report::Report;

/// The folder of the committed rows, relative to the repository root.
pub const RESULTS_DIR: &str = "scenarios/studies/results";
/// The committed report, in [`RESULTS_DIR`].
pub const REPORT_FILE: &str = "report.yaml";

/// The batch studies whose every case is committed: (file stem in [`RESULTS_DIR`], scenario in
/// `scenarios/`, label). The seed-difference runs are generated from the optima (see
/// `crate::studies::seed_difference_yaml`) and kept as `seed-differences.csv`.
pub const BATCH_STUDIES: [(&str, &str, &str); 5] = [
    ("combined", "combined.yaml", "combined matrix"),
    ("wing-cases", "wing-cases.yaml", "wing cases"),
    ("table3", "table3.yaml", "table 3"),
    ("sensor-power", "sensor-power.yaml", "sensor power"),
    ("currents", "currents.yaml", "currents"),
];
/// The stem of the seed-difference rows.
pub const SEED_DIFFERENCES: &str = "seed-differences";
/// The optimisations: (strategy, specification in `scenarios/`).
pub const OPTIMISATIONS: [(&str, &str); 2] = [("cgsm", "optimize-cgsm.yaml"), ("hgsm", "optimize-hgsm.yaml")];
/// The case of each optimisation the check runs again in full (the lowest sensor power).
pub const OPTIMISATION_SAMPLE: [usize; 1] = [0];

pub fn results_dir() -> PathBuf {
    crate::repo_root().join(RESULTS_DIR)
}

/// The report as committed: YAML, the wall times left out.
pub fn report_to_yaml(r: &Report) -> Result<String> {
    serde_saphyr::to_string(r).map_err(|e| anyhow!("writing the report as YAML: {e}"))
}

/// A report read back from [`report_to_yaml`]'s text; `path` names it in errors.
pub fn report_from_yaml(text: &str, path: &Path) -> Result<Report> {
    serde_saphyr::from_str(text).map_err(|e| anyhow!("{}: not a studies report: {e}", path.display()))
}

pub fn load_report(path: &Path) -> Result<Report> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading {} (written by `glider-studies run --docs`)", path.display()))?;
    report_from_yaml(&text, path)
}

/// Writes `path` whole or not at all: into a temporary file beside it, renamed into place.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension(format!(
        "{}.tmp",
        path.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default()
    ));
    let r = std::fs::write(&tmp, bytes).and_then(|_| std::fs::rename(&tmp, path));
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    r.with_context(|| format!("writing {}", path.display()))
}

/// Copies a table a run wrote into the results folder, atomically.
pub fn commit_table(from: &Path, to: &Path) -> Result<()> {
    let bytes = std::fs::read(from).with_context(|| format!("reading {}", from.display()))?;
    write_atomic(to, &bytes)
}

/// A CSV table: its header and its rows, fields as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

pub fn read_table(path: &Path) -> Result<Table> {
    let mut r = csv::ReaderBuilder::new()
        .flexible(true)
        .from_path(path)
        .with_context(|| format!("reading {}", path.display()))?;
    let header = r.headers().with_context(|| format!("{}", path.display()))?.iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.map(|x| x.iter().map(String::from).collect()))
        .collect::<Result<_, _>>()
        .with_context(|| format!("{}", path.display()))?;
    Ok(Table { header, rows })
}

/// Where the rows of `fresh` (a re-run of some cases) differ from the committed rows of the same
/// id (the first column): the header must be the same, every fresh row must have a committed row,
/// and each of its fields must be the committed field byte for byte. One message per differing
/// row, naming its first differing column with both values; empty when they agree.
pub fn row_differences(what: &str, committed: &Table, fresh: &Table) -> Vec<String> {
    if committed.header != fresh.header {
        let k = (0..committed.header.len().max(fresh.header.len()))
            .find(|&k| committed.header.get(k) != fresh.header.get(k))
            .unwrap_or(0);
        let (a, b) = (committed.header.get(k).map_or("(none)", |s| s), fresh.header.get(k).map_or("(none)", |s| s));
        return vec![format!("{what}: the columns differ at column {}: committed `{a}`, the re-run has `{b}`", k + 1)];
    }
    if fresh.rows.is_empty() {
        return vec![format!("{what}: the re-run gave no rows")];
    }
    let mut out = Vec::new();
    for row in &fresh.rows {
        let id = row.first().map_or("", |s| s.as_str());
        let Some(old) = committed.rows.iter().find(|r| r.first().map(|s| s.as_str()) == Some(id)) else {
            out.push(format!("{what}: case {id} has no committed row"));
            continue;
        };
        if let Some(k) = (0..old.len().max(row.len())).find(|&k| old.get(k) != row.get(k)) {
            let col = committed.header.get(k).map_or("(beyond the header)", |s| s.as_str());
            let (a, b) = (old.get(k).map_or("(none)", |s| s), row.get(k).map_or("(none)", |s| s));
            out.push(format!("{what}: case {id}, column {col}: committed `{a}`, the re-run gives `{b}`"));
        }
    }
    out
}

/// [`row_differences`] of the table `fresh` against the committed table `committed`, both files.
pub fn file_differences(what: &str, committed: &Path, fresh: &Path) -> Result<Vec<String>> {
    Ok(row_differences(what, &read_table(committed)?, &read_table(fresh)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::{CombinedSummary, OptRow, Table3Model};
    use crate::studies::{CurrentRow, PowerRow};

    fn table(rows: &[&[&str]]) -> Table {
        let v: Vec<Vec<String>> = rows.iter().map(|r| r.iter().map(|s| s.to_string()).collect()).collect();
        Table { header: v[0].clone(), rows: v[1..].to_vec() }
    }

    #[test]
    fn a_re_run_row_is_compared_byte_for_byte_with_the_committed_row_of_its_id() {
        let committed = table(&[&["id", "status", "f"], &["c0", "passed", "0.1"], &["c1", "passed", "0.2"]]);
        assert!(
            row_differences("t", &committed, &table(&[&["id", "status", "f"], &["c1", "passed", "0.2"]])).is_empty()
        );
        // the last digit of one metric
        let d = row_differences(
            "t",
            &committed,
            &table(&[&["id", "status", "f"], &["c1", "passed", "0.20000000000000004"]]),
        );
        assert_eq!(d, ["t: case c1, column f: committed `0.2`, the re-run gives `0.20000000000000004`"]);
        // the same number written otherwise is a difference too: the rows are compared as bytes
        assert_eq!(
            row_differences("t", &committed, &table(&[&["id", "status", "f"], &["c0", "passed", "1e-1"]])).len(),
            1
        );
        let d = row_differences("t", &committed, &table(&[&["id", "status", "f"], &["c9", "passed", "0.1"]]));
        assert_eq!(d, ["t: case c9 has no committed row"]);
        let d = row_differences("t", &committed, &table(&[&["id", "status", "g"], &["c0", "passed", "0.1"]]));
        assert_eq!(d, ["t: the columns differ at column 3: committed `f`, the re-run has `g`"]);
        let d = row_differences("t", &committed, &table(&[&["id", "status", "f"], &["c0", "passed"]]));
        assert_eq!(d, ["t: case c0, column f: committed `0.1`, the re-run gives `(none)`"]);
        assert_eq!(row_differences("t", &committed, &table(&[&["id", "status", "f"]])), ["t: the re-run gave no rows"]);
    }

    /// Every f64 of the report comes back with the same bits from its YAML, non-finite values,
    /// negative zero and subnormals included; the wall times are not kept.
    #[test]
    fn the_report_round_trips_through_yaml_bit_for_bit() {
        let awkward = [
            0.1,
            1.0 / 3.0,
            -0.0,
            5e-324,
            -2.5e-300,
            f64::MAX,
            123456789.12345678,
            0.30000000000000004,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut r = Report { seed_diff_power_w: 0.2, seed_sign: (1.697e-9, 6.62), ..Default::default() };
        let mut x = 0.7f64;
        for (k, &v) in awkward.iter().enumerate() {
            x = 3.9 * x * (1.0 - x);
            r.power.push(PowerRow {
                mode: 1 + (k % 2) as i32,
                power_w: v,
                cycle_time_s: x * 1e4,
                split_j: [v, x, -x, x * 1e-7, v],
                error: (k % 3 == 0).then(|| format!("line one: {v}\n  line two: \"quoted\", # not a comment")),
                ..Default::default()
            });
            r.currents.push(CurrentRow {
                profile: format!("p{k}"),
                glide_deg: v,
                horizontal_m_s: x,
                ..Default::default()
            });
            r.table3.push(Table3Model {
                group: format!("{k}"),
                cycle_time_s: v,
                range_m: x,
                f_m_per_j: -x,
                energy_j: v,
            });
        }
        r.optima.push(OptRow {
            mode: 2,
            power_w: 3.4,
            x: awkward.to_vec(),
            f: f64::NAN,
            evaluations: 401,
            converged: false,
            feasible: true,
            cycle_time_s: 1.0,
            range_m: 2.0,
            speed_m_s: 0.5,
            stopped: "budget (400 evaluations)".into(),
            at_bounds: vec!["engine.dive_ballast (min)".into()],
        });
        r.combined = Some(CombinedSummary {
            cases: 180,
            passed: 150,
            wall_s: 1.8,
            line: "combined matrix: wall 1.80 s".into(),
            by_wing: vec![(1, 0.1589, 30)],
            current_dv: vec![("along+0.1".into(), 0.1)],
            max_abs_pitch_deg: f64::NAN,
            ..Default::default()
        });
        let text = report_to_yaml(&r).unwrap();
        let back = report_from_yaml(&text, Path::new("report.yaml")).unwrap();
        let bits = |r: &Report| -> Vec<u64> {
            let mut v: Vec<f64> = vec![r.seed_diff_power_w, r.seed_sign.0, r.seed_sign.1];
            for p in &r.power {
                v.extend([p.power_w, p.cycle_time_s]);
                v.extend(p.split_j);
            }
            for c in &r.currents {
                v.extend([c.glide_deg, c.horizontal_m_s]);
            }
            for t in &r.table3 {
                v.extend([t.cycle_time_s, t.range_m, t.f_m_per_j, t.energy_j]);
            }
            v.extend(r.optima[0].x.iter().copied());
            v.push(r.optima[0].f);
            let c = r.combined.as_ref().unwrap();
            v.extend([c.by_wing[0].1, c.current_dv[0].1, c.max_abs_pitch_deg]);
            // NaN is NaN: its payload carries nothing a report prints or checks
            v.iter().map(|x| if x.is_nan() { f64::NAN.to_bits() } else { x.to_bits() }).collect()
        };
        assert_eq!(bits(&back), bits(&r));
        assert_eq!(
            back.power.iter().map(|p| p.error.clone()).collect::<Vec<_>>(),
            r.power.iter().map(|p| p.error.clone()).collect::<Vec<_>>()
        );
        let c = back.combined.as_ref().unwrap();
        assert_eq!((c.cases, c.passed, c.wall_s, c.line.as_str()), (180, 150, 0.0, ""), "the wall time is not kept");
        assert_eq!(report_to_yaml(&back).unwrap(), text, "written again, the same bytes");
    }

    /// The committed report reads back and writes again to the same bytes: it is what
    /// `glider-studies run --docs` wrote, not edited by hand into something it would not write.
    #[test]
    fn the_committed_report_is_the_text_the_writer_gives() {
        let path = results_dir().join(REPORT_FILE);
        let text = std::fs::read_to_string(&path).unwrap();
        let r = report_from_yaml(&text, &path).unwrap();
        assert!(!r.smoke && r.combined.is_some() && !r.optima.is_empty());
        assert_eq!(report_to_yaml(&r).unwrap(), text);
    }
}
