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
use crate::scenario::grid::Grid;

/// A system's instances and the state of the exchange.
pub struct Master<'p> {
    instances: Vec<Instance>,
    wiring: &'p Wiring,
    /// Composite value reference -> (instance, its own value reference).
    targets: &'p [(usize, u32)],
    /// For each instance, the connections it is the source of, at their sources, read in one
    /// call per type.
    outgoing: Vec<Batch>,
    /// The connections from one instance to another, at their destinations, set in one call per
    /// type; in the order a pair first appears in [`Wiring::propagation`].
    links: Vec<Link>,
    /// The value each connection carried at its last exchange.
    values: Vec<f64>,
    grid: Grid,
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

/// Variables of one instance and a value for each: one `fmi2Get*`/`fmi2Set*` call's
/// arguments, kept so that a call allocates nothing.
struct Values<T> {
    vrs: Vec<u32>,
    values: Vec<T>,
}

impl<T> Default for Values<T> {
    fn default() -> Self {
        Values { vrs: Vec::new(), values: Vec::new() }
    }
}

impl<T: Clone + Default> Values<T> {
    fn push(&mut self, vr: u32) {
        self.vrs.push(vr);
        self.values.push(T::default());
    }
    /// The values of `local` into `out`, if every one is here.
    fn lookup(&self, local: &[u32], out: &mut [T]) -> bool {
        for (o, vr) in out.iter_mut().zip(local) {
            match self.vrs.iter().position(|x| x == vr) {
                Some(k) => *o = self.values[k].clone(),
                None => return false,
            }
        }
        true
    }
}

/// The recorded variables of one instance and their values at the start of its macro step.
#[derive(Default)]
struct Held {
    reals: Values<f64>,
    ints: Values<i32>,
    bools: Values<bool>,
    strings: Values<String>,
}

impl Held {
    /// Reads the current values of the held variables from `inst`.
    fn take(&mut self, inst: &mut Instance) -> Result<(), FmiError> {
        inst.get_real(&self.reals.vrs, &mut self.reals.values)?;
        inst.get_integer(&self.ints.vrs, &mut self.ints.values)?;
        inst.get_boolean(&self.bools.vrs, &mut self.bools.values)?;
        inst.get_string(&self.strings.vrs, &mut self.strings.values)
    }
}

/// Connections at one end in one instance, by type, with the connection each variable carries.
#[derive(Default)]
struct Batch {
    reals: (Values<f64>, Vec<usize>),
    ints: (Values<i32>, Vec<usize>),
    bools: (Values<bool>, Vec<usize>),
}

impl Batch {
    fn push(&mut self, vr: u32, c: usize, t: VarType) {
        match t {
            VarType::Real => (self.reals.0.push(vr), self.reals.1.push(c)),
            VarType::Boolean => (self.bools.0.push(vr), self.bools.1.push(c)),
            _ => (self.ints.0.push(vr), self.ints.1.push(c)),
        };
    }

    /// Reads the sources of these connections from `inst` into `values` (Integers and Booleans
    /// as their f64 codes).
    fn read(&mut self, inst: &mut Instance, values: &mut [f64]) -> Result<(), FmiError> {
        let (r, rc) = &mut self.reals;
        if !r.vrs.is_empty() {
            inst.get_real(&r.vrs, &mut r.values)?;
            rc.iter().zip(&r.values).for_each(|(c, v)| values[*c] = *v);
        }
        let (i, ic) = &mut self.ints;
        if !i.vrs.is_empty() {
            inst.get_integer(&i.vrs, &mut i.values)?;
            ic.iter().zip(&i.values).for_each(|(c, v)| values[*c] = *v as f64);
        }
        let (b, bc) = &mut self.bools;
        if !b.vrs.is_empty() {
            inst.get_boolean(&b.vrs, &mut b.values)?;
            bc.iter().zip(&b.values).for_each(|(c, v)| values[*c] = *v as u8 as f64);
        }
        Ok(())
    }

    /// Sets these connections' `values` on their destinations in `inst`.
    fn write(&mut self, inst: &mut Instance, values: &[f64]) -> Result<(), FmiError> {
        let (r, rc) = &mut self.reals;
        if !r.vrs.is_empty() {
            rc.iter().zip(&mut r.values).for_each(|(c, v)| *v = values[*c]);
            inst.set_real(&r.vrs, &r.values)?;
        }
        let (i, ic) = &mut self.ints;
        if !i.vrs.is_empty() {
            ic.iter().zip(&mut i.values).for_each(|(c, v)| *v = values[*c] as i32);
            inst.set_integer(&i.vrs, &i.values)?;
        }
        let (b, bc) = &mut self.bools;
        if !b.vrs.is_empty() {
            bc.iter().zip(&mut b.values).for_each(|(c, v)| *v = values[*c] != 0.0);
            inst.set_boolean(&b.vrs, &b.values)?;
        }
        Ok(())
    }
}

/// The connections from instance `from` to instance `to`, at `to`.
struct Link {
    from: usize,
    to: usize,
    batch: Batch,
}

/// The step of an instance with step multiple `d` due at point `k` of `grid` (at `t_s`): `h_s`,
/// the case's own step, for `d = 1`; else up to `t_{k+d}`, or to the stop time if that is
/// nearer (the grid's last point).
fn macro_step(grid: &Grid, d: u64, k: u64, t_s: f64, h_s: f64) -> f64 {
    if d == 1 {
        return h_s;
    }
    grid.time(k.saturating_add(d)) - t_s
}

/// Steps `inst` (of step multiple `d`) over its macro step from the point `k` at `t_s`; its
/// failure is tagged with its name.
fn step_instance(inst: &mut Instance, d: u64, grid: &Grid, k: u64, t_s: f64, h_s: f64) -> Result<(), FmiError> {
    inst.do_step(t_s, macro_step(grid, d, k, t_s, h_s)).map_err(|e| on(inst, e))
}

/// Tags an instance's failure with its name.
fn on(instance: &Instance, e: FmiError) -> FmiError {
    FmiError::Member { instance: instance.name.clone(), source: Box::new(e) }
}

impl<'p> Master<'p> {
    /// Instantiates every member (instance names are the members' names); `grid` is the
    /// communication grid the case's loop walks, `recorded` the composite value references (with
    /// their types) the case records.
    pub fn new(
        composite: &'p Composite,
        wiring: &'p Wiring,
        loaded: &Loaded,
        grid: Grid,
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
                    VarType::Real => h.reals.push(local),
                    VarType::Integer | VarType::Enumeration => h.ints.push(local),
                    VarType::Boolean => h.bools.push(local),
                    VarType::String => h.strings.push(local),
                }
            }
        }
        let mut outgoing: Vec<Batch> = (0..instances.len()).map(|_| Batch::default()).collect();
        let mut links: Vec<Link> = Vec::new();
        for &c in &wiring.propagation {
            let Connection { from, to, var_type } = &wiring.connections[c];
            outgoing[from.instance].push(from.value_reference, c, *var_type);
            let k = match links.iter().position(|l| (l.from, l.to) == (from.instance, to.instance)) {
                Some(k) => k,
                None => {
                    links.push(Link { from: from.instance, to: to.instance, batch: Batch::default() });
                    links.len() - 1
                }
            };
            links[k].batch.push(to.value_reference, c, *var_type);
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
            links,
            values: vec![0.0; wiring.connections.len()],
            grid,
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

    /// Notes an instance's step failure: an instance that discarded the step may have
    /// terminated the simulation.
    fn failed(&mut self, i: usize, e: FmiError) -> FmiError {
        if e.status() == Some(fmi2::Status::Discard) {
            self.discarded = Some(i);
        }
        e
    }

    /// Reads the outputs instance `i` feeds connections with.
    fn read_outgoing(&mut self, i: usize) -> Result<(), FmiError> {
        let inst = &mut self.instances[i];
        self.outgoing[i].read(inst, &mut self.values).map_err(|e| on(inst, e))
    }

    /// Sets the connections of link `l` on its destination.
    fn write_link(&mut self, l: usize) -> Result<(), FmiError> {
        let link = &mut self.links[l];
        let inst = &mut self.instances[link.to];
        link.batch.write(inst, &self.values).map_err(|e| on(inst, e))
    }

    /// Steps instance `i` over its macro step from the point at `t_s`, if it is due there.
    fn step_if_due(&mut self, i: usize, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        if !self.due[i] {
            return Ok(());
        }
        let d = self.wiring.instances[i].step_multiple;
        step_instance(&mut self.instances[i], d, &self.grid, self.k, t_s, h_s).map_err(|e| self.failed(i, e))
    }

    fn jacobi(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        if self.wiring.parallel {
            let (k, grid, specs) = (self.k, self.grid, &self.wiring.instances[..]);
            let results: Vec<Result<(), FmiError>> = (self.instances.par_iter_mut(), specs, &self.due)
                .into_par_iter()
                .map(|(inst, spec, &due)| match due {
                    true => step_instance(inst, spec.step_multiple, &grid, k, t_s, h_s),
                    false => Ok(()),
                })
                .collect();
            for (i, r) in results.into_iter().enumerate() {
                r.map_err(|e| self.failed(i, e))?;
            }
        } else {
            for i in 0..self.instances.len() {
                self.step_if_due(i, t_s, h_s)?;
            }
        }
        for i in 0..self.instances.len() {
            if self.ends[i] {
                self.read_outgoing(i)?;
            }
        }
        for l in 0..self.links.len() {
            if self.ends[self.links[l].from] {
                self.write_link(l)?;
            }
        }
        Ok(())
    }

    fn gauss_seidel(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        for j in 0..self.wiring.order.len() {
            let i = self.wiring.order[j];
            self.step_if_due(i, t_s, h_s)?;
            if !self.ends[i] {
                continue;
            }
            self.read_outgoing(i)?;
            for l in 0..self.links.len() {
                if self.links[l].from == i {
                    self.write_link(l)?;
                }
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

impl Simulator for Master<'_> {
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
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
        // The grid's last step (to the stop time) ends every macro step.
        let at_stop = self.k + 1 >= self.grid.steps;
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
            Some(h) if h.reals.lookup(local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_real(local, &mut out[r]),
        })
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetInteger", vr, |i, held, local, r| match held {
            Some(h) if h.ints.lookup(local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_integer(local, &mut out[r]),
        })
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetBoolean", vr, |i, held, local, r| match held {
            Some(h) if h.bools.lookup(local, &mut out[r.clone()]) => Ok(()),
            _ => i.get_boolean(local, &mut out[r]),
        })
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), FmiError> {
        self.by_instance("fmi2GetString", vr, |i, held, local, r| match held {
            Some(h) if h.strings.lookup(local, &mut out[r.clone()]) => Ok(()),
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
    use super::{macro_step, Grid};

    #[test]
    fn a_macro_step_spans_its_multiple_and_stops_at_the_stop_time() {
        let grid = |stop| Grid::new(0.0, stop, 0.5).unwrap();
        assert_eq!(macro_step(&grid(1.75), 1, 3, 1.5, 0.25), 0.25);
        assert_eq!(macro_step(&grid(10.0), 3, 3, 1.5, 0.5), 1.5);
        // t_{3+3} = 3.0 is past the stop 2.2: the step ends at the stop.
        assert!((macro_step(&grid(2.2), 3, 3, 1.5, 0.5) - 0.7).abs() < 1e-15);
        // At epoch times the grid's tolerance is a fraction of the step, not of |t|: a macro
        // step of 3 x 0.5 s from 3 s before the stop is 1.5 s, not stretched to the stop (1.5 s
        // from it, which 1e-9 |t| = 1.7 s once counted as "at the stop").
        let epoch = Grid::new(1.7e9, 1.7e9 + 10.0, 0.5).unwrap();
        assert_eq!(macro_step(&epoch, 3, 14, epoch.time(14), 0.5), 1.5);
        assert_eq!(macro_step(&epoch, 3, 18, epoch.time(18), 0.5), 1.0);
    }
}
