//! Every example network (examples/networks) loads, with the expected
//! counts, masses and resolved values.

use std::path::PathBuf;
use topology::{Anchor, BodyKind, Gravity, Law, PointKind, Topology};

fn examples() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/networks")
}

fn example(name: &str) -> Topology {
    match topology::load(&examples().join(name)) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

/// (points, bodies, lines, segments) of a network.
fn counts(t: &Topology) -> (usize, usize, usize, usize) {
    (
        t.points.len(),
        t.bodies.len(),
        t.lines.len(),
        t.segment_count(),
    )
}

#[test]
fn every_file_in_the_examples_folder_loads() {
    let mut loaded = 0;
    for entry in std::fs::read_dir(examples()).expect("examples/networks") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "toml") {
            if let Err(e) = topology::load(&path) {
                panic!("{e}");
            }
            loaded += 1;
        }
    }
    assert_eq!(loaded, 8);
}

/// Seed 002 (docs/physics.md section 6): 21 points 10 km apart on the
/// local vertical, 20 one-segment massless cables with Ke and Ka. The
/// end points carry the seed's "end masses 10 000 kg each", the cables
/// nothing: 2 x 10 000 + 19 x node mass.
fn seed002(file: &str, node_mass: f64, ke: f64, ka: f64) {
    let t = example(file);
    assert_eq!(counts(&t), (21, 0, 20, 20));
    assert_eq!(t.materials.len(), 1);
    assert!(close(t.total_mass(), 2.0 * 10_000.0 + 19.0 * node_mass));
    for (i, p) in t.points.iter().enumerate() {
        let end = i == 0 || i == 20;
        assert_eq!(p.mass, if end { 10_000.0 } else { node_mass }, "{}", p.name);
        assert_eq!(p.kind, PointKind::Free);
        assert_eq!(p.position, [-100e3 + 10e3 * i as f64, 0.0, 0.0]);
        assert_eq!(p.velocity, [0.0; 3]);
    }
    for (i, l) in t.lines.iter().enumerate() {
        assert_eq!(l.a, Anchor::Point(topology::PointId::new(i)));
        assert_eq!(l.b, Anchor::Point(topology::PointId::new(i + 1)));
        let [s] = l.segments.as_slice() else {
            panic!("one segment")
        };
        // EA = Ke l, c = Ka l (section 6's mapping), l = 10 km.
        assert!(
            close(s.ea, ke * 10e3) && close(s.damping, ka * 10e3),
            "{s:?}"
        );
        assert_eq!(
            (s.linear_density, s.length, s.law),
            (0.0, 10e3, Law::Bilinear)
        );
        assert!(l.reel.is_none() && !l.reversed);
    }
    assert_eq!(t.orbit.altitude, 450e3);
    let e = t.environment;
    assert_eq!(
        (e.gravity, e.mu, e.planet_radius, e.j2),
        (Gravity::Central, 3.98e14, 6.371e6, 0.0)
    );
}

#[test]
fn seed002_kevlar_has_21_points_20_cables_and_39_000_kg() {
    seed002("seed002_kevlar.toml", 1000.0, 10e3, 20.0);
    assert_eq!(example("seed002_kevlar.toml").total_mass(), 39_000.0);
}

#[test]
fn seed002_steel_has_21_points_20_cables_and_27_600_kg() {
    seed002("seed002_steel.toml", 400.0, 20e3, 2.0);
    assert_eq!(example("seed002_steel.toml").total_mass(), 27_600.0);
}

#[test]
fn chain3_joins_three_satellites_through_the_middle_ones_attachments() {
    let t = example("chain3.toml");
    assert_eq!(counts(&t), (0, 3, 2, 20));
    assert!(close(t.total_mass(), 3000.0 + 2.0 * 10e3 * 5e-3));
    let middle = t.body_id("middle").expect("middle");
    let names: Vec<String> = t.lines.iter().map(|l| t.anchor_name(l.a)).collect();
    assert_eq!(names, ["middle.up", "middle.down"]);
    assert_eq!(
        t.lines[0].a,
        Anchor::Body {
            body: middle,
            attachment: 0
        }
    );
    assert!(matches!(t.bodies[middle.index()].kind, BodyKind::Rigid(_)));
    // A point body without attachments has the implicit one at its centre.
    let upper = &t.bodies[t.body_id("upper").expect("upper").index()];
    assert_eq!(
        (upper.attachments.len(), upper.attachments[0].name.as_str()),
        (1, "cm")
    );
}

#[test]
fn hub_spoke_tips_start_with_the_spin_velocity() {
    let t = example("hub_spoke.toml");
    assert_eq!(counts(&t), (4, 1, 4, 20));
    assert!(close(t.total_mass(), 1000.0 + 40.0 + 4.0 * 100.0 * 2e-3));
    let BodyKind::Rigid(hub) = t.bodies[0].kind else {
        panic!("rigid hub")
    };
    let w = hub.angular_velocity[2];
    for p in &t.points {
        // v = w x r about z, |r| = 102 m.
        let [x, y, _] = p.position;
        let [vx, vy, vz] = p.velocity;
        assert!(
            close(vx, -w * y) && close(vy, w * x) && vz == 0.0,
            "{}",
            p.name
        );
    }
    assert!(t.lines.iter().all(|l| matches!(l.a, Anchor::Body { .. })));
}

#[test]
fn triangle_is_a_closed_loop_of_three_bodies_spinning() {
    let t = example("triangle.toml");
    assert_eq!(counts(&t), (0, 3, 3, 30));
    let position = |a: Anchor| match a {
        Anchor::Body { body, .. } => t.bodies[body.index()].position,
        Anchor::Point(p) => t.points[p.index()].position,
    };
    for l in &t.lines {
        let (p, q) = (position(l.a), position(l.b));
        let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
        assert!((d - l.length).abs() < 1e-9, "{}: {d}", l.name);
    }
    for b in &t.bodies {
        let ends = t.lines.iter().filter(|l| {
            [l.a, l.b].iter().any(
                |a| matches!(a, Anchor::Body { body, .. } if t.bodies[body.index()].name == b.name),
            )
        });
        assert_eq!(ends.count(), 2, "{}", b.name);
        let [x, y, _] = b.position;
        let [vx, vy, _] = b.velocity;
        assert!(close(vx, -0.01 * y) && close(vy, 0.01 * x), "{}", b.name);
    }
}

#[test]
fn bridle_meets_at_a_massless_free_junction() {
    let t = example("bridle.toml");
    assert_eq!(counts(&t), (1, 2, 3, 24));
    let apex = t.point_id("apex").expect("apex");
    assert_eq!(t.points[apex.index()].mass, 0.0);
    let at_apex = t
        .lines
        .iter()
        .filter(|l| l.a == Anchor::Point(apex) || l.b == Anchor::Point(apex));
    assert_eq!(at_apex.count(), 3);
    let legs: Vec<String> = t.lines[..2].iter().map(|l| t.anchor_name(l.a)).collect();
    assert_eq!(legs, ["payload.port", "payload.starboard"]);
}

#[test]
fn tapered_line_has_one_material_per_segment_and_a_reel_at_the_station() {
    let t = example("tapered.toml");
    assert_eq!(counts(&t), (0, 2, 1, 8));
    let line = &t.lines[0];
    let materials: Vec<usize> = line
        .segments
        .iter()
        .map(|s| s.material.expect("material").index())
        .collect();
    assert_eq!(materials, [0, 0, 1, 1, 1, 2, 2, 2]);
    let lengths: Vec<f64> = line.segments.iter().map(|s| s.length).collect();
    assert_eq!(
        lengths,
        [1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3000.0, 3500.0, 3500.0]
    );
    assert!(
        line.segments.windows(2).all(|w| w[0].ea >= w[1].ea),
        "thicker near the top"
    );
    let reel = line.reel.expect("reel");
    assert!(!line.reversed && reel.min_length == 100.0 && reel.max_speed == 25.0);
    assert_eq!(t.anchor_name(line.a), "station.deployer");
    assert!(close(
        t.total_mass(),
        100_500.0 + 2500.0 * 1.025e-2 + 7500.0 * 4.56e-3 + 10_000.0 * 1.14e-3
    ));
}

#[test]
fn star3_uniform_hangs_a_ring_from_three_fixed_points() {
    let t = example("star3_uniform.toml");
    assert_eq!(counts(&t), (4, 0, 3, 30));
    assert_eq!(t.environment.gravity, Gravity::Uniform);
    let fixed = t
        .points
        .iter()
        .filter(|p| p.kind == PointKind::Fixed)
        .count();
    assert_eq!(fixed, 3);
    let ring = t.point_id("ring").expect("ring");
    assert!(t.lines.iter().all(|l| l.b == Anchor::Point(ring)));
    assert!(t.outputs.segment_elongation && t.outputs.tension_profile_points == 11);
    assert_eq!(t.lines[0].segments[0].breaking_tension, 2.5e4);
    assert!(close(t.total_mass(), 20.0 + 3.0 * 95.0 * 0.22));
}

#[test]
fn defaults_are_the_tether_fmus() {
    let t = example("chain3.toml");
    let e = t.environment;
    assert_eq!(
        (e.mu, e.planet_radius, e.j2, e.rotation_rate),
        (3.986004418e14, 6378137.0, 1.08262668e-3, 7.2921159e-5)
    );
    assert_eq!(
        (e.g, e.atmosphere, e.b0, e.tilt, e.tilt_longitude),
        (9.80665, false, 3.12e-5, 0.0, 0.0)
    );
    assert_eq!((t.orbit.eccentricity, t.orbit.raan), (0.0, 0.0));
    let s = t.solver;
    assert_eq!(
        (s.method, s.rel_tol, s.max_steps),
        (topology::Method::Implicit, 1e-6, 0)
    );
    let seg = t.lines[0].segments[0];
    assert_eq!((seg.drag_coefficient, seg.breaking_tension), (2.2, 0.0));
    assert_eq!(example("seed002_kevlar.toml").orbit.inclination, 0.497419);
}

#[test]
fn the_complete_example_of_the_format_page_loads() {
    let page = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/network-file.md"),
    )
    .expect("docs/network-file.md");
    let start = page.find("```toml\n").expect("a TOML example") + "```toml\n".len();
    let text = &page[start..];
    let text = &text[..text.find("```").expect("its end")];
    let t = topology::parse(text, "network-file.md").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(counts(&t), (2, 2, 3, 22));
    assert_eq!(
        t.points[t.point_id("arm_tip").expect("arm_tip").index()].kind,
        PointKind::Coupled
    );
    let leash = &t.lines[t.line_id("leash").expect("leash").index()];
    // ke L and ka L with L = 1 m; ka replaced inline.
    let s = leash.segments[0];
    assert_eq!(
        (s.ea, s.damping, s.law),
        (50.0, 2.0, Law::LowTension { kappa: 0.01 })
    );
    assert!(t.lines[0].reel.is_some());
}
