//! Typed value arrays: what one get or set of an FMU transfers, for every FMI 3.0 type
//! (FMI 2.0's Real, Integer, Boolean and String are the Float64, Int32, Boolean and String
//! cases). A scalar is an array of one.

use crate::error::{Error, Result};
use fmi_description::{VarType, Variable};

/// Values of one type, in row-major order.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Float64 (FMI 2.0 Real).
    Float64(Vec<f64>),
    /// Float32.
    Float32(Vec<f32>),
    /// Int8.
    Int8(Vec<i8>),
    /// UInt8.
    UInt8(Vec<u8>),
    /// Int16.
    Int16(Vec<i16>),
    /// UInt16.
    UInt16(Vec<u16>),
    /// Int32 (FMI 2.0 Integer).
    Int32(Vec<i32>),
    /// UInt32.
    UInt32(Vec<u32>),
    /// Int64 (FMI 3.0 Enumeration).
    Int64(Vec<i64>),
    /// UInt64.
    UInt64(Vec<u64>),
    /// Boolean.
    Boolean(Vec<bool>),
    /// String.
    String(Vec<String>),
    /// Binary (each value its bytes).
    Binary(Vec<Vec<u8>>),
}

/// `$body` with `$v` bound to the vector inside `$values`, whatever its type.
macro_rules! each {
    ($values:expr, $v:ident => $body:expr) => {
        match $values {
            Values::Float64($v) => $body,
            Values::Float32($v) => $body,
            Values::Int8($v) => $body,
            Values::UInt8($v) => $body,
            Values::Int16($v) => $body,
            Values::UInt16($v) => $body,
            Values::Int32($v) => $body,
            Values::UInt32($v) => $body,
            Values::Int64($v) => $body,
            Values::UInt64($v) => $body,
            Values::Boolean($v) => $body,
            Values::String($v) => $body,
            Values::Binary($v) => $body,
        }
    };
}

/// The values of `text`, blank-separated, each parsed as a `T`; one value stands for all
/// `count`.
fn list<T: std::str::FromStr + Clone>(
    text: &str,
    count: usize,
    bad: impl Fn() -> Error,
) -> Result<Vec<T>> {
    let v: Vec<T> = text
        .split_whitespace()
        .map(|w| w.parse().map_err(|_| bad()))
        .collect::<Result<_>>()?;
    match v.len() {
        1 if count > 1 => Ok(vec![v[0].clone(); count]),
        n if n == count => Ok(v),
        _ => Err(bad()),
    }
}

/// The bytes of a hexadecimal text (`0a0b0c`, an optional `0x`).
fn hex(text: &str) -> Option<Vec<u8>> {
    let t = text.trim();
    let t = t.strip_prefix("0x").unwrap_or(t);
    if t.len() & 1 == 1 {
        return None;
    }
    (0..t.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(t.get(i..i + 2)?, 16).ok())
        .collect()
}

impl Values {
    /// `count` default values of `ty` (0, false, empty).
    pub fn zeros(ty: VarType, count: usize) -> Values {
        match ty {
            VarType::Float64 => Values::Float64(vec![0.0; count]),
            VarType::Float32 => Values::Float32(vec![0.0; count]),
            VarType::Int8 => Values::Int8(vec![0; count]),
            VarType::UInt8 => Values::UInt8(vec![0; count]),
            VarType::Int16 => Values::Int16(vec![0; count]),
            VarType::UInt16 => Values::UInt16(vec![0; count]),
            VarType::Int32 => Values::Int32(vec![0; count]),
            VarType::UInt32 => Values::UInt32(vec![0; count]),
            VarType::Int64 => Values::Int64(vec![0; count]),
            VarType::UInt64 => Values::UInt64(vec![0; count]),
            VarType::Boolean => Values::Boolean(vec![false; count]),
            VarType::String => Values::String(vec![String::new(); count]),
            VarType::Binary => Values::Binary(vec![vec![]; count]),
        }
    }

    /// Parses `text` as `count` values of `ty` (numbers and booleans blank-separated, one
    /// value for all; a String is the text itself, a Binary its hexadecimal bytes); the
    /// error names `what`.
    ///
    /// ```
    /// use fmi_description::VarType;
    /// use cosim::values::Values;
    /// assert_eq!(Values::parse(VarType::Float64, "1 2.5 3", 3, "x").unwrap(), Values::Float64(vec![1.0, 2.5, 3.0]));
    /// assert_eq!(Values::parse(VarType::UInt8, "7", 2, "x").unwrap(), Values::UInt8(vec![7, 7]));
    /// assert!(Values::parse(VarType::Int8, "300", 1, "m.i").unwrap_err().to_string().contains("m.i"));
    /// assert_eq!(Values::parse(VarType::Binary, "0a0B", 1, "x").unwrap(), Values::Binary(vec![vec![10, 11]]));
    /// ```
    pub fn parse(ty: VarType, text: &str, count: usize, what: &str) -> Result<Values> {
        Values::parse_typed(ty, ty.name(), text, count, what)
    }

    /// As [`Values::parse`] for the variable `v` (the error names its type as written:
    /// `Real` for an FMI 2.0 variable).
    pub fn parse_for(v: &Variable, text: &str, count: usize, what: &str) -> Result<Values> {
        Values::parse_typed(v.var_type, v.type_name, text, count, what)
    }

    fn parse_typed(
        ty: VarType,
        type_name: &str,
        text: &str,
        count: usize,
        what: &str,
    ) -> Result<Values> {
        let bad = || {
            Error::Setting(format!(
                "{what}: {text:?} is not {} {}",
                if count == 1 {
                    "a valid".to_string()
                } else {
                    format!("1 or {count} valid")
                },
                type_name
            ))
        };
        let one = |v| {
            if count == 1 {
                Ok(v)
            } else {
                Err(Error::Setting(format!(
                    "{what}: a {type_name} array is not set from one text; set its elements one by one (name[i]=...)"
                )))
            }
        };
        Ok(match ty {
            VarType::Float64 => Values::Float64(list(text, count, bad)?),
            VarType::Float32 => Values::Float32(list(text, count, bad)?),
            VarType::Int8 => Values::Int8(list(text, count, bad)?),
            VarType::UInt8 => Values::UInt8(list(text, count, bad)?),
            VarType::Int16 => Values::Int16(list(text, count, bad)?),
            VarType::UInt16 => Values::UInt16(list(text, count, bad)?),
            VarType::Int32 => Values::Int32(list(text, count, bad)?),
            VarType::UInt32 => Values::UInt32(list(text, count, bad)?),
            VarType::Int64 => Values::Int64(list(text, count, bad)?),
            VarType::UInt64 => Values::UInt64(list(text, count, bad)?),
            VarType::Boolean => {
                let words: Vec<String> = list(text, count, bad)?;
                let b = words
                    .iter()
                    .map(|w| match w.as_str() {
                        "true" | "1" => Ok(true),
                        "false" | "0" => Ok(false),
                        _ => Err(bad()),
                    })
                    .collect::<Result<_>>()?;
                Values::Boolean(b)
            }
            VarType::String => one(Values::String(vec![text.to_string()]))?,
            VarType::Binary => one(Values::Binary(vec![hex(text).ok_or_else(bad)?]))?,
        })
    }

    /// The type of the values.
    pub fn var_type(&self) -> VarType {
        match self {
            Values::Float64(_) => VarType::Float64,
            Values::Float32(_) => VarType::Float32,
            Values::Int8(_) => VarType::Int8,
            Values::UInt8(_) => VarType::UInt8,
            Values::Int16(_) => VarType::Int16,
            Values::UInt16(_) => VarType::UInt16,
            Values::Int32(_) => VarType::Int32,
            Values::UInt32(_) => VarType::UInt32,
            Values::Int64(_) => VarType::Int64,
            Values::UInt64(_) => VarType::UInt64,
            Values::Boolean(_) => VarType::Boolean,
            Values::String(_) => VarType::String,
            Values::Binary(_) => VarType::Binary,
        }
    }

    /// The number of values.
    pub fn len(&self) -> usize {
        each!(self, v => v.len())
    }

    /// No values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Value `i` as a number for a result column: floats as they are (Float32 exactly),
    /// integers converted (exact up to 2^53 in magnitude), booleans 0 or 1, strings and
    /// binaries NaN.
    pub fn number(&self, i: usize) -> f64 {
        match self {
            Values::Float64(v) => v[i],
            Values::Float32(v) => v[i] as f64,
            Values::Int8(v) => v[i] as f64,
            Values::UInt8(v) => v[i] as f64,
            Values::Int16(v) => v[i] as f64,
            Values::UInt16(v) => v[i] as f64,
            Values::Int32(v) => v[i] as f64,
            Values::UInt32(v) => v[i] as f64,
            Values::Int64(v) => v[i] as f64,
            Values::UInt64(v) => v[i] as f64,
            Values::Boolean(v) => v[i] as u8 as f64,
            Values::String(_) | Values::Binary(_) => f64::NAN,
        }
    }

    /// Copies `len` values of `src` from `from` over this one's from `to`; None when the
    /// types differ or a range is out of bounds.
    pub fn copy_from(&mut self, to: usize, src: &Values, from: usize, len: usize) -> Option<()> {
        macro_rules! copy {
            ($($t:ident),*) => {
                match (self, src) {
                    $((Values::$t(d), Values::$t(s)) => d
                        .get_mut(to..to + len)?
                        .clone_from_slice(s.get(from..from + len)?),)*
                    _ => return None,
                }
            };
        }
        copy!(
            Float64, Float32, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Boolean,
            String, Binary
        );
        Some(())
    }
}
