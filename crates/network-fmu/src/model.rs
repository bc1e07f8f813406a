//! The network as an FMU's model: read from the instance's resources
//! (`resources/network.toml`, `resources/modelIdentifier.txt`), run by
//! the network model between communication points, its inputs applied as
//! forces and torques.

use crate::interface::{self, Input, Outputs, Plan, Settings};
use fmu_core::snapshot::{Reader, Writer};
use fmu_core::variables::{DefaultExperiment, ModelInfo};
use fmu_core::{Experiment, InstanceContext, Logger, Model, Row, StepOutcome, Table};
use sha2::{Digest, Sha256};
use tether_model::solver::{Method, Vec3};
use tether_network::network::{Network, Run};
use topology::Topology;

/// The network file in the resources.
pub const NETWORK_FILE: &str = "network.toml";
/// The FMU's model identifier in the resources (the binary is the same
/// for every generated FMU; its name is the FMU's).
pub const IDENTIFIER_FILE: &str = "modelIdentifier.txt";

/// A network file and its model identifier, read and built.
pub struct Loaded {
    pub text: String,
    pub identifier: String,
    pub topology: Topology,
    pub network: Network,
    pub plan: Plan,
}

/// Whether `id` can be a model identifier (and so a file name on every
/// platform): letters, digits and _, not starting with a digit, at most
/// 64 characters.
pub fn valid_identifier(id: &str) -> bool {
    let mut chars = id.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && id.len() <= 64
}

impl Loaded {
    /// The network of `text` (from a file called `file_name`) as the FMU
    /// `identifier`; the message of an `Err` names the file, and the line,
    /// column and key or the item.
    pub fn from_text(text: &str, file_name: &str, identifier: &str) -> Result<Loaded, String> {
        if !valid_identifier(identifier) {
            return Err(format!(
                "model identifier {identifier:?}: allowed are letters, digits and _, not starting with a digit, 1 to 64 characters"
            ));
        }
        let topology = topology::parse(text, file_name).map_err(|e| e.to_string())?;
        interface::fits(&topology).map_err(|e| format!("{file_name}: {e}"))?;
        let network = Network::new(&topology).map_err(|e| format!("{file_name}: {e}"))?;
        let plan = interface::plan(&topology, &network);
        Ok(Loaded {
            text: text.to_owned(),
            identifier: identifier.to_owned(),
            topology,
            network,
            plan,
        })
    }

    /// The network of the instance's resources.
    pub fn from_resources(ctx: &InstanceContext) -> Result<Loaded, String> {
        let dir = ctx.resource_dir.as_ref().ok_or_else(|| {
            format!("no resource folder: this FMU reads its network from resources/{NETWORK_FILE}")
        })?;
        let read = |name: &str| {
            let path = dir.join(name);
            std::fs::read_to_string(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))
        };
        let text = read(NETWORK_FILE)?;
        let identifier = read(IDENTIFIER_FILE)?;
        Loaded::from_text(&text, NETWORK_FILE, identifier.trim())
    }

    /// What identifies the FMU: its name, a description with the network
    /// file's SHA-256 (so that the GUID, a hash of the model description,
    /// covers the file), and one orbit (or 20 s on the ground) as the
    /// default experiment.
    pub fn identity(&self) -> ModelInfo {
        let digest: String = Sha256::digest(self.text.as_bytes())
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        let t = &self.topology;
        let (stop, step) = match self.network.field().orbit_rate {
            n if n > 0.0 => (((std::f64::consts::TAU / n) * 10.0).round() / 10.0, 10.0),
            _ => (20.0, 0.1),
        };
        ModelInfo {
            model_name: self.identifier.clone(),
            model_identifier: self.identifier.clone(),
            description: format!(
                "A network of tethers generated from {NETWORK_FILE} (sha256 {digest}): {} points, {} bodies, {} lines, {} segments",
                t.points.len(),
                t.bodies.len(),
                t.lines.len(),
                self.network.segments().len()
            ),
            author: "tether-fmu developers".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            generation_tool: format!("tether-network {}", env!("CARGO_PKG_VERSION")),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: stop,
                step_size: step,
                tolerance: None,
            }),
            ..ModelInfo::default()
        }
    }
}

/// The model of a generated FMU.
pub struct NetworkModel {
    loaded: Result<Loaded, String>,
    /// The run once initialized; its time is from the experiment's start.
    run: Option<Run>,
    start_time: f64,
    outputs: Outputs,
}

impl NetworkModel {
    /// The run from the network's initial state.
    fn fresh_run(loaded: &Loaded) -> Run {
        let t = &loaded.topology;
        let (q, p) = loaded.network.initial_state(t);
        let method = match t.solver.method {
            topology::Method::Implicit => Method::Implicit,
            topology::Method::Explicit => Method::Explicit,
        };
        Run::new(loaded.network.clone(), q, p, method, t.solver.rel_tol)
    }

    /// Apply the inputs in `settings` to the run's network.
    fn apply_inputs(plan: &Plan, run: &mut Run, settings: &Settings) {
        let mut forces: Vec<(usize, Vec3)> = Vec::new();
        let mut torques: Vec<(usize, Vec3)> = Vec::new();
        let mut positions: Vec<(usize, Vec3)> = Vec::new();
        let mut velocities: Vec<(usize, Vec3)> = Vec::new();
        for (input, value) in plan.inputs.iter().zip(&settings.inputs) {
            let (list, (key, c)) = match *input {
                Input::Force(b, c) => (&mut forces, (b, c)),
                Input::Torque(r, c) => (&mut torques, (r, c)),
                Input::CoupledPosition(p, c) => (&mut positions, (p, c)),
                Input::CoupledVelocity(p, c) => (&mut velocities, (p, c)),
            };
            match list.iter_mut().find(|(k, _)| *k == key) {
                Some((_, v)) => v[c] = *value,
                None => {
                    let mut v = Vec3::zeros();
                    v[c] = *value;
                    list.push((key, v));
                }
            }
        }
        forces
            .into_iter()
            .for_each(|(b, f)| run.network.set_force(b, f));
        torques
            .into_iter()
            .for_each(|(r, m)| run.network.set_torque(r, m));
        for (c, x) in positions {
            let v = velocities
                .iter()
                .find(|(k, _)| *k == c)
                .map_or(Vec3::zeros(), |(_, v)| *v);
            run.set_coupled(c, x, v);
        }
    }
}

impl Model for NetworkModel {
    type Settings = Settings;
    type Outputs = Outputs;

    const INTERFACE_FROM_RESOURCES: bool = true;

    /// The build's own identity: what a generated FMU has in common.
    fn identity() -> ModelInfo {
        ModelInfo {
            model_name: "TetherNetwork".into(),
            model_identifier: "TetherNetwork".into(),
            description: "A network of tethers, points and bodies, generated from a network file"
                .into(),
            author: "tether-fmu developers".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            generation_tool: format!("tether-network {}", env!("CARGO_PKG_VERSION")),
            ..ModelInfo::default()
        }
    }

    /// The variables every network has (the build's own table).
    fn table() -> Table<Settings, Outputs> {
        Table::new(Vec::new())
    }

    fn table_for(ctx: &InstanceContext) -> Result<Table<Settings, Outputs>, String> {
        Ok(Loaded::from_resources(ctx)?.plan.table)
    }

    fn identity_for(ctx: &InstanceContext) -> Result<ModelInfo, String> {
        Ok(Loaded::from_resources(ctx)?.identity())
    }

    /// The inputs at their start values (a coupled point's the file's
    /// position and velocity, the rest zero).
    fn settings_for(ctx: &InstanceContext) -> Settings {
        let Ok(loaded) = Loaded::from_resources(ctx) else {
            return Settings::default();
        };
        let mut inputs = vec![0.0; loaded.plan.inputs.len()];
        for row in loaded.plan.table.rows() {
            if let (fmu_core::table::Access::Setting { .. }, Some(start)) = (&row.access, row.start)
            {
                if let Some(x) = inputs.get_mut(row.index) {
                    *x = start.real();
                }
            }
        }
        Settings { inputs }
    }

    fn new(ctx: &InstanceContext) -> Self {
        NetworkModel {
            loaded: Loaded::from_resources(ctx),
            run: None,
            start_time: 0.0,
            outputs: Outputs::default(),
        }
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.start_time = experiment.start_time;
    }

    fn setting_changed(&mut self, _settings: &Settings, _row: &Row<Settings, Outputs>) {}

    fn exit_initialization_mode(
        &mut self,
        _settings: &Settings,
        _log: &Logger,
    ) -> Result<(), String> {
        let loaded = self.loaded.as_ref().map_err(Clone::clone)?;
        self.run = Some(Self::fresh_run(loaded));
        Ok(())
    }

    fn initialized(&self) -> bool {
        self.run.is_some()
    }

    fn time(&self) -> Option<f64> {
        self.run.as_ref().map(|r| self.start_time + r.t)
    }

    fn outputs(&mut self, _settings: &Settings) -> Result<&Outputs, String> {
        let loaded = self.loaded.as_ref().map_err(Clone::clone)?;
        let fresh;
        let run = match &self.run {
            Some(run) => run,
            None => {
                fresh = Self::fresh_run(loaded);
                &fresh
            }
        };
        let stats = run.stats();
        let counters = [stats.steps, stats.rejected, run.breaks.len() as u64];
        let mut peaks = run.peaks().to_vec();
        if self.run.is_none() {
            run.network.record_peaks(run.t, &run.q, &run.p, &mut peaks);
        }
        interface::outputs(
            &loaded.plan,
            &run.network,
            &run.q,
            &run.p,
            &peaks,
            counters,
            &mut self.outputs,
        );
        Ok(&self.outputs)
    }

    fn do_step(
        &mut self,
        settings: &Settings,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        let (Ok(loaded), Some(run)) = (&self.loaded, self.run.as_mut()) else {
            return StepOutcome::Error("the model was not initialized".into());
        };
        Self::apply_inputs(&loaded.plan, run, settings);
        let breaks = run.breaks.len();
        let result = run.advance(current_time + step - self.start_time);
        for b in &run.breaks[breaks..] {
            log.event(&format!(
                "line {} broke at segment {} of {} at t = {} s: tension {:.6} N >= breaking_tension = {} N",
                loaded.topology.lines[b.line.index()].name,
                b.segment + 1,
                loaded.topology.lines[b.line.index()].segments.len(),
                self.start_time + b.t,
                b.tension,
                b.breaking_tension
            ));
        }
        match result {
            Ok(()) => StepOutcome::Complete,
            Err(failure) => StepOutcome::Discard {
                last_successful_time: self.start_time + run.t,
                message: format!(
                    "the integration failed at t = {} s: {failure:?}",
                    self.start_time + run.t
                ),
            },
        }
    }

    fn save(&self, w: &mut Writer) {
        w.f64(self.start_time);
        w.bool(self.run.is_some());
        if let Some(run) = &self.run {
            run.save(w);
        }
    }

    fn load(&mut self, _settings: &Settings, r: &mut Reader) -> Result<(), String> {
        let start_time = r.f64()?;
        let initialized = r.bool()?;
        if !initialized {
            self.start_time = start_time;
            self.run = None;
            return Ok(());
        }
        let loaded = self.loaded.as_ref().map_err(Clone::clone)?;
        let mut run = Self::fresh_run(loaded);
        run.load(r)?;
        self.start_time = start_time;
        self.run = Some(run);
        Ok(())
    }
}
