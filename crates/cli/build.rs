//! Links the `boresight` binary at a fixed address on Linux with glibc (`-no-pie`).
//!
//! A position-independent binary of this size carries 53,000 relocations that the loader
//! applies at every start, each write to a page of its own tables a page fault: measured,
//! `boresight --version` took 3.2 ms and 620 page faults against 1.9 ms and 275 linked at a
//! fixed address (50 runs each), and a scan of 10 short wells 9 % less wall time. Every
//! command pays it, and a CI job runs the command once per fixture. What the address space
//! loses is the randomised place of the binary's own code; its libraries, heap and stacks
//! are still randomised, and the code is memory-safe Rust.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let env = std::env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
    if os == "linux" && env == "gnu" {
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
}
