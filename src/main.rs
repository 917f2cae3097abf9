//! The `coplan` command: argument parsing and dispatch only.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    match cli::run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("coplan: error: {e:#}");
            ExitCode::from(1)
        }
    }
}
