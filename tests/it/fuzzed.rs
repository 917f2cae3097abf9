//! The fuzz target's path (`fuzz/src/lib.rs`, compiled here as a module so both run the same
//! code) on every corpus seed and every kept AFL finding, and a deterministic mutation
//! campaign: numbers replaced by extreme values, lines dropped, doubled and swapped. Every
//! input must either be rejected with a message or planned without a panic.

#[path = "../../fuzz/src/lib.rs"]
mod target;

use crate::support::xorshift;
use std::path::{Path, PathBuf};

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.is_file() && p.file_name().is_none_or(|n| n != "README.md"));
    v.sort();
    v
}

fn fuzz_dir(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz").join(sub)
}

#[test]
fn fuzz_corpus_and_every_kept_finding_plan_or_are_rejected_without_a_panic() {
    let corpus = files_in(&fuzz_dir("corpus/scenario"));
    assert!(corpus.len() >= 10, "the corpus is missing: {corpus:?}");
    for path in corpus.iter().chain(&files_in(&fuzz_dir("regressions"))) {
        let bytes = std::fs::read(path).unwrap();
        target::check_then_plan(&bytes);
    }
}

/// Values that break naive code: zero, signs, the ends of f64 and u32, subnormals.
const EXTREMES: [&str; 14] = [
    "0",
    "-0.0",
    "-1",
    "1e-300",
    "5e-324",
    "1e308",
    "-1e308",
    "4294967295",
    "1e20",
    "1e6",
    "0.001",
    "18446744073709551615",
    "\"\"",
    "[]",
];

/// One mutant of `text`, drawn from `rng`.
fn mutate(text: &str, rng: &mut impl FnMut() -> u64) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let n = lines.len().max(1);
    let pick = |rng: &mut dyn FnMut() -> u64, n: usize| (rng() % n as u64) as usize;
    for _ in 0..1 + rng() % 3 {
        let i = pick(rng, n).min(lines.len().saturating_sub(1));
        match rng() % 5 {
            0 => {
                // A number (or a whole value) replaced by an extreme.
                let e = EXTREMES[pick(rng, EXTREMES.len())];
                if let Some((key, _)) = lines[i].split_once('=') {
                    lines[i] = format!("{key}= {e}");
                }
            }
            1 => {
                lines.remove(i);
            }
            2 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            3 => {
                let j = pick(rng, lines.len());
                lines.swap(i, j);
            }
            _ => {
                // A number scaled by a power of ten.
                let scaled: String = lines[i]
                    .split(' ')
                    .map(|w| match w.trim_end_matches(',').parse::<f64>() {
                        Ok(v) => format!("{:e}", v * 10f64.powi((rng() % 40) as i32 - 20)),
                        Err(_) => w.to_owned(),
                    })
                    .collect::<Vec<_>>()
                    .join(" ");
                lines[i] = scaled;
            }
        }
        if lines.is_empty() {
            break;
        }
    }
    lines.join("\n")
}

fn mutation_campaign(count: usize, seed: u64) {
    let seeds: Vec<String> = files_in(&fuzz_dir("corpus/scenario"))
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let mut rng = xorshift(seed);
    for k in 0..count {
        let base = &seeds[k % seeds.len()];
        let text = mutate(base, &mut rng);
        // A panic here fails the test and prints the mutant: keep it in fuzz/regressions/.
        let outcome = std::panic::catch_unwind(|| target::check_then_plan(text.as_bytes()));
        assert!(outcome.is_ok(), "mutant {k} panicked:\n{text}");
    }
}

#[test]
fn mutated_scenarios_never_panic() {
    mutation_campaign(300, 0x5eed);
}

#[test]
#[ignore = "long: 10 000 mutants, several minutes in release"]
fn mutated_scenarios_never_panic_long() {
    mutation_campaign(10_000, 0xfeed);
}
