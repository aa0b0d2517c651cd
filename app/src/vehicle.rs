//! Table 1 overrides from a `--vehicle-params` file (JSON or TOML, the
//! serde names of [`HalfCarParams`]: `m_s`, `I_s`, `K_s1`, …). A file may
//! name any subset; unknown names and non-numbers are errors.

use std::path::Path;

use driveby_core::HalfCarParams;

use crate::Error;

/// Applies the overrides in `file` to `base`.
pub fn load_overrides(base: HalfCarParams, file: &Path) -> Result<HalfCarParams, Error> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?;
    let bad = |m: String| Error::Input(format!("{}: {m}", file.display()));
    let json = file
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let table: Vec<(String, f64)> = if json {
        let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
        let obj = v
            .as_object()
            .ok_or_else(|| bad("expected an object of name: number".into()))?;
        obj.iter()
            .map(|(k, v)| {
                v.as_f64()
                    .map(|x| (k.clone(), x))
                    .ok_or_else(|| bad(format!("{k} is not a number")))
            })
            .collect::<Result<_, _>>()?
    } else {
        let v: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| bad(e.message().to_string()))?;
        v.iter()
            .map(|(k, v)| match v {
                toml::Value::Float(x) => Ok((k.clone(), *x)),
                toml::Value::Integer(i) => Ok((k.clone(), *i as f64)),
                _ => Err(bad(format!("{k} is not a number"))),
            })
            .collect::<Result<_, _>>()?
    };
    apply_overrides(base, table).map_err(bad)
}

/// `base` with the named values (Table 1 names) replaced, checked; the
/// message names an unknown name or the rule a value breaks.
pub fn apply_overrides(
    base: HalfCarParams,
    table: impl IntoIterator<Item = (String, f64)>,
) -> Result<HalfCarParams, String> {
    let mut values = base.named().map(|(_, v)| v);
    let names = base.named().map(|(n, _)| n);
    for (k, x) in table {
        let i = names.iter().position(|n| *n == k).ok_or_else(|| {
            format!(
                "unknown vehicle parameter {k} (expected one of {})",
                names.join(", ")
            )
        })?;
        values[i] = x;
    }
    let p = HalfCarParams::from_array(values);
    p.validate().map_err(|e| e.to_string())?;
    Ok(p)
}
