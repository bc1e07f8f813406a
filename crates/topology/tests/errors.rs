//! Every class of error the network file can have, each asserting that
//! the message names the place (file, line, column) and the key path or
//! the item, and what is wrong.

use topology::{ErrorKind, TopologyError};

/// A small valid network: a ship towing a buoy.
const BASE: &str = r#"[[material]]
name = "rope"
ea = 1e5
linear_density = 0.01

[[body]]
name = "ship"
mass = 1000
position = [0, 0, 0]

[[point]]
name = "buoy"
mass = 10
position = [100, 0, 0]

[[line]]
name = "tow"
material = "rope"
a = "ship"
b = "buoy"
length = 100
segments = 4
"#;

const FILE: &str = "net.toml";

fn parse(text: &str) -> Result<topology::Topology, TopologyError> {
    topology::parse(text, FILE)
}

/// The error of `text`, which must fail with `kind`.
fn error(text: &str, kind: ErrorKind) -> String {
    match parse(text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            assert_eq!(e.kind(), kind, "{e}");
            assert!(e.problems().iter().all(|p| !p.message.is_empty()), "{e}");
            e.to_string()
        }
    }
}

/// `BASE` with `from` replaced by `to` (which must be in it).
fn edit(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from}");
    BASE.replacen(from, to, 1)
}

/// `line:column` of the first `needle` in `text`, 1-based.
fn at(text: &str, needle: &str) -> String {
    let offset = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in text"));
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    format!("{line}:{column}")
}

/// `message` holds `expected` (with a readable failure).
fn has(message: &str, expected: &str) {
    assert!(
        message.contains(expected),
        "expected {expected:?} in:\n{message}"
    );
}

#[test]
fn the_base_network_is_valid() {
    let t = parse(BASE).expect("valid");
    assert_eq!((t.points.len(), t.bodies.len(), t.lines.len()), (1, 1, 1));
}

// ---- syntax and type errors: file, line, column, key path ----

#[test]
fn a_type_error_names_file_line_column_and_key_path() {
    let text = format!("{BASE}\n[[line]]\nname = \"second\"\na = \"ship\"\nb = \"buoy\"\nlength = 5\nsegments = \"many\"\n");
    let msg = error(&text, ErrorKind::Syntax);
    let place = at(&text, "\"many\"");
    assert_eq!(
        msg,
        format!("{FILE}:{place}: line[1].segments: expected an integer, found a string \"many\"")
    );
    let msg = error(&edit("mass = 1000", "mass = true"), ErrorKind::Syntax);
    has(
        &msg,
        "body[0].mass: expected a number, found a boolean true",
    );
    let msg = error(
        &edit("position = [100, 0, 0]", "position = [100, 0]"),
        ErrorKind::Syntax,
    );
    has(
        &msg,
        "point[0].position: invalid length 2, expected an array of length 3",
    );
}

#[test]
fn an_unknown_key_is_an_error_naming_it() {
    let text = edit("segments = 4", "segmnts = 4");
    let msg = error(&text, ErrorKind::Syntax);
    has(
        &msg,
        &format!(
            "{FILE}:{}: line[0].segmnts: unknown field `segmnts`",
            at(&text, "segmnts")
        ),
    );
    let text = format!("{BASE}\n[orbit]\naltitude = 4e5\nalitude = 3\n");
    has(
        &error(&text, ErrorKind::Syntax),
        "orbit.alitude: unknown field `alitude`",
    );
    let text = format!("{BASE}\n[orbitt]\n");
    has(
        &error(&text, ErrorKind::Syntax),
        "orbitt: unknown field `orbitt`",
    );
    let text = edit(
        "position = [0, 0, 0]",
        "position = [0, 0, 0]\n[[body.attachment]]\nname = \"x\"\nofset = [0, 0, 0]",
    );
    has(
        &error(&text, ErrorKind::Syntax),
        "body[0].attachment[0].ofset: unknown field `ofset`",
    );
    let text = format!("{BASE}[line.reel]\nmin_lenght = 3\n");
    has(
        &error(&text, ErrorKind::Syntax),
        "line[0].reel.min_lenght: unknown field",
    );
}

#[test]
fn a_missing_key_names_its_table() {
    let text = edit("length = 100\n", "");
    let msg = error(&text, ErrorKind::Syntax);
    assert_eq!(
        msg,
        format!(
            "{FILE}:{}: line[0]: missing field `length`",
            at(&text, "[[line]]")
        )
    );
}

#[test]
fn an_unknown_choice_names_the_choices() {
    let msg = error(
        &format!("{BASE}\n[environment]\ngravity = \"flat\"\n"),
        ErrorKind::Syntax,
    );
    has(
        &msg,
        "environment.gravity: unknown variant `flat`, expected `central` or `uniform`",
    );
}

#[test]
fn numbers_that_are_not_finite_are_all_refused_with_their_keys() {
    let text = edit("mass = 10\n", "mass = nan\n")
        .replace("position = [100, 0, 0]", "position = [inf, 0, -inf]");
    let msg = error(&text, ErrorKind::Syntax);
    let lines: Vec<&str> = msg.lines().collect();
    assert_eq!(lines.len(), 3, "{msg}");
    assert_eq!(
        lines[0],
        format!(
            "{FILE}:{}: point[0].mass: nan is not a finite number",
            at(&text, "nan")
        )
    );
    has(lines[1], "point[0].position[0]: inf is not a finite number");
    has(
        lines[2],
        "point[0].position[2]: -inf is not a finite number",
    );
    // Too large for f64 is not finite either.
    has(
        &error(&edit("ea = 1e5", "ea = 1e999"), ErrorKind::Syntax),
        "material[0].ea: 1e999 is not a finite number",
    );
}

#[test]
fn toml_syntax_errors_have_their_place() {
    let text = edit("[[line]]", "[[line]");
    let msg = error(&text, ErrorKind::Syntax);
    assert!(msg.starts_with(&format!("{FILE}:16:")), "{msg}");
    let text = edit("mass = 1000", "mass = 1000\nmass = 2000");
    assert_eq!(
        error(&text, ErrorKind::Syntax),
        format!(
            "{FILE}:{}: duplicate key \"mass\"",
            at(&text, "mass = 2000")
        )
    );
    has(&error("a = [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1", ErrorKind::Syntax), FILE);
}

// ---- topology errors: the item by kind and name ----

#[test]
fn an_unknown_material_is_named_with_the_known_ones() {
    let text = edit("material = \"rope\"", "material = \"roap\"");
    let msg = error(&text, ErrorKind::Topology);
    assert_eq!(
        msg,
        format!(
            "{FILE}:{}: line \"tow\": unknown material \"roap\" (known materials: rope)",
            at(&text, "\"roap\"")
        )
    );
    let text = edit(
        "material = \"rope\"",
        "segment_materials = [\"rope\", \"rope\", \"wire\", \"rope\"]",
    );
    let msg = error(&text, ErrorKind::Topology);
    has(
        &msg,
        &format!(
            "{}: line \"tow\": unknown material \"wire\"",
            at(&text, "\"wire\"")
        ),
    );
}

#[test]
fn an_unknown_anchor_is_named_with_the_known_points_and_bodies() {
    let text = edit("b = \"buoy\"", "b = \"bouy\"");
    let msg = error(&text, ErrorKind::Topology);
    assert_eq!(msg, format!("{FILE}:{}: line \"tow\": end b: unknown anchor \"bouy\" (known points: buoy; bodies: ship)", at(&text, "\"bouy\"")));
}

#[test]
fn attachments_are_named_or_unknown() {
    let two = "position = [0, 0, 0]\n[[body.attachment]]\nname = \"bow\"\noffset = [0, 0, 0]\n[[body.attachment]]\nname = \"stern\"\noffset = [0, 0, 0]";
    let text = edit("position = [0, 0, 0]", two);
    has(&error(&text, ErrorKind::Topology), "line \"tow\": end a: body \"ship\" has 2 attachments; name one, as \"ship.bow\" (its attachments: bow, stern)");
    let text = text.replace("a = \"ship\"", "a = \"ship.keel\"");
    has(&error(&text, ErrorKind::Topology), "line \"tow\": end a: body \"ship\" has no attachment \"keel\" (its attachments: bow, stern)");
    assert!(parse(&text.replace("ship.keel", "ship.stern")).is_ok());
    // Without a list, the one attachment is "cm".
    assert!(parse(&edit("a = \"ship\"", "a = \"ship.cm\"")).is_ok());
    has(
        &error(
            &edit("a = \"ship\"", "a = \"ship.bow\""),
            ErrorKind::Topology,
        ),
        "has no attachment \"bow\" (its attachments: cm)",
    );
    has(
        &error(
            &edit("b = \"buoy\"", "b = \"buoy.top\""),
            ErrorKind::Topology,
        ),
        "end b: \"buoy.top\": point \"buoy\" has no attachments; write \"buoy\"",
    );
}

#[test]
fn duplicate_names_are_refused_within_a_kind_and_across_points_and_bodies() {
    let text = format!("{BASE}\n[[material]]\nname = \"rope\"\nea = 1\nlinear_density = 0\n");
    has(
        &error(&text, ErrorKind::Topology),
        "material \"rope\": duplicate name: material[0] has it too",
    );
    let text = format!("{BASE}\n[[line]]\nname = \"tow\"\nmaterial = \"rope\"\na = \"buoy\"\nb = \"ship\"\nlength = 1\nsegments = 1\n");
    let msg = error(&text, ErrorKind::Topology);
    has(
        &msg,
        &format!(
            "{}: line \"tow\": duplicate name: line[0] has it too",
            at(&text, "\"tow\"\nmaterial = \"rope\"\na = \"buoy\"")
        ),
    );
    let text = format!("{BASE}\n[[body]]\nname = \"buoy\"\nmass = 1\nposition = [1, 1, 1]\n");
    has(
        &error(&text, ErrorKind::Topology),
        "body \"buoy\": duplicate name: point[0] has it too (points and bodies share names",
    );
    let twice = "position = [0, 0, 0]\n[[body.attachment]]\nname = \"bow\"\noffset = [0, 0, 0]\n[[body.attachment]]\nname = \"bow\"\noffset = [0, 0, 0]";
    has(
        &error(&edit("position = [0, 0, 0]", twice), ErrorKind::Topology),
        "body \"ship\": attachment \"bow\": duplicate name: attachment 0 has it too",
    );
}

#[test]
fn names_are_identifiers() {
    let msg = error(
        &edit("name = \"buoy\"", "name = \"buoy 1\"").replace("b = \"buoy\"", "b = \"buoy 1\""),
        ErrorKind::Topology,
    );
    has(&msg, "point \"buoy 1\": name \"buoy 1\"; allowed: letters, digits and _, not starting with a digit, 1 to 64 characters");
    has(
        &error(&edit("name = \"tow\"", "name = \"\""), ErrorKind::Topology),
        "line \"\": name \"\"; allowed",
    );
}

#[test]
fn a_line_needs_two_different_ends() {
    let msg = error(&edit("b = \"buoy\"", "b = \"ship\""), ErrorKind::Topology);
    has(
        &msg,
        "line \"tow\": a and b are the same anchor \"ship\": a line joins two different ends",
    );
    // The body and its only attachment are the same anchor.
    has(
        &error(
            &edit("b = \"buoy\"", "b = \"ship.cm\""),
            ErrorKind::Topology,
        ),
        "the same anchor",
    );
}

#[test]
fn parts_not_connected_to_the_rest_are_listed() {
    let island = "\n[[point]]\nname = \"p1\"\nmass = 1\nposition = [0, 9, 0]\n[[point]]\nname = \"p2\"\nmass = 1\nposition = [0, 8, 0]\n[[line]]\nname = \"l12\"\nmaterial = \"rope\"\na = \"p1\"\nb = \"p2\"\nlength = 1\nsegments = 1\n[[body]]\nname = \"alone\"\nmass = 5\nposition = [9, 9, 9]\n";
    let text = format!("{BASE}{island}");
    let msg = error(&text, ErrorKind::Topology);
    let lines: Vec<&str> = msg.lines().collect();
    assert_eq!(lines.len(), 2, "{msg}");
    assert_eq!(
        lines[0],
        format!("{FILE}:{}: network: a part not connected to the rest: point \"p1\", point \"p2\", line \"l12\" (the largest part holds 2 of the 5 points and bodies)", at(&text, "[[point]]\nname = \"p1\""))
    );
    has(
        lines[1],
        "network: a part not connected to the rest: body \"alone\"",
    );
}

#[test]
fn lengths_and_segment_counts_have_ranges() {
    let msg = error(&edit("length = 100", "length = -3"), ErrorKind::Topology);
    assert_eq!(
        msg,
        format!("{FILE}:21:10: line \"tow\": length = -3 m; allowed: (0, 1e8] m")
    );
    has(
        &error(&edit("length = 100", "length = 0"), ErrorKind::Topology),
        "length = 0 m; allowed: (0, 1e8] m",
    );
    has(
        &error(&edit("length = 100", "length = 2e8"), ErrorKind::Topology),
        "length = 2e8 m; allowed: (0, 1e8] m",
    );
    has(
        &error(&edit("length = 100", "length = inf"), ErrorKind::Syntax),
        "net.toml:21:10: line[0].length: inf is not a finite number",
    );
    for n in ["0", "-1", "100001", "99999999999"] {
        let msg = error(
            &edit("segments = 4", &format!("segments = {n}")),
            ErrorKind::Topology,
        );
        assert_eq!(
            msg,
            format!("{FILE}:22:12: line \"tow\": segments = {n}; allowed: [1, 100000]")
        );
    }
}

#[test]
fn all_lines_together_have_at_most_a_million_segments() {
    let mut text = BASE.replace("segments = 4", "segments = 100000");
    for i in 0..10 {
        text.push_str(&format!("\n[[line]]\nname = \"more{i}\"\nmaterial = \"rope\"\na = \"ship\"\nb = \"buoy\"\nlength = 100\nsegments = 100000\n"));
    }
    let msg = error(&text, ErrorKind::Topology);
    assert_eq!(msg.lines().count(), 1, "{msg}");
    has(&msg, "line \"more9\": segments = 100000 brings the network past 1000000 segments; allowed: at most 1000000 in all lines together");
}

#[test]
fn segment_lengths_must_be_positive_one_per_segment_and_sum_to_the_length() {
    let lengths = |l: &str| {
        error(
            &edit(
                "segments = 4",
                &format!("segments = 4\nsegment_lengths = {l}"),
            ),
            ErrorKind::Topology,
        )
    };
    has(&lengths("[10, 20, 30, 30]"), "line \"tow\": segment_lengths sum to 90 m, not length = 100 m; allowed: the length to 1e-9 (relative)");
    has(
        &lengths("[10, 20, 70]"),
        "line \"tow\": segment_lengths has 3 entries; allowed: one per segment (4)",
    );
    has(
        &lengths("[50, 0, 20, 30]"),
        "line \"tow\": segment_lengths[1] = 0 m; allowed: (0, 1e8] m",
    );
    has(&lengths("[60, -10, 20, 30]"), "segment_lengths[1] = -10 m");
    // Within 1e-9 (relative) is the length.
    let text = edit(
        "segments = 4",
        "segments = 4\nsegment_lengths = [10, 20, 30, 40.00000001]",
    );
    assert_eq!(
        parse(&text).expect("valid").lines[0].segments[3].length,
        40.00000001
    );
}

#[test]
fn segment_materials_must_be_one_per_segment_and_alone() {
    let text = edit(
        "material = \"rope\"",
        "segment_materials = [\"rope\", \"rope\"]",
    );
    has(
        &error(&text, ErrorKind::Topology),
        "line \"tow\": segment_materials has 2 entries; allowed: one per segment (4)",
    );
    let text = edit(
        "material = \"rope\"",
        "material = \"rope\"\nsegment_materials = [\"rope\", \"rope\", \"rope\", \"rope\"]",
    );
    has(
        &error(&text, ErrorKind::Topology),
        "line \"tow\": material and segment_materials both given",
    );
}

#[test]
fn a_body_needs_a_positive_mass() {
    for m in ["0", "-5"] {
        let msg = error(
            &edit("mass = 1000", &format!("mass = {m}")),
            ErrorKind::Topology,
        );
        assert_eq!(
            msg,
            format!("{FILE}:8:8: body \"ship\": mass = {m} kg; allowed: (0, 1e12] kg")
        );
    }
}

#[test]
fn a_free_point_with_no_mass_and_no_line_is_refused() {
    let text = format!("{BASE}\n[[point]]\nname = \"ghost\"\nposition = [5, 5, 5]\n");
    let msg = error(&text, ErrorKind::Topology);
    has(
        &msg,
        &format!(
            "{}: point \"ghost\": a free point with no mass and no line",
            at(&text, "[[point]]\nname = \"ghost\"")
        ),
    );
    // A fixed point without a mass is no equation of motion: only its
    // being apart is reported.
    let msg = error(
        &text.replace("name = \"ghost\"", "name = \"ghost\"\nkind = \"fixed\""),
        ErrorKind::Topology,
    );
    assert_eq!(msg.lines().count(), 1, "{msg}");
    has(&msg, "a part not connected to the rest: point \"ghost\"");
}

#[test]
fn a_massless_junction_of_massless_cables_is_refused() {
    let massless = BASE
        .replace("linear_density = 0.01", "linear_density = 0")
        .replace("mass = 10\n", "")
        .replace("segments = 4", "segments = 1");
    let msg = error(&massless, ErrorKind::Topology);
    has(&msg, "point \"buoy\": a free point with no mass of its own, where only massless segments end (lines tow): its equation of motion is singular; give it a mass");
    // Its own mass, or a massive line, or being prescribed, lifts it.
    assert!(
        parse(&massless.replace("position = [100, 0, 0]", "position = [100, 0, 0]\nmass = 1"))
            .is_ok()
    );
    assert!(parse(&BASE.replace("mass = 10\n", "")).is_ok());
    assert!(
        parse(&massless.replace("name = \"buoy\"", "name = \"buoy\"\nkind = \"coupled\"")).is_ok()
    );
}

#[test]
fn massless_lines_of_several_segments_are_refused() {
    let text = edit("linear_density = 0.01", "linear_density = 0");
    has(
        &error(&text, ErrorKind::Topology),
        "line \"tow\": 3 of its 3 interior nodes have no mass (massless segments on both sides)",
    );
}

#[test]
fn negative_masses_densities_damping_diameters_and_drag_are_refused() {
    let cases = [
        (
            edit("mass = 10\n", "mass = -1\n"),
            "point \"buoy\": mass = -1 kg; allowed: [0, 1e12] kg",
        ),
        (
            edit("linear_density = 0.01", "linear_density = -0.01"),
            "material \"rope\": linear_density = -0.01 kg/m; allowed: [0, 10000] kg/m",
        ),
        (
            edit("ea = 1e5", "ea = 1e5\ndamping = -2"),
            "material \"rope\": damping = -2 N.s; allowed: [0, 1e13] N.s",
        ),
        (
            edit("ea = 1e5", "ea = 1e5\nka = -2"),
            "material \"rope\": ka = -2 N.s/m; allowed: [0, 1e13] N.s/m",
        ),
        (
            edit("ea = 1e5", "ea = 1e5\ndiameter = -1e-3"),
            "material \"rope\": diameter = -0.001 m; allowed: [0, 1] m",
        ),
        (
            edit("ea = 1e5", "ea = 1e5\ndrag_coefficient = -1"),
            "material \"rope\": drag_coefficient = -1; allowed: [0, 10]",
        ),
        (
            edit("mass = 10\n", "mass = 10\ndrag_area = -1\n"),
            "point \"buoy\": drag_area = -1 m2; allowed: [0, 1000000] m2",
        ),
        (
            edit("mass = 1000", "mass = 1000\ndrag_area = -1"),
            "body \"ship\": drag_area = -1 m2",
        ),
        (
            edit("segments = 4", "segments = 4\nlinear_density = -3"),
            "line \"tow\": linear_density = -3 kg/m",
        ),
        (
            edit("segments = 4", "segments = 4\nbreaking_tension = -3"),
            "line \"tow\": breaking_tension = -3 N; allowed: [0, 1e12] N",
        ),
    ];
    for (text, expected) in cases {
        has(&error(&text, ErrorKind::Topology), expected);
    }
}

#[test]
fn stiffness_must_be_positive_and_given_one_way() {
    has(
        &error(&edit("ea = 1e5", "ea = 0"), ErrorKind::Topology),
        "material \"rope\": ea = 0 N; allowed: (0, 1e13] N",
    );
    has(
        &error(&edit("ea = 1e5", "ke = -4"), ErrorKind::Topology),
        "material \"rope\": ke = -4 N/m; allowed: (0, 1e13] N/m",
    );
    has(
        &error(&edit("ea = 1e5", "ea = 1e5\nke = 1e3"), ErrorKind::Topology),
        "material \"rope\": both ea and ke: give the stiffness one way",
    );
    has(
        &error(
            &edit("ea = 1e5", "ea = 1e5\ndamping = 1\nka = 2"),
            ErrorKind::Topology,
        ),
        "material \"rope\": both damping and ka: give the damping one way",
    );
    has(
        &error(&edit("ea = 1e5\n", ""), ErrorKind::Topology),
        "material \"rope\": no stiffness: give ea (N) or ke (N/m)",
    );
    has(
        &error(&edit("linear_density = 0.01\n", ""), ErrorKind::Topology),
        "material \"rope\": no linear_density",
    );
    // A line without a material gives everything inline.
    let inline = edit("material = \"rope\"", "linear_density = 0.02");
    has(
        &error(&inline, ErrorKind::Topology),
        "line \"tow\": no stiffness: give ea (N) or ke (N/m) in the line or its material",
    );
    let t = parse(&inline.replace(
        "linear_density = 0.02",
        "linear_density = 0.02\nke = 2e3\nka = 5",
    ))
    .expect("valid");
    let s = t.lines[0].segments[0];
    assert_eq!(
        (s.ea, s.damping, s.linear_density, s.material),
        (2e5, 500.0, 0.02, None)
    );
    // ke L out of ea's range.
    let text = edit("ea = 1e5", "ke = 1e12");
    has(
        &error(&text, ErrorKind::Topology),
        "line \"tow\": ea = ke * length = 1e12 * 100 = 1e14 N; allowed: (0, 1e13] N",
    );
}

#[test]
fn inline_keys_override_the_material() {
    let text = edit(
        "segments = 4",
        "segments = 4\nea = 3e5\nka = 2\nbreaking_tension = 1e3",
    );
    let s = parse(&text).expect("valid").lines[0].segments[0];
    assert_eq!(
        (s.ea, s.damping, s.linear_density, s.breaking_tension),
        (3e5, 200.0, 0.01, 1e3)
    );
    // ke over a material's ea: the stiffness is one key.
    let s = parse(&edit("segments = 4", "segments = 4\nke = 10"))
        .expect("valid")
        .lines[0]
        .segments[0];
    assert_eq!(s.ea, 1000.0);
    has(
        &error(
            &edit("segments = 4", "segments = 4\nea = 1\nke = 1"),
            ErrorKind::Topology,
        ),
        "line \"tow\": both ea and ke",
    );
}

#[test]
fn the_low_tension_law_needs_kappa_and_only_it_takes_one() {
    has(
        &error(
            &edit("ea = 1e5", "ea = 1e5\nlaw = \"low-tension\""),
            ErrorKind::Topology,
        ),
        "material \"rope\": law = \"low-tension\" needs kappa > 0",
    );
    has(
        &error(
            &edit("ea = 1e5", "ea = 1e5\nkappa = 2"),
            ErrorKind::Topology,
        ),
        "material \"rope\": kappa = 2 N applies to law = \"low-tension\" only",
    );
    let t = parse(&edit(
        "ea = 1e5",
        "ea = 1e5\nlaw = \"low-tension\"\nkappa = 0.5",
    ))
    .expect("valid");
    assert_eq!(
        t.lines[0].segments[0].law,
        topology::Law::LowTension { kappa: 0.5 }
    );
}

#[test]
fn a_reel_sits_on_a_body_or_a_fixed_point() {
    let reel = |end: &str| format!("{BASE}[line.reel]\nend = \"{end}\"\n");
    has(&error(&reel("b"), ErrorKind::Topology), "line \"tow\": reel at end b: point \"buoy\" is free; a reel sits on a deployer: a body or a fixed point");
    let coupled = reel("b").replace("name = \"buoy\"", "name = \"buoy\"\nkind = \"coupled\"");
    has(
        &error(&coupled, ErrorKind::Topology),
        "point \"buoy\" is coupled",
    );
    assert!(parse(&reel("a")).is_ok());
    assert!(
        parse(&reel("b").replace("name = \"buoy\"", "name = \"buoy\"\nkind = \"fixed\"")).is_ok()
    );
}

#[test]
fn a_reel_stops_below_the_line_length() {
    let msg = error(
        &format!("{BASE}[line.reel]\nmin_length = 100\n"),
        ErrorKind::Topology,
    );
    has(
        &msg,
        "line \"tow\": reel.min_length = 100 m is not below length = 100 m; allowed: (0, length) m",
    );
    let msg = error(
        &format!("{BASE}[line.reel]\nmax_speed = 0\nsegment_length = 1e-3\n"),
        ErrorKind::Topology,
    );
    has(
        &msg,
        "line \"tow\": reel.max_speed = 0 m/s; allowed: (0, 1000000] m/s",
    );
    has(
        &msg,
        "reel.segment_length = 0.001 m is below 1e-3 of the initial segment length 25 m",
    );
}

#[test]
fn a_network_has_lines_and_something_to_join() {
    let msg = error("", ErrorKind::Topology);
    assert_eq!(
        msg,
        format!("{FILE}: network: no [[line]]: a network needs at least one line\n{FILE}: network: no [[point]] and no [[body]]: lines need something to join")
    );
    let only_lines = "[[line]]\nname = \"l\"\na = \"x\"\nb = \"y\"\nlength = 1\nsegments = 1\nea = 1\nlinear_density = 1\n";
    has(
        &error(only_lines, ErrorKind::Topology),
        "no [[point]] and no [[body]]",
    );
}

#[test]
fn rigid_bodies_need_a_physical_inertia() {
    let rigid = |inertia: &str| {
        edit(
            "mass = 1000",
            &format!("mass = 1000\nkind = \"rigid\"\n{inertia}"),
        )
    };
    has(
        &error(&rigid(""), ErrorKind::Topology),
        "body \"ship\": a rigid body needs its inertia (kg.m2)",
    );
    has(&error(&rigid("inertia = [1, 2]"), ErrorKind::Topology), "body \"ship\": inertia has 2 entries; allowed: [xx, yy, zz] or [xx, yy, zz, xy, xz, yz] (kg.m2)");
    has(&error(&rigid("inertia = [100, 100, 300]"), ErrorKind::Topology), "body \"ship\": inertia = [100, 100, 300, 0, 0, 0] kg.m2 has principal moments 100, 100, 300: the largest exceeds the sum of the other two");
    has(
        &error(
            &rigid("inertia = [100, 100, 100, 150, 0, 0]"),
            ErrorKind::Topology,
        ),
        "is not positive definite (principal moments -50, 100, 250)",
    );
    has(
        &error(&rigid("inertia = [0, 100, 100]"), ErrorKind::Topology),
        "body \"ship\": inertia[0] = 0 kg.m2; allowed: (0, 1e15] kg.m2",
    );
    assert!(parse(&rigid("inertia = [100, 100, 150, 10, -5, 3]")).is_ok());
    // Attitude keys belong to rigid bodies.
    has(&error(&edit("mass = 1000", "mass = 1000\ninertia = [1, 1, 1]"), ErrorKind::Topology), "body \"ship\": inertia applies to a rigid body only (kind = \"rigid\"); this is a point body");
    has(
        &error(
            &edit("mass = 1000", "mass = 1000\nangular_velocity = [0, 0, 1]"),
            ErrorKind::Topology,
        ),
        "angular_velocity applies to a rigid body only",
    );
}

#[test]
fn attitudes_are_unit_quaternions_normalised_within_1e_6() {
    let rigid = |q: &str| {
        edit(
            "mass = 1000",
            &format!("mass = 1000\nkind = \"rigid\"\ninertia = [1, 1, 1]\nattitude = {q}"),
        )
    };
    has(&error(&rigid("[0.5, 0, 0, 0]"), ErrorKind::Topology), "body \"ship\": attitude has norm 0.5; allowed: a unit quaternion [w, x, y, z] (norm within 1e-6 of 1)");
    let t = parse(&rigid("[0, 0, 0, 1.0000005]")).expect("valid");
    let topology::BodyKind::Rigid(r) = t.bodies[0].kind else {
        panic!("rigid")
    };
    assert_eq!(r.attitude, [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn a_point_bodys_attachments_are_at_its_centre() {
    let text = edit(
        "position = [0, 0, 0]",
        "position = [0, 0, 0]\n[[body.attachment]]\nname = \"bow\"\noffset = [1, 0, 0]",
    );
    let msg = error(&text, ErrorKind::Topology);
    has(&msg, &format!("{}: body \"ship\": attachment \"bow\": offset = [1, 0, 0] m on a point body; allowed: [0, 0, 0]", at(&text, "[1, 0, 0]")));
    let rigid = text.replace(
        "mass = 1000",
        "mass = 1000\nkind = \"rigid\"\ninertia = [1, 1, 1]",
    );
    assert!(parse(&rigid).is_ok());
    has(
        &error(
            &rigid.replace("[1, 0, 0]", "[2e4, 0, 0]"),
            ErrorKind::Topology,
        ),
        "attachment \"bow\": offset[0] = 20000 m; allowed: [-10000, 10000] m",
    );
}

#[test]
fn a_fixed_point_does_not_move() {
    let text = edit(
        "mass = 10\n",
        "mass = 10\nkind = \"fixed\"\nvelocity = [0, 1, 0]\n",
    );
    has(&error(&text, ErrorKind::Topology), "point \"buoy\": a fixed point stays where it is: its velocity must be [0, 0, 0] or left out");
}

#[test]
fn positions_and_velocities_have_ranges() {
    has(
        &error(
            &edit("position = [100, 0, 0]", "position = [100, 2e9, 0]"),
            ErrorKind::Topology,
        ),
        "point \"buoy\": position[1] = 2e9 m; allowed: [-1e9, 1e9] m",
    );
    has(
        &error(
            &edit("mass = 1000", "mass = 1000\nvelocity = [0, 0, -2e6]"),
            ErrorKind::Topology,
        ),
        "body \"ship\": velocity[2] = -2000000 m/s; allowed: [-1000000, 1000000] m/s",
    );
}

#[test]
fn sections_have_the_tether_fmus_ranges() {
    let with = |section: &str| format!("{BASE}\n{section}\n");
    let cases = [
        (
            "[orbit]\neccentricity = 1",
            "[orbit]: eccentricity = 1; allowed: [0, 1)",
        ),
        (
            "[orbit]\naltitude = 0",
            "[orbit]: altitude = 0 m; allowed: (0, 1e9] m",
        ),
        (
            "[orbit]\ninclination = 4",
            "[orbit]: inclination = 4 rad; allowed: [0, 3.141592653589793] rad",
        ),
        (
            "[environment]\nmu = -1",
            "[environment]: mu = -1 m3/s2; allowed: (0, 1e22] m3/s2",
        ),
        (
            "[environment]\nj2 = 0.2",
            "[environment]: j2 = 0.2; allowed: [-0.1, 0.1]",
        ),
        (
            "[environment]\ng = -9.8",
            "[environment]: g = -9.8 m/s2; allowed: [0, 1000] m/s2",
        ),
        (
            "[solver]\nrel_tol = 0.1",
            "[solver]: rel_tol = 0.1; allowed: [1e-12, 0.01]",
        ),
        (
            "[solver]\nmax_steps = -1",
            "[solver]: max_steps = -1; allowed: [0, 1e9]",
        ),
        (
            "[outputs]\ntension_profile_points = 1",
            "[outputs]: tension_profile_points = 1; allowed: 0 (none) or [2, 1001]",
        ),
        ("version = 2", "network: version = 2; allowed: 1"),
    ];
    for (section, expected) in cases {
        let text = if section.starts_with("version") {
            format!("{section}\n{BASE}")
        } else {
            with(section)
        };
        let msg = error(&text, ErrorKind::Topology);
        has(&msg, expected);
        let place = at(&text, section.lines().last().expect("key"));
        let value = place.split(':').next().expect("line");
        assert!(msg.starts_with(&format!("{FILE}:{value}:")), "{msg}");
    }
}

#[test]
fn every_problem_is_reported_one_per_line() {
    let text = edit("mass = 1000", "mass = 0")
        .replace("b = \"buoy\"", "b = \"nowhere\"")
        .replace("ea = 1e5", "ea = -1");
    let e = parse(&text).expect_err("three problems");
    assert_eq!(e.problems().len(), 3, "{e}");
    let msg = e.to_string();
    assert_eq!(msg.lines().count(), 3);
    assert!(msg.lines().all(|l| l.starts_with("net.toml:")), "{msg}");
    // The unknown anchor leaves the buoy apart, but that follows from it
    // and is not reported as well.
    assert!(!msg.contains("not connected"), "{msg}");
}

#[test]
fn load_reports_unreadable_files() {
    let missing = std::path::Path::new("/nonexistent/network.toml");
    let e = topology::load(missing).expect_err("missing");
    assert_eq!(e.kind(), ErrorKind::Io);
    assert!(
        e.to_string()
            .starts_with("/nonexistent/network.toml: cannot open:"),
        "{e}"
    );
    let path = std::env::temp_dir().join(format!("topology-not-utf8-{}.toml", std::process::id()));
    std::fs::write(&path, b"name = \"\xff\"\n").expect("temp file");
    let e = topology::load(&path).expect_err("not UTF-8");
    let _ = std::fs::remove_file(&path);
    assert_eq!(e.kind(), ErrorKind::Io);
    assert!(
        e.to_string()
            .ends_with("not UTF-8 text: invalid byte at offset 8"),
        "{e}"
    );
}
