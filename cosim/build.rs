//! Compiles the C shim that receives the FMUs' variadic log calls.
fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .compile("cosim_logger");
}
