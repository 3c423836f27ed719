//! Integration tests of the survey crate: published listings and properties.

mod common;
mod properties;
mod reference;
