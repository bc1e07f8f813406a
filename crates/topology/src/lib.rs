//! The network file of tether-fmu: a TOML description of a network of
//! lines (tethers, cables), points and bodies, parsed and validated into a
//! [`Topology`] in SI units with typed ids. Pure data and checks, no
//! physics. The format, every key with its unit, default and range, is in
//! docs/network-file.md.
//!
//! [`parse`] and [`load`] never panic, whatever the input: a file is either
//! a [`Topology`] or a [`TopologyError`] listing its problems, each at its
//! line and column and naming its key (`line[2].segments`) or its item
//! (`line "spoke2"`).
//!
//! ```
//! let text = r#"
//!     [[point]]
//!     name = "top"
//!     kind = "fixed"
//!     position = [0, 0, 100]
//!
//!     [[body]]
//!     name = "weight"
//!     mass = 50
//!     position = [0, 0, 0]
//!
//!     [[line]]
//!     name = "hanger"
//!     a = "top"
//!     b = "weight"
//!     length = 100
//!     segments = 10
//!     ea = 1e6
//!     linear_density = 0.1
//!
//!     [environment]
//!     gravity = "uniform"
//! "#;
//! let network = topology::parse(text, "hanger.toml").expect("a valid network");
//! assert_eq!(network.lines[0].segments.len(), 10);
//! assert_eq!(network.total_mass(), 50.0 + 10.0);
//!
//! let err = topology::parse(&text.replace("b = \"weight\"", "b = \"wieght\""), "hanger.toml")
//!     .unwrap_err();
//! assert_eq!(
//!     err.to_string(),
//!     "hanger.toml:15:9: line \"hanger\": end b: unknown anchor \"wieght\" \
//!      (known points: top; bodies: weight)"
//! );
//! ```

mod error;
mod ids;
mod layout;
mod source;
mod syntax;
mod topology;
mod validate;

pub use error::{ErrorKind, Location, Problem, TopologyError};
pub use ids::{BodyId, LineId, MaterialId, PointId};
pub use layout::{Block, CouplingViolation, Layout, LayoutError, LayoutSummary};
pub use topology::{
    Anchor, Attachment, Body, BodyKind, Damping, Environment, Gravity, Law, Line, Material, Method,
    Orbit, Outputs, Point, PointKind, Reel, ReelMode, Rigid, Segment, Solver, Stiffness, Topology,
};

use serde::Deserialize;
use source::Document;
use std::io::Read;
use std::path::Path;

/// Largest file [`load`] reads (bytes): far above any real network (a
/// point or a line is about 100 bytes), far below what would strain an
/// importer's memory.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Parse and validate the network file `text`; `file_name` is what the
/// messages call it.
pub fn parse(text: &str, file_name: &str) -> Result<Topology, TopologyError> {
    let syntax = |problems| TopologyError::new(file_name, ErrorKind::Syntax, problems);
    let doc = Document::parse(text).map_err(|p| syntax(vec![p]))?;
    let non_finite = doc.non_finite();
    if !non_finite.is_empty() {
        return Err(syntax(non_finite));
    }
    let file = syntax::File::deserialize(toml::de::Deserializer::from(doc.root().clone()))
        .map_err(|e| syntax(vec![schema_problem(&doc, &e)]))?;
    validate::validate(&doc, &file)
        .map_err(|problems| TopologyError::new(file_name, ErrorKind::Topology, problems))
}

/// Read, parse and validate the network file at `path` (at most
/// [`MAX_FILE_BYTES`], UTF-8).
pub fn load(path: &Path) -> Result<Topology, TopologyError> {
    let name = path.display().to_string();
    let io = |message: String| {
        TopologyError::new(&name, ErrorKind::Io, vec![Problem::new(None, "", message)])
    };
    let file = std::fs::File::open(path).map_err(|e| io(format!("cannot open: {e}")))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(format!("cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(io(format!(
            "larger than {MAX_FILE_BYTES} bytes; allowed: at most {MAX_FILE_BYTES}"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        io(format!(
            "not UTF-8 text: invalid byte at offset {}",
            e.utf8_error().valid_up_to()
        ))
    })?;
    parse(&text, &name)
}

/// A serde error (unknown, missing or mistyped key) as a problem at its
/// place, naming its key path.
fn schema_problem(doc: &Document<'_>, e: &toml::de::Error) -> Problem {
    let message = syntax::describe(e.message());
    match e.span() {
        Some(span) => Problem::new(
            Some(doc.location(&span)),
            doc.path_at(&span).to_string(),
            message,
        ),
        None => Problem::new(None, "", message),
    }
}
