//! The engine against the published ISCWSA material (domain.md §10).

mod workbooks;
