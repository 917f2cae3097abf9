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

/// One file of a report, rendered from the scenario and a result `T` (a [`Plan`] or a
/// [`Simulation`]): the shape of hyperfine's `Exporter`. Every file coplan writes is one;
/// a program adds its own with [`files_of`] and [`write_folder`].
pub trait Exporter<T>: Sync {
    /// The file's name in the report folder, e.g. `plan.json`.
    fn file_name(&self) -> &'static str;
    /// The file's text; `None` when the result has nothing for it (no field, no roadmap).
    fn export(&self, s: &Scenario, result: &T) -> Option<String>;
}

/// An [`Exporter`] from a name and a rendering function.
pub struct Export<T: 'static> {
    /// The file's name.
    pub name: &'static str,
    /// Renders it, `None` when it does not apply.
    pub render: fn(&Scenario, &T) -> Option<String>,
}

impl<T> Exporter<T> for Export<T> {
    fn file_name(&self) -> &'static str {
        self.name
    }

    fn export(&self, s: &Scenario, result: &T) -> Option<String> {
        (self.render)(s, result)
    }
}

/// The first target's steady field with its field candidates (when the field ran).
fn field_figure(s: &Scenario, p: &Plan) -> Option<String> {
    let field = p.field.as_ref()?.steady.first()?;
    let target = s.targets().first()?;
    let cands: Vec<_> = p
        .candidates
        .iter()
        .filter(|c| c.target == target.id && c.source.is_field())
        .cloned()
        .collect();
    Some(super::field_svg(s, &target.id, field, &cands))
}

/// The exporters of a plan's report, in the order of [`PLAN_FILES`] (`summary.md`, which
/// lists the others, is rendered after them by [`plan_files`]).
pub static PLAN_EXPORTERS: [Export<Plan>; 6] = [
    Export {
        name: "plan.json",
        render: |s, p| Some(super::plan_json(s, p)),
    },
    Export {
        name: "map.svg",
        render: |s, p| Some(super::plan_map_svg(s, p)),
    },
    Export {
        name: "field.svg",
        render: field_figure,
    },
    Export {
        name: "roadmap.svg",
        render: |s, p| {
            let (roadmap, pairs) = p.roadmap.as_ref()?;
            Some(super::roadmap_svg(s, roadmap, pairs))
        },
    },
    Export {
        name: "tot.svg",
        render: |s, p| Some(super::tot_svg(s, p)),
    },
    Export {
        name: "candidates.csv",
        render: |_, p| Some(super::candidates_csv(p)),
    },
];

/// The exporters of a simulation's report, in the order of [`SIM_FILES`].
pub static SIM_EXPORTERS: [Export<Simulation>; 4] = [
    Export {
        name: "sim.json",
        render: |s, sim| Some(super::sim_json(s, sim)),
    },
    Export {
        name: "sim.md",
        render: |s, sim| Some(super::sim_md(s, sim)),
    },
    Export {
        name: "sim.svg",
        render: |s, sim| Some(super::sim_svg(s, sim)),
    },
    Export {
        name: "sim-anim.svg",
        render: |s, sim| Some(super::sim_animation_svg(s, sim)),
    },
];

/// The files `exporters` render from `result`, in their order (those that apply).
///
/// ```
/// use coplan::prelude::*;
/// use coplan::report::{Export, Exporter, files_of};
/// let s = Scenario::paper()?;
/// let p = plan(&s, Method::Voronoi);
/// let total = Export {
///     name: "total.txt",
///     render: |_, p: &Plan| Some(format!("{:.0} m\n", p.flown_length_m())),
/// };
/// let files = files_of(&s, &p, &[&total as &dyn Exporter<Plan>]);
/// assert_eq!(files[0].0, "total.txt");
/// assert!(files[0].1.ends_with(" m\n"));
/// # Ok::<(), coplan::Error>(())
/// ```
pub fn files_of<T>(s: &Scenario, result: &T, exporters: &[&dyn Exporter<T>]) -> Vec<ReportFile> {
    exporters
        .iter()
        .filter_map(|e| Some((e.file_name(), e.export(s, result)?)))
        .collect()
}

/// The files of a plan's report: `plan.json`, `map.svg`, `field.svg` (when the field ran:
/// the first target's steady field with its field candidates), `roadmap.svg` (when the
/// roadmap ran), `tot.svg`, `candidates.csv` and `summary.md` (which lists the others).
pub fn plan_files(s: &Scenario, p: &Plan) -> Vec<ReportFile> {
    let exporters: Vec<&dyn Exporter<Plan>> = PLAN_EXPORTERS
        .iter()
        .map(|e| e as &dyn Exporter<Plan>)
        .collect();
    let mut files = files_of(s, p, &exporters);
    let mut names: Vec<&'static str> = files.iter().map(|f| f.0).collect();
    names.push("summary.md");
    files.push(("summary.md", super::summary_md(s, p, &names)));
    files
}

/// The files of a simulation's report: `sim.json`, `sim.md`, `sim.svg`, `sim-anim.svg`.
pub fn sim_files(s: &Scenario, sim: &Simulation) -> Vec<ReportFile> {
    let exporters: Vec<&dyn Exporter<Simulation>> = SIM_EXPORTERS
        .iter()
        .map(|e| e as &dyn Exporter<Simulation>)
        .collect();
    files_of(s, sim, &exporters)
}

/// Writes `p`'s report into `dir` (see [`plan_files`]); returns the names written.
///
/// ```
/// use coplan::prelude::*;
/// let s = Scenario::paper()?;
/// let dir = std::env::temp_dir().join(format!("coplan-doc-{}", std::process::id()));
/// let written = write_plan(&dir, &s, &plan(&s, Method::Voronoi)).expect("a writable folder");
/// assert!(written.contains(&"plan.json") && dir.join("summary.md").exists());
/// # std::fs::remove_dir_all(&dir).ok();
/// # Ok::<(), coplan::Error>(())
/// ```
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
