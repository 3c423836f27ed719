//! `boresight models`: the bundled ISCWSA error models, by id and short name (what
//! `--error-model` accepts), with their tool type and long name.

use anyhow::Result;
use boresight_pipeline::{BundledModel, bundled_models};

use crate::Outcome;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Only the models whose id, short name, type or long name contains this (any case).
    #[arg(value_name = "TEXT")]
    pub filter: Option<String>,
}

/// The listing: one aligned row per model, a header first.
pub fn listing(models: &[BundledModel]) -> String {
    let rows: Vec<[&str; 4]> = models
        .iter()
        .map(|m| {
            [
                m.id.as_str(),
                m.short_name.as_str(),
                m.tool_type.as_str(),
                m.long_name.as_str(),
            ]
        })
        .collect();
    let header = ["id", "short name", "type", "long name"];
    let mut width = [0usize; 3];
    for row in rows.iter().chain(std::iter::once(&header)) {
        for (w, cell) in width.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let mut out = String::new();
    for row in std::iter::once(&header).chain(&rows) {
        for (w, cell) in width.iter().zip(row) {
            out.push_str(cell);
            out.push_str(&" ".repeat(w - cell.chars().count() + 2));
        }
        out.push_str(row[3]);
        out.push('\n');
    }
    out
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut models = bundled_models();
    if let Some(filter) = &args.filter {
        let wanted = filter.to_lowercase();
        models.retain(|m| {
            [&m.id, &m.short_name, &m.tool_type, &m.long_name]
                .iter()
                .any(|s| s.to_lowercase().contains(&wanted))
        });
    }
    print!("{}", listing(&models));
    eprintln!(
        "models: {} bundled; give the id or the short name to --error-model, or a model \
         file in the ISCWSA JSON format",
        models.len()
    );
    Ok(Outcome::Success)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_listing_names_ids_and_short_names_in_aligned_columns() {
        let models = bundled_models();
        let text = listing(&models);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), models.len() + 1);
        assert!(lines[0].starts_with("id "));
        let row = lines
            .iter()
            .find(|l| l.starts_with("A001Mc "))
            .expect("A001Mc is bundled"); // ok: test
        assert!(row.contains("MWD+SRGM"), "{row}");
        let column = lines[0].find("short name").expect("header"); // ok: test
        assert_eq!(row.find("MWD+SRGM"), Some(column));
    }
}
