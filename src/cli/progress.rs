//! Progress bars on a terminal: the library's [`coplan::progress`] meters drawn with
//! indicatif, one bar per running meter, on standard error. Installed only when standard error
//! is a terminal, so pipes, files and tests see nothing.

use coplan::progress::{Observer, Task, set_observer};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::Duration;

/// Installs the bars when standard error is a terminal (and `COPLAN_PROGRESS` is not `0`).
pub fn install() {
    let wanted = std::env::var("COPLAN_PROGRESS").map_or(true, |v| v != "0");
    if wanted && std::io::stderr().is_terminal() {
        let _ = set_observer(Box::new(Bars::default()));
    }
}

#[derive(Default)]
struct Bars {
    all: MultiProgress,
    running: Mutex<HashMap<u64, ProgressBar>>,
}

fn style(task: Task) -> ProgressStyle {
    let unit = match task {
        Task::FieldSolves => "solves",
        Task::UnsteadySteps => "steps",
        Task::BranchAndBound => "nodes (limit)",
        Task::Simulation => "s",
    };
    let template =
        format!("{{prefix:>16}} [{{elapsed_precise}}] {{bar:30}} {{pos}}/{{len}} {unit} {{msg}}");
    ProgressStyle::with_template(&template).unwrap_or_else(|_| ProgressStyle::default_bar())
}

impl Observer for Bars {
    fn start(&self, id: u64, task: Task, total: u64) {
        let bar = self.all.add(ProgressBar::new(total));
        bar.set_style(style(task));
        bar.set_prefix(task.label());
        bar.enable_steady_tick(Duration::from_millis(200));
        if let Ok(mut running) = self.running.lock() {
            running.insert(id, bar);
        }
    }

    fn update(&self, id: u64, done: u64, note: &str) {
        if let Ok(running) = self.running.lock() {
            if let Some(bar) = running.get(&id) {
                bar.set_position(done);
                if !note.is_empty() {
                    bar.set_message(note.to_owned());
                }
            }
        }
    }

    fn finish(&self, id: u64) {
        let bar = self.running.lock().ok().and_then(|mut r| r.remove(&id));
        if let Some(bar) = bar {
            bar.finish_and_clear();
            self.all.remove(&bar);
        }
    }
}
