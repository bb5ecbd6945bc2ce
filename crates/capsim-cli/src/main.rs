//! `capsim`: command-line front end of the capsim library.
//!
//! Exit status: 0 on success, including the physical answers `steady` and `burst`; 3 for a run
//! left `unfinished` (t_max reached while still approaching a steady state); 4 for a `failed`
//! run or steady solve (the reason is in the summary); 2 on bad input (one line naming the field
//! and its accepted range); 1 on an I/O or internal error.

/// `println!` on stdout, except that a closed stdout (a reader gone from the pipe) ends the
/// program quietly instead of panicking.
macro_rules! outln {
    ($($t:tt)*) => { $crate::write_stdout(format_args!($($t)*), true) };
}

/// `print!` on stdout with the same closed-pipe rule as [`outln!`].
macro_rules! out {
    ($($t:tt)*) => { $crate::write_stdout(format_args!($($t)*), false) };
}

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

/// Writes to stdout; on a closed pipe exits with status 0 (the reader has what it wanted), on
/// another write error with status 1.
pub fn write_stdout(args: std::fmt::Arguments, newline: bool) {
    use std::io::Write;
    let mut o = std::io::stdout().lock();
    let done = o
        .write_fmt(args)
        .and_then(|_| if newline { o.write_all(b"\n") } else { Ok(()) })
        .and_then(|_| o.flush());
    if let Err(e) = done {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// The exit status of a run's or a steady solve's status (see the crate docs).
fn exit_code(status: &str) -> ExitCode {
    match status {
        "unfinished" => ExitCode::from(3),
        "failed" => ExitCode::from(4),
        _ => ExitCode::SUCCESS,
    }
}

/// Parses the command line and runs the command.
fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                out!("{}", e.render());
                return ExitCode::SUCCESS;
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                // No command: the usage on stderr, a usage error.
                eprint!("{}", e.render());
                return ExitCode::from(2);
            }
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or("error: bad arguments");
            // Keep the parser's "did you mean" suggestion on the same line.
            match text.lines().find(|l| l.trim_start().starts_with("tip:")) {
                Some(tip) => eprintln!("{line} ({})", tip.trim()),
                None => eprintln!("{line}"),
            }
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Run(a) => run::run(&a).map(|status| exit_code(&status)),
        Command::Steady(a) => solve::steady(&a).map(|status| exit_code(&status)),
        Command::Sweep(a) => solve::sweep(&a).map(|_| ExitCode::SUCCESS),
        Command::Critical(a) => solve::critical(&a).map(|_| ExitCode::SUCCESS),
        Command::Shapes(a) => shapes::shapes(&a).map(|_| ExitCode::SUCCESS),
        Command::Reproduce(a) => reproduce::reproduce(&a).map(|_| ExitCode::SUCCESS),
        Command::Validate(a) => validate::validate(&a).map(|_| ExitCode::SUCCESS),
    };
    match result {
        Ok(code) => code,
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
