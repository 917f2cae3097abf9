//! The binary: exit codes, messages naming the field, no panics, well-formed SVG.

use crate::support::{BASE, all_problems};
use assert_cmd::cargo::cargo_bin_cmd;
use coplan::Scenario;
use std::collections::BTreeSet;
use std::path::Path;

/// The binary, run from the repository root (so `problems/…` paths resolve).
pub fn coplan() -> assert_cmd::Command {
    let mut cmd = cargo_bin_cmd!("coplan");
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"));
    cmd
}

/// Runs `coplan check` on a file with these bytes; returns (exit code, stderr).
fn check_bytes(dir: &Path, name: &str, bytes: &[u8]) -> (i32, String) {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    let out = coplan().arg("check").arg(&path).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn check_accepts_every_problem_file_and_the_default() {
    for p in all_problems() {
        coplan().arg("check").arg(&p).assert().success();
    }
    let out = coplan().arg("check").output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("scenario paper: valid"));
}

#[test]
fn bad_input_exits_1_naming_the_field_without_panicking() {
    let dir = tempdir();
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty.toml", Vec::new(), "empty"),
        (
            "garbage.toml",
            b"}{ this is not toml ][".to_vec(),
            "garbage.toml",
        ),
        (
            "binary.toml",
            vec![0u8, 159, 146, 150, 255, 0, 1, 2],
            "not UTF-8",
        ),
        (
            "nan.toml",
            BASE.replace("danger_radius_m = 1500.0", "danger_radius_m = nan")
                .into_bytes(),
            "threat[0].danger_radius_m",
        ),
        (
            "inf.toml",
            BASE.replace("max_m = [10000.0, 10000.0]", "max_m = [inf, 10000.0]")
                .into_bytes(),
            "area.max_m[0]",
        ),
        (
            "huge.toml",
            BASE.replace("start_m = [1000.0, 1000.0]", "start_m = [1e308, 1e308]")
                .into_bytes(),
            "start_m",
        ),
        (
            "grid.toml",
            BASE.replace(
                "max_m = [10000.0, 10000.0]",
                "max_m = [1000000.0, 1000000.0]",
            )
            .replace(
                "name = \"base\"",
                "name = \"base\"\n[planner]\ngrid_cell_m = 1.0",
            )
            .into_bytes(),
            "grid_cell_m",
        ),
        (
            "typo.toml",
            BASE.replace("sensor_range_m", "sensor_rang_m").into_bytes(),
            "sensor_rang_m",
        ),
        ("missing.json", b"{\"name\": \"x\"}".to_vec(), "area"),
    ];
    for (name, bytes, needle) in cases {
        let (code, stderr) = check_bytes(&dir, name, &bytes);
        assert_eq!(code, 1, "{name}: {stderr}");
        assert!(
            stderr.contains(needle),
            "{name}: expected {needle:?} in {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    }
    let out = coplan()
        .args(["check", "/nonexistent/file.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn show_draws_every_item_in_well_formed_svg() {
    let dir = tempdir();
    for p in all_problems() {
        let svg_path = dir.join(format!("{}.svg", p.file_stem().unwrap().to_string_lossy()));
        coplan()
            .arg("show")
            .arg(&p)
            .arg("-o")
            .arg(&svg_path)
            .assert()
            .success();
        let text = std::fs::read_to_string(&svg_path).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
        let ids: BTreeSet<&str> = doc
            .descendants()
            .filter_map(|n| n.attribute("id"))
            .collect();
        let s = Scenario::load(&p).unwrap();
        let mut expected: Vec<String> = Vec::new();
        expected.extend(s.vehicles().iter().map(|v| format!("vehicle-{}", v.id)));
        expected.extend(s.targets().iter().map(|t| format!("target-{}", t.id)));
        expected.extend(s.threats().iter().map(|t| format!("threat-{}", t.id)));
        expected.extend(s.obstacles().iter().map(|o| format!("obstacle-{}", o.id)));
        for id in &expected {
            assert!(
                ids.contains(id.as_str()),
                "{}: {id} missing from the map",
                p.display()
            );
        }
        // Pop-up threats are drawn dashed.
        for t in s.popup_threats() {
            let g = doc
                .descendants()
                .find(|n| n.attribute("id") == Some(&format!("threat-{}", t.id)))
                .unwrap();
            assert!(
                g.descendants()
                    .any(|n| n.attribute("stroke-dasharray").is_some())
            );
        }
    }
}

/// A fresh empty folder under the target dir (no extra dependency needed).
pub fn tempdir() -> std::path::PathBuf {
    use std::sync::atomic::{AtomicU32, Ordering};
    static N: AtomicU32 = AtomicU32::new(0);
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "it-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn field_writes_svg_and_a_contract_export() {
    let dir = tempdir();
    let (svg, json) = (dir.join("field.svg"), dir.join("field.json"));
    let out = coplan()
        .args(["field", "problems/corridor.toml", "--timings", "-o"])
        .arg(&svg)
        .arg("--export")
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("steady solve") && stdout.contains("field:steady"),
        "{stdout}"
    );
    let doc = std::fs::read_to_string(&svg).unwrap();
    let parsed = roxmltree::Document::parse(&doc).expect("well-formed SVG");
    let drawn = parsed
        .descendants()
        .filter(|n| n.attribute("class") == Some("candidate"))
        .count();
    assert!(drawn >= 1);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let (nx, ny) = (
        v["nx"].as_u64().unwrap() as usize,
        v["ny"].as_u64().unwrap() as usize,
    );
    assert_eq!((nx, ny), (150, 100));
    assert_eq!(v["kind"], "steady");
    assert_eq!(v["cell_m"], 100.0);
    let (u, fixed) = (v["u"].as_array().unwrap(), v["fixed"].as_array().unwrap());
    assert_eq!((u.len(), fixed.len()), (nx * ny, nx * ny));
    // Row-major: the target (14000, 5000) lies in cell (140, 50), held at 1000.
    assert_eq!(u[50 * nx + 140], 1000.0);
    assert_eq!(fixed[50 * nx + 140], 1);
    // The outer ring is held at 0.
    assert!((0..nx).all(|i| fixed[i] == 1 && u[i] == 0.0));
}

#[test]
fn field_snapshot_export_and_walled_exit_code() {
    let dir = tempdir();
    let json = dir.join("snap.json");
    coplan()
        .args(["field", "problems/open.toml", "--snapshot", "200", "-o"])
        .arg(dir.join("s.svg"))
        .arg("--export")
        .arg(&json)
        .assert()
        .success();
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["kind"], "step:200");
    // No path anywhere: exit 2 with the reason on stdout.
    let out = coplan()
        .args(["field", "problems/walled.toml", "-o"])
        .arg(dir.join("w.svg"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stdout).contains("NO PATH"));
}

#[test]
fn roadmap_draws_pruned_edges_and_paths() {
    let dir = tempdir();
    let svg = dir.join("roadmap.svg");
    let out = coplan()
        .args(["roadmap", "problems/corridor.toml", "-o"])
        .arg(&svg)
        .output()
        .unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("pruned") && stdout.contains("voronoi:k1"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    assert!(
        doc.descendants()
            .any(|n| n.attribute("class") == Some("pruned"))
    );
    assert!(
        doc.descendants()
            .any(|n| n.attribute("id") == Some("candidate-U1-T1-voronoi:k1"))
    );
    let walled = coplan()
        .args(["roadmap", "problems/walled.toml", "-o"])
        .arg(dir.join("w.svg"))
        .output()
        .unwrap();
    assert_eq!(walled.status.code(), Some(2));
}

#[test]
fn assign_prints_the_choice_and_exports_mps_and_json() {
    let dir = tempdir();
    let (mps, json) = (dir.join("a.mps"), dir.join("a.json"));
    let out = coplan()
        .args([
            "assign",
            "problems/two_targets.toml",
            "--method",
            "voronoi",
            "--weights",
            "1,1,1,10",
            "--export-mps",
        ])
        .arg(&mps)
        .arg("--export-json")
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(
        stdout.contains("optimal") && stdout.contains("U1"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&mps).unwrap();
    assert!(
        text.starts_with("NAME two_targets")
            && text.contains("INTORG")
            && text.ends_with("ENDATA\n")
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).expect("clarabel JSON");
    assert!(
        v.get("A").is_some() && v.get("q").is_some(),
        "clarabel's problem format has A and q"
    );
    // Bad weights are an error naming the flag, not a panic.
    let bad = coplan()
        .args(["assign", "--weights", "1,nan,1"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--weights"));
}

#[test]
fn assign_reports_infeasible_with_exit_2() {
    let dir = tempdir();
    let path = dir.join("big_team.toml");
    std::fs::write(
        &path,
        BASE.replace(
            "detection_radius_m = 1000.0",
            "detection_radius_m = 1000.0\nteam_min = 3",
        ),
    )
    .unwrap();
    let out = coplan().arg("assign").arg(&path).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("infeasible"));
}

#[test]
fn timing_prints_tot_and_draws_one_coordination_curve_per_member() {
    let dir = tempdir();
    let svg = dir.join("tot.svg");
    let out = coplan()
        .args([
            "timing",
            "problems/two_targets.toml",
            "--method",
            "voronoi",
            "-o",
        ])
        .arg(&svg)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(
        stdout.contains("TOT*") && stdout.contains("stretch"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let s = Scenario::load(&crate::support::problem("two_targets.toml")).unwrap();
    for t in s.targets() {
        let id = format!("coordination-{}", t.id);
        let panel = doc
            .descendants()
            .find(|n| n.attribute("id") == Some(id.as_str()))
            .unwrap_or_else(|| panic!("no panel {id}"));
        // One titled φ group per member plus Σφ.
        let curves = panel
            .descendants()
            .filter(|n| n.has_tag_name("title"))
            .filter_map(|n| n.text())
            .filter(|t| t.starts_with("φ of") || t.starts_with("Σφ"))
            .count();
        let members = stdout
            .split(&format!("{}: TOT*", t.id))
            .nth(1)
            .map(|rest| {
                rest.lines()
                    .skip(1)
                    .take_while(|l| l.starts_with("  U"))
                    .count()
            })
            .unwrap_or(0);
        assert!(members >= 1, "{stdout}");
        assert_eq!(curves, members + 1, "{id}");
    }
    let walled = coplan()
        .args(["timing", "problems/walled.toml", "-o"])
        .arg(dir.join("w.svg"))
        .output()
        .unwrap();
    assert_eq!(walled.status.code(), Some(2));
}

#[cfg(not(feature = "highs"))]
#[test]
fn solver_highs_without_the_feature_is_refused_with_the_fix() {
    // On the command line (plan and assign) and in a scenario file, exit 1 naming the build
    // that has it.
    for args in [
        &["assign", "--solver", "highs"][..],
        &["plan", "--solver", "highs"],
    ] {
        let out = coplan().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--features highs"), "{args:?}: {err}");
    }
    let dir = tempdir();
    let path = dir.join("highs.toml");
    std::fs::write(
        &path,
        format!("{BASE}\n[planner.assign]\nsolver = \"highs\"\n"),
    )
    .unwrap();
    let out = coplan().arg("check").arg(&path).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("solver") && err.contains("--features highs"),
        "{err}"
    );
}

#[cfg(feature = "highs")]
#[test]
fn assign_and_plan_with_solver_highs_give_coplans_optimum() {
    let objective_line = |solver: &str| {
        let out = coplan()
            .args(["assign", "problems/two_targets.toml", "--method", "both"])
            .args(["--objective", "minmax-arrival", "--solver", solver])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout).into_owned();
        assert_eq!(out.status.code(), Some(0), "{solver}: {text}");
        assert!(
            text.contains(&format!("solver {solver}): optimal")),
            "{text}"
        );
        let line = text.lines().find(|l| l.starts_with("objective ")).unwrap();
        line.split_whitespace()
            .nth(1)
            .unwrap()
            .parse::<f64>()
            .unwrap()
    };
    let (ours, highs) = (objective_line("coplan"), objective_line("highs"));
    assert!(
        (ours - highs).abs() <= 1e-6 * highs.abs().max(1.0),
        "{ours} vs {highs}"
    );
    let dir = tempdir();
    let out = coplan()
        .args([
            "plan",
            "problems/two_targets.toml",
            "--solver",
            "highs",
            "-o",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn exit_codes_keep_their_contract_on_every_command() {
    // 1: the command line or the input is wrong (clap's message for a bad flag, value or a
    // missing subcommand); 2: the command ran and produced nothing usable, and says why on
    // stderr; 0: help and version.
    let dir = tempdir();
    let out = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let walled = "problems/walled.toml";
    let usage: Vec<Vec<String>> = vec![
        vec![],
        vec!["plan".into(), "--method".into(), "fieldd".into()],
        vec!["plan".into(), "--bogus".into()],
        vec!["assign".into(), "--objective".into(), "minmax".into()],
        vec!["generate".into(), "forest".into(), "1".into()],
    ];
    for args in &usage {
        let o = coplan().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(!err.trim().is_empty(), "{args:?}: empty stderr");
    }
    let nothing: Vec<Vec<String>> = vec![
        vec!["assign".into(), walled.into()],
        vec!["assign".into(), "--satisficing".into(), "1000".into()],
        vec!["field".into(), walled.into(), "-o".into(), out("f.svg")],
        vec!["roadmap".into(), walled.into(), "-o".into(), out("r.svg")],
        vec!["compare".into(), walled.into(), "-o".into(), out("c")],
        vec!["plan".into(), walled.into(), "-o".into(), out("p")],
        vec!["timing".into(), walled.into(), "-o".into(), out("t.svg")],
        vec!["simulate".into(), walled.into(), "-o".into(), out("s")],
    ];
    for args in &nothing {
        let o = coplan().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("nothing usable"), "{args:?}: {err}");
    }
    for flag in ["--help", "--version"] {
        coplan().arg(flag).assert().success();
    }
}

#[test]
fn a_wrong_target_flag_is_refused_before_any_field_is_solved() {
    // `--target` names a target of the scenario; a wrong one is an error at once, with the
    // ids there are, and no figure is written.
    let dir = tempdir();
    let svg = dir.join("field.svg");
    let o = coplan()
        .args(["field", "--target", "T9", "-o"])
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--target T9") && err.contains("T1"), "{err}");
    assert!(
        o.stdout.is_empty(),
        "computed before refusing: {:?}",
        o.stdout
    );
    assert!(!svg.exists());
}

#[test]
fn the_simulate_console_names_vehicles_threats_and_targets() {
    // The timeline in words, as sim.md has it, not the contract's event kinds.
    let dir = tempdir();
    let o = coplan()
        .args(["simulate", "-o"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for expected in [
        "U1 detects pop-up threat P1 at 1499 m",
        "danger check for P1: U1",
        "replanned U1, U2, U3 by ",
        "U2 reaches the detection circle of T1",
    ] {
        assert!(text.contains(expected), "{expected:?} missing:\n{text}");
    }
    assert!(!text.contains("popup_detected"), "{text}");
}

#[test]
fn the_field_figure_names_its_target_and_snapshot() {
    let dir = tempdir();
    let svg = dir.join("f.svg");
    coplan()
        .args([
            "field",
            "problems/two_targets.toml",
            "--target",
            "T2",
            "--snapshot",
            "1000",
            "-o",
        ])
        .arg(&svg)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("potential field of target T2") && text.contains("step:1000"),
        "{}",
        &text[..text.len().min(400)]
    );
    // The white streamline and critical-ring swatches sit on the field's dark end, one tile
    // per legend row, so none is white on white.
    let doc = roxmltree::Document::parse(&text).unwrap();
    let legend = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("legend"))
        .unwrap();
    let rows = legend.children().filter(|n| n.has_tag_name("text")).count();
    let tiles = legend
        .children()
        .filter(|n| {
            n.attribute("class") == Some("swatch") && n.attribute("fill") == Some("#440154")
        })
        .count();
    assert!(
        rows >= 6 && tiles == rows,
        "{rows} legend rows, {tiles} dark tiles"
    );
}
