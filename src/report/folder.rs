//! Report folders: the files of a plan or a simulation rendered and written as one unit.
//!
//! A folder is written into a fresh sibling first and its files moved into place only when
//! every one is complete, so a reader never sees half a report; files of the same family
//! that this report does not hold (`field.svg` after a Voronoi-only plan, the `sim.*` files
//! after a failed simulation) are removed, so nothing stale stays beside it.

use crate::plan::Plan;
use crate::scenario::Scenario;
use crate::sim::Simulation;
use std::path::{Path, PathBuf};

/// A report file: its name in the folder and its text.
pub type ReportFile = (&'static str, String);

/// Every file a plan report may hold.
pub const PLAN_FILES: &[&str] = &[
    "plan.json",
    "map.svg",
    "field.svg",
    "roadmap.svg",
    "tot.svg",
    "candidates.csv",
    "summary.md",
];

/// Every file a simulation report may hold.
pub const SIM_FILES: &[&str] = &["sim.json", "sim.md", "sim.svg", "sim-anim.svg"];

/// A report folder could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} {}: {source}", path.display())]
pub struct WriteError {
    /// What was being done: `create folder`, `write`, `remove stale`, `move into place`.
    pub action: &'static str,
    /// The path it was done to.
    pub path: PathBuf,
    /// Why it failed.
    pub source: std::io::Error,
}

/// The files of a plan's report: `plan.json`, `map.svg`, `field.svg` (when the field ran:
/// the first target's steady field with its field candidates), `roadmap.svg` (when the
/// roadmap ran), `tot.svg`, `candidates.csv` and `summary.md` (which lists the others).
pub fn plan_files(s: &Scenario, p: &Plan) -> Vec<ReportFile> {
    let mut files: Vec<ReportFile> = vec![
        ("plan.json", super::plan_json(s, p)),
        ("map.svg", super::plan_map_svg(s, p)),
    ];
    let steady = p.field.as_ref().and_then(|f| f.steady.first());
    if let (Some(field), Some(target)) = (steady, s.targets().first()) {
        let cands: Vec<_> = p
            .candidates
            .iter()
            .filter(|c| c.target == target.id && c.source.is_field())
            .cloned()
            .collect();
        files.push(("field.svg", super::field_svg(s, &target.id, field, &cands)));
    }
    if let Some((roadmap, pairs)) = &p.roadmap {
        files.push(("roadmap.svg", super::roadmap_svg(s, roadmap, pairs)));
    }
    files.push(("tot.svg", super::tot_svg(s, p)));
    files.push(("candidates.csv", super::candidates_csv(p)));
    let mut names: Vec<&'static str> = files.iter().map(|f| f.0).collect();
    names.push("summary.md");
    files.push(("summary.md", super::summary_md(s, p, &names)));
    files
}

/// The files of a simulation's report: `sim.json`, `sim.md`, `sim.svg`, `sim-anim.svg`.
pub fn sim_files(s: &Scenario, sim: &Simulation) -> Vec<ReportFile> {
    vec![
        ("sim.json", super::sim_json(s, sim)),
        ("sim.md", super::sim_md(s, sim)),
        ("sim.svg", super::sim_svg(s, sim)),
        ("sim-anim.svg", super::sim_animation_svg(s, sim)),
    ]
}

/// Writes `p`'s report into `dir` (see [`plan_files`]); returns the names written.
pub fn write_plan(dir: &Path, s: &Scenario, p: &Plan) -> Result<Vec<&'static str>, WriteError> {
    let files = plan_files(s, p);
    write_folder(dir, &files, PLAN_FILES)?;
    Ok(files.iter().map(|f| f.0).collect())
}

/// Writes `sim`'s report into `dir` (see [`sim_files`]), beside the plan's files.
pub fn write_sim(dir: &Path, s: &Scenario, sim: &Simulation) -> Result<(), WriteError> {
    write_folder(dir, &sim_files(s, sim), SIM_FILES)
}

/// Writes `files` into `dir` as one unit and removes the files of `family` that `files`
/// does not hold (see the module's documentation).
pub fn write_folder(dir: &Path, files: &[ReportFile], family: &[&str]) -> Result<(), WriteError> {
    let parent = dir.parent().unwrap_or(Path::new("."));
    create_folder(parent)?;
    let leaf = dir
        .file_name()
        .map_or("report".into(), |n| n.to_string_lossy().into_owned());
    let staging = parent.join(format!(".{leaf}.partial-{}", std::process::id()));
    let staged = (|| {
        create_folder(&staging)?;
        for (name, text) in files {
            let path = staging.join(name);
            std::fs::write(&path, text).map_err(fail("write", &path))?;
        }
        create_folder(dir)?;
        for stale in family
            .iter()
            .filter(|f| !files.iter().any(|(n, _)| n == *f))
        {
            let path = dir.join(stale);
            if path.exists() {
                std::fs::remove_file(&path).map_err(fail("remove stale", &path))?;
            }
        }
        for (name, _) in files {
            let to = dir.join(name);
            std::fs::rename(staging.join(name), &to).map_err(fail("move into place", &to))?;
        }
        Ok(())
    })();
    // The staging folder is empty or holds copies only: removing it cannot lose anything.
    let _ = std::fs::remove_dir_all(&staging);
    staged
}

fn create_folder(dir: &Path) -> Result<(), WriteError> {
    std::fs::create_dir_all(dir).map_err(fail("create folder", dir))
}

/// The [`WriteError`] of `action` on `path`.
fn fail(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> WriteError {
    let path = path.to_path_buf();
    move |source| WriteError {
        action,
        path,
        source,
    }
}
