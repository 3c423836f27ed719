//! The engine against the published ISCWSA material (docs/model.md#position-uncertainty).

mod clearance_sigmas;
mod legs;
mod properties;
mod spe67616;
mod spe90408;
mod walk_order;
mod workbooks;
