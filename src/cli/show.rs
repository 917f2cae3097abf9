//! `coplan show`: draw the battlefield.

use anyhow::Result;
use coplan::Scenario;
use std::path::Path;
use std::process::ExitCode;

pub fn run(s: &Scenario, output: &Path) -> Result<ExitCode> {
    super::write_file(output, &coplan::report::map_svg(s))?;
    outln!("wrote {}", output.display());
    Ok(ExitCode::SUCCESS)
}
