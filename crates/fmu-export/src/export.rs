//! The C symbols: `export_fmu!` emits them for a model type (`fmi3`; it
//! invokes `fmi2`'s macro for the FMI 2 ones). The macros are
//! `#[macro_export]`, so they are named from the crate's root.

mod fmi2;
mod fmi3;
