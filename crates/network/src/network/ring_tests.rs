//! A ring against the same masses joined as a star: five tips spinning in
//! free space, joined either by five spokes to a hub or by five lines to
//! their neighbours (a cycle, which the layout breaks at one point of the
//! border). With the ring's lines chosen as below, both hold the tips at
//! the same radius and breathe at the same frequency, so the two networks
//! must move their tips alike.

use super::*;
use tether_model::solver::Method;

const TIPS: usize = 5;
const TIP_MASS: f64 = 100.0;
/// A spoke's stiffness EA / L (N/m) and unstretched length (m).
const K: f64 = 1000.0;
const L: f64 = 100.0;
const SPIN: f64 = 1.0;

/// `2 sin(pi / N)`: a ring side over the radius.
fn chord() -> f64 {
    2.0 * libm::sin(std::f64::consts::PI / TIPS as f64)
}

/// The tips at radius `r` (m) turning at [`SPIN`], moving outward at
/// `radial` (m/s), joined as a star (massless spokes of stiffness K and
/// length L to a free 50 kg hub) or as a ring (massless sides of
/// unstretched length `chord L`, EA `K L / chord`).
///
/// Why they agree: a tip of the star feels `-K (r - L)` radially; a tip
/// of the ring feels its two sides' tensions `T = (K / chord^2)(chord r -
/// chord L)`, whose radial sum is `-chord T = -K (r - L)`: the same force
/// at every radius, so the same steady radius and the same symmetric
/// motion.
fn formation(ring: bool, r: f64, radial: f64) -> Topology {
    let mut text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"spoke\"\nea = {:e}\ndamping = 0.0\nlinear_density = 0.0\n\
         [[material]]\nname = \"side\"\nea = {:e}\ndamping = 0.0\nlinear_density = 0.0\n",
        K * L,
        K * L / chord()
    );
    if !ring {
        text += "[[point]]\nname = \"hub\"\nmass = 50.0\nposition = [0.0, 0.0, 0.0]\n";
    }
    for i in 0..TIPS {
        let th = 2.0 * std::f64::consts::PI * i as f64 / TIPS as f64;
        let (s, c) = (libm::sin(th), libm::cos(th));
        text += &format!(
            "[[point]]\nname = \"tip{i}\"\nmass = {TIP_MASS:e}\nposition = [{:e}, {:e}, 0.0]\n\
             velocity = [{:e}, {:e}, 0.0]\n",
            r * c,
            r * s,
            radial * c - SPIN * r * s,
            radial * s + SPIN * r * c
        );
        let (a, b, material, length) = if ring {
            (
                format!("tip{i}"),
                format!("tip{}", (i + 1) % TIPS),
                "side",
                chord() * L,
            )
        } else {
            ("hub".to_string(), format!("tip{i}"), "spoke", L)
        };
        text += &format!(
            "[[line]]\nname = \"l{i}\"\nmaterial = \"{material}\"\na = \"{a}\"\nb = \"{b}\"\n\
             length = {length:e}\nsegments = 1\n"
        );
    }
    topology::parse(&text, "formation.toml").expect("a valid network")
}

#[test]
fn a_ring_moves_its_tips_as_the_star_of_the_same_masses() {
    // Steady radius k (r - L) = m w^2 r, then a kick of 1 m/s outward:
    // the tips breathe at sqrt(K/m + 3 w^2) about it.
    let r = K * L / (K - TIP_MASS * SPIN * SPIN);
    let runs = [false, true].map(|ring| {
        let t = formation(ring, r, 1.0);
        let net = Network::new(&t).expect("a formation in free space");
        let tips: Vec<usize> = (0..TIPS)
            .map(|i| {
                let id = t.point_id(&format!("tip{i}")).unwrap();
                net.layout().point(id).unwrap()
            })
            .collect();
        let (q, p) = net.initial_state(&t);
        (Run::new(net, q, p, Method::Implicit, 1e-10), tips)
    });
    let [(mut star, star_tips), (mut ring, ring_tips)] = runs;
    assert_eq!(ring.network.pattern().n_border(), 1, "one point per cycle");
    let (mut worst_position, mut worst_tension): (f64, f64) = (0.0, 0.0);
    for k in 1..=200 {
        let time = 0.1 * k as f64;
        star.advance(time).expect("the star runs");
        ring.advance(time).expect("the ring runs");
        for (&a, &b) in star_tips.iter().zip(&ring_tips) {
            worst_position = worst_position.max((star.q[a] - ring.q[b]).norm() / r);
        }
        let tension = |run: &Run, s: usize| {
            let seg = &run.network.segments()[s];
            run.network.segment_force(seg, &run.q, &run.p).tension
        };
        for s in 0..TIPS {
            let spoke = tension(&star, s);
            worst_tension = worst_tension.max((chord() * tension(&ring, s) - spoke).abs() / spoke);
        }
    }
    eprintln!(
        "ring against star over 20 s: tips agree to {worst_position:.2e} of r, \
         chord x ring tension = spoke tension to {worst_tension:.2e}"
    );
    // Bound 1e-7 on the positions: both runs are exact models of the same
    // motion, each integrated at 1e-10 over 20 s (three breathing periods
    // of 2.1 s each per 6.3 s turn); their errors are below 1e-10 per
    // step over about a thousand steps. The tensions, EA times strains of
    // 0.11, are as accurate relative to their size: 1e-6.
    assert!(worst_position < 1e-7, "{worst_position:.2e}");
    assert!(worst_tension < 1e-6, "{worst_tension:.2e}");
}
