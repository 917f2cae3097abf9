//! Benchmark suites: a manifest names instance families, sizes and seeds and the
//! configurations to run on them; [`Suite::runs`] expands it into runs, each with a stable
//! id; [`runner`] executes them in child processes (timeouts, crashes and running out of
//! memory become statuses) and writes one JSON line per run ([`record`]).
//!
//! Entry points: [`Suite::load`], [`Suite::instances`], [`Suite::runs`], [`Shard`].

#[cfg(feature = "suite-db")]
pub mod db;
pub mod exec;
pub mod record;
#[cfg(feature = "suite-db")]
pub mod report;
pub mod runner;

use crate::Scenario;
use crate::generator::{Family, generate_sized};
use crate::scenario::Format;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A suite manifest as written (TOML).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Name of the suite (reports' titles).
    pub name: String,
    /// Runs of every (instance, configuration). Default 1.
    #[serde(default = "one")]
    pub repeats: u32,
    /// Wall-time limit of one run, s (> 0). Default 120.
    #[serde(default = "default_timeout")]
    pub timeout_s: f64,
    /// Memory cap of one run (its heap and other data), MiB (≥ 64). Default 4096.
    #[serde(default = "default_memory")]
    pub memory_mb: u64,
    /// The instance sets.
    #[serde(rename = "instances")]
    pub instance_sets: Vec<InstanceSet>,
    /// The configurations every instance runs under.
    pub configurations: Vec<Configuration>,
}

fn one() -> u32 {
    1
}

fn default_timeout() -> f64 {
    120.0
}

fn default_memory() -> u64 {
    4096
}

/// One `[[instances]]` table: a family, its sizes and a run of seeds.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct InstanceSet {
    /// Family name (`coplan generate --help` lists them).
    pub family: String,
    /// Sizes of a sized family; omitted: its default size (campaign families take none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub sizes: Vec<u32>,
    /// First seed. Default 1.
    #[serde(default = "one_u64")]
    pub seed: u64,
    /// Seeds seed, seed + 1, …: how many. Default 1.
    #[serde(default = "one")]
    pub count: u32,
}

fn one_u64() -> u64 {
    1
}

/// A named set of overrides of the scenario file, and whether to fly the plan.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    /// Name (unique in the manifest; letters, digits, `-`, `_`, `.`).
    pub name: String,
    /// Also simulate the flight (pop-ups, replanning). Default false.
    #[serde(default)]
    pub simulate: bool,
    /// Keys of the scenario file to override, as they are written there (e.g.
    /// `planner.method = "voronoi"`, `planner.assign.objective = "min-max-length"`,
    /// `sim.replan = "repair"`); every override is validated as the scenario is.
    #[serde(default)]
    pub set: toml::Table,
    /// For testing the runner only: make the run hang, crash or exhaust its memory.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fault: Option<Fault>,
}

/// A deliberate failure of a run (testing the runner's statuses).
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Fault {
    /// Sleeps past any time limit.
    Hang,
    /// Aborts the process.
    Crash,
    /// Allocates until the memory cap stops it.
    Oom,
}

/// One generated instance: family, size (`None`: a campaign family) and seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct InstanceKey {
    /// Family name.
    pub family: Family,
    /// Size, in the family's unit.
    pub size: Option<u32>,
    /// Seed.
    pub seed: u64,
}

impl InstanceKey {
    /// The instance's scenario.
    pub fn scenario(&self) -> Result<Scenario, String> {
        generate_sized(self.family, self.size, self.seed)
    }
}

/// An instance of the suite with its stable id and content hash.
#[derive(Debug, Clone)]
pub struct Instance {
    /// What generates it.
    pub key: InstanceKey,
    /// `<family>-<size>-<seed>` (the scenario's name).
    pub id: String,
    /// SHA-256 of the scenario's canonical form ([`Scenario::content_hash`]).
    pub hash: String,
}

/// One run: an instance under a configuration, the `repeat`-th time.
#[derive(Debug, Clone)]
pub struct Run {
    /// Stable id: from the instance's hash, the configuration and the repeat.
    pub id: String,
    /// Index into [`Suite::instances`].
    pub instance: usize,
    /// Index into the manifest's configurations.
    pub configuration: usize,
    /// 0-based.
    pub repeat: u32,
}

/// A validated manifest and its instances.
#[derive(Debug, Clone)]
pub struct Suite {
    /// The manifest as read.
    pub manifest: Manifest,
    /// Every instance, in manifest order (sets, then sizes, then seeds).
    pub instances: Vec<Instance>,
}

/// Part I of N of a suite's runs (`--shard I/N`, I in 0..N): the runs whose id, read as a
/// number, is I modulo N. Shards are disjoint and their union is the suite for any N.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0-based.
    pub index: u64,
    /// How many shards.
    pub count: u64,
}

impl Shard {
    /// The whole suite.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/N` (0 ≤ I < N).
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "--shard {text}: expected I/N with 0 ≤ I < N, e.g. 0/4 (Slurm: $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)"
            )
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse::<u64>().map_err(|_| bad())?,
            n.trim().parse::<u64>().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Whether `run_id` belongs to this shard.
    pub fn holds(&self, run_id: &str) -> bool {
        let head = &run_id[..run_id.len().min(16)];
        u64::from_str_radix(head, 16).is_ok_and(|v| v % self.count == self.index)
    }
}

impl Suite {
    /// Reads and validates a manifest file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read the manifest {}: {e}", path.display()))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses and validates manifest text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, String> {
        let manifest: Manifest =
            toml::from_str(text).map_err(|e| format!("{origin}: {}", e.to_string().trim_end()))?;
        check_manifest(&manifest).map_err(|e| format!("{origin}: {e}"))?;
        let instances = expand(&manifest).map_err(|e| format!("{origin}: {e}"))?;
        let suite = Self {
            manifest,
            instances,
        };
        // Every configuration's overrides must make a valid scenario of the first instance:
        // a misspelt key or a bad value is reported now, not as a failed run per instance.
        if let Some(first) = suite.instances.first() {
            let s = first.key.scenario()?;
            for c in &suite.manifest.configurations {
                exec::configured(&s, c)
                    .map_err(|e| format!("{origin}: configuration `{}`: {e}", c.name))?;
            }
        }
        Ok(suite)
    }

    /// Every run of the suite, in manifest order (instances, then configurations, then
    /// repeats).
    pub fn runs(&self) -> Vec<Run> {
        let m = &self.manifest;
        let mut runs = Vec::new();
        for (i, inst) in self.instances.iter().enumerate() {
            for (c, conf) in m.configurations.iter().enumerate() {
                for repeat in 0..m.repeats {
                    runs.push(Run {
                        id: run_id(&inst.hash, conf, repeat),
                        instance: i,
                        configuration: c,
                        repeat,
                    });
                }
            }
        }
        runs
    }
}

/// The stable id of a run: the first 16 hex digits of SHA-256 over the instance's hash, the
/// configuration's canonical JSON and the repeat.
pub fn run_id(instance_hash: &str, configuration: &Configuration, repeat: u32) -> String {
    use sha2::Digest as _;
    let conf = serde_json::to_string(configuration).expect("a configuration serialises");
    let digest = sha2::Sha256::digest(format!("{instance_hash}\n{conf}\n{repeat}"));
    digest[..8].iter().map(|b| format!("{b:02x}")).collect()
}

fn check_manifest(m: &Manifest) -> Result<(), String> {
    if !(m.timeout_s.is_finite() && m.timeout_s > 0.0) {
        return Err(format!(
            "timeout_s = {}: must be a positive number of seconds, e.g. 120",
            m.timeout_s
        ));
    }
    if m.memory_mb < 64 {
        return Err(format!(
            "memory_mb = {}: must be at least 64 (MiB), e.g. 4096",
            m.memory_mb
        ));
    }
    if m.repeats == 0 {
        return Err("repeats = 0: give at least 1".into());
    }
    if m.instance_sets.is_empty() || m.configurations.is_empty() {
        return Err(
            "a manifest needs at least one [[instances]] and one [[configurations]] table".into(),
        );
    }
    let mut names = std::collections::BTreeSet::new();
    for c in &m.configurations {
        let safe = !c.name.is_empty()
            && c.name
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch));
        if !safe {
            return Err(format!(
                "configuration name `{}`: use letters, digits, `-`, `_` and `.` only",
                c.name
            ));
        }
        if !names.insert(c.name.as_str()) {
            return Err(format!(
                "configuration name `{}` appears twice; names must be unique",
                c.name
            ));
        }
    }
    Ok(())
}

/// The family named `name`, or an error listing the families (and the nearest name).
fn family(name: &str) -> Result<Family, String> {
    Family::parse(name).ok_or_else(|| {
        let names: Vec<&str> = Family::ALL.iter().map(|f| f.as_str()).collect();
        let near = names
            .iter()
            .min_by(|a, b| strsim::levenshtein(a, name).cmp(&strsim::levenshtein(b, name)))
            .map(|n| format!("did you mean `{n}`? "))
            .unwrap_or_default();
        format!(
            "family `{name}` is unknown; {near}families: {}",
            names.join(", ")
        )
    })
}

fn expand(m: &Manifest) -> Result<Vec<Instance>, String> {
    let mut out = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    for set in &m.instance_sets {
        let family = family(&set.family)?;
        let sizes: Vec<Option<u32>> = if set.sizes.is_empty() {
            vec![None]
        } else {
            set.sizes.iter().copied().map(Some).collect()
        };
        for size in sizes {
            for k in 0..u64::from(set.count) {
                let seed = set.seed.checked_add(k).ok_or_else(|| {
                    format!(
                        "family `{}`: seed {} + count overflows",
                        set.family, set.seed
                    )
                })?;
                let key = InstanceKey { family, size, seed };
                let s = key.scenario()?;
                if seen.insert(s.content_hash()) {
                    out.push(Instance {
                        key,
                        id: s.name().to_owned(),
                        hash: s.content_hash(),
                    });
                }
            }
        }
    }
    Ok(out)
}

/// A scenario as JSON text with `set` merged over it (tables merged key by key, anything
/// else replaced), parsed and validated as a scenario file.
pub fn with_overrides(s: &Scenario, set: &toml::Table) -> crate::Result<Scenario> {
    let mut doc = serde_json::to_value(s.file()).expect("a scenario file serialises");
    let overrides = serde_json::to_value(set).expect("a TOML table is JSON");
    merge(&mut doc, overrides);
    let text = serde_json::to_string(&doc).expect("JSON serialises");
    let mut keys = Vec::new();
    dotted_keys(set, "", &mut keys);
    let origin = format!("`set` ({})", keys.join(", "));
    Scenario::from_str_as(&text, Format::Json, &origin)
}

/// The dotted paths of a table's leaves (`planner.assign.objective`).
fn dotted_keys(table: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in table {
        let path = format!("{prefix}{k}");
        match v {
            toml::Value::Table(t) => dotted_keys(t, &format!("{path}."), out),
            _ => out.push(path),
        }
    }
}

fn merge(into: &mut serde_json::Value, from: serde_json::Value) {
    match (into, from) {
        (serde_json::Value::Object(a), serde_json::Value::Object(b)) => {
            for (k, v) in b {
                merge(a.entry(k).or_insert(serde_json::Value::Null), v);
            }
        }
        (slot, v) => *slot = v,
    }
}
