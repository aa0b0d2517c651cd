//! `driveby`: simulate a vehicle over a road or a railway track through the
//! FMUs, take its 'measured' bounce acceleration and pitch rate, calculate
//! the profile directly and find the damage; or do the same for recorded
//! passes. `driveby --help` lists the commands, `driveby COMMAND --help`
//! each one's options.

#![forbid(unsafe_code)]

mod cli;

use std::process::ExitCode;

use clap::Parser;
use driveby::fmu::install_logger;

fn main() -> ExitCode {
    install_logger();
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        // --help and --version print and succeed as clap has them.
        Err(e) if !e.use_stderr() => e.exit(),
        // A refused command line is one line and exit code 1, like any
        // other error.
        Err(e) => {
            let text = e.render().to_string();
            let message = text.split("\n\n").next().unwrap_or_default();
            let line: Vec<&str> = message.split_whitespace().collect();
            eprintln!(
                "driveby: {} (driveby COMMAND --help lists its options)",
                line.join(" ").trim_start_matches("error: ")
            );
            return ExitCode::FAILURE;
        }
    };
    match cli.run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("driveby: {e}");
            ExitCode::FAILURE
        }
    }
}
