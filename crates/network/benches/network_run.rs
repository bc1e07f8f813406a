//! `cargo bench -p tether-network --bench network_run`: whole runs of a
//! network by the implicit integrator, printed as a table (one run each,
//! best of three; the ratios between rows are what to read on a noisy
//! machine).
//!
//! Spinning lines in free space (`spin`: one line between two tips, or
//! several from a hub to tips), for 10 s at relative tolerance 1e-6. Issue 25's targets for whole runs: three
//! lines of 1000 segments at most 3.5x one line of 1000; the cost's slope
//! against the total segment count, from 100 to 10 000, at most 1.15.

// Timing code, not model code: the platform's logarithm is fine here.
#![allow(clippy::disallowed_methods)]

use std::time::Instant;
use tether_model::solver::Method;
use tether_network::network::{Network, Run};

/// `lines` lines of 100 m (EA 1e5 N, 0.05 kg/m, damping 1e3 N s) of
/// `segments` segments each, spinning at 1 rad/s in free space at the
/// stretch a massless line would hold steadily: one line between two tips
/// of 100 kg (a dumbbell, radius 52.63 m), or several from a hub of 50 kg
/// to tips of 100 kg (a star, radius 111.1 m).
fn spin(lines: usize, segments: usize) -> topology::Topology {
    let mut text = String::from(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"spoke\"\nea = 1e5\ndamping = 1e3\nlinear_density = 0.05\n",
    );
    let tip = |text: &mut String, name: &str, th: f64, r: f64| {
        let (s, c) = (th.sin(), th.cos());
        *text += &format!(
            "[[point]]\nname = \"{name}\"\nmass = 100.0\nposition = [{:e}, {:e}, 0.0]\n\
             velocity = [{:e}, {:e}, 0.0]\n",
            r * c,
            r * s,
            -r * s,
            r * c
        );
    };
    let line = |text: &mut String, name: &str, a: &str, b: &str| {
        *text += &format!(
            "[[line]]\nname = \"{name}\"\nmaterial = \"spoke\"\na = \"{a}\"\nb = \"{b}\"\n\
             length = 100.0\nsegments = {segments}\n"
        );
    };
    if lines == 1 {
        // k (2 r - L) = m w^2 r with k = EA / L = 1000 N/m.
        let r = 1e5 / 1900.0;
        tip(&mut text, "a", 0.0, r);
        tip(&mut text, "b", std::f64::consts::PI, r);
        line(&mut text, "ab", "a", "b");
    } else {
        // k (r - L) = m w^2 r.
        let r = 1e5 / 900.0;
        text += "[[point]]\nname = \"hub\"\nmass = 50.0\nposition = [0.0, 0.0, 0.0]\n";
        for i in 0..lines {
            let th = 2.0 * std::f64::consts::PI * i as f64 / lines as f64;
            tip(&mut text, &format!("tip{i}"), th, r);
            line(&mut text, &format!("s{i}"), "hub", &format!("tip{i}"));
        }
    }
    topology::parse(&text, "spin.toml").expect("a valid network")
}

/// Best wall time (s) of three 10 s runs, and the steps of one.
fn cost(lines: usize, segments: usize) -> (f64, u64, u64) {
    let t = spin(lines, segments);
    let mut best = f64::INFINITY;
    let mut stats = Default::default();
    for _ in 0..3 {
        let net = Network::new(&t).expect("supported");
        let (q, p) = net.initial_state(&t);
        let mut run = Run::new(net, q, p, Method::Implicit, 1e-6);
        let start = Instant::now();
        run.advance(10.0).expect("the spin integrates");
        best = best.min(start.elapsed().as_secs_f64());
        stats = run.stats();
    }
    (best, stats.steps, stats.jacobians)
}

fn main() {
    println!(
        "{:<34} {:>8} {:>10} {:>7} {:>9} {:>13}",
        "network", "segments", "wall (ms)", "steps", "jacobians", "us/step/seg"
    );
    let row = |name: &str, lines: usize, segments: usize| {
        let (t, steps, jac) = cost(lines, segments);
        let total = lines * segments;
        println!(
            "{:<34} {:>8} {:>10.1} {:>7} {:>9} {:>13.3}",
            name,
            total,
            t * 1e3,
            steps,
            jac,
            t * 1e6 / (steps as f64 * total as f64)
        );
        t
    };
    let one = row("one line of 1000 between two tips", 1, 1000);
    let three = row("three lines of 1000 at a hub", 3, 1000);
    println!(
        "  three lines / one line: {:.2} (target at most 3.5)",
        three / one
    );
    let mut sizes = Vec::new();
    for total in [99, 300, 999, 3000, 9999] {
        let t = row(&format!("three lines, {total} segments"), 3, total / 3);
        sizes.push((total as f64, t));
    }
    let (a, b) = (sizes[0], sizes[sizes.len() - 1]);
    println!(
        "  slope of wall time against segments, 100 to 10 000: {:.3} (target at most 1.15)",
        (b.1 / a.1).ln() / (b.0 / a.0).ln()
    );
}
