//! Records what a test measured, so that the result tables of the README and docs/ are
//! made from the numbers of the last test run instead of typed by hand.
//!
//! A test calls [`record`] with a key and the value as the table shows it.
//! When `DRIVEBY_MEASURED` names a directory (the test command sets it), the
//! value is written to `<dir>/<key>`; otherwise nothing happens, so a plain
//! `cargo test` is unchanged. `scripts/tables.py` fills the tables of
//! `docs/tables.toml` from these files and checks the pages against them.
#![forbid(unsafe_code)]

use std::path::PathBuf;

/// Writes `value` under `key` (letters, digits, `_`, `.`, `-`) when recording.
///
/// # Panics
/// On a key with other characters, or when the directory cannot be written:
/// a record that silently went missing would leave a page stale.
pub fn record(key: &str, value: impl std::fmt::Display) {
    assert!(
        !key.is_empty()
            && key
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c)),
        "bad record key {key:?}"
    );
    let Some(dir) = std::env::var_os("DRIVEBY_MEASURED") else {
        return;
    };
    let dir = PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("create the DRIVEBY_MEASURED directory");
    std::fs::write(dir.join(key), value.to_string()).expect("write a measured value");
}

/// `x` with `digits` significant digits in scientific notation, as the
/// tables print round-off errors (`2.5e-9`).
pub fn sci(x: f64, digits: usize) -> String {
    format!("{:.*e}", digits.saturating_sub(1), x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sci_prints_significant_digits() {
        assert_eq!(sci(2.4987e-9, 2), "2.5e-9");
        assert_eq!(sci(0.00123, 3), "1.23e-3");
    }

    #[test]
    #[should_panic(expected = "bad record key")]
    fn a_key_with_a_slash_is_refused() {
        record("a/b", 1);
    }
}
