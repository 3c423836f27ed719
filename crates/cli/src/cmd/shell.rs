//! `boresight completions SHELL` and `boresight man`: shell completions (clap_complete) and
//! man pages (clap_mangen), made from the same clap definition as the parser, so that they
//! never drift from the options.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap_complete::Shell;

use crate::Outcome;

#[derive(Debug, clap::Args)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell.
    #[arg(value_name = "SHELL", value_enum)]
    pub shell: Shell,
}

#[derive(Debug, clap::Args)]
pub struct ManArgs {
    /// Write a page per command (boresight.1, boresight-process.1, ...) in this folder
    /// instead of the main page on stdout.
    #[arg(short, long, value_name = "DIR")]
    pub output: Option<PathBuf>,
}

/// The completion script of `shell` for `command` on stdout.
pub fn completions(args: &CompletionsArgs, mut command: clap::Command) -> Result<Outcome> {
    let name = command.get_name().to_string();
    clap_complete::generate(args.shell, &mut command, name, &mut std::io::stdout());
    Ok(Outcome::Success)
}

/// The man page(s) of `command`.
pub fn man(args: &ManArgs, command: clap::Command) -> Result<Outcome> {
    match &args.output {
        Some(dir) => {
            std::fs::create_dir_all(dir).with_context(|| dir.display().to_string())?;
            clap_mangen::generate_to(command, dir).with_context(|| dir.display().to_string())?;
            eprintln!("man: pages written in {}", dir.display());
        }
        None => {
            let mut page = Vec::new();
            clap_mangen::Man::new(command).render(&mut page)?;
            use std::io::Write;
            std::io::stdout().write_all(&page)?;
        }
    }
    Ok(Outcome::Success)
}
