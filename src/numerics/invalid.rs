//! The one shape of a refused value, shared by every layer's errors: the
//! parameter's name, the value given and the rule it broke.

use thiserror::Error;

/// A value that broke its rule; each error type says whose it was
/// ("half-car parameter …", "option …").
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("{name} = {value} is invalid: must be {rule}")]
pub struct Invalid {
    /// The parameter's name, as in the FMU interface or the CLI.
    pub name: &'static str,
    /// The value given.
    pub value: f64,
    /// The rule it broke.
    pub rule: &'static str,
}
