//! "How it was solved": the solve records of a plan or a simulation as a Markdown table, and
//! the console lines of the calls that were not optimal.

use crate::solve_log::SolveRecord;
use std::fmt::Write;

/// The section "How it was solved" for `log` (a line saying so when no optimiser ran).
pub fn solver_table(md: &mut String, log: &[SolveRecord]) {
    md.push_str("## How it was solved\n\n");
    if log.is_empty() {
        md.push_str("No optimiser ran.\n\n");
        return;
    }
    md.push_str(
        "Every optimiser call, aggregated per stage, subject and solver: the largest problem \
         (variables × constraints, nonzeros), the solver's own status and coplan's reading \
         of it, iterations over all calls, the one call's objective, the largest final \
         residual (primal for clarabel and the field's backward error, the gradient norm for \
         L-BFGS) and why the calls stopped.\n\n\
         | stage | subject | solver | calls | largest problem | status | read as | iterations \
         | objective | residual | stop | time (ms) |\n\
         |---|---|---|---:|---|---|---|---:|---:|---:|---|---:|\n",
    );
    for r in log {
        let size = format!(
            "{} × {}, {} nz",
            r.size.variables, r.size.constraints, r.size.nonzeros
        );
        let stops: Vec<String> = r
            .stops
            .iter()
            .map(|(s, n)| {
                if r.calls == 1 {
                    s.clone()
                } else {
                    format!("{s} ×{n}")
                }
            })
            .collect();
        let residual = r.finals.primal_residual.or(r.finals.gradient_norm);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {size} | {} | {} | {} | {} | {} | {} | {:.1} |",
            r.stage,
            if r.subject.is_empty() {
                "–"
            } else {
                &r.subject
            },
            r.solver,
            r.calls,
            r.status,
            r.verdict.as_str(),
            r.iterations,
            r.finals.objective.map_or("–".into(), |o| format!("{o:.6}")),
            residual.map_or("–".into(), |v| format!("{v:.1e}")),
            stops.join(", "),
            r.wall_ms
        );
    }
    md.push('\n');
}
