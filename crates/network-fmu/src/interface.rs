//! The variables of a network's FMU, generated from its network file: the
//! value-reference scheme, the variable table, and the plan that says what
//! each input drives and each output reads.
//!
//! Value references are grouped by kind, each item owning a block of
//! [`STRIDE`] numbers by its index in the file, so that appending items to
//! the file never moves an existing variable:
//!
//! | kind | value references |
//! |---|---|
//! | the whole network | 1 to 99 |
//! | point `i` (file order) | 100 000 000 + 100 i + field |
//! | body `i` | 200 000 000 + 100 i + field |
//! | line `i` | 300 000 000 + 100 i + field |
//! | segment `k` of line `i` (`[outputs] segment_elongation`) | 1 000 000 000 + 100 000 i + k |
//!
//! The fields are the constants below (`POINT_*`, `BODY_*`, `LINE_*`).

use fmu_core::table::Range;
use fmu_core::{Row, Table, Type, Value};
use tether_network::network::Network;
use topology::{BodyId, BodyKind, PointId, Topology};

/// Value references per item.
pub const STRIDE: u32 = 100;
/// First value reference of the points, bodies and lines.
pub const POINTS: u32 = 100_000_000;
pub const BODIES: u32 = 200_000_000;
pub const LINES: u32 = 300_000_000;
/// First value reference of the segment elongations, and per line.
pub const SEGMENTS: u32 = 1_000_000_000;
pub const SEGMENTS_PER_LINE: u32 = 100_000;

/// Fields of a point: position x, y, z (0 to 2), velocity (3 to 5); of a
/// coupled point these are inputs, and the lines' force on it (10 to 12)
/// an output.
pub const POINT_POSITION: u32 = 0;
pub const POINT_VELOCITY: u32 = 3;
pub const POINT_FORCE: u32 = 10;
/// Fields of a body: position of its centre (0 to 2), velocity (3 to 5),
/// attitude quaternion w, x, y, z (6 to 9, rigid), angular velocity (10
/// to 12, rigid); inputs: force (50 to 52), torque (53 to 55, rigid).
pub const BODY_POSITION: u32 = 0;
pub const BODY_VELOCITY: u32 = 3;
pub const BODY_ATTITUDE: u32 = 6;
pub const BODY_RATE: u32 = 10;
pub const BODY_FORCE: u32 = 50;
pub const BODY_TORQUE: u32 = 53;
/// Fields of a line: tension at end A (0) and B (1), its peak since the
/// last communication point (2), elongation (3), largest strain (4),
/// stretched length (5), slack (6), broken (7).
pub const LINE_TENSION_A: u32 = 0;
pub const LINE_TENSION_B: u32 = 1;
pub const LINE_PEAK: u32 = 2;
pub const LINE_ELONGATION: u32 = 3;
pub const LINE_STRAIN: u32 = 4;
pub const LINE_LENGTH: u32 = 5;
pub const LINE_SLACK: u32 = 6;
pub const LINE_BROKEN: u32 = 7;
/// The whole network: its centre of mass (1 to 3) and velocity (4 to 6),
/// the integrator's accepted and rejected steps (10, 11), the breaks so
/// far (12).
pub const CM_POSITION: u32 = 1;
pub const CM_VELOCITY: u32 = 4;
pub const STEPS: u32 = 10;
pub const REJECTED: u32 = 11;
pub const BREAKS: u32 = 12;

/// The largest magnitude of a force or torque input (N, N m).
pub const INPUT_LIMIT: f64 = 1e9;

/// Parameters and inputs: the force and torque inputs, in the plan's
/// order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Settings {
    pub inputs: Vec<f64>,
}

/// The outputs at the current time: Real, Boolean and Integer values, in
/// the plan's order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    pub reals: Vec<f64>,
    pub flags: Vec<bool>,
    pub counts: Vec<i32>,
}

/// What a Real output reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Real {
    /// A block's position or velocity component in the frame (m, m/s).
    Position(usize, usize),
    Velocity(usize, usize),
    /// A constant (a fixed point's position component).
    Constant(f64),
    /// Rigid body `r`'s attitude quaternion component (w, x, y, z) and
    /// its rate relative to the frame (body axes, rad/s).
    Attitude(usize, usize),
    Rate(usize, usize),
    /// Line `l`'s tension at end A (false) or B (true), N.
    Tension(usize, bool),
    Peak(usize),
    Elongation(usize),
    Strain(usize),
    Length(usize),
    /// Segment `s`'s elongation (m), by index into the network's segments.
    SegmentElongation(usize),
    /// The lines' force on coupled point `c` (N), a component.
    CoupledForce(usize, usize),
    /// The centre of mass's position and velocity component.
    CentrePosition(usize),
    CentreVelocity(usize),
}

/// What a Boolean output reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Flag {
    Slack(usize),
    Broken(usize),
}

/// What an Integer output reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Count {
    Steps,
    Rejected,
    Breaks,
}

/// What an input drives: a force component on a block (N, frame axes),
/// or a torque component on rigid body `r` (N m, body axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Input {
    Force(usize, usize),
    Torque(usize, usize),
    /// Coupled point `c`'s position (m) or velocity (m/s) component.
    CoupledPosition(usize, usize),
    CoupledVelocity(usize, usize),
}

/// The FMU's variables, and what each reads or drives.
pub struct Plan {
    pub table: Table<Settings, Outputs>,
    pub reals: Vec<Real>,
    pub flags: Vec<Flag>,
    pub counts: Vec<Count>,
    pub inputs: Vec<Input>,
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// Collects the rows and the plan.
#[derive(Default)]
struct Builder {
    rows: Vec<Row<Settings, Outputs>>,
    reals: Vec<Real>,
    flags: Vec<Flag>,
    counts: Vec<Count>,
    inputs: Vec<Input>,
}

impl Builder {
    fn real(&mut self, vr: u32, name: String, unit: &'static str, what: Real, about: String) {
        let row = Row::output(vr, name, Type::Real(unit), |o: &Outputs, i| {
            Value::Real(o.reals.get(i).copied().unwrap_or(f64::NAN))
        });
        self.rows.push(row.at(self.reals.len()).describe(about));
        self.reals.push(what);
    }

    fn flag(&mut self, vr: u32, name: String, what: Flag, about: String) {
        let row = Row::output(vr, name, Type::Boolean, |o: &Outputs, i| {
            Value::Boolean(o.flags.get(i).copied().unwrap_or(false))
        });
        self.rows.push(row.at(self.flags.len()).describe(about));
        self.flags.push(what);
    }

    fn count(&mut self, vr: u32, name: String, what: Count, about: String) {
        let row = Row::output(vr, name, Type::Integer, |o: &Outputs, i| {
            Value::Integer(o.counts.get(i).copied().unwrap_or(0))
        });
        self.rows.push(row.at(self.counts.len()).describe(about));
        self.counts.push(what);
    }

    fn input(&mut self, vr: u32, name: String, unit: &'static str, what: Input, about: String) {
        self.input_from(vr, name, unit, what, about, 0.0);
    }

    /// An input whose start value is `start`.
    fn input_from(
        &mut self,
        vr: u32,
        name: String,
        unit: &'static str,
        what: Input,
        about: String,
        start: f64,
    ) {
        let row = Row::input(
            vr,
            name,
            unit,
            |s: &Settings, i| Value::Real(s.inputs.get(i).copied().unwrap_or(0.0)),
            |s: &mut Settings, i, v| {
                if let Some(x) = s.inputs.get_mut(i) {
                    *x = v.real();
                }
            },
        );
        let range = Range::symmetric(INPUT_LIMIT);
        let row = row.at(self.inputs.len()).range(range).describe(about);
        self.rows.push(row.with_start(Value::Real(start)));
        self.inputs.push(what);
    }

    /// Three Real outputs `prefix.x` to `.z` at `vr`..`vr + 2`.
    fn vector(
        &mut self,
        vr: u32,
        prefix: &str,
        unit: &'static str,
        what: impl Fn(usize) -> Real,
        about: &str,
    ) {
        for (c, axis) in AXES.iter().enumerate() {
            self.real(
                vr + c as u32,
                format!("{prefix}.{axis}"),
                unit,
                what(c),
                format!("{about}, {axis} component"),
            );
        }
    }
}

/// Whether `t`'s items fit the value-reference scheme: at most a million
/// points, bodies and lines (each kind's range holds a million blocks of
/// [`STRIDE`]), and with per-segment outputs at most 32 000 lines (of up
/// to 100 000 segments each, the most a line has).
pub fn fits(t: &Topology) -> Result<(), String> {
    let counts = [
        ("points", t.points.len()),
        ("bodies", t.bodies.len()),
        ("lines", t.lines.len()),
    ];
    for (kind, n) in counts {
        if n > 1_000_000 {
            return Err(format!(
                "{n} {kind}: a network FMU holds at most 1 000 000 of each"
            ));
        }
    }
    if t.outputs.segment_elongation && t.lines.len() > 32_000 {
        return Err(format!(
            "{} lines with outputs.segment_elongation: at most 32 000",
            t.lines.len()
        ));
    }
    Ok(())
}

/// The plan of `t`'s FMU on `net` (built from `t`; [`fits`] holds).
pub fn plan(t: &Topology, net: &Network) -> Plan {
    let mut b = Builder::default();
    system(&mut b);
    for (i, point) in t.points.iter().enumerate() {
        points(&mut b, t, net, i, &point.name);
    }
    for (i, body) in t.bodies.iter().enumerate() {
        bodies(
            &mut b,
            net,
            i,
            &body.name,
            matches!(body.kind, BodyKind::Rigid(_)),
        );
    }
    for (i, line) in t.lines.iter().enumerate() {
        lines(&mut b, i, &line.name);
    }
    if t.outputs.segment_elongation {
        for (s, seg) in net.segments().iter().enumerate() {
            let (l, k) = (seg.line.index(), seg.index);
            let name = &t.lines[l].name;
            b.real(
                SEGMENTS + SEGMENTS_PER_LINE * l as u32 + k as u32,
                format!("line.{name}.elongation[{}]", k + 1),
                "m",
                Real::SegmentElongation(s),
                format!("Elongation of segment {} of line {name} from its end A (stretched less unstretched length)", k + 1),
            );
        }
    }
    b.rows.sort_by_key(|r| r.vr);
    Plan {
        table: Table::new(b.rows),
        reals: b.reals,
        flags: b.flags,
        counts: b.counts,
        inputs: b.inputs,
    }
}

fn system(b: &mut Builder) {
    b.vector(CM_POSITION, "cm.position", "m", Real::CentrePosition, "Position of the network's centre of mass in the frame (from the reference point, orbital axes; or the ground frame)");
    b.vector(
        CM_VELOCITY,
        "cm.velocity",
        "m/s",
        Real::CentreVelocity,
        "Velocity of the centre of mass relative to the frame",
    );
    b.count(
        STEPS,
        "solver.steps".into(),
        Count::Steps,
        "Accepted integrator steps since the start".into(),
    );
    b.count(
        REJECTED,
        "solver.rejectedSteps".into(),
        Count::Rejected,
        "Rejected integrator steps since the start".into(),
    );
    b.count(
        BREAKS,
        "breaks".into(),
        Count::Breaks,
        "Lines broken so far".into(),
    );
}

fn points(b: &mut Builder, t: &Topology, net: &Network, i: usize, name: &str) {
    let base = POINTS + STRIDE * i as u32;
    let prefix = format!("point.{name}");
    match net.layout().point(PointId::new(i)) {
        Some(block) => {
            b.vector(
                base + POINT_POSITION,
                &format!("{prefix}.position"),
                "m",
                |c| Real::Position(block, c),
                &format!("Position of point {name} in the frame"),
            );
            b.vector(
                base + POINT_VELOCITY,
                &format!("{prefix}.velocity"),
                "m/s",
                |c| Real::Velocity(block, c),
                &format!("Velocity of point {name} relative to the frame"),
            );
        }
        None => match net
            .coupled()
            .iter()
            .position(|c| c.point == PointId::new(i))
        {
            Some(c) => coupled(b, t, base, &prefix, i, c, name),
            None => {
                let x = t.points[i].position;
                b.vector(
                    base + POINT_POSITION,
                    &format!("{prefix}.position"),
                    "m",
                    |c| Real::Constant(x[c]),
                    &format!("Position of the fixed point {name} in the frame"),
                );
            }
        },
    }
}

/// A coupled point's inputs (its position and velocity, the file's at the
/// start) and output (the lines' force on it).
fn coupled(b: &mut Builder, t: &Topology, base: u32, prefix: &str, i: usize, c: usize, name: &str) {
    let (x, v) = (t.points[i].position, t.points[i].velocity);
    for (k, axis) in AXES.iter().enumerate() {
        b.input_from(base + POINT_POSITION + k as u32, format!("{prefix}.position.{axis}"), "m", Input::CoupledPosition(c, k), format!("Position of the coupled point {name} in the frame, {axis} component, given by the host; between communication points it moves on at its velocity"), x[k]);
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.input_from(base + POINT_VELOCITY + k as u32, format!("{prefix}.velocity.{axis}"), "m/s", Input::CoupledVelocity(c, k), format!("Velocity of the coupled point {name} relative to the frame, {axis} component, given by the host"), v[k]);
    }
    b.vector(base + POINT_FORCE, &format!("{prefix}.force"), "N", |k| Real::CoupledForce(c, k), &format!("Force of the lines on the coupled point {name}, frame axes (the host's body feels its opposite)"));
}

fn bodies(b: &mut Builder, net: &Network, i: usize, name: &str, rigid: bool) {
    let base = BODIES + STRIDE * i as u32;
    let prefix = format!("body.{name}");
    let Some(block) = net.layout().body(BodyId::new(i)) else {
        return;
    };
    b.vector(
        base + BODY_POSITION,
        &format!("{prefix}.position"),
        "m",
        |c| Real::Position(block, c),
        &format!("Position of body {name}'s centre of mass in the frame"),
    );
    b.vector(
        base + BODY_VELOCITY,
        &format!("{prefix}.velocity"),
        "m/s",
        |c| Real::Velocity(block, c),
        &format!("Velocity of body {name}'s centre of mass relative to the frame"),
    );
    for (c, axis) in AXES.iter().enumerate() {
        b.input(base + BODY_FORCE + c as u32, format!("{prefix}.force.{axis}"), "N", Input::Force(block, c), format!("Force on body {name} at its centre of mass (thrust), {axis} component of the frame"));
    }
    let Some(r) = net.rigid().iter().position(|r| r.id == BodyId::new(i)) else {
        return;
    };
    debug_assert!(rigid);
    for (c, part) in ["w", "x", "y", "z"].iter().enumerate() {
        b.real(
            base + BODY_ATTITUDE + c as u32,
            format!("{prefix}.attitude.{part}"),
            "1",
            Real::Attitude(r, c),
            format!(
                "Attitude of body {name}: unit quaternion of its axes in the frame, {part} part"
            ),
        );
    }
    b.vector(
        base + BODY_RATE,
        &format!("{prefix}.angularVelocity"),
        "rad/s",
        |c| Real::Rate(r, c),
        &format!("Angular velocity of body {name} relative to the frame, body axes"),
    );
    for (c, axis) in AXES.iter().enumerate() {
        b.input(
            base + BODY_TORQUE + c as u32,
            format!("{prefix}.torque.{axis}"),
            "N.m",
            Input::Torque(r, c),
            format!("Torque on body {name}, {axis} component of its axes"),
        );
    }
}

fn lines(b: &mut Builder, i: usize, name: &str) {
    let base = LINES + STRIDE * i as u32;
    let p = format!("line.{name}");
    b.real(
        base + LINE_TENSION_A,
        format!("{p}.tension.A"),
        "N",
        Real::Tension(i, false),
        format!("Tension of line {name} in its segment at end A"),
    );
    b.real(
        base + LINE_TENSION_B,
        format!("{p}.tension.B"),
        "N",
        Real::Tension(i, true),
        format!("Tension of line {name} in its segment at end B"),
    );
    b.real(base + LINE_PEAK, format!("{p}.tension.peak"), "N", Real::Peak(i), format!("Largest segment tension of line {name} since the last communication point (at the integrator's steps)"));
    b.real(base + LINE_ELONGATION, format!("{p}.elongation"), "m", Real::Elongation(i), format!("Elongation of line {name}: the sum of its segments' stretched less unstretched lengths"));
    b.real(
        base + LINE_STRAIN,
        format!("{p}.strain.max"),
        "1",
        Real::Strain(i),
        format!("Largest segment strain of line {name}"),
    );
    b.real(
        base + LINE_LENGTH,
        format!("{p}.length.stretched"),
        "m",
        Real::Length(i),
        format!("Stretched length of line {name} along its segments"),
    );
    b.flag(
        base + LINE_SLACK,
        format!("{p}.slack"),
        Flag::Slack(i),
        format!("Some segment of line {name} is slack (carries no tension)"),
    );
    b.flag(
        base + LINE_BROKEN,
        format!("{p}.broken"),
        Flag::Broken(i),
        format!("Line {name} broke"),
    );
}

/// The outputs of `net` at `(q, p)`, with the lines' `peaks` (N), the
/// integrator's counters and the breaks so far.
pub fn outputs(
    plan: &Plan,
    net: &Network,
    q: &[tether_model::solver::Vec3],
    p: &[tether_model::solver::Vec3],
    peaks: &[f64],
    counters: [u64; 3],
    out: &mut Outputs,
) {
    let lines = net.broken_lines().len();
    let x = net.frame_positions(q);
    let v = net.frame_positions(p);
    // Per line: end tensions, elongation, largest strain, length, slack.
    let mut ends = vec![[0.0f64; 2]; lines];
    let mut elongation = vec![0.0; lines];
    let mut strain = vec![f64::NEG_INFINITY; lines];
    let mut length = vec![0.0; lines];
    let mut slack = vec![false; lines];
    let broken = net.broken_lines();
    let mut segment_elongation = Vec::with_capacity(net.segments().len());
    for s in net.segments() {
        let l = s.line.index();
        let f = net.segment_force(s, q, p);
        if s.index == 0 {
            ends[l][0] = f.tension;
        }
        ends[l][1] = f.tension;
        elongation[l] += f.length - s.length;
        length[l] += f.length;
        strain[l] = strain[l].max(f.strain);
        slack[l] |= !s.broken && f.tension == 0.0;
        segment_elongation.push(f.length - s.length);
    }
    let total: f64 = net.masses().iter().sum();
    // A network of no moving mass (lines between prescribed points) has
    // its centre at the frame's origin.
    let centre = |y: &[tether_model::solver::Vec3], c: usize| {
        if total > 0.0 {
            net.masses()
                .iter()
                .zip(y)
                .map(|(m, y)| m * y[c])
                .sum::<f64>()
                / total
        } else {
            0.0
        }
    };
    out.reals.clear();
    out.reals.extend(plan.reals.iter().map(|r| match *r {
        Real::Position(b, c) => x[b][c],
        Real::Velocity(b, c) => v[b][c],
        Real::Constant(value) => value,
        Real::Attitude(r, c) => {
            let body = &net.rigid()[r];
            let att =
                tether_model::model::rigid_body::attitude(&body.body.reference, &q[body.attitude]);
            let quat = att.quaternion();
            [quat.w, quat.i, quat.j, quat.k][c]
        }
        Real::Rate(r, c) => {
            let body = &net.rigid()[r];
            (tether_model::model::rigid_body::right_jacobian(&q[body.attitude]) * p[body.attitude])
                [c]
        }
        Real::Tension(l, at_b) => ends[l][usize::from(at_b)],
        Real::Peak(l) => peaks.get(l).copied().unwrap_or(0.0),
        Real::Elongation(l) => elongation[l],
        Real::Strain(l) => strain[l],
        Real::Length(l) => length[l],
        Real::SegmentElongation(s) => segment_elongation[s],
        Real::CoupledForce(c, k) => net.coupled_force(c, q, p)[k],
        Real::CentrePosition(c) => centre(&x, c),
        Real::CentreVelocity(c) => centre(&v, c),
    }));
    out.flags.clear();
    out.flags.extend(plan.flags.iter().map(|f| match *f {
        Flag::Slack(l) => slack[l],
        Flag::Broken(l) => broken[l],
    }));
    out.counts.clear();
    out.counts.extend(plan.counts.iter().map(|c| {
        let n = match c {
            Count::Steps => counters[0],
            Count::Rejected => counters[1],
            Count::Breaks => counters[2],
        };
        i32::try_from(n).unwrap_or(i32::MAX)
    }));
}
