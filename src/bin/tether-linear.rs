//! `tether-linear`: the linear model of the tether, exported as a MAT-file
//! that MATLAB (`load`) and scipy (`scipy.io.loadmat`) read.
//!
//! ```text
//! tether-linear --out model.mat [--time T] [name=value ...]
//! ```
//!
//! The parameters (and inputs) are the FMU's variables, set by name through
//! the same variable table and checks as in an importer. The model is taken
//! at initialization, or after one communication step to `T` seconds.

use fmu_core::logger::{Severity, Sink};
use fmu_core::{CoSimulation, InstanceContext, Logger, StepOutcome, Type};
use std::path::PathBuf;
use std::process::ExitCode;
use tether_fmu::Fmu;

/// Warnings and errors to standard error.
struct Stderr;

impl Sink for Stderr {
    fn write(&self, severity: Severity, category: &str, message: &str) {
        eprintln!("tether-linear: {severity:?} [{category}] {message}");
    }
}

const USAGE: &str = "usage: tether-linear --out FILE.mat [--time T] [name=value ...]\n\
    Sets the FMU's parameters and inputs by name, initializes (and with --time T > 0 steps to T s),\n\
    and writes the linear model A, B, C, D with names, units, operating point and eigenvalues.";

struct Args {
    out: PathBuf,
    time: f64,
    settings: Vec<(String, String)>,
}

fn parse(args: impl Iterator<Item = String>) -> Result<Args, String> {
    let (mut out, mut time, mut settings) = (None, 0.0_f64, Vec::new());
    let mut args = args.peekable();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = args.next().map(PathBuf::from),
            "--time" => {
                let v = args.next().ok_or("--time needs a value")?;
                time = v.parse().map_err(|_| format!("--time {v}: not a number"))?;
                if !(time >= 0.0 && time.is_finite()) {
                    return Err(format!("--time {v}: allowed: a time >= 0 s"));
                }
            }
            "-h" | "--help" => return Err(USAGE.to_string()),
            _ => match a.split_once('=') {
                Some((name, value)) => settings.push((name.to_string(), value.to_string())),
                None => return Err(format!("{a}: expected name=value\n{USAGE}")),
            },
        }
    }
    let out = out.ok_or_else(|| format!("--out FILE.mat is required\n{USAGE}"))?;
    Ok(Args {
        out,
        time,
        settings,
    })
}

/// Set `name` to `value` through the variable table.
fn set(fmu: &mut Fmu, name: &str, value: &str) -> Result<(), String> {
    let table = tether_fmu::interface::table();
    let row = table
        .named(name)
        .ok_or_else(|| format!("{name}: no such variable"))?;
    let bad = || format!("{name} = {value}: not a {} value", row.ty.name());
    match row.ty {
        Type::Real(_) => fmu.set_real(row.vr, value.parse().map_err(|_| bad())?),
        Type::Integer | Type::Enumeration(_) => {
            fmu.set_integer(row.vr, value.parse().map_err(|_| bad())?)
        }
        Type::String => fmu.set_string(row.vr, value),
        Type::Boolean => match value {
            "true" | "1" => fmu.set_boolean(row.vr, true),
            "false" | "0" => fmu.set_boolean(row.vr, false),
            _ => Err(bad()),
        },
    }
}

fn run(args: Args) -> Result<(), String> {
    let log = Logger::new(Some(Box::new(Stderr)), &[], false);
    let mut fmu = Fmu::instantiate(&InstanceContext::default());
    for (name, value) in &args.settings {
        set(&mut fmu, name, value)?;
    }
    fmu.exit_initialization_mode(&log)?;
    if args.time > 0.0 {
        match fmu.do_step(0.0, args.time, &log) {
            StepOutcome::Complete => {}
            StepOutcome::Discard { message, .. }
            | StepOutcome::Error(message)
            | StepOutcome::EarlyReturn {
                reason: message, ..
            } => return Err(message),
        }
    }
    let sim = fmu
        .model()
        .running()
        .ok_or("the model did not initialize")?;
    tether_fmu::analysis::export(sim, &args.out)?;
    println!("{}", args.out.display());
    Ok(())
}

fn main() -> ExitCode {
    match parse(std::env::args().skip(1)).and_then(run) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tether-linear: {e}");
            ExitCode::FAILURE
        }
    }
}
