//! Integration tests of the solver: the shared test vectors, round trips through the
//! forward model, and the paper's eq. 10 against the exact solve.

mod common;
mod eq10;
mod round_trip;
mod vectors;
