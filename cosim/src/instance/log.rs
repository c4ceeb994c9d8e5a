//! The log of an instance: the buffer its messages go to, and FMI 2.0's callbacks (through
//! the C shim `csrc/logger.c`, which formats the variadic message) that fill it.

use fmi_sys::fmi2 as ffi;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// Messages an instance logged: (status, category, text).
#[derive(Debug, Default)]
pub struct LogBuffer {
    messages: Mutex<Vec<(u32, String, String)>>,
}

impl LogBuffer {
    /// The fmi2CallbackFunctions of an instance that logs into `buffer` (through the C shim
    /// `csrc/logger.c`, which formats the variadic message) and allocates with calloc/free;
    /// `buffer` must outlive the instance.
    pub fn callbacks(buffer: &LogBuffer) -> ffi::fmi2CallbackFunctions {
        type Variadic = unsafe extern "C" fn(
            *mut c_void,
            *const c_char,
            ffi::fmi2Status,
            *const c_char,
            *const c_char,
            ...
        );
        // SAFETY: fmi2Status is a C int: the two types are the same C function type.
        let logger: Variadic = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
                Variadic,
            >(cosim_logger)
        };
        ffi::fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: Some(calloc_cb),
            freeMemory: Some(free_cb),
            stepFinished: None,
            componentEnvironment: buffer as *const LogBuffer as *mut c_void,
        }
    }

    /// Every message logged so far (status, category, text).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        self.messages.lock().map(|m| m.clone()).unwrap_or_default()
    }

    /// The last three messages of status Discard or worse, as ": msg | msg" (empty if none).
    pub(crate) fn error_log(&self) -> String {
        let m = self.messages();
        let errors: Vec<String> = m
            .iter()
            .rev()
            .filter(|(s, _, _)| *s >= 2)
            .take(3)
            .map(|(_, _, t)| t.clone())
            .collect();
        if errors.is_empty() {
            String::new()
        } else {
            format!(
                ": {}",
                errors.into_iter().rev().collect::<Vec<_>>().join(" | ")
            )
        }
    }
}

extern "C" {
    fn cosim_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// Receives one formatted message from the C shim (`csrc/logger.c`).
///
/// # Safety
/// Called by the shim with `env` the instance's [`LogBuffer`] and NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn cosim_log_sink(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: env points to the LogBuffer boxed in the Instance, alive while it exists.
    let buffer = unsafe { &*(env as *const LogBuffer) };
    if let Ok(mut m) = buffer.messages.lock() {
        m.push((status as u32, text(category), text(message)));
    }
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    unsafe { libc_calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    unsafe { libc_free(p) }
}

extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}
