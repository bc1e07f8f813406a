//! parse never panics: on every example file truncated, with bytes
//! replaced and deleted, lines dropped and doubled, and numbers and
//! strings swapped for awkward values, it returns either a topology that
//! holds its invariants or an error whose every problem has a message.
//! Every place of the small files is mutated; of the long seed-002 files,
//! places evenly spread (their twenty copies of one line add time, not
//! cases). Deterministic: a failure names the mutation that caused it.
//! The fuzz target (fuzz/fuzz_targets/topology.rs) searches further.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use topology::{Anchor, BodyKind, PointKind, Topology};

fn examples() -> Vec<(String, String)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/networks");
    let mut files: Vec<(String, String)> = std::fs::read_dir(dir)
        .expect("examples/networks")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            let name = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            (name, std::fs::read_to_string(&p).expect("readable"))
        })
        .collect();
    files.sort();
    assert!(files.len() >= 8);
    files
}

/// At most `most` of `0..n`, evenly spread, first and last included: the
/// seed-002 files repeat one line twenty times, and a mutation of every
/// copy would add time, not cases.
fn spread(n: usize, most: usize) -> impl Iterator<Item = usize> {
    let step = n.div_ceil(most.max(1)).max(1);
    (0..n).filter(move |i| i % step == 0 || *i + 1 == n)
}

/// What every topology parse returns must hold.
fn invariants(t: &Topology) {
    let anchor_ok = |a: Anchor| match a {
        Anchor::Point(p) => p.index() < t.points.len(),
        Anchor::Body { body, attachment } => t
            .bodies
            .get(body.index())
            .is_some_and(|b| attachment < b.attachments.len()),
    };
    assert!(!t.lines.is_empty());
    assert!(!t.points.is_empty() || !t.bodies.is_empty());
    for l in &t.lines {
        assert!(anchor_ok(l.a) && anchor_ok(l.b) && l.a != l.b, "{}", l.name);
        assert!(!l.segments.is_empty() && l.length > 0.0);
        let sum: f64 = l.segments.iter().map(|s| s.length).sum();
        assert!(
            (sum - l.length).abs() <= 1e-9 * l.length * 2.0,
            "{}: {sum} vs {}",
            l.name,
            l.length
        );
        for s in &l.segments {
            assert!(s.ea > 0.0 && s.damping >= 0.0 && s.linear_density >= 0.0 && s.length > 0.0);
            assert!(s.material.is_none_or(|m| m.index() < t.materials.len()));
        }
        if l.reel.is_some() {
            let deployer = match l.a {
                Anchor::Body { .. } => true,
                Anchor::Point(p) => t.points[p.index()].kind == PointKind::Fixed,
            };
            assert!(deployer, "{}", l.name);
        }
    }
    for b in &t.bodies {
        assert!(b.mass > 0.0 && !b.attachments.is_empty());
        if let BodyKind::Rigid(r) = b.kind {
            let norm: f64 = r.attitude.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
        }
    }
    assert!(t.total_mass().is_finite() && t.total_mass() > 0.0);
}

/// Parse `text`; `what` says how it was made.
fn check(text: &str, what: &dyn Fn() -> String) -> bool {
    let result = catch_unwind(AssertUnwindSafe(|| {
        match topology::parse(text, "mutant.toml") {
            Ok(t) => {
                invariants(&t);
                true
            }
            Err(e) => {
                assert!(!e.problems().is_empty());
                assert!(
                    e.problems().iter().all(|p| !p.message.trim().is_empty()),
                    "{e}"
                );
                assert!(e.to_string().starts_with("mutant.toml"));
                false
            }
        }
    }));
    match result {
        Ok(ok) => ok,
        Err(_) => panic!("{}:\n{text}", what()),
    }
}

#[test]
fn truncations_parse_or_fail_cleanly() {
    for (name, text) in examples() {
        let cuts: Vec<usize> = text.char_indices().map(|(i, _)| i).collect();
        for k in spread(cuts.len(), 1500) {
            let cut = cuts[k];
            check(&text[..cut], &|| format!("{name} cut at byte {cut}"));
        }
    }
}

#[test]
fn bytes_replaced_or_deleted_parse_or_fail_cleanly() {
    const BYTES: &[u8] = b"\"[]=.,\n#{}0-x";
    let mut accepted = 0;
    for (name, text) in examples() {
        let bytes = text.as_bytes();
        // At 400 places in each file: the byte deleted or replaced by one
        // of BYTES in turn, and at every 17th by each of them.
        for (k, i) in spread(bytes.len(), 400).enumerate() {
            let mut variants: Vec<(Vec<u8>, String)> = Vec::new();
            if k % 2 == 0 {
                let mut deleted = bytes.to_vec();
                deleted.remove(i);
                variants.push((deleted, format!("{name} without byte {i}")));
            }
            let one = k % BYTES.len();
            let set: &[u8] = if k % 17 == 0 {
                BYTES
            } else if k % 2 == 1 {
                &BYTES[one..=one]
            } else {
                &[]
            };
            for &b in set {
                let mut changed = bytes.to_vec();
                changed[i] = b;
                variants.push((changed, format!("{name} byte {i} set to {:?}", b as char)));
            }
            for (variant, what) in variants {
                if let Ok(s) = String::from_utf8(variant) {
                    accepted += usize::from(check(&s, &|| what.clone()));
                }
            }
        }
    }
    // Many mutations (in comments, in digits) leave a valid network.
    assert!(accepted > 300, "{accepted}");
}

#[test]
fn every_line_dropped_or_doubled_parses_or_fails_cleanly() {
    for (name, text) in examples() {
        let lines: Vec<&str> = text.lines().collect();
        for i in 0..lines.len() {
            let mut dropped = lines.clone();
            dropped.remove(i);
            check(&dropped.join("\n"), &|| {
                format!("{name} without line {}", i + 1)
            });
            let mut doubled = lines.clone();
            doubled.insert(i, lines[i]);
            check(&doubled.join("\n"), &|| {
                format!("{name} with line {} twice", i + 1)
            });
        }
    }
}

/// The byte ranges of the number literals of `text` (outside comments
/// and strings, roughly: a run of number characters after `=`, `[` or
/// `,`).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    let mut in_comment = false;
    while i < b.len() {
        match b[i] {
            b'#' => in_comment = true,
            b'\n' => in_comment = false,
            b'=' | b'[' | b',' if !in_comment => {
                let start = i + 1 + b[i + 1..].iter().take_while(|c| **c == b' ').count();
                let len = b[start..]
                    .iter()
                    .take_while(|c| c.is_ascii_digit() || b"+-.eE_".contains(c))
                    .count();
                if len > 0 && b[start..start + len].iter().any(u8::is_ascii_digit) {
                    found.push((start, start + len));
                }
            }
            _ => {}
        }
        i += 1;
    }
    found
}

/// The byte ranges of the contents of the basic strings of `text`
/// outside comments.
fn strings(text: &str) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    for (offset, line) in line_offsets(text) {
        let code = line.split('#').next().unwrap_or("");
        let quotes: Vec<usize> = code.match_indices('"').map(|(i, _)| i).collect();
        for pair in quotes.chunks_exact(2) {
            found.push((offset + pair[0] + 1, offset + pair[1]));
        }
    }
    found
}

fn line_offsets(text: &str) -> Vec<(usize, &str)> {
    let mut offset = 0;
    text.split_inclusive('\n')
        .map(|l| {
            let here = offset;
            offset += l.len();
            (here, l)
        })
        .collect()
}

#[test]
fn values_swapped_for_awkward_ones_parse_or_fail_cleanly() {
    const NUMBERS: &[&str] = &[
        "0",
        "-1",
        "1e400",
        "nan",
        "1e308",
        "5e-324",
        "99999999999999999999",
        "100001",
        "0.5",
        "\"s\"",
        "[]",
        "1979-05-27",
    ];
    const STRINGS: &[&str] = &[
        "",
        "x",
        "a.b",
        "cm",
        "p1",
        "hub.s1",
        "b",
        "low-tension",
        "é",
        "\\u0000",
    ];
    let mut runs = 0;
    for (name, text) in examples() {
        let sites = numbers(&text);
        for (start, end) in spread(sites.len(), 30).map(|k| sites[k]) {
            for n in NUMBERS {
                let changed = format!("{}{n}{}", &text[..start], &text[end..]);
                check(&changed, &|| {
                    format!("{name}: {:?} at byte {start} as {n}", &text[start..end])
                });
                runs += 1;
            }
        }
        let sites = strings(&text);
        for (start, end) in spread(sites.len(), 20).map(|k| sites[k]) {
            for s in STRINGS {
                let changed = format!("{}{s}{}", &text[..start], &text[end..]);
                check(&changed, &|| {
                    format!(
                        "{name}: string {:?} at byte {start} as {s:?}",
                        &text[start..end]
                    )
                });
                runs += 1;
            }
        }
    }
    assert!(runs > 1500, "{runs}");
}

#[test]
fn hostile_shapes_fail_cleanly() {
    let deep = format!("a = {}1{}", "[".repeat(5000), "]".repeat(5000));
    let dotted = format!("{} = 1", vec!["k"; 5000].join("."));
    let tables = "[[line]]\n".repeat(2000);
    let wide = format!(
        "point = [{}]",
        "{name = \"p\", position = [0, 0, 0]},".repeat(3000)
    );
    for text in [
        deep,
        dotted,
        tables,
        wide,
        "\u{feff}version = 1".into(),
        "\0".into(),
        "=".into(),
        "[[]]".into(),
    ] {
        check(&text, &|| "a hostile shape".into());
    }
}

#[test]
fn a_large_network_parses() {
    let n = 5000;
    let mut text = String::from("[[material]]\nname = \"m\"\nea = 1e5\nlinear_density = 0.01\n");
    for i in 0..=n {
        text.push_str(&format!(
            "[[point]]\nname = \"p{i}\"\nmass = 1\nposition = [{i}, 0, 0]\n"
        ));
    }
    for i in 0..n {
        text.push_str(&format!("[[line]]\nname = \"l{i}\"\nmaterial = \"m\"\na = \"p{i}\"\nb = \"p{}\"\nlength = 1\nsegments = 2\n", i + 1));
    }
    let t = topology::parse(&text, "large.toml").expect("valid");
    assert_eq!(
        (t.points.len(), t.lines.len(), t.segment_count()),
        (n + 1, n, 2 * n)
    );
    // The same points in pairs: every part but the largest is reported,
    // and in linear time.
    let mut pairs = String::from("[[material]]\nname = \"m\"\nea = 1e5\nlinear_density = 0.01\n");
    for i in 0..=n {
        pairs.push_str(&format!(
            "[[point]]\nname = \"p{i}\"\nmass = 1\nposition = [{i}, 0, 0]\n"
        ));
    }
    for i in (0..n).step_by(2) {
        pairs.push_str(&format!("[[line]]\nname = \"l{i}\"\nmaterial = \"m\"\na = \"p{i}\"\nb = \"p{}\"\nlength = 1\nsegments = 2\n", i + 1));
    }
    let e = topology::parse(&pairs, "pairs.toml").expect_err("in pieces");
    assert_eq!(e.problems().len(), n / 2, "{}", e.problems()[0].message);
    assert!(e
        .problems()
        .iter()
        .all(|p| p.message.starts_with("a part not connected to the rest")));
}
