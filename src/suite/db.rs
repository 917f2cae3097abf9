//! The results database: JSON lines merged into SQLite (bundled, nothing to install).
//!
//! A run is keyed by (run_id, coplan_version, git_commit): merging a file twice changes
//! nothing, and merging the results of another build of coplan adds them beside the first,
//! so that two versions can be compared. The schema is in docs/suite.md; [`SCHEMA`] is its
//! source.

use super::record::RunRecord;
use super::{Run, Suite};
use rusqlite::{Connection, params};
use std::collections::{BTreeMap, BTreeSet};
use std::io::BufRead as _;
use std::path::Path;

/// The version of [`SCHEMA`]: a database of another version is refused, not mixed.
pub const SCHEMA_VERSION: i64 = 1;

/// The tables (created when missing).
pub const SCHEMA: &str = "
CREATE TABLE IF NOT EXISTS meta (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS instances (
    instance_hash TEXT PRIMARY KEY,
    instance      TEXT NOT NULL,
    family        TEXT NOT NULL,
    size          INTEGER,
    seed          INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS configurations (
    configuration TEXT NOT NULL,
    overrides     TEXT NOT NULL,
    simulate      INTEGER NOT NULL,
    PRIMARY KEY (configuration, overrides, simulate)
);
CREATE TABLE IF NOT EXISTS runs (
    run_id          TEXT NOT NULL,
    coplan_version  TEXT NOT NULL,
    git_commit      TEXT NOT NULL,
    suite           TEXT NOT NULL,
    instance_hash   TEXT NOT NULL REFERENCES instances(instance_hash),
    configuration   TEXT NOT NULL,
    repeat          INTEGER NOT NULL,
    status          TEXT NOT NULL,
    message         TEXT,
    timeout_s       REAL NOT NULL,
    wall_ms         REAL NOT NULL,
    work_ms         REAL,
    peak_rss_mb     REAL,
    method          TEXT,
    plan_status     TEXT,
    assign_status   TEXT,
    objective_kind  TEXT,
    objective       REAL,
    bound           REAL,
    gap             REAL,
    nodes           INTEGER,
    lp_iterations   INTEGER,
    field_iterations     INTEGER,
    field_iterations_max INTEGER,
    field_rounds_max     INTEGER,
    field_residual  REAL,
    teams           INTEGER,
    max_tot_s       REAL,
    max_arrival_spread_s REAL,
    total_length_m  REAL,
    total_exposure  REAL,
    min_clearance_m REAL,
    sim_status      TEXT,
    sim_ok          INTEGER,
    popups_detected INTEGER,
    replans         INTEGER,
    record          TEXT NOT NULL,
    PRIMARY KEY (run_id, coplan_version, git_commit)
);
CREATE TABLE IF NOT EXISTS stages (
    run_id         TEXT NOT NULL,
    coplan_version TEXT NOT NULL,
    git_commit     TEXT NOT NULL,
    position       INTEGER NOT NULL,
    name           TEXT NOT NULL,
    status         TEXT NOT NULL,
    ok             INTEGER NOT NULL,
    wall_ms        REAL NOT NULL,
    PRIMARY KEY (run_id, coplan_version, git_commit, position)
);
CREATE TABLE IF NOT EXISTS teams (
    run_id           TEXT NOT NULL,
    coplan_version   TEXT NOT NULL,
    git_commit       TEXT NOT NULL,
    target           TEXT NOT NULL,
    status           TEXT NOT NULL,
    members          INTEGER NOT NULL,
    tot_s            REAL,
    arrival_spread_s REAL,
    PRIMARY KEY (run_id, coplan_version, git_commit, target)
);
";

/// What a merge read.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MergeTally {
    /// Records read from the files.
    pub records: usize,
    /// Of those, new to the database.
    pub added: usize,
    /// Lines that are not records (e.g. cut short by a kill), by file and line number.
    pub bad_lines: Vec<String>,
}

/// Opens (creating when missing) the database at `path` with its tables.
pub fn open(path: &Path) -> Result<Connection, String> {
    let db = Connection::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    let table = |name: &str| -> Result<bool, String> {
        db.query_row(
            "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?1",
            [name],
            |row| row.get::<_, i64>(0),
        )
        .map(|n| n > 0)
        .map_err(sql)
    };
    if table("runs")? && !table("meta")? {
        return Err(format!(
            "{}: a results database from before schema versions; merge into a new database",
            path.display()
        ));
    }
    db.execute_batch(SCHEMA)
        .map_err(|e| format!("cannot create the tables in {}: {e}", path.display()))?;
    db.execute(
        "INSERT OR IGNORE INTO meta VALUES ('schema_version', ?1)",
        [SCHEMA_VERSION.to_string()],
    )
    .map_err(sql)?;
    let version: String = db
        .query_row(
            "SELECT value FROM meta WHERE key = 'schema_version'",
            [],
            |row| row.get(0),
        )
        .map_err(sql)?;
    if version != SCHEMA_VERSION.to_string() {
        return Err(format!(
            "{}: a results database of schema version {version}; this coplan writes version {SCHEMA_VERSION}: merge into a new database",
            path.display()
        ));
    }
    Ok(db)
}

/// Merges the records of `files` into `db`, in one transaction.
pub fn merge(db: &mut Connection, files: &[&Path]) -> Result<MergeTally, String> {
    let mut tally = MergeTally::default();
    let tx = db.transaction().map_err(sql)?;
    for path in files {
        let f = std::fs::File::open(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        for (n, line) in std::io::BufReader::new(f).lines().enumerate() {
            let line = line.map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            if line.trim().is_empty() {
                continue;
            }
            match serde_json::from_str::<RunRecord>(&line) {
                Ok(r) => {
                    tally.records += 1;
                    if insert(&tx, &r, &line)? {
                        tally.added += 1;
                    }
                }
                Err(_) => tally
                    .bad_lines
                    .push(format!("{}:{}", path.display(), n + 1)),
            }
        }
    }
    tx.commit().map_err(sql)?;
    Ok(tally)
}

fn sql(e: rusqlite::Error) -> String {
    format!("database: {e}")
}

/// Inserts (or replaces) one run and its stages and teams; whether it was new.
fn insert(tx: &rusqlite::Transaction<'_>, r: &RunRecord, line: &str) -> Result<bool, String> {
    let key = params![r.run_id, r.coplan_version, r.git_commit];
    let existed: bool = tx
        .query_row(
            "SELECT COUNT(*) FROM runs WHERE run_id = ?1 AND coplan_version = ?2 AND git_commit = ?3",
            key,
            |row| row.get::<_, i64>(0),
        )
        .map_err(sql)?
        > 0;
    tx.execute(
        "INSERT OR IGNORE INTO instances VALUES (?1, ?2, ?3, ?4, ?5)",
        params![r.instance_hash, r.instance, r.family, r.size, r.seed as i64],
    )
    .map_err(sql)?;
    tx.execute(
        "INSERT OR IGNORE INTO configurations VALUES (?1, ?2, ?3)",
        params![r.configuration, r.overrides.to_string(), r.simulate],
    )
    .map_err(sql)?;
    let m = r.metrics.as_ref();
    let a = m.and_then(|m| m.assignment.as_ref());
    let f = m.and_then(|m| m.field.as_ref());
    let s = m.and_then(|m| m.sim.as_ref());
    let max_of = |v: Vec<f64>| v.into_iter().reduce(f64::max);
    let max_tot = m.and_then(|m| max_of(m.teams.iter().filter_map(|t| t.tot_s).collect()));
    let max_spread =
        m.and_then(|m| max_of(m.teams.iter().filter_map(|t| t.arrival_spread_s).collect()));
    tx.execute(
        "INSERT OR REPLACE INTO runs VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12,
         ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27, ?28, ?29,
         ?30, ?31, ?32, ?33, ?34, ?35, ?36, ?37)",
        rusqlite::params_from_iter::<Vec<rusqlite::types::Value>>(vec![
            r.run_id.clone().into(),
            r.coplan_version.clone().into(),
            r.git_commit.clone().into(),
            r.suite.clone().into(),
            r.instance_hash.clone().into(),
            r.configuration.clone().into(),
            i64::from(r.repeat).into(),
            r.status.as_str().to_owned().into(),
            r.message.clone().into(),
            r.timeout_s.into(),
            r.wall_ms.into(),
            m.map(|m| m.work_ms).into(),
            m.and_then(|m| m.peak_rss_mb).into(),
            m.map(|m| m.method.clone()).into(),
            m.map(|m| m.plan_status.clone()).into(),
            a.map(|a| a.status.clone()).into(),
            a.map(|a| a.objective_kind.clone()).into(),
            a.and_then(|a| a.objective).into(),
            a.and_then(|a| a.bound).into(),
            a.and_then(|a| a.gap).into(),
            a.map(|a| a.nodes as i64).into(),
            a.map(|a| a.lp_iterations as i64).into(),
            f.map(|f| f.iterations as i64).into(),
            f.map(|f| f.iterations_max as i64).into(),
            f.map(|f| f.rounds_max as i64).into(),
            f.map(|f| f.componentwise_residual_max).into(),
            m.map(|m| m.teams.len() as i64).into(),
            max_tot.into(),
            max_spread.into(),
            m.map(|m| m.total_length_m).into(),
            m.map(|m| m.total_exposure).into(),
            m.and_then(|m| m.min_clearance_m).into(),
            s.map(|s| s.status.clone()).into(),
            s.map(|s| i64::from(s.ok)).into(),
            s.map(|s| s.popups_detected as i64).into(),
            s.map(|s| s.replans as i64).into(),
            line.to_owned().into(),
        ]),
    )
    .map_err(sql)?;
    for table in ["stages", "teams"] {
        tx.execute(
            &format!(
                "DELETE FROM {table} WHERE run_id = ?1 AND coplan_version = ?2 AND git_commit = ?3"
            ),
            key,
        )
        .map_err(sql)?;
    }
    for (k, st) in m.map_or(&[][..], |m| &m.stages).iter().enumerate() {
        tx.execute(
            "INSERT INTO stages VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
            params![
                r.run_id,
                r.coplan_version,
                r.git_commit,
                k as i64,
                st.name,
                st.status,
                st.ok,
                st.wall_ms
            ],
        )
        .map_err(sql)?;
    }
    for t in m.map_or(&[][..], |m| &m.teams) {
        tx.execute(
            "INSERT OR REPLACE INTO teams VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
            params![
                r.run_id,
                r.coplan_version,
                r.git_commit,
                t.target,
                t.status,
                t.members as i64,
                t.tot_s,
                t.arrival_spread_s
            ],
        )
        .map_err(sql)?;
    }
    Ok(!existed)
}

/// The builds in the database (version and commit) with the run ids each holds.
pub fn runs_by_build(
    db: &Connection,
) -> Result<BTreeMap<(String, String), BTreeSet<String>>, String> {
    let mut stmt = db
        .prepare("SELECT coplan_version, git_commit, run_id FROM runs")
        .map_err(sql)?;
    let rows = stmt
        .query_map([], |row| Ok((row.get(0)?, row.get(1)?, row.get(2)?)))
        .map_err(sql)?;
    let mut out: BTreeMap<(String, String), BTreeSet<String>> = BTreeMap::new();
    for row in rows {
        let (version, commit, id): (String, String, String) = row.map_err(sql)?;
        out.entry((version, commit)).or_default().insert(id);
    }
    Ok(out)
}

/// The runs of `suite` that a build's set of run ids lacks.
pub fn missing(suite: &Suite, present: &BTreeSet<String>) -> Vec<Run> {
    suite
        .runs()
        .into_iter()
        .filter(|r| !present.contains(&r.id))
        .collect()
}
