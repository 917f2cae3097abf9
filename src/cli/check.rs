//! `coplan check`: validate and summarise.

use anyhow::Result;
use coplan::Scenario;
use std::process::ExitCode;

pub fn run(s: &Scenario) -> Result<ExitCode> {
    let a = s.area();
    let p = s.planner();
    let popups = s.popup_threats().count();
    outln!("scenario {}: valid", s.name());
    outln!(
        "  area        {:.1} km × {:.1} km",
        a.width() / 1000.0,
        a.height() / 1000.0
    );
    outln!(
        "  vehicles    {} ({})",
        s.vehicles().len(),
        join(s.vehicles().iter().map(|v| v.id.0.as_str()))
    );
    outln!(
        "  targets     {} ({})",
        s.targets().len(),
        join(s.targets().iter().map(|t| t.id.0.as_str()))
    );
    outln!(
        "  threats     {} known, {} pop-up",
        s.threats().len() - popups,
        popups
    );
    outln!("  obstacles   {}", s.obstacles().len());
    let (nx, ny) = (
        (a.width() / p.grid_cell_m).ceil(),
        (a.height() / p.grid_cell_m).ceil(),
    );
    outln!(
        "  planner     method {}, grid {nx} × {ny} cells of {} m, λ = {}, k = {}",
        p.method.as_str(),
        p.grid_cell_m,
        p.lambda,
        p.k_paths
    );
    Ok(ExitCode::SUCCESS)
}

fn join<'a>(ids: impl Iterator<Item = &'a str>) -> String {
    ids.collect::<Vec<_>>().join(", ")
}
