//! Shards of a study: which of the planned cases one worker of a scheduler array runs.
//!
//! The plan lists a study's cases in one canonical order, case `k = 0, 1, 2, …`. Shard `i/N` runs
//! exactly the cases with `k mod N = i`, so the `N` shards `0/N … (N-1)/N` together run every case
//! exactly once, and no two shards ever share a case (nor an output file).
//!
//! `--shard auto` reads `i` and `N` from the scheduler's environment ([`Shard::auto`]):
//!
//! | scheduler | index | count |
//! |---|---|---|
//! | Slurm array job | `SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN` (÷ `SLURM_ARRAY_TASK_STEP`) | `SLURM_ARRAY_TASK_COUNT`, checked against `MIN`/`MAX`/`STEP` |
//! | Kubernetes Indexed Job | `JOB_COMPLETION_INDEX` | `--shard-count N` (the Job's `completions`) |
//! | AWS Batch array job | `AWS_BATCH_JOB_ARRAY_INDEX` | `--shard-count N` (the array `size`) |
//!
//! With `--shard-count N` on Slurm, the array task id *is* the shard index (ids `0..N-1`), so a
//! subset of the shards can be resubmitted on its own (`sbatch --array=2` reruns shard `2/N`).
//!
//! A missing, malformed or inconsistent variable is an error that names it; there is no silent
//! fallback to a single shard. The environment is passed in as a lookup function, so callers (and
//! tests) choose between the process environment ([`process_env`]) and a map.

use std::fmt;
use std::str::FromStr;

/// One shard `index/count` of a study: the cases `k` with `k mod count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    index: usize,
    count: usize,
}

/// What `--shard` was given: a fixed `i/N`, or `auto` (resolved from the scheduler's environment).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShardSpec {
    Fixed(Shard),
    Auto,
}

/// Slurm's array variables, read for `--shard auto`.
pub const SLURM_ARRAY_TASK_ID: &str = "SLURM_ARRAY_TASK_ID";
pub const SLURM_ARRAY_TASK_COUNT: &str = "SLURM_ARRAY_TASK_COUNT";
pub const SLURM_ARRAY_TASK_MIN: &str = "SLURM_ARRAY_TASK_MIN";
pub const SLURM_ARRAY_TASK_MAX: &str = "SLURM_ARRAY_TASK_MAX";
pub const SLURM_ARRAY_TASK_STEP: &str = "SLURM_ARRAY_TASK_STEP";
/// Slurm's per-task CPU count (`sbatch --cpus-per-task`), read by [`threads_from_env`].
pub const SLURM_CPUS_PER_TASK: &str = "SLURM_CPUS_PER_TASK";
/// The Kubernetes Indexed Job's pod index (`completionMode: Indexed`).
pub const JOB_COMPLETION_INDEX: &str = "JOB_COMPLETION_INDEX";
/// The AWS Batch array job's child index.
pub const AWS_BATCH_JOB_ARRAY_INDEX: &str = "AWS_BATCH_JOB_ARRAY_INDEX";

const ALLOWED: &str = "allowed: i/N with whole numbers 0 <= i < N (e.g. 0/4, 1/4, 2/4, 3/4), or auto";

/// Why a shard could not be parsed or resolved. Every message names the input or the variable,
/// its value, and what is allowed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ShardError {
    /// `--shard` text that is not `i/N` with `0 <= i < N`, nor `auto`.
    #[error("invalid --shard {input:?}: {reason}; {ALLOWED}")]
    Syntax { input: String, reason: String },
    /// `--shard-count 0`.
    #[error("invalid --shard-count 0: a study needs at least 1 shard; allowed: a whole number N >= 1")]
    ZeroCount,
    /// `--shard i/N` together with a `--shard-count` other than `N`.
    #[error("--shard {shard} disagrees with --shard-count {count}: give one of them, or the same N in both")]
    CountMismatch { shard: Shard, count: usize },
    /// `--shard auto` outside any scheduler array this module knows.
    #[error(
        "--shard auto: no scheduler array variable is set (looked for {SLURM_ARRAY_TASK_ID} of a Slurm \
         array job, {JOB_COMPLETION_INDEX} of a Kubernetes Indexed Job, {AWS_BATCH_JOB_ARRAY_INDEX} of an \
         AWS Batch array job){hint}; outside an array job use --shard i/N"
    )]
    NoScheduler { hint: String },
    /// A scheduler variable that is set but is not a whole number in range.
    #[error("environment variable {var}={value:?} {reason}")]
    BadVar { var: &'static str, value: String, reason: String },
    /// The scheduler gave an index but this module needs the shard count from the command line.
    #[error(
        "--shard auto: {var}={value:?} gives this worker's index but not the number of workers; \
         pass --shard-count N ({what})"
    )]
    MissingCount { var: &'static str, value: String, what: &'static str },
    /// Variables that contradict each other (or `--shard-count`).
    #[error("--shard auto: inconsistent scheduler environment: {0}")]
    Inconsistent(String),
}

impl Shard {
    /// The single shard that runs every case.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Shard `index/count`; `count >= 1` and `index < count`.
    pub fn new(index: usize, count: usize) -> Result<Shard, ShardError> {
        if count == 0 {
            return Err(ShardError::Syntax {
                input: format!("{index}/{count}"),
                reason: "the shard count N must be at least 1".into(),
            });
        }
        if index >= count {
            return Err(ShardError::Syntax {
                input: format!("{index}/{count}"),
                reason: format!("index {index} is not below the count {count}"),
            });
        }
        Ok(Shard { index, count })
    }

    /// This shard's index `i` (0-based).
    pub fn index(&self) -> usize {
        self.index
    }

    /// The number of shards `N`.
    pub fn count(&self) -> usize {
        self.count
    }

    /// True when case `k` (its position in the plan's canonical order) belongs to this shard.
    pub fn contains(&self, k: usize) -> bool {
        k % self.count == self.index
    }

    /// The items of this shard, in order: those at positions `k` with `k mod N = i`.
    pub fn select<I: IntoIterator>(&self, items: I) -> impl Iterator<Item = I::Item> {
        let shard = *self;
        items.into_iter().enumerate().filter(move |(k, _)| shard.contains(*k)).map(|(_, item)| item)
    }

    /// The positions of this shard's cases in a study of `total` cases: `i, i + N, i + 2N, …`.
    pub fn indices(&self, total: usize) -> impl Iterator<Item = usize> {
        (self.index..total).step_by(self.count)
    }

    /// How many of a study's `total` cases this shard runs.
    pub fn len_of(&self, total: usize) -> usize {
        if total > self.index {
            (total - self.index - 1) / self.count + 1
        } else {
            0
        }
    }

    /// The shard given by the scheduler's environment (`--shard auto`), looked up through `env`.
    /// `explicit_count` is `--shard-count`: required for Kubernetes and AWS Batch, and checked
    /// against Slurm's own count when given there.
    pub fn auto<F>(env: F, explicit_count: Option<usize>) -> Result<Shard, ShardError>
    where
        F: Fn(&str) -> Option<String>,
    {
        if explicit_count == Some(0) {
            return Err(ShardError::ZeroCount);
        }
        let present: Vec<(&'static str, String)> =
            [SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX]
                .into_iter()
                .filter_map(|var| env(var).map(|v| (var, v)))
                .collect();
        match present.as_slice() {
            [] => Err(ShardError::NoScheduler { hint: no_scheduler_hint(&env) }),
            [(SLURM_ARRAY_TASK_ID, id)] => slurm_shard(&env, id, explicit_count),
            [(var, value)] => {
                let what =
                    if *var == JOB_COMPLETION_INDEX { "the Job's spec.completions" } else { "the array job's size" };
                let Some(count) = explicit_count else {
                    return Err(ShardError::MissingCount { var, value: value.clone(), what });
                };
                let index = whole(var, value)?;
                if index >= count {
                    return Err(ShardError::Inconsistent(format!(
                        "{var}={index} is not below --shard-count {count}; the index runs 0..{} \
                         when there are {count} workers",
                        count - 1
                    )));
                }
                Ok(Shard { index, count })
            }
            several => Err(ShardError::Inconsistent(format!(
                "more than one scheduler's array index is set ({}); unset all but one, or use --shard i/N",
                several.iter().map(|(var, value)| format!("{var}={value}")).collect::<Vec<_>>().join(", ")
            ))),
        }
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    /// Parses `i/N`: two whole numbers (ASCII digits only, no sign, no spaces), `0 <= i < N`.
    fn from_str(input: &str) -> Result<Shard, ShardError> {
        let syntax = |reason: String| ShardError::Syntax { input: input.to_string(), reason };
        let Some((index, count)) = input.split_once('/') else {
            return Err(syntax("there is no '/' between the index i and the count N".into()));
        };
        let number = |part: &str, what: &str| -> Result<usize, ShardError> {
            if part.is_empty() {
                return Err(syntax(format!("the {what} is empty")));
            }
            if !part.bytes().all(|b| b.is_ascii_digit()) {
                let reason = if part.starts_with('-') {
                    format!("the {what} {part:?} is negative")
                } else {
                    format!("the {what} {part:?} is not a whole number")
                };
                return Err(syntax(reason));
            }
            part.parse().map_err(|_| syntax(format!("the {what} {part:?} is too large")))
        };
        let index = number(index, "index i")?;
        let count = number(count, "count N")?;
        if count == 0 {
            return Err(syntax("the count N must be at least 1".into()));
        }
        if index >= count {
            return Err(syntax(format!("the index {index} is not below the count {count}")));
        }
        Ok(Shard { index, count })
    }
}

impl ShardSpec {
    /// The shard this worker runs: a fixed `i/N` (checked against `--shard-count` if both are
    /// given), or the scheduler's, looked up through `env`.
    pub fn resolve<F>(&self, env: F, explicit_count: Option<usize>) -> Result<Shard, ShardError>
    where
        F: Fn(&str) -> Option<String>,
    {
        match *self {
            ShardSpec::Auto => Shard::auto(env, explicit_count),
            ShardSpec::Fixed(shard) => match explicit_count {
                Some(0) => Err(ShardError::ZeroCount),
                Some(count) if count != shard.count => Err(ShardError::CountMismatch { shard, count }),
                _ => Ok(shard),
            },
        }
    }
}

impl fmt::Display for ShardSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShardSpec::Fixed(shard) => shard.fmt(f),
            ShardSpec::Auto => f.write_str("auto"),
        }
    }
}

impl FromStr for ShardSpec {
    type Err = ShardError;

    /// `auto`, or `i/N` as [`Shard::from_str`].
    fn from_str(input: &str) -> Result<ShardSpec, ShardError> {
        if input == "auto" {
            Ok(ShardSpec::Auto)
        } else {
            input.parse().map(ShardSpec::Fixed)
        }
    }
}

/// The process environment as a lookup for [`Shard::auto`] and [`threads_from_env`]. A variable
/// that is set but not valid Unicode reads as its lossy text, so that it is reported, not ignored.
pub fn process_env(var: &str) -> Option<String> {
    std::env::var_os(var).map(|v| v.to_string_lossy().into_owned())
}

/// The worker thread count the scheduler granted: `SLURM_CPUS_PER_TASK` when set (a whole
/// number >= 1), `None` when it is not set.
pub fn threads_from_env<F>(env: F) -> Result<Option<usize>, ShardError>
where
    F: Fn(&str) -> Option<String>,
{
    let Some(value) = env(SLURM_CPUS_PER_TASK) else {
        return Ok(None);
    };
    match whole(SLURM_CPUS_PER_TASK, &value)? {
        0 => Err(ShardError::BadVar {
            var: SLURM_CPUS_PER_TASK,
            value,
            reason: "must be at least 1 (the CPUs granted per task)".into(),
        }),
        threads => Ok(Some(threads)),
    }
}

/// A scheduler variable's value as a whole number (surrounding spaces allowed).
fn whole(var: &'static str, value: &str) -> Result<usize, ShardError> {
    let text = value.trim();
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        let reason = if text.starts_with('-') { "is negative" } else { "is not a whole number" };
        return Err(ShardError::BadVar {
            var,
            value: value.to_string(),
            reason: format!("{reason}; allowed: a whole number >= 0"),
        });
    }
    text.parse().map_err(|_| ShardError::BadVar { var, value: value.to_string(), reason: "is too large".into() })
}

/// A hint for the no-scheduler error: a Slurm job that is not an array job.
fn no_scheduler_hint<F: Fn(&str) -> Option<String>>(env: &F) -> String {
    match env("SLURM_JOB_ID") {
        Some(job) => format!(
            "; SLURM_JOB_ID={job} is set but {SLURM_ARRAY_TASK_ID} is not, so this Slurm job is no array job: submit it with sbatch --array=0-<N-1>"
        ),
        None => String::new(),
    }
}

/// Slurm array task → shard. Slurm sets `SLURM_ARRAY_TASK_ID` and, for an array job,
/// `SLURM_ARRAY_TASK_{MIN,MAX,COUNT,STEP}` (`--array=0-3` gives 0..3, count 4, step 1;
/// `--array=0-6:2` gives min 0, max 6, count 4, step 2). The tasks must form one evenly spaced
/// range; a list with gaps (`--array=1,3,8`: count 3 but min..max spans 8 ids) is an error.
fn slurm_shard<F>(env: &F, id_text: &str, explicit_count: Option<usize>) -> Result<Shard, ShardError>
where
    F: Fn(&str) -> Option<String>,
{
    let id = whole(SLURM_ARRAY_TASK_ID, id_text)?;
    let read = |var: &'static str| env(var).map(|value| whole(var, &value)).transpose();
    let min = read(SLURM_ARRAY_TASK_MIN)?;
    let max = read(SLURM_ARRAY_TASK_MAX)?;
    let step = read(SLURM_ARRAY_TASK_STEP)?;
    let count = read(SLURM_ARRAY_TASK_COUNT)?;

    if let Some(n) = explicit_count {
        // With --shard-count N the task id is the shard index itself, so any subset of the ids
        // 0..N-1 can be (re)submitted, e.g. `sbatch --array=2` to rerun shard 2/4 alone.
        if id >= n {
            return Err(ShardError::Inconsistent(format!(
                "{SLURM_ARRAY_TASK_ID}={id} is not below --shard-count {n}; with --shard-count N \
                 the array task ids are the shard indices 0..{}",
                n - 1
            )));
        }
        if let Some(max) = max.filter(|&max| max >= n) {
            return Err(ShardError::Inconsistent(format!(
                "{SLURM_ARRAY_TASK_MAX}={max} is not below --shard-count {n}: the array has task ids \
                 that are no shard of {n}; submit --array within 0-{} or drop --shard-count",
                n - 1
            )));
        }
        return Ok(Shard { index: id, count: n });
    }
    let inconsistent = |msg: String| Err(ShardError::Inconsistent(msg));

    let (index, range_count) = match (min, max) {
        (Some(min), Some(max)) => {
            let step = step.unwrap_or(1);
            if step == 0 {
                return inconsistent(format!("{SLURM_ARRAY_TASK_STEP}=0; a Slurm array step is at least 1"));
            }
            if min > max {
                return inconsistent(format!("{SLURM_ARRAY_TASK_MIN}={min} is above {SLURM_ARRAY_TASK_MAX}={max}"));
            }
            if id < min || id > max {
                return inconsistent(format!(
                    "{SLURM_ARRAY_TASK_ID}={id} is outside {SLURM_ARRAY_TASK_MIN}..{SLURM_ARRAY_TASK_MAX} = {min}..{max}"
                ));
            }
            if (id - min) % step != 0 || (max - min) % step != 0 {
                return inconsistent(format!(
                    "{SLURM_ARRAY_TASK_ID}={id} with {SLURM_ARRAY_TASK_MIN}={min}, {SLURM_ARRAY_TASK_MAX}={max} \
                     is not on the array's step {SLURM_ARRAY_TASK_STEP}={step}"
                ));
            }
            ((id - min) / step, (max - min) / step + 1)
        }
        (None, None) => {
            if step.is_some() {
                return inconsistent(format!(
                    "{SLURM_ARRAY_TASK_STEP} is set without {SLURM_ARRAY_TASK_MIN} and {SLURM_ARRAY_TASK_MAX}"
                ));
            }
            // Without the range, the ids are taken as 0..COUNT-1 (or 0..--shard-count-1).
            let Some(n) = count else {
                return Err(ShardError::MissingCount {
                    var: SLURM_ARRAY_TASK_ID,
                    value: id_text.to_string(),
                    what: "the number of array tasks; sbatch --array sets SLURM_ARRAY_TASK_COUNT itself",
                });
            };
            if id >= n {
                return inconsistent(format!(
                    "{SLURM_ARRAY_TASK_ID}={id} is not below the array's task count {n} (ids run 0..{})",
                    n - 1
                ));
            }
            (id, n)
        }
        (Some(_), None) | (None, Some(_)) => {
            return inconsistent(format!(
                "only one of {SLURM_ARRAY_TASK_MIN} and {SLURM_ARRAY_TASK_MAX} is set ({}); Slurm sets both",
                if min.is_some() { SLURM_ARRAY_TASK_MIN } else { SLURM_ARRAY_TASK_MAX }
            ));
        }
    };
    if let Some(count) = count {
        if count != range_count {
            return inconsistent(format!(
                "{SLURM_ARRAY_TASK_COUNT}={count} but {SLURM_ARRAY_TASK_MIN}..{SLURM_ARRAY_TASK_MAX} \
                 (step {}) spans {range_count} task ids; the array must be one evenly spaced range \
                 such as --array=0-{}",
                step.unwrap_or(1),
                count.saturating_sub(1)
            ));
        }
    }
    Ok(Shard { index, count: range_count })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn env_of(pairs: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let map: HashMap<String, String> = pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        move |var| map.get(var).cloned()
    }

    fn slurm(id: usize, min: usize, max: usize, count: usize, step: usize) -> impl Fn(&str) -> Option<String> {
        let pairs: Vec<(String, String)> = vec![
            (SLURM_ARRAY_TASK_ID.into(), id.to_string()),
            (SLURM_ARRAY_TASK_MIN.into(), min.to_string()),
            (SLURM_ARRAY_TASK_MAX.into(), max.to_string()),
            (SLURM_ARRAY_TASK_COUNT.into(), count.to_string()),
            (SLURM_ARRAY_TASK_STEP.into(), step.to_string()),
            ("SLURM_JOB_ID".into(), "42".into()),
        ];
        let map: HashMap<String, String> = pairs.into_iter().collect();
        move |var| map.get(var).cloned()
    }

    fn err_text(result: Result<Shard, ShardError>) -> String {
        result.expect_err("expected an error").to_string()
    }

    #[test]
    fn every_case_is_in_exactly_one_shard() {
        for total in 1..=50usize {
            let cases: Vec<usize> = (0..total).collect();
            for n in 1..=7usize {
                let mut seen = vec![0usize; total];
                let mut sizes = Vec::new();
                for i in 0..n {
                    let shard: Shard = format!("{i}/{n}").parse().unwrap();
                    let selected: Vec<usize> = shard.select(&cases).copied().collect();
                    assert_eq!(selected, shard.indices(total).collect::<Vec<_>>(), "{shard} of {total}");
                    assert_eq!(selected.len(), shard.len_of(total), "{shard} of {total}");
                    assert!(selected.windows(2).all(|w| w[0] < w[1]), "{shard} keeps the plan's order");
                    for &k in &selected {
                        assert!(shard.contains(k) && k % n == i, "{shard} holds case {k}");
                        seen[k] += 1;
                    }
                    sizes.push(selected.len());
                }
                assert!(seen.iter().all(|&c| c == 1), "N={n}, {total} cases: counts {seen:?}");
                // Round robin: shard sizes differ by at most one case.
                let (lo, hi) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
                assert!(hi - lo <= 1, "N={n}, {total} cases: sizes {sizes:?}");
            }
        }
    }

    #[test]
    fn select_keeps_owned_items() {
        let shard = Shard::new(1, 3).unwrap();
        let names = vec!["a".to_string(), "b".into(), "c".into(), "d".into(), "e".into()];
        assert_eq!(shard.select(names).collect::<Vec<_>>(), vec!["b".to_string(), "e".into()]);
        assert_eq!(Shard::WHOLE.select(0..4).collect::<Vec<_>>(), vec![0, 1, 2, 3]);
        assert_eq!(Shard::new(5, 6).unwrap().len_of(3), 0);
    }

    #[test]
    fn parses_and_prints_i_over_n() {
        for (text, i, n) in [("0/1", 0, 1), ("3/4", 3, 4), ("0/7", 0, 7), ("12/100", 12, 100), ("007/010", 7, 10)] {
            let shard: Shard = text.parse().unwrap();
            assert_eq!((shard.index(), shard.count()), (i, n), "{text}");
        }
        assert_eq!(Shard::new(2, 5).unwrap().to_string(), "2/5");
        assert_eq!("auto".parse::<ShardSpec>().unwrap(), ShardSpec::Auto);
        assert_eq!("1/2".parse::<ShardSpec>().unwrap(), ShardSpec::Fixed(Shard::new(1, 2).unwrap()));
        assert_eq!(ShardSpec::Auto.to_string(), "auto");
    }

    #[test]
    fn bad_shard_text_is_a_clear_error() {
        let cases = [
            ("4/4", "the index 4 is not below the count 4"),
            ("5/4", "the index 5 is not below the count 4"),
            ("0/0", "the count N must be at least 1"),
            ("a/4", "the index i \"a\" is not a whole number"),
            ("1/b", "the count N \"b\" is not a whole number"),
            ("-1/4", "the index i \"-1\" is negative"),
            ("1/-4", "the count N \"-4\" is negative"),
            ("1/4x", "the count N \"4x\" is not a whole number"),
            ("1/4/8", "the count N \"4/8\" is not a whole number"),
            (" 1/4", "the index i \" 1\" is not a whole number"),
            ("1/4 ", "the count N \"4 \" is not a whole number"),
            ("+1/4", "the index i \"+1\" is not a whole number"),
            ("1.0/4", "the index i \"1.0\" is not a whole number"),
            ("3", "there is no '/'"),
            ("", "there is no '/'"),
            ("/4", "the index i is empty"),
            ("1/", "the count N is empty"),
            ("1/99999999999999999999999", "is too large"),
            ("Auto", "there is no '/'"),
        ];
        for (text, reason) in cases {
            let err = text.parse::<Shard>().expect_err(text).to_string();
            assert!(err.starts_with(&format!("invalid --shard {text:?}: ")), "{text}: {err}");
            assert!(err.contains(reason), "{text}: {err}");
            assert!(err.contains("allowed: i/N with whole numbers 0 <= i < N"), "{text}: {err}");
            let spec_err = text.parse::<ShardSpec>().expect_err(text).to_string();
            assert_eq!(spec_err, err);
        }
        assert!(Shard::new(4, 4).is_err() && Shard::new(0, 0).is_err() && Shard::new(3, 4).is_ok());
    }

    #[test]
    fn fixed_shard_checks_shard_count() {
        let spec: ShardSpec = "1/4".parse().unwrap();
        let none = env_of(&[]);
        assert_eq!(spec.resolve(&none, None).unwrap(), Shard::new(1, 4).unwrap());
        assert_eq!(spec.resolve(&none, Some(4)).unwrap(), Shard::new(1, 4).unwrap());
        assert_eq!(
            spec.resolve(&none, Some(3)).unwrap_err().to_string(),
            "--shard 1/4 disagrees with --shard-count 3: give one of them, or the same N in both"
        );
        assert_eq!(spec.resolve(&none, Some(0)).unwrap_err(), ShardError::ZeroCount);
        // A fixed shard ignores the scheduler's variables.
        assert_eq!(spec.resolve(slurm(2, 0, 3, 4, 1), None).unwrap(), Shard::new(1, 4).unwrap());
    }

    #[test]
    fn slurm_array_tasks_map_to_shards() {
        // --array=0-3
        for id in 0..4 {
            assert_eq!(Shard::auto(slurm(id, 0, 3, 4, 1), None).unwrap(), Shard::new(id, 4).unwrap());
        }
        // --array=1-4 (ids from 1): index = id - min
        assert_eq!(Shard::auto(slurm(1, 1, 4, 4, 1), None).unwrap(), Shard::new(0, 4).unwrap());
        assert_eq!(Shard::auto(slurm(4, 1, 4, 4, 1), None).unwrap(), Shard::new(3, 4).unwrap());
        // --array=0-7:2 (Slurm sets max 6, count 4, step 2)
        for (id, index) in [(0, 0), (2, 1), (4, 2), (6, 3)] {
            assert_eq!(Shard::auto(slurm(id, 0, 6, 4, 2), None).unwrap(), Shard::new(index, 4).unwrap());
        }
        // --array=5: one task
        assert_eq!(Shard::auto(slurm(5, 5, 5, 1, 1), None).unwrap(), Shard::WHOLE);
        // With --shard-count N the task id is the index: the whole array 0-3 ...
        assert_eq!(Shard::auto(slurm(2, 0, 3, 4, 1), Some(4)).unwrap(), Shard::new(2, 4).unwrap());
        // ... or a resubmission of some of its tasks (--array=2, --array=1,3).
        assert_eq!(Shard::auto(slurm(2, 2, 2, 1, 1), Some(4)).unwrap(), Shard::new(2, 4).unwrap());
        assert_eq!(Shard::auto(slurm(3, 1, 3, 2, 1), Some(4)).unwrap(), Shard::new(3, 4).unwrap());
        // Without STEP (older Slurm), step 1; without MIN/MAX, ids are 0..COUNT-1.
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "2"), (SLURM_ARRAY_TASK_MIN, "0"), (SLURM_ARRAY_TASK_MAX, "3")]);
        assert_eq!(Shard::auto(env, None).unwrap(), Shard::new(2, 4).unwrap());
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "2"), (SLURM_ARRAY_TASK_COUNT, "3")]);
        assert_eq!(Shard::auto(env, None).unwrap(), Shard::new(2, 3).unwrap());
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "2")]);
        assert_eq!(Shard::auto(env, Some(5)).unwrap(), Shard::new(2, 5).unwrap());
    }

    #[test]
    fn slurm_inconsistencies_are_errors() {
        // --array=1,3,8: Slurm reports min 1, max 8, count 3, step 1.
        let err = err_text(Shard::auto(slurm(3, 1, 8, 3, 1), None));
        assert!(
            err.contains(
                "SLURM_ARRAY_TASK_COUNT=3 but SLURM_ARRAY_TASK_MIN..SLURM_ARRAY_TASK_MAX (step 1) spans 8 task ids"
            ),
            "{err}"
        );
        // --array=0-3 with --shard-count 3: every task refuses, not only task 3.
        let err = err_text(Shard::auto(slurm(2, 0, 3, 4, 1), Some(3)));
        assert!(err.contains("SLURM_ARRAY_TASK_MAX=3 is not below --shard-count 3"), "{err}");
        // --array=1-4 with --shard-count 4: the ids must be the indices 0..3.
        let err = err_text(Shard::auto(slurm(4, 1, 4, 4, 1), Some(4)));
        assert!(err.contains("SLURM_ARRAY_TASK_ID=4 is not below --shard-count 4"), "{err}");
        let err = err_text(Shard::auto(slurm(7, 0, 3, 4, 1), None));
        assert!(err.contains("SLURM_ARRAY_TASK_ID=7 is outside"), "{err}");
        let err = err_text(Shard::auto(slurm(3, 0, 6, 4, 2), None));
        assert!(err.contains("is not on the array's step SLURM_ARRAY_TASK_STEP=2"), "{err}");
        let err = err_text(Shard::auto(slurm(2, 0, 3, 4, 0), None));
        assert!(err.contains("SLURM_ARRAY_TASK_STEP=0"), "{err}");
        let err = err_text(Shard::auto(slurm(2, 4, 3, 4, 1), None));
        assert!(err.contains("SLURM_ARRAY_TASK_MIN=4 is above SLURM_ARRAY_TASK_MAX=3"), "{err}");
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "1"), (SLURM_ARRAY_TASK_MIN, "0")]);
        let err = err_text(Shard::auto(env, None));
        assert!(err.contains("only one of SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX is set"), "{err}");
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "3"), (SLURM_ARRAY_TASK_COUNT, "3")]);
        let err = err_text(Shard::auto(env, None));
        assert!(err.contains("SLURM_ARRAY_TASK_ID=3 is not below the array's task count 3"), "{err}");
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "1")]);
        let err = err_text(Shard::auto(env, None));
        assert!(err.contains("SLURM_ARRAY_TASK_ID=\"1\" gives this worker's index but not the number"), "{err}");
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "1"), (SLURM_ARRAY_TASK_STEP, "1")]);
        assert!(err_text(Shard::auto(env, None)).contains("STEP is set without"));
        for (var, value, reason) in [
            (SLURM_ARRAY_TASK_ID, "x", "is not a whole number"),
            (SLURM_ARRAY_TASK_ID, "-1", "is negative"),
            (SLURM_ARRAY_TASK_ID, "", "is not a whole number"),
            (SLURM_ARRAY_TASK_COUNT, "4x", "is not a whole number"),
            (SLURM_ARRAY_TASK_MIN, "zero", "is not a whole number"),
        ] {
            let mut pairs = vec![
                (SLURM_ARRAY_TASK_ID, "1"),
                (SLURM_ARRAY_TASK_MIN, "0"),
                (SLURM_ARRAY_TASK_MAX, "3"),
                (SLURM_ARRAY_TASK_COUNT, "4"),
            ];
            pairs.retain(|(k, _)| *k != var);
            pairs.push((var, value));
            let err = err_text(Shard::auto(env_of(&pairs), None));
            assert_eq!(err, format!("environment variable {var}={value:?} {reason}; allowed: a whole number >= 0"));
        }
    }

    #[test]
    fn kubernetes_and_aws_batch_need_the_count() {
        for var in [JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX] {
            let env = env_of(&[(var, "2")]);
            assert_eq!(Shard::auto(&env, Some(3)).unwrap(), Shard::new(2, 3).unwrap(), "{var}");
            let err = err_text(Shard::auto(&env, None));
            assert!(err.starts_with(&format!("--shard auto: {var}=\"2\" gives this worker's index")), "{err}");
            assert!(err.contains("pass --shard-count N"), "{err}");
            let err = err_text(Shard::auto(&env, Some(2)));
            assert!(err.contains(&format!("{var}=2 is not below --shard-count 2")), "{err}");
            assert_eq!(Shard::auto(&env, Some(0)).unwrap_err(), ShardError::ZeroCount);
            let err = err_text(Shard::auto(env_of(&[(var, "two")]), Some(3)));
            assert!(err.contains(&format!("{var}=\"two\" is not a whole number")), "{err}");
            let err = err_text(Shard::auto(env_of(&[(var, "-2")]), Some(3)));
            assert!(err.contains(&format!("{var}=\"-2\" is negative")), "{err}");
        }
        assert!(err_text(Shard::auto(env_of(&[(JOB_COMPLETION_INDEX, "0")]), None)).contains("spec.completions"));
    }

    #[test]
    fn missing_or_ambiguous_scheduler_is_an_error() {
        let err = err_text(Shard::auto(env_of(&[]), Some(4)));
        assert!(err.starts_with("--shard auto: no scheduler array variable is set"), "{err}");
        for var in [SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX, "--shard i/N"] {
            assert!(err.contains(var), "{err}");
        }
        let err = err_text(Shard::auto(env_of(&[("SLURM_JOB_ID", "17")]), None));
        assert!(err.contains("SLURM_JOB_ID=17 is set but SLURM_ARRAY_TASK_ID is not"), "{err}");
        let env = env_of(&[(SLURM_ARRAY_TASK_ID, "0"), (SLURM_ARRAY_TASK_COUNT, "2"), (JOB_COMPLETION_INDEX, "1")]);
        let err = err_text(Shard::auto(env, Some(2)));
        assert!(
            err.contains(
                "more than one scheduler's array index is set (SLURM_ARRAY_TASK_ID=0, JOB_COMPLETION_INDEX=1)"
            ),
            "{err}"
        );
    }

    #[test]
    fn threads_come_from_slurm_cpus_per_task() {
        assert_eq!(threads_from_env(env_of(&[])).unwrap(), None);
        assert_eq!(threads_from_env(env_of(&[(SLURM_CPUS_PER_TASK, "4")])).unwrap(), Some(4));
        let err = threads_from_env(env_of(&[(SLURM_CPUS_PER_TASK, "0")])).unwrap_err().to_string();
        assert_eq!(
            err,
            "environment variable SLURM_CPUS_PER_TASK=\"0\" must be at least 1 (the CPUs granted per task)"
        );
        let err = threads_from_env(env_of(&[(SLURM_CPUS_PER_TASK, "two")])).unwrap_err().to_string();
        assert!(err.contains("SLURM_CPUS_PER_TASK=\"two\" is not a whole number"), "{err}");
    }

    #[test]
    fn process_env_reads_the_real_environment() {
        // PATH is set in every test process; a made-up name is not.
        assert!(process_env("PATH").is_some());
        assert_eq!(process_env("GLIDER_SHARD_TEST_SURELY_UNSET_VARIABLE"), None);
    }
}
