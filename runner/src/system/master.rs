//! The fixed-step master of a system: one [`Instance`] per member, driven through the composite
//! value references as one [`Simulator`].
//!
//! Communication points are `t_k = t_0 + k h`, as for one FMU. At each one:
//! - **Jacobi**: every instance due at `k` steps (on parallel threads if asked), then the outputs
//!   of the instances whose step ended are read, then set on the inputs they feed.
//! - **Gauss-Seidel**: the instances step one by one in [`Wiring::order`]; after each step its
//!   outputs are read and set on the inputs they feed, before the next instance steps.
//!
//! An instance with step multiple `d` is due at the points with `k mod d = 0` and steps from
//! `t_k` to `t_{k+d}` (or to the stop time, if that is nearer). Its outputs are passed on when
//! that macro step ends, at the exchange of `t_{k+d}` (never earlier than the time they carry),
//! as libcosim passes on a decimated simulator's. (libcosim also holds a connection back until
//! its destination is due, transferring only every lcm(d_source, d_destination) steps; here the
//! destination's input is set at once and used at its next step, which is the same unless both
//! multiples are above 1 and neither divides the other.) While its macro step is under way, what
//! the case records of the instance is held at its values of the step's start, as libcosim's
//! observers show a decimated simulator: a point never shows a value of a time still ahead.
//!
//! Initialisation: `fmi2SetupExperiment` and the case's values on every instance, then
//! `fmi2EnterInitializationMode` on all, the connections propagated once in
//! [`Wiring::propagation`] order, `fmi2ExitInitializationMode` on all in [`Wiring::order`], and the
//! connections propagated once more, so the first step starts from the initialised outputs.
use rayon::prelude::*;

use super::{Composite, Connection, Loaded, Wiring};
use crate::fmu::{FmiError, Instance, Simulator, VarType};

/// A system's instances and the state of the exchange.
pub struct Master<'p> {
    instances: Vec<Instance>,
    wiring: &'p Wiring,
    /// Composite value reference -> (instance, its own value reference).
    targets: &'p [(usize, u32)],
    /// For each instance, the connections it is the source of, in propagation order.
    outgoing: Vec<Vec<usize>>,
    /// The value each connection carried at its last exchange.
    values: Vec<f64>,
    step_s: f64,
    start_s: f64,
    stop_s: Option<f64>,
    /// Communication steps taken.
    k: u64,
    due: Vec<bool>,
    /// Instances whose macro step ends at the current exchange (their outputs are passed on).
    ends: Vec<bool>,
    /// Instances inside a macro step (stepped already to its end, which is still ahead): what is
    /// recorded of them is held at its values of the macro step's start.
    mid: Vec<bool>,
    /// Per instance: its recorded variables (own value references, by type) and their held values.
    held: Vec<Held>,
    /// The instance whose step ended in `Discard` (it may have terminated the simulation).
    discarded: Option<usize>,
    scratch: Vec<u32>,
}

/// The recorded variables of one instance and their values at the start of its macro step.
#[derive(Default)]
struct Held {
    reals: Vec<(u32, f64)>,
    ints: Vec<(u32, i32)>,
    bools: Vec<(u32, bool)>,
    strings: Vec<(u32, String)>,
}

impl Held {
    /// Reads the current values of the held variables from `inst`.
    fn take(&mut self, inst: &mut Instance) -> Result<(), FmiError> {
        fn fill<T: Clone>(
            list: &mut [(u32, T)],
            get: impl FnOnce(&[u32], &mut [T]) -> Result<(), FmiError>,
        ) -> Result<(), FmiError> {
            let vrs: Vec<u32> = list.iter().map(|x| x.0).collect();
            let mut vals: Vec<T> = list.iter().map(|x| x.1.clone()).collect();
            get(&vrs, &mut vals)?;
            for (slot, v) in list.iter_mut().zip(vals) {
                slot.1 = v;
            }
            Ok(())
        }
        fill(&mut self.reals, |v, o| inst.get_real(v, o))?;
        fill(&mut self.ints, |v, o| inst.get_integer(v, o))?;
        fill(&mut self.bools, |v, o| inst.get_boolean(v, o))?;
        fill(&mut self.strings, |v, o| inst.get_string(v, o))
    }
}

/// The held values of `local` into `out`, if every one is held.
fn from_held<T: Clone>(list: &[(u32, T)], local: &[u32], out: &mut [T]) -> bool {
    for (o, vr) in out.iter_mut().zip(local) {
        match list.iter().find(|x| x.0 == *vr) {
            Some(x) => *o = x.1.clone(),
            None => return false,
        }
    }
    true
}

/// Tags an instance's failure with its name.
fn on(instance: &Instance, e: FmiError) -> FmiError {
    FmiError::Member { instance: instance.name.clone(), source: Box::new(e) }
}

impl<'p> Master<'p> {
    /// Instantiates every member (instance names are the members' names); `step_s` is the
    /// communication step the case's loop uses, `recorded` the composite value references (with
    /// their types) the case records.
    pub fn new(
        composite: &'p Composite,
        wiring: &'p Wiring,
        loaded: &Loaded,
        step_s: f64,
        recorded: &[(u32, VarType)],
    ) -> Result<Self, FmiError> {
        let mut instances = Vec::with_capacity(wiring.instances.len());
        for (spec, lib) in wiring.instances.iter().zip(&loaded.libraries) {
            let inst = Instance::new(lib.clone(), &spec.name, false)
                .map_err(|e| FmiError::Member { instance: spec.name.clone(), source: Box::new(e) })?;
            instances.push(inst);
        }
        let mut held: Vec<Held> = (0..instances.len()).map(|_| Held::default()).collect();
        for &(vr, ty) in recorded {
            if let Some(&(i, local)) = composite.targets.get(vr as usize) {
                let h = &mut held[i];
                match ty {
                    VarType::Real => h.reals.push((local, 0.0)),
                    VarType::Integer | VarType::Enumeration => h.ints.push((local, 0)),
                    VarType::Boolean => h.bools.push((local, false)),
                    VarType::String => h.strings.push((local, String::new())),
                }
            }
        }
        let mut outgoing = vec![Vec::new(); instances.len()];
        for &c in &wiring.propagation {
            outgoing[wiring.connections[c].from.instance].push(c);
        }
        Ok(Master {
            due: vec![false; instances.len()],
            ends: vec![false; instances.len()],
            mid: vec![false; instances.len()],
            held,
            instances,
            wiring,
            targets: &composite.targets,
            outgoing,
            values: vec![0.0; wiring.connections.len()],
            step_s,
            start_s: 0.0,
            stop_s: None,
            k: 0,
            discarded: None,
            scratch: Vec::new(),
        })
    }

    /// Reads connection `c`'s source into `values[c]`.
    fn read(&mut self, c: usize) -> Result<(), FmiError> {
        let Connection { from, var_type, .. } = &self.wiring.connections[c];
        let inst = &mut self.instances[from.instance];
        let vr = [from.value_reference];
        let v = match var_type {
            VarType::Real => {
                let mut x = [0.0];
                inst.get_real(&vr, &mut x).map(|_| x[0])
            }
            VarType::Boolean => {
                let mut x = [false];
                inst.get_boolean(&vr, &mut x).map(|_| x[0] as u8 as f64)
            }
            _ => {
                let mut x = [0];
                inst.get_integer(&vr, &mut x).map(|_| x[0] as f64)
            }
        };
        self.values[c] = v.map_err(|e| on(inst, e))?;
        Ok(())
    }

    /// Sets `values[c]` on connection `c`'s destination.
    fn write(&mut self, c: usize) -> Result<(), FmiError> {
        let Connection { to, var_type, .. } = &self.wiring.connections[c];
        let inst = &mut self.instances[to.instance];
        let vr = [to.value_reference];
        let v = self.values[c];
        let r = match var_type {
            VarType::Real => inst.set_real(&vr, &[v]),
            VarType::Boolean => inst.set_boolean(&vr, &[v != 0.0]),
            _ => inst.set_integer(&vr, &[v as i32]),
        };
        r.map_err(|e| on(inst, e))
    }

    /// Every connection, read and set one after the other in propagation order.
    fn propagate(&mut self) -> Result<(), FmiError> {
        for i in 0..self.wiring.propagation.len() {
            let c = self.wiring.propagation[i];
            self.read(c)?;
            self.write(c)?;
        }
        Ok(())
    }

    /// Steps instance `i` over its macro step starting at the communication point `t_s`, when due.
    fn step_one(&mut self, i: usize, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        let h = macro_step(
            self.wiring.instances[i].step_multiple,
            self.start_s,
            self.step_s,
            self.k,
            t_s,
            h_s,
            self.stop_s,
        );
        let inst = &mut self.instances[i];
        let r = inst.do_step(t_s, h);
        if let Err(e) = r {
            if e.status() == Some(fmi2::Status::Discard) {
                self.discarded = Some(i);
            }
            return Err(on(inst, e));
        }
        Ok(())
    }

    fn jacobi(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        if self.wiring.parallel {
            let (k, start, step, stop) = (self.k, self.start_s, self.step_s, self.stop_s);
            let specs = &self.wiring.instances[..];
            let results: Vec<Result<(), FmiError>> = self
                .instances
                .par_iter_mut()
                .zip(specs)
                .zip(&self.due)
                .map(|((inst, spec), &due)| {
                    if !due {
                        return Ok(());
                    }
                    let h = macro_step(spec.step_multiple, start, step, k, t_s, h_s, stop);
                    inst.do_step(t_s, h).map_err(|e| on(inst, e))
                })
                .collect();
            for (i, r) in results.into_iter().enumerate() {
                if let Err(e) = r {
                    if e.status() == Some(fmi2::Status::Discard) {
                        self.discarded = Some(i);
                    }
                    return Err(e);
                }
            }
        } else {
            for i in 0..self.instances.len() {
                if self.due[i] {
                    self.step_one(i, t_s, h_s)?;
                }
            }
        }
        let n = self.wiring.propagation.len();
        for j in 0..n {
            let c = self.wiring.propagation[j];
            if self.ends[self.wiring.connections[c].from.instance] {
                self.read(c)?;
            }
        }
        for j in 0..n {
            let c = self.wiring.propagation[j];
            if self.ends[self.wiring.connections[c].from.instance] {
                self.write(c)?;
            }
        }
        Ok(())
    }

    fn gauss_seidel(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        for j in 0..self.wiring.order.len() {
            let i = self.wiring.order[j];
            if self.due[i] {
                self.step_one(i, t_s, h_s)?;
            }
            if !self.ends[i] {
                continue;
            }
            for n in 0..self.outgoing[i].len() {
                let c = self.outgoing[i][n];
                self.read(c)?;
                self.write(c)?;
            }
        }
        Ok(())
    }

    /// Applies `f` to each run of `vrs` that belongs to one instance, with that instance's own
    /// value references and the run's range in `vrs`.
    fn by_instance(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        mut f: impl FnMut(&mut Instance, Option<&Held>, &[u32], std::ops::Range<usize>) -> Result<(), FmiError>,
    ) -> Result<(), FmiError> {
        let targets = self.targets;
        let target = |vr: u32| {
            targets.get(vr as usize).copied().ok_or_else(|| FmiError::Usage {
                function,
                message: format!("value reference {vr} is not a variable of the system ({} variables)", targets.len()),
            })
        };
        let mut i = 0;
        while i < vrs.len() {
            let m = target(vrs[i])?.0;
            self.scratch.clear();
            let mut j = i;
            while j < vrs.len() {
                let (mj, local) = target(vrs[j])?;
                if mj != m {
                    break;
                }
                self.scratch.push(local);
                j += 1;
            }
            let inst = &mut self.instances[m];
            let held = self.mid[m].then_some(&self.held[m]);
            f(inst, held, &self.scratch, i..j).map_err(|e| on(inst, e))?;
            i = j;
        }
        Ok(())
    }

    fn each(&mut self, mut f: impl FnMut(&mut Instance) -> Result<(), FmiError>) -> Result<(), FmiError> {
        for j in 0..self.wiring.order.len() {
            let inst = &mut self.instances[self.wiring.order[j]];
            f(inst).map_err(|e| on(inst, e))?;
        }
        Ok(())
    }
}

/// The step of an instance with step multiple `d` due at point `k` (start `t_s`): `h_s`, the
/// case's own step, for `d = 1`; else up to `t_{k+d}`, or to the stop time if that is nearer.
fn macro_step(d: u64, start_s: f64, step_s: f64, k: u64, t_s: f64, h_s: f64, stop_s: Option<f64>) -> f64 {
    if d == 1 {
        return h_s;
    }
    let mut end = start_s + (k + d) as f64 * step_s;
    if let Some(stop) = stop_s {
        if end > stop || (end - stop).abs() <= 1e-9 * end.abs().max(stop.abs()) {
            end = stop;
        }
    }
    end - t_s
}

impl Simulator for Master<'_> {
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        self.start_s = start;
        self.stop_s = stop;
        self.each(|i| i.setup_experiment(tolerance, start, stop))
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.each(|i| i.enter_initialization_mode())?;
        self.propagate()
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.each(|i| i.exit_initialization_mode())?;
        self.propagate()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        // The last step (to the stop time) ends every macro step.
        let at_stop = self.stop_s.is_some_and(|s| t + h >= s || (t + h - s).abs() <= 1e-9 * s.abs().max(t.abs()));
        for (i, spec) in self.wiring.instances.iter().enumerate() {
            let d = spec.step_multiple;
            self.due[i] = self.k.is_multiple_of(d);
            self.ends[i] = (self.k + 1).is_multiple_of(d) || at_stop;
            if self.due[i] && !self.ends[i] {
                // Stepped now to the end of its macro step: until then what is recorded of it
                // stays at the values of this point.
                let inst = &mut self.instances[i];
                self.held[i].take(inst).map_err(|e| on(inst, e))?;
                self.mid[i] = true;
            }
        }
        let r = match self.wiring.algorithm {
            super::Algorithm::Jacobi => self.jacobi(t, h),
            super::Algorithm::GaussSeidel => self.gauss_seidel(t, h),
        };
        for (mid, &end) in self.mid.iter_mut().zip(&self.ends) {
            *mid &= !end;
        }
        self.k += 1;
        r
    }
    fn terminated(&mut self) -> Result<bool, FmiError> {
        match self.discarded {
            Some(i) => {
                let inst = &mut self.instances[i];
                inst.terminated().map_err(|e| on(inst, e))
            }
            None => Ok(false),
        }
    }
    fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let i = self.discarded.unwrap_or(0);
        let inst = &mut self.instances[i];
        inst.last_successful_time().map_err(|e| on(inst, e))
    }
    fn terminate(&mut self) -> Result<(), FmiError> {
        self.each(|i| i.terminate())
    }
    fn take_log(&mut self) -> Vec<String> {
        self.instances.iter().flat_map(|i| i.take_log()).collect()
    }
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetReal", vr, |i, held, local, r| match held {
            Some(h) if from_held(&h.reals, local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_real(local, &mut out[r]),
        })
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetInteger", vr, |i, held, local, r| match held {
            Some(h) if from_held(&h.ints, local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_integer(local, &mut out[r]),
        })
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetBoolean", vr, |i, held, local, r| match held {
            Some(h) if from_held(&h.bools, local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_boolean(local, &mut out[r]),
        })
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetString", vr, |i, held, local, r| match held {
            Some(h) if from_held(&h.strings, local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_string(local, &mut out[r]),
        })
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), FmiError> {
        self.by_instance("fmi2SetReal", vr, |i, _, local, r| i.set_real(local, &v[r]))
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), FmiError> {
        self.by_instance("fmi2SetInteger", vr, |i, _, local, r| i.set_integer(local, &v[r]))
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Result<(), FmiError> {
        self.by_instance("fmi2SetBoolean", vr, |i, _, local, r| i.set_boolean(local, &v[r]))
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), FmiError> {
        self.by_instance("fmi2SetString", vr, |i, _, local, r| i.set_string(local, &v[r]))
    }
}

#[cfg(test)]
mod tests {
    use super::macro_step;

    #[test]
    fn a_macro_step_spans_its_multiple_and_stops_at_the_stop_time() {
        assert_eq!(macro_step(1, 0.0, 0.5, 3, 1.5, 0.25, Some(1.75)), 0.25);
        assert_eq!(macro_step(3, 0.0, 0.5, 3, 1.5, 0.5, Some(10.0)), 1.5);
        // t_{3+3} = 3.0 is past the stop 2.2: the step ends at the stop.
        assert!((macro_step(3, 0.0, 0.5, 3, 1.5, 0.5, Some(2.2)) - 0.7).abs() < 1e-15);
    }
}
