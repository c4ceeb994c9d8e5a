//! The ELF and PE bounds check that runs before an FMU's library is loaded: any bytes are
//! accepted or refused with a message, never a panic; an accepted ELF's header fields
//! lie inside the input.
#![no_main]
use cosim::binary_check::{check_elf, check_pe};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if check_elf(data).is_ok() {
        assert!(data.len() >= 52 && data.starts_with(b"\x7fELF"));
    }
    if check_pe(data).is_ok() {
        assert!(data.len() >= 64 && data.starts_with(b"MZ"));
    }
});
