//! What the fuzz targets share: a reader that turns the fuzzer's bytes into arguments, and a host
//! of the glider's exported FMI functions (linked from the rlib, as the tests do).

pub mod targets;

use fmi2_export::fmi2::host::HostLog;
use fmi2_export::types::*;
use fmi2_export::Fmi2Slave;
use glider::fmi::*;
use std::ffi::CString;

/// Reads typed values off the fuzzer's bytes; zeros once they run out.
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    pub fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut b = [0u8; N];
        let n = N.min(self.0.len());
        b[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        b
    }
    pub fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    pub fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.take())
    }
    /// Any f64 bit pattern: NaN, ±inf, subnormals and huge values included.
    pub fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    pub fn bytes(&mut self, n: usize) -> Vec<u8> {
        let n = n.min(self.0.len());
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        a.to_vec()
    }
}

/// Every value reference of the glider's table, in table order.
pub fn value_references() -> Vec<u32> {
    GliderSlave::model().variables.iter().map(|v| v.value_reference).collect()
}

/// A value reference: mostly a real one of the table, sometimes any number.
pub fn value_reference(b: &mut Bytes, table: &[u32]) -> u32 {
    let k = b.u8();
    if k < 240 {
        table[(b.u32() as usize) % table.len()]
    } else {
        b.u32()
    }
}

/// One glider instance created through fmi2Instantiate with the callbacks of a recording host.
pub struct Host {
    pub c: fmi2Component,
    pub log: Box<HostLog>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Host {
    pub fn new(logging_on: bool) -> Host {
        let log = Box::new(HostLog::default());
        let cb = Box::new(log.callbacks());
        let dir = std::env::temp_dir();
        let uri = CString::new(format!("file://{}", dir.display())).unwrap();
        let guid = CString::new(GliderSlave::model().guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"fuzz".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &*cb,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        assert!(!c.is_null(), "a valid fmi2Instantiate returned NULL: {:?}", log.take());
        Host { c, log, _cb: cb }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}
