//! Progress meters: every meter the library starts counts up to at most its total, field
//! solves count exactly to theirs, and the CLI stays silent when standard error is no
//! terminal.

use coplan::prelude::*;
use coplan::progress::{Observer, Task, set_observer};
use std::collections::HashMap;
use std::sync::Mutex;

/// One meter as seen: its task and total, the units reported, whether it finished.
type Seen = (Task, u64, Vec<u64>, bool);

#[derive(Default)]
struct Recorder {
    meters: Mutex<HashMap<u64, Seen>>,
}

/// The process's one observer, shared with the test that reads it.
static RECORDER: std::sync::OnceLock<&'static Recorder> = std::sync::OnceLock::new();

struct Forward(&'static Recorder);

impl Observer for Forward {
    fn start(&self, id: u64, task: Task, total: u64) {
        let mut m = self.0.meters.lock().unwrap();
        m.insert(id, (task, total, Vec::new(), false));
    }
    // Meters that tests beside this one started before the observer was installed are
    // unknown here and ignored.
    fn update(&self, id: u64, done: u64, _note: &str) {
        if let Some(m) = self.0.meters.lock().unwrap().get_mut(&id) {
            m.2.push(done);
        }
    }
    fn finish(&self, id: u64) {
        if let Some(m) = self.0.meters.lock().unwrap().get_mut(&id) {
            m.3 = true;
        }
    }
}

#[test]
fn meters_count_up_to_their_totals_and_field_solves_reach_theirs() {
    let recorder = *RECORDER.get_or_init(|| Box::leak(Box::default()));
    assert!(
        set_observer(Box::new(Forward(recorder))).is_ok(),
        "nothing else in the test binary installs an observer"
    );
    let s = Scenario::paper().unwrap();
    let p = plan(&s, Method::Field);
    assert!(p.ok(), "{}", p.status());
    let sim = simulate(&s, &p);
    assert!(sim.status.is_ok(), "{}", sim.status);
    // Meters of tests running beside this one are recorded too; all obey the same rules.
    let meters = recorder.meters.lock().unwrap();
    let mut seen = std::collections::HashSet::new();
    for (task, total, updates, _) in meters.values().filter(|m| m.3) {
        seen.insert(*task);
        assert!(
            updates.windows(2).all(|w| w[0] <= w[1]),
            "{task:?}: {updates:?} goes down"
        );
        assert!(
            updates.iter().all(|u| u <= total),
            "{task:?}: {updates:?} passes its total {total}"
        );
        if *task == Task::FieldSolves {
            assert_eq!(updates.last(), Some(total), "{task:?}: {updates:?}");
        }
    }
    for task in [
        Task::FieldSolves,
        Task::UnsteadySteps,
        Task::BranchAndBound,
        Task::Simulation,
    ] {
        assert!(seen.contains(&task), "no finished {task:?} meter");
    }
}

#[test]
fn a_plan_whose_stderr_is_no_terminal_prints_nothing_there() {
    let dir = std::env::temp_dir().join("coplan-it-progress");
    let out = assert_cmd::Command::cargo_bin("coplan")
        .unwrap()
        .args(["plan", "-o"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}
