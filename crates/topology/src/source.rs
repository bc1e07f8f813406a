//! The file's text and its spanned TOML tree: what turns a byte span into
//! a line, a column and a key path (`line[2].segments`), and a key path
//! back into a place. Also the scan for numbers that are not finite (TOML
//! has `inf` and `nan`; serde would take them as f64 without a word).

use crate::error::{Location, Problem};
use std::fmt;
use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// One step of a key path: a table key or an array index (0-based).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Step {
    Key(String),
    Index(usize),
}

/// A dotted key path from the document root, as `line[2].segments`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct KeyPath(Vec<Step>);

impl KeyPath {
    /// The path of the `index`-th item of the array of tables `kind`
    /// (`line[2]`).
    pub fn item(kind: &str, index: usize) -> KeyPath {
        KeyPath(vec![Step::Key(kind.to_owned()), Step::Index(index)])
    }

    /// The path of the table `name` (`orbit`).
    pub fn table(name: &str) -> KeyPath {
        KeyPath(vec![Step::Key(name.to_owned())])
    }

    /// This path with `key` appended.
    pub fn key(&self, key: &str) -> KeyPath {
        let mut p = self.clone();
        p.0.push(Step::Key(key.to_owned()));
        p
    }

    /// This path with `index` appended.
    pub fn index(&self, index: usize) -> KeyPath {
        let mut p = self.clone();
        p.0.push(Step::Index(index));
        p
    }

    fn push(&mut self, step: Step) {
        self.0.push(step);
    }

    fn pop(&mut self) {
        self.0.pop();
    }

    fn depth(&self) -> usize {
        self.0.len()
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, step) in self.0.iter().enumerate() {
            match step {
                Step::Key(k) if i == 0 => write!(f, "{k}")?,
                Step::Key(k) => write!(f, ".{k}")?,
                Step::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// A parsed file: its text and its tree, every key and value with its span.
pub(crate) struct Document<'a> {
    text: &'a str,
    root: Spanned<DeTable<'a>>,
}

impl<'a> Document<'a> {
    /// Parse `text` as TOML (syntax only: no schema yet).
    pub fn parse(text: &'a str) -> Result<Document<'a>, Problem> {
        match DeTable::parse(text) {
            Ok(root) => Ok(Document { text, root }),
            Err(e) => {
                let mut message = e.message().trim().to_owned();
                let span = e.span();
                // toml says which key only by its span.
                let key = span.as_ref().and_then(|s| text.get(s.clone()));
                if let (Some(key), "duplicate key") = (key, message.as_str()) {
                    message = format!("duplicate key {key:?}");
                }
                let location = span.map(|s| Location::of_offset(text, s.start));
                Err(Problem::new(location, "", message))
            }
        }
    }

    /// The tree, for serde.
    pub fn root(&self) -> &Spanned<DeTable<'a>> {
        &self.root
    }

    /// The location of a span's start.
    pub fn location(&self, span: &Range<usize>) -> Location {
        Location::of_offset(self.text, span.start)
    }

    /// The deepest key path whose key or value span holds `span`.
    pub fn path_at(&self, span: &Range<usize>) -> KeyPath {
        let mut best = (0, KeyPath::default());
        let mut path = KeyPath::default();
        walk_table(self.root.get_ref(), &mut path, &mut |p, s| {
            let holds = s.start <= span.start && span.end <= s.end;
            if holds && p.depth() > best.0 {
                best = (p.depth(), p.clone());
            }
        });
        best.1
    }

    /// Where `path` is in the file: the value at its end, or, when the
    /// file leaves that key out (a default applies), the deepest table or
    /// item on the path that it has.
    pub fn locate(&self, path: &KeyPath) -> Option<Location> {
        let mut here: &Spanned<DeValue<'a>>;
        let mut table = self.root.get_ref();
        let mut found: Option<Range<usize>> = None;
        let mut steps = path.0.iter().peekable();
        while let Some(step) = steps.next() {
            let Step::Key(k) = step else { break };
            let Some((_, v)) = table.iter().find(|(key, _)| key.get_ref() == k) else {
                break;
            };
            here = v;
            found = Some(v.span());
            while let Some(Step::Index(i)) = steps.peek() {
                let Some(e) = here.get_ref().as_array().and_then(|a| a.get(*i)) else {
                    return found.map(|s| self.location(&s));
                };
                here = e;
                found = Some(e.span());
                steps.next();
            }
            match here.get_ref().as_table() {
                Some(t) => table = t,
                None => break,
            }
        }
        found.map(|s| self.location(&s))
    }

    /// Every float of the file that is not finite (`inf`, `nan`, or a
    /// literal too large for f64), with its key path.
    pub fn non_finite(&self) -> Vec<Problem> {
        let mut found = Vec::new();
        let mut path = KeyPath::default();
        walk_values(self.root.get_ref(), &mut path, &mut |p, v| {
            if let DeValue::Float(x) = v.get_ref() {
                let literal = x.as_str();
                if literal.parse::<f64>().is_ok_and(|x| !x.is_finite()) {
                    found.push(Problem::new(
                        Some(self.location(&v.span())),
                        p.to_string(),
                        format!("{literal} is not a finite number"),
                    ));
                }
            }
        });
        found.sort_by_key(|p| p.location);
        found
    }
}

/// Calls `seen` with the path and span of every key and every value under
/// `table`, depth first.
fn walk_table(
    table: &DeTable<'_>,
    path: &mut KeyPath,
    seen: &mut dyn FnMut(&KeyPath, Range<usize>),
) {
    for (key, value) in table.iter() {
        path.push(Step::Key(key.get_ref().to_string()));
        seen(path, key.span());
        seen(path, value.span());
        walk_value(value.get_ref(), path, seen);
        path.pop();
    }
}

fn walk_value(
    value: &DeValue<'_>,
    path: &mut KeyPath,
    seen: &mut dyn FnMut(&KeyPath, Range<usize>),
) {
    match value {
        DeValue::Table(t) => walk_table(t, path, seen),
        DeValue::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                path.push(Step::Index(i));
                seen(path, e.span());
                walk_value(e.get_ref(), path, seen);
                path.pop();
            }
        }
        _ => {}
    }
}

/// Calls `seen` with the path of every leaf value under `table`.
fn walk_values<'a>(
    table: &DeTable<'a>,
    path: &mut KeyPath,
    seen: &mut dyn FnMut(&KeyPath, &Spanned<DeValue<'a>>),
) {
    for (key, value) in table.iter() {
        path.push(Step::Key(key.get_ref().to_string()));
        walk_leaves(value, path, seen);
        path.pop();
    }
}

fn walk_leaves<'a>(
    value: &Spanned<DeValue<'a>>,
    path: &mut KeyPath,
    seen: &mut dyn FnMut(&KeyPath, &Spanned<DeValue<'a>>),
) {
    match value.get_ref() {
        DeValue::Table(t) => walk_values(t, path, seen),
        DeValue::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                path.push(Step::Index(i));
                walk_leaves(e, path, seen);
                path.pop();
            }
        }
        _ => seen(path, value),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[orbit]\naltitude = 3\n\n[[line]]\nname = \"a\"\n\n[[line]]\nname = \"b\"\nsegments = \"x\"\np = [1, 2, nan]\n";

    #[test]
    fn spans_give_the_deepest_key_path() {
        let doc = Document::parse(TEXT).expect("toml");
        let x = TEXT.find("\"x\"").expect("in text");
        assert_eq!(doc.path_at(&(x..x + 3)).to_string(), "line[1].segments");
        let second = TEXT.rfind("[[line]]").expect("in text");
        assert_eq!(doc.path_at(&(second..second + 8)).to_string(), "line[1]");
        assert_eq!(doc.path_at(&(0..7)).to_string(), "orbit");
    }

    #[test]
    fn key_paths_find_their_place_or_the_deepest_one_there_is() {
        let doc = Document::parse(TEXT).expect("toml");
        let at = |p: &KeyPath| doc.locate(p).map(|l| (l.line, l.column));
        assert_eq!(at(&KeyPath::item("line", 1).key("segments")), Some((9, 12)));
        assert_eq!(at(&KeyPath::item("line", 1).key("length")), Some((7, 1)));
        assert_eq!(
            at(&KeyPath::item("line", 1).key("p").index(2)),
            Some((10, 12))
        );
        assert_eq!(at(&KeyPath::table("orbit").key("raan")), Some((1, 1)));
        assert_eq!(at(&KeyPath::table("solver").key("rel_tol")), None);
    }

    #[test]
    fn non_finite_numbers_are_found_with_their_keys() {
        let doc =
            Document::parse("a = inf\n[t]\nb = [1.0, -nan]\nc = 1e400\nd = 1.5\n").expect("toml");
        let found: Vec<String> = doc
            .non_finite()
            .iter()
            .map(|p| format!("{}: {}", p.subject, p.message))
            .collect();
        assert_eq!(found.len(), 3, "{found:?}");
        assert!(found[0].starts_with("a: inf is not"), "{found:?}");
        assert!(found[1].starts_with("t.b[1]: -nan"), "{found:?}");
        assert!(found[2].starts_with("t.c: 1e400"), "{found:?}");
    }
}
