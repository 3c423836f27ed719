//! The documentation cannot rot: every `sh` example of the README and of the book in
//! `docs/` runs as written (from a folder that holds the repository's fixtures, with this
//! build's `boresight` first on the PATH), every relative link points at a file that
//! exists and at a heading it has, and the reference lists every option of every command.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// README.md and every page of the book.
fn pages() -> Vec<PathBuf> {
    let mut out = vec![repo().join("README.md")];
    let mut dirs = vec![repo().join("docs")];
    while let Some(dir) = dirs.pop() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
            .expect("docs folder") // ok: test
            .map(|e| e.expect("entry").path()) // ok: test
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|e| e == "md") {
                out.push(p);
            }
        }
    }
    out
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).expect("page") // ok: test
}

/// The commands of a page's ```sh blocks: continuation lines joined, comments and blank
/// lines left out.
fn sh_commands(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in text.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with("```") {
            in_sh = !in_sh && trimmed == "```sh";
            continue;
        }
        if !in_sh || trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        match trimmed.strip_suffix('\\') {
            Some(head) => {
                pending.push_str(head);
                pending.push(' ');
            }
            None => {
                pending.push_str(trimmed);
                out.push(std::mem::take(&mut pending));
            }
        }
    }
    out
}

/// The command as this test runs it: the README's `cargo run --release --` is the binary
/// itself; the test command (`cargo test`) is the suite that is running now.
fn runnable(command: &str) -> Option<String> {
    if let Some(rest) = command.strip_prefix("cargo run --release -- ") {
        return Some(format!("boresight {rest}"));
    }
    (!command.starts_with("cargo ")).then(|| command.to_string())
}

#[test]
fn every_example_runs_as_written() {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_boresight"));
    let bin_dir = bin.parent().expect("bin dir"); // ok: test
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut ran = 0;
    for page in pages() {
        let commands: Vec<String> = sh_commands(&read(&page))
            .iter()
            .filter_map(|c| runnable(c))
            .collect();
        if commands.is_empty() {
            continue;
        }
        // A page's examples run in order in one folder: a later one may use what an
        // earlier one wrote, as a reader following the page would.
        let dir = tempfile::tempdir().expect("tempdir"); // ok: test
        for linked in ["fixtures", "scripts"] {
            std::os::unix::fs::symlink(repo().join(linked), dir.path().join(linked)).expect("link"); // ok: test
        }
        for command in &commands {
            let out = Command::new("bash")
                .args(["-o", "pipefail", "-c", command])
                .current_dir(dir.path())
                .env("PATH", &path)
                .output()
                .expect("bash"); // ok: test
            assert!(
                out.status.success(),
                "{}: `{command}` failed ({}):\n{}{}",
                page.display(),
                out.status,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            ran += 1;
        }
    }
    assert!(ran >= 30, "only {ran} examples found");
}

/// A heading's anchor as mdBook makes it: lower case, spaces to `-`, other punctuation
/// dropped.
fn anchor_of(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(page: &Path) -> BTreeSet<String> {
    let mut in_code = false;
    read(page)
        .lines()
        .filter(|l| {
            if l.trim_start().starts_with("```") {
                in_code = !in_code;
            }
            !in_code
        })
        .filter_map(|l| l.strip_prefix('#'))
        .map(|h| anchor_of(h.trim_start_matches('#')))
        .collect()
}

/// Every `[text](target)` of a page whose target is not a web address.
fn relative_links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(end) = rest.find(')') {
            let target = &rest[..end];
            if !target.contains("://") && !target.starts_with("mailto:") && !target.is_empty() {
                out.push(target.to_string());
            }
        }
    }
    out
}

/// Where a code comment or page cites the book (`docs/model.md#tilted-fluxgates`).
fn cited_pages(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("docs/") {
        let tail = &rest[i..];
        let end = tail
            .find(|c: char| !(c.is_alphanumeric() || "/._-#".contains(c)))
            .unwrap_or(tail.len());
        let cite = tail[..end].trim_end_matches(['.', ',']);
        if cite.contains(".md") {
            out.push(cite.to_string());
        }
        rest = &tail[end.max(5)..];
    }
    out
}

fn check_target(from: &Path, base: &Path, target: &str, broken: &mut Vec<String>) {
    let (file, anchor) = match target.split_once('#') {
        Some((f, a)) => (f, Some(a)),
        None => (target, None),
    };
    let path = if file.is_empty() {
        from.to_path_buf()
    } else {
        base.join(file)
    };
    if !path.exists() {
        broken.push(format!("{}: {target}: no such file", from.display()));
        return;
    }
    if let Some(a) = anchor
        && path.extension().is_some_and(|e| e == "md")
        && !anchors(&path).contains(a)
    {
        broken.push(format!("{}: {target}: no such heading", from.display()));
    }
}

#[test]
fn every_link_and_citation_points_at_something() {
    let mut broken = Vec::new();
    for page in pages() {
        let base = page.parent().expect("folder").to_path_buf(); // ok: test
        for target in relative_links(&read(&page)) {
            check_target(&page, &base, &target, &mut broken);
        }
    }
    // Code comments cite the book by its path in the repository.
    let mut sources = Vec::new();
    let mut dirs = vec![repo().join("crates")];
    while let Some(dir) = dirs.pop() {
        for e in std::fs::read_dir(&dir).expect("dir") {
            // ok: test
            let p = e.expect("entry").path(); // ok: test
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                sources.push(p);
            }
        }
    }
    assert!(sources.len() > 50);
    for source in sources {
        for cite in cited_pages(&read(&source)) {
            check_target(&source, &repo(), &cite, &mut broken);
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

/// Whether `text` names `option` as a whole option (`--tol-g` is not named by `--tol-g2`).
fn mentions(text: &str, option: &str) -> bool {
    text.match_indices(option).any(|(i, _)| {
        !text[i + option.len()..]
            .chars()
            .next()
            .is_some_and(|c| c.is_alphanumeric() || c == '-')
    })
}

#[test]
fn the_reference_lists_every_option_of_every_command() {
    let reference = read(&repo().join("docs/reference/commands.md"));
    let bin = env!("CARGO_BIN_EXE_boresight");
    let mut missing = Vec::new();
    for command in [
        "process",
        "inspect",
        "calibrate",
        "simulate",
        "solve",
        "trajectory",
        "plot",
        "check",
        "clearance",
        "models",
        "completions",
        "man",
    ] {
        assert!(reference.contains(&format!("## `boresight {command}")));
        let help = Command::new(bin)
            .args([command, "--help"])
            .output()
            .expect("help"); // ok: test
        let text = String::from_utf8_lossy(&help.stdout);
        // The options are the first `--name` of each line that starts with a dash.
        let options = text
            .lines()
            .map(str::trim_start)
            .filter(|l| l.starts_with('-'))
            .filter_map(|l| l.split_whitespace().find(|w| w.starts_with("--")))
            .map(|w| w.trim_end_matches(','));
        for option in options {
            if option != "--help" && !mentions(&reference, option) {
                missing.push(format!("{command} {option}"));
            }
        }
    }
    missing.dedup();
    assert!(
        missing.is_empty(),
        "options missing from docs/reference/commands.md: {missing:?}"
    );
}
