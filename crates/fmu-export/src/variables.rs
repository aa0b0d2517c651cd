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

    /// A small code of [`Self::api`], for the per-call type check.
    pub const fn api_code(self) -> u8 {
        match self {
            Kind::Float64 => 0,
            Kind::Int32 => 1,
            Kind::Int64 | Kind::Enumeration(_) => 2,
            Kind::UInt64 => 3,
            Kind::String => 4,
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

impl Causality {
    /// The attribute value, as both model descriptions write it.
    pub const fn as_str(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation is left, then fixed.
    Fixed,
    /// Changes at any time.
    Continuous,
}

impl Variability {
    /// The attribute value, as both model descriptions write it.
    pub const fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Continuous => "continuous",
        }
    }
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

/// A number type of the fmi3Get/Set families.
pub trait Scalar: Copy {
    /// The variables' kind it reads and writes (the API kind).
    const KIND: Kind;
    /// The stored value at `vr`, if it is of this type.
    fn read(values: &Values, vr: u32) -> Option<Self>;
    /// As a stored value.
    fn wrap(self) -> Value;
}

impl Scalar for f64 {
    const KIND: Kind = Kind::Float64;
    fn read(values: &Values, vr: u32) -> Option<Self> {
        match values.others.get(vr as usize)? {
            None => Some(values.f64s[vr as usize]),
            Some(_) => None,
        }
    }
    fn wrap(self) -> Value {
        Value::F64(self)
    }
}

macro_rules! other_scalar {
    ($t:ty, $kind:ident, $variant:ident) => {
        impl Scalar for $t {
            const KIND: Kind = Kind::$kind;
            fn read(values: &Values, vr: u32) -> Option<Self> {
                match values.others.get(vr as usize)? {
                    Some(Value::$variant(x)) => Some(*x),
                    _ => None,
                }
            }
            fn wrap(self) -> Value {
                Value::$variant(self)
            }
        }
    };
}
other_scalar!(i32, Int32, I32);
other_scalar!(i64, Int64, I64);
other_scalar!(u64, UInt64, U64);

/// The current value of every variable, indexed by value reference.
///
/// Float64 values are kept apart as plain numbers: they are what a model
/// reads and writes on every step, and an enum slot per number cost a tag
/// check per value on the hot path.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    f64s: Vec<f64>,
    // Every value of another type, by value reference (None: a Float64).
    others: Vec<Option<Value>>,
    non_finite: Option<u32>,
}

impl Values {
    /// Every variable at its start value (outputs and time at 0).
    pub fn from_table(table: &[Variable]) -> Self {
        let start = |v: &Variable| match (v.kind, v.start) {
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
        };
        let mut values = Self {
            f64s: vec![0.0; table.len()],
            // Each None made on its own: valgrind reports the clones of
            // vec![None; n] as jumps on uninitialised memory (their padding).
            others: std::iter::repeat_with(|| None).take(table.len()).collect(),
            non_finite: None,
        };
        for (vr, v) in table.iter().enumerate() {
            match start(v) {
                Value::F64(x) => values.f64s[vr] = x,
                other => values.others[vr] = Some(other),
            }
        }
        values
    }

    /// The first value reference given a non-finite number by
    /// [`Self::set_f64`] or [`Self::set_f64s`] since the last call, which clears it: the check of
    /// a model's outputs costs nothing on the way.
    pub fn take_non_finite(&mut self) -> Option<u32> {
        self.non_finite.take()
    }

    /// The number of variables.
    pub fn len(&self) -> usize {
        self.f64s.len()
    }

    /// Whether the table is empty.
    pub fn is_empty(&self) -> bool {
        self.f64s.is_empty()
    }

    /// The value at `vr`, of whatever type it has.
    pub fn value(&self, vr: u32) -> Option<Value> {
        match self.others.get(vr as usize)? {
            None => Some(Value::F64(self.f64s[vr as usize])),
            Some(v) => Some(v.clone()),
        }
    }

    /// Stores `value` at `vr`; false (and nothing stored) if `vr` is
    /// unknown or holds another type.
    pub fn put(&mut self, vr: u32, value: Value) -> bool {
        let Some(slot) = self.others.get_mut(vr as usize) else {
            return false;
        };
        match (slot, value) {
            (None, Value::F64(x)) => self.f64s[vr as usize] = x,
            (Some(old), new) if std::mem::discriminant(old) == std::mem::discriminant(&new) => {
                *old = new
            }
            _ => return false,
        }
        true
    }

    /// The Float64 at `vr` (0.0 if it is not a Float64: the table is static,
    /// so a model asking for the wrong type is a bug its tests catch).
    pub fn f64(&self, vr: u32) -> f64 {
        self.f64s.get(vr as usize).copied().unwrap_or(0.0)
    }

    /// Sets the Float64 at `vr`.
    pub fn set_f64(&mut self, vr: u32, x: f64) {
        if let Some(slot) = self.f64s.get_mut(vr as usize) {
            *slot = x;
            if !x.is_finite() && self.non_finite.is_none() {
                self.non_finite = Some(vr);
            }
        }
    }

    /// Sets the Float64s at `first`, `first + 1`, … to `xs`: one bounds
    /// check for a model's whole block of outputs. Models write through
    /// [`crate::set_outputs!`], which names each variable and checks the
    /// block at compile time.
    #[inline]
    pub fn set_f64s(&mut self, first: u32, xs: &[f64]) {
        let start = first as usize;
        let Some(slots) = self.f64s.get_mut(start..start + xs.len()) else {
            debug_assert!(false, "a block of Float64s past the table's end");
            return;
        };
        let mut finite = true;
        for (slot, &x) in slots.iter_mut().zip(xs) {
            *slot = x;
            finite &= x.is_finite();
        }
        if !finite && self.non_finite.is_none() {
            let i = xs.iter().position(|x| !x.is_finite()).unwrap_or(0);
            self.non_finite = Some(first + i as u32);
        }
    }

    /// The C string at `vr`, for fmi3GetString.
    pub fn c_str(&self, vr: u32) -> Option<&std::ffi::CStr> {
        match self.others.get(vr as usize)? {
            Some(Value::Str(s)) => Some(s),
            _ => None,
        }
    }

    /// The UInt64 at `vr`.
    pub fn u64(&self, vr: u32) -> u64 {
        match self.others.get(vr as usize) {
            Some(Some(Value::U64(x))) => *x,
            _ => 0,
        }
    }

    /// The Int64 or Enumeration at `vr`.
    pub fn i64(&self, vr: u32) -> i64 {
        match self.others.get(vr as usize) {
            Some(Some(Value::I64(x))) => *x,
            _ => 0,
        }
    }

    /// The Int32 at `vr`.
    pub fn i32(&self, vr: u32) -> i32 {
        match self.others.get(vr as usize) {
            Some(Some(Value::I32(x))) => *x,
            _ => 0,
        }
    }

    /// The String at `vr` (lossy UTF-8).
    pub fn string(&self, vr: u32) -> String {
        match self.c_str(vr) {
            Some(s) => s.to_string_lossy().into_owned(),
            _ => String::new(),
        }
    }
}
