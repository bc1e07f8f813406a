//! The repository stands alone: no file in it points at a path outside it.
//!
//! Over every text file git tracks (or would track: untracked files that are
//! not ignored count too), this test fails on
//!
//! - a relative path written in the text (`../x`, `../../x/y`, ...) that,
//!   taken from the file's own folder, leaves the repository; and any path
//!   into the neighbouring `shared` folder of the checkout it was written
//!   in, wherever it points from;
//! - a Markdown link `[text](target)` in a `.md` file whose target is not a
//!   file or folder of the repository (web and mail links and links to an
//!   anchor of the same page are not checked), or whose `#anchor` names no
//!   heading of the Markdown page it points to;
//! - a top-level Markdown page named in the text (`NAME.md` with a capital
//!   first letter, as `README.md`, without a folder) that the repository
//!   has nowhere: a reference to a page of another checkout.
//!
//! Each offence is listed with its file and line. This file is not scanned:
//! its own examples of offences would be found.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};
use std::process::Command;

/// The repository root: the root crate's manifest folder.
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The file that holds the checks (and their examples).
const THIS_FILE: &str = "tests/links.rs";

/// What is never scanned when git is not there to list the files.
const SKIPPED: [&str; 5] = [".git", "target", ".venv", "node_modules", "__pycache__"];

/// The repository's files, relative to the root: git's list of tracked and
/// untracked-but-not-ignored files, or, without git, a walk of the tree.
fn repo_files(root: &Path) -> Vec<PathBuf> {
    let listed = Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(root)
        .output();
    match listed {
        Ok(out) if out.status.success() => out
            .stdout
            .split(|&b| b == 0)
            .filter(|s| !s.is_empty())
            .map(|s| PathBuf::from(String::from_utf8_lossy(s).into_owned()))
            .filter(|p| root.join(p).is_file())
            .collect(),
        _ => {
            let mut files = Vec::new();
            walk(root, Path::new(""), &mut files);
            files
        }
    }
}

fn walk(root: &Path, rel: &Path, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(root.join(rel)) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        // `.git` is a folder in a clone and a file in a worktree.
        if SKIPPED.contains(&name.to_string_lossy().as_ref()) {
            continue;
        }
        let path = rel.join(&name);
        match entry.file_type() {
            Ok(t) if t.is_dir() => walk(root, &path, files),
            Ok(t) if t.is_file() => files.push(path),
            _ => {}
        }
    }
}

/// `path` made lexically normal (no `.` or `..`); `None` when a `..` climbs
/// above the start, i.e. out of the repository.
fn normalize(path: &Path) -> Option<PathBuf> {
    let mut parts: Vec<&std::ffi::OsStr> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                parts.pop()?;
            }
            Component::Normal(s) => parts.push(s),
            Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(parts.iter().collect())
}

/// Characters a written path is made of.
fn path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || "_-./".contains(c)
}

/// The Markdown page names written in `line` without a folder, in the style
/// of top-level pages (`README.md`: a capital first letter; a lower-case
/// `x.md` is as often a field `md` of an object `x` in code).
fn page_names(line: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find(".md").map(|i| i + from) {
        let end = i + 3;
        let start = line[..i]
            .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '-'))
            .map_or(0, |b| b + 1);
        let before = line[..start].chars().next_back();
        let after = line[end..].chars().next();
        let in_folder = before.is_some_and(|c| c == '/' || c == '.');
        let word_ends = after.is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_'));
        let capital = line[start..].starts_with(|c: char| c.is_ascii_uppercase());
        if capital && !in_folder && word_ends {
            found.push(&line[start..end]);
        }
        from = end;
    }
    found
}

/// Offences of the page names of `text` (file `rel`) that no file of the
/// repository has.
fn page_name_offences(tree: &Tree, rel: &Path, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        for name in page_names(line) {
            if !tree.names.contains(name) {
                out.push(format!(
                    "{}:{}: a page the repository does not have: {name}",
                    rel.display(),
                    n + 1
                ));
            }
        }
    }
    out
}

/// The relative paths starting with `../` in `line`, each where it starts a
/// word: not after a character that makes it the tail of another path or
/// expression (`$dir/../x`, `a../b`).
fn dotdot_paths(line: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find("../").map(|i| i + from) {
        let before = line[..i].chars().next_back();
        let tail_of_something =
            before.is_some_and(|c| c.is_ascii_alphanumeric() || "_.$}/)]-".contains(c));
        let end = line[i..]
            .find(|c: char| !path_char(c))
            .map_or(line.len(), |e| e + i);
        if !tail_of_something {
            found.push(&line[i..end]);
        }
        from = end.max(i + 3);
    }
    found
}

/// The neighbouring folder the repository used to point into.
fn shared_folder() -> String {
    ["..", "shared"].join("/")
}

/// Offences of the written relative paths of `text`, in file `rel`.
fn relative_path_offences(rel: &Path, text: &str) -> Vec<String> {
    let dir = rel.parent().unwrap_or(Path::new(""));
    let shared = shared_folder();
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let mut hits: Vec<&str> = dotdot_paths(line);
        if line.contains(&shared) && !hits.iter().any(|h| h.contains(&shared)) {
            hits.push(&shared);
        }
        for path in hits {
            let outside = normalize(&dir.join(path)).is_none();
            if outside || path.contains(&shared) {
                out.push(format!(
                    "{}:{}: path outside the repository: {path}",
                    rel.display(),
                    n + 1
                ));
            }
        }
    }
    out
}

/// The targets of the inline Markdown links of `line`: `[text](target)`,
/// without an optional title.
fn link_targets(line: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find("](").map(|i| i + from) {
        let start = i + 2;
        let Some(len) = line[start..].find(')') else {
            break;
        };
        let inner = line[start..start + len].trim();
        let target = inner.split_whitespace().next().unwrap_or("");
        let target = target.trim_start_matches('<').trim_end_matches('>');
        if !target.is_empty() {
            found.push(target);
        }
        from = start + len;
    }
    found
}

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces
/// to hyphens.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a Markdown page's headings (outside fenced code), with
/// GitHub's `-1`, `-2`, ... for repeated headings.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        let hashes = line.chars().take_while(|&c| c == '#').count();
        if fenced || hashes == 0 || hashes > 6 || !line[hashes..].starts_with(' ') {
            continue;
        }
        let base = slug(&line[hashes..]);
        let mut anchor = base.clone();
        let mut k = 1;
        while seen.contains(&anchor) {
            anchor = format!("{base}-{k}");
            k += 1;
        }
        seen.insert(anchor);
    }
    seen
}

/// What the repository holds: its files and every folder above one.
struct Tree {
    files: BTreeSet<PathBuf>,
    dirs: BTreeSet<PathBuf>,
    /// The files' names, without their folders.
    names: BTreeSet<String>,
}

impl Tree {
    fn new(files: &[PathBuf]) -> Tree {
        let mut dirs = BTreeSet::from([PathBuf::new()]);
        for f in files {
            dirs.extend(f.ancestors().skip(1).map(Path::to_path_buf));
        }
        let names = files
            .iter()
            .filter_map(|f| f.file_name())
            .map(|n| n.to_string_lossy().into_owned())
            .collect();
        Tree {
            files: files.iter().cloned().collect(),
            dirs,
            names,
        }
    }
}

/// Offences of the Markdown links of `text`, in the `.md` file `rel`.
fn markdown_link_offences(root: &Path, tree: &Tree, rel: &Path, text: &str) -> Vec<String> {
    let dir = rel.parent().unwrap_or(Path::new(""));
    let mut out = Vec::new();
    let mut fenced = false;
    for (n, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        }
        if fenced {
            continue;
        }
        for target in link_targets(line) {
            let external = ["http://", "https://", "mailto:"]
                .iter()
                .any(|s| target.starts_with(s));
            if external || target.starts_with('#') {
                continue;
            }
            let (path, anchor) = target.split_once('#').unwrap_or((target, ""));
            let at = |why: &str| format!("{}:{}: {why}: ({target})", rel.display(), n + 1);
            let resolved = match path.strip_prefix('/') {
                Some(from_root) => normalize(Path::new(from_root)),
                None => normalize(&dir.join(path)),
            };
            let Some(resolved) = resolved else {
                out.push(at("link outside the repository"));
                continue;
            };
            if !tree.files.contains(&resolved) && !tree.dirs.contains(&resolved) {
                out.push(at("link to a file the repository does not hold"));
            } else if !anchor.is_empty() && resolved.extension().is_some_and(|e| e == "md") {
                let page = std::fs::read_to_string(root.join(&resolved)).unwrap_or_default();
                if !anchors(&page).contains(anchor) {
                    out.push(at("link to a heading the page does not have"));
                }
            }
        }
    }
    out
}

/// Every offence in the repository at `root`.
fn offences(root: &Path) -> Vec<String> {
    let files = repo_files(root);
    let tree = Tree::new(&files);
    let mut out = Vec::new();
    for rel in files.iter().filter(|f| f.as_path() != Path::new(THIS_FILE)) {
        let Ok(bytes) = std::fs::read(root.join(rel)) else {
            continue;
        };
        // Binary files (images, archives) are not text: skip them.
        let Ok(text) = String::from_utf8(bytes) else {
            continue;
        };
        if text.contains('\0') {
            continue;
        }
        out.extend(relative_path_offences(rel, &text));
        out.extend(page_name_offences(&tree, rel, &text));
        if rel.extension().is_some_and(|e| e == "md") {
            out.extend(markdown_link_offences(root, &tree, rel, &text));
        }
    }
    out
}

#[test]
fn no_file_points_outside_the_repository() {
    let found = offences(&root());
    assert!(
        found.is_empty(),
        "{} links or paths that a clone of the repository cannot follow:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn the_checks_catch_what_they_are_for() {
    let shared = shared_folder();
    let rel = Path::new("docs/page.md");
    // A path out of the repository, and one into the neighbouring folder.
    assert_eq!(
        relative_path_offences(rel, "see ../../elsewhere/x.md").len(),
        1
    );
    assert_eq!(
        relative_path_offences(rel, &format!("see {shared}/A.md")).len(),
        1
    );
    // Paths that stay inside, and the tail of another path, are fine.
    assert!(relative_path_offences(rel, "[m](../README.md), $dir/../../x").is_empty());
    let tree = Tree::new(&[PathBuf::from("README.md"), PathBuf::from("docs/page.md")]);
    let links = |text: &str| markdown_link_offences(Path::new("/nonexistent"), &tree, rel, text);
    assert!(links("[r](../README.md) [p](page.md) [w](https://x.org/a) [a](#here)").is_empty());
    assert_eq!(links("[m](missing.md) [o](../../x.md)").len(), 2);
    // The anchor of a page that cannot be read names no heading.
    assert_eq!(links("[h](page.md#nowhere)").len(), 1);
    assert!(links("```\n[m](missing.md)\n```").is_empty());
    // Page names: one the repository has nowhere; in a folder, not a name.
    let names = |text: &str| page_name_offences(&tree, rel, text);
    assert_eq!(names("see OTHER.md section 5, README.md, page.md").len(), 1);
    assert!(names("docs/OTHER.md is a path; X.mdx is no page; self.md is a field").is_empty());
    // Without git the files come from a walk of the tree.
    let mut walked = Vec::new();
    walk(&root(), Path::new(""), &mut walked);
    assert!(walked.contains(&PathBuf::from("docs/physics.md")));
    assert!(!walked
        .iter()
        .any(|f| f.starts_with("target") || f.starts_with(".git")));
    let headings = anchors("# Top\n## 5. Numbers, checked (`x`)\n## Top\n```\n# not\n```");
    let expected = ["top", "5-numbers-checked-x", "top-1"];
    assert_eq!(headings, expected.iter().map(|s| s.to_string()).collect());
}
