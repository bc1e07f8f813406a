//! The typed variable table: one row per FMI variable, each naming its
//! value reference, and from it the dispatch of get and set, the range
//! checks, the model description, the documentation and the saving of
//! parameters and inputs.
//!
//! A model keeps its parameters and inputs in one *settings* value `S` and
//! computes its outputs into an *outputs* value `O`. A row reaches its value
//! through plain function pointers, given the row's `index` (for rows
//! generated in families: per end body, per vector component, per profile
//! point), so that a table is data, not code.
//!
//! Value references are a published interface: every row states its own,
//! and inserting a row never renumbers another. A model's ledger test
//! ([`check_ledger`]) fails when a published value reference changes
//! meaning or is reused.

use std::collections::HashMap;
use std::fmt;

use crate::snapshot::{Reader, Writer};
use crate::units;
use crate::variables::{Causality, ScalarVariable, Variability, Versions};

/// A value of a variable, by FMI base type (Enumerations are Integers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// Real (Float64).
    Real(f64),
    /// Integer or Enumeration item (Int32).
    Integer(i32),
    /// Boolean.
    Boolean(bool),
}

impl Value {
    /// The value as a Real (Integers and Booleans converted).
    pub fn real(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => f64::from(i),
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }
    /// The value as an Integer (Reals truncated, Booleans 0/1).
    pub fn integer(self) -> i32 {
        match self {
            Value::Integer(i) => i,
            Value::Real(x) => x as i32,
            Value::Boolean(b) => i32::from(b),
        }
    }
    /// The value as a Boolean (non-zero is true).
    pub fn boolean(self) -> bool {
        match self {
            Value::Boolean(b) => b,
            Value::Integer(i) => i != 0,
            Value::Real(x) => x != 0.0,
        }
    }
}

impl fmt::Display for Value {
    /// As messages and the documentation print it: Reals by [`format_real`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => f.write_str(&format_real(*x)),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
        }
    }
}

/// Plain notation for moderate magnitudes (`-5`, `0.25`, `300000`),
/// exponent notation otherwise (`3.986004418e14`, `1e-12`); `NaN`, `inf`.
pub fn format_real(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The FMI type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    /// Real, with its unit (a name of the unit catalogue, [`crate::units`]).
    Real(&'static str),
    /// Integer.
    Integer,
    /// Boolean.
    Boolean,
    /// Enumeration of the named type (accessed as Integer).
    Enumeration(&'static str),
    /// String (a parameter only: [`Access::Text`]).
    String,
}

impl Type {
    /// The FMI type's name: `Real`, `Integer`, `Boolean`, `Enumeration`.
    pub fn name(self) -> &'static str {
        match self {
            Type::Real(_) => "Real",
            Type::Integer => "Integer",
            Type::Boolean => "Boolean",
            Type::Enumeration(_) => "Enumeration",
            Type::String => "String",
        }
    }
}

/// The supported values of a numeric variable: an interval whose ends may
/// be open.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
    /// `min` itself is excluded.
    pub min_open: bool,
    /// `max` itself is excluded.
    pub max_open: bool,
}

impl Range {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Range {
            min,
            max,
            min_open: false,
            max_open: false,
        }
    }
    /// `(0, max]`.
    pub const fn positive(max: f64) -> Self {
        Range {
            min_open: true,
            ..Range::closed(0.0, max)
        }
    }
    /// `[0, max]`.
    pub const fn non_negative(max: f64) -> Self {
        Range::closed(0.0, max)
    }
    /// `[-limit, limit]`.
    pub const fn symmetric(limit: f64) -> Self {
        Range::closed(-limit, limit)
    }
    /// `[min, max)`.
    pub const fn right_open(min: f64, max: f64) -> Self {
        Range {
            max_open: true,
            ..Range::closed(min, max)
        }
    }

    /// True when `x` is finite and inside the range.
    pub fn contains(&self, x: f64) -> bool {
        let lo = if self.min_open {
            x > self.min
        } else {
            x >= self.min
        };
        let hi = if self.max_open {
            x < self.max
        } else {
            x <= self.max
        };
        x.is_finite() && lo && hi
    }
}

impl fmt::Display for Range {
    /// Interval notation, e.g. `(0, 1e12]`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}, {}{}",
            if self.min_open { '(' } else { '[' },
            format_real(self.min),
            format_real(self.max),
            if self.max_open { ')' } else { ']' }
        )
    }
}

/// Reads a setting's value from the settings, given the row's index.
pub type Getter<S> = fn(&S, usize) -> Value;
/// Writes a setting's value into the settings, given the row's index.
pub type Setter<S> = fn(&mut S, usize, Value);

/// Reads a String setting from the settings.
pub type TextGetter<S> = fn(&S) -> &str;
/// Writes a String setting into the settings.
pub type TextSetter<S> = fn(&mut S, &str);

/// A String parameter's row with its accessors.
pub type TextRow<'a, S, O> = (&'a Row<S, O>, TextGetter<S>, TextSetter<S>);

/// The longest String a setting takes (bytes): far beyond any file path.
pub const MAX_TEXT: usize = 4096;

/// How a row reaches its value, given the row's index.
pub enum Access<S, O> {
    /// A parameter or input, held in the settings.
    Setting {
        /// Read the value.
        get: fn(&S, usize) -> Value,
        /// Write the value (already checked as the table's policy says).
        set: fn(&mut S, usize, Value),
    },
    /// An output, computed into the outputs.
    Output(fn(&O, usize) -> Value),
    /// A String parameter, held in the settings.
    Text {
        /// Read the value.
        get: TextGetter<S>,
        /// Write the value (already checked: [`Row::check_text`]).
        set: TextSetter<S>,
    },
}

/// One variable.
pub struct Row<S, O> {
    /// Value reference: published, never changes meaning.
    pub vr: u32,
    /// Name (structured convention).
    pub name: String,
    /// What it means (units are in `ty`).
    pub description: String,
    /// Parameter, input or output.
    pub causality: Causality,
    /// Fixed, tunable, continuous or discrete.
    pub variability: Variability,
    /// FMI type and unit.
    pub ty: Type,
    /// Start value (parameters and inputs): the value in the default
    /// settings.
    pub start: Option<Value>,
    /// Start value of a String parameter.
    pub start_text: Option<String>,
    /// Supported values (numeric parameters and inputs).
    pub range: Option<Range>,
    /// Where the value is.
    pub access: Access<S, O>,
    /// Passed to the accessors.
    pub index: usize,
    /// An FMI 3.0 array: its length, set by a structural parameter. The
    /// output accessor then gets the element's position (from 0), not
    /// [`Self::index`].
    pub array: Option<ArrayShape<S>>,
    /// Which FMI versions hold the variable.
    pub versions: Versions,
}

/// The length of a one-dimensional array variable.
pub struct ArrayShape<S> {
    /// Value reference of the structural parameter that sets the length.
    pub size_vr: u32,
    /// The length in `settings`.
    pub len: fn(&S) -> usize,
}

// By hand: a derive would ask `S: Copy`.
impl<S> Clone for ArrayShape<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S> Copy for ArrayShape<S> {}

impl<S, O> Row<S, O> {
    fn with(
        vr: u32,
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        ty: Type,
        start: Option<Value>,
        access: Access<S, O>,
    ) -> Self {
        Row {
            vr,
            name: name.into(),
            description: String::new(),
            causality,
            variability,
            ty,
            start,
            start_text: None,
            range: None,
            access,
            index: 0,
            array: None,
            versions: Versions::Both,
        }
    }

    /// An FMI 3.0 structural parameter: an Integer that sets the length of
    /// arrays, settable in Configuration Mode only (FMI 3.0 declares it
    /// UInt64). Its start value is its value in the default settings.
    pub fn structural(
        vr: u32,
        name: impl Into<String>,
        get: fn(&S, usize) -> Value,
        set: fn(&mut S, usize, Value),
    ) -> Self {
        let access = Access::Setting { get, set };
        let mut row = Self::with(
            vr,
            name,
            Causality::StructuralParameter,
            Variability::Fixed,
            Type::Integer,
            None,
            access,
        );
        row.versions = Versions::Fmi3;
        row
    }

    /// An FMI 3.0 output array of `ty` whose length `len` is the value of
    /// the structural parameter `size_vr`; `get` reads element `i` (from
    /// 0). FMI 2.0 holds its elements as numbered scalars instead
    /// ([`Self::fmi2_only`]).
    pub fn output_array(
        vr: u32,
        name: impl Into<String>,
        ty: Type,
        size_vr: u32,
        len: fn(&S) -> usize,
        get: fn(&O, usize) -> Value,
    ) -> Self {
        let mut row = Self::output(vr, name, ty, get);
        row.array = Some(ArrayShape { size_vr, len });
        row.versions = Versions::Fmi3;
        row
    }

    /// Held by FMI 2.0 only: an element of an FMI 3.0 array, as a
    /// numbered scalar.
    pub fn fmi2_only(mut self) -> Self {
        self.versions = Versions::Fmi2;
        self
    }

    /// A String parameter (fixed unless made [`Self::tunable`]); its start
    /// value is its value in the default settings.
    pub fn text(vr: u32, name: impl Into<String>, get: TextGetter<S>, set: TextSetter<S>) -> Self {
        let access = Access::Text { get, set };
        Self::with(
            vr,
            name,
            Causality::Parameter,
            Variability::Fixed,
            Type::String,
            None,
            access,
        )
    }

    /// Check a String value: at most [`MAX_TEXT`] bytes, no control
    /// characters.
    pub fn check_text(&self, value: &str) -> Result<(), String> {
        if value.len() > MAX_TEXT {
            Err(format!(
                "{} is {} bytes long; allowed: at most {MAX_TEXT}",
                self.name,
                value.len()
            ))
        } else if let Some(c) = value.chars().find(|c| c.is_control()) {
            Err(format!(
                "{} = {value:?} holds the control character {c:?}; allowed: printable text",
                self.name
            ))
        } else {
            Ok(())
        }
    }

    /// A fixed parameter. Its start value is its value in the default
    /// settings (`S::default()`, see [`Table::new`]).
    pub fn parameter(
        vr: u32,
        name: impl Into<String>,
        ty: Type,
        get: fn(&S, usize) -> Value,
        set: fn(&mut S, usize, Value),
    ) -> Self {
        let access = Access::Setting { get, set };
        Self::with(
            vr,
            name,
            Causality::Parameter,
            Variability::Fixed,
            ty,
            None,
            access,
        )
    }

    /// A continuous Real input of `unit`; its start value is its value in
    /// the default settings.
    pub fn input(
        vr: u32,
        name: impl Into<String>,
        unit: &'static str,
        get: fn(&S, usize) -> Value,
        set: fn(&mut S, usize, Value),
    ) -> Self {
        let access = Access::Setting { get, set };
        Self::with(
            vr,
            name,
            Causality::Input,
            Variability::Continuous,
            Type::Real(unit),
            None,
            access,
        )
    }

    /// An output: continuous when Real, discrete otherwise.
    pub fn output(vr: u32, name: impl Into<String>, ty: Type, get: fn(&O, usize) -> Value) -> Self {
        let variability = match ty {
            Type::Real(_) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Self::with(
            vr,
            name,
            Causality::Output,
            variability,
            ty,
            None,
            Access::Output(get),
        )
    }

    /// Settable at communication points (parameters).
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// The supported values.
    pub fn range(mut self, range: Range) -> Self {
        self.range = Some(range);
        self
    }

    /// The meaning.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// The start value, for a table built at run time whose default
    /// settings cannot hold it (they are sized by the file it comes from);
    /// [`Table::new`] keeps it.
    pub fn with_start(mut self, value: Value) -> Self {
        self.start = Some(value);
        self
    }

    /// The index handed to the accessors.
    pub fn at(mut self, index: usize) -> Self {
        self.index = index;
        self
    }

    /// The unit, or "" for non-Real variables.
    pub fn unit(&self) -> &'static str {
        match self.ty {
            Type::Real(u) => u,
            _ => "",
        }
    }

    /// The supported values as documented: the interval, `true/false` for
    /// Booleans, "" for outputs.
    pub fn allowed(&self) -> String {
        match (self.ty, self.range) {
            (Type::Boolean, _) if self.causality != Causality::Output => "true/false".into(),
            (_, Some(r)) => r.to_string(),
            _ => String::new(),
        }
    }

    /// `value` is supported (finite, within the range; any Boolean).
    pub fn accepts(&self, value: Value) -> bool {
        match (value, self.range) {
            (Value::Boolean(_), _) => true,
            (Value::Real(x), _) if !x.is_finite() => false,
            (v, Some(r)) => r.contains(v.real()),
            (_, None) => true,
        }
    }

    /// The message for an unsupported `value`: the variable, the value and
    /// the supported range, with units.
    pub fn refusal(&self, value: Value) -> String {
        let unit = match self.unit() {
            "" | "1" => String::new(),
            u => format!(" {u}"),
        };
        format!(
            "{} = {value}{unit} is outside the allowed range {}{unit}",
            self.name,
            self.allowed()
        )
    }

    /// Check `value` against the range: `Err` with [`Self::refusal`].
    pub fn check(&self, value: Value) -> Result<(), String> {
        if self.accepts(value) {
            Ok(())
        } else {
            Err(self.refusal(value))
        }
    }

    /// Whether a set checks the value at once. Inputs, tunable parameters,
    /// non-Real parameters and values that are not numbers are checked at
    /// the set; a fixed Real parameter holding a finite value is checked at
    /// the end of initialization, so that related parameters can be set in
    /// any order.
    pub fn checked_when_set(&self, value: Value) -> bool {
        let finite_real = matches!(value, Value::Real(x) if x.is_finite());
        self.causality == Causality::Input
            || self.variability == Variability::Tunable
            || !matches!(self.ty, Type::Real(_))
            || !finite_real
    }

    /// The base type of the FMI calls that reach this row.
    pub fn base(&self) -> Base {
        match self.ty {
            Type::Real(_) => Base::Real,
            Type::Integer | Type::Enumeration(_) => Base::Integer,
            Type::Boolean => Base::Boolean,
            Type::String => Base::String,
        }
    }

    /// The row as a model-description variable.
    pub fn scalar_variable(&self) -> ScalarVariable {
        let v = match self.ty {
            Type::Real(unit) => {
                let v = ScalarVariable::real(&self.name, self.vr).unit(unit);
                match units::default_display_unit(unit) {
                    Some(d) => v.display_unit(d),
                    None => v,
                }
            }
            Type::Integer => {
                let v = ScalarVariable::integer(&self.name, self.vr);
                // Integer parameters declare their range (as importers
                // show it); Reals are checked by the model instead.
                match (self.range, self.causality) {
                    (Some(r), Causality::Parameter | Causality::StructuralParameter) => {
                        v.min(r.min as i32).max(r.max as i32)
                    }
                    _ => v,
                }
            }
            Type::Boolean => ScalarVariable::boolean(&self.name, self.vr),
            Type::Enumeration(t) => ScalarVariable::enumeration(&self.name, self.vr, t),
            Type::String => ScalarVariable::string(&self.name, self.vr),
        };
        let v = match self.start {
            Some(Value::Real(x)) => v.start(x),
            Some(Value::Integer(i)) => v.start(i),
            Some(Value::Boolean(b)) => v.start(b),
            None => match &self.start_text {
                Some(t) => v.start(t.as_str()),
                None => v,
            },
        };
        let v = v
            .causality(self.causality)
            .variability(self.variability)
            .description(&self.description);
        match &self.array {
            Some(shape) => v.dimensions(&[shape.size_vr]),
            None => v.versions(self.versions),
        }
    }
}

/// A parameter as data, for the `const` tables of a model: value
/// reference, name, type, supported range, accessors, meaning.
pub struct ParameterSpec<S> {
    /// Value reference.
    pub vr: u32,
    /// Name.
    pub name: &'static str,
    /// FMI type and unit.
    pub ty: Type,
    /// Supported values.
    pub range: Option<Range>,
    /// Read and write the value.
    pub access: (Getter<S>, Setter<S>),
    /// Settable at communication points.
    pub tunable: bool,
    /// Meaning.
    pub description: &'static str,
}

impl<S> ParameterSpec<S> {
    /// A fixed Real parameter of `unit` supporting `range`.
    pub const fn real(
        vr: u32,
        name: &'static str,
        unit: &'static str,
        range: Range,
        access: (Getter<S>, Setter<S>),
        description: &'static str,
    ) -> Self {
        ParameterSpec {
            vr,
            name,
            ty: Type::Real(unit),
            range: Some(range),
            access,
            tunable: false,
            description,
        }
    }

    /// The same parameter, settable at communication points.
    pub const fn tunable(self) -> Self {
        ParameterSpec {
            tunable: true,
            ..self
        }
    }

    /// The table row.
    pub fn row<O>(&self) -> Row<S, O> {
        let (get, set) = self.access;
        let row = Row::parameter(self.vr, self.name, self.ty, get, set).describe(self.description);
        let row = match self.range {
            Some(r) => row.range(r),
            None => row,
        };
        if self.tunable {
            row.tunable()
        } else {
            row
        }
    }
}

/// An output as data, for the `const` tables of a model: value reference,
/// name, type, accessor, meaning.
pub struct OutputSpec<O> {
    /// Value reference.
    pub vr: u32,
    /// Name.
    pub name: &'static str,
    /// FMI type and unit.
    pub ty: Type,
    /// Read the value.
    pub get: fn(&O, usize) -> Value,
    /// Meaning.
    pub description: &'static str,
}

impl<O> OutputSpec<O> {
    /// An output.
    pub const fn new(
        vr: u32,
        name: &'static str,
        ty: Type,
        get: fn(&O, usize) -> Value,
        description: &'static str,
    ) -> Self {
        OutputSpec {
            vr,
            name,
            ty,
            get,
            description,
        }
    }

    /// The table row.
    pub fn row<S>(&self) -> Row<S, O> {
        Row::output(self.vr, self.name, self.ty, self.get).describe(self.description)
    }
}

/// The FMI access type of a row: the get/set calls that reach it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// Real (Float64) calls.
    Real,
    /// Integer (Int32) calls, for Integers and Enumerations.
    Integer,
    /// Boolean calls.
    Boolean,
    /// String calls.
    String,
}

/// The variable table of one FMU: its rows in model-description order,
/// indexed by value reference.
pub struct Table<S, O> {
    rows: Vec<Row<S, O>>,
    /// `(value reference, row index)`, sorted by value reference.
    by_vr: Vec<(u32, usize)>,
}

impl<S: Default, O> Table<S, O> {
    /// A table of `rows`; the start value of each parameter and input is
    /// its value in `S::default()`, so that defaults are stated once, with
    /// the model's settings. Panics on a duplicate value reference or name,
    /// or a unit the catalogue does not know: the table is the program's
    /// own data, checked by each model's tests, never input.
    pub fn new(mut rows: Vec<Row<S, O>>) -> Self {
        let defaults = S::default();
        for row in &mut rows {
            match row.access {
                Access::Setting { get, .. } if row.start.is_none() => {
                    row.start = Some(get(&defaults, row.index))
                }
                Access::Setting { .. } => {}
                Access::Text { get, .. } => row.start_text = Some(get(&defaults).to_owned()),
                Access::Output(_) => {}
            }
        }
        let mut by_vr: Vec<(u32, usize)> =
            rows.iter().enumerate().map(|(i, r)| (r.vr, i)).collect();
        by_vr.sort_unstable();
        if let Some(w) = by_vr.windows(2).find(|w| w[0].0 == w[1].0) {
            panic!(
                "value reference {} is used by {:?} and {:?}",
                w[0].0, rows[w[0].1].name, rows[w[1].1].name
            );
        }
        let mut names: Vec<&str> = rows.iter().map(|r| r.name.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            panic!("variable {:?} is declared twice", w[0]);
        }
        for row in &rows {
            assert!(
                units::is_known(row.unit()) || row.unit().is_empty(),
                "{}: unknown unit {:?}",
                row.name,
                row.unit()
            );
        }
        Table { rows, by_vr }
    }
}

impl<S, O> Table<S, O> {
    /// The rows, in model-description order.
    pub fn rows(&self) -> &[Row<S, O>] {
        &self.rows
    }

    /// The row of value reference `vr`.
    pub fn row(&self, vr: u32) -> Option<&Row<S, O>> {
        self.by_vr
            .binary_search_by_key(&vr, |&(v, _)| v)
            .ok()
            .map(|k| &self.rows[self.by_vr[k].1])
    }

    /// The row named `name`.
    pub fn named(&self, name: &str) -> Option<&Row<S, O>> {
        self.rows.iter().find(|r| r.name == name)
    }

    /// The rows held in the settings (parameters and inputs).
    pub fn settings(&self) -> impl Iterator<Item = (&Row<S, O>, Getter<S>, Setter<S>)> {
        self.rows.iter().filter_map(|r| match r.access {
            Access::Setting { get, set } => Some((r, get, set)),
            Access::Output(_) | Access::Text { .. } => None,
        })
    }

    /// The String parameters.
    pub fn texts(&self) -> impl Iterator<Item = TextRow<'_, S, O>> {
        self.rows.iter().filter_map(|r| match r.access {
            Access::Text { get, set } => Some((r, get, set)),
            _ => None,
        })
    }

    /// The model-description variables, in table order.
    pub fn scalar_variables(&self) -> Vec<ScalarVariable> {
        self.rows.iter().map(Row::scalar_variable).collect()
    }

    /// The units the rows use, in first-use order.
    pub fn units(&self) -> Vec<&'static str> {
        let mut used = Vec::new();
        for u in self.rows.iter().map(Row::unit).filter(|u| !u.is_empty()) {
            if !used.contains(&u) {
                used.push(u);
            }
        }
        used
    }

    /// The refusal of every parameter and input whose value is unsupported,
    /// in table order.
    pub fn unsupported(&self, settings: &S) -> Vec<String> {
        self.settings()
            .filter_map(|(row, get, _)| row.check(get(settings, row.index)).err())
            .collect()
    }

    fn typed(&self, vr: u32, base: Base) -> Result<&Row<S, O>, String> {
        match self.row(vr) {
            Some(row) if row.base() == base => Ok(row),
            Some(row) => Err(format!(
                "value reference {vr} ({}) is not a {base:?} variable",
                row.name
            )),
            None => Err(format!("unknown value reference {vr}")),
        }
    }

    /// Write every parameter and input, typed, in table order.
    pub fn save(&self, settings: &S, w: &mut Writer) {
        for (row, get, _) in self.settings() {
            match get(settings, row.index) {
                Value::Real(x) => w.f64(x),
                Value::Integer(i) => w.i32(i),
                Value::Boolean(b) => w.bool(b),
            }
        }
        for (_, get, _) in self.texts() {
            w.bytes(get(settings).as_bytes());
        }
    }

    /// Read what [`Self::save`] wrote into `settings`. With `checked`, every
    /// value must be supported (a state saved after initialization); before
    /// initialization a fixed Real parameter may hold any finite value, as
    /// when it was set.
    pub fn load(&self, settings: &mut S, r: &mut Reader, checked: bool) -> Result<(), String> {
        for (row, _, set) in self.settings() {
            let value = match row.base() {
                Base::Real => Value::Real(r.f64()?),
                Base::Integer => Value::Integer(r.i32()?),
                Base::Boolean => Value::Boolean(r.bool()?),
                Base::String => continue,
            };
            if checked || row.checked_when_set(value) {
                row.check(value)
                    .map_err(|e| format!("saved state holds {e}"))?;
            }
            set(settings, row.index, value);
        }
        for (row, _, set) in self.texts() {
            let text = std::str::from_utf8(r.bytes()?)
                .map_err(|_| format!("saved state holds {} that is not UTF-8", row.name))?
                .to_owned();
            row.check_text(&text)
                .map_err(|e| format!("saved state holds {e}"))?;
            set(settings, &text);
        }
        Ok(())
    }
}

impl<S, O> Table<S, O> {
    /// The row of `vr` when FMI calls of type `base` may read it.
    pub fn readable(&self, vr: u32, base: Base) -> Result<&Row<S, O>, String> {
        self.typed(vr, base)
    }

    /// The row of `vr` and its setter when FMI calls of type `base` may
    /// write it.
    pub fn writable(&self, vr: u32, base: Base) -> Result<(&Row<S, O>, Setter<S>), String> {
        let row = self.typed(vr, base)?;
        match row.access {
            Access::Setting { set, .. } => Ok((row, set)),
            Access::Output(_) | Access::Text { .. } => {
                Err(format!("{} is an output and cannot be set", row.name))
            }
        }
    }

    /// The String parameter of `vr` and its accessors.
    pub fn text(&self, vr: u32) -> Result<TextRow<'_, S, O>, String> {
        let row = self.typed(vr, Base::String)?;
        match row.access {
            Access::Text { get, set } => Ok((row, get, set)),
            _ => Err(format!("{} is not a String parameter", row.name)),
        }
    }
}

/// Check a table against its committed ledger of published variables.
///
/// The ledger has one line per variable ever published: `vr`, `name`,
/// `type`, `causality`, tab-separated, optionally a fifth field `retired`;
/// `#` starts a comment. Fails when a variable's value reference, type or
/// causality differs from its ledger line, when a value reference of the
/// ledger is used by another name, when a published variable is missing
/// from the table without being retired, or when a table variable is not
/// in the ledger yet (append the printed line to publish it).
pub fn check_ledger<S, O>(table: &Table<S, O>, ledger: &str) -> Result<(), Vec<String>> {
    let mut problems = Vec::new();
    let mut published: HashMap<u32, (String, String, String, bool)> = HashMap::new();
    for (n, line) in ledger.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim_end();
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        let vr = f.first().and_then(|v| v.parse::<u32>().ok());
        match (vr, f.len()) {
            (Some(vr), 4 | 5) => {
                let retired = f.get(4) == Some(&"retired");
                let entry = (f[1].to_owned(), f[2].to_owned(), f[3].to_owned(), retired);
                if published.insert(vr, entry).is_some() {
                    problems.push(format!("ledger line {}: value reference {vr} appears twice", n + 1));
                }
            }
            _ => problems.push(format!("ledger line {} is not `vr<TAB>name<TAB>type<TAB>causality[<TAB>retired]`: {line:?}", n + 1)),
        }
    }
    for row in table.rows() {
        let line = ledger_line(row);
        if row.vr == crate::variables::TIME_VR {
            problems.push(format!(
                "{} uses value reference {}, which is reserved for FMI 3.0's independent variable `time`: give it another",
                row.name, row.vr
            ));
        }
        match published.get(&row.vr) {
            None => problems.push(format!("{} (vr {}) is not in the ledger yet: append the line {line:?}", row.name, row.vr)),
            Some((name, _, _, _)) if *name != row.name => problems.push(format!(
                "value reference {} was published for {name:?} and is now used by {:?}: a published value reference never changes meaning; give {:?} a new one",
                row.vr, row.name, row.name
            )),
            Some((_, ty, causality, retired)) => {
                if *retired {
                    problems.push(format!("{} (vr {}) is marked retired in the ledger", row.name, row.vr));
                }
                let now = ledger_type(row);
                if *ty != now || *causality != row.causality.as_str() {
                    problems.push(format!(
                        "{} (vr {}) was published as {ty} {causality} and is now {now} {}",
                        row.name, row.vr, row.causality
                    ));
                }
            }
        }
    }
    for (vr, (name, _, _, retired)) in &published {
        if !retired && table.row(*vr).is_none() {
            problems.push(format!("{name} (vr {vr}) was published and is gone: keep it, or mark its ledger line retired"));
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        problems.sort();
        Err(problems)
    }
}

/// The ledger line of a row: `vr<TAB>name<TAB>type<TAB>causality`.
pub fn ledger_line<S, O>(row: &Row<S, O>) -> String {
    format!(
        "{}\t{}\t{}\t{}",
        row.vr,
        row.name,
        ledger_type(row),
        row.causality
    )
}

/// A row's type in the ledger: its FMI type's name; an array's with `[]`;
/// a structural parameter is FMI 3.0's UInt64 (held as an Integer).
fn ledger_type<S, O>(row: &Row<S, O>) -> String {
    let ty = match row.causality {
        Causality::StructuralParameter => "UInt64",
        _ => row.ty.name(),
    };
    let brackets = if row.array.is_some() { "[]" } else { "" };
    format!("{ty}{brackets}")
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Settings {
        mass: [f64; 2],
        count: i32,
        on: bool,
        force: f64,
        label: String,
    }

    impl Default for Settings {
        fn default() -> Self {
            Settings {
                mass: [1.0; 2],
                count: 2,
                on: true,
                force: 0.0,
                label: "out.mat".into(),
            }
        }
    }

    fn table() -> Table<Settings, f64> {
        let mut rows = Vec::new();
        for (e, vr) in [(0, 10), (1, 20)] {
            rows.push(
                Row::parameter(
                    vr,
                    format!("end{e}.mass"),
                    Type::Real("kg"),
                    |s: &Settings, i| Value::Real(s.mass[i]),
                    |s, i, v| s.mass[i] = v.real(),
                )
                .range(Range::positive(1e3))
                .at(e),
            );
        }
        rows.push(
            Row::parameter(
                3,
                "count",
                Type::Integer,
                |s: &Settings, _| Value::Integer(s.count),
                |s, _, v| s.count = v.integer(),
            )
            .range(Range::closed(1.0, 5.0)),
        );
        rows.push(Row::parameter(
            4,
            "on",
            Type::Boolean,
            |s: &Settings, _| Value::Boolean(s.on),
            |s, _, v| s.on = v.boolean(),
        ));
        rows.push(
            Row::input(
                100,
                "force",
                "N",
                |s: &Settings, _| Value::Real(s.force),
                |s, _, v| s.force = v.real(),
            )
            .range(Range::symmetric(1e12)),
        );
        rows.push(Row::output(200, "y", Type::Real("m"), |o: &f64, _| {
            Value::Real(*o)
        }));
        rows.push(Row::text(
            5,
            "label",
            |s: &Settings| &s.label,
            |s, v| s.label = v.to_owned(),
        ));
        Table::new(rows)
    }

    /// A String parameter: its start is the default's, it is reached by
    /// the String calls only, saved with the settings, and refused with
    /// its name when too long or holding control characters.
    #[test]
    fn string_parameters_have_their_start_accessors_and_checks() {
        let t = table();
        let row = t.row(5).expect("label");
        assert_eq!(row.start_text.as_deref(), Some("out.mat"));
        assert_eq!(row.base(), Base::String);
        assert!(t.writable(5, Base::Real).is_err());
        let (row, get, set) = t.text(5).expect("a String parameter");
        let mut s = Settings::default();
        set(&mut s, "/tmp/model 1.mat");
        assert_eq!(get(&s), "/tmp/model 1.mat");
        let e = row.check_text("a\nb").unwrap_err();
        assert!(
            e.contains("label") && e.contains("control character"),
            "{e}"
        );
        let e = row.check_text(&"x".repeat(MAX_TEXT + 1)).unwrap_err();
        assert!(
            e.contains("label is 4097 bytes long; allowed: at most 4096"),
            "{e}"
        );
        assert!(t.text(3).is_err());
        let mut bytes = Vec::new();
        t.save(&s, &mut Writer::new(&mut bytes));
        let mut back = Settings::default();
        let mut r = Reader::new(&bytes);
        t.load(&mut back, &mut r, true).expect("round trip");
        r.finish().expect("all read");
        assert_eq!(back.label, "/tmp/model 1.mat");
        let v = row.scalar_variable();
        assert_eq!(v.name, "label");
    }

    #[test]
    fn families_reach_their_own_element_and_messages_name_value_and_range() {
        let t = table();
        let mut s = Settings::default();
        assert_eq!(t.row(3).and_then(|r| r.start), Some(Value::Integer(2)));
        assert_eq!(t.row(100).and_then(|r| r.start), Some(Value::Real(0.0)));
        let (row, set) = t.writable(20, Base::Real).unwrap();
        set(&mut s, row.index, Value::Real(7.0));
        assert_eq!(s.mass, [1.0, 7.0]);
        assert_eq!(
            row.refusal(Value::Real(-1.0)),
            "end1.mass = -1 kg is outside the allowed range (0, 1000] kg"
        );
        assert!(!row.checked_when_set(Value::Real(-1.0)));
        assert!(row.checked_when_set(Value::Real(f64::NAN)));
        assert!(!row.accepts(Value::Real(f64::INFINITY)));
        s.count = 9;
        assert_eq!(
            t.unsupported(&s),
            vec!["count = 9 is outside the allowed range [1, 5]".to_owned()]
        );
        assert!(t
            .writable(200, Base::Real)
            .err()
            .unwrap_or_default()
            .contains("output"));
        assert!(t
            .writable(3, Base::Real)
            .err()
            .unwrap_or_default()
            .contains("not a Real"));
        assert!(t.row(999).is_none());
        assert_eq!(t.units(), ["kg", "N", "m"]);
    }

    #[test]
    fn settings_round_trip_and_checked_loads_refuse_unsupported_values() {
        let t = table();
        let mut s = Settings::default();
        s.mass[1] = -3.0;
        s.force = 2.5;
        let mut out = Vec::new();
        t.save(&s, &mut Writer::new(&mut out));
        let mut back = Settings::default();
        t.load(&mut back, &mut Reader::new(&out), false).unwrap();
        assert_eq!((back.mass, back.force, back.count), ([1.0, -3.0], 2.5, 2));
        let e = t.load(&mut back, &mut Reader::new(&out), true).unwrap_err();
        assert!(e.contains("saved state holds end1.mass = -3 kg"), "{e}");
    }

    #[test]
    fn the_ledger_guards_published_value_references() {
        let t = table();
        let ledger: String = t.rows().iter().map(|r| ledger_line(r) + "\n").collect();
        assert_eq!(check_ledger(&t, &ledger), Ok(()));
        let moved = ledger.replace("10\tend0.mass", "11\tend0.mass");
        let e = check_ledger(&t, &moved).unwrap_err().join("\n");
        assert!(
            e.contains("end0.mass (vr 10) is not in the ledger")
                && e.contains("end0.mass (vr 11) was published and is gone"),
            "{e}"
        );
        let reused = ledger.replace("3\tcount", "3\tcounter");
        assert!(check_ledger(&t, &reused)
            .unwrap_err()
            .join("\n")
            .contains("was published for \"counter\""));
        let retyped = ledger.replace("3\tcount\tInteger", "3\tcount\tReal");
        assert!(check_ledger(&t, &retyped)
            .unwrap_err()
            .join("\n")
            .contains("published as Real parameter"));
        let retired = format!("{ledger}7\told\tReal\toutput\tretired\n");
        assert_eq!(check_ledger(&t, &retired), Ok(()));
    }

    /// Value reference 0 is FMI 3.0's `time` in every FMU: a row that takes
    /// it is refused, even when the ledger has published it.
    #[test]
    fn the_ledger_keeps_value_reference_0_for_time() {
        let t: Table<Settings, f64> = Table::new(vec![Row::parameter(
            crate::variables::TIME_VR,
            "clock",
            Type::Integer,
            |s: &Settings, _| Value::Integer(s.count),
            |s, _, v| s.count = v.integer(),
        )]);
        let ledger: String = t.rows().iter().map(|r| ledger_line(r) + "\n").collect();
        let e = check_ledger(&t, &ledger).unwrap_err().join("\n");
        assert!(
            e.contains("clock uses value reference 0, which is reserved"),
            "{e}"
        );
    }
}
