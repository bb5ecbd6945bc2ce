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
mod critical;
mod fit;
mod fold3d;
mod lut;
mod output;
mod passage;
mod provenance;
mod reproduce;
mod run;
mod run3d;
mod shapes;
mod steady;
mod sweep;
mod tube;
mod validate;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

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

/// Longest error line printed (bytes, before the ellipsis).
const MAX_MESSAGE: usize = 400;

/// One clean line of an error message: control characters shown as `\u{..}`, whitespace runs
/// collapsed, the parser libraries' type names in words, no OS error numbers, at most
/// [`MAX_MESSAGE`] bytes.
pub fn clean_message(text: &str) -> String {
    let mut line = String::new();
    for c in text.chars() {
        if c == '\n' || c == '\t' || c == '\r' {
            if !line.ends_with(' ') {
                line.push(' ');
            }
        } else if c.is_control() {
            line.push_str(&c.escape_unicode().to_string());
        } else {
            line.push(c);
        }
    }
    let words = [
        ("expected f64", "expected a number"),
        ("expected usize", "expected a non-negative integer"),
        ("expected a boolean", "expected true or false"),
        ("invalid type: floating point", "invalid type: number"),
        (
            "data did not match any variant of untagged enum CaValue",
            "expected a number, a list of numbers or a text \"start:stop:step\"",
        ),
        ("invalid digit found in string", "not a number"),
    ];
    for (from, to) in words {
        line = line.replace(from, to);
    }
    while let Some(i) = line.find(" (os error") {
        let end = line[i..].find(')').map_or(line.len(), |k| i + k + 1);
        line.replace_range(i..end, "");
    }
    let line = line.trim().to_string();
    if line.len() <= MAX_MESSAGE {
        return line;
    }
    let mut cut = MAX_MESSAGE;
    while !line.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}…", &line[..cut])
}

/// The exit status of a run's or a steady solve's status, from the one outcome enum
/// ([`capsim::solve::transient::Status::exit_code`]; see the crate docs).
fn exit_code(status: &str) -> ExitCode {
    let status = capsim::solve::transient::Status::from_name(status);
    ExitCode::from(status.map_or(0, |s| s.exit_code()))
}

/// The message of a refused input (exit status 2): an error that refuses a parameter
/// (`CapsimError::InvalidParameter`, `CapsimError::Refused`, e.g. an unusable output folder).
fn refused_input(e: &anyhow::Error) -> Option<String> {
    use capsim::CapsimError;
    e.downcast_ref::<CapsimError>()
        .filter(|c| {
            matches!(
                c,
                CapsimError::InvalidParameter { .. } | CapsimError::Refused { .. }
            )
        })
        .map(|c| c.to_string())
}

/// A flag's refused value in the words of a refused key: `error: invalid field = value:
/// expected …` (the field the flag's name with '_' for '-', as the TOML file spells it).
fn value_error_line(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let text = |kind| match e.get(kind)? {
        ContextValue::String(s) => Some(s.clone()),
        _ => None,
    };
    let (arg, value) = (
        text(ContextKind::InvalidArg)?,
        text(ContextKind::InvalidValue)?,
    );
    let field = arg
        .trim_start_matches('-')
        .split([' ', '='])
        .next()?
        .replace('-', "_");
    let why = std::error::Error::source(e).map_or(String::new(), |s| s.to_string());
    Some(format!("error: invalid {field} = {value}: {why}"))
}

/// The parser's message of missing required arguments on one line: its first line and the
/// indented list under it (`error: the following required arguments were not provided:
/// --viscosity <VISCOSITY>, --radius <RADIUS>`).
fn missing_arguments(text: &str) -> String {
    let mut lines = text.lines();
    let head = lines.next().unwrap_or("error: required arguments missing");
    let missing: Vec<String> = lines
        .take_while(|l| !l.trim().is_empty())
        .map(|l| format!("'{}'", l.trim()))
        .collect();
    format!("{head} {}", missing.join(", "))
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
            if let Some(line) = value_error_line(&e) {
                eprintln!("{}", clean_message(&line));
                return ExitCode::from(2);
            }
            let text = e.render().to_string();
            if e.kind() == ErrorKind::MissingRequiredArgument {
                eprintln!("{}", clean_message(&missing_arguments(&text)));
                return ExitCode::from(2);
            }
            let line = text.lines().next().unwrap_or("error: bad arguments");
            // Keep the parser's "did you mean" suggestion on the same line.
            match text.lines().find(|l| l.trim_start().starts_with("tip:")) {
                Some(tip) => eprintln!("{}", clean_message(&format!("{line} ({})", tip.trim()))),
                None => eprintln!("{}", clean_message(line)),
            }
            return ExitCode::from(2);
        }
    };
    // The flags renamed since 0.1, read under their aliases: a warning once the work is done.
    for arg in std::env::args().skip(1) {
        let name = arg.split('=').next().unwrap_or("").trim_start_matches("--");
        if let Some((old, new)) = capsim_front::keys::RENAMED
            .iter()
            .find(|(old, _)| arg.starts_with("--") && *old == name.replace('-', "_"))
        {
            capsim_front::keys::deprecate(
                &format!("--{old}"),
                &format!("--{}", new.replace('_', "-")),
            );
        }
    }
    let result = match cli.command {
        Command::Run(a) => run::run(&a).map(|status| exit_code(&status)),
        Command::Run3d(a) => run3d::run3d(&a).map(|status| exit_code(&status)),
        Command::Steady(a) => steady::steady_command(&a).map(|status| exit_code(&status)),
        Command::Tube(a) => tube::tube_command(&a).map(ExitCode::from),
        Command::Lut(a) => lut::lut_command(&a).map(ExitCode::from),
        Command::Sweep(a) => {
            sweep::sweep(&a).map(|all| exit_code(if all { "steady" } else { "failed" }))
        }
        Command::Fit(a) => fit::fit(&a).map(|status| exit_code(&status)),
        Command::Merge(a) => {
            sweep::merge(&a).map(|all| exit_code(if all { "steady" } else { "failed" }))
        }
        Command::Critical(a) => critical::critical(&a).map(ExitCode::from),
        Command::Shapes(a) => shapes::shapes(&a).map(|_| ExitCode::SUCCESS),
        Command::Reproduce(a) => reproduce::reproduce(&a).map(|_| ExitCode::SUCCESS),
        Command::Validate(a) => validate::validate(&a).map(|_| ExitCode::SUCCESS),
    };
    for warning in capsim_front::keys::deprecated() {
        if !matches!(&result, Err(e) if refused_input(e).is_some()) {
            eprintln!("warning: {warning}");
        }
    }
    match result {
        Ok(code) => code,
        Err(e) => {
            if let Some(input) = refused_input(&e) {
                eprintln!("error: {}", clean_message(&input));
                ExitCode::from(2)
            } else {
                eprintln!("error: {}", clean_message(&format!("{e:#}")));
                ExitCode::from(1)
            }
        }
    }
}
