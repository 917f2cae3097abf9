//! `coplan field`: the potential field, its candidate streamlines, an SVG and a JSON export.

use anyhow::{Result, bail};
use coplan::Scenario;
use coplan::field::{self, Field, FieldCandidates, PairStatus};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Arguments of `coplan field`.
#[derive(clap::Args)]
pub struct FieldArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Output SVG of the field and every candidate streamline.
    #[arg(short, long, default_value = "field.svg")]
    pub output: PathBuf,
    /// Also write the field as JSON (file contract: nx, ny, cell_m, origin_m, kind, u, fixed,
    /// gamma).
    #[arg(long)]
    pub export: Option<PathBuf>,
    /// Draw and export the unsteady field after this many explicit steps instead of the steady one.
    #[arg(long)]
    pub snapshot: Option<u32>,
    /// Target whose field is drawn (default: the first).
    #[arg(long)]
    pub target: Option<String>,
    /// Print where the time went.
    #[arg(long)]
    pub timings: bool,
    /// Refine the drawn candidates by convex programs and draw their seeds too (also on with
    /// `[planner.refine] enabled`).
    #[arg(long)]
    pub refine: bool,
}

pub fn run(s: &Scenario, args: &FieldArgs) -> Result<ExitCode> {
    if let Some(step) = args.snapshot {
        // The flag obeys the same range and [limits] as `snapshot_steps` in the file.
        let mut file = s.file().clone();
        file.planner.field.snapshot_steps = vec![step];
        Scenario::new(file, &format!("--snapshot {step}"))?;
    }
    let index = target_index(s, args)?;
    let t0 = Instant::now();
    let result = field::generate(s);
    let total_ms = t0.elapsed().as_secs_f64() * 1e3;
    print_pairs(&result);
    for note in &result.notes {
        outln!("note: {note}");
    }
    let shown = shown_field(s, args, index, &result);
    let mut cands: Vec<_> = result
        .pairs
        .iter()
        .filter(|p| p.target == shown.1)
        .flat_map(|p| p.candidates.clone())
        .collect();
    if args.refine || s.planner().refine.enabled {
        super::refine_drawn(s, &mut cands);
    }
    super::write_file(
        &args.output,
        &coplan::report::field_svg(s, &shown.1, &shown.0, &cands),
    )?;
    outln!("wrote {}", args.output.display());
    if let Some(path) = &args.export {
        let gamma = s.planner().field.gamma(shown.0.grid.cell_m);
        super::write_file(path, &coplan::report::field_json(s, &shown.0, gamma))?;
        outln!("wrote {}", path.display());
    }
    if args.timings {
        print_timings(s, &result, total_ms);
    }
    let no_path = result
        .pairs
        .iter()
        .filter(|p| p.status == PairStatus::NoPath)
        .count();
    Ok(if no_path == result.pairs.len() {
        super::nothing_usable("field: no streamline reaches any target (every pair: no path)")
    } else {
        ExitCode::SUCCESS
    })
}

/// The index of the target named by `--target` (the first without it), checked before any
/// computation.
fn target_index(s: &Scenario, args: &FieldArgs) -> Result<usize> {
    let Some(id) = &args.target else {
        return Ok(0);
    };
    match s.targets().iter().position(|t| t.id.0 == *id) {
        Some(i) => Ok(i),
        None => bail!(
            "--target {id}: no such target; the scenario has {}",
            s.targets()
                .iter()
                .map(|t| t.id.0.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The field to draw and export: target `index`'s steady field, which `generate` already
/// solved, or a snapshot of it.
fn shown_field(
    s: &Scenario,
    args: &FieldArgs,
    index: usize,
    result: &FieldCandidates,
) -> (Field, coplan::scenario::TargetId) {
    let steady = &result.steady[index];
    let f = match args.snapshot {
        Some(step) => field::snapshot_fields(&steady.grid, &s.planner().field, &[step]).remove(0),
        None => steady.clone(),
    };
    (f, s.targets()[index].id.clone())
}

fn print_pairs(result: &FieldCandidates) {
    for p in &result.pairs {
        let status = match p.status {
            PairStatus::Ok => "ok",
            PairStatus::NoPath => "NO PATH",
        };
        outln!(
            "{} → {}: {} candidate(s), {status}; sink field: {} of {} directions reached, {} near-duplicates dropped",
            p.vehicle,
            p.target,
            p.candidates.len(),
            p.sink_reached,
            p.sink_reached + p.sink_stopped,
            p.duplicates
        );
        super::print_candidates(&p.candidates);
    }
}

fn print_timings(s: &Scenario, r: &FieldCandidates, total_ms: f64) {
    let t = &r.timings;
    let g = &r.steady[0].grid;
    outln!(
        "timings (grid {} × {}, {}, {}):",
        g.nx,
        g.ny,
        coplan::report::count(s.targets().len(), "target"),
        coplan::report::count(s.vehicles().len(), "vehicle")
    );
    outln!(
        "  steady solve     {:8.2} ms  (CG iterations {:?}, convergence factor {} per iteration)",
        t.steady_ms,
        r.steady_iterations,
        r.steady_stats
            .iter()
            .map(|st| format!("{:.3}", st.convergence_factor))
            .collect::<Vec<_>>()
            .join(", ")
    );
    // One run per target, to its largest step.
    let updates: f64 = r
        .snapshot_steps
        .iter()
        .filter_map(|steps| steps.iter().max())
        .map(|&n| f64::from(n) * g.len() as f64)
        .sum();
    let rate = if t.snapshots_ms > 0.0 {
        format!(", {:.2} G cell updates/s", updates / t.snapshots_ms / 1e6)
    } else {
        String::new()
    };
    outln!(
        "  snapshots        {:8.2} ms  (steps {:?}{rate})",
        t.snapshots_ms,
        r.snapshot_steps
    );
    outln!(
        "  sink solves      {:8.2} ms  ({} solves, CG iterations {} in all, {})",
        t.sink_solve_ms,
        t.sink_solves,
        t.sink_iterations,
        t.sink_route.label()
    );
    outln!("  tracing          {:8.2} ms", t.trace_ms);
    outln!("  total            {:8.2} ms", total_ms);
}
