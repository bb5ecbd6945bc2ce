//! `capsim`: command-line front end of the capsim library.
//!
//! Exit status: 0 on success (whatever the physical outcome: steady, burst or failed is in the
//! summary), 2 on bad input (one line naming the field and its accepted range), 1 on an I/O
//! or internal error.

mod args;
mod output;
mod reproduce;
mod run;
mod shapes;
mod solve;
mod validate;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

/// A user-input error: printed on one line, exit status 2.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

impl From<capsim::CapsimError> for InputError {
    fn from(e: capsim::CapsimError) -> Self {
        InputError(e.to_string())
    }
}

/// Parses the command line and runs the command.
fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or("error: bad arguments");
            eprintln!("{line}");
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Run(a) => run::run(&a),
        Command::Steady(a) => solve::steady(&a),
        Command::Sweep(a) => solve::sweep(&a),
        Command::Critical(a) => solve::critical(&a),
        Command::Shapes(a) => shapes::shapes(&a),
        Command::Reproduce(a) => reproduce::reproduce(&a),
        Command::Validate(a) => validate::validate(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if let Some(input) = e.downcast_ref::<InputError>() {
                eprintln!("error: {input}");
                ExitCode::from(2)
            } else {
                eprintln!("error: {e:#}");
                ExitCode::from(1)
            }
        }
    }
}
