//! The error of [`crate::parse`] and [`crate::load`]: every problem found,
//! each with its place in the file (line and column, 1-based) where it has
//! one, and what it is about: a key path for a syntax or type error
//! (`line[2].segments`), an item for a topology error (`line "spoke2"`).

use std::fmt;

/// What went wrong, broadly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The file could not be read (missing, unreadable, too large, not
    /// UTF-8).
    Io,
    /// The text is not TOML, or a key is unknown, missing or of the wrong
    /// type, or a number is not finite. Reported at the first such
    /// problem (all non-finite numbers are reported together).
    Syntax,
    /// The file is well-formed, but a value is out of its range or the
    /// network is inconsistent (unknown names, duplicates, disconnected
    /// parts, ...). Every such problem is reported.
    Topology,
}

/// A place in the file: 1-based line and column (the column counts
/// characters, not bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Location {
    pub line: usize,
    pub column: usize,
}

impl Location {
    /// The location of byte `offset` of `text` (clamped to its end).
    pub fn of_offset(text: &str, offset: usize) -> Location {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Location {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

/// One problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// Where it is, when it has a place.
    pub location: Option<Location>,
    /// What it is about: a key path (`line[2].segments`) or an item
    /// (`line "spoke2"`); empty for the file as a whole.
    pub subject: String,
    /// What is wrong, never empty.
    pub message: String,
}

impl Problem {
    pub(crate) fn new(
        location: Option<Location>,
        subject: impl Into<String>,
        message: impl Into<String>,
    ) -> Problem {
        let mut message = message.into();
        if message.is_empty() {
            message.push_str("invalid");
        }
        Problem {
            location,
            subject: subject.into(),
            message,
        }
    }
}

/// Why a network file was refused: one or more [`Problem`]s. Its Display
/// gives one problem per line, as `file:line:column: subject: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopologyError {
    file: String,
    kind: ErrorKind,
    problems: Vec<Problem>,
}

impl TopologyError {
    /// An error of `kind` in `file`; never without a problem.
    pub(crate) fn new(file: &str, kind: ErrorKind, mut problems: Vec<Problem>) -> TopologyError {
        if problems.is_empty() {
            problems.push(Problem::new(None, "", "invalid network file"));
        }
        TopologyError {
            file: file.to_owned(),
            kind,
            problems,
        }
    }

    /// The file name given to [`crate::parse`] (the path, for
    /// [`crate::load`]).
    pub fn file(&self) -> &str {
        &self.file
    }

    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// Every problem, in the order of the file's sections (never empty).
    pub fn problems(&self) -> &[Problem] {
        &self.problems
    }
}

impl fmt::Display for TopologyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{}", self.file)?;
            if let Some(l) = p.location {
                write!(f, ":{}:{}", l.line, l.column)?;
            }
            if !p.subject.is_empty() {
                write!(f, ": {}", p.subject)?;
            }
            write!(f, ": {}", p.message)?;
        }
        Ok(())
    }
}

impl std::error::Error for TopologyError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_are_one_based_and_count_characters() {
        let text = "a = 1\nbé = \"x\"\n";
        assert_eq!(
            Location::of_offset(text, 0),
            Location { line: 1, column: 1 }
        );
        let x = text.find("\"x").expect("in text");
        assert_eq!(
            Location::of_offset(text, x),
            Location { line: 2, column: 6 }
        );
        // Past the end, and inside a character: clamped.
        assert_eq!(Location::of_offset(text, 999).line, 3);
        assert_eq!(
            Location::of_offset(text, 8),
            Location { line: 2, column: 2 }
        );
    }

    #[test]
    fn display_joins_the_problems_one_per_line() {
        let e = TopologyError::new(
            "n.toml",
            ErrorKind::Topology,
            vec![
                Problem::new(Some(Location { line: 3, column: 5 }), "line \"l\"", "bad"),
                Problem::new(None, "", ""),
            ],
        );
        assert_eq!(
            e.to_string(),
            "n.toml:3:5: line \"l\": bad\nn.toml: invalid"
        );
        assert!(!TopologyError::new("f", ErrorKind::Io, vec![])
            .to_string()
            .is_empty());
    }
}
