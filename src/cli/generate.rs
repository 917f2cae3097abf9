//! `coplan generate`: a random valid scenario of a family from a seed, as TOML.

use anyhow::{Context, Result};
use coplan::generator::{Family, generate_sized};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `coplan generate`.
#[derive(clap::Args)]
pub struct GenerateArgs {
    /// Family of battlefields.
    #[arg(value_enum)]
    pub family: Family,
    /// Seed; the same family, size and seed always give the same scenario.
    pub seed: u64,
    /// The size knob of a suite family (paper-like, dense-threats: threats; walls: gap
    /// width, m; teams: vehicles; scale: side, km; popups: pop-ups); omitted: its default.
    #[arg(long)]
    pub size: Option<u32>,
    /// Output TOML file; omitted: standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

pub fn run(args: &GenerateArgs) -> Result<ExitCode> {
    let s = generate_sized(args.family, args.size, args.seed).map_err(anyhow::Error::msg)?;
    let text = toml::to_string(s.file()).context("cannot write the scenario as TOML")?;
    match &args.output {
        Some(path) => super::write_file(path, &text)?,
        None => outln!("{}", text.trim_end()),
    }
    Ok(ExitCode::SUCCESS)
}
