//! The variable table: the one source of truth from which the model
//! description is written and against which every get and set is checked.

use std::ffi::CString;

/// The FMI type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// fmi3Float64.
    Float64,
    /// fmi3Int32.
    Int32,
    /// fmi3Int64.
    Int64,
    /// fmi3UInt64.
    UInt64,
    /// fmi3String.
    String,
    /// An Enumeration of the given type: read and written as fmi3Int64.
    Enumeration(&'static EnumerationType),
}

impl Kind {
    /// The fmi3Get/Set family that reads and writes this kind.
    pub fn api(self) -> Kind {
        match self {
            Kind::Enumeration(_) => Kind::Int64,
            k => k,
        }
    }
}

/// An EnumerationType of TypeDefinitions.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumerationType {
    /// Its name, which variables declare as declaredType.
    pub name: &'static str,
    /// Its items: name, value, description.
    pub items: &'static [(&'static str, i64, &'static str)],
}

impl EnumerationType {
    /// The items as `1 (direct), 2 (kalman)`, for error messages.
    pub fn listing(&self) -> String {
        self.items
            .iter()
            .map(|(n, v, _)| format!("{v} ({n})"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable `time`.
    Independent,
    /// A fixed parameter.
    Parameter,
    /// An input.
    Input,
    /// An output.
    Output,
}

/// variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation is left, then fixed.
    Fixed,
    /// Changes at any time.
    Continuous,
}

/// The start value of a variable (outputs have none: they are calculated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value.
    None,
    /// A Float64 start.
    F64(f64),
    /// An Int32 start.
    I32(i32),
    /// An Int64 or Enumeration start.
    I64(i64),
    /// A UInt64 start.
    U64(u64),
    /// A String start.
    Str(&'static str),
}

/// One row of the variable table.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    /// Name, exactly as in the interface contract.
    pub name: &'static str,
    /// Its type.
    pub kind: Kind,
    /// causality.
    pub causality: Causality,
    /// variability.
    pub variability: Variability,
    /// start.
    pub start: Start,
    /// Unit, declared in UnitDefinitions.
    pub unit: Option<&'static str>,
    /// description.
    pub description: &'static str,
    /// For outputs: the value references of the inputs it depends on.
    pub depends_on: &'static [u32],
}

impl Variable {
    /// The `time` row every table starts with (value reference 0).
    pub const TIME: Variable = Variable {
        name: "time",
        kind: Kind::Float64,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        start: Start::None,
        unit: Some("s"),
        description: "Simulation time",
        depends_on: &[],
    };

    /// A fixed Float64 parameter.
    pub const fn parameter(
        name: &'static str,
        start: f64,
        unit: Option<&'static str>,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            kind: Kind::Float64,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: Start::F64(start),
            unit,
            description,
            depends_on: &[],
        }
    }

    /// A continuous Float64 input.
    pub const fn input(
        name: &'static str,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            kind: Kind::Float64,
            causality: Causality::Input,
            variability: Variability::Continuous,
            start: Start::F64(start),
            unit: Some(unit),
            description,
            depends_on: &[],
        }
    }

    /// A continuous Float64 output depending on the inputs `depends_on`.
    pub const fn output(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        depends_on: &'static [u32],
    ) -> Self {
        Self {
            name,
            kind: Kind::Float64,
            causality: Causality::Output,
            variability: Variability::Continuous,
            start: Start::None,
            unit: Some(unit),
            description,
            depends_on,
        }
    }

    /// A fixed Enumeration parameter of type `ty`.
    pub const fn enumeration(
        name: &'static str,
        ty: &'static EnumerationType,
        start: i64,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            kind: Kind::Enumeration(ty),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: Start::I64(start),
            unit: None,
            description,
            depends_on: &[],
        }
    }

    /// The same row with another type and start (UInt64, Int32, String parameters).
    pub const fn with_start(self, kind: Kind, start: Start) -> Self {
        Self {
            kind,
            start,
            ..self
        }
    }
}

/// One stored value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Float64.
    F64(f64),
    /// Int32.
    I32(i32),
    /// Int64 or Enumeration.
    I64(i64),
    /// UInt64.
    U64(u64),
    /// String (kept as a C string so fmi3GetString can hand out a pointer).
    Str(CString),
}

/// The current value of every variable, indexed by value reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Values(Vec<Value>, Option<u32>);

impl Values {
    /// Every variable at its start value (outputs and time at 0).
    pub fn from_table(table: &[Variable]) -> Self {
        Self(
            table
                .iter()
                .map(|v| match (v.kind, v.start) {
                    (_, Start::F64(x)) => Value::F64(x),
                    (_, Start::I32(x)) => Value::I32(x),
                    (_, Start::I64(x)) => Value::I64(x),
                    (_, Start::U64(x)) => Value::U64(x),
                    (_, Start::Str(s)) => Value::Str(CString::new(s).unwrap_or_default()),
                    (Kind::Float64, Start::None) => Value::F64(0.0),
                    (Kind::Int32, Start::None) => Value::I32(0),
                    (Kind::Int64 | Kind::Enumeration(_), Start::None) => Value::I64(0),
                    (Kind::UInt64, Start::None) => Value::U64(0),
                    (Kind::String, Start::None) => Value::Str(CString::default()),
                })
                .collect(),
            None,
        )
    }

    /// The first value reference given a non-finite number by
    /// [`Self::set_f64`] since the last call, which clears it: the check of
    /// a model's outputs costs nothing on the way.
    pub fn take_non_finite(&mut self) -> Option<u32> {
        self.1.take()
    }

    /// All values.
    pub fn as_slice(&self) -> &[Value] {
        &self.0
    }

    /// Mutable access by value reference.
    pub fn get_mut(&mut self, vr: u32) -> Option<&mut Value> {
        self.0.get_mut(vr as usize)
    }

    /// The Float64 at `vr` (0.0 if it is not a Float64: the table is static,
    /// so a model asking for the wrong type is a bug its tests catch).
    pub fn f64(&self, vr: u32) -> f64 {
        match self.0.get(vr as usize) {
            Some(Value::F64(x)) => *x,
            _ => 0.0,
        }
    }

    /// Sets the Float64 at `vr`.
    pub fn set_f64(&mut self, vr: u32, x: f64) {
        if let Some(Value::F64(v)) = self.0.get_mut(vr as usize) {
            *v = x;
            if !x.is_finite() && self.1.is_none() {
                self.1 = Some(vr);
            }
        }
    }

    /// The UInt64 at `vr`.
    pub fn u64(&self, vr: u32) -> u64 {
        match self.0.get(vr as usize) {
            Some(Value::U64(x)) => *x,
            _ => 0,
        }
    }

    /// The Int64 or Enumeration at `vr`.
    pub fn i64(&self, vr: u32) -> i64 {
        match self.0.get(vr as usize) {
            Some(Value::I64(x)) => *x,
            _ => 0,
        }
    }

    /// The Int32 at `vr`.
    pub fn i32(&self, vr: u32) -> i32 {
        match self.0.get(vr as usize) {
            Some(Value::I32(x)) => *x,
            _ => 0,
        }
    }

    /// The String at `vr` (lossy UTF-8).
    pub fn string(&self, vr: u32) -> String {
        match self.0.get(vr as usize) {
            Some(Value::Str(s)) => s.to_string_lossy().into_owned(),
            _ => String::new(),
        }
    }
}
