//! Long computations with the GIL released, interruptible by Ctrl-C.

use capsim::solve::budget::interrupt_all;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::Duration;

/// How often the waiting thread looks for Python's signals (Ctrl-C).
const SIGNAL_POLL: Duration = Duration::from_millis(20);

/// Runs `work` on a worker thread while this thread, with the GIL released, waits for its
/// result and every [`SIGNAL_POLL`] takes the GIL to run Python's signal handlers. When one
/// raises (Ctrl-C raises `KeyboardInterrupt`), every interruptible computation is asked to stop
/// ([`interrupt_all`]: the solvers check their [`capsim::solve::budget::Deadline`] between units
/// of work), the worker is joined and the exception propagates.
pub fn without_gil<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    let panicked = || PyRuntimeError::new_err("capsim: the computation panicked");
    std::thread::scope(|scope| {
        let (sender, mut receiver) = channel();
        scope.spawn(move || {
            let _ = sender.send(catch_unwind(AssertUnwindSafe(work)));
        });
        loop {
            let (got, back) = py.detach(move || (receiver.recv_timeout(SIGNAL_POLL), receiver));
            receiver = back;
            match got {
                Ok(result) => return result.map_err(|_| panicked()),
                Err(RecvTimeoutError::Disconnected) => return Err(panicked()),
                Err(RecvTimeoutError::Timeout) => {
                    if let Err(signal) = py.check_signals() {
                        interrupt_all();
                        let _ = py.detach(move || receiver.recv());
                        return Err(signal);
                    }
                }
            }
        }
    })
}

/// A library error as Python's `ValueError` (bad input: the message names the field and the
/// accepted range).
pub fn value_error(e: capsim::CapsimError) -> PyErr {
    PyValueError::new_err(e.to_string())
}
