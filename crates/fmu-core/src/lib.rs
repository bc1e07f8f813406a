//! The FMI-version-neutral core of the project's FMUs.
//!
//! A model crate depends on this crate alone. It declares its variables in
//! a [`table::Table`] (one row per variable, each naming its value
//! reference) and implements [`Model`]; [`Component`] turns it into a
//! [`cosim::CoSimulation`], the contract every FMI face drives. The faces
//! (the `fmi2` and `fmi3` crates, with what both share in `fmi-abi`) hold
//! only their version's C ABI, state machine and XML schema.
//!
//! - [`table`]: the typed variable table, range checks, the value-reference
//!   ledger check;
//! - [`variables`]: the model description every face renders;
//! - [`units`]: the unit catalogue;
//! - [`logger`]: categories, filtering and severities of log messages;
//! - [`snapshot`]: the one binary encoding of FMU states and its frame;
//! - [`guard`]: the panic guard of every entry point;
//!
//! Deterministic FMU archives are the `fmu-package` crate's (the packer's
//! only), and what the faces' `modelDescription.xml` writers share is the
//! `fmu-xml` crate's.

#![warn(missing_docs)]

pub mod component;
pub mod cosim;
pub mod guard;
pub mod logger;
pub mod snapshot;
pub mod table;
pub mod units;
pub mod variables;

pub use component::{Component, Model};
pub use cosim::{CoSimulation, Experiment, InstanceContext, StepOutcome};
pub use logger::{Logger, Severity};
pub use table::{Range, Row, Table, Type, Value};
