//! A generated network FMU's unit, driven as a face drives it: its
//! interface from the resources, stable value references, the run against
//! the network model run directly, the inputs, saved states, and the
//! messages of bad resources.

use fmu_core::snapshot::{Reader, Writer};
use fmu_core::{CoSimulation, InstanceContext, Logger, StepOutcome};
use std::path::PathBuf;
use tether_model::solver::Method;
use tether_network::network::{Network, Run};
use tether_network_fmu::interface::{BODIES, BODY_FORCE, LINES, LINE_TENSION_A, STRIDE};
use tether_network_fmu::model::{IDENTIFIER_FILE, NETWORK_FILE};
use tether_network_fmu::Fmu;

/// A resource folder holding `text` as the network file and `id` as the
/// model identifier, unique to `tag`.
fn resources(tag: &str, text: &str, id: &str) -> InstanceContext {
    let dir = std::env::temp_dir().join(format!("tether-network-fmu-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    std::fs::write(dir.join(NETWORK_FILE), text).expect("written");
    std::fs::write(dir.join(IDENTIFIER_FILE), id).expect("written");
    InstanceContext {
        instance_name: tag.into(),
        resource_dir: Some(dir),
    }
}

fn example(name: &str) -> String {
    let path: PathBuf = [env!("CARGO_MANIFEST_DIR"), "../../examples/networks", name]
        .iter()
        .collect();
    std::fs::read_to_string(path).expect("the example exists")
}

fn initialized(ctx: &InstanceContext) -> Fmu {
    let mut fmu = Fmu::instantiate(ctx);
    fmu.setup_experiment(fmu_core::Experiment::default());
    fmu.enter_initialization_mode(&Logger::null())
        .expect("enters");
    fmu.exit_initialization_mode(&Logger::null())
        .expect("initializes");
    fmu
}

#[test]
fn the_interface_comes_from_the_file_with_stable_value_references() {
    let text = example("chain3.toml");
    let ctx = resources("interface", &text, "Chain3");
    let info = Fmu::instance_model_info(&ctx).expect("an interface");
    assert_eq!(info.model_identifier, "Chain3");
    assert!(info.description.contains("sha256"), "{}", info.description);
    let vr = |name: &str| {
        info.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    };
    assert_eq!(vr("body.middle.position.x"), BODIES);
    assert_eq!(vr("body.upper.force.z"), BODIES + STRIDE + BODY_FORCE + 2);
    assert_eq!(vr("line.upper_tether.tension.A"), LINES + LINE_TENSION_A);
    assert_eq!(
        vr("line.lower_tether.tension.A"),
        LINES + STRIDE + LINE_TENSION_A
    );
    // A point appended to the file, and a line to it, move nothing.
    let appended = format!(
        "{text}\n[[point]]\nname = \"extra\"\nmass = 10.0\nposition = [10011.0, 0.0, 0.0]\n\
         [[line]]\nname = \"extra_line\"\nmaterial = \"kevlar\"\na = \"upper\"\nb = \"extra\"\n\
         length = 10.0\nsegments = 1\n"
    );
    let more = Fmu::instance_model_info(&resources("appended", &appended, "Chain3"))
        .expect("an interface");
    for v in &info.variables {
        let same = more
            .variables
            .iter()
            .find(|w| w.name == v.name)
            .expect("kept");
        assert_eq!(same.value_reference, v.value_reference, "{}", v.name);
    }
    assert!(more.variables.len() > info.variables.len());
    // The file's digest is in the description: another file, another GUID.
    assert_ne!(more.description, info.description);
}

#[test]
fn the_unit_runs_as_the_network_model_does() {
    let text = example("triangle.toml");
    let ctx = resources("run", &text, "Triangle");
    let mut fmu = initialized(&ctx);
    let t = topology::parse(&text, "network.toml").expect("parses");
    let net = Network::new(&t).expect("builds");
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, t.solver.rel_tol);
    let log = Logger::null();
    for k in 0..20 {
        assert_eq!(
            fmu.do_step(10.0 * k as f64, 10.0, &log),
            StepOutcome::Complete
        );
        run.advance(10.0 * (k + 1) as f64).expect("runs");
    }
    for (l, line) in t.lines.iter().enumerate() {
        let s = run
            .network
            .segments()
            .iter()
            .find(|s| s.line.index() == l)
            .expect("a segment");
        let direct = run.network.segment_force(s, &run.q, &run.p).tension;
        let vr = LINES + STRIDE * l as u32 + LINE_TENSION_A;
        let through = fmu.get_real(vr).expect("a tension");
        // The same code on the same inputs: the same bits.
        assert_eq!(through.to_bits(), direct.to_bits(), "line {}", line.name);
    }
}

#[test]
fn a_force_input_moves_a_body_and_a_saved_state_continues_bit_for_bit() {
    let text = example("chain3.toml");
    let ctx = resources("state", &text, "Chain3");
    let mut fmu = initialized(&ctx);
    let log = Logger::null();
    let t = topology::parse(&text, "network.toml").expect("parses");
    let upper = t.body_id("upper").expect("a body").index() as u32;
    let x_vr = BODIES + STRIDE * upper;
    let x0 = fmu.get_real(x_vr).expect("a position");
    // 5 N outward (radial, x) on the 500 kg upper body for 100 s.
    fmu.set_real(BODIES + STRIDE * upper + BODY_FORCE, 5.0)
        .expect("an input");
    assert_eq!(fmu.do_step(0.0, 100.0, &log), StepOutcome::Complete);
    let mut bytes = Vec::new();
    fmu.save_state(&mut Writer::new(&mut bytes));
    assert_eq!(fmu.do_step(100.0, 100.0, &log), StepOutcome::Complete);
    let after = fmu.get_real(x_vr).expect("a position");
    let mut restored = initialized(&ctx);
    let mut r = Reader::new(&bytes);
    restored.load_state(&mut r).expect("restores");
    r.finish().expect("every byte");
    assert_eq!(restored.do_step(100.0, 100.0, &log), StepOutcome::Complete);
    assert_eq!(
        restored.get_real(x_vr).expect("a position").to_bits(),
        after.to_bits()
    );
    // The same 200 s without the force: the body ends further in.
    let mut free = initialized(&ctx);
    assert_eq!(free.do_step(0.0, 200.0, &log), StepOutcome::Complete);
    let unforced = free.get_real(x_vr).expect("a position");
    assert!(
        after > unforced,
        "{x0}: {unforced} without the force, {after} with it"
    );
}

#[test]
fn bad_resources_are_refused_with_a_message_naming_the_file() {
    let e = Fmu::instance_model_info(&InstanceContext::default()).unwrap_err();
    assert!(e.contains("no resource folder"), "{e}");
    let ctx = resources(
        "bad",
        "version = 1\n[[point]]\nname = \"p\"\nmass = -1.0\n",
        "Bad",
    );
    let e = Fmu::instance_model_info(&ctx).unwrap_err();
    assert!(e.contains("network.toml"), "{e}");
    let ctx = resources("badid", &example("triangle.toml"), "9lives");
    let e = Fmu::instance_model_info(&ctx).unwrap_err();
    assert!(e.contains("model identifier"), "{e}");
    let ctx = resources("reel", &example("tapered.toml"), "Tapered");
    let e = Fmu::instance_model_info(&ctx).unwrap_err();
    assert!(e.contains("reels are not modelled yet"), "{e}");
}

#[test]
fn a_coupled_point_is_driven_by_its_inputs_and_reports_the_line_force() {
    // A massless line (EA 1e5 N, c 2e3 N s, 10 m) from a fixed anchor to a
    // coupled fairlead the host drags along x at 0.3 m/s: the lines' force
    // on the fairlead is -(EA (x/L - 1) + c v / L) along x (MoorDyn's
    // coupling: positions and velocities in, forces out).
    let text = "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
        [[material]]\nname = \"line\"\nea = 1e5\ndamping = 2e3\nlinear_density = 0.0\n\
        [[point]]\nname = \"anchor\"\nkind = \"fixed\"\nposition = [0.0, 0.0, 0.0]\n\
        [[point]]\nname = \"fairlead\"\nkind = \"coupled\"\nposition = [10.5, 0.0, 0.0]\n\
        [[line]]\nname = \"line\"\nmaterial = \"line\"\na = \"anchor\"\nb = \"fairlead\"\n\
        length = 10.0\nsegments = 1\n";
    let ctx = resources("coupled", text, "Dragged");
    let info = Fmu::instance_model_info(&ctx).expect("an interface");
    let var = |name: &str| {
        info.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    };
    let (x_vr, vx_vr, f_vr) = (
        var("point.fairlead.position.x"),
        var("point.fairlead.velocity.x"),
        var("point.fairlead.force.x"),
    );
    let mut fmu = initialized(&ctx);
    // The inputs start where the file puts the point.
    assert_eq!(fmu.get_real(x_vr).expect("an input"), 10.5);
    let log = Logger::null();
    let v = 0.3;
    for k in 0..10 {
        let t = 0.5 * k as f64;
        fmu.set_real(x_vr, 10.5 + v * t).expect("an input");
        fmu.set_real(vx_vr, v).expect("an input");
        assert_eq!(fmu.do_step(t, 0.5, &log), StepOutcome::Complete);
        let x = 10.5 + v * (t + 0.5);
        let expected = -(1e5 * (x / 10.0 - 1.0) + 2e3 * v / 10.0);
        let force = fmu.get_real(f_vr).expect("an output");
        assert!(
            (force - expected).abs() < 1e-9 * expected.abs(),
            "{force} against {expected}"
        );
    }
}
