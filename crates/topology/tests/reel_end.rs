//! A reel at the file's end b is moved to the line's end A: the anchors
//! swap, the per-segment lists reverse, and `reversed` records it.

use topology::{Anchor, ReelMode};

const NETWORK: &str = r#"
[[material]]
name = "thick"
ea = 4e5
linear_density = 0.02

[[material]]
name = "thin"
ea = 1e5
linear_density = 0.005

[[point]]
name = "tip"
mass = 50
position = [0, 0, -1000]

[[body]]
name = "deployer"
mass = 1e4
position = [0, 0, 0]

[[line]]
name = "tether"
a = "tip"
b = "deployer"
length = 1000
segments = 3
segment_materials = ["thin", "thin", "thick"]
segment_lengths = [500, 300, 200]

[line.reel]
end = "b"
mode = "tension"
tension = 12.5
"#;

#[test]
fn a_reel_at_b_is_normalised_to_a_with_reversed_lists() {
    let t = topology::parse(NETWORK, "reel.toml").expect("valid");
    let line = &t.lines[0];
    let (tip, deployer) = (
        t.point_id("tip").expect("tip"),
        t.body_id("deployer").expect("deployer"),
    );
    assert!(line.reversed);
    assert_eq!(
        line.a,
        Anchor::Body {
            body: deployer,
            attachment: 0
        }
    );
    assert_eq!(line.b, Anchor::Point(tip));
    let lengths: Vec<f64> = line.segments.iter().map(|s| s.length).collect();
    assert_eq!(lengths, [200.0, 300.0, 500.0]);
    let materials: Vec<&str> = line
        .segments
        .iter()
        .map(|s| {
            t.materials[s.material.expect("material").index()]
                .name
                .as_str()
        })
        .collect();
    assert_eq!(materials, ["thick", "thin", "thin"]);
    assert_eq!(line.segments[0].ea, 4e5);
    let reel = line.reel.expect("reel");
    assert_eq!(
        (reel.mode, reel.tension, reel.min_length, reel.inertia),
        (ReelMode::Tension, 12.5, 10.0, 10.0)
    );
    assert_eq!(
        (
            reel.max_speed,
            reel.max_acceleration,
            reel.rate,
            reel.segment_length
        ),
        (25.0, 5.0, 0.0, 0.0)
    );
    assert_eq!(line.length, 1000.0);
}

#[test]
fn a_reel_at_a_and_no_reel_leave_the_line_as_written() {
    let at_a = NETWORK
        .replace(
            "a = \"tip\"\nb = \"deployer\"",
            "a = \"deployer\"\nb = \"tip\"",
        )
        .replace("end = \"b\"", "end = \"a\"");
    let t = topology::parse(&at_a, "reel.toml").expect("valid");
    assert!(!t.lines[0].reversed);
    assert_eq!(t.lines[0].segments[0].length, 500.0);
    let none = NETWORK
        .split("[line.reel]")
        .next()
        .expect("before the reel");
    let t = topology::parse(none, "reel.toml").expect("valid");
    assert!(!t.lines[0].reversed && t.lines[0].reel.is_none());
    assert_eq!(t.lines[0].a, Anchor::Point(t.point_id("tip").expect("tip")));
}
