//! Build script: the commit `geardyn --version` names (`GEARDYN_COMMIT`).
//!
//! `git rev-parse --short HEAD` (with `-dirty` when tracked files differ from it), read only when
//! git runs and this crate sits in the work tree's own workspace (`cargo install` from a
//! tarball, or a copy inside an unrelated repository, gives `unknown`). Reruns when HEAD or the
//! branch it names moves; the dirty mark is the state at that moment (an edit alone does not
//! rerun this script).

use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let workspace = manifest.join("../..");
    let commit = commit(&workspace).unwrap_or_else(|| "unknown".to_string());
    println!("cargo:rustc-env=GEARDYN_COMMIT={commit}");
}

/// The short commit of the workspace's checkout, `None` without git or outside a checkout.
fn commit(workspace: &Path) -> Option<String> {
    let top = PathBuf::from(git(workspace, &["rev-parse", "--show-toplevel"])?);
    if top.canonicalize().ok()? != workspace.canonicalize().ok()? {
        return None;
    }
    rerun_on_moves(workspace);
    let hash = git(workspace, &["rev-parse", "--short", "HEAD"])?;
    let dirty =
        git(workspace, &["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    Some(if dirty { format!("{hash}-dirty") } else { hash })
}

/// `cargo:rerun-if-changed` on HEAD, the branch it names and packed-refs (worktrees included:
/// `git rev-parse --git-path` resolves each).
fn rerun_on_moves(workspace: &Path) {
    let mut files = vec!["HEAD".to_string(), "packed-refs".to_string()];
    if let Some(branch) = git(workspace, &["symbolic-ref", "-q", "HEAD"]) {
        files.push(branch);
    }
    for file in files {
        if let Some(path) = git(workspace, &["rev-parse", "--git-path", &file]) {
            let path = workspace.join(path);
            if path.exists() {
                println!("cargo:rerun-if-changed={}", path.display());
            }
        }
    }
}

/// stdout of `git ARGS` run in `dir`, trimmed; `None` when git is missing or fails.
fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).current_dir(dir).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}
