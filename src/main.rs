//! `capsim`: command-line front end of the capsim library.
//!
//! Exit status: 0 on success (whatever the physical outcome: steady, burst or failed is in the
//! summary), 2 on bad input (one line naming the field and its accepted range), 1 on an I/O
//! or internal error.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::main()
}
