//! The engine against the published ISCWSA material (domain.md §10).

mod clearance_sigmas;
mod properties;
mod workbooks;
