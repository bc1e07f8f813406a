//! What every face's `modelDescription.xml` writer shares:
//! doubles that round-trip, an element builder over `quick-xml`, the
//! content hash that becomes the GUID (FMI 2.0) or instantiation token
//! (FMI 3.0), and the parts whose schema is the same in FMI 2.0 and 3.0
//! (units, log categories, the default experiment, the initial unknowns).

use std::io;

use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use fmu_core::variables::{Causality, Initial, ModelInfo};

/// An XML document in memory.
pub type Doc = Writer<Vec<u8>>;

/// The placeholder that stands for the content hash while it is computed.
pub const HASH_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// Format a double so that it parses back to the same bits and is a valid
/// `xs:double`: the shortest round-trip representation (`1e-6`,
/// `100000.0`), `INF`, `-INF` or `NaN`.
pub fn format_f64(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x == f64::INFINITY {
        "INF".to_owned()
    } else if x == f64::NEG_INFINITY {
        "-INF".to_owned()
    } else {
        format!("{x:?}")
    }
}

/// The document `write` produces, indented by two spaces, ending in a
/// newline (UTF-8, deterministic).
pub fn render(write: impl FnOnce(&mut Doc) -> io::Result<()>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    // Writing into a Vec cannot fail.
    write(&mut w).expect("writing XML to memory cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    // Everything written came from &str, so the bytes are UTF-8.
    String::from_utf8(bytes).expect("XML written from &str is UTF-8")
}

/// The content hash of a draft document (written with
/// [`HASH_PLACEHOLDER`] where the hash goes): the first 16 bytes of its
/// SHA-256, formatted as `{8-4-4-4-12}` hex. Any change to the interface
/// changes it.
pub fn content_hash(draft: &str) -> String {
    let hash = Sha256::digest(draft.as_bytes());
    let h: String = hash[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// A document whose `write` puts its content hash where it is given one:
/// the hash of the draft written with [`HASH_PLACEHOLDER`], and the final
/// document written with that hash.
pub fn hashed_document(write: impl Fn(&mut Doc, &str) -> io::Result<()>) -> (String, String) {
    let hash = content_hash(&render(|w| write(w, HASH_PLACEHOLDER)));
    let document = render(|w| write(w, &hash));
    (hash, document)
}

/// The root element's attributes after the version, name and hash, the
/// same in FMI 2.0 and 3.0: description, author, version, generation tool
/// (each where not empty), and the structured naming convention.
pub fn model_attributes(e: Elem, info: &ModelInfo) -> Elem {
    e.opt("description", non_empty(&info.description))
        .opt("author", non_empty(&info.author))
        .opt("version", non_empty(&info.version))
        .opt("generationTool", non_empty(&info.generation_tool))
        .attr("variableNamingConvention", "structured")
}

/// An element being built: a name and its attributes, in order.
pub struct Elem {
    start: BytesStart<'static>,
}

impl Elem {
    /// An element named `name`, without attributes.
    pub fn new(name: &'static str) -> Self {
        Elem {
            start: BytesStart::new(name),
        }
    }
    /// With the attribute `key="value"`.
    pub fn attr(mut self, key: &str, value: &str) -> Self {
        self.start.push_attribute((key, value));
        self
    }
    /// With `key="value"` where there is a value.
    pub fn opt(self, key: &str, value: Option<&str>) -> Self {
        match value {
            Some(v) => self.attr(key, v),
            None => self,
        }
    }
    /// With a double attribute ([`format_f64`]) where there is a value.
    pub fn opt_f64(self, key: &str, value: Option<f64>) -> Self {
        match value {
            Some(v) => self.attr(key, &format_f64(v)),
            None => self,
        }
    }
    /// With an integer attribute where there is a value.
    pub fn opt_i32(self, key: &str, value: Option<i32>) -> Self {
        match value {
            Some(v) => self.attr(key, &v.to_string()),
            None => self,
        }
    }
    /// Written as an empty element.
    pub fn empty(self, w: &mut Doc) -> io::Result<()> {
        w.write_event(Event::Empty(self.start))
    }
    /// Written as a start tag (close it with [`close`]).
    pub fn open(self, w: &mut Doc) -> io::Result<()> {
        w.write_event(Event::Start(self.start))
    }
}

/// The end tag of `name`.
pub fn close(w: &mut Doc, name: &str) -> io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

/// `s`, unless it is empty.
pub fn non_empty(s: &str) -> Option<&str> {
    (!s.is_empty()).then_some(s)
}

/// `true` or `false`.
pub fn bool_str(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// `<UnitDefinitions>` (the same schema in FMI 2.0 and 3.0); nothing when
/// there are no units.
pub fn write_units(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
    if info.unit_definitions.is_empty() {
        return Ok(());
    }
    Elem::new("UnitDefinitions").open(w)?;
    for u in &info.unit_definitions {
        Elem::new("Unit").attr("name", &u.name).open(w)?;
        let b = &u.base_unit;
        let mut e = Elem::new("BaseUnit");
        for (k, v) in [
            ("kg", b.kg),
            ("m", b.m),
            ("s", b.s),
            ("A", b.a),
            ("K", b.k),
            ("mol", b.mol),
            ("cd", b.cd),
            ("rad", b.rad),
        ] {
            if v != 0 {
                e = e.attr(k, &v.to_string());
            }
        }
        e.opt_f64("factor", (b.factor != 1.0).then_some(b.factor))
            .opt_f64("offset", (b.offset != 0.0).then_some(b.offset))
            .empty(w)?;
        for d in &u.display_units {
            Elem::new("DisplayUnit")
                .attr("name", &d.name)
                .opt_f64("factor", (d.factor != 1.0).then_some(d.factor))
                .opt_f64("offset", (d.offset != 0.0).then_some(d.offset))
                .empty(w)?;
        }
        close(w, "Unit")?;
    }
    close(w, "UnitDefinitions")
}

/// `<LogCategories>` and `<DefaultExperiment>` (the same schema in FMI 2.0
/// and 3.0).
pub fn write_log_categories_and_experiment(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
    Elem::new("LogCategories").open(w)?;
    for c in info.all_log_categories() {
        Elem::new("Category")
            .attr("name", &c.name)
            .opt("description", non_empty(&c.description))
            .empty(w)?;
    }
    close(w, "LogCategories")?;
    if let Some(de) = &info.default_experiment {
        Elem::new("DefaultExperiment")
            .attr("startTime", &format_f64(de.start_time))
            .attr("stopTime", &format_f64(de.stop_time))
            .opt_f64("tolerance", de.tolerance)
            .attr("stepSize", &format_f64(de.step_size))
            .empty(w)?;
    }
    Ok(())
}

/// Positions in `info.variables` (0-based, ascending) of the initial
/// unknowns of a co-simulation unit: the outputs with initial approx or
/// calculated, and the calculated parameters.
pub fn initial_unknown_positions(info: &ModelInfo) -> Vec<usize> {
    info.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| match v.causality {
            Causality::Output => matches!(
                v.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            ),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .map(|(i, _)| i)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_round_trip() {
        for x in [
            1e-6,
            100000.0,
            3.986004418e14,
            0.1,
            -0.0,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MAX,
            5e-324,
        ] {
            let s = format_f64(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(format_f64(1e-6), "1e-6");
        assert_eq!(format_f64(100000.0), "100000.0");
        assert_eq!(format_f64(f64::INFINITY), "INF");
        assert_eq!(format_f64(f64::NEG_INFINITY), "-INF");
        assert_eq!(format_f64(f64::NAN), "NaN");
    }

    #[test]
    fn content_hash_is_a_guid_of_the_content() {
        let g = content_hash("a");
        assert_eq!(g.len(), 38);
        let parts: Vec<&str> = g
            .trim_matches(|c| c == '{' || c == '}')
            .split('-')
            .collect();
        assert_eq!(
            parts.iter().map(|p| p.len()).collect::<Vec<_>>(),
            vec![8, 4, 4, 4, 12]
        );
        assert_eq!(g, content_hash("a"));
        assert_ne!(g, content_hash("b"));
    }
}
