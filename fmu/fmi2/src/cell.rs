//! Where a slave keeps its variable table: built on first use, shared by every instance, and
//! released when the host unloads the FMU's binary.
//!
//! A table in a plain `static OnceLock` is never dropped. When a host dlcloses the binary (fmpy
//! after a simulation, a tool that reloads the FMU, the runner at the end of a batch) the memory
//! stays allocated while the static that pointed to it is unmapped: every load and unload cycle
//! leaked the glider's table (about 217 kB, found with valgrind memcheck). `fmi2_export!`
//! therefore registers [`ModelCell::release`] as a destructor of the binary (`.fini_array`), and
//! the cell frees the table then, unless an instance is still alive (the process is exiting while
//! a thread is inside the FMU, or a host unloads without freeing its instances): then the table
//! is left alone, as a `static` would be.

use crate::model::Model;
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

pub struct ModelCell<S: 'static> {
    table: AtomicPtr<Model<S>>,
    live_instances: AtomicUsize,
}

impl<S: 'static> Default for ModelCell<S> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: 'static> ModelCell<S> {
    pub const fn new() -> Self {
        ModelCell { table: AtomicPtr::new(std::ptr::null_mut()), live_instances: AtomicUsize::new(0) }
    }

    /// The table, built by `build` on first use (if two threads race, one table is kept).
    pub fn get_or_init(&'static self, build: impl FnOnce() -> Model<S>) -> &'static Model<S> {
        let p = self.table.load(Ordering::Acquire);
        if p.is_null() {
            self.init(build)
        } else {
            // SAFETY: a non-null pointer is a leaked Box that only `release` frees, at unload.
            unsafe { &*p }
        }
    }

    #[cold]
    fn init(&'static self, build: impl FnOnce() -> Model<S>) -> &'static Model<S> {
        let mine = Box::into_raw(Box::new(build()));
        match self.table.compare_exchange(std::ptr::null_mut(), mine, Ordering::AcqRel, Ordering::Acquire) {
            // SAFETY: as in get_or_init.
            Ok(_) => unsafe { &*mine },
            Err(theirs) => {
                // SAFETY: `mine` was never shared.
                drop(unsafe { Box::from_raw(mine) });
                unsafe { &*theirs }
            }
        }
    }

    /// An instance was created (fmi2Instantiate).
    pub fn instance_created(&self) {
        self.live_instances.fetch_add(1, Ordering::AcqRel);
    }
    /// An instance was freed (fmi2FreeInstance).
    pub fn instance_freed(&self) {
        self.live_instances.fetch_sub(1, Ordering::AcqRel);
    }
    pub fn live_instances(&self) -> usize {
        self.live_instances.load(Ordering::Acquire)
    }

    /// Frees the table if no instance is alive; the next `get_or_init` builds it again.
    ///
    /// # Safety
    /// No reference returned by `get_or_init` may be used afterwards: call it only when the
    /// binary is being unloaded (the destructor `fmi2_export!` registers).
    pub unsafe fn release(&self) {
        if self.live_instances() != 0 {
            return;
        }
        let p = self.table.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            // SAFETY: the pointer came from Box::into_raw in `init`.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{DefaultExperiment, ModelInfo};

    fn empty() -> Model<()> {
        let info = ModelInfo {
            model_name: "M",
            model_identifier: "M",
            description: "",
            author: "",
            version: "1",
            license: "",
            generation_tool: "",
            units: vec![],
            log_categories: vec![],
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: None, step_size: 0.1 },
        };
        Model::new(info, vec![], &()).unwrap()
    }

    #[test]
    fn the_table_is_built_once_kept_while_instances_live_and_released_after() {
        static CELL: ModelCell<()> = ModelCell::new();
        let a = CELL.get_or_init(empty) as *const Model<()>;
        let b = CELL.get_or_init(|| unreachable!("built once")) as *const Model<()>;
        assert_eq!(a, b);
        CELL.instance_created();
        unsafe { CELL.release() };
        assert!(!CELL.table.load(Ordering::Acquire).is_null(), "an instance is alive: the table stays");
        CELL.instance_freed();
        unsafe { CELL.release() };
        assert!(CELL.table.load(Ordering::Acquire).is_null(), "no instance: released");
        let mut built = false;
        CELL.get_or_init(|| {
            built = true;
            empty()
        });
        assert!(built, "built again on the next use (the binary was loaded again)");
        unsafe { CELL.release() };
    }
}
