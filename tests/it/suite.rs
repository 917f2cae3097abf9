//! `coplan suite`: stable instances, shards that partition the runs, resumable sweeps, hangs,
//! crashes and running out of memory as statuses, the database and the report, and the
//! Slurm array and GNU parallel against one process.

use crate::assign::brute_force;
use crate::cli::{coplan, tempdir};
use coplan::assign::AssignProblem;
use coplan::generator::{Family, generate, generate_sized};
use coplan::suite::record::{RunRecord, RunStatus};
use coplan::suite::{Shard, Suite, exec};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

fn manifest(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("problems/suite")
        .join(name)
}

fn records(path: &Path) -> Vec<RunRecord> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("every line is a run record"))
        .collect()
}

fn ids(records: &[RunRecord]) -> BTreeSet<String> {
    records.iter().map(|r| r.run_id.clone()).collect()
}

/// A manifest of `instances` TOML tables and `configurations`, written to `dir`.
fn write_manifest(dir: &Path, body: &str) -> PathBuf {
    let path = dir.join("suite.toml");
    std::fs::write(&path, body).unwrap();
    path
}

/// Eight paper-like and walls instances under two configurations: 16 runs of ~0.1 s.
const SMALL: &str = r#"
name = "small"
timeout_s = 60
[[instances]]
family = "paper-like"
sizes = [5, 15]
count = 2
[[instances]]
family = "walls"
sizes = [600, 2000]
count = 2
[[configurations]]
name = "field"
set.planner.method = "field"
[[configurations]]
name = "voronoi"
set.planner.method = "voronoi"
"#;

#[test]
fn suite_families_are_deterministic_sized_and_leave_the_campaign_streams_alone() {
    for family in Family::SIZED {
        let (lo, default, hi) = family.size_range().expect("a sized family");
        for size in [lo, default, hi] {
            let a = generate_sized(family, Some(size), 7).unwrap();
            let b = generate_sized(family, Some(size), 7).unwrap();
            assert_eq!(a.content_hash(), b.content_hash(), "{family} {size}");
            assert_eq!(a.name(), format!("{family}-{size}-7"));
            let other = generate_sized(family, Some(size), 8).unwrap();
            assert_ne!(a.content_hash(), other.content_hash(), "{family} {size}");
        }
        assert!(generate_sized(family, Some(hi + 1), 1).is_err());
    }
    // The knob does what its family says.
    let threats = |f, size| generate_sized(f, Some(size), 3).unwrap().threats().len();
    assert_eq!(threats(Family::PaperLike, 0), 0);
    assert!(threats(Family::PaperLike, 40) > threats(Family::PaperLike, 10));
    assert!(
        threats(Family::Scale, 100) > 300,
        "0.04 threats per km² of 100 km"
    );
    let popups = |size| {
        let s = generate_sized(Family::Popups, Some(size), 3).unwrap();
        s.threats().iter().filter(|t| !t.known).count()
    };
    assert_eq!(popups(0), 0);
    assert!(popups(3) >= 2);
    let fleet = generate_sized(Family::Teams, Some(50), 3).unwrap();
    assert_eq!(fleet.vehicles().len(), 50);
    assert!(fleet.targets().len() <= 10);
    let walls = generate_sized(Family::Walls, Some(300), 3).unwrap();
    assert!(!walls.obstacles().is_empty());
    // Without a size, `teams` is the campaign's family, stream unchanged.
    for seed in [1, 11, 1349] {
        assert_eq!(
            generate(Family::Teams, seed).content_hash(),
            generate_sized(Family::Teams, None, seed)
                .unwrap()
                .content_hash()
        );
    }
    assert!(generate_sized(Family::Open, Some(3), 1).is_err());
}

#[test]
fn shards_partition_the_runs_for_any_count() {
    let suite = Suite::load(&manifest("smoke.toml")).unwrap();
    let all: BTreeSet<String> = suite.runs().into_iter().map(|r| r.id).collect();
    assert_eq!(all.len(), suite.runs().len(), "run ids are unique");
    for count in [1, 2, 3, 4, 7] {
        let mut union = BTreeSet::new();
        for index in 0..count {
            let shard = Shard::parse(&format!("{index}/{count}")).unwrap();
            for r in suite.runs().into_iter().filter(|r| shard.holds(&r.id)) {
                assert!(union.insert(r.id), "shards {count} overlap");
            }
        }
        assert_eq!(union, all, "{count} shards cover the suite");
    }
    for bad in ["4/4", "1", "a/b", "0/0", "-1/3"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
    // Stable ids: the same manifest read again gives the same runs.
    let again = Suite::load(&manifest("smoke.toml")).unwrap();
    let ids_again: BTreeSet<String> = again.runs().into_iter().map(|r| r.id).collect();
    assert_eq!(all, ids_again);
}

#[test]
fn manifest_mistakes_name_the_key_and_the_fix() {
    let cases = [
        ("name = \"x\"\ntimeout = 3\n", "unknown field `timeout`"),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"paper-lik\"\n[[configurations]]\nname = \"a\"\n",
            "did you mean `paper-like`",
        ),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"walls\"\nsizes = [10]\n[[configurations]]\nname = \"a\"\n",
            "size 10 is outside 100..=5000",
        ),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"open\"\nsizes = [3]\n[[configurations]]\nname = \"a\"\n",
            "takes no size",
        ),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"open\"\n[[configurations]]\nname = \"a\"\nset.planner.lambdaa = 0.3\n",
            "planner.lambdaa",
        ),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"open\"\n[[configurations]]\nname = \"a\"\nset.planner.lambda = nan\n",
            "planner.lambda",
        ),
        (
            "name = \"x\"\n[[instances]]\nfamily = \"open\"\n[[configurations]]\nname = \"a\"\n[[configurations]]\nname = \"a\"\n",
            "appears twice",
        ),
        (
            "name = \"x\"\ntimeout_s = -1\n[[instances]]\nfamily = \"open\"\n[[configurations]]\nname = \"a\"\n",
            "timeout_s = -1",
        ),
    ];
    for (text, expected) in cases {
        let err = Suite::parse(text, "m.toml").unwrap_err();
        assert!(err.contains(expected), "{text:?}: {err}");
        assert!(err.starts_with("m.toml: "), "{err}");
    }
}

#[test]
fn the_smoke_suite_runs_merges_and_reports_and_a_resumed_rerun_runs_nothing() {
    let dir = tempdir();
    let smoke = manifest("smoke.toml");
    let results = dir.join("smoke.jsonl");
    coplan()
        .args(["suite", "run", "-j", "2", "-o"])
        .arg(&results)
        .arg(&smoke)
        .assert()
        .success();
    let suite = Suite::load(&smoke).unwrap();
    let rs = records(&results);
    let expected: BTreeSet<String> = suite.runs().into_iter().map(|r| r.id).collect();
    assert_eq!(ids(&rs), expected, "one record per run");
    let mut confirmed = 0;
    for r in &rs {
        let m = r.metrics.as_ref().expect("every smoke run finishes");
        assert!(
            matches!(r.status, RunStatus::Ok | RunStatus::Failed),
            "{r:?}"
        );
        assert_eq!(
            r.status == RunStatus::Ok,
            m.plan_ok && m.sim.as_ref().is_none_or(|s| s.ok)
        );
        assert!(!m.stages.is_empty() && m.work_ms > 0.0);
        let a = m.assignment.as_ref();
        if a.is_some_and(|a| a.status == "optimal") && confirm_by_brute_force(&suite, r) {
            confirmed += 1;
        }
    }
    assert!(
        confirmed >= 5,
        "only {confirmed} optima small enough to enumerate"
    );
    // Resumed: nothing left to run.
    let out = coplan()
        .args(["suite", "run", "--resume", "-o"])
        .arg(&results)
        .arg(&smoke)
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stdout).contains("ran 0 (none)"));
    assert_eq!(records(&results).len(), rs.len());
    // Merged twice: no duplicates, complete against the manifest.
    let db = dir.join("results.sqlite");
    for _ in 0..2 {
        let out = coplan()
            .args(["suite", "merge", "--db"])
            .arg(&db)
            .arg("--manifest")
            .arg(&smoke)
            .arg(&results)
            .output()
            .unwrap();
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("(complete)"));
    }
    let conn = rusqlite::Connection::open(&db).unwrap();
    let n: i64 = conn
        .query_row("SELECT COUNT(*) FROM runs", [], |r| r.get(0))
        .unwrap();
    assert_eq!(n as usize, rs.len());
    // The report's counts are the records'.
    let report = dir.join("report");
    coplan()
        .args(["suite", "report", "-o"])
        .arg(&report)
        .arg(&db)
        .assert()
        .success();
    let md = std::fs::read_to_string(report.join("report.md")).unwrap();
    for c in &suite.manifest.configurations {
        let of = |s: RunStatus| {
            rs.iter()
                .filter(|r| r.configuration == c.name && r.status == s)
                .count()
        };
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {} |", c.name)))
            .unwrap_or_else(|| panic!("no row for {}", c.name));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        assert_eq!(
            cells[2],
            (of(RunStatus::Ok) + of(RunStatus::Failed)).to_string()
        );
        assert_eq!(cells[4], of(RunStatus::Failed).to_string(), "{row}");
    }
    for svg in ["profile-time.svg", "profile-quality.svg"] {
        let text = std::fs::read_to_string(report.join(svg)).unwrap();
        roxmltree::Document::parse(&text).expect("well-formed SVG");
    }
    let profile = std::fs::read_to_string(report.join("profile-time.csv")).unwrap();
    for line in profile.lines().skip(1) {
        let rho: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert!((0.0..=1.0).contains(&rho), "{line}");
    }
    // `make` writes the instances as scenario files with the listed hashes.
    let made = dir.join("made");
    coplan()
        .args(["suite", "make", "-o"])
        .arg(&made)
        .arg(&smoke)
        .assert()
        .success();
    for inst in &suite.instances {
        let s = coplan::Scenario::load(&made.join(format!("{}.toml", inst.id))).unwrap();
        assert_eq!(s.content_hash(), inst.hash, "{}", inst.id);
    }
}

/// Re-plans the run in this process and checks its recorded optimum against enumeration;
/// false when the instance is too large to enumerate.
fn confirm_by_brute_force(suite: &Suite, r: &RunRecord) -> bool {
    let inst = suite.instances.iter().find(|i| i.id == r.instance).unwrap();
    let conf = suite
        .manifest
        .configurations
        .iter()
        .find(|c| c.name == r.configuration)
        .unwrap();
    let s = exec::configured(&inst.key.scenario().unwrap(), conf).unwrap();
    let p = coplan::plan::plan(&s, s.planner().method);
    let problem = AssignProblem::from_candidates(&s, &p.candidates);
    let choices: f64 = (0..problem.vehicles)
        .map(|v| 1.0 + problem.options.iter().filter(|o| o.vehicle.0 == v).count() as f64)
        .product();
    if choices > 2e5 {
        return false;
    }
    let best = brute_force(&problem, &s.planner().assign).expect("an optimum is feasible");
    let recorded = r.metrics.as_ref().unwrap().assignment.as_ref().unwrap();
    let objective = recorded.objective.unwrap();
    assert!(
        (objective - best).abs() <= 1e-6 * best.abs().max(1.0),
        "{}: recorded optimum {objective} against {best} by enumeration",
        r.run_id
    );
    true
}

#[test]
fn hangs_crashes_and_running_out_of_memory_are_statuses_and_the_sweep_goes_on() {
    let dir = tempdir();
    let path = write_manifest(
        &dir,
        r#"
name = "faults"
timeout_s = 3
memory_mb = 768
[[instances]]
family = "paper-like"
sizes = [5]
[[configurations]]
name = "hang"
fault = "hang"
[[configurations]]
name = "crash"
fault = "crash"
[[configurations]]
name = "oom"
fault = "oom"
[[configurations]]
name = "plain"
"#,
    );
    let results = dir.join("r.jsonl");
    coplan()
        .args(["suite", "run", "-j", "2", "-o"])
        .arg(&results)
        .arg(&path)
        .assert()
        .success();
    let rs = records(&results);
    let status = |name: &str| rs.iter().find(|r| r.configuration == name).unwrap().status;
    assert_eq!(status("hang"), RunStatus::Timeout);
    assert_eq!(status("crash"), RunStatus::Crash);
    assert_eq!(status("oom"), RunStatus::Oom);
    assert_eq!(status("plain"), RunStatus::Ok);
    let hang = rs.iter().find(|r| r.configuration == "hang").unwrap();
    assert!(
        hang.wall_ms >= 3000.0 && hang.wall_ms < 20_000.0,
        "{}",
        hang.wall_ms
    );
    let oom = rs.iter().find(|r| r.configuration == "oom").unwrap();
    assert!(
        oom.message
            .as_deref()
            .unwrap()
            .contains("memory allocation")
    );
}

#[test]
fn a_killed_sweep_resumed_completes_the_same_runs() {
    let dir = tempdir();
    let path = write_manifest(&dir, SMALL);
    let results = dir.join("r.jsonl");
    let mut sweep = Command::new(env!("CARGO_BIN_EXE_coplan"))
        .args(["suite", "run", "-o"])
        .arg(&results)
        .arg(&path)
        .env("COPLAN_PROGRESS", "0")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let lines = || {
        std::fs::read_to_string(&results)
            .map(|s| s.lines().count())
            .unwrap_or(0)
    };
    let start = std::time::Instant::now();
    while lines() < 3 && start.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    sweep.kill().unwrap();
    sweep.wait().unwrap();
    let before = lines();
    assert!(
        (3..16).contains(&before),
        "killed after {before} of 16 runs"
    );
    coplan()
        .args(["suite", "run", "--resume", "-o"])
        .arg(&results)
        .arg(&path)
        .assert()
        .success();
    let suite = Suite::load(&path).unwrap();
    let expected: BTreeSet<String> = suite.runs().into_iter().map(|r| r.id).collect();
    let rs = records(&results);
    assert_eq!(ids(&rs), expected);
    assert_eq!(rs.len(), expected.len(), "no run ran twice");
}

/// The runs of a database apart from wall times, memory and the raw lines, with their stages
/// and teams: what a sweep computed, whoever ran it.
fn database_contents(db: &Path) -> Vec<String> {
    let conn = rusqlite::Connection::open(db).unwrap();
    let mut out = Vec::new();
    for query in [
        "SELECT run_id, coplan_version, git_commit, suite, instance_hash, configuration, repeat,
                status, message, method, plan_status, assign_status, objective, bound, gap, nodes,
                lp_iterations, field_iterations, field_residual, teams, max_tot_s,
                max_arrival_spread_s, total_length_m, total_exposure, min_clearance_m, sim_status
         FROM runs ORDER BY run_id",
        "SELECT run_id, position, name, status, ok FROM stages ORDER BY run_id, position",
        "SELECT * FROM teams ORDER BY run_id, target",
        "SELECT * FROM instances ORDER BY instance_hash",
    ] {
        let mut stmt = conn.prepare(query).unwrap();
        let n = stmt.column_count();
        let rows = stmt
            .query_map([], |row| {
                let cells: Vec<String> = (0..n)
                    .map(|k| format!("{:?}", row.get::<_, rusqlite::types::Value>(k).unwrap()))
                    .collect();
                Ok(cells.join("|"))
            })
            .unwrap();
        out.extend(rows.map(Result::unwrap));
    }
    out
}

/// A single-process sweep of `manifest` merged into `dir/single.sqlite`.
fn single_process_database(dir: &Path, manifest: &Path) -> PathBuf {
    let results = dir.join("single.jsonl");
    coplan()
        .args(["suite", "run", "-j", "2", "-o"])
        .arg(&results)
        .arg(manifest)
        .assert()
        .success();
    let db = dir.join("single.sqlite");
    coplan()
        .args(["suite", "merge", "--db"])
        .arg(&db)
        .arg(&results)
        .assert()
        .success();
    db
}

/// Merges the shard files in `dir` into `dir/<name>.sqlite`, checked complete.
fn merged_shards(dir: &Path, manifest: &Path, name: &str) -> PathBuf {
    let shards: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "jsonl"))
        .collect();
    assert_eq!(shards.len(), 4, "{shards:?}");
    let db = dir.join(format!("{name}.sqlite"));
    coplan()
        .args(["suite", "merge", "--db"])
        .arg(&db)
        .arg("--manifest")
        .arg(manifest)
        .args(&shards)
        .assert()
        .success();
    db
}

/// The reason a tool-dependent test cannot run here, if any (printed; the test then returns).
fn missing_tools(tools: &[&str]) -> Option<String> {
    let missing: Vec<&str> = tools
        .iter()
        .copied()
        .filter(|t| {
            !Command::new("sh")
                .args(["-c", &format!("command -v {t}")])
                .output()
                .is_ok_and(|o| o.status.success())
        })
        .collect();
    (!missing.is_empty()).then(|| format!("{} not installed", missing.join(", ")))
}

#[test]
fn a_gnu_parallel_sweep_of_four_shards_equals_one_process() {
    if let Some(why) = missing_tools(&["parallel"]) {
        eprintln!(
            "SKIPPED a_gnu_parallel_sweep_of_four_shards_equals_one_process: {why} (apt-get install parallel)"
        );
        return;
    }
    let dir = tempdir();
    let path = write_manifest(&dir, SMALL);
    let single = single_process_database(&dir, &path);
    let shards = dir.join("parallel");
    std::fs::create_dir_all(&shards).unwrap();
    let status = Command::new("parallel")
        .args(["--will-cite", "-j", "2", env!("CARGO_BIN_EXE_coplan")])
        .args(["suite", "run"])
        .arg(&path)
        .args(["--shard", "{}/4", "-o"])
        .arg(shards.join("shard-{}.jsonl"))
        .args([":::", "0", "1", "2", "3"])
        .env("COPLAN_PROGRESS", "0")
        .status()
        .unwrap();
    assert!(status.success());
    let merged = merged_shards(&shards, &path, "parallel");
    assert_eq!(database_contents(&merged), database_contents(&single));
}

#[test]
fn a_slurm_array_of_four_tasks_equals_one_process() {
    let is_root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let why = missing_tools(&["munged", "slurmctld", "slurmd", "sbatch"]).or_else(|| {
        (!is_root).then(|| "not root (the test cluster runs as SlurmUser=root)".into())
    });
    if let Some(why) = why {
        eprintln!(
            "SKIPPED a_slurm_array_of_four_tasks_equals_one_process: {why} (apt-get install slurm-wlm munge, as root)"
        );
        return;
    }
    let dir = tempdir();
    let path = write_manifest(&dir, SMALL);
    let single = single_process_database(&dir, &path);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cluster = dir.join("cluster");
    let script = root.join("scripts/slurm/cluster.sh");
    let port = 20_000 + std::process::id() % 20_000;
    let started = Command::new("bash")
        .arg(&script)
        .arg("start")
        .arg(&cluster)
        .env("SLURM_PORT", port.to_string())
        .status()
        .unwrap();
    assert!(started.success(), "the test cluster did not start");
    let shards = dir.join("slurm");
    let conf = cluster.join("slurm.conf");
    let run = Command::new("sbatch")
        .args(["--array=0-3", "--wait", "-o"])
        .arg(dir.join("slurm-%a.out"))
        .arg(root.join("scripts/slurm/suite.sbatch"))
        .arg(&path)
        .arg(&shards)
        .env("SLURM_CONF", &conf)
        .env("COPLAN", env!("CARGO_BIN_EXE_coplan"))
        .env("COPLAN_PROGRESS", "0")
        .current_dir(&dir)
        .status();
    let _ = Command::new("bash")
        .arg(&script)
        .arg("stop")
        .arg(&cluster)
        .status();
    assert!(run.unwrap().success(), "sbatch --array=0-3 --wait failed");
    let merged = merged_shards(&shards, &path, "slurm");
    assert_eq!(database_contents(&merged), database_contents(&single));
}
