//! Records the git commit coplan is built from (`COPLAN_GIT_COMMIT`, `unknown` outside a
//! git checkout): the suite's results name the code that produced them.

use std::process::Command;

fn main() {
    let commit = Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=COPLAN_GIT_COMMIT={commit}");
    // Rebuilt when HEAD moves: HEAD itself (a checkout) or the branch it names (a commit).
    // Only files that exist: cargo reruns a build script whose watched file is missing on
    // every build (and then rebuilds the crate).
    let head = ".git/HEAD".to_owned();
    let branch = std::fs::read_to_string(&head)
        .ok()
        .and_then(|h| Some(format!(".git/{}", h.strip_prefix("ref: ")?.trim())));
    for path in [Some(head), branch, Some(".git/packed-refs".into())]
        .into_iter()
        .flatten()
        .filter(|p| std::path::Path::new(p).exists())
    {
        println!("cargo:rerun-if-changed={path}");
    }
}
