//! The findings report (docs/studies.md) written from a run, and the checks of the smoke run.
use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use crate::docs::SPEED_HEADING;
use crate::seeds::*;
use crate::studies::{crossings, crossover, peak_angle, CurrentRow, DiffRow, PowerRow, WingRow, SEED_VARIANTS};
use crate::waypoints::{self, WaypointRow};
use crate::Run;

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct CombinedSummary {
    pub cases: usize,
    pub passed: usize,
    /// Machine-dependent: not kept in the committed results (read back as 0).
    #[serde(skip)]
    pub wall_s: f64,
    pub failed_wing_cases: Vec<i32>,
    pub first_error: Option<String>,
    /// The run's one-line account (its wall time, its folder): not kept in the committed results.
    #[serde(skip)]
    pub line: String,
    /// (wing case, mean range per energy over powers, no current) for passed cases.
    pub by_wing: Vec<(i32, f64, usize)>,
    /// Horizontal speed change by the ±0.1 currents vs none, mean over passed cases, m/s.
    pub current_dv: Vec<(String, f64)>,
    /// The largest |pitch| of a passed case, deg.
    pub max_abs_pitch_deg: f64,
}

pub fn combined_summary(run: &Run) -> CombinedSummary {
    let passed = run.passed();
    let mut failed: Vec<i32> = run
        .results
        .iter()
        .filter(|r| r.status != fmu_runner::sim::CaseStatus::Passed)
        .map(|r| Run::param(r, "vehicle.wing_case") as i32)
        .collect();
    failed.sort();
    failed.dedup();
    let first_error = run.results.iter().find_map(|r| r.error.clone()).map(|e| e.chars().take(2000).collect());
    let mut by_wing = Vec::new();
    for wc in 1..=6 {
        let v: Vec<f64> = run
            .results
            .iter()
            .filter(|r| r.name.as_deref() == Some("none") && Run::param(r, "vehicle.wing_case") as i32 == wc)
            .map(|r| run.metric(r, "range_per_energy.final"))
            .filter(|v| v.is_finite())
            .collect();
        if !v.is_empty() {
            by_wing.push((wc, v.iter().sum::<f64>() / v.len() as f64, v.len()));
        }
    }
    let mut current_dv = Vec::new();
    for prof in ["along+0.1", "against-0.1", "sheared", "upwelling-0.01"] {
        let mut d = Vec::new();
        for r in run.results.iter().filter(|r| r.name.as_deref() == Some(prof)) {
            let base = run.results.iter().find(|b| {
                b.name.as_deref() == Some("none")
                    && Run::param(b, "vehicle.wing_case") == Run::param(r, "vehicle.wing_case")
                    && Run::param(b, "energy.sensor_power") == Run::param(r, "energy.sensor_power")
            });
            if let Some(b) = base {
                let v = run.metric(r, "velocity.horizontal.mean") - run.metric(b, "velocity.horizontal.mean");
                if v.is_finite() {
                    d.push(v);
                }
            }
        }
        if !d.is_empty() {
            current_dv.push((prof.to_string(), d.iter().sum::<f64>() / d.len() as f64));
        }
    }
    let max_abs_pitch_deg = run
        .results
        .iter()
        .flat_map(|r| [run.metric(r, "attitude.pitch.min"), run.metric(r, "attitude.pitch.max")])
        .filter(|v| v.is_finite())
        .fold(f64::NAN, |a, v| a.max(v.abs().to_degrees()));
    let line = format!(
        "combined matrix: {} case(s), {passed} passed, {}; wall {:.2} s, {:.1} cases/s; MCAP files and summary.csv in {}",
        run.results.len(),
        not_passed_account(&run.results),
        run.wall_s,
        run.results.len() as f64 / run.wall_s.max(1e-9),
        run.out.display()
    );
    CombinedSummary {
        cases: run.results.len(),
        passed,
        wall_s: run.wall_s,
        failed_wing_cases: failed,
        first_error,
        line,
        by_wing,
        current_dv,
        max_abs_pitch_deg,
    }
}

/// What the FMU says when it refuses a case at initialisation: the reason after "is not
/// attainable: " (or after the function's name), up to the first ": " that follows, so the
/// cases of one wing share one line.
fn refusal_reason(error: &str) -> Option<String> {
    let after = error.split_once("fmi2ExitInitializationMode: ")?.1;
    let after = after.split_once("is not attainable: ").map(|(_, r)| r).unwrap_or(after);
    let mut reason = after.split(": ").next().unwrap_or(after);
    // The runner's "(last FMU message: ...)" closes after a reason that ends the message.
    if reason.ends_with(')') && reason.matches(')').count() > reason.matches('(').count() {
        reason = &reason[..reason.len() - 1];
    }
    Some(reason.chars().take(160).collect())
}

/// The not-passed cases, said for what they are: refused by the FMU at initialisation (a
/// vehicle it cannot fly, with its reason and the wing cases, which the study expects), or
/// failed in flight (which it does not).
pub fn not_passed_account(results: &[fmu_runner::sim::CaseResult]) -> String {
    let mut refused: Vec<(String, Vec<i32>, usize)> = Vec::new();
    let mut failed = 0;
    for r in results.iter().filter(|r| r.status != fmu_runner::sim::CaseStatus::Passed) {
        match r.error.as_deref().filter(|_| r.steps == 0).and_then(refusal_reason) {
            Some(reason) => {
                let wing = Run::param(r, "vehicle.wing_case") as i32;
                match refused.iter_mut().find(|(why, _, _)| *why == reason) {
                    Some((_, wings, n)) => {
                        *n += 1;
                        if !wings.contains(&wing) {
                            wings.push(wing);
                        }
                    }
                    None => refused.push((reason, vec![wing], 1)),
                }
            }
            None => failed += 1,
        }
    }
    let total: usize = refused.iter().map(|r| r.2).sum();
    let mut s = format!("{total} refused by the FMU at initialisation");
    if total > 0 {
        let why: Vec<String> = refused
            .iter()
            .map(|(why, wings, n)| {
                let w: Vec<String> = wings.iter().map(|w| format!("{w:02}")).collect();
                format!("{n} of wing case {}: {why}", w.join(", "))
            })
            .collect();
        s.push_str(&format!(" (by design: it refuses a vehicle its autopilot cannot fly; {})", why.join("; ")));
    }
    s.push_str(&format!(", {failed} failed in flight"));
    s
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct OptRow {
    pub mode: i32,
    pub power_w: f64,
    /// engine.dive_ballast (m3), engine.climb_ballast (m3), dive pitch, climb pitch (rad).
    pub x: Vec<f64>,
    pub f: f64,
    pub evaluations: usize,
    pub converged: bool,
    pub feasible: bool,
    pub cycle_time_s: f64,
    pub range_m: f64,
    pub speed_m_s: f64,
    /// What stopped the search ("tolerance" or "budget (N evaluations)") and the parameters
    /// its optimum lies on a bound of.
    pub stopped: String,
    pub at_bounds: Vec<String>,
}

#[derive(Debug, Default, Serialize, Deserialize)]
pub struct Report {
    pub smoke: bool,
    /// Seed 000's choices one at a time, at each strategy's best known settings, at `seed_diff_power_w`.
    pub seed_diff: Vec<DiffRow>,
    pub seed_diff_power_w: f64,
    /// The mirrored-sign hull compressibility (1/Pa) and this model's buoyancy gain at 1000 m (N).
    pub seed_sign: (f64, f64),
    pub combined: Option<CombinedSummary>,
    pub wing: Vec<WingRow>,
    pub table3: Vec<Table3Model>,
    pub power: Vec<PowerRow>,
    pub optima: Vec<OptRow>,
    pub optimizer_speed: Vec<OptimizerSpeed>,
    pub currents: Vec<CurrentRow>,
    /// Waypoints in a cross current, one row a case.
    #[serde(default)]
    pub waypoints: Vec<WaypointRow>,
    pub wall: Vec<StudyWall>,
}

/// The model's cycle for one Table 3 group.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Table3Model {
    pub group: String,
    pub cycle_time_s: f64,
    pub range_m: f64,
    pub f_m_per_j: f64,
    pub energy_j: f64,
}

/// How long one strategy's optimisations took.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct OptimizerSpeed {
    pub strategy: String,
    pub optimisations: usize,
    pub evaluations: usize,
    /// Machine-dependent: not kept in the committed results (read back as 0).
    #[serde(skip)]
    pub wall_s: f64,
}

/// How long one study's batch took.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StudyWall {
    pub study: String,
    pub cases: usize,
    /// Machine-dependent: not kept in the committed results (read back as 0).
    #[serde(skip)]
    pub wall_s: f64,
}

fn f(v: f64, d: usize) -> String {
    if v.is_finite() {
        format!("{v:.d$}")
    } else {
        "—".into()
    }
}

/// A failed case's error in a few words: where a divergence happened, else the start of the text.
/// A failed case in a table cell: which envelope limit it left, or a stall, or the error's start.
fn failure_text(e: &str) -> String {
    if let Some(i) = e.find("flight envelope left") {
        let q = e[i..].split("): ").nth(1).and_then(|r| r.split(" = ").next()).unwrap_or("a limit");
        return format!("leaves the envelope ({q})");
    }
    short_error(e)
}

/// Seed 001 Table 4's ordering of the shifter travel, least first.
const SEED001_TRAVEL_ORDER: [u8; 6] = [6, 5, 1, 2, 3, 4];

/// An open-loop run that started on an unstable trim: what it did instead of a steady glide.
fn departs(pitch_range_deg: (f64, f64)) -> String {
    format!("departs (unstable trim; pitch {}° to {}°)", f(pitch_range_deg.0, 1), f(pitch_range_deg.1, 1))
}

fn short_error(e: &str) -> String {
    if let Some(i) = e.find("non-finite at t = ") {
        let t: String = e[i + 18..].chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
        return format!("diverged (state non-finite at t = {t} s)");
    }
    // a refusal at initialisation: its reason, without the FMI call and log prefixes
    if let Some(i) = e.find("is not attainable: ") {
        let reason = &e[i + 19..];
        return reason.split("; set autopilot.refuse_unstable").next().unwrap_or(reason).to_string();
    }
    e.chars().take(100).collect()
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

impl Report {
    fn travel(&self, case: u8) -> f64 {
        self.wing.iter().find(|w| w.case == case).map_or(f64::NAN, |w| w.travel)
    }

    /// Wing cases 01–06 by shifter travel, least first.
    fn travel_order(&self) -> Vec<u8> {
        let mut c: Vec<u8> = (1..=6).collect();
        c.sort_by(|a, b| self.travel(*a).total_cmp(&self.travel(*b)));
        c
    }

    /// The best range per energy known at each power: every optimum's trajectory re-priced at
    /// that power. The hotel load changes nothing but the energy (`E(P) = E(P_j) + (P - P_j) T_j`),
    /// so an optimum found at one power is a valid, exactly known point at every other power.
    /// Returns (power, F, the power whose optimum gives it).
    pub fn envelope(&self, mode: i32) -> Vec<(f64, f64, f64)> {
        let v: Vec<&OptRow> = self.optima.iter().filter(|o| o.mode == mode && o.f.is_finite() && o.f > 0.0).collect();
        let mut out: Vec<(f64, f64, f64)> = v
            .iter()
            .map(|o| {
                let p = o.power_w;
                v.iter()
                    .map(|j| {
                        let e = j.range_m / j.f + (p - j.power_w) * j.cycle_time_s;
                        (p, j.range_m / e, j.power_w)
                    })
                    .fold((p, f64::NEG_INFINITY, p), |a, b| if b.1 > a.1 { b } else { a })
            })
            .collect();
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }
    pub fn envelope_curve(&self, mode: i32) -> Vec<(f64, f64)> {
        self.envelope(mode).iter().map(|e| (e.0, e.1)).collect()
    }

    fn fixed_curve(&self, mode: i32) -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> =
            self.power.iter().filter(|o| o.mode == mode).map(|o| (o.power_w, o.f_m_per_j)).collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    }

    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# Trade studies: what the seeds state and what this model gives\n");
        let _ = writeln!(
            s,
            "Generated by `cargo run --release -p glider-studies -- run{}` from the scenarios in `scenarios/` \
             (run through the generic runner) — do not edit by hand. Seed numbers are quoted with their tags: \
             [T] table, [X] text/equation, [F] figure only (approximate), [C] computed from the seed's own equations. \
             Plots are in `docs/plots/` (PNG and SVG).{}\n",
            if self.smoke { " --smoke" } else { " --docs" },
            if self.smoke { " **This is a smoke run: reduced matrices and optimiser budgets.**" } else { "" }
        );
        let _ = writeln!(
            s,
            "The same run writes the result rows this report is made from to `scenarios/studies/results/`: each study's \
             `summary.csv` (no wall times), each optimisation's optima and the runs at them, and the derived report \
             (`report.yaml`, every number as the run gave it). The test command checks them in seconds with \
             `glider-studies check` (stage `scripts/test.d/50-studies.sh`): this report's sections 1–7 and the README's \
             trade-study section must be what the committed report gives, its key-number checks must pass, and the \
             current FMU, flying every case of the batch studies and of the seed-difference runs again, the waypoint \
             study's cases in still water, 0.1 m/s toward 090° and 0.3 m/s toward 180° again, and optimising \
             the lowest-power case of each strategy again in full, must give every committed row byte for byte. The \
             full run is the studies campaign (`scripts/campaign.d/studies.sh`), recorded in `docs/campaigns/studies.md`.\n"
        );

        self.wing_cases_section(&mut s);
        self.table3_section(&mut s);
        self.sensor_power_section(&mut s);
        self.optimiser_section(&mut s);
        self.currents_section(&mut s);
        self.combined_section(&mut s);
        self.waypoints_section(&mut s);
        self.speed_section(&mut s);
        s
    }

    /// Wing cases (seed 001, KMOU preset): Table 4 and Table 5 against the model.
    fn wing_cases_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 1. Wing cases (seed 001, KMOU preset) — `scenarios/wing-cases.yaml`\n");
        let _ = writeln!(
            s,
            "Steady glides at 0.4 m/s, ξ = ∓25° (Table 4 [T]). The model's piston offset `d_p1` and pitch come from its \
             steady-glide solution; the FMU reports the trim movable-mass position (`trim.movable_mass`) and then flies \
             the glide with the actuators held (600 s).\n"
        );
        let _ = writeln!(s, "| case | dive d_p1 seed / model (m) | dive d_m1 seed / model (m) | surf d_m1 seed / model (m) | travel seed / model (mm) | travel / case 04 seed / model | flown dive V (m/s), ξ (°) | trim stable |");
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        let t04m = self.travel(4);
        let t04s = TABLE4[3].travel_m();
        for w in &self.wing {
            let seed = table4(w.case);
            let (sp, sm, ssm, st) = seed.map_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN), |t| {
                (t.dive_d_p1_m, t.dive_d_m1_m, t.surf_d_m1_m, t.travel_m())
            });
            let _ = writeln!(
                s,
                "| {:02} | {} / {} | {} / {} | {} / {} | {} / {} | {} / {} | {}, {} | {} |",
                w.case,
                f(sp, 5),
                f(w.dive_d_p1, 5),
                f(sm, 5),
                f(w.dive_d_m1, 5),
                f(ssm, 5),
                f(w.surf_d_m1, 5),
                f(st * 1e3, 2),
                f(w.travel * 1e3, 2),
                f(st / t04s, 3),
                f(w.travel / t04m, 3),
                if w.dive_error.is_some() {
                    "refused (open-loop unstable)".into()
                } else if w.dive_glide_deg.abs() <= 90.0 {
                    f(w.dive_speed, 4)
                } else {
                    "diverged".into()
                },
                if w.dive_error.is_none() && w.dive_glide_deg.abs() <= 90.0 {
                    f(w.dive_glide_deg, 2)
                } else {
                    "—".into()
                },
                if w.stable_dive { "yes" } else { "no" }
            );
        }
        let m06 = self.travel(6) / t04m;
        let least = (1..=6u8).min_by(|a, b| self.travel(*a).total_cmp(&self.travel(*b))).unwrap_or(0);
        let order = self.travel_order();
        let order_text = order
            .iter()
            .map(|c| format!("{c:02} ({} mm)", f(self.travel(*c) * 1e3, 2)))
            .collect::<Vec<_>>()
            .join(" < ");
        let _ = writeln!(
            s,
            "\n**Travel ordering.** Seed 001 Table 4 [T]: 06 < 05 < 01 < 02 < 03 < 04. Model: {order_text} — {}.",
            if order == SEED001_TRAVEL_ORDER { "the same order" } else { "a different order" }
        );
        let _ = writeln!(
            s,
            "\n**Shifter travel.** Seed 001 (eq. 35 [X], Table 4 [C]): case 06 needs ≈ 51 % less travel than case 04 \
             (ratio 0.485). Model: case 06 / case 04 = {} ({} % less); the least travel of cases 01–06 is case {least:02}. \
             The piston offsets are a force balance only (ρπr² = 17.67 kg/m) and match Table 4 to {} m at most; the \
             movable-mass positions depend on the mass geometry seed 001 does not publish (the KMOU preset carries \
             designer values, docs/physics.md §9), so their absolute values differ from Table 4 while the ordering \
             follows the moment coefficient K_M of each wing position.\n",
            f(m06, 3),
            f(100.0 * (1.0 - m06), 1),
            f(
                self.wing
                    .iter()
                    .filter_map(|w| table4(w.case).map(|t| (w.dive_d_p1 - t.dive_d_p1_m).abs().max((w.surf_d_p1 - t.surf_d_p1_m).abs())))
                    .fold(0.0, f64::max),
                6
            )
        );
        let _ = writeln!(s, "Maximum-speed inputs (Table 5 [T]: ξ ≈ −35°, 2 kn). Model: inputs needed for a −35°, 1.029 m/s glide, clamped to the stroke (0.1 m) and the shifter travel (0.08 m), flown open loop for 600 s:\n");
        let _ = writeln!(s, "| case | seed d_p1, d_m1 (m) | seed ξ (°), V (m/s) | model needs d_p1, d_m1 (m) | saturated | model flown ξ (°), V (m/s) |");
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for w in self.wing.iter().filter(|w| w.case <= 6) {
            let t = table5(w.case).expect("cases 1-6");
            let _ = writeln!(
                s,
                "| {:02} | {}, {} | {}, {} | {}, {} | {} | {} |",
                w.case,
                t.d_p1_m,
                t.d_m1_m,
                t.glide_angle_deg,
                t.speed_m_s,
                f(w.fast_d_p1_needed, 4),
                f(w.fast_d_m1_needed, 4),
                if w.fast_saturated { "yes" } else { "no" },
                match &w.fast_error {
                    Some(e) => short_error(e),
                    None if !w.fast_stable => departs(w.fast_pitch_range_deg),
                    None => format!("{}, {}", f(w.fast_glide_deg, 2), f(w.fast_speed, 4)),
                }
            );
        }
        let _ = writeln!(s, "\nEqual inputs for all cases (case 01's maximum-speed inputs; seed Figs 13–15 [F] give no numbers, only that case 06 is fastest, widest-ranging and deepest):\n");
        let _ = writeln!(s, "| case | speed (m/s) | glide angle (°) | depth reached in 600 s (m) | range (m) |");
        let _ = writeln!(s, "|---|---|---|---|---|");
        for w in &self.wing {
            match &w.equal_error {
                Some(e) => {
                    let _ = writeln!(s, "| {:02} | {} | | | |", w.case, short_error(e));
                }
                None if !w.equal_stable => {
                    let _ = writeln!(s, "| {:02} | {} | | | |", w.case, departs(w.equal_pitch_range_deg));
                }
                None => {
                    let _ = writeln!(
                        s,
                        "| {:02} | {} | {} | {} | {} |",
                        w.case,
                        f(w.equal_speed, 4),
                        f(w.equal_glide_deg, 2),
                        f(w.equal_depth, 1),
                        f(w.equal_x, 1)
                    );
                }
            }
        }
        let ok: Vec<&WingRow> = self
            .wing
            .iter()
            .filter(|w| w.equal_error.is_none() && w.equal_stable && w.equal_speed.is_finite())
            .collect();
        let fastest = ok.iter().max_by(|a, b| a.equal_speed.total_cmp(&b.equal_speed)).map_or(0, |w| w.case);
        let deepest = ok.iter().max_by(|a, b| a.equal_depth.total_cmp(&b.equal_depth)).map_or(0, |w| w.case);
        let sat: Vec<String> =
            self.wing.iter().filter(|w| w.case <= 6 && w.fast_saturated).map(|w| format!("{:02}", w.case)).collect();
        let unstable: Vec<String> =
            self.wing.iter().filter(|w| !w.stable_dive).map(|w| format!("{:02}", w.case)).collect();
        let _ = writeln!(
            s,
            "\nWith equal inputs the fastest case is {fastest:02} and the deepest {deepest:02} (seed: case 06 for both [F]). \
             Table 5's saturation of cases 03/04 (both actuators at their limits) {}: the model's movable-mass positions are about half \
             the seed's (designer mass geometry), so no case needs more than the 0.08 m travel. \
             Cases {} have an open-loop unstable trim (K_M > 0 in seed 001 Table 2: the wing moment is destabilising, and the wing \
             sits too close to the centre of buoyancy to damp it, docs/physics.md); seed 001 reports that the open-loop responses \
             settle (Figs 18–19 [F]). In this plant the FMU refuses their steady glides (which hold the actuators), their open-loop \
             runs depart from the trim (no steady glide to report, their pitch range is given instead) and they are left out of \
             the fastest/deepest comparison; under the pitch autopilot case 02 flies and 03/04 are refused (§6).\n",
            if sat.is_empty() { "does not occur in the model".to_string() } else { format!("occurs in the model for cases {}", sat.join(", ")) },
            unstable.join(", ")
        );
        let _ = writeln!(s, "\n![shifter travel](plots/shifter-travel-per-wing-case.png)\n![equal inputs](plots/wing-cases-equal-inputs-glide-path.png)\n");
    }

    /// Seed 000 Table 3 against the model's cycles.
    fn table3_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 2. Seed 000 Table 3 — `scenarios/table3.yaml`\n");
        let _ = writeln!(s, "Table 2 settings, 0.75 W, paper bookkeeping (3.08 kJ attitude per cycle, 1.244 kJ per surfacing), one CGSM cycle.\n");
        let _ = writeln!(s, "| group | time seed sim / trial / model (min) | range seed sim / trial / model (m) | F seed sim / trial / model (m/J) | model energy (kJ) |");
        let _ = writeln!(s, "|---|---|---|---|---|");
        for m in &self.table3 {
            let (g, t, x, ff, e) = (&m.group, m.cycle_time_s, m.range_m, m.f_m_per_j, m.energy_j);
            let k = if g.ends_with('2') { 1 } else { 0 };
            let (a, b) = (TABLE3_SIM[k], TABLE3_TRIAL[k]);
            let _ = writeln!(
                s,
                "| {g} | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} |",
                a.time_min,
                b.time_min,
                f(t / 60.0, 1),
                a.range_m,
                b.range_m,
                f(x, 0),
                a.f_m_per_j,
                b.f_m_per_j,
                f(ff, 4),
                f(e / 1e3, 2)
            );
        }
        let _ = writeln!(
            s,
            "\nThe model integrates the glide with the physical sign of the buoyancy change with depth (docs/physics.md §2); the digest's \
             quasi-steady check of the same settings [C] gives 245.5 / 356.9 min of glide alone for groups 1 / 2, so the model's \
             times are expected to sit above Table 3's, more so for group 2. Seed 000 counts the range over 50–950 m of the dive (eq. 34), \
             the model counts the whole track surface to surface.\n"
        );
    }

    /// Range per energy against sensor power, CGSM and HGSM.
    fn sensor_power_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 3. Sensor power, CGSM vs HGSM at fixed settings — `scenarios/sensor-power.yaml`\n");
        let _ = writeln!(s, "Petrel-L, seed-000 group-1 settings (m_b1 = 780 g, m_b2 = 1060 g, ±17°), physical bookkeeping. Like with like: the CGSM on its second surface-to-surface cycle (the first starts from neutral), the HGSM on its first yo-yo (351 ↔ 1000 m, after the descent leg from the surface); each run ends when its measured cycle completes. Energy by subsystem per cycle from the traces.\n");
        let _ = writeln!(s, "| strategy | P (W) | cycle time (min) | range (m) | energy (kJ) | pump / valve / shifter / hotel / comm (kJ) | F (m/J) | mean speed (m/s) |");
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for p in &self.power {
            let sp = p.split_j.iter().map(|v| f(v / 1e3, 2)).collect::<Vec<_>>().join(" / ");
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                if p.mode == 1 { "CGSM" } else { "HGSM" },
                p.power_w,
                f(p.cycle_time_s / 60.0, 1),
                f(p.range_m, 0),
                f(p.energy_j / 1e3, 2),
                sp,
                f(p.f_m_per_j, 4),
                f(p.mean_speed_m_s, 3)
            );
        }
        let (fc, fh) = (self.fixed_curve(1), self.fixed_curve(2));
        let x_fixed = crossover(&fc, &fh);
        let _ = writeln!(
            s,
            "\nAt fixed settings F falls with power in both strategies (seed Fig 17 [F]: falls non-linearly). HGSM − CGSM at the lowest power: {} %; at the highest: {} %; sign change: {}.\n",
            fc.first().zip(fh.first()).map_or("—".into(), |(c, h)| f(pct(h.1, c.1), 1)),
            fc.last().zip(fh.last()).map_or("—".into(), |(c, h)| f(pct(h.1, c.1), 1)),
            x_fixed.map_or("none in the sweep".into(), |x| format!("{} W", f(x, 2)))
        );
    }

    /// The optimiser's optima and the envelope they sit on.
    fn optimiser_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 4. Optimum ballast and pitch per sensor power — `scenarios/optimize-cgsm.yaml`, `scenarios/optimize-hgsm.yaml`\n");
        let _ = writeln!(
            s,
            "Seed 000 §4–5 maximise F = X/E over m_b1, m_b2 and the glide angles with the interior penalty method [X]; here the runner's \
             `optimize` (bounded Nelder–Mead, exterior penalty on the constraints \"the measured cycle completed\" — the CGSM's second cycle, the HGSM's first yo-yo, each run ending with it, so no stop time binds — and \"no stall\") maximises \
             `range_per_energy` over m_b1, m_b2 (seed bounds, eqs 36–39 / 44–47) and the dive/climb pitch setpoints (8–35°).\n"
        );
        let _ = writeln!(s, "| strategy | P (W) | m_b1 (g) | m_b2 (g) | dive / climb pitch (°) | F (m/J) | best known F (m/J), from the optimum at | cycle time (min) | mean speed (m/s) | evaluations | stopped by | on a bound | feasible |");
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for o in &self.optima {
            let env = self.envelope(o.mode).into_iter().find(|e| e.0 == o.power_w).unwrap_or((
                o.power_w,
                f64::NAN,
                o.power_w,
            ));
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} / {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                if o.mode == 1 { "CGSM" } else { "HGSM" },
                o.power_w,
                f(o.x[0] * 1e6, 0),
                f(o.x[1] * 1e6, 0),
                f(o.x[2].to_degrees(), 1),
                f(o.x[3].to_degrees(), 1),
                f(o.f, 4),
                if env.2 == o.power_w {
                    format!("{} (itself)", f(env.1, 4))
                } else {
                    format!("{}, {} W", f(env.1, 4), env.2)
                },
                f(o.cycle_time_s / 60.0, 1),
                f(o.speed_m_s, 3),
                o.evaluations,
                o.stopped,
                if o.at_bounds.is_empty() { "—".to_string() } else { o.at_bounds.join(", ") },
                o.feasible
            );
        }
        let (ec, eh) = (self.envelope_curve(1), self.envelope_curve(2));
        let better: Vec<String> =
            ec.iter().zip(&eh).filter(|(c, h)| h.1 > c.1).map(|(c, _)| format!("{}", c.0)).collect();
        let crossings = crossings(&ec, &eh);
        let ballast = |m: i32, first: bool, k: usize| {
            let mut v: Vec<&OptRow> = self.optima.iter().filter(|o| o.mode == m).collect();
            v.sort_by(|a, b| a.power_w.total_cmp(&b.power_w));
            (if first { v.first() } else { v.last() }).map_or(f64::NAN, |o| o.x[k] * 1e6)
        };
        let low_speed = self
            .optima
            .iter()
            .filter(|o| o.mode == 1)
            .min_by(|a, b| a.power_w.total_cmp(&b.power_w))
            .map_or(f64::NAN, |o| o.speed_m_s);
        let _ = writeln!(
            s,
            "\n| trend | seed 000 | model |\n|---|---|---|\n\
             | optimal F falls with power | yes (Fig 17 [F]) | CGSM {} → {} m/J, HGSM {} → {} m/J |\n\
             | optimal ballast grows with power | m_b1, m_b2 rise ~linearly (Fig 17 [F]) | m_b1: CGSM {} → {} g, HGSM {} → {} g; m_b2: CGSM {} → {} g, HGSM {} → {} g |\n\
             | HGSM gain at 0.2 W (best known F) | +{HGSM_GAIN_AT_0_2_W_PCT} % [X] | {} % |\n\
             | HGSM better below | {CROSSOVER_W_SECTION5} W (§5) / {CROSSOVER_W_CONCLUSIONS} W (Conclusions) [X] | HGSM better at {} W; sign changes at {} |\n\
             | CGSM optimum speed at low power | {CGSM_LOW_POWER_SPEED_M_S} m/s below 0.4 W [X] | {} m/s at the lowest power |\n",
            ec.first().map_or("—".into(), |v| f(v.1, 4)),
            ec.last().map_or("—".into(), |v| f(v.1, 4)),
            eh.first().map_or("—".into(), |v| f(v.1, 4)),
            eh.last().map_or("—".into(), |v| f(v.1, 4)),
            f(ballast(1, true, 0), 0),
            f(ballast(1, false, 0), 0),
            f(ballast(2, true, 0), 0),
            f(ballast(2, false, 0), 0),
            f(ballast(1, true, 1), 0),
            f(ballast(1, false, 1), 0),
            f(ballast(2, true, 1), 0),
            f(ballast(2, false, 1), 0),
            ec.first().zip(eh.first()).map_or("—".into(), |(c, h)| f(pct(h.1, c.1), 1)),
            if better.is_empty() { "no power of the sweep".to_string() } else { better.join(", ") },
            if crossings.is_empty() { "none".to_string() } else { crossings.iter().map(|x| format!("{} W", f(*x, 2))).collect::<Vec<_>>().join(", ") },
            f(low_speed, 3)
        );
        let _ = writeln!(
            s,
            "The search is a 4-parameter Nelder–Mead with 4 starts × 2 searches and 400 evaluations per power; it does not meet its \
             tolerance within the budget (converged = false) and lands in different local optima at neighbouring powers. Because the \
             hotel load changes only the energy (E = E₀ + P·T), every optimum is re-priced exactly at every other power; the \
             \"best known F\" column is the best of them and is what the trend rows below use. Where it comes from another power, \
             the search at that power stopped short of it.\n"
        );
        let _ = writeln!(s, "{}\n", self.hgsm_explanation());
        let _ = writeln!(s, "{}", self.seed_differences());
        let _ = writeln!(s, "![range per energy](plots/range-per-energy-vs-sensor-power.png)\n![sawtooth](plots/sawtooth-cgsm-hgsm.png)\n");
    }

    /// Ocean currents (seed 004 and the UTP preset).
    fn currents_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 5. Currents (seed 004) — `scenarios/currents.yaml`\n");
        let _ = writeln!(s, "Petrel-L held on a steady dive at fixed net buoyancy (constant water, rigid hull) for 2000 s over pitch setpoints; mean horizontal speed over ground, mean sink rate.\n");
        let mut profiles: Vec<String> = Vec::new();
        for r in &self.currents {
            if !profiles.contains(&r.profile) {
                profiles.push(r.profile.clone());
            }
        }
        let _ = write!(s, "| glide angle (°) |");
        for p in &profiles {
            let _ = write!(s, " {p}: u (m/s), sink (m/s) |");
        }
        let _ = writeln!(s, "\n|---|{}", "---|".repeat(profiles.len()));
        let none: Vec<&CurrentRow> = self.currents.iter().filter(|r| r.profile == "none").collect();
        for n in &none {
            let _ = write!(s, "| {} |", f(n.glide_deg, 1));
            for p in &profiles {
                let r = self.currents.iter().find(|r| &r.profile == p && (r.glide_deg - n.glide_deg).abs() < 0.5);
                let _ = write!(
                    s,
                    " {} |",
                    r.map_or("—".into(), |r| format!("{}, {}", f(r.horizontal_m_s, 3), f(r.sink_m_s, 3)))
                );
            }
            let _ = writeln!(s);
        }
        let pk = peak_angle(&self.currents, "none");
        let (dv_along, dv_against) = self.current_change();
        let _ = writeln!(
            s,
            "\n| quantity | seed 004 | model |\n|---|---|---|\n\
             | glide angle of the largest horizontal speed | {UTP_PEAK_GLIDE_DEG}° [X] (35–36.5° for any quadratic polar [C]) | {}° ({} m/s) |\n\
             | horizontal-speed change by ±0.1 m/s | up to {}–{} % [X] (base speed not published) | {} / {} m/s, i.e. {} % / {} % at the peak |\n\
             | sink rate with a uniform current | \"decreases when U increases\" (Fig 7 [F]) | unchanged: max |Δ sink| = {} m/s |\n",
            pk.map_or("—".into(), |p| f(p.0, 1)),
            pk.map_or("—".into(), |p| f(p.1, 3)),
            UTP_CURRENT_CHANGE_PCT.0,
            UTP_CURRENT_CHANGE_PCT.1,
            f(dv_along, 4),
            f(dv_against, 4),
            pk.map_or("—".into(), |p| f(100.0 * dv_along / p.1, 1)),
            pk.map_or("—".into(), |p| f(100.0 * dv_against / p.1, 1)),
            f(self.sink_change(), 5)
        );
        let _ = writeln!(
            s,
            "A uniform current moves the water, not the glider through it: the motion relative to the water is unchanged, so the ground \
             speed shifts by exactly ±U and the sink rate not at all (seed 004's Fig 7 sink-rate change comes from rotating lift and drag \
             by Δγ, eqs 16–17, which docs/physics.md §5 does not use). Seed 004's ±16–17 % then implies a still-water horizontal speed of \
             ≈ 0.6 m/s (or 1.2 m/s if 17 % is the whole swing) [C]; at this model's peak the same ±0.1 m/s is ±{} %. The sheared profile \
             acts only while the glider is in the sheared layer (0–400 m) and the upwelling current reduces the sink rate by its own speed.\n",
            pk.map_or("—".into(), |p| f(100.0 * 0.1 / p.1, 1))
        );
        let _ = writeln!(s, "![currents](plots/horizontal-speed-vs-glide-angle-currents.png)\n");
    }

    /// The combined matrix: wing cases × sensor powers × currents.
    fn combined_section(&self, s: &mut String) {
        let _ = writeln!(s, "## 6. Combined matrix (README main job) — `scenarios/combined.yaml`\n");
        if let Some(c) = &self.combined {
            let _ = writeln!(
                s,
                "KMOU wing cases 01–06 × sensor powers × current profiles, CGSM, two cycles: {} cases, {} passed.\n",
                c.cases, c.passed
            );
            if !c.failed_wing_cases.is_empty() {
                let first = c.first_error.as_deref().unwrap_or_default();
                if first.contains("is not attainable: ") {
                    let _ = writeln!(
                        s,
                        "Failed cases are of wing case(s) {:?}, refused by the FMU at initialisation (docs/physics.md, pitch control). \
                         First refusal: {}\n",
                        c.failed_wing_cases,
                        short_error(first)
                    );
                } else {
                    let _ = writeln!(
                        s,
                        "Failed cases are of wing case(s) {:?}. First error: `{}`\n",
                        c.failed_wing_cases,
                        short_error(first)
                    );
                }
            }
            let _ = writeln!(
                s,
                "| wing case | mean range per energy over the powers, no current (m/J) | cases |\n|---|---|---|"
            );
            for (w, v, n) in &c.by_wing {
                let _ = writeln!(s, "| {w:02} | {} | {n} |", f(*v, 5));
            }
            let _ = writeln!(s, "\n| current | mean change of horizontal speed vs none (m/s) |\n|---|---|");
            for (p, v) in &c.current_dv {
                let _ = writeln!(s, "| {p} | {} |", f(*v, 4));
            }
            let _ = writeln!(s, "\n![combined sawtooth](plots/combined-sawtooth-per-wing-case.png)\n![combined F](plots/combined-range-per-energy-per-wing-case.png)\n");
        }
    }

    /// Waypoints in a cross current.
    fn waypoints_section(&self, s: &mut String) {
        if !self.waypoints.is_empty() {
            s.push_str(&waypoints::section(&self.waypoints));
        }
    }

    /// How fast the studies ran.
    fn speed_section(&self, s: &mut String) {
        let _ = writeln!(s, "{SPEED_HEADING}\n\n| study | cases | wall (s) | cases/s |\n|---|---|---|---|");
        for w in &self.wall {
            let (n, k, t) = (&w.study, w.cases, w.wall_s);
            let _ = writeln!(s, "| {n} | {k} | {} | {} |", f(t, 2), f(k as f64 / t.max(1e-9), 1));
        }
        let _ = writeln!(
            s,
            "\n| optimiser | optimisations | evaluations | wall (s) | evaluations/s |\n|---|---|---|---|---|"
        );
        for o in &self.optimizer_speed {
            let (n, k, e, w) = (&o.strategy, o.optimisations, o.evaluations, o.wall_s);
            let _ = writeln!(s, "| {n} | {k} | {e} | {} | {} |", f(w, 2), f(e as f64 / w.max(1e-9), 1));
        }
    }

    /// Seed 000's choices one at a time: the HGSM's gain over the CGSM at each strategy's best
    /// known settings under this model's physics, seed 000's booking, its sign of the buoyancy
    /// change, its range counted over 50–950 m, and all of them.
    fn seed_differences(&self) -> String {
        let mut s = String::new();
        if self.seed_diff.is_empty() {
            return s;
        }
        let label = |v: &str| match v {
            "physical" => "this model (physical booking and sign, whole track)",
            "paper" => "seed 000's booking (m_b1 through the valve, m_b2 through the pump)",
            "sign" => "seed 000's sign of the buoyancy change (the glider loses buoyancy with depth)",
            _ => "seed 000's booking and sign",
        };
        let _ = writeln!(
            s,
            "**Why the numbers differ from seed 000.** Each strategy flown again with seed 000's choices one at a time, at {} W, on \
             the measured cycles as above (CGSM: its second cycle; HGSM: its first yo-yo): at each strategy's best known settings \
             (above) and at the group-1 settings of §3. Seed 000 counts the range over 50–950 m of depth (eq. 34): those rows \
             count only the range flown inside that band, from the traces (10 s samples), with the whole cycle's energy. \
             The seed's sign: a hull compressibility of {:.3e} 1/Pa makes the glider lose at 1000 m the {} N it gains there in \
             this model.\n",
            self.seed_diff_power_w,
            self.seed_sign.0,
            f(self.seed_sign.1, 2)
        );
        for (settings, title) in [("best", "best known settings"), ("group-1", "group-1 settings (780 / 1060 g, ±17°)")]
        {
            let get = |m: i32, v: &str| {
                self.seed_diff.iter().find(|d| d.settings == settings && d.mode == m && d.variant == v)
            };
            let _ = writeln!(s, "| {title}: variant | CGSM F (m/J) | HGSM F (m/J) | HGSM − CGSM |\n|---|---|---|---|");
            let cell = |d: &DiffRow, band: bool| {
                if let Some(e) = &d.error {
                    failure_text(e)
                } else if !d.completed {
                    "stalls".to_string()
                } else {
                    f(if band { d.f_50_950_m_per_j } else { d.f_m_per_j }, 4)
                }
            };
            for v in SEED_VARIANTS {
                for band in [false, true] {
                    if band && !(v == "physical" || v == "both") {
                        continue;
                    }
                    let (Some(c), Some(h)) = (get(1, v), get(2, v)) else { continue };
                    let what =
                        if band { format!("{}, range over 50–950 m only", label(v)) } else { label(v).to_string() };
                    let gain = if c.completed && h.completed {
                        let (fc, fh) =
                            if band { (c.f_50_950_m_per_j, h.f_50_950_m_per_j) } else { (c.f_m_per_j, h.f_m_per_j) };
                        format!("{:+.1} %", pct(fh, fc))
                    } else {
                        "—".to_string()
                    };
                    let _ = writeln!(s, "| {what} | {} | {} | {gain} |", cell(c, band), cell(h, band));
                }
            }
            let _ = writeln!(s);
        }
        let unflown = self.seed_diff.iter().filter(|d| !d.completed).count();
        if unflown > 0 {
            let _ = writeln!(
                s,
                "Where a cell names a failure the measured cycle was not flown: with the seed's sign the glider is heavier at the \
                 bottom than at the surface, and the light ballast that is best in this physics cannot turn it there, so it sinks \
                 through the flight envelope's depth limit; the seed's own optimum under its sign would lie elsewhere. Seed 000 \
                 reports +{HGSM_GAIN_AT_0_2_W_PCT} % at 0.2 W.\n"
            );
        } else {
            let _ = writeln!(s, "Seed 000 reports +{HGSM_GAIN_AT_0_2_W_PCT} % at 0.2 W.\n");
        }
        s
    }

    fn hgsm_explanation(&self) -> String {
        let fixed = |m: i32| {
            let mut v: Vec<&PowerRow> = self.power.iter().filter(|p| p.mode == m).collect();
            v.sort_by(|a, b| a.power_w.total_cmp(&b.power_w));
            v.first().map(|p| (p.range_m, p.energy_j, p.split_j[0]))
        };
        // The best known point at the lowest power, re-priced from the optimum it comes from.
        let best = |m: i32| -> Option<(f64, f64, f64, f64, f64)> {
            let e = *self.envelope(m).first()?;
            let o = self.optima.iter().find(|o| o.mode == m && o.power_w == e.2)?;
            Some((e.0, o.range_m, o.range_m / e.1, o.x[0] * 1e6, o.x[1] * 1e6))
        };
        let mut s = String::new();
        if let (Some(c), Some(h)) = (fixed(1), fixed(2)) {
            s.push_str(&format!(
                "Why: at the group-1 settings (780/1060 g, outside the HGSM's own bounds) a CGSM cycle at the lowest power covers {} m for \
                 {} kJ ({} kJ of it pumping at 1000 m) and an HGSM yo-yo {} m for {} kJ ({} kJ pumping): with equal ballast the yo-yo \
                 pumps the same oil at the same depth and gains range from only 669 of the 1000 m, so it loses. ",
                f(c.0, 0),
                f(c.1 / 1e3, 1),
                f(c.2 / 1e3, 1),
                f(h.0, 0),
                f(h.1 / 1e3, 1),
                f(h.2 / 1e3, 1)
            ));
        }
        if let (Some(c), Some(h)) = (best(1), best(2)) {
            s.push_str(&format!(
                "With each strategy's own bounds the HGSM needs far less oil (neutral at its 331 m top): at {} W the best HGSM point \
                 (m_b1 {} g, m_b2 {} g) covers {} m per cycle for {} kJ, the best CGSM point (m_b1 {} g, m_b2 {} g) {} m for {} kJ. \
                 The saving is in buoyancy energy, which dominates at low power. ",
                c.0,
                f(h.3, 0),
                f(h.4, 0),
                f(h.1, 0),
                f(h.2 / 1e3, 1),
                f(c.3, 0),
                f(c.4, 0),
                f(c.1, 0),
                f(c.2 / 1e3, 1)
            ));
        }
        // How the HGSM's margin develops with the hotel load, from the best known points.
        let (ec, eh) = (self.envelope_curve(1), self.envelope_curve(2));
        if let (Some(cl), Some(hl), Some(ch), Some(hh)) = (ec.first(), eh.first(), ec.last(), eh.last()) {
            let (lo, hi) = (pct(hl.1, cl.1), pct(hh.1, ch.1));
            let x = crate::studies::crossings(&ec, &eh);
            if x.is_empty() {
                s.push_str(&format!(
                    "The HGSM's margin moves from {lo:+.1} % at {} W to {hi:+.1} % at {} W without changing sign, so seed 000's \
                     crossover (HGSM worse above {CROSSOVER_W_SECTION5}–{CROSSOVER_W_CONCLUSIONS} W) does not come out within these powers: \
                     as the hotel load grows the energy per metre is set more and more by the time per metre (P × cycle \
                     time / range), where the two strategies' optima are close, so the buoyancy saving counts for less but is not \
                     lost; with an optimiser that does not converge (above), a margin this small at high power is within its scatter.",
                    cl.0, ch.0
                ));
            } else {
                s.push_str(&format!(
                    "As the hotel load grows the time per metre (P × cycle time / range) outweighs the HGSM's buoyancy saving ({lo:+.1} % at {} W, {hi:+.1} % at {} W; \
                     sign change at {} W), as seed 000 §5 argues.",
                    cl.0,
                    ch.0,
                    x.iter().map(|w| format!("{w:.2}")).collect::<Vec<_>>().join(", ")
                ));
            }
        }
        s
    }

    /// The README's trade-study table and the combined matrix's paragraph, from this run: every
    /// number the README quotes about the studies is printed here, at the precision it is quoted
    /// (`glider-studies run --docs` writes it into the README, `--check-docs` compares).
    pub fn readme_section(&self) -> String {
        let mut s = String::from("| trend | seed | this model |\n|---|---|---|\n");
        self.readme_wing_rows(&mut s);
        self.readme_optimiser_rows(&mut s);
        self.readme_currents_and_table3_rows(&mut s);
        self.readme_combined_paragraph(&mut s);
        s
    }

    /// The README's rows on the wing cases: shifter travel and which cases fly.
    fn readme_wing_rows(&self, s: &mut String) {
        let (t4, t6) = (self.travel(4), self.travel(6));
        let order = self.travel_order();
        let least = order.first().copied().unwrap_or(0);
        let _ = writeln!(
            s,
            "| aft wing (case 06) needs the least shifter travel | ≈{} % less than case 04 (seed 001 eq. 35) | least of 01–06: {}; {} % less \
             (designer mass geometry: seed 001 does not publish it) |",
            f(100.0 * SHIFTER_SAVING_06_VS_04, 0),
            if least == 6 { "yes".to_string() } else { format!("no, case {least:02}") },
            f(100.0 * (1.0 - t6 / t4), 0)
        );
        let _ = writeln!(
            s,
            "| shifter travel ordering of the wing cases | {} (seed 001 Table 4) | {}: {} mm |",
            SEED001_TRAVEL_ORDER.map(|c| format!("{c:02}")).join(" < "),
            if order == SEED001_TRAVEL_ORDER { "the same" } else { "different" },
            order.iter().map(|&c| f(1e3 * self.travel(c), 1)).collect::<Vec<_>>().join(" < ")
        );
        if let Some(c) = &self.combined {
            let names = |v: &[i32]| v.iter().map(|w| format!("{w:02}")).collect::<Vec<_>>().join("/");
            let (refused, flown): (Vec<i32>, Vec<i32>) = (2..=4).partition(|w| c.failed_wing_cases.contains(w));
            let flies = match flown.len() {
                0 => String::new(),
                1 => format!("{} flies under its designed pitch loop", names(&flown)),
                _ => format!("{} fly under their designed pitch loops", names(&flown)),
            };
            let refusal = if refused.is_empty() {
                String::new()
            } else {
                format!(
                    "{} refused: no controller within the shifter's travel and speed stabilises them (docs/physics.md)",
                    names(&refused)
                )
            };
            let both = [flies, refusal].into_iter().filter(|t| !t.is_empty()).collect::<Vec<_>>().join("; ");
            let _ =
                writeln!(s, "| wing cases 02–04 (K_M > 0) fly a mission | all settle (seed 001 Figs 13–15) | {both} |");
        }
    }

    /// The README's rows on the optimiser: range per energy, ballasts, the HGSM's gain.
    fn readme_optimiser_rows(&self, s: &mut String) {
        let (ec, eh) = (self.envelope_curve(1), self.envelope_curve(2));
        let ends = |c: &[(f64, f64)]| match (c.first(), c.last()) {
            (Some(a), Some(b)) => format!("{} → {}", f(a.1, 4), f(b.1, 4)),
            _ => "—".into(),
        };
        let _ = writeln!(
            s,
            "| optimal range per energy falls with sensor power ({} → {} W) | yes (seed 000 Fig 17) | CGSM {} m/J, HGSM (on its yo-yo) {} m/J |",
            ec.first().map_or(f64::NAN, |p| p.0),
            ec.last().map_or(f64::NAN, |p| p.0),
            ends(&ec),
            ends(&eh)
        );
        let by_power = |m: i32| {
            let mut v: Vec<&OptRow> = self.optima.iter().filter(|o| o.mode == m).collect();
            v.sort_by(|a, b| a.power_w.total_cmp(&b.power_w));
            v
        };
        let grams = |m: i32, k: usize| {
            let v = by_power(m);
            let g: Vec<f64> = v.iter().map(|o| o.x[k] * 1e6).collect();
            let (lo, hi) = g.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &x| (a.0.min(x), a.1.max(x)));
            (g.first().copied().unwrap_or(f64::NAN), g.last().copied().unwrap_or(f64::NAN), lo, hi)
        };
        let range =
            |lo: f64, hi: f64| if f(lo, 0) == f(hi, 0) { f(lo, 0) } else { format!("{}–{}", f(lo, 0), f(hi, 0)) };
        let (cd, hd, cc, hc) = (grams(1, 0), grams(2, 0), grams(1, 1), grams(2, 1));
        let _ = writeln!(
            s,
            "| optimal dive ballast grows with sensor power | yes | CGSM {} → {} g, HGSM {} → {} g (the climb ballasts stay at or near their \
             lower bounds: CGSM {} g, HGSM {} g) |",
            f(cd.0, 0),
            f(cd.1, 0),
            f(hd.0, 0),
            f(hd.1, 0),
            range(cc.2, cc.3),
            range(hc.2, hc.3)
        );
        let crossing = crossings(&ec, &eh);
        let gain = ec.first().zip(eh.first()).map_or(f64::NAN, |(c, h)| pct(h.1, c.1));
        let diff_gain = |variant: &str, band: bool| {
            let get =
                |m: i32| self.seed_diff.iter().find(|d| d.settings == "best" && d.mode == m && d.variant == variant);
            match (get(1), get(2)) {
                (Some(c), Some(h)) if c.completed && h.completed => {
                    let (fc, fh) =
                        if band { (c.f_50_950_m_per_j, h.f_50_950_m_per_j) } else { (c.f_m_per_j, h.f_m_per_j) };
                    format!("{:+.1} %", pct(fh, fc))
                }
                _ => "—".into(),
            }
        };
        let _ = writeln!(
            s,
            "| HGSM beats CGSM at low power, loses at high | +{} % at 0.2 W, crossover {CROSSOVER_W_SECTION5} or {CROSSOVER_W_CONCLUSIONS} W | \
             {:+.1} % at {} W (CGSM on a surface-to-surface cycle, HGSM on a yo-yo), crossover at {}; seed 000's booking gives {}, its range \
             over 50–950 m {} (docs/studies.md §4) |",
            f(HGSM_GAIN_AT_0_2_W_PCT, 0),
            gain,
            ec.first().map_or(f64::NAN, |p| p.0),
            if crossing.is_empty() {
                "none in the sweep".to_string()
            } else {
                crossing.iter().map(|x| format!("{} W", f(*x, 2))).collect::<Vec<_>>().join(", ")
            },
            diff_gain("paper", false),
            diff_gain("physical", true)
        );
    }

    /// The README's rows on the currents and on Table 3.
    fn readme_currents_and_table3_rows(&self, s: &mut String) {
        let (along, against) = self.current_change();
        let pk = peak_angle(&self.currents, "none");
        let exact = (along - 0.1).abs() < 5e-4 && (against + 0.1).abs() < 5e-4;
        let sink = self.sink_change();
        let _ = writeln!(
            s,
            "| ±0.1 m/s current along/against track | horizontal speed ±{}–{} % (seed 004) | {} {along:+.3} / {against:+.3} m/s over ground (±{} % at the {}° peak); \
             sink rate {} |",
            UTP_CURRENT_CHANGE_PCT.0,
            UTP_CURRENT_CHANGE_PCT.1,
            if exact { "exactly" } else { "by" },
            pk.map_or("—".into(), |p| f(100.0 * 0.1 / p.1, 0)),
            pk.map_or("—".into(), |p| f(p.0, 1)),
            if sink < 5e-5 { "unchanged".to_string() } else { format!("changes by up to {} m/s", f(sink, 4)) }
        );
        for (seed, model) in TABLE3_SIM.iter().zip(&self.table3).take(1) {
            let _ = writeln!(
                s,
                "| Petrel-L Table 3, group {} | {} min, {} m, {} m/J | {} min, {} m, {} m/J (physical sign of the buoyancy gain) |",
                seed.group,
                seed.time_min,
                seed.range_m,
                seed.f_m_per_j,
                f(model.cycle_time_s / 60.0, 1),
                f(model.range_m, 0),
                f(model.f_m_per_j, 4)
            );
        }
    }

    /// The README's paragraph on the combined matrix.
    fn readme_combined_paragraph(&self, s: &mut String) {
        if let Some(c) = &self.combined {
            let flown: Vec<String> = c.by_wing.iter().map(|w| format!("{:02}", w.0)).collect();
            let refused = c.cases - c.passed;
            let _ = write!(
                s,
                "\nThe combined matrix (`scenarios/combined.yaml`: KMOU wing cases 01–06 × 6 sensor powers × 5 current profiles, CGSM, \
                 {} cases) flies wing cases {} ({} cases). The {refused} cases of wing case(s) {} are `failed` rows whose reason is the \
                 FMU's refusal at initialisation: with a destabilising wing moment (K_M > 0, seed 001 Table 2) and the wing's lift \
                 centre on or ahead of the centre of buoyancy, the derived pitch damping is nearly nil and no pitch controller within \
                 the shifter's ±0.08 m travel at 5 mm/s stabilises them (the numbers are in `docs/physics.md`). No case tumbles into \
                 the table: the largest |pitch| of a flown case is {}° (the flight envelope fails a case beyond {}°).\n",
                c.cases,
                flown.join(", "),
                c.passed,
                c.failed_wing_cases.iter().map(|w| format!("{w:02}")).collect::<Vec<_>>().join(", "),
                f(c.max_abs_pitch_deg, 1),
                f(glider::envelope::DEFAULT_MAX_PITCH_RAD.to_degrees(), 0)
            );
        }
    }

    /// Mean change of horizontal speed by the along / against currents over the angles, m/s.
    pub fn current_change(&self) -> (f64, f64) {
        let d = |prof: &str| {
            let v: Vec<f64> = self
                .currents
                .iter()
                .filter(|r| r.profile == prof)
                .filter_map(|r| {
                    self.currents
                        .iter()
                        .find(|n| n.profile == "none" && (n.glide_deg - r.glide_deg).abs() < 0.5)
                        .map(|n| r.horizontal_m_s - n.horizontal_m_s)
                })
                .collect();
            if v.is_empty() {
                f64::NAN
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        };
        (d("along+0.1"), d("against-0.1"))
    }

    fn sink_change(&self) -> f64 {
        self.currents
            .iter()
            .filter(|r| r.profile == "along+0.1" || r.profile == "against-0.1")
            .filter_map(|r| {
                self.currents
                    .iter()
                    .find(|n| n.profile == "none" && (n.glide_deg - r.glide_deg).abs() < 0.5)
                    .map(|n| (r.sink_m_s - n.sink_m_s).abs())
            })
            .fold(0.0, f64::max)
    }

    /// The key numbers the smoke run asserts; each failure is a sentence with the numbers.
    pub fn checks(&self) -> Vec<String> {
        let mut bad = Vec::new();
        // Wing cases: Table 4 piston offsets (force balance), flown steady glides, the travel trend.
        for w in &self.wing {
            if let Some(t) = table4(w.case) {
                if !((w.dive_d_p1 - t.dive_d_p1_m).abs() < 1e-4 && (w.surf_d_p1 - t.surf_d_p1_m).abs() < 1e-4) {
                    bad.push(format!(
                        "case {:02}: piston offsets {:.5}/{:.5} m vs Table 4 {:.5}/{:.5} m (> 1e-4 m apart)",
                        w.case, w.dive_d_p1, w.surf_d_p1, t.dive_d_p1_m, t.surf_d_p1_m
                    ));
                }
            }
            if w.stable_dive && !((w.dive_speed - 0.4).abs() < 0.01 && (w.dive_glide_deg + 25.0).abs() < 0.5) {
                bad.push(format!(
                    "case {:02}: the steady dive flew at {:.4} m/s, {:.2}° instead of 0.4 m/s, -25°",
                    w.case, w.dive_speed, w.dive_glide_deg
                ));
            }
        }
        if !self.wing.is_empty() {
            let t: Vec<f64> = (1..=6u8).map(|c| self.travel(c)).collect();
            let least = (0..6).min_by(|&a, &b| t[a].total_cmp(&t[b])).unwrap_or(0) + 1;
            if least != 6 {
                bad.push(format!(
                    "the least shifter travel of cases 01-06 is case {least:02}, not the aft wing 06 (travels {t:?})"
                ));
            }
            if self.travel_order() != SEED001_TRAVEL_ORDER {
                bad.push(format!(
                    "shifter travel order of cases 01-06 is {:?}, seed 001 Table 4 has {SEED001_TRAVEL_ORDER:?}",
                    self.travel_order()
                ));
            }
            let r = t[5] / t[3];
            if r.is_nan() || r >= 0.75 {
                bad.push(format!("case 06 / case 04 shifter travel is {r:.3}; seed 001 has 0.485 (51 % less)"));
            }
        }
        // Like with like: the CGSM measured on a surface-to-surface cycle, the HGSM on a yo-yo.
        for p in &self.power {
            let want = if p.mode == 1 { 1 } else { 3 };
            if p.error.is_none() && p.kind != want {
                bad.push(format!(
                    "sensor power: strategy {} at {} W measured a cycle of kind {} (want {want})",
                    p.mode, p.power_w, p.kind
                ));
            }
        }
        // Sensor power at fixed settings: F falls with power.
        for m in [1, 2] {
            let c = self.fixed_curve(m);
            if c.len() >= 2 && !c.windows(2).all(|w| w[1].1 < w[0].1) {
                bad.push(format!("strategy {m}: range per energy does not fall with sensor power: {c:?}"));
            }
            if c.iter().any(|p| !(p.1 > 0.0 && p.1 < F_AXIS_MAX_M_PER_J)) {
                bad.push(format!("strategy {m}: range per energy outside seed 000's 0-0.25 m/J axis: {c:?}"));
            }
        }
        // The hotel load changes only the energy (the basis of the re-priced "best known F").
        for m in [1, 2] {
            let mut v: Vec<&PowerRow> = self.power.iter().filter(|p| p.mode == m && p.energy_j.is_finite()).collect();
            v.sort_by(|a, b| a.power_w.total_cmp(&b.power_w));
            for w in v.windows(2) {
                let predicted = w[0].energy_j + (w[1].power_w - w[0].power_w) * w[0].cycle_time_s;
                if !((w[1].energy_j - predicted).abs() < 0.01 * w[1].energy_j
                    && (w[1].cycle_time_s - w[0].cycle_time_s).abs() < 1.0)
                {
                    bad.push(format!(
                        "strategy {m}: the cycle at {} W does not differ from {} W by the hotel energy only (E {:.0} J, predicted {:.0} J; T {:.0} / {:.0} s)",
                        w[1].power_w, w[0].power_w, w[1].energy_j, predicted, w[1].cycle_time_s, w[0].cycle_time_s
                    ));
                }
            }
        }
        // Optimiser: feasible, never worse than the fixed settings (CGSM, same bounds), trends.
        for o in &self.optima {
            if !o.feasible {
                bad.push(format!("optimum of strategy {} at {} W is infeasible", o.mode, o.power_w));
            }
            if o.mode == 1 {
                if let Some(p) = self.power.iter().find(|p| p.mode == 1 && p.power_w == o.power_w) {
                    if o.f < p.f_m_per_j * (1.0 - 1e-9) {
                        bad.push(format!(
                            "CGSM optimum at {} W ({:.5} m/J) is worse than the start settings ({:.5} m/J)",
                            o.power_w, o.f, p.f_m_per_j
                        ));
                    }
                }
            }
        }
        for m in [1, 2] {
            let mut v: Vec<&OptRow> = self.optima.iter().filter(|o| o.mode == m).collect();
            v.sort_by(|a, b| a.power_w.total_cmp(&b.power_w));
            if v.len() >= 2 {
                let (a, b) = (v[0], v[v.len() - 1]);
                if b.f.is_nan() || a.f.is_nan() || b.f >= a.f {
                    bad.push(format!(
                        "strategy {m}: optimal F does not fall with power ({} W: {:.5}, {} W: {:.5})",
                        a.power_w, a.f, b.power_w, b.f
                    ));
                }
                let (sb, sa) = (b.x[0] + b.x[1], a.x[0] + a.x[1]);
                if sb.is_nan() || sa.is_nan() || sb <= sa {
                    bad.push(format!(
                        "strategy {m}: optimal ballast m_b1 + m_b2 does not grow with power ({} W: {:.0} g, {} W: {:.0} g)",
                        a.power_w,
                        (a.x[0] + a.x[1]) * 1e6,
                        b.power_w,
                        (b.x[0] + b.x[1]) * 1e6
                    ));
                }
            }
        }
        // Currents: a uniform current shifts the ground speed by U and leaves the sink rate alone.
        let (a, b) = self.current_change();
        if !self.currents.is_empty() {
            if !((a - 0.1).abs() < 2e-3 && (b + 0.1).abs() < 2e-3) {
                bad.push(format!(
                    "±0.1 m/s currents changed the horizontal speed by {a:.4} / {b:.4} m/s (expected ±0.1)"
                ));
            }
            if self.sink_change() > 1e-3 {
                bad.push(format!(
                    "a uniform horizontal current changed the sink rate by {:.5} m/s",
                    self.sink_change()
                ));
            }
            if let Some((x, _)) = peak_angle(&self.currents, "none") {
                if !(30.0..=38.0).contains(&x) {
                    bad.push(format!(
                        "largest horizontal speed at a glide angle of {x:.1}°; seed 004 33°, quadratic polars 35-36.5°"
                    ));
                }
            }
        }
        bad.extend(waypoints::checks(&self.waypoints));
        if let Some(c) = &self.combined {
            for w in [1, 5, 6] {
                if c.failed_wing_cases.contains(&w) {
                    bad.push(format!(
                        "combined matrix: wing case {w:02} failed ({})",
                        c.first_error.clone().unwrap_or_default()
                    ));
                }
            }
        }
        bad
    }
}

#[cfg(test)]
mod account_tests {
    use super::*;
    use fmu_runner::sim::{CaseResult, CaseStatus};

    fn row(wing: i32, status: CaseStatus, steps: u64, error: Option<&str>) -> CaseResult {
        CaseResult {
            index: 0,
            id: String::new(),
            name: None,
            parameters: vec![("vehicle.wing_case".into(), wing.to_string())],
            status,
            error: error.map(String::from),
            end: String::new(),
            final_time_s: 0.0,
            steps,
            wall_time_s: 0.0,
            metrics: Vec::new(),
            fingerprint: String::new(),
            reused: false,
            output_full: false,
        }
    }

    #[test]
    fn refusals_are_told_apart_from_failures_in_flight_with_their_reason_and_wing_cases() {
        let refusal = |w: i32| {
            format!("fmi2ExitInitializationMode returned fmi2Error (last FMU message: [c] [Error] [logStatusError] fmi2ExitInitializationMode: the parameters do not give a valid model: parameter `vehicle.wing_case` = {w} is not attainable: KMOU wing case 0{w} cannot be flown by the pitch autopilot (travel ±0.08 m): its trim at -35.0° has the eigenvalue +0.46 1/s)")
        };
        let rows = vec![
            row(1, CaseStatus::Passed, 100, None),
            row(3, CaseStatus::Failed, 0, Some(&refusal(3))),
            row(3, CaseStatus::Failed, 0, Some(&refusal(3))),
            row(4, CaseStatus::Failed, 0, Some(&refusal(4))),
            row(2, CaseStatus::Failed, 812, Some("fmi2DoStep returned fmi2Error at t = 812 s")),
        ];
        assert_eq!(
            not_passed_account(&rows),
            "3 refused by the FMU at initialisation (by design: it refuses a vehicle its autopilot cannot fly; \
             2 of wing case 03: KMOU wing case 03 cannot be flown by the pitch autopilot (travel ±0.08 m); \
             1 of wing case 04: KMOU wing case 04 cannot be flown by the pitch autopilot (travel ±0.08 m)), 1 failed in flight"
        );
        assert_eq!(not_passed_account(&rows[..1]), "0 refused by the FMU at initialisation, 0 failed in flight");
        let unclosed = "x (last FMU message: fmi2ExitInitializationMode: bad value (3))";
        assert_eq!(refusal_reason(unclosed).as_deref(), Some("bad value (3)"));
    }
}
