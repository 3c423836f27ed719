//! `boresight`: borehole survey probe logs to well trajectories.
//!
//! The binary only wires the library crates together: it parses options, shows progress,
//! draws plots and maps failures to exit codes (docs/reference/exit-codes.md). The run's
//! set-up and the pipeline are `boresight-pipeline`'s, the shapes of the outputs
//! `boresight-render`'s, the file formats `boresight-formats`'.

use std::process::ExitCode;

use clap::{CommandFactory, Parser, Subcommand};

/// mimalloc keeps freed memory for the next allocation instead of handing it back to the
/// kernel: a run that builds large columns one after another then touches fresh pages
/// once, not at every step (measured on `trajectory` over a million stations).
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod args;
mod cmd;
mod hints;
mod pages;
mod plot;
mod progress;
mod survey_input;

#[derive(Debug, Parser)]
#[command(
    name = "boresight",
    version,
    arg_required_else_help = true,
    about = "Borehole survey probe logs to well trajectories",
    long_about = "Borehole survey probe logs to well trajectories: station readings to inclination, azimuth, toolface and dip with the tilted-fluxgate sensor model solved exactly; stations to positions by minimum curvature; CSV, JSON and Parquet out."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Raw probe log(s) -> stations -> angles -> QC -> trajectory.
    Process(Box<cmd::process::Args>),
    /// What a log holds: channels or columns, rates, time and depth span, stills found.
    Inspect(cmd::inspect::Args),
    /// A calibration run (stand, many still orientations) -> the probe's sensor model.
    Calibrate(cmd::calibrate::Args),
    /// A synthetic probe log from a well plan and a sensor model, with its truth.
    Simulate(cmd::simulate::Args),
    /// Raw readings averaged per station (md, gx..bz) -> angles and QC.
    Solve(cmd::solve::Args),
    /// A station list (md, inc, azi) -> trajectory.
    Trajectory(cmd::trajectory::Args),
    /// A well file's survey program (legs of several runs and tools) -> its definitive
    /// survey, with the uncertainty across the legs.
    Well(cmd::well::Args),
    /// Plan view and vertical section (and QC against MD) of trajectories, as SVG.
    Plot(cmd::plot::Args),
    /// Regression check of a trajectory against a golden one.
    Check(cmd::check::Args),
    /// Anti-collision: closest approach and ISCWSA separation factor against offset wells.
    Clearance(Box<cmd::clearance::Args>),
    /// Anti-collision against a whole field: every well within a radius, an alarm report.
    Scan(Box<cmd::scan::Args>),
    /// The bundled ISCWSA error models: ids and short names for --error-model.
    Models(cmd::models::Args),
    /// A shell completion script on stdout (bash, zsh, fish, elvish, powershell).
    Completions(cmd::shell::CompletionsArgs),
    /// The man page (roff) on stdout, or one per command in a folder.
    Man(cmd::shell::ManArgs),
}

/// What a command reports besides success: exit statuses of docs/reference/exit-codes.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// 0.
    Success,
    /// 1: `check` found a difference beyond tolerance.
    Differences,
    /// 3: `--strict` and some station was flagged (or, for `clearance`, a separation
    /// factor fell below `--min-sf`).
    Flagged,
}

fn main() -> ExitCode {
    pages::small();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version go to stdout with status 0.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprint!("{}", usage_error(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    let result = match &cli.command {
        Command::Process(a) => cmd::process::run(a),
        Command::Inspect(a) => cmd::inspect::run(a),
        Command::Simulate(a) => cmd::simulate::run(a),
        Command::Calibrate(a) => cmd::calibrate::run(a),
        Command::Solve(a) => cmd::solve::run(a),
        Command::Trajectory(a) => cmd::trajectory::run(a),
        Command::Well(a) => cmd::well::run(a),
        Command::Check(a) => cmd::check::run(a),
        Command::Plot(a) => cmd::plot::run(a),
        Command::Clearance(a) => cmd::clearance::run(a),
        Command::Scan(a) => cmd::scan::run(a),
        Command::Models(a) => cmd::models::run(a),
        Command::Completions(a) => cmd::shell::completions(a, Cli::command()),
        Command::Man(a) => cmd::shell::man(a, Cli::command()),
    };
    match result {
        Ok(Outcome::Success) => ExitCode::SUCCESS,
        Ok(Outcome::Differences) => ExitCode::from(1),
        Ok(Outcome::Flagged) => ExitCode::from(3),
        Err(e) => {
            eprintln!("boresight: error: {}", one_line(&e));
            ExitCode::from(2)
        }
    }
}

/// A usage error as clap wrote it (what is missing or wrong, its suggestions and possible
/// values, the usage line), its first line prefixed with the tool's name so that a script's
/// log says who spoke; a bare `boresight` gets the help, on stderr.
fn usage_error(text: &str) -> String {
    let text = text.trim_end();
    let body = match text.strip_prefix("error: ") {
        Some(rest) => format!("boresight: error: {rest}"),
        None => text.to_string(),
    };
    format!("{body}\n")
}

/// An error as one line: the context chain joined by ": ", each library error in this
/// command line's words ([`hints`]), a cause that its error's own message already says left
/// out (errors that print their source).
pub fn one_line(e: &anyhow::Error) -> String {
    let mut message = String::new();
    for cause in e.chain() {
        let text = hints::in_cli_words(cause).unwrap_or_else(|| cause.to_string());
        if message.contains(&text) {
            continue;
        }
        if !message.is_empty() {
            message.push_str(": ");
        }
        message.push_str(&text);
    }
    message.replace(['\n', '\r'], " ")
}
