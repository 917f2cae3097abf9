//! The suite report from the results database: success rates, shifted geometric means of
//! time, medians and worst cases, assignment gaps, and Dolan–Moré performance profiles, as
//! Markdown, CSV and SVG (readable without opening the database).
//!
//! Definitions (docs/suite.md):
//! - A run's **time** is the planning time inside its child (`work_ms`) when the child
//!   finished (`ok`, and `failed`: a plan that is not OK is an answer too), and its time
//!   limit otherwise (`timeout`, `crash`, `oom`, `error`: the usual penalty).
//! - **Shifted geometric mean** with shift s: exp(mean(ln(t + s))) − s (Mittelmann's
//!   benchmarks; s = 10 ms unless set), so that runs of a few ms do not dominate.
//! - **Performance profile** (Dolan & Moré 2002) of solver s (a configuration, or a
//!   configuration of one build when the database holds several): ρ_s(τ) = the fraction of
//!   instances whose measure is within τ times the best solver's, an unsolved instance never.
//!   Time: the median time over repeats of the `ok` runs. Quality: the mission time (the
//!   latest TOT* of the plan), lower being better.

use super::db;
use crate::report::{Chart, SERIES, Style, document, panel_origin};
use rusqlite::Connection;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

/// One run as the report reads it.
#[derive(Debug, Clone)]
struct Row {
    solver: String,
    family: String,
    instance: String,
    status: String,
    message: Option<String>,
    /// Penalised time, ms (see the module docs).
    time_ms: f64,
    /// Mission time, s, of an `ok` run.
    quality: Option<f64>,
    assign_status: Option<String>,
    gap: Option<f64>,
}

/// The report's files: name and content.
pub type Files = Vec<crate::report::ReportFile>;

/// The builds of a database with the run ids each holds ([`db::runs_by_build`]).
type Builds = BTreeMap<(String, String), BTreeSet<String>>;

/// Reads every run of `db` and writes the report (`shift_ms`: the geometric mean's shift).
pub fn report(db: &Connection, shift_ms: f64) -> Result<Files, String> {
    let builds = db::runs_by_build(db)?;
    let rows = read_rows(db, builds.len() > 1)?;
    if rows.is_empty() {
        return Err("the database holds no runs; merge results first (coplan suite merge)".into());
    }
    let by_solver = group(&rows, |r| r.solver.clone());
    let by_family = group(&rows, |r| (r.family.clone(), r.solver.clone()));
    let solvers: Vec<String> = by_solver.keys().cloned().collect();
    let time = profile(&rows, &solvers, |r| (r.status == "ok").then_some(r.time_ms));
    let quality = profile(&rows, &solvers, |r| r.quality);
    let mut md = String::new();
    header(&mut md, &builds, &rows);
    let solver_table = summary_table(
        &by_solver,
        shift_ms,
        |k| vec![k.clone()],
        &["configuration"],
    );
    let family_table = summary_table(
        &by_family,
        shift_ms,
        |(f, s)| vec![f.clone(), s.clone()],
        &["family", "configuration"],
    );
    let _ = writeln!(md, "## By configuration\n\n{}", markdown(&solver_table));
    let _ = writeln!(
        md,
        "## By family and configuration\n\n{}",
        markdown(&family_table)
    );
    let _ = writeln!(
        md,
        "## Performance profiles\n\nρ(τ): the fraction of instances on which a configuration is within τ times the best one (Dolan & Moré); an instance it did not solve (any status but `ok`) counts against it at every τ. Time is the planning time of `ok` runs (the median over repeats); quality is the mission time, the latest TOT* of the plan. Times in the tables: planning time of the runs that finished (`ok` or `failed`), the time limit for the others.\n\n![time profile](profile-time.svg)\n\n![quality profile](profile-quality.svg)\n"
    );
    let field_table = field_table(db)?;
    if !field_table.rows.is_empty() {
        let _ = writeln!(
            md,
            "## Field solves\n\nPCG iterations and correction rounds of the steady solves (the most in one solve of a run), by family: each round reaches about eight more orders of magnitude of the field, so fields that fall through many absorbing threats need more.\n\n{}",
            markdown(&field_table)
        );
    }
    failures(&mut md, &rows);
    let _ = writeln!(
        md,
        "Tables as CSV: by-configuration.csv, by-family.csv, profile-time.csv, profile-quality.csv, runs.csv."
    );
    Ok(vec![
        ("report.md", md),
        ("by-configuration.csv", csv(&solver_table)),
        ("by-family.csv", csv(&family_table)),
        ("profile-time.csv", profile_csv(&time)),
        ("profile-quality.csv", profile_csv(&quality)),
        (
            "profile-time.svg",
            profile_svg(
                &time,
                "Performance profile: time",
                "τ (time / best time, log₂)",
            ),
        ),
        (
            "profile-quality.svg",
            profile_svg(
                &quality,
                "Performance profile: mission time",
                "τ (mission time / best, log₂)",
            ),
        ),
        ("runs.csv", runs_csv(&rows)),
    ])
}

/// Per family: the field solves' iterations and rounds (median and worst over runs).
fn field_table(db: &Connection) -> Result<Table, String> {
    let mut stmt = db
        .prepare(
            "SELECT i.family, r.field_iterations_max, r.field_rounds_max FROM runs r
             JOIN instances i ON i.instance_hash = r.instance_hash
             WHERE r.field_iterations_max IS NOT NULL ORDER BY i.family",
        )
        .map_err(|e| format!("database: {e}"))?;
    let rows = stmt
        .query_map([], |row| {
            Ok((
                row.get::<_, String>(0)?,
                row.get::<_, i64>(1)? as f64,
                row.get::<_, Option<i64>>(2)?.unwrap_or(0) as f64,
            ))
        })
        .map_err(|e| format!("database: {e}"))?
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| format!("database: {e}"))?;
    let mut by_family: BTreeMap<&str, (Vec<f64>, Vec<f64>)> = BTreeMap::new();
    for (family, iterations, rounds) in &rows {
        let e = by_family.entry(family.as_str()).or_default();
        e.0.push(*iterations);
        e.1.push(*rounds);
    }
    let worst = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    Ok(Table {
        columns: [
            "family",
            "field runs",
            "median iterations",
            "worst iterations",
            "median rounds",
            "worst rounds",
        ]
        .map(String::from)
        .to_vec(),
        rows: by_family
            .iter()
            .map(|(f, (it, rd))| {
                vec![
                    (*f).to_owned(),
                    it.len().to_string(),
                    format!("{}", median(it)),
                    format!("{}", worst(it)),
                    format!("{}", median(rd)),
                    format!("{}", worst(rd)),
                ]
            })
            .collect(),
    })
}

/// Every run; `several`: the database holds several builds, so solvers carry theirs.
fn read_rows(db: &Connection, several: bool) -> Result<Vec<Row>, String> {
    let mut stmt = db
        .prepare(
            "SELECT r.configuration, r.git_commit, i.family, i.instance, r.status, r.message,
                    r.work_ms, r.timeout_s, r.max_tot_s, r.assign_status, r.gap, r.coplan_version
             FROM runs r JOIN instances i ON i.instance_hash = r.instance_hash
             ORDER BY i.family, i.instance, r.configuration, r.repeat, r.git_commit",
        )
        .map_err(|e| format!("database: {e}"))?;
    let rows = stmt
        .query_map([], |row| {
            let (conf, commit, status): (String, String, String) =
                (row.get(0)?, row.get(1)?, row.get(4)?);
            let version: String = row.get(11)?;
            let solver = if several {
                format!("{conf}@{version}+{}", &commit[..commit.len().min(7)])
            } else {
                conf
            };
            let work: Option<f64> = row.get(6)?;
            let limit_ms = row.get::<_, f64>(7)? * 1e3;
            let ok = status == "ok";
            let finished = ok || status == "failed";
            Ok(Row {
                solver,
                family: row.get(2)?,
                instance: row.get(3)?,
                time_ms: if finished {
                    work.unwrap_or(limit_ms)
                } else {
                    limit_ms
                },
                quality: if ok { row.get(8)? } else { None },
                status,
                message: row.get(5)?,
                assign_status: row.get(9)?,
                gap: row.get(10)?,
            })
        })
        .map_err(|e| format!("database: {e}"))?;
    rows.collect::<Result<_, _>>()
        .map_err(|e| format!("database: {e}"))
}

fn group<K: Ord>(rows: &[Row], key: impl Fn(&Row) -> K) -> BTreeMap<K, Vec<&Row>> {
    let mut out: BTreeMap<K, Vec<&Row>> = BTreeMap::new();
    for r in rows {
        out.entry(key(r)).or_default().push(r);
    }
    out
}

fn header(md: &mut String, builds: &Builds, rows: &[Row]) {
    let instances: BTreeSet<&str> = rows.iter().map(|r| r.instance.as_str()).collect();
    let _ = writeln!(md, "# Suite report\n");
    let _ = writeln!(
        md,
        "{} runs of {} instances. Builds of coplan:\n",
        rows.len(),
        instances.len()
    );
    for ((version, commit), ids) in builds {
        let _ = writeln!(md, "- {version} ({commit}): {} runs", ids.len());
    }
    md.push('\n');
}

/// A table: column names and rows of cells.
struct Table {
    columns: Vec<String>,
    rows: Vec<Vec<String>>,
}

/// Shifted geometric mean of `t` with shift `s`.
pub fn shifted_geometric_mean(t: &[f64], s: f64) -> f64 {
    let n = t.len() as f64;
    (t.iter().map(|&x| (x + s).ln()).sum::<f64>() / n).exp() - s
}

/// The median of `v` (the mean of the middle two for an even count).
pub fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn summary_table<K>(
    groups: &BTreeMap<K, Vec<&Row>>,
    shift_ms: f64,
    key_cells: impl Fn(&K) -> Vec<String>,
    key_names: &[&str],
) -> Table {
    const STATUSES: [&str; 6] = ["ok", "failed", "error", "timeout", "crash", "oom"];
    let mut columns: Vec<String> = key_names.iter().map(|s| (*s).to_owned()).collect();
    columns.extend(["runs", "success"].map(String::from));
    columns.extend(STATUSES.iter().skip(1).map(|s| (*s).to_owned()));
    columns.extend(
        [
            "SGM time (ms)",
            "median (ms)",
            "worst (ms)",
            "assignments optimal / infeasible / other",
            "median gap",
            "worst gap",
        ]
        .map(String::from),
    );
    let rows = groups
        .iter()
        .map(|(k, runs)| {
            let times: Vec<f64> = runs.iter().map(|r| r.time_ms).collect();
            let count = |s: &str| runs.iter().filter(|r| r.status == s).count();
            let gaps: Vec<f64> = runs.iter().filter_map(|r| r.gap).collect();
            let assigned = runs.iter().filter(|r| r.assign_status.is_some()).count();
            let with = |s: &str| {
                runs.iter()
                    .filter(|r| r.assign_status.as_deref() == Some(s))
                    .count()
            };
            let (optimal, infeasible) = (with("optimal"), with("infeasible"));
            let mut cells = key_cells(k);
            cells.push(runs.len().to_string());
            cells.push(format!(
                "{:.0} %",
                100.0 * count("ok") as f64 / runs.len() as f64
            ));
            cells.extend(STATUSES.iter().skip(1).map(|s| count(s).to_string()));
            cells.push(format!("{:.1}", shifted_geometric_mean(&times, shift_ms)));
            cells.push(format!("{:.1}", median(&times)));
            cells.push(format!("{:.1}", times.iter().copied().fold(0.0, f64::max)));
            cells.push(format!(
                "{optimal} / {infeasible} / {}",
                assigned - optimal - infeasible
            ));
            let gap = |g: Option<f64>| match g {
                None => "–".into(),
                Some(0.0) => "0".into(),
                Some(g) => format!("{g:.2e}"),
            };
            cells.push(gap((!gaps.is_empty()).then(|| median(&gaps))));
            cells.push(gap(gaps.iter().copied().reduce(f64::max)));
            cells
        })
        .collect();
    Table { columns, rows }
}

fn markdown(t: &Table) -> String {
    let mut s = format!("| {} |\n|", t.columns.join(" | "));
    for _ in &t.columns {
        s.push_str("---|");
    }
    s.push('\n');
    for row in &t.rows {
        let _ = writeln!(s, "| {} |", row.join(" | "));
    }
    s
}

fn csv(t: &Table) -> String {
    let line = |cells: &[String]| {
        cells
            .iter()
            .map(|c| csv_cell(c))
            .collect::<Vec<_>>()
            .join(",")
    };
    let mut s = line(&t.columns) + "\n";
    for row in &t.rows {
        s += &(line(row) + "\n");
    }
    s
}

fn csv_cell(c: &str) -> String {
    if c.contains([',', '"', '\n']) {
        format!("\"{}\"", c.replace('"', "\"\""))
    } else {
        c.to_owned()
    }
}

/// Each solver's profile: the ratios to the best solver per instance, sorted (∞ where it
/// did not solve), and the number of instances.
struct Profile {
    solvers: Vec<(String, Vec<f64>)>,
    instances: usize,
}

impl Profile {
    /// ρ_s(τ) of solver `k`.
    fn rho(&self, k: usize, tau: f64) -> f64 {
        let ratios = &self.solvers[k].1;
        ratios.iter().filter(|&&r| r <= tau).count() as f64 / self.instances.max(1) as f64
    }

    /// The largest finite ratio (at least 2, so the axis shows a range).
    fn tau_max(&self) -> f64 {
        self.solvers
            .iter()
            .flat_map(|(_, r)| r.iter().copied())
            .filter(|r| r.is_finite())
            .fold(2.0, f64::max)
    }
}

/// The profile of `measure` (lower is better; `None`: not solved) over every instance.
fn profile(rows: &[Row], solvers: &[String], measure: impl Fn(&Row) -> Option<f64>) -> Profile {
    // Per (instance, solver): the median over repeats of the solved runs.
    let mut values: BTreeMap<(&str, &str), Vec<f64>> = BTreeMap::new();
    let instances: BTreeSet<&str> = rows.iter().map(|r| r.instance.as_str()).collect();
    for r in rows {
        if let Some(v) = measure(r) {
            values
                .entry((r.instance.as_str(), r.solver.as_str()))
                .or_default()
                .push(v);
        }
    }
    let value = |i: &str, s: &str| values.get(&(i, s)).map(|v| median(v));
    let solvers = solvers
        .iter()
        .map(|s| {
            let mut ratios: Vec<f64> = instances
                .iter()
                .map(|&i| {
                    let best = solvers
                        .iter()
                        .filter_map(|t| value(i, t))
                        .fold(f64::INFINITY, f64::min);
                    match value(i, s) {
                        // A best of 0 (a measure of exactly 0) makes every 0 a ratio of 1.
                        Some(v) if best > 0.0 => v / best,
                        Some(v) if v <= best => 1.0,
                        _ => f64::INFINITY,
                    }
                })
                .collect();
            ratios.sort_by(f64::total_cmp);
            (s.clone(), ratios)
        })
        .collect();
    Profile {
        solvers,
        instances: instances.len(),
    }
}

fn profile_csv(p: &Profile) -> String {
    let mut s = String::from("configuration,tau,rho\n");
    for (k, (name, ratios)) in p.solvers.iter().enumerate() {
        let mut taus: Vec<f64> = ratios.iter().copied().filter(|r| r.is_finite()).collect();
        taus.insert(0, 1.0);
        taus.dedup();
        for tau in taus {
            let _ = writeln!(s, "{},{tau:.6},{:.6}", csv_cell(name), p.rho(k, tau));
        }
    }
    s
}

/// ρ_s(τ) as step functions over log₂ τ ∈ [0, log₂ τ_max].
fn profile_svg(p: &Profile, title: &str, x_label: &str) -> String {
    let x_max = p.tau_max().log2() * 1.05;
    let mut chart = Chart::new((0.0, x_max), (0.0, 1.0), panel_origin(0, 0));
    chart.axes(title, x_label, "ρ(τ), fraction of instances");
    let mut legend = Vec::new();
    for (k, (name, ratios)) in p.solvers.iter().enumerate() {
        let style = Style::line(SERIES[k % SERIES.len()], 2.0);
        let mut pts = vec![Some((0.0, p.rho(k, 1.0)))];
        for &r in ratios.iter().filter(|r| r.is_finite() && **r > 1.0) {
            let x = r.log2();
            let before = pts.last().and_then(|p| p.map(|(_, y)| y)).unwrap_or(0.0);
            pts.push(Some((x, before)));
            pts.push(Some((x, p.rho(k, r))));
        }
        let last = pts.last().and_then(|p| p.map(|(_, y)| y)).unwrap_or(0.0);
        pts.push(Some((x_max, last)));
        chart.line(&pts, style, name);
        legend.push((style, name.clone()));
    }
    chart.legend(&legend);
    document(title, 1, 1, &chart.finish("profile"))
}

fn failures(md: &mut String, rows: &[Row]) {
    let bad: Vec<&Row> = rows.iter().filter(|r| r.status != "ok").collect();
    let _ = writeln!(md, "## Runs that are not ok ({})\n", bad.len());
    if bad.is_empty() {
        md.push_str("None.\n\n");
        return;
    }
    let _ = writeln!(
        md,
        "| instance | configuration | status | why |\n|---|---|---|---|"
    );
    const SHOWN: usize = 50;
    for r in bad.iter().take(SHOWN) {
        let why = r.message.as_deref().unwrap_or("").replace('|', "\\|");
        let _ = writeln!(
            md,
            "| {} | {} | {} | {why} |",
            r.instance, r.solver, r.status
        );
    }
    if bad.len() > SHOWN {
        let _ = writeln!(
            md,
            "\n… and {} more (runs.csv has them all).",
            bad.len() - SHOWN
        );
    }
    md.push('\n');
}

fn runs_csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "family,instance,configuration,status,time_ms,mission_time_s,assign_status,gap,message\n",
    );
    for r in rows {
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v}"));
        let _ = writeln!(
            s,
            "{},{},{},{},{:.3},{},{},{},{}",
            csv_cell(&r.family),
            csv_cell(&r.instance),
            csv_cell(&r.solver),
            r.status,
            r.time_ms,
            opt(r.quality),
            r.assign_status.as_deref().unwrap_or(""),
            opt(r.gap),
            csv_cell(r.message.as_deref().unwrap_or(""))
        );
    }
    s
}
