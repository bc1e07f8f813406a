//! Random text fed to the network-file parser (crates/topology,
//! docs/network-file.md): the input's bytes as text (invalid UTF-8
//! replaced, as a file read lossily would be) to `topology::parse`.
//!
//! Checked: never a panic, abort or hang; an error always has a message,
//! and so has each of its problems; a network that is accepted has lines,
//! every line has segments and anchors that name its own points and
//! bodies; then the loader of a network FMU (the network model and its
//! variables, `tether_network_fmu::model::Loaded`) builds it or refuses it
//! with a message. Seeds: the example networks (examples/networks), in
//! corpus/topology/.
//!
//! The parser is the first code of a network FMU to see its file (the
//! shared library reads it at instantiation), so it must refuse anything
//! cleanly: this target runs it on inputs that are not TOML, TOML that is
//! not a network, and networks with one value wrong.

#![no_main]

use libfuzzer_sys::fuzz_target;
use topology::Anchor;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match topology::parse(&text, "fuzz.toml") {
        Ok(t) => {
            assert!(!t.lines.is_empty());
            for line in &t.lines {
                assert!(!line.segments.is_empty(), "{}", line.name);
                for anchor in [line.a, line.b] {
                    let known = match anchor {
                        Anchor::Point(p) => t.point(p).is_some(),
                        Anchor::Body { body, attachment } => {
                            t.body(body).is_some_and(|b| attachment < b.attachments.len())
                        }
                    };
                    assert!(known, "{}: {anchor:?}", line.name);
                }
            }
            assert!(t.total_mass().is_finite());
            if let Err(e) = tether_network_fmu::model::Loaded::from_text(&text, "fuzz.toml", "Fuzz") {
                assert!(!e.trim().is_empty());
            }
        }
        Err(e) => {
            assert!(!e.to_string().trim().is_empty());
            assert!(!e.problems().is_empty());
            assert!(e.problems().iter().all(|p| !p.message.trim().is_empty()), "{e}");
        }
    }
});
