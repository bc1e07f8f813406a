//! `tether-network-run`: run a network file and write what seed 002's
//! program shows, as CSV for `examples/networks/plot.py`.
//!
//! ```text
//! tether-network-run FILE.toml [--duration S] [--samples N] [--rtol R] [--out DIR]
//! ```
//!
//! Writes `DIR/NAME.csv` (NAME: the file's stem), one row per output time
//! `t = k S / N`, k = 0..=N: the time (s); each point's and body's
//! position in the frame (`NAME.x,NAME.y,NAME.z`, m); each segment's
//! elongation, stretched less unstretched length (`LINE.elongation[k]`,
//! m, k from the line's end A, 0-based); each line's largest segment
//! tension (`LINE.tension_max`, N); the centre of mass in the frame
//! (`cm.x,cm.y,cm.z`, m) and inertial (`cm_inertial.x,...`, m; under
//! uniform gravity the frame's again). And `DIR/NAME_start.csv`: every
//! node of every line at t = 0 in the frame (`line,node,x,y,z`, m).
//!
//! Exit status: 0 done; 1 the integrator failed (the rows up to then are
//! written) or an output could not be written; 2 bad arguments, or a file
//! that does not parse or that the network model cannot run yet.

#![forbid(unsafe_code)]

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use tether_model::solver::{Failure, Method, Vec3};
use tether_network::network::{End, Network, Run, Segment};
use topology::{BodyId, LineId, PointId, Topology};

const USAGE: &str =
    "usage: tether-network-run FILE.toml [--duration S] [--samples N] [--rtol R] [--out DIR]\n\
    Runs the network file from its initial state and writes DIR/NAME.csv (positions, segment\n\
    elongations, line tensions, centre of mass over time) and DIR/NAME_start.csv (the lines'\n\
    nodes at t = 0). Defaults: S one orbit period (central gravity) or 20 s (uniform),\n\
    N = 500 output intervals, R the file's solver.rel_tol, DIR target/networks.";

/// Under uniform gravity, the default duration (s).
const UNIFORM_DURATION: f64 = 20.0;

/// Why the run stops: the message to print and the exit status (0 for
/// `--help`).
struct Fatal {
    status: u8,
    message: String,
}

impl Fatal {
    /// Bad input (arguments, the network file): status 2, `message` as is.
    fn input(message: impl Into<String>) -> Fatal {
        Fatal {
            status: 2,
            message: message.into(),
        }
    }

    /// The run or its outputs failed: status 1.
    fn run(message: impl Into<String>) -> Fatal {
        Fatal {
            status: 1,
            message: format!("tether-network-run: {}", message.into()),
        }
    }

    /// An output file could not be written.
    fn io(path: &Path, e: std::io::Error) -> Fatal {
        Fatal::run(format!("{}: {e}", path.display()))
    }
}

/// The command line.
struct Args {
    file: PathBuf,
    /// s; None: the default of the field.
    duration: Option<f64>,
    /// Output intervals (rows less one).
    samples: usize,
    /// Relative tolerance (1); None: the file's.
    rtol: Option<f64>,
    out: PathBuf,
}

/// The value after option `name`, parsed and checked by `valid`.
fn value<T: std::str::FromStr>(
    args: &mut impl Iterator<Item = String>,
    name: &str,
    valid: impl Fn(&T) -> bool,
    allowed: &str,
) -> Result<T, Fatal> {
    let v = args
        .next()
        .ok_or_else(|| Fatal::input(format!("{name} needs a value\n{USAGE}")))?;
    match v.parse::<T>() {
        Ok(x) if valid(&x) => Ok(x),
        _ => Err(Fatal::input(format!("{name} {v}: allowed: {allowed}"))),
    }
}

/// Parse the arguments after the program's name.
fn parse_args(mut args: impl Iterator<Item = String>) -> Result<Args, Fatal> {
    let positive = |x: &f64| x.is_finite() && *x > 0.0;
    let (mut file, mut duration, mut samples, mut rtol) = (None, None, 500, None);
    let mut out = PathBuf::from("target/networks");
    while let Some(a) = args.next() {
        match a.as_str() {
            "--duration" => duration = Some(value(&mut args, &a, positive, "a time > 0 s")?),
            "--samples" => samples = value(&mut args, &a, |n: &usize| *n > 0, "an integer > 0")?,
            "--rtol" => rtol = Some(value(&mut args, &a, positive, "a tolerance > 0")?),
            "--out" => out = value(&mut args, &a, |_: &PathBuf| true, "a directory")?,
            "-h" | "--help" => {
                return Err(Fatal {
                    status: 0,
                    message: USAGE.into(),
                })
            }
            _ if a.starts_with('-') || file.is_some() => {
                return Err(Fatal::input(format!("{a}: unexpected argument\n{USAGE}")))
            }
            _ => file = Some(PathBuf::from(a)),
        }
    }
    let file = file.ok_or_else(|| Fatal::input(USAGE))?;
    Ok(Args {
        file,
        duration,
        samples,
        rtol,
        out,
    })
}

/// Read and parse the network file, and build its network.
fn load(path: &Path) -> Result<(Topology, Network), Fatal> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| Fatal::input(format!("{name}: cannot read: {e}")))?;
    let topology = topology::parse(&text, &name).map_err(|e| Fatal::input(e.to_string()))?;
    let network =
        Network::new(&topology).map_err(|e| Fatal::input(format!("{name}: unsupported: {e}")))?;
    Ok((topology, network))
}

/// The integrator the file asks for.
fn method(topology: &Topology) -> Method {
    match topology.solver.method {
        topology::Method::Implicit => Method::Implicit,
        topology::Method::Explicit => Method::Explicit,
    }
}

/// The default duration (s): one orbit period in orbit, else
/// [`UNIFORM_DURATION`].
fn default_duration(network: &Network) -> f64 {
    let field = network.field();
    if field.in_orbit() && field.orbit_rate > 0.0 {
        2.0 * std::f64::consts::PI / field.orbit_rate
    } else {
        UNIFORM_DURATION
    }
}

/// A point or a body of the file: its name, its block (None for a fixed
/// point) and its position in the file (m).
struct Item {
    name: String,
    block: Option<usize>,
    position: Vec3,
}

/// The points, then the bodies, of `topology`.
fn items(topology: &Topology, network: &Network) -> Vec<Item> {
    let layout = network.layout();
    let points = topology.points.iter().enumerate().map(|(i, p)| Item {
        name: p.name.clone(),
        block: layout.point(PointId::new(i)),
        position: Vec3::from(p.position),
    });
    let bodies = topology.bodies.iter().enumerate().map(|(i, b)| Item {
        name: b.name.clone(),
        block: layout.body(BodyId::new(i)),
        position: Vec3::from(b.position),
    });
    points.chain(bodies).collect()
}

/// A number for the CSV: the shortest text that reads back to `x`.
fn num(x: f64) -> String {
    if x == 0.0 || (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Append `,x,y,z` of `v` to `row`.
fn push_vec(row: &mut String, v: &Vec3) {
    for c in v.iter() {
        row.push(',');
        row.push_str(&num(*c));
    }
}

/// The mass-weighted mean of `x` over the blocks 1.. (the reference
/// block carries no mass); zero when nothing moves.
fn mass_mean(masses: &[f64], x: &[Vec3]) -> Vec3 {
    let total: f64 = masses.iter().skip(1).sum();
    if total <= 0.0 {
        return Vec3::zeros();
    }
    let sum: Vec3 = x.iter().zip(masses).skip(1).map(|(x, m)| x * *m).sum();
    sum / total
}

/// The largest elongation seen (m), where and when.
#[derive(Default)]
struct Largest {
    elongation: Option<f64>,
    at: String,
    t: f64,
}

impl Largest {
    /// Keep `e` (m) of segment `at` at `t` (s) when it is larger.
    fn see(&mut self, e: f64, at: impl FnOnce() -> String, t: f64) {
        if self.elongation.is_none_or(|x| e > x) {
            *self = Largest {
                elongation: Some(e),
                at: at(),
                t,
            };
        }
    }
}

/// The columns of the time series and how to fill them.
struct Table {
    items: Vec<Item>,
    /// The lines' names, by [`LineId`] index.
    lines: Vec<String>,
    in_orbit: bool,
}

impl Table {
    fn new(topology: &Topology, network: &Network) -> Table {
        Table {
            items: items(topology, network),
            lines: topology.lines.iter().map(|l| l.name.clone()).collect(),
            in_orbit: network.field().in_orbit(),
        }
    }

    /// The name of segment `s`: `LINE[k]`.
    fn segment_name(&self, s: &Segment) -> String {
        format!("{}[{}]", self.lines[s.line.index()], s.index)
    }

    /// The header line, without its newline.
    fn header(&self, segments: &[Segment]) -> String {
        let mut h = String::from("t");
        let xyz = |h: &mut String, name: &str| {
            for c in ["x", "y", "z"] {
                let _ = write!(h, ",{name}.{c}");
            }
        };
        self.items.iter().for_each(|i| xyz(&mut h, &i.name));
        for s in segments {
            let _ = write!(h, ",{}.elongation[{}]", self.lines[s.line.index()], s.index);
        }
        for l in &self.lines {
            let _ = write!(h, ",{l}.tension_max");
        }
        xyz(&mut h, "cm");
        xyz(&mut h, "cm_inertial");
        h
    }

    /// The row of `run`'s present state, without its newline; records its
    /// elongations in `largest`.
    fn row(&self, run: &Run, largest: &mut Largest) -> String {
        let network = &run.network;
        let x = network.frame_positions(&run.q);
        let mut row = num(run.t);
        for item in &self.items {
            push_vec(&mut row, &item.block.map_or(item.position, |b| x[b]));
        }
        let mut tension_max = vec![0.0_f64; self.lines.len()];
        for s in network.segments() {
            let f = network.segment_force(s, &run.q, &run.p);
            let e = f.length - s.length;
            largest.see(e, || self.segment_name(s), run.t);
            let t = &mut tension_max[s.line.index()];
            *t = t.max(f.tension);
            row.push(',');
            row.push_str(&num(e));
        }
        for t in tension_max {
            row.push(',');
            row.push_str(&num(t));
        }
        let (cm, cm_inertial) = self.centre_of_mass(run, &x);
        push_vec(&mut row, &cm);
        push_vec(&mut row, &cm_inertial);
        row
    }

    /// The centre of mass in the frame and inertial (m; under uniform
    /// gravity the frame's twice), from the blocks' frame positions `x`.
    fn centre_of_mass(&self, run: &Run, x: &[Vec3]) -> (Vec3, Vec3) {
        let network = &run.network;
        let cm = mass_mean(network.masses(), x);
        if !self.in_orbit {
            return (cm, cm);
        }
        // The frame velocities: `frame_positions` adds the reference
        // block's offset, and its rate to the velocities alike.
        let v = mass_mean(network.masses(), &network.frame_positions(&run.p));
        (cm, network.field().frame(run.t).to_inertial(&cm, &v).0)
    }
}

/// The frame position (m) of node `k` of line `line` of `network` at
/// positions `x` (frame, m): its segment end's block's, or a fixed end's;
/// at an end of another kind (a rigid body's attachment), its block's
/// (the body's centre of mass).
fn node_position(network: &Network, x: &[Vec3], line: LineId, k: usize) -> Option<Vec3> {
    let mut segments = network.segments().iter().filter(|s| s.line == line);
    let end = match k {
        0 => segments.find(|s| s.index == 0).map(|s| s.ends[0]),
        k => segments.find(|s| s.index + 1 == k).map(|s| s.ends[1]),
    };
    match end {
        Some(End::Fixed(p)) => Some(p),
        Some(End::Node(b)) => x.get(b).copied(),
        _ => network
            .layout()
            .line_node(line, k)
            .and_then(|b| x.get(b).copied()),
    }
}

/// Write `path`: every node of every line at the state `q` (m), one row
/// `line,node,x,y,z` each.
fn write_start(
    path: &Path,
    topology: &Topology,
    network: &Network,
    q: &[Vec3],
) -> Result<(), Fatal> {
    let x = network.frame_positions(q);
    let mut text = String::from("line,node,x,y,z\n");
    for (l, line) in topology.lines.iter().enumerate() {
        for k in 0..=line.segments.len() {
            if let Some(p) = node_position(network, &x, LineId::new(l), k) {
                let _ = write!(text, "{},{k}", line.name);
                push_vec(&mut text, &p);
                text.push('\n');
            }
        }
    }
    std::fs::write(path, text).map_err(|e| Fatal::io(path, e))
}

/// What [`integrate`] did: the wall time spent integrating (s), the
/// largest elongation, and the integrator's failure, if any.
struct Outcome {
    wall: f64,
    largest: Largest,
    failure: Option<Failure>,
}

/// Run `run` to `duration` (s) in `samples` intervals, writing a row of
/// `table` into `out` at each output time, t = 0 included; stops at a
/// failure of the integrator, after the rows it reached.
fn integrate(
    run: &mut Run,
    table: &Table,
    duration: f64,
    samples: usize,
    out: &mut impl Write,
) -> std::io::Result<Outcome> {
    let mut outcome = Outcome {
        wall: 0.0,
        largest: Largest::default(),
        failure: None,
    };
    writeln!(out, "{}", table.row(run, &mut outcome.largest))?;
    for k in 1..=samples {
        let t = duration * k as f64 / samples as f64;
        let start = Instant::now();
        let step = run.advance(t);
        outcome.wall += start.elapsed().as_secs_f64();
        if let Err(failure) = step {
            outcome.failure = Some(failure);
            break;
        }
        writeln!(out, "{}", table.row(run, &mut outcome.largest))?;
    }
    Ok(outcome)
}

/// Everything: parse, run, write, print the summary.
fn main_with(args: Args) -> Result<(), Fatal> {
    let (topology, network) = load(&args.file)?;
    let name = args
        .file
        .file_stem()
        .map_or("network".into(), |s| s.to_string_lossy().into_owned());
    let duration = args.duration.unwrap_or_else(|| default_duration(&network));
    let rtol = args.rtol.unwrap_or(topology.solver.rel_tol);
    std::fs::create_dir_all(&args.out).map_err(|e| Fatal::io(&args.out, e))?;
    let (q, p) = network.initial_state(&topology);
    let start_path = args.out.join(format!("{name}_start.csv"));
    write_start(&start_path, &topology, &network, &q)?;
    let table = Table::new(&topology, &network);
    let csv_path = args.out.join(format!("{name}.csv"));
    let io = |e| Fatal::io(&csv_path, e);
    let mut out = BufWriter::new(File::create(&csv_path).map_err(io)?);
    writeln!(out, "{}", table.header(network.segments())).map_err(io)?;
    let mut run = Run::new(network, q, p, method(&topology), rtol);
    let outcome = integrate(&mut run, &table, duration, args.samples, &mut out).map_err(io)?;
    out.flush().map_err(io)?;
    print_summary(&name, &run, &outcome);
    match outcome.failure {
        None => Ok(()),
        Some(f) => Err(Fatal::run(format!("{name}: the integrator failed: {f}"))),
    }
}

/// One line on stdout: the run's time, steps, wall time, largest
/// elongation and breaks.
fn print_summary(name: &str, run: &Run, outcome: &Outcome) {
    let (stats, largest) = (run.stats(), &outcome.largest);
    let e = largest.elongation.unwrap_or(f64::NAN);
    println!(
        "{name}: t = {:.6} s, {} steps, {} rejected, wall {:.3} s, \
         largest elongation {e:.6e} m ({} at t = {:.6} s), {} breaks",
        run.t,
        stats.steps,
        stats.rejected,
        outcome.wall,
        largest.at,
        largest.t,
        run.breaks.len()
    );
}

fn main() -> ExitCode {
    match parse_args(std::env::args().skip(1)).and_then(main_with) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("{}", f.message);
            ExitCode::from(f.status)
        }
    }
}
