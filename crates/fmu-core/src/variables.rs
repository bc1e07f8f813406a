//! The interface description: units, types, log categories and the table of
//! scalar variables, from which `modelDescription.xml` is generated and
//! against which every get/set call is checked.
//!
//! The table is the single source of truth. [`ModelInfo::validate`] checks it
//! against the rules of FMI 2.0 section 2.2.7 (legal causality, variability
//! and initial combinations, start values, declared units and types).

use std::collections::HashSet;
use std::fmt;

/// `causality` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Independent parameter set by the environment.
    Parameter,
    /// Parameter computed from other parameters during initialization.
    CalculatedParameter,
    /// Value provided from outside.
    Input,
    /// Value provided to the outside.
    Output,
    /// Internal value, readable for debugging.
    Local,
    /// The independent variable (time). Not used by co-simulation slaves.
    Independent,
    /// FMI 3.0: a parameter that sets the size of arrays
    /// ([`ScalarVariable::dimensions`]), settable in Configuration Mode
    /// only. FMI 2.0 has none: such a variable is [`Versions::Fmi3`].
    StructuralParameter,
}

impl Causality {
    /// The XML attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
            Causality::StructuralParameter => "structuralParameter",
        }
    }
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// `variability` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Changes only at communication points when the environment sets it.
    Tunable,
    /// Changes only at communication points / events.
    Discrete,
    /// Changes continuously (Real only).
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl fmt::Display for Variability {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// `initial` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// The start value is a guess that initialization may change.
    Approx,
    /// Computed during initialization; no start value.
    Calculated,
}

impl Initial {
    /// The XML attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

impl fmt::Display for Initial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The FMI base type through which a variable is accessed
/// (Enumerations go through the Integer calls).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// Real numbers (FMI 2.0 Real, FMI 3.0 Float64).
    Real,
    /// Integers (FMI 2.0 Integer, FMI 3.0 Int32), Enumerations included.
    Integer,
    /// Booleans.
    Boolean,
    /// Strings.
    String,
}

impl fmt::Display for BaseType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        })
    }
}

/// Type-specific data of a scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub enum VariableType {
    /// `<Real>`.
    Real {
        /// Declared unit name (must be in [`ModelInfo::unit_definitions`]).
        unit: Option<String>,
        /// Declared display unit of `unit`.
        display_unit: Option<String>,
        /// Minimum value.
        min: Option<f64>,
        /// Maximum value.
        max: Option<f64>,
        /// Start value.
        start: Option<f64>,
    },
    /// `<Integer>`.
    Integer {
        /// Minimum value.
        min: Option<i32>,
        /// Maximum value.
        max: Option<i32>,
        /// Start value.
        start: Option<i32>,
    },
    /// `<Boolean>`.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
    /// `<Enumeration>`, accessed through the Integer calls.
    Enumeration {
        /// Name of an [`EnumerationType`] in [`ModelInfo::type_definitions`].
        declared_type: String,
        /// Minimum value.
        min: Option<i32>,
        /// Maximum value.
        max: Option<i32>,
        /// Start value (an item value).
        start: Option<i32>,
    },
    /// `<String>`.
    String {
        /// Start value.
        start: Option<String>,
    },
}

impl VariableType {
    /// The FMI access type.
    pub fn base_type(&self) -> BaseType {
        match self {
            VariableType::Real { .. } => BaseType::Real,
            VariableType::Integer { .. } | VariableType::Enumeration { .. } => BaseType::Integer,
            VariableType::Boolean { .. } => BaseType::Boolean,
            VariableType::String { .. } => BaseType::String,
        }
    }

    /// Whether a start value is given.
    pub fn has_start(&self) -> bool {
        match self {
            VariableType::Real { start, .. } => start.is_some(),
            VariableType::Integer { start, .. } | VariableType::Enumeration { start, .. } => {
                start.is_some()
            }
            VariableType::Boolean { start } => start.is_some(),
            VariableType::String { start } => start.is_some(),
        }
    }

    /// The XML element name.
    pub fn element_name(&self) -> &'static str {
        match self {
            VariableType::Real { .. } => "Real",
            VariableType::Integer { .. } => "Integer",
            VariableType::Boolean { .. } => "Boolean",
            VariableType::Enumeration { .. } => "Enumeration",
            VariableType::String { .. } => "String",
        }
    }
}

/// A start value for the builder method [`ScalarVariable::start`].
#[derive(Clone, Debug, PartialEq)]
pub enum StartValue {
    /// For Real variables.
    Real(f64),
    /// For Integer and Enumeration variables.
    Integer(i32),
    /// For Boolean variables.
    Boolean(bool),
    /// For String variables.
    String(String),
}

impl From<f64> for StartValue {
    fn from(v: f64) -> Self {
        StartValue::Real(v)
    }
}
impl From<i32> for StartValue {
    fn from(v: i32) -> Self {
        StartValue::Integer(v)
    }
}
impl From<bool> for StartValue {
    fn from(v: bool) -> Self {
        StartValue::Boolean(v)
    }
}
impl From<&str> for StartValue {
    fn from(v: &str) -> Self {
        StartValue::String(v.to_owned())
    }
}

/// The value reference of FMI 3.0's independent variable `time` (s), which
/// the FMI 3.0 face declares in every model description. No table row may
/// use it ([`crate::table::check_ledger`] says so): FMI 2.0 has no such
/// variable, and value references mean the same in both faces.
pub const TIME_VR: u32 = 0;

/// One `<ScalarVariable>`.
///
/// Build with the constructors and builder methods, e.g.
/// `ScalarVariable::real("mass", 1).causality(Causality::Parameter)
/// .variability(Variability::Fixed).unit("kg").start(1.0)`.
/// The builder methods panic when used on a variable of the wrong type
/// (a programming error that the crate's tests catch at build time).
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    /// Unique name (structured naming convention).
    pub name: String,
    /// Unique value reference.
    pub value_reference: u32,
    /// Optional description.
    pub description: Option<String>,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Explicit `initial`; `None` means the default of the FMI 2.0 table.
    pub initial: Option<Initial>,
    /// Type-specific data.
    pub kind: VariableType,
    /// FMI 3.0 arrays: the value reference of the structural parameter
    /// that sizes each dimension; empty for a scalar.
    pub dimensions: Vec<u32>,
    /// Which FMI versions' model descriptions hold the variable.
    pub versions: Versions,
}

/// Which FMI versions' model descriptions and faces hold a variable.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Versions {
    /// FMI 2.0 and FMI 3.0 (every scalar of both).
    #[default]
    Both,
    /// FMI 2.0 only: the numbered scalars (`tension.profile[3]`) that FMI
    /// 3.0 holds as one array.
    Fmi2,
    /// FMI 3.0 only: arrays and the structural parameters sizing them.
    Fmi3,
}

impl Versions {
    /// Held by FMI 2.0.
    pub fn fmi2(self) -> bool {
        self != Versions::Fmi3
    }

    /// Held by FMI 3.0.
    pub fn fmi3(self) -> bool {
        self != Versions::Fmi2
    }
}

impl ScalarVariable {
    fn new(name: &str, vr: u32, kind: VariableType, variability: Variability) -> Self {
        ScalarVariable {
            name: name.to_owned(),
            value_reference: vr,
            description: None,
            causality: Causality::Local,
            variability,
            initial: None,
            kind,
            dimensions: Vec::new(),
            versions: Versions::Both,
        }
    }

    /// An array with one dimension per structural parameter of
    /// `sizes` (value references); an FMI 3.0 variable.
    pub fn dimensions(mut self, sizes: &[u32]) -> Self {
        self.dimensions = sizes.to_vec();
        self.versions = Versions::Fmi3;
        self
    }

    /// Held by the model descriptions of `versions` only.
    pub fn versions(mut self, versions: Versions) -> Self {
        self.versions = versions;
        self
    }

    /// A Real variable (causality local, variability continuous until changed).
    pub fn real(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VariableType::Real {
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                start: None,
            },
            Variability::Continuous,
        )
    }

    /// An Integer variable (causality local, variability discrete until changed).
    pub fn integer(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VariableType::Integer {
                min: None,
                max: None,
                start: None,
            },
            Variability::Discrete,
        )
    }

    /// A Boolean variable (causality local, variability discrete until changed).
    pub fn boolean(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VariableType::Boolean { start: None },
            Variability::Discrete,
        )
    }

    /// An Enumeration variable of the declared type `declared_type`.
    pub fn enumeration(name: &str, vr: u32, declared_type: &str) -> Self {
        Self::new(
            name,
            vr,
            VariableType::Enumeration {
                declared_type: declared_type.to_owned(),
                min: None,
                max: None,
                start: None,
            },
            Variability::Discrete,
        )
    }

    /// A String variable (causality local, variability discrete until changed).
    pub fn string(name: &str, vr: u32) -> Self {
        Self::new(
            name,
            vr,
            VariableType::String { start: None },
            Variability::Discrete,
        )
    }

    /// A fixed parameter: causality parameter, variability fixed.
    pub fn parameter(self) -> Self {
        self.causality(Causality::Parameter)
            .variability(Variability::Fixed)
    }

    /// A tunable parameter: causality parameter, variability tunable.
    pub fn tunable(self) -> Self {
        self.causality(Causality::Parameter)
            .variability(Variability::Tunable)
    }

    /// An input (variability unchanged: continuous for Real, discrete otherwise).
    pub fn input(self) -> Self {
        self.causality(Causality::Input)
    }

    /// An output (variability unchanged: continuous for Real, discrete otherwise).
    pub fn output(self) -> Self {
        self.causality(Causality::Output)
    }

    /// Set the causality.
    pub fn causality(mut self, c: Causality) -> Self {
        self.causality = c;
        self
    }

    /// Set the variability.
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }

    /// Set `initial` explicitly.
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }

    /// Set the description.
    pub fn description(mut self, d: &str) -> Self {
        self.description = Some(d.to_owned());
        self
    }

    /// Set the unit (Real only).
    pub fn unit(mut self, u: &str) -> Self {
        match &mut self.kind {
            VariableType::Real { unit, .. } => *unit = Some(u.to_owned()),
            _ => panic!("unit on non-Real variable {}", self.name),
        }
        self
    }

    /// Set the display unit (Real only).
    pub fn display_unit(mut self, u: &str) -> Self {
        match &mut self.kind {
            VariableType::Real { display_unit, .. } => *display_unit = Some(u.to_owned()),
            _ => panic!("displayUnit on non-Real variable {}", self.name),
        }
        self
    }

    /// Set the minimum (Real: `f64` or `i32`; Integer/Enumeration: `i32`).
    pub fn min(mut self, v: impl Into<StartValue>) -> Self {
        match (&mut self.kind, v.into()) {
            (VariableType::Real { min, .. }, StartValue::Real(x)) => *min = Some(x),
            (VariableType::Real { min, .. }, StartValue::Integer(x)) => *min = Some(f64::from(x)),
            (VariableType::Integer { min, .. }, StartValue::Integer(x))
            | (VariableType::Enumeration { min, .. }, StartValue::Integer(x)) => *min = Some(x),
            (_, other) => panic!("min {other:?} does not fit variable {}", self.name),
        }
        self
    }

    /// Set the maximum (Real: `f64` or `i32`; Integer/Enumeration: `i32`).
    pub fn max(mut self, v: impl Into<StartValue>) -> Self {
        match (&mut self.kind, v.into()) {
            (VariableType::Real { max, .. }, StartValue::Real(x)) => *max = Some(x),
            (VariableType::Real { max, .. }, StartValue::Integer(x)) => *max = Some(f64::from(x)),
            (VariableType::Integer { max, .. }, StartValue::Integer(x))
            | (VariableType::Enumeration { max, .. }, StartValue::Integer(x)) => *max = Some(x),
            (_, other) => panic!("max {other:?} does not fit variable {}", self.name),
        }
        self
    }

    /// Set the start value; its Rust type must match the variable type
    /// (`f64` or `i32` for Real, `i32` for Integer/Enumeration, `bool`,
    /// `&str`).
    pub fn start(mut self, v: impl Into<StartValue>) -> Self {
        match (&mut self.kind, v.into()) {
            (VariableType::Real { start, .. }, StartValue::Real(x)) => *start = Some(x),
            (VariableType::Real { start, .. }, StartValue::Integer(x)) => {
                *start = Some(f64::from(x))
            }
            (VariableType::Integer { start, .. }, StartValue::Integer(x))
            | (VariableType::Enumeration { start, .. }, StartValue::Integer(x)) => *start = Some(x),
            (VariableType::Boolean { start }, StartValue::Boolean(x)) => *start = Some(x),
            (VariableType::String { start }, StartValue::String(x)) => *start = Some(x),
            (_, other) => panic!("start {other:?} does not fit variable {}", self.name),
        }
        self
    }

    /// The FMI access type.
    pub fn base_type(&self) -> BaseType {
        self.kind.base_type()
    }

    /// `initial` as given, or the default of the FMI 2.0 table for this
    /// causality and variability (`None` for inputs and the independent
    /// variable, which have no `initial`).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality, self.variability))
    }
}

/// The default `initial` of FMI 2.0 section 2.2.7 for a legal
/// (causality, variability) pair; `None` where `initial` is not allowed
/// (inputs, independent) or the pair is illegal.
pub fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    allowed_initials(c, v).and_then(|(default, _)| default)
}

/// For a legal (causality, variability) pair: the default `initial` and the
/// allowed explicit values. `None` when the pair is illegal.
fn allowed_initials(c: Causality, v: Variability) -> Option<(Option<Initial>, &'static [Initial])> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    const A: (Option<Initial>, &[Initial]) = (Some(I::Exact), &[I::Exact]);
    const B: (Option<Initial>, &[Initial]) = (Some(I::Exact), &[I::Exact]);
    const C_: (Option<Initial>, &[Initial]) = (Some(I::Calculated), &[I::Approx, I::Calculated]);
    const D: (Option<Initial>, &[Initial]) = (Some(I::Calculated), &[I::Approx, I::Calculated]);
    const E: (Option<Initial>, &[Initial]) = (None, &[]);
    const F: (Option<Initial>, &[Initial]) =
        (Some(I::Calculated), &[I::Exact, I::Approx, I::Calculated]);
    const G: (Option<Initial>, &[Initial]) = (None, &[]);
    match (v, c) {
        (V::Constant, C::Output | C::Local) => Some(A),
        (V::Fixed | V::Tunable, C::Parameter | C::StructuralParameter) => Some(B),
        (V::Fixed | V::Tunable, C::CalculatedParameter) => Some(C_),
        (V::Fixed | V::Tunable, C::Local) => Some(D),
        (V::Discrete | V::Continuous, C::Input) => Some(E),
        (V::Discrete | V::Continuous, C::Output | C::Local) => Some(F),
        (V::Continuous, C::Independent) => Some(G),
        _ => None,
    }
}

/// SI base-unit exponents and the conversion `value_SI = factor * value + offset`
/// of a `<Unit>` (FMI 2.0 section 2.2.2).
#[derive(Clone, Debug, PartialEq)]
pub struct BaseUnit {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of A.
    pub a: i32,
    /// Exponent of K.
    pub k: i32,
    /// Exponent of mol.
    pub mol: i32,
    /// Exponent of cd.
    pub cd: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Factor to SI.
    pub factor: f64,
    /// Offset to SI.
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            kg: 0,
            m: 0,
            s: 0,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad: 0,
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// A `<DisplayUnit>`: `value_unit = factor * value_display + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    /// Name, e.g. `"km"`.
    pub name: String,
    /// Factor.
    pub factor: f64,
    /// Offset.
    pub offset: f64,
}

/// A `<Unit>` of `<UnitDefinitions>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    /// Name used by the `unit` attribute, e.g. `"m/s"`.
    pub name: String,
    /// SI base-unit exponents, factor and offset.
    pub base_unit: BaseUnit,
    /// Display units.
    pub display_units: Vec<DisplayUnit>,
}

impl Unit {
    /// A unit with the given SI exponents `[kg, m, s, A, K, mol, cd, rad]`,
    /// factor 1 and offset 0.
    pub fn si(name: &str, exponents: [i32; 8]) -> Self {
        let [kg, m, s, a, k, mol, cd, rad] = exponents;
        Unit {
            name: name.to_owned(),
            base_unit: BaseUnit {
                kg,
                m,
                s,
                a,
                k,
                mol,
                cd,
                rad,
                factor: 1.0,
                offset: 0.0,
            },
            display_units: Vec::new(),
        }
    }

    /// Add a display unit.
    pub fn with_display_unit(mut self, name: &str, factor: f64, offset: f64) -> Self {
        self.display_units.push(DisplayUnit {
            name: name.to_owned(),
            factor,
            offset,
        });
        self
    }
}

/// One `<Item>` of an enumeration type.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumerationItem {
    /// Item name.
    pub name: String,
    /// Item value.
    pub value: i32,
    /// Optional description.
    pub description: Option<String>,
}

/// A `<SimpleType>` with an `<Enumeration>` in `<TypeDefinitions>`.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumerationType {
    /// Type name, referenced by `declaredType`.
    pub name: String,
    /// Optional description.
    pub description: Option<String>,
    /// Items.
    pub items: Vec<EnumerationItem>,
}

impl EnumerationType {
    /// A type from `(name, value, description)` triples.
    pub fn new(name: &str, items: &[(&str, i32, &str)]) -> Self {
        EnumerationType {
            name: name.to_owned(),
            description: None,
            items: items
                .iter()
                .map(|&(n, v, d)| EnumerationItem {
                    name: n.to_owned(),
                    value: v,
                    description: (!d.is_empty()).then(|| d.to_owned()),
                })
                .collect(),
        }
    }
}

/// A `<Category>` of `<LogCategories>`.
#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    /// Name passed to the logger.
    pub name: String,
    /// Description.
    pub description: String,
}

impl LogCategory {
    /// A category.
    pub fn new(name: &str, description: &str) -> Self {
        LogCategory {
            name: name.to_owned(),
            description: description.to_owned(),
        }
    }
}

/// Status messages of severity error and fatal.
pub const LOG_STATUS_ERROR: &str = "logStatusError";
/// Status messages of severity warning and discard.
pub const LOG_STATUS_WARNING: &str = "logStatusWarning";
/// Events (state changes, set values, steps).
pub const LOG_EVENTS: &str = "logEvents";
/// Solver diagnostics.
pub const LOG_SOLVER: &str = "logSolver";

/// The categories every FMU of this layer declares, in this order, before
/// the model's own ones.
pub fn standard_log_categories() -> Vec<LogCategory> {
    vec![
        LogCategory::new(
            LOG_STATUS_ERROR,
            "Error and fatal status messages (always on)",
        ),
        LogCategory::new(
            LOG_STATUS_WARNING,
            "Warning and discard status messages (always on)",
        ),
        LogCategory::new(LOG_EVENTS, "FMI calls, state changes and events"),
        LogCategory::new(LOG_SOLVER, "Integrator and solver diagnostics"),
    ]
}

/// `<DefaultExperiment>`.
#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s).
    pub stop_time: f64,
    /// Communication step size (s).
    pub step_size: f64,
    /// Relative tolerance; omitted when `None`.
    pub tolerance: Option<f64>,
}

/// Everything `modelDescription.xml` says about one model.
///
/// The co-simulation capability flags are fixed by this layer:
/// canHandleVariableCommunicationStepSize, canGetAndSetFMUstate,
/// canSerializeFMUstate and canNotUseMemoryManagementFunctions are true;
/// canBeInstantiatedOnlyOncePerProcess, canInterpolateInputs,
/// needsExecutionTool and providesDirectionalDerivative are false;
/// maxOutputDerivativeOrder is 0.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier` (the binary is `binaries/linux64/<id>.so`).
    pub model_identifier: String,
    /// `description`.
    pub description: String,
    /// `author`.
    pub author: String,
    /// `version`.
    pub version: String,
    /// `generationTool`.
    pub generation_tool: String,
    /// The model's own log categories; [`standard_log_categories`] are
    /// always declared first and need not be repeated here.
    pub log_categories: Vec<LogCategory>,
    /// `<DefaultExperiment>`, omitted when `None`.
    pub default_experiment: Option<DefaultExperiment>,
    /// `<UnitDefinitions>`.
    pub unit_definitions: Vec<Unit>,
    /// Enumeration types of `<TypeDefinitions>`.
    pub type_definitions: Vec<EnumerationType>,
    /// `<ModelVariables>`, in this order (index = position + 1).
    pub variables: Vec<ScalarVariable>,
    /// FMI 3.0's `mightReturnEarlyFromDoStep`: with early return allowed,
    /// a step may end at an event before its end
    /// ([`crate::CoSimulation::do_step_returning_early`]). FMI 2.0 has no
    /// such attribute.
    pub might_return_early: bool,
}

impl ModelInfo {
    /// The model as FMI 2.0 sees it: without the FMI 3.0 arrays and
    /// structural parameters.
    pub fn fmi2_view(&self) -> ModelInfo {
        self.view(Versions::fmi2)
    }

    /// The model as FMI 3.0 sees it: arrays for the FMI 2.0 numbered
    /// scalars.
    pub fn fmi3_view(&self) -> ModelInfo {
        self.view(Versions::fmi3)
    }

    fn view(&self, holds: fn(Versions) -> bool) -> ModelInfo {
        let mut info = self.clone();
        info.variables.retain(|v| holds(v.versions));
        info
    }

    /// The standard categories followed by the model's own (duplicates of
    /// standard names dropped).
    pub fn all_log_categories(&self) -> Vec<LogCategory> {
        let mut all = standard_log_categories();
        for c in &self.log_categories {
            if !all.iter().any(|a| a.name == c.name) {
                all.push(c.clone());
            }
        }
        all
    }

    /// Look a variable up by name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Check the table; `Err` lists every problem found.
    ///
    /// Checks: non-empty identifiers; unique variable names and value
    /// references (value references are unique across all types);
    /// legal (causality, variability, initial) combinations of FMI 2.0
    /// section 2.2.7 (continuous only for Real); a start value present
    /// exactly when required (initial exact/approx or causality input) and
    /// absent otherwise; every unit and displayUnit declared (displayUnit
    /// only together with its unit); every declaredType declared, with
    /// start/min/max being item values; min <= start <= max; unique unit,
    /// type, item and log-category names.
    pub fn validate(&self) -> Result<(), Vec<String>> {
        let mut errs = Vec::new();
        self.validate_identity(&mut errs);
        self.validate_units(&mut errs);
        self.validate_types(&mut errs);
        self.validate_categories_and_experiment(&mut errs);
        self.validate_variables(&mut errs);
        if errs.is_empty() {
            Ok(())
        } else {
            Err(errs)
        }
    }

    fn validate_identity(&self, errs: &mut Vec<String>) {
        if self.model_name.is_empty() {
            errs.push("modelName is empty".to_owned());
        }
        let id_ok = !self.model_identifier.is_empty()
            && self
                .model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !self
                .model_identifier
                .starts_with(|c: char| c.is_ascii_digit());
        if !id_ok {
            errs.push(format!(
                "modelIdentifier {:?} must be a C identifier",
                self.model_identifier
            ));
        }
    }

    fn validate_units(&self, errs: &mut Vec<String>) {
        let mut unit_names = HashSet::new();
        for u in &self.unit_definitions {
            if !unit_names.insert(u.name.as_str()) {
                errs.push(format!("unit {:?} declared twice", u.name));
            }
            let mut du = HashSet::new();
            for d in &u.display_units {
                if !du.insert(d.name.as_str()) {
                    errs.push(format!(
                        "display unit {:?} declared twice in unit {:?}",
                        d.name, u.name
                    ));
                }
            }
        }
    }

    fn validate_types(&self, errs: &mut Vec<String>) {
        let mut type_names = HashSet::new();
        for t in &self.type_definitions {
            if !type_names.insert(t.name.as_str()) {
                errs.push(format!("type {:?} declared twice", t.name));
            }
            if t.items.is_empty() {
                errs.push(format!("enumeration type {:?} has no items", t.name));
            }
            let mut names = HashSet::new();
            let mut values = HashSet::new();
            for i in &t.items {
                if !names.insert(i.name.as_str()) || !values.insert(i.value) {
                    errs.push(format!(
                        "enumeration type {:?}: item {:?} = {} is not unique",
                        t.name, i.name, i.value
                    ));
                }
            }
        }
    }

    fn validate_categories_and_experiment(&self, errs: &mut Vec<String>) {
        let mut cat_names = HashSet::new();
        for c in self.all_log_categories() {
            if c.name.is_empty() || !cat_names.insert(c.name.clone()) {
                errs.push(format!("log category {:?} is empty or not unique", c.name));
            }
        }
        if let Some(de) = &self.default_experiment {
            let finite =
                de.start_time.is_finite() && de.stop_time.is_finite() && de.step_size.is_finite();
            if !finite || de.stop_time < de.start_time || de.step_size <= 0.0 {
                errs.push(format!("default experiment {de:?} is not consistent"));
            }
            if let Some(t) = de.tolerance {
                if !(t > 0.0 && t.is_finite()) {
                    errs.push(format!("default experiment tolerance {t} must be > 0"));
                }
            }
        }
    }

    fn validate_variables(&self, errs: &mut Vec<String>) {
        let mut names = HashSet::new();
        let mut vrs = HashSet::new();
        for v in &self.variables {
            let who = format!("variable {:?} (vr {})", v.name, v.value_reference);
            if v.name.is_empty() {
                errs.push(format!("{who}: empty name"));
            }
            if !names.insert(v.name.as_str()) {
                errs.push(format!("{who}: name is not unique"));
            }
            if !vrs.insert(v.value_reference) {
                errs.push(format!("{who}: value reference is not unique"));
            }
            self.validate_variable(v, &who, errs);
        }
    }

    fn validate_variable(&self, v: &ScalarVariable, who: &str, errs: &mut Vec<String>) {
        match allowed_initials(v.causality, v.variability) {
            None => errs.push(format!(
                "{who}: causality {} with variability {} is not allowed",
                v.causality, v.variability
            )),
            Some((_, allowed)) => {
                if let Some(i) = v.initial {
                    if !allowed.contains(&i) {
                        errs.push(format!(
                            "{who}: initial {} is not allowed for causality {} and variability {}",
                            i, v.causality, v.variability
                        ));
                    }
                }
            }
        }
        if v.variability == Variability::Continuous && v.base_type() != BaseType::Real {
            errs.push(format!("{who}: only Real variables can be continuous"));
        }
        let needs_start = v.causality == Causality::Input
            || matches!(
                v.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            );
        if needs_start && !v.kind.has_start() {
            errs.push(format!("{who}: a start value is required"));
        }
        if !needs_start && v.kind.has_start() {
            errs.push(format!(
                "{who}: a start value is not allowed (initial {})",
                v.effective_initial().map(Initial::as_str).unwrap_or("none")
            ));
        }
        self.validate_type(v, who, errs);
    }

    /// The checks of a variable's type element: declared units and types,
    /// item values, min <= start <= max.
    fn validate_type(&self, v: &ScalarVariable, who: &str, errs: &mut Vec<String>) {
        match &v.kind {
            VariableType::Real {
                unit,
                display_unit,
                min,
                max,
                start,
            } => {
                let decl = unit
                    .as_ref()
                    .and_then(|u| self.unit_definitions.iter().find(|d| &d.name == u));
                if let (Some(u), None) = (unit, decl) {
                    errs.push(format!("{who}: unit {u:?} is not declared"));
                }
                if let Some(du) = display_unit {
                    match decl {
                        None if unit.is_none() => {
                            errs.push(format!("{who}: displayUnit {du:?} without unit"))
                        }
                        Some(d) if !d.display_units.iter().any(|x| &x.name == du) => {
                            errs.push(format!(
                                "{who}: displayUnit {du:?} is not declared in unit {:?}",
                                d.name
                            ))
                        }
                        _ => {}
                    }
                }
                for x in [min, max, start].into_iter().flatten() {
                    if x.is_nan() {
                        errs.push(format!("{who}: NaN in min/max/start"));
                    }
                }
                check_range(who, *min, *max, *start, errs);
            }
            VariableType::Integer { min, max, start } => check_range(who, *min, *max, *start, errs),
            VariableType::Enumeration {
                declared_type,
                min,
                max,
                start,
            } => {
                match self
                    .type_definitions
                    .iter()
                    .find(|t| &t.name == declared_type)
                {
                    None => errs.push(format!(
                        "{who}: declaredType {declared_type:?} is not declared"
                    )),
                    Some(t) => {
                        for x in [min, max, start].into_iter().flatten() {
                            if !t.items.iter().any(|i| i.value == *x) {
                                errs.push(format!(
                                    "{who}: {x} is not an item value of {declared_type:?}"
                                ));
                            }
                        }
                    }
                }
                check_range(who, *min, *max, *start, errs);
            }
            VariableType::Boolean { .. } | VariableType::String { .. } => {}
        }
    }
}

fn check_range<T: PartialOrd + fmt::Display + Copy>(
    who: &str,
    min: Option<T>,
    max: Option<T>,
    start: Option<T>,
    errs: &mut Vec<String>,
) {
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            errs.push(format!("{who}: min {lo} > max {hi}"));
        }
    }
    if let Some(s) = start {
        if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
            errs.push(format!("{who}: start {s} outside [min, max]"));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "T".into(),
            model_identifier: "T".into(),
            unit_definitions: vec![
                Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]).with_display_unit("km", 1000.0, 0.0)
            ],
            type_definitions: vec![EnumerationType::new("E", &[("a", 1, ""), ("b", 2, "")])],
            variables: vec![
                ScalarVariable::real("p", 1)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .unit("m")
                    .display_unit("km")
                    .start(1.0),
                ScalarVariable::real("u", 2).input().start(0),
                ScalarVariable::real("y", 3).causality(Causality::Output),
                ScalarVariable::enumeration("e", 4, "E")
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .start(1),
                ScalarVariable::real("c", 5)
                    .causality(Causality::Output)
                    .variability(Variability::Constant)
                    .start(2.0),
            ],
            ..Default::default()
        }
    }

    #[test]
    fn valid_table_passes() {
        assert_eq!(info().validate(), Ok(()));
    }

    #[test]
    fn default_initials() {
        use Causality as C;
        use Variability as V;
        assert_eq!(
            default_initial(C::Parameter, V::Fixed),
            Some(Initial::Exact)
        );
        assert_eq!(
            default_initial(C::Output, V::Continuous),
            Some(Initial::Calculated)
        );
        assert_eq!(default_initial(C::Input, V::Continuous), None);
        assert_eq!(default_initial(C::Local, V::Constant), Some(Initial::Exact));
        assert_eq!(default_initial(C::Parameter, V::Continuous), None);
    }

    #[test]
    fn problems_are_reported() {
        let mut i = info();
        // duplicate name and vr
        i.variables
            .push(ScalarVariable::real("p", 1).causality(Causality::Output));
        // illegal combination
        i.variables.push(
            ScalarVariable::real("q", 10)
                .causality(Causality::Parameter)
                .variability(Variability::Continuous)
                .start(1.0),
        );
        // calculated output with start
        i.variables.push(
            ScalarVariable::real("r", 11)
                .causality(Causality::Output)
                .start(1.0),
        );
        // parameter without start, undeclared unit and display unit
        i.variables.push(
            ScalarVariable::real("s", 12)
                .causality(Causality::Parameter)
                .variability(Variability::Fixed)
                .unit("kg")
                .display_unit("g"),
        );
        // input without start
        i.variables
            .push(ScalarVariable::real("t", 13).causality(Causality::Input));
        // approx not allowed for parameter
        i.variables.push(
            ScalarVariable::real("w", 14)
                .causality(Causality::Parameter)
                .variability(Variability::Fixed)
                .initial(Initial::Approx)
                .start(1.0),
        );
        // undeclared display unit of declared unit; enum start not an item
        i.variables.push(
            ScalarVariable::real("x", 15)
                .causality(Causality::Output)
                .unit("m")
                .display_unit("mm"),
        );
        i.variables.push(
            ScalarVariable::enumeration("z", 16, "E")
                .causality(Causality::Parameter)
                .variability(Variability::Fixed)
                .start(7),
        );
        i.variables.push(
            ScalarVariable::integer("n", 17)
                .causality(Causality::Output)
                .variability(Variability::Continuous),
        );
        let errs = i.validate().unwrap_err();
        let all = errs.join("\n");
        for needle in [
            "name is not unique",
            "value reference is not unique",
            "causality parameter with variability continuous",
            "\"r\" (vr 11): a start value is not allowed",
            "\"s\" (vr 12): a start value is required",
            "unit \"kg\" is not declared",
            "\"t\" (vr 13): a start value is required",
            "initial approx is not allowed",
            "displayUnit \"mm\" is not declared",
            "7 is not an item value",
            "only Real variables can be continuous",
        ] {
            assert!(all.contains(needle), "missing {needle:?} in\n{all}");
        }
    }
}
