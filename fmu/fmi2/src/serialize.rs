//! The serialised FMU state: a versioned, pointer-free, little-endian byte layout that restores
//! in another process.
//!
//! Layout version 3 (version 2 had no String variables):
//! ```text
//! magic  "FMI2SNAP"                8 bytes
//! layout version (u32) = 3
//! GUID: u32 length + UTF-8 bytes   (must match the FMU's GUID)
//! machine state (u8), terminated (u8)
//! time, start_time (f64); stop_time: u8 flag + f64; tolerance: u8 flag + f64
//! host-set variables, in table order (a setter may depend on earlier ones, e.g. a preset):
//!   u32 count, then per variable: u8 type (0 Real, 1 Integer, 2 Boolean, 3 String), u32 vr,
//!   value (f64 | i32 | u8 | u32 length + UTF-8 bytes)
//! plant state: u32 length + the slave's save_state bytes
//! checksum: u64 FNV-1a of every byte before it
//! ```

use crate::instance::{check_integer, check_real, check_string, Core, MachineState};
use crate::model::{fnv1a64, Kind, STRING_MAX_BYTES};
use crate::slave::Fmi2Slave;

pub const MAGIC: &[u8; 8] = b"FMI2SNAP";
pub const LAYOUT_VERSION: u32 = 3;
const FNV_SEED: u64 = 0xcbf2_9ce4_8422_2325;

pub fn serialize<S: Fmi2Slave>(core: &Core<S>) -> Vec<u8> {
    let model = S::model();
    let mut b = Vec::with_capacity(1024);
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&LAYOUT_VERSION.to_le_bytes());
    let guid = model.guid().as_bytes();
    b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    b.extend_from_slice(guid);
    b.push(core.state.code());
    b.push(core.terminated as u8);
    b.extend_from_slice(&core.time.to_le_bytes());
    b.extend_from_slice(&core.start_time.to_le_bytes());
    for o in [core.stop_time, core.tolerance] {
        b.push(o.is_some() as u8);
        b.extend_from_slice(&o.unwrap_or(0.0).to_le_bytes());
    }
    let vars: Vec<_> = model.variables.iter().filter(|v| v.is_host_set()).collect();
    b.extend_from_slice(&(vars.len() as u32).to_le_bytes());
    for v in vars {
        match v.kind {
            Kind::Real { get, .. } => {
                b.push(0);
                b.extend_from_slice(&v.value_reference.to_le_bytes());
                b.extend_from_slice(&get(&core.slave).to_le_bytes());
            }
            Kind::Integer { get, .. } => {
                b.push(1);
                b.extend_from_slice(&v.value_reference.to_le_bytes());
                b.extend_from_slice(&get(&core.slave).to_le_bytes());
            }
            Kind::Boolean { get, .. } => {
                b.push(2);
                b.extend_from_slice(&v.value_reference.to_le_bytes());
                b.push(get(&core.slave) as u8);
            }
            Kind::String { get, .. } => {
                let text = get(&core.slave).as_bytes();
                b.push(3);
                b.extend_from_slice(&v.value_reference.to_le_bytes());
                b.extend_from_slice(&(text.len() as u32).to_le_bytes());
                b.extend_from_slice(text);
            }
        }
    }
    let plant = core.slave.save_state();
    b.extend_from_slice(&(plant.len() as u32).to_le_bytes());
    b.extend_from_slice(&plant);
    let sum = fnv1a64(FNV_SEED, &b);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.b.len() - self.at < n {
            return Err(format!("the serialised state ends at byte {} inside {what}", self.b.len()));
        }
        let s = &self.b[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    fn u8(&mut self, w: &str) -> Result<u8, String> {
        Ok(self.take(1, w)?[0])
    }
    fn u32(&mut self, w: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, w)?.try_into().unwrap()))
    }
    fn i32(&mut self, w: &str) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4, w)?.try_into().unwrap()))
    }
    fn f64(&mut self, w: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8, w)?.try_into().unwrap()))
    }
}

/// Rebuilds a core from bytes onto `base` (a fresh slave of the same model). Nothing is changed
/// unless every check passes.
pub fn deserialize<S: Fmi2Slave>(bytes: &[u8], base: &Core<S>) -> Result<Core<S>, String> {
    let model = S::model();
    if bytes.len() < MAGIC.len() + 12 {
        return Err(format!("{} bytes is too short for a serialised FMU state", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("the bytes do not start with the magic \"FMI2SNAP\": not a state of this FMU".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let want = u64::from_le_bytes(sum.try_into().unwrap());
    if fnv1a64(FNV_SEED, body) != want {
        return Err("checksum mismatch: the serialised state is corrupted or truncated".into());
    }
    let mut r = Reader { b: body, at: 8 };
    let version = r.u32("the layout version")?;
    if version != LAYOUT_VERSION {
        return Err(format!("layout version {version} is not supported (this FMU reads version {LAYOUT_VERSION})"));
    }
    let n = r.u32("the GUID length")? as usize;
    let guid = String::from_utf8_lossy(r.take(n, "the GUID")?).into_owned();
    if guid != model.guid() {
        return Err(format!("the state was saved by an FMU with GUID {guid}, this FMU has GUID {}", model.guid()));
    }
    let mut core = base.clone();
    let st = r.u8("the machine state")?;
    core.state = MachineState::from_code(st).ok_or_else(|| format!("machine state code {st} is unknown"))?;
    if core.state == MachineState::Fatal {
        // fmi2GetFMUstate is refused in state fatal, so no genuine state carries it.
        return Err("the state is in machine state fatal, which no FMU state can be taken in".into());
    }
    core.terminated = r.u8("the terminated flag")? != 0;
    core.time = r.f64("the time")?;
    core.start_time = r.f64("the start time")?;
    let f = r.u8("stop flag")? != 0;
    let v = r.f64("stop time")?;
    core.stop_time = f.then_some(v);
    let f = r.u8("tolerance flag")? != 0;
    let v = r.f64("tolerance")?;
    core.tolerance = f.then_some(v);
    for (what, t) in [
        ("time", Some(core.time)),
        ("start time", Some(core.start_time)),
        ("stop time", core.stop_time),
        ("tolerance", core.tolerance),
    ] {
        if let Some(t) = t.filter(|t| !t.is_finite()) {
            return Err(format!("the {what} {t:?} is not a finite number"));
        }
    }
    let count = r.u32("the variable count")?;
    for _ in 0..count {
        let tag = r.u8("a variable type")?;
        let t = match tag {
            0 => crate::model::BaseType::Real,
            1 => crate::model::BaseType::Integer,
            2 => crate::model::BaseType::Boolean,
            3 => crate::model::BaseType::String,
            x => return Err(format!("variable type tag {x} is unknown")),
        };
        let vr = r.u32("a value reference")?;
        let var = model
            .lookup(t, vr)
            .filter(|v| v.is_host_set())
            .ok_or_else(|| format!("the state holds {} value reference {vr}, which this FMU cannot set", t.as_str()))?;
        // The values pass the checks fmi2SetXXX applies: a foreign buffer with a recomputed
        // checksum cannot give the plant a value the host could not have set.
        match var.kind {
            Kind::Real { set: Some(set), min, max, .. } => {
                let val = r.f64("a Real value")?;
                check_real(var, min, max, val).map_err(|f| f.message)?;
                set(&mut core.slave, val)
            }
            Kind::Integer { set: Some(set), min, max, .. } => {
                let val = r.i32("an Integer value")?;
                check_integer(var, min, max, val).map_err(|f| f.message)?;
                set(&mut core.slave, val)
            }
            Kind::Boolean { set: Some(set), .. } => set(&mut core.slave, r.u8("a Boolean value")? != 0),
            Kind::String { set: Some(set), .. } => {
                let n = r.u32("a String length")? as usize;
                if n > STRING_MAX_BYTES {
                    return Err(format!(
                        "the String value of `{}` (vr {vr}) is {n} bytes long, more than the limit of \
                         {STRING_MAX_BYTES} bytes",
                        var.name
                    ));
                }
                let text = check_string(var, r.take(n, "a String value")?).map_err(|f| f.message)?;
                set(&mut core.slave, text)
            }
            _ => unreachable!("is_host_set implies a setter"),
        }
    }
    let n = r.u32("the plant state length")? as usize;
    let plant = r.take(n, "the plant state")?;
    core.slave.restore_state(plant).map_err(|e| format!("the plant state could not be restored: {e}"))?;
    if r.at != body.len() {
        return Err(format!("{} unexpected bytes after the plant state", body.len() - r.at));
    }
    // In initialization mode the plant is (re)built from the restored parameters before the
    // next get, as after fmi2EnterInitializationMode: a state saved there before any get holds
    // no plant, and a restored plant is rebuilt at the exit anyway.
    core.dirty = core.state == MachineState::InitializationMode;
    Ok(core)
}
