//! The Tether as the one-line case of a network: seed 002's Kevlar 49
//! configuration (a 200 km tether of 20 segments of 10 km at 450 km,
//! released unstretched, 5000 s) run by the Tether's model and by the
//! network model on the same lumped masses, one line of single-segment
//! cables between 21 points. The two are the same equations (a chain of
//! point masses, each segment on the same tension law, central gravity
//! with the reference following the centre of mass), integrated by the
//! same SDIRK4 through the same driver, with error norms of the same
//! scales; they must agree to the tolerance.

use tether_model::model::{End, Params, Simulation};
use tether_model::solver::Method;
use tether_network::network::{Network, Run};

const SEGMENTS: usize = 20;
const L_SEG: f64 = 10e3;
const END_MASS: f64 = 10_000.0;
/// Seed 002's Kevlar: node mass 1000 kg, Ke 10 kN/m, Ka 20 N s/m.
const NODE_MASS: f64 = 1000.0;
const KE: f64 = 10e3;
const KA: f64 = 20.0;

/// The network file: points p0 (bottom) to p20 (top) on the local
/// vertical 10 km apart, each with the lumped mass the Tether gives its
/// node (an end body plus half a segment at the ends), joined by
/// massless cables of Ke and Ka.
fn network_file() -> String {
    let mut text = String::from(
        "version = 1\n[orbit]\naltitude = 450e3\n\
         [environment]\nmu = 3.98e14\nplanet_radius = 6.371e6\nj2 = 0.0\n\
         [[material]]\nname = \"kevlar49\"\nke = 1e4\nka = 20.0\nlinear_density = 0.0\n",
    );
    for i in 0..=SEGMENTS {
        let mass = if i == 0 || i == SEGMENTS {
            END_MASS + 0.5 * NODE_MASS
        } else {
            NODE_MASS
        };
        let x = (i as f64 - 0.5 * SEGMENTS as f64) * L_SEG;
        text +=
            &format!("[[point]]\nname = \"p{i}\"\nmass = {mass:e}\nposition = [{x:e}, 0.0, 0.0]\n");
    }
    for i in 1..=SEGMENTS {
        text += &format!(
            "[[line]]\nname = \"s{i}\"\nmaterial = \"kevlar49\"\na = \"p{}\"\nb = \"p{i}\"\n\
             length = 1e4\nsegments = 1\n",
            i - 1
        );
    }
    text
}

/// The same system as the Tether's parameters (seed 002's mapping: linear
/// density = node mass / l, EA = Ke l, c = Ka l).
fn tether_params() -> Params {
    Params::default().with(|p| {
        let phys = &mut p.physics;
        phys.planet.mu = 3.98e14;
        phys.planet.radius = 6.371e6;
        phys.planet.j2 = 0.0;
        phys.orbit.altitude = 450e3;
        phys.ends[End::A].mass = END_MASS;
        phys.ends[End::B].mass = END_MASS;
        phys.tether.length = SEGMENTS as f64 * L_SEG;
        phys.tether.segments = SEGMENTS as i32;
        phys.tether.linear_density = NODE_MASS / L_SEG;
        phys.tether.material.ea = KE * L_SEG;
        phys.tether.material.damping = KA * L_SEG;
        phys.initial.equilibrium_stretch = false;
    })
}

#[test]
fn seed_002_as_a_network_runs_as_the_tether() {
    let rtol = 1e-9;
    let mut tether = Simulation::new(&tether_params(), 0.0, 0.0, rtol).expect("the Tether");
    let text = network_file();
    let topology = topology::parse(&text, "seed002_as_points.toml").expect("a valid file");
    let net = Network::new(&topology).expect("a network in orbit");
    let (q, p) = net.initial_state(&topology);
    let mut run = Run::new(net, q, p, Method::Implicit, rtol);
    let (mut worst_total, mut worst_strain) = (0.0f64, 0.0f64);
    let (mut largest, mut max_strain) = (0.0f64, 0.0f64);
    for k in 1..=500 {
        let t = 10.0 * k as f64;
        tether.advance(t).expect("the Tether runs");
        run.advance(t).expect("the network runs");
        let forces: Vec<_> = run
            .network
            .segments()
            .iter()
            .map(|s| run.network.segment_force(s, &run.q, &run.p))
            .collect();
        let total: f64 = forces.iter().map(|f| f.length - L_SEG).sum();
        let strain = forces.iter().map(|f| f.strain).fold(f64::MIN, f64::max);
        let out = tether.outputs();
        worst_total = worst_total.max((total - out.elongation).abs());
        worst_strain = worst_strain.max((strain - out.strain_max).abs());
        largest = largest.max(out.elongation.abs());
        max_strain = max_strain.max(out.strain_max);
    }
    eprintln!(
        "seed 002 Kevlar, network against Tether over 5000 s: total elongation to \
         {worst_total:.2e} m of {largest:.3} m, largest strain to {worst_strain:.2e} of \
         {max_strain:.3e} \
         (network {} steps, Tether {} steps)",
        run.stats().steps,
        tether.stats().steps
    );
    // Bound 1e-5 of the largest elongation and strain: each run holds its segments'
    // lengths to about rtol (1e-9) of their stretch per step; over the
    // few thousand steps of 5000 s, summed without cancellation, a few
    // 1e-6. The two differ only in their step sequences.
    assert!(worst_total < 1e-5 * largest, "{worst_total:.2e}");
    assert!(worst_strain < 1e-5 * max_strain, "{worst_strain:.2e}");
}
