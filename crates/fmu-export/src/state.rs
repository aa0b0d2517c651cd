//! FMU states: an in-memory snapshot of an instance (fmi3GetFMUState /
//! fmi3SetFMUState) and its portable byte form (fmi3SerializeFMUState /
//! fmi3DeserializeFMUState).
//!
//! Byte format, version 2, all numbers little-endian:
//!
//! ```text
//! magic        8 bytes  "DRIVEBY\0"
//! version      u32      2
//! identifier   u32 length + UTF-8   modelIdentifier of the FMU that wrote it
//! token        u32 length + UTF-8   its instantiationToken
//! mode         u8       0 Instantiated, 1 Initialization, 2 Step, 3 Terminated (4, poisoned, is refused)
//! flags        u8       bit 0 rebuild, 1 recalculate, 2 stop time set, 3 pending step set,
//!                       4 model built, 5 the last calculation failed
//! time, start_time, stop_time, pending_dt, inputs_time   f64 × 5
//! values       u32 count, then per variable: u8 tag (0 F64, 1 I32, 2 U64, 3 String) + value
//!              (f64 | i32 | u64 | u32 length + UTF-8)
//! model state  u64 count + f64 × count  (Model::save_state)
//! checksum     u64      FNV-1a 64 of every byte before it
//! ```
//!
//! No pointers and no raw struct copies: a state written by one process
//! restores in another, on any little- or big-endian host. Anything that
//! does not parse exactly (truncated, corrupted, another FMU, another
//! version) is refused before the instance is touched.

use std::ffi::CString;
use std::path::Path;

use crate::mode::Mode;
use crate::variables::{Kind, Value, Values};
use crate::Model;

/// Marks a live snapshot handle of the FMU `M`.
pub(crate) fn snapshot_magic<M: Model>() -> u64 {
    const { 0x5354_4154_4544_5259 ^ crate::identity(M::INFO.token) }
}
const FORMAT_MAGIC: &[u8; 8] = b"DRIVEBY\0";
/// The byte format's version.
pub const FORMAT_VERSION: u32 = 2;

/// Everything an instance needs to continue exactly from where it was: the
/// instance holds one, a snapshot is a copy of it, so nothing an instance
/// depends on can be left out of its snapshots.
#[derive(Clone)]
pub struct Core<M: Model> {
    pub(crate) mode: Mode,
    pub(crate) values: Values,
    pub(crate) model: Option<M>,
    // Parameters changed since the model was built / inputs since the
    // outputs were calculated.
    pub(crate) rebuild: bool,
    pub(crate) recalculate: bool,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    // Size of the step that ends at `time`; None before the first step.
    pub(crate) pending_dt: Option<f64>,
    // The time at which the master last set an input: before `time`, the
    // inputs are held from an earlier point (after a doStep).
    pub(crate) inputs_time: f64,
    // The last calculation failed: the stored outputs are not a solution
    // (getters after fmi3Terminate, which read them as stored, refuse).
    pub(crate) failed: bool,
    // The model holds a calculation that no doStep has committed yet.
    pub(crate) uncommitted: bool,
}

impl<M: Model> Core<M> {
    /// A fresh instance's: Instantiated, every start value.
    pub(crate) fn new() -> Self {
        Self {
            mode: Mode::Instantiated,
            values: Values::from_table(M::VARIABLES),
            model: None,
            rebuild: true,
            recalculate: true,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            pending_dt: None,
            inputs_time: 0.0,
            failed: false,
            uncommitted: false,
        }
    }
}

/// A state handle's target: a magic word first (`repr(C)`, checked through
/// a raw read), then the instance's [`Core`].
#[derive(Clone)]
#[repr(C)]
pub struct Snapshot<M: Model> {
    pub(crate) magic: u64,
    pub(crate) core: Core<M>,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn put_str(out: &mut Vec<u8>, s: &[u8]) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s);
}

impl<M: Model> Snapshot<M> {
    /// The portable byte form.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(FORMAT_MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        put_str(&mut out, M::INFO.identifier.as_bytes());
        put_str(&mut out, M::INFO.token.as_bytes());
        out.push(match self.core.mode {
            Mode::Instantiated => 0,
            Mode::Initialization => 1,
            Mode::Step => 2,
            Mode::Terminated => 3,
            // Never stored: fmi3GetFMUState is refused on a poisoned instance.
            Mode::Poisoned => 4,
        });
        let flags = u8::from(self.core.rebuild)
            | u8::from(self.core.recalculate) << 1
            | u8::from(self.core.stop_time.is_some()) << 2
            | u8::from(self.core.pending_dt.is_some()) << 3
            | u8::from(self.core.model.is_some()) << 4
            | u8::from(self.core.failed) << 5;
        out.push(flags);
        for x in [
            self.core.time,
            self.core.start_time,
            self.core.stop_time.unwrap_or(0.0),
            self.core.pending_dt.unwrap_or(0.0),
            self.core.inputs_time,
        ] {
            out.extend_from_slice(&x.to_le_bytes());
        }
        let values = &self.core.values;
        out.extend_from_slice(&(values.len() as u32).to_le_bytes());
        for v in (0..values.len() as u32).filter_map(|vr| values.value(vr)) {
            match &v {
                Value::F64(x) => {
                    out.push(0);
                    out.extend_from_slice(&x.to_le_bytes());
                }
                Value::I32(x) => {
                    out.push(1);
                    out.extend_from_slice(&x.to_le_bytes());
                }
                Value::U64(x) => {
                    out.push(2);
                    out.extend_from_slice(&x.to_le_bytes());
                }
                Value::Str(s) => {
                    out.push(3);
                    put_str(&mut out, s.as_bytes());
                }
                Value::I64(x) => {
                    out.push(4);
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        let state = self
            .core
            .model
            .as_ref()
            .map(M::save_state)
            .unwrap_or_default();
        out.extend_from_slice(&(state.len() as u64).to_le_bytes());
        for x in state {
            out.extend_from_slice(&x.to_le_bytes());
        }
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Parses the byte form, rebuilding the model from the stored values.
    pub fn from_bytes(bytes: &[u8], resources: Option<&Path>) -> Result<Self, String> {
        if bytes.len() < FORMAT_MAGIC.len() + 12 || &bytes[..8] != FORMAT_MAGIC {
            return Err("not a serialized state of this project's FMUs (bad magic)".into());
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader {
            bytes: body,
            pos: 8,
        };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "serialized state format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        if fnv1a(body).to_le_bytes() != sum {
            return Err("serialized state is corrupted (checksum mismatch)".into());
        }
        let identifier = r.string()?;
        let token = r.string()?;
        if identifier != M::INFO.identifier || token != M::INFO.token {
            return Err(format!(
                "serialized state belongs to {identifier} {token}, not {} {}",
                M::INFO.identifier,
                M::INFO.token
            ));
        }
        let mode = match r.u8()? {
            0 => Mode::Instantiated,
            1 => Mode::Initialization,
            2 => Mode::Step,
            3 => Mode::Terminated,
            m => return Err(format!("serialized state has an unknown mode {m}")),
        };
        let flags = r.u8()?;
        if flags >> 6 != 0 {
            return Err(format!("serialized state has unknown flags {flags:#x}"));
        }
        let [time, start_time, stop, pending, inputs_time] =
            [r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.f64()?];
        let n = r.u32()? as usize;
        if n != M::VARIABLES.len() {
            return Err(format!(
                "serialized state has {n} variables, this FMU has {}",
                M::VARIABLES.len()
            ));
        }
        let mut values = Values::from_table(M::VARIABLES);
        for (vr, var) in M::VARIABLES.iter().enumerate() {
            let value = match (r.u8()?, var.kind) {
                (0, Kind::Float64) => Value::F64(r.f64()?),
                (1, Kind::Int32) => Value::I32(r.i32()?),
                (2, Kind::UInt64) => Value::U64(r.u64()?),
                (4, Kind::Int64) => Value::I64(r.i64()?),
                (4, Kind::Enumeration(ty)) => {
                    let x = r.i64()?;
                    if !ty.items.iter().any(|(_, item, _)| *item == x) {
                        return Err(format!(
                            "serialized {} = {x} is not one of its items {}",
                            var.name,
                            ty.listing()
                        ));
                    }
                    Value::I64(x)
                }
                (3, Kind::String) => Value::Str(
                    CString::new(r.string()?).map_err(|_| "a string value contains NUL")?,
                ),
                (tag, kind) => {
                    return Err(format!(
                        "serialized value of {} has tag {tag}, expected {kind:?}",
                        var.name
                    ))
                }
            };
            values.put(vr as u32, value);
        }
        let count = r.u64()?;
        let remaining = (body.len() - r.pos) as u64;
        if count.checked_mul(8) != Some(remaining) {
            return Err(format!(
                "serialized model state claims {count} numbers, {remaining} bytes remain"
            ));
        }
        let state: Vec<f64> = (0..count).map(|_| r.f64()).collect::<Result<_, _>>()?;
        let model = if flags & 16 != 0 {
            M::validate(&values)?;
            let mut m = M::build(&values, resources)?;
            m.load_state(&state)?;
            Some(m)
        } else if state.is_empty() {
            None
        } else {
            return Err("serialized model state without a model".into());
        };
        for (what, x) in [
            ("time", time),
            ("start time", start_time),
            ("input time", inputs_time),
        ] {
            if !x.is_finite() {
                return Err(format!("serialized {what} {x} is not finite"));
            }
        }
        Ok(Self {
            magic: snapshot_magic::<M>(),
            core: Core {
                mode,
                values,
                rebuild: flags & 1 != 0 || model.is_none(),
                // The trial of the current point is recomputed, not stored:
                // it follows exactly from the committed state and the inputs.
                recalculate: true,
                model,
                time,
                start_time,
                stop_time: (flags & 4 != 0).then_some(stop),
                pending_dt: (flags & 8 != 0).then_some(pending),
                inputs_time,
                failed: flags & 32 != 0,
                // Recalculated before anything reads or commits it.
                uncommitted: false,
            },
        })
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let end = self.pos.checked_add(N).filter(|e| *e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("serialized state is truncated at byte {}", self.pos))?;
        let mut a = [0u8; N];
        a.copy_from_slice(&self.bytes[self.pos..end]);
        self.pos = end;
        Ok(a)
    }

    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take::<1>()?[0])
    }

    fn u32(&mut self) -> Result<u32, String> {
        self.take().map(u32::from_le_bytes)
    }

    fn i32(&mut self) -> Result<i32, String> {
        self.take().map(i32::from_le_bytes)
    }

    fn i64(&mut self) -> Result<i64, String> {
        self.take().map(i64::from_le_bytes)
    }

    fn u64(&mut self) -> Result<u64, String> {
        self.take().map(u64::from_le_bytes)
    }

    fn f64(&mut self) -> Result<f64, String> {
        self.take().map(f64::from_le_bytes)
    }

    fn string(&mut self) -> Result<String, String> {
        let n = self.u32()? as usize;
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("serialized state is truncated at byte {}", self.pos))?;
        let s = std::str::from_utf8(&self.bytes[self.pos..end])
            .map_err(|_| "serialized string is not UTF-8")?
            .to_string();
        self.pos = end;
        Ok(s)
    }
}
