//! Process isolation: cases run in child processes ("case workers"), so an FMU that crashes,
//! aborts, overflows its stack, hangs or allocates without bound fails its own case and the
//! batch goes on.
//!
//! A worker is this runner's own executable started with a hidden subcommand (`fmu-runner
//! worker`). The protocol runs on two pipes of its own, passed by number in [`FDS_VAR`]; the FMU's
//! standard input is /dev/null and its standard output the worker's standard error, so an FMU
//! that closes or writes to them leaves the protocol alone. It reads a [`Setup`] line first: the parent's plan as it is (also
//! a plan a library user changed after building it), the folder the parent unpacked the FMU
//! into and the output folder. It parses the model description there, loads the FMU's binary,
//! takes its own owner lock on the output folder and answers [`Reply::Ready`]. It then runs one
//! case per request line with [`run_case`], the batch path of an in-process run, so it writes
//! exactly the files an in-process run writes, and answers each request when it has read it
//! ([`Reply::Started`]) and with the case's row. The FMU's prints go to standard error, which the
//! parent passes on to its own and keeps the end of for the case log.
//!
//! The parent keeps up to one worker per thread and reuses it case after case. It enforces the
//! limits: the wall time (`timeout_s`; the worker stops a case itself between steps, the parent
//! kills a worker that has not answered [`kill_grace`] later, stuck inside an FMU call) and the
//! memory (`memory_limit_mb`: the worker's resident memory, read every 20 ms from
//! `/proc/<pid>/statm`, the worker killed above it; and, against an allocation faster than that,
//! its data segment, `RLIMIT_DATA`, at twice the limit, where allocations fail). A worker that
//! dies fails the case it was running with the reason read from its end (the signal, a stack
//! overflow, the memory limit; [`death_reason`]); the parent removes its temporaries,
//! writes the case's log and record ([`super::case::record_failure`]) and starts a fresh worker
//! for the next case. A reused worker that ends before it has read a request (a case before
//! broke it) is not the case's fault: the case runs again, once, in a fresh worker. What an FMU
//! starts ends with its case: the worker is its subreaper and kills what is left below it after
//! each case, and the parent, when a worker ends, kills its process group and every process
//! carrying its [`TOKEN_VAR`]; the parent watches the worker's own end too, so a process holding
//! its pipes does not stall the batch. Workers run in a process group of their own (a Ctrl-C on the terminal
//! reaches the runner only, which stops them) and die with the runner (`PR_SET_PDEATHSIG`), and
//! they never dump core.
use std::collections::HashSet;
use std::io::{BufRead, BufReader, Read, Write};
use std::os::unix::io::{AsRawFd, FromRawFd};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::case::{record_failure, run_case, CaseResult};
use super::temps::{remove_stale, OwnerLock};
use crate::fmu::Fmu;
use crate::scenario::{Case, Compression, Format, InputTable, MetricSpec, Plan, PlannedEvent, VarRef};
use crate::system::{Member, Model, Wiring};

/// How a run executes its cases.
#[derive(Debug, Clone, Default)]
pub enum Isolation {
    /// On the runner's own threads: cheapest, but a crashing FMU takes the batch with it.
    #[default]
    InProcess,
    /// Each case in a case worker started as `program args…` (the runner's executable and the
    /// arguments that make it a worker: `fmu-runner worker`).
    Process(WorkerCommand),
}

/// The command that starts a case worker.
#[derive(Debug, Clone)]
pub struct WorkerCommand {
    pub program: PathBuf,
    pub args: Vec<String>,
}

impl WorkerCommand {
    /// This process's own executable with `worker`: what `fmu-runner run` uses.
    pub fn current_exe() -> std::io::Result<Self> {
        Ok(Self { program: std::env::current_exe()?, args: vec!["worker".into()] })
    }
}

/// The first line a worker reads: the parent's plan and where its FMUs and output are.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct Setup {
    /// The plan's FMU, or each instance's of its system, in the plan's order.
    pub fmus: Vec<FmuSetup>,
    pub out_dir: PathBuf,
    pub plan: PlanParts,
}

/// Where a worker finds one FMU of the plan.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct FmuSetup {
    /// The instance's name in a system (empty for a single FMU).
    pub name: String,
    /// The FMU's path (names errors) and the folder the parent unpacked it into (kept by the
    /// parent while workers run).
    pub fmu: PathBuf,
    pub unpacked: PathBuf,
    /// The model's GUID in the parent's description; the worker's must be the same.
    pub guid: String,
}

impl FmuSetup {
    /// Parses the description in the parent's folder and checks its GUID.
    fn open(&self) -> Result<Member, String> {
        let fmu = Fmu::unpacked(&self.fmu, &self.unpacked).map_err(|e| e.to_string())?;
        if fmu.description.guid != self.guid {
            return Err(format!(
                "the FMU in {} has GUID {}, the runner's {}",
                self.unpacked.display(),
                fmu.description.guid,
                self.guid
            ));
        }
        Ok(Member { name: self.name.clone(), fmu })
    }
}

/// Everything of a [`Plan`] but its FMU, as the parent holds it.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct PlanParts {
    pub scenario_path: PathBuf,
    pub scenario_text: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    pub output_every: u64,
    pub timeout: Option<Duration>,
    pub memory_limit_bytes: Option<u64>,
    pub format: Format,
    pub compression: Compression,
    pub log_samples: bool,
    pub recorded: Vec<VarRef>,
    pub events: Vec<PlannedEvent>,
    pub inputs: Vec<InputTable>,
    pub metrics: Vec<MetricSpec>,
    pub parameter_columns: Vec<String>,
    pub cases: Vec<Case>,
    pub fingerprint: String,
    /// The system's wiring (`None` for a single FMU).
    pub wiring: Option<Wiring>,
    pub pose: Option<crate::scenario::pose::PoseSpec>,
}

impl PlanParts {
    pub fn of(p: &Plan) -> Self {
        PlanParts {
            scenario_path: p.scenario_path.clone(),
            scenario_text: p.scenario_text.clone(),
            start_time: p.start_time,
            stop_time: p.stop_time,
            step: p.step,
            output_every: p.output_every,
            timeout: p.timeout,
            memory_limit_bytes: p.memory_limit_bytes,
            format: p.format,
            compression: p.compression,
            log_samples: p.log_samples,
            recorded: p.recorded.clone(),
            events: p.events.clone(),
            inputs: p.inputs.clone(),
            metrics: p.metrics.clone(),
            parameter_columns: p.parameter_columns.clone(),
            cases: p.cases.clone(),
            fingerprint: p.fingerprint.clone(),
            wiring: p.model.wiring.clone(),
            pose: p.pose.clone(),
        }
    }

    /// The plan again, with `members` (as [`Setup::fmus`] lists them) as its FMUs.
    pub fn with(self, mut members: Vec<Member>) -> Plan {
        let model = match self.wiring {
            Some(w) => Model::system(members, w),
            None => Model::single(members.remove(0).fmu),
        };
        Plan {
            scenario_path: self.scenario_path,
            scenario_text: self.scenario_text,
            model,
            start_time: self.start_time,
            stop_time: self.stop_time,
            step: self.step,
            output_every: self.output_every,
            timeout: self.timeout,
            memory_limit_bytes: self.memory_limit_bytes,
            format: self.format,
            compression: self.compression,
            log_samples: self.log_samples,
            recorded: self.recorded,
            events: self.events,
            inputs: self.inputs,
            metrics: self.metrics,
            parameter_columns: self.parameter_columns,
            cases: self.cases,
            fingerprint: self.fingerprint,
            pose: self.pose,
        }
    }
}

/// A request: run case `case` (its index in the plan).
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct Request {
    pub case: usize,
}

/// A worker's answers, one JSON line each.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub enum Reply {
    Ready,
    SetupFailed(String),
    /// The request for this case was read: from here on, an end of the worker is the case's.
    Started(usize),
    Done(Box<CaseResult>),
}

/// The variable that tells a worker its protocol's descriptors: `<requests>,<replies>`.
pub const FDS_VAR: &str = "FMU_RUNNER_WORKER_FDS";
/// The variable that marks a worker and every process started from it (the environment is
/// inherited by fork and kept by exec by default): the parent finds them by it, in
/// `/proc/<pid>/environ`, to end them with the worker.
pub const TOKEN_VAR: &str = "FMU_RUNNER_WORKER_TOKEN";

/// The body of `fmu-runner worker`: serves requests until its request pipe ends. An error is
/// a setup that failed (also told to the parent as [`Reply::SetupFailed`]).
pub fn serve() -> Result<(), String> {
    // The protocol is on two pipes of its own, not on the standard descriptors: an FMU that
    // closes or writes to its standard input or output does not touch it. The parent started
    // this process with stdin from /dev/null and stdout on stderr.
    let (requests, proto) = protocol_files()?;
    // The worker is the subreaper of what its FMU starts: a daemon that forks away from its
    // parent stays a descendant of the worker, which ends it after the case (end_descendants).
    // SAFETY: prctl with constant arguments.
    unsafe { libc::prctl(libc::PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) };
    let proto = std::io::BufWriter::new(proto);
    // Cases run on a thread of the standard size, as the runner's own threads run them in
    // process: an FMU gets the same stack either way, and an overflow of it hits the thread's
    // guard page, which the Rust runtime reports ("has overflowed its stack").
    let case_thread = std::thread::Builder::new().name("case".into()).spawn(move || {
        overflow::watch_this_thread();
        serve_on(BufReader::new(requests), proto)
    });
    match case_thread {
        Ok(h) => h.join().unwrap_or_else(|_| Err("the case thread panicked".into())),
        Err(e) => Err(format!("cannot start the case thread: {e}")),
    }
}

/// The request and reply pipes [`FDS_VAR`] names, closed on exec from here on (a program the
/// FMU runs does not get them).
fn protocol_files() -> Result<(std::fs::File, std::fs::File), String> {
    let v = std::env::var(FDS_VAR)
        .map_err(|_| format!("{FDS_VAR} is not set: a case worker is started by fmu-runner run, not by hand"))?;
    let fds = v
        .split_once(',')
        .and_then(|(r, w)| Some((r.parse::<libc::c_int>().ok()?, w.parse::<libc::c_int>().ok()?)))
        .filter(|&(r, w)| r > 2 && w > 2 && r != w)
        .ok_or_else(|| {
            format!("{FDS_VAR}={v:?}: expected two different descriptors above 2, as <requests>,<replies>")
        })?;
    for fd in [fds.0, fds.1] {
        // SAFETY: fcntl on a descriptor number; a closed one is an error, not undefined.
        if unsafe { libc::fcntl(fd, libc::F_SETFD, libc::FD_CLOEXEC) } != 0 {
            return Err(format!("{FDS_VAR}: descriptor {fd}: {}", std::io::Error::last_os_error()));
        }
    }
    // SAFETY: both are open (fcntl succeeded), given to this process for the protocol alone, and
    // owned by the Files from here on.
    Ok(unsafe { (std::fs::File::from_raw_fd(fds.0), std::fs::File::from_raw_fd(fds.1)) })
}

/// Ends every process the FMU started that is still alive and reaps it; returns how many it
/// ended. The worker is their subreaper, so each is its child or a child's descendant, and a
/// worker without children has none (the common case costs one `waitpid`).
fn end_descendants() -> usize {
    let me = std::process::id();
    let mut ended = HashSet::new();
    for _ in 0..100 {
        if !reap_children() {
            break;
        }
        let alive = descendants_of(me);
        if alive.is_empty() {
            std::thread::sleep(Duration::from_millis(1));
            continue;
        }
        for p in alive {
            // SAFETY: a signal to a process of this worker's tree.
            unsafe { libc::kill(p as libc::pid_t, libc::SIGKILL) };
            ended.insert(p);
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    ended.len()
}

/// Reaps the children that have ended; true while some child (ended or not) remains.
fn reap_children() -> bool {
    loop {
        let mut status = 0;
        // SAFETY: waitpid on any child of this process, not blocking.
        match unsafe { libc::waitpid(-1, &mut status, libc::WNOHANG) } {
            0 => return true,
            r if r > 0 => continue,
            _ => return std::io::Error::last_os_error().raw_os_error() == Some(libc::EINTR),
        }
    }
}

/// The live processes below `root` (its children, theirs, ...), from `/proc/<pid>/stat`.
fn descendants_of(root: u32) -> Vec<u32> {
    let mut parent_of: Vec<(u32, u32)> = Vec::new();
    let Ok(rd) = std::fs::read_dir("/proc") else { return Vec::new() };
    for e in rd.flatten() {
        let Ok(pid) = e.file_name().to_string_lossy().parse::<u32>() else { continue };
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else { continue };
        // pid (comm) state ppid ...; comm may hold spaces and parentheses: read after the last ')'.
        let mut rest = stat.rsplit_once(')').map(|(_, r)| r.split_whitespace()).into_iter().flatten();
        let state = rest.next();
        let ppid = rest.next().and_then(|p| p.parse::<u32>().ok());
        if let (Some(st), Some(pp)) = (state, ppid) {
            if st != "Z" && st != "X" {
                parent_of.push((pid, pp));
            }
        }
    }
    let mut found = vec![root];
    let mut i = 0;
    while i < found.len() {
        let p = found[i];
        found.extend(parent_of.iter().filter(|&&(_, pp)| pp == p).map(|&(c, _)| c));
        i += 1;
    }
    found.remove(0);
    found
}

fn serve_on(mut input: impl BufRead, mut proto: impl Write) -> Result<(), String> {
    let mut send = |reply: &Reply| -> Result<(), String> {
        let line = serde_json::to_string(reply).map_err(|e| e.to_string())?;
        writeln!(proto, "{line}").and_then(|_| proto.flush()).map_err(|e| format!("the runner is gone: {e}"))
    };
    let mut line = String::new();
    let setup = match input.read_line(&mut line) {
        Ok(0) => return Ok(()),
        Ok(_) => serde_json::from_str::<Setup>(&line).map_err(|e| format!("bad setup line: {e}")),
        Err(e) => Err(format!("cannot read the setup: {e}")),
    };
    let ready = setup.and_then(|s| {
        if s.fmus.is_empty() || s.plan.wiring.as_ref().is_some_and(|w| w.instances.len() != s.fmus.len()) {
            return Err(format!("the setup lists {} FMU(s), which is not the plan's", s.fmus.len()));
        }
        let members = s.fmus.iter().map(FmuSetup::open).collect::<Result<Vec<_>, _>>()?;
        let plan = s.plan.with(members);
        let lib = plan.model.load().map_err(|e| e.to_string())?;
        let lock = OwnerLock::take(&s.out_dir).map_err(|e| format!("output folder {}: {e}", s.out_dir.display()))?;
        Ok((plan, lib, lock, s.out_dir))
    });
    let (plan, lib, _lock, out) = match ready {
        Ok(r) => r,
        Err(e) => {
            let _ = send(&Reply::SetupFailed(e.clone()));
            return Err(e);
        }
    };
    send(&Reply::Ready)?;
    let never = AtomicBool::new(false);
    loop {
        line.clear();
        match input.read_line(&mut line) {
            Ok(0) => return Ok(()),
            Ok(_) => {}
            Err(e) => return Err(format!("cannot read a request: {e}")),
        }
        let req: Request = serde_json::from_str(&line).map_err(|e| format!("bad request {line:?}: {e}"))?;
        let case = plan.cases.get(req.case).ok_or_else(|| format!("no case {} in the plan", req.case))?;
        send(&Reply::Started(req.case))?;
        let result = run_case(&plan, &lib, case, &out, &never);
        let ended = end_descendants();
        if ended > 0 {
            eprintln!(
                "fmu-runner worker: case {}: {ended} process(es) the FMU started were still running after the case; ended",
                case.id
            );
        }
        send(&Reply::Done(Box::new(result)))?;
    }
}

/// Telling a stack overflow of the case thread from other invalid memory references. The Rust
/// runtime recognises only a fault in the thread's guard page; a C function with frames larger
/// than a page (common) jumps over it and faults further down. This handler counts any fault
/// within [`WINDOW`] below the case thread's stack as its overflow, says so on stderr (where the
/// parent reads it) and lets the fault kill the process as it would have.
mod overflow {
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// How far below the stack's end a fault still counts as its overflow, bytes.
    pub const WINDOW: usize = 1 << 20;
    pub const MESSAGE: &str = "fmu-runner worker: the case thread has overflowed its stack\n";
    static STACK_END: AtomicUsize = AtomicUsize::new(0);

    extern "C" fn on_fault(sig: libc::c_int, info: *mut libc::siginfo_t, _: *mut libc::c_void) {
        // SAFETY: the kernel passes a valid siginfo; write and sigaction are async-signal-safe.
        unsafe {
            let addr = (*info).si_addr() as usize;
            let end = STACK_END.load(Ordering::Relaxed);
            if end != 0 && addr < end + 4096 && addr + WINDOW >= end {
                libc::write(2, MESSAGE.as_ptr().cast(), MESSAGE.len());
            }
            // Back to the default action: the faulting access runs again and ends the process.
            let mut dfl: libc::sigaction = std::mem::zeroed();
            dfl.sa_sigaction = libc::SIG_DFL;
            libc::sigaction(sig, &dfl, std::ptr::null_mut());
        }
    }

    /// Records the calling thread's stack end and installs the handler (on the alternate signal
    /// stack the Rust runtime gives every thread it starts).
    pub fn watch_this_thread() {
        // SAFETY: pthread_getattr_np fills `attr` for the calling thread, destroyed after use;
        // sigaction is given a fully initialised action.
        unsafe {
            let mut attr: libc::pthread_attr_t = std::mem::zeroed();
            if libc::pthread_getattr_np(libc::pthread_self(), &mut attr) == 0 {
                let mut addr: *mut libc::c_void = std::ptr::null_mut();
                let mut size = 0;
                if libc::pthread_attr_getstack(&attr, &mut addr, &mut size) == 0 {
                    STACK_END.store(addr as usize, Ordering::Relaxed);
                }
                libc::pthread_attr_destroy(&mut attr);
            }
            let mut act: libc::sigaction = std::mem::zeroed();
            act.sa_sigaction = on_fault as *const () as usize;
            act.sa_flags = libc::SA_SIGINFO | libc::SA_ONSTACK;
            libc::sigemptyset(&mut act.sa_mask);
            libc::sigaction(libc::SIGSEGV, &act, std::ptr::null_mut());
            libc::sigaction(libc::SIGBUS, &act, std::ptr::null_mut());
        }
    }
}

/// How long after its time limit the parent waits for a case before it kills the worker: 1 s
/// plus a tenth of the limit (the worker itself stops a case between two steps).
pub fn kill_grace(limit: Duration) -> Duration {
    Duration::from_secs(1) + limit / 10
}

/// How long the parent waits, after a worker died of a signal that comes from outside (SIGKILL,
/// SIGTERM, SIGINT, SIGHUP), before it records the case as failed: long enough for the same
/// signal to reach the parent when a whole job is being stopped.
const OUTSIDE_KILL_GRACE: Duration = Duration::from_millis(300);

/// How often a waiting parent looks at Ctrl-C and the deadline.
const POLL: Duration = Duration::from_millis(20);
/// The end of a worker's standard error kept for the case log, bytes.
const TAIL_BYTES: usize = 8192;
/// A worker's data segment limit, in memory limits: allocations fail there.
const DATA_LIMIT_FACTOR: u64 = 2;

/// The resident memory of process `pid`, bytes (`None` once it is gone).
fn resident_bytes(pid: libc::pid_t) -> Option<u64> {
    let statm = std::fs::read_to_string(format!("/proc/{pid}/statm")).ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) }.max(1) as u64;
    Some(pages * page)
}

/// How a worker process ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    Code(i32),
    Signal(i32),
}

/// The name and meaning of the signals an FMU ends a process with.
pub fn signal_name(sig: i32) -> (&'static str, &'static str) {
    match sig {
        libc::SIGSEGV => ("SIGSEGV", "invalid memory reference"),
        libc::SIGABRT => ("SIGABRT", "aborted"),
        libc::SIGBUS => ("SIGBUS", "bus error"),
        libc::SIGFPE => ("SIGFPE", "arithmetic exception"),
        libc::SIGILL => ("SIGILL", "illegal instruction"),
        libc::SIGKILL => ("SIGKILL", "killed"),
        libc::SIGTERM => ("SIGTERM", "terminated"),
        libc::SIGINT => ("SIGINT", "interrupted"),
        libc::SIGTRAP => ("SIGTRAP", "trap"),
        libc::SIGSYS => ("SIGSYS", "bad system call"),
        libc::SIGXCPU => ("SIGXCPU", "CPU time limit"),
        _ => ("signal", "unknown"),
    }
}

/// Why a worker that died during a case ended, from its exit, the end of its standard error,
/// its peak resident memory and the memory limit it ran under.
pub fn death_reason(exit: Exit, stderr_tail: &str, peak_rss_bytes: u64, memory_limit_bytes: Option<u64>) -> String {
    let how = match exit {
        Exit::Signal(s) => {
            let (name, meaning) = signal_name(s);
            format!("{name} ({meaning}, signal {s})")
        }
        Exit::Code(c) => format!("exit status {c}"),
    };
    if stderr_tail.contains("has overflowed its stack") || stderr_tail.contains(overflow::MESSAGE.trim_end()) {
        return format!(
            "stack overflow: the case overflowed its thread's stack (in the FMU); its process ended by {how}"
        );
    }
    if let Some(limit) = memory_limit_bytes {
        // Allocations fail at the data segment's limit (twice the memory limit), faster than the
        // parent looks; what the FMU does then differs (a null pointer written, an abort). Its
        // resident memory has passed the limit by then, or Rust's allocator said so.
        if stderr_tail.contains("memory allocation of") || peak_rss_bytes >= limit {
            return format!(
                "memory limit: the case's process reached its limit of {:.0} MiB and ended by {how}",
                mib(limit)
            );
        }
    }
    match exit {
        Exit::Signal(_) => format!("the case's process was killed by {how}"),
        Exit::Code(_) => format!("the case's process ended with {how} before the case did"),
    }
}

fn mib(bytes: u64) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

/// The last `TAIL_BYTES` of a worker's standard error.
#[derive(Default)]
struct Tail(Vec<u8>);

impl Tail {
    fn push(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
        if self.0.len() > TAIL_BYTES {
            let cut = self.0.len() - TAIL_BYTES;
            self.0.drain(..cut);
        }
    }
    fn text(&self) -> String {
        String::from_utf8_lossy(&self.0).into_owned()
    }
}

/// One live worker process and the threads that read its two outputs.
struct Worker {
    child: Child,
    /// Its request pipe (closed: the worker ends).
    requests: Option<std::fs::File>,
    replies: Receiver<String>,
    stderr: Arc<Mutex<Tail>>,
    readers: Vec<JoinHandle<()>>,
    /// Told by each reader when its pipe has ended.
    readers_done: Receiver<()>,
    /// The value of [`TOKEN_VAR`] this worker and what it starts carry.
    token: String,
    /// Its wait status and resource usage, once reaped.
    ended: Option<(libc::c_int, libc::rusage)>,
}

/// What a worker's end tells: how it ended, the end of its stderr, its peak resident memory,
/// and the processes its FMU had started that outlived it.
struct Death {
    exit: Exit,
    stderr: String,
    peak_rss_bytes: u64,
    lingering: Lingering,
}

/// Processes an FMU started that were still alive when its worker ended (all ended since).
#[derive(Default)]
struct Lingering {
    count: usize,
    /// Whether the worker's pipes stayed open after the worker itself had ended.
    held_pipes: bool,
}

impl Lingering {
    /// What to add to a reason, empty if nothing outlived the worker.
    fn told(&self) -> String {
        match (self.count, self.held_pipes) {
            (0, _) => String::new(),
            (1, true) => {
                "; a process the FMU started kept the worker's pipes open after it ended; it was killed".into()
            }
            (n, true) => {
                format!("; {n} processes the FMU started kept the worker's pipes open after it ended; they were killed")
            }
            (1, false) => "; a process the FMU started outlived it; it was killed".into(),
            (n, false) => format!("; {n} processes the FMU started outlived it; they were killed"),
        }
    }
}

impl Death {
    /// No worker ended (none could start).
    fn none() -> Self {
        Death { exit: Exit::Code(0), stderr: String::new(), peak_rss_bytes: 0, lingering: Lingering::default() }
    }
}

/// A pipe, both ends closed on exec.
fn pipe() -> std::io::Result<(std::fs::File, std::fs::File)> {
    let mut fds = [0; 2];
    // SAFETY: pipe2 fills two descriptors on success.
    if unsafe { libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC) } != 0 {
        return Err(std::io::Error::last_os_error());
    }
    // SAFETY: two fresh descriptors, each owned by one File from here on.
    Ok(unsafe { (std::fs::File::from_raw_fd(fds[0]), std::fs::File::from_raw_fd(fds[1])) })
}

/// A value of [`TOKEN_VAR`] no other worker of any runner on this machine carries.
fn fresh_token() -> String {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let t = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
    format!("{}-{n}-{}", std::process::id(), t.as_nanos())
}

/// The live processes whose environment carries `TOKEN_VAR=token` (this user's processes; an
/// unreadable environment is skipped).
fn carrying(token: &str) -> Vec<libc::pid_t> {
    let needle = format!("{TOKEN_VAR}={token}");
    let mut found = Vec::new();
    let Ok(rd) = std::fs::read_dir("/proc") else { return found };
    for e in rd.flatten() {
        let Ok(pid) = e.file_name().to_string_lossy().parse::<libc::pid_t>() else { continue };
        let Ok(env) = std::fs::read(format!("/proc/{pid}/environ")) else { continue };
        if env.split(|&b| b == 0).any(|v| v == needle.as_bytes()) {
            found.push(pid);
        }
    }
    found
}

/// Kills every process carrying `token` until none is left (a bounded number of rounds: one
/// that keeps forking is killed with its children as they appear); returns how many.
fn kill_carrying(token: &str) -> usize {
    let mut killed = HashSet::new();
    for _ in 0..50 {
        let alive: Vec<_> = carrying(token).into_iter().filter(|p| !is_zombie(*p)).collect();
        if alive.is_empty() {
            break;
        }
        for p in alive {
            // SAFETY: a signal to a process that carries this worker's token.
            unsafe { libc::kill(p, libc::SIGKILL) };
            killed.insert(p);
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    killed.len()
}

fn is_zombie(pid: libc::pid_t) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat")).map_or(true, |s| {
        s.rsplit_once(')').is_some_and(|(_, r)| matches!(r.trim_start().as_bytes().first(), Some(b'Z' | b'X')))
    })
}

/// How long the parent waits for a worker's pipes to end once the worker itself has ended.
const PIPES_GRACE: Duration = Duration::from_millis(50);
/// How long, once the processes holding them are killed.
const PIPES_AFTER_KILL: Duration = Duration::from_secs(1);

impl Worker {
    fn spawn(cmd: &WorkerCommand, memory_limit_bytes: Option<u64>) -> std::io::Result<Worker> {
        let parent = std::process::id() as libc::pid_t;
        let (req_r, req_w) = pipe()?;
        let (rep_r, rep_w) = pipe()?;
        let (cr, cw) = (req_r.as_raw_fd(), rep_w.as_raw_fd());
        let token = fresh_token();
        let mut c = Command::new(&cmd.program);
        // The FMU's standard input is /dev/null and its standard output the worker's stderr
        // (set below); the protocol has its own pipes, passed by number.
        c.args(&cmd.args).stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::piped());
        c.env(FDS_VAR, format!("{cr},{cw}")).env(TOKEN_VAR, &token);
        // SAFETY: between fork and exec only async-signal-safe calls (setpgid, prctl, getppid,
        // setrlimit, dup2, fcntl, _exit), on values copied in before the fork.
        unsafe {
            c.pre_exec(move || {
                libc::setpgid(0, 0);
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                if libc::getppid() != parent {
                    libc::_exit(1); // the runner died before the line above took effect
                }
                // The standard descriptors are in place by now: stdout becomes stderr, and the
                // two protocol ends stay open across exec.
                if libc::dup2(2, 1) < 0
                    || libc::fcntl(cr, libc::F_SETFD, 0) != 0
                    || libc::fcntl(cw, libc::F_SETFD, 0) != 0
                {
                    return Err(std::io::Error::last_os_error());
                }
                let none = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
                libc::setrlimit(libc::RLIMIT_CORE, &none);
                if let Some(b) = memory_limit_bytes {
                    let b = b.saturating_mul(DATA_LIMIT_FACTOR) as libc::rlim_t;
                    let lim = libc::rlimit { rlim_cur: b, rlim_max: b };
                    if libc::setrlimit(libc::RLIMIT_DATA, &lim) != 0 {
                        return Err(std::io::Error::last_os_error());
                    }
                }
                Ok(())
            });
        }
        let mut child = c.spawn()?;
        drop((req_r, rep_w)); // the worker's ends: only the worker (and what it starts) holds them
        let mut out = BufReader::new(rep_r);
        let mut err = child.stderr.take().expect("piped");
        let (tx, replies) = mpsc::channel();
        let (done_tx, readers_done) = mpsc::channel();
        let done_err = done_tx.clone();
        let stderr = Arc::new(Mutex::new(Tail::default()));
        let tail = stderr.clone();
        let readers = vec![
            std::thread::spawn(move || {
                let mut line = String::new();
                while matches!(out.read_line(&mut line), Ok(n) if n > 0) {
                    if tx.send(std::mem::take(&mut line)).is_err() {
                        break;
                    }
                }
                let _ = done_tx.send(());
            }),
            std::thread::spawn(move || {
                let mut buf = [0u8; 4096];
                while let Ok(n @ 1..) = err.read(&mut buf) {
                    let _ = std::io::stderr().write_all(&buf[..n]);
                    tail.lock().unwrap_or_else(|p| p.into_inner()).push(&buf[..n]);
                }
                let _ = done_err.send(());
            }),
        ];
        Ok(Worker { child, requests: Some(req_w), replies, stderr, readers, readers_done, token, ended: None })
    }

    fn send(&mut self, line: &str) -> bool {
        match &mut self.requests {
            Some(s) => writeln!(s, "{line}").and_then(|_| s.flush()).is_ok(),
            None => false,
        }
    }

    fn pid(&self) -> libc::pid_t {
        self.child.id() as libc::pid_t
    }

    /// Whether the worker has ended (`block`: waits until it has), without reaping it: its pid,
    /// and so its process group's id, stays its own until [`Worker::reap`].
    fn has_ended(&self, block: bool) -> bool {
        if self.ended.is_some() {
            return true;
        }
        loop {
            // SAFETY: an all-zero siginfo is a valid value for waitid to fill.
            let mut info: libc::siginfo_t = unsafe { std::mem::zeroed() };
            let flags = libc::WEXITED | libc::WNOWAIT | if block { 0 } else { libc::WNOHANG };
            // SAFETY: waits for our own child, not yet reaped; the pointer is valid.
            let r = unsafe { libc::waitid(libc::P_PID, self.pid() as libc::id_t, &mut info, flags) };
            if r < 0 && std::io::Error::last_os_error().raw_os_error() == Some(libc::EINTR) {
                continue;
            }
            // SAFETY: si_pid is set by waitid (0 when WNOHANG found no ended child).
            return r < 0 || unsafe { info.si_pid() } != 0;
        }
    }

    /// Reaps the ended worker (waits for it to end first).
    fn wait(&mut self) {
        if self.ended.is_some() {
            return;
        }
        let mut status = 0;
        // SAFETY: an all-zero rusage is a valid value for wait4 to fill.
        let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
        loop {
            // SAFETY: waits for our own child, not yet reaped; the pointers are valid.
            let r = unsafe { libc::wait4(self.pid(), &mut status, 0, &mut usage) };
            if r < 0 && std::io::Error::last_os_error().raw_os_error() == Some(libc::EINTR) {
                continue;
            }
            // r < 0: not our child any more; its status is unknown.
            self.ended = Some(if r > 0 { (status, usage) } else { (0, usage) });
            return;
        }
    }

    /// Kills the worker (its whole process group) and reaps it.
    fn kill(&mut self) -> Death {
        if self.ended.is_none() {
            // SAFETY: signals our own child's process group, which exists until it is reaped.
            unsafe {
                libc::kill(-self.pid(), libc::SIGKILL);
                libc::kill(self.pid(), libc::SIGKILL);
            }
        }
        self.reap()
    }

    /// Waits until the readers have seen both pipes end, at most `limit`; true if they have.
    fn readers_end(&mut self, limit: Duration) -> bool {
        let end = Instant::now() + limit;
        while !self.readers.is_empty() {
            match self.readers_done.recv_timeout(end.saturating_duration_since(Instant::now())) {
                Ok(()) => {
                    self.readers.pop();
                }
                Err(_) => return false,
            }
        }
        true
    }

    /// Waits for the worker to end (its output has ended or it was killed), ends what its FMU
    /// started (its process group, and every process carrying its token), then waits for its
    /// readers, so the end of its stderr is complete.
    fn reap(&mut self) -> Death {
        if self.ended.is_none() {
            self.has_ended(true);
            // SAFETY: the worker's process group: the worker has ended but is not reaped, so
            // the id is still its own.
            unsafe { libc::kill(-self.pid(), libc::SIGKILL) };
            self.wait();
        }
        self.requests = None;
        let mut lingering = Lingering { count: 0, held_pipes: !self.readers_end(PIPES_GRACE) };
        lingering.count = kill_carrying(&self.token);
        if !self.readers_end(PIPES_AFTER_KILL) {
            // Something that does not carry the token (it replaced its environment) holds the
            // pipes: the readers are left to end with it; the stderr so far is told.
            lingering.held_pipes = true;
        }
        let (status, usage) = self.ended.unwrap_or((0, unsafe { std::mem::zeroed() }));
        let exit = if libc::WIFSIGNALED(status) {
            Exit::Signal(libc::WTERMSIG(status))
        } else {
            Exit::Code(libc::WEXITSTATUS(status))
        };
        let stderr = self.stderr.lock().unwrap_or_else(|p| p.into_inner()).text();
        Death { exit, stderr, peak_rss_bytes: usage.ru_maxrss.max(0) as u64 * 1024, lingering }
    }

    /// Waits for the next reply line until `deadline`, watching `cancel`, the resident memory
    /// against `memory_limit`, and the worker itself: a worker that has ended is [`Wait::Gone`]
    /// also while a process it started holds its reply pipe open.
    fn next_reply(&mut self, deadline: Option<Instant>, memory_limit: Option<u64>, cancel: &AtomicBool) -> Wait {
        loop {
            match self.replies.recv_timeout(POLL) {
                Ok(line) => return Wait::Line(line),
                Err(RecvTimeoutError::Disconnected) => return Wait::Gone,
                Err(RecvTimeoutError::Timeout) => {
                    if self.has_ended(false) {
                        // What it wrote before it ended is still in the pipe.
                        return match self.replies.recv_timeout(PIPES_GRACE) {
                            Ok(line) => Wait::Line(line),
                            Err(_) => Wait::Gone,
                        };
                    }
                    if cancel.load(Ordering::Relaxed) {
                        return Wait::Cancelled;
                    }
                    if deadline.is_some_and(|d| Instant::now() >= d) {
                        return Wait::Late;
                    }
                    if let Some(limit) = memory_limit {
                        match resident_bytes(self.pid()) {
                            Some(rss) if rss > limit => return Wait::OverMemory(rss),
                            _ => {}
                        }
                    }
                }
            }
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        if self.ended.is_some() {
            return;
        }
        // Asked to end (its request pipe closes); killed if it has not after a second.
        self.requests = None;
        let end = Instant::now() + Duration::from_secs(1);
        while Instant::now() < end && !self.has_ended(false) {
            std::thread::sleep(Duration::from_millis(2));
        }
        self.kill();
    }
}

/// How one try at a case ended: with its row, or with its worker gone before it read the case.
enum Attempt {
    Done(CaseResult),
    NotStarted(String, Death),
}

enum Wait {
    Line(String),
    Gone,
    Late,
    /// Resident memory above the limit, bytes.
    OverMemory(u64),
    Cancelled,
}

/// Why starting a worker failed.
#[derive(Debug, thiserror::Error)]
#[error("cannot start a case worker ({program}): {message}")]
pub struct WorkerError {
    pub program: PathBuf,
    pub message: String,
}

/// The case workers of one run, reused case after case.
pub struct Workers<'p> {
    plan: &'p Plan,
    cmd: WorkerCommand,
    out: PathBuf,
    setup: String,
    idle: Mutex<Vec<Worker>>,
}

impl<'p> Workers<'p> {
    /// Starts one worker for `plan` writing into `out` and waits until it is ready, so a worker
    /// that cannot start at all is one error before any case runs.
    pub fn start(plan: &'p Plan, cmd: &WorkerCommand, out: &Path) -> Result<Self, WorkerError> {
        let fmus = plan
            .model
            .members
            .iter()
            .map(|m| FmuSetup {
                name: m.name.clone(),
                fmu: m.fmu.path.clone(),
                unpacked: m.fmu.dir.path().to_path_buf(),
                guid: m.fmu.description.guid.clone(),
            })
            .collect();
        let setup = Setup { fmus, out_dir: out.to_path_buf(), plan: PlanParts::of(plan) };
        // A value JSON cannot carry (a non-finite number) is an error here, not a changed plan.
        let setup = serde_json::to_string(&setup).map_err(|e| WorkerError {
            program: cmd.program.clone(),
            message: format!("the plan cannot be passed to a worker: {e}"),
        })?;
        let w = Workers { plan, cmd: cmd.clone(), out: out.to_path_buf(), setup, idle: Mutex::new(Vec::new()) };
        let first = w.spawn_ready(&AtomicBool::new(false))?;
        w.idle.lock().unwrap_or_else(|p| p.into_inner()).push(first);
        Ok(w)
    }

    fn error(&self, message: String) -> WorkerError {
        WorkerError { program: self.cmd.program.clone(), message }
    }

    fn spawn_ready(&self, cancel: &AtomicBool) -> Result<Worker, WorkerError> {
        let mut w = Worker::spawn(&self.cmd, self.plan.memory_limit_bytes).map_err(|e| self.error(e.to_string()))?;
        if !w.send(&self.setup) {
            let d = w.reap();
            return Err(self.error(format!("it ended at once ({})", death_reason(d.exit, &d.stderr, 0, None))));
        }
        match w.next_reply(None, None, cancel) {
            Wait::Line(l) => match serde_json::from_str::<Reply>(&l) {
                Ok(Reply::Ready) => Ok(w),
                Ok(Reply::SetupFailed(m)) => Err(self.error(m)),
                _ => Err(self.error(format!("it answered {:?} instead of being ready", l.trim_end()))),
            },
            Wait::Gone => {
                let d = w.reap();
                Err(self.error(format!(
                    "{} before it was ready; its standard error ends: {}",
                    death_reason(d.exit, &d.stderr, d.peak_rss_bytes, self.plan.memory_limit_bytes),
                    d.stderr.trim_end()
                )))
            }
            Wait::Late | Wait::OverMemory(_) | Wait::Cancelled => {
                w.kill();
                Err(self.error("cancelled before it was ready".into()))
            }
        }
    }

    /// Runs `case` in a worker (an idle one, or a new one) and returns its row; a worker that
    /// dies or is killed fails the case, with its files written here. An idle worker that ends
    /// before it has read the request (a case before broke it) is not this case's fault: the case
    /// runs again in a fresh worker, once.
    pub fn run_case(&self, case: &Case, cancel: &AtomicBool) -> CaseResult {
        let wall = Instant::now();
        let idle = self.idle.lock().unwrap_or_else(|p| p.into_inner()).pop();
        let reused = idle.is_some();
        match self.attempt(case, idle, cancel, wall) {
            Attempt::Done(r) => r,
            Attempt::NotStarted(why, _) if reused => {
                eprintln!(
                    "fmu-runner: case {}: {why}, after an earlier case in it; the case runs in a fresh worker",
                    case.id
                );
                match self.attempt(case, None, cancel, wall) {
                    Attempt::Done(r) => r,
                    Attempt::NotStarted(why, d) => self.failed(case, why, &d, wall),
                }
            }
            Attempt::NotStarted(why, d) => self.failed(case, why, &d, wall),
        }
    }

    /// One try at `case` in `worker` (`None`: a new one).
    fn attempt(&self, case: &Case, worker: Option<Worker>, cancel: &AtomicBool, wall: Instant) -> Attempt {
        let plan = self.plan;
        let mut w = match worker.map_or_else(|| self.spawn_ready(cancel), Ok) {
            Ok(w) => w,
            Err(_) if cancel.load(Ordering::Relaxed) => {
                return Attempt::Done(CaseResult::cancelled(plan, case, "cancelled"))
            }
            Err(e) => return Attempt::Done(self.failed(case, e.to_string(), &Death::none(), wall)),
        };
        w.stderr.lock().unwrap_or_else(|p| p.into_inner()).0.clear();
        let request = serde_json::to_string(&Request { case: case.index }).expect("a request is serialisable");
        let deadline = plan.timeout.map(|t| wall + t + kill_grace(t));
        let limit = plan.memory_limit_bytes;
        let mut started = false;
        let wait = loop {
            let wait = if started || w.send(&request) { w.next_reply(deadline, limit, cancel) } else { Wait::Gone };
            match wait {
                Wait::Line(l)
                    if !started && matches!(serde_json::from_str(&l), Ok(Reply::Started(i)) if i == case.index) =>
                {
                    started = true;
                }
                Wait::Gone if !started => {
                    let d = w.reap();
                    let why = format!(
                        "the case worker ended before it read the case: {}{}",
                        death_reason(d.exit, &d.stderr, d.peak_rss_bytes, limit),
                        d.lingering.told()
                    );
                    return Attempt::NotStarted(why, d);
                }
                other => break other,
            }
        };
        Attempt::Done(match wait {
            Wait::Line(l) => match serde_json::from_str::<Reply>(&l) {
                Ok(Reply::Done(r)) if r.index == case.index => {
                    self.idle.lock().unwrap_or_else(|p| p.into_inner()).push(w);
                    *r
                }
                _ => {
                    let d = w.kill();
                    self.clear(case);
                    let why =
                        format!("the case worker answered {:?} to a request for case {}", l.trim_end(), case.index);
                    self.failed(case, why, &d, wall)
                }
            },
            Wait::Gone => {
                let d = w.reap();
                self.clear(case);
                // A worker killed from outside (a scheduler cancelling the job signals every
                // process of it, the runner too): if the runner is stopping, or is killed itself
                // within a moment, the case did not fail, it was interrupted, and no record says
                // otherwise. Only a worker killed alone (the kernel's OOM killer, a user) fails.
                if matches!(d.exit, Exit::Signal(libc::SIGKILL | libc::SIGTERM | libc::SIGINT | libc::SIGHUP)) {
                    std::thread::sleep(OUTSIDE_KILL_GRACE);
                }
                if cancel.load(Ordering::Relaxed) {
                    return Attempt::Done(CaseResult::cancelled(plan, case, "cancelled"));
                }
                let why =
                    death_reason(d.exit, &d.stderr, d.peak_rss_bytes, plan.memory_limit_bytes) + &d.lingering.told();
                self.failed(case, why, &d, wall)
            }
            Wait::Late => {
                let d = w.kill();
                self.clear(case);
                let limit = plan.timeout.expect("a deadline comes from a timeout");
                let why = format!(
                    "timeout: the case took longer than {} s of wall clock and had not returned from the FMU {} s later; its process was killed{}",
                    limit.as_secs_f64(),
                    kill_grace(limit).as_secs_f64(),
                    d.lingering.told()
                );
                self.failed(case, why, &d, wall)
            }
            Wait::OverMemory(rss) => {
                let mut d = w.kill();
                self.clear(case);
                let why = format!(
                    "memory limit: the case's process held more than its limit of {:.0} MiB; it was killed{}",
                    mib(limit.unwrap_or(0)),
                    d.lingering.told()
                );
                d.peak_rss_bytes = d.peak_rss_bytes.max(rss);
                self.failed(case, why, &d, wall)
            }
            Wait::Cancelled => {
                w.kill();
                self.clear(case);
                CaseResult::cancelled(plan, case, "cancelled")
            }
        })
    }

    /// Removes what a dead worker left of `case` under temporary names.
    fn clear(&self, case: &Case) {
        let ids: HashSet<&str> = [case.id.as_str()].into_iter().collect();
        remove_stale(&self.out, &ids);
    }

    /// The failure of `case`, its worker's end `d` told in the log (its stderr's end and its
    /// peak memory: measured values stay out of the summary, which a rerun reproduces).
    fn failed(&self, case: &Case, why: String, d: &Death, wall: Instant) -> CaseResult {
        let mut log: Vec<String> = Vec::new();
        if !d.stderr.trim().is_empty() {
            log.push("[fmurunner] the end of the case process's standard error:".into());
            log.extend(d.stderr.lines().map(str::to_string));
        }
        if d.peak_rss_bytes > 0 {
            log.push(format!("[fmurunner] the case's process held at most {:.1} MiB", mib(d.peak_rss_bytes)));
        }
        record_failure(self.plan, case, &self.out, why, log, wall.elapsed().as_secs_f64())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reasons_name_the_signal_the_stack_and_the_memory_limit() {
        let segv = death_reason(Exit::Signal(libc::SIGSEGV), "", 10 << 20, None);
        assert_eq!(segv, "the case's process was killed by SIGSEGV (invalid memory reference, signal 11)");
        let abrt = death_reason(Exit::Signal(libc::SIGABRT), "boom\n", 10 << 20, Some(256 << 20));
        assert!(abrt.contains("SIGABRT (aborted, signal 6)") && !abrt.contains("memory"), "{abrt}");
        let stack = "\nthread 'main' has overflowed its stack\nfatal runtime error: stack overflow\n";
        let so = death_reason(Exit::Signal(libc::SIGABRT), stack, 10 << 20, Some(256 << 20));
        assert!(so.starts_with("stack overflow: "), "{so}");
        let mem = death_reason(Exit::Signal(libc::SIGSEGV), "", 260 << 20, Some(256 << 20));
        assert_eq!(mem, "memory limit: the case's process reached its limit of 256 MiB and ended by SIGSEGV (invalid memory reference, signal 11)");
        let rust_oom = death_reason(
            Exit::Signal(libc::SIGABRT),
            "memory allocation of 64 bytes failed\n",
            1 << 20,
            Some(256 << 20),
        );
        assert!(rust_oom.starts_with("memory limit"), "{rust_oom}");
        // Below the limit and no allocation failure said: not the memory limit.
        let low = death_reason(Exit::Signal(libc::SIGSEGV), "", 255 << 20, Some(256 << 20));
        assert!(low.starts_with("the case's process was killed by SIGSEGV"), "{low}");
        let code = death_reason(Exit::Code(3), "", 0, None);
        assert_eq!(code, "the case's process ended with exit status 3 before the case did");
    }

    #[test]
    fn the_stderr_tail_keeps_the_last_bytes() {
        let mut t = Tail::default();
        t.push(&vec![b'a'; TAIL_BYTES]);
        t.push(b"end");
        assert_eq!(t.0.len(), TAIL_BYTES);
        assert!(t.text().ends_with("aend"));
    }

    #[test]
    fn the_grace_grows_with_the_limit() {
        assert_eq!(kill_grace(Duration::from_secs(2)), Duration::from_millis(1200));
        assert_eq!(kill_grace(Duration::from_secs(100)), Duration::from_secs(11));
    }
}
