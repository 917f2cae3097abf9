//! Campaigns over random valid scenarios (the library's generator, every family): every plan
//! that reports ok is checked by the independent twin, and `both` must plan wherever a single
//! method does. CI runs a short campaign; `cargo test --release -- --ignored campaign_long`
//! runs the long one (≥ 2000 scenarios × 3 methods).

use crate::twin::plan_violations;
use coplan::generator::{Family, generate};
use coplan::plan::plan;
use coplan::scenario::Method;

const METHODS: [Method; 3] = [Method::Field, Method::Voronoi, Method::Both];

/// What a campaign saw.
#[derive(Debug, Default)]
struct Tally {
    scenarios: usize,
    plans_ok: usize,
    /// OK plans that break a hard constraint (must stay 0).
    broken: Vec<String>,
    /// `both` failed where field or voronoi alone planned (must stay 0).
    both_worse: Vec<String>,
    /// Scenarios no method could plan, with the reasons.
    unplanned: Vec<String>,
}

fn run(seeds: std::ops::Range<u64>) -> Tally {
    let mut tally = Tally::default();
    for seed in seeds {
        for family in Family::ALL {
            let s = generate(family, seed);
            tally.scenarios += 1;
            let mut ok = [false; 3];
            let mut why = Vec::new();
            for (k, method) in METHODS.into_iter().enumerate() {
                let p = plan(&s, method);
                let json: serde_json::Value =
                    serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
                ok[k] = p.ok();
                if p.ok() {
                    tally.plans_ok += 1;
                    let found = plan_violations(&s, &json);
                    tally
                        .broken
                        .extend(found.into_iter().map(|v| format!("{method:?} {v}")));
                } else {
                    why.push(format!("{}: {}", method.as_str(), p.status()));
                }
            }
            if !ok[2] && (ok[0] || ok[1]) {
                tally.both_worse.push(format!("{}: {why:?}", s.name()));
            }
            if !ok.iter().any(|&o| o) {
                tally.unplanned.push(format!("{}: {why:?}", s.name()));
            }
        }
    }
    tally
}

fn assert_clean(t: &Tally) {
    eprintln!(
        "campaign: {} scenarios, {} ok plans, {} unplanned by every method",
        t.scenarios,
        t.plans_ok,
        t.unplanned.len()
    );
    for u in &t.unplanned {
        eprintln!("  unplanned {u}");
    }
    assert!(
        t.broken.is_empty(),
        "ok plans that break a constraint: {:#?}",
        t.broken
    );
    assert!(
        t.both_worse.is_empty(),
        "`both` worse than one method: {:#?}",
        t.both_worse
    );
    // A campaign whose plans all fail would prove nothing.
    assert!(t.plans_ok * 2 > t.scenarios * METHODS.len(), "{t:#?}");
}

#[test]
fn campaign_random_scenarios_plan_ok_only_when_every_constraint_holds() {
    let t = run(0..20);
    assert_clean(&t);
}

#[test]
#[ignore = "long campaign: 2000 scenarios × 3 methods, minutes in release"]
fn campaign_long() {
    let t = run(1000..1400);
    assert_clean(&t);
}
