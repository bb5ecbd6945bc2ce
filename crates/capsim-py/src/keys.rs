//! Python's keyword arguments into the front door's key structs (`capsim_front::keys`): the
//! names, ranges and messages of the command line's flags and TOML keys. A refused value
//! raises `ValueError`, an unknown keyword or a value of the wrong type `TypeError`; a
//! keyword renamed since an earlier version is accepted with a `DeprecationWarning`.

use capsim_front::keys::{from_value, names, Keys};
use capsim_front::CapsimError;
use pyo3::exceptions::{PyDeprecationWarning, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};
use serde_json::{Map, Value};

/// A renamed keyword: its old name, its new one, the new value from the old, and whether the
/// old name is deprecated (a `DeprecationWarning`) or Python's own spelling of the key.
pub struct Renamed {
    pub old: &'static str,
    pub new: &'static str,
    pub value: fn(Value) -> Value,
    pub deprecated: bool,
}

/// The same value under the new name.
pub fn same(v: Value) -> Value {
    v
}

/// A switch turned around (`volume_correction = False` is `no_volume_correction = True`).
pub fn negated(v: Value) -> Value {
    match v {
        Value::Bool(b) => Value::Bool(!b),
        other => other,
    }
}

/// A Python value as data: None, a bool, an int, a finite float, a str, or a sequence of
/// numbers (a list, a tuple, a numpy array).
fn to_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<Value> {
    if v.is_none() {
        return Ok(Value::Null);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(Value::from(v.extract::<i64>()?));
    }
    if v.is_instance_of::<PyFloat>() {
        let x: f64 = v.extract()?;
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| error(CapsimError::invalid(key, x, "a finite number")));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::String(v.extract()?));
    }
    if let Ok(list) = v.extract::<Vec<i64>>() {
        return Ok(Value::from(list));
    }
    if let Ok(list) = v.extract::<Vec<f64>>() {
        let values: Option<Vec<Value>> = list
            .iter()
            .map(|&x| serde_json::Number::from_f64(x).map(Value::Number))
            .collect();
        return values.map(Value::Array).ok_or_else(|| {
            error(CapsimError::invalid(
                key,
                format!("{list:?}"),
                "finite numbers",
            ))
        });
    }
    Err(PyTypeError::new_err(format!(
        "invalid {key}: expected a number, a text, True/False or a list of numbers, not {}",
        v.get_type().name()?
    )))
}

/// A refusal as Python's exception: an unknown key or a wrong type a `TypeError`, a value out
/// of its range a `ValueError`.
pub fn error(e: CapsimError) -> PyErr {
    let text = e.to_string();
    if text.contains("unknown field") || text.contains("invalid type") {
        PyTypeError::new_err(text)
    } else {
        PyValueError::new_err(text)
    }
}

/// The keys `K` from keyword arguments, with `set` (a method's fixed keys, e.g. `steady`)
/// over them and the `renamed` keywords translated (a deprecated one with a
/// `DeprecationWarning`).
pub fn keys<K: Keys>(
    py: Python<'_>,
    kwargs: Option<&Bound<'_, PyDict>>,
    set: &[(&str, Value)],
    renamed: &[Renamed],
) -> PyResult<K> {
    keys_except(py, kwargs, set, renamed, &[], "")
}

/// [`keys`] with the keys `refused` (of `K`, but not of this call) refused as `TypeError`,
/// saying `refused_why`.
pub fn keys_except<K: Keys>(
    py: Python<'_>,
    kwargs: Option<&Bound<'_, PyDict>>,
    set: &[(&str, Value)],
    renamed: &[Renamed],
    refused: &[&str],
    refused_why: &str,
) -> PyResult<K> {
    let known: Vec<String> = names::<K>()
        .into_iter()
        .filter(|k| !refused.contains(&k.as_str()))
        .collect();
    let mut map = Map::new();
    for (key, value) in kwargs.into_iter().flat_map(|d| d.iter()) {
        let key: String = key.extract()?;
        let old = renamed.iter().any(|r| r.old == key && r.deprecated);
        if !old && !known.contains(&key) && !refused.contains(&key.as_str()) {
            return Err(PyTypeError::new_err(format!(
                "invalid {key}: unknown field `{key}`, expected one of {}",
                known.join(", ")
            )));
        }
        if refused.contains(&key.as_str()) {
            return Err(PyTypeError::new_err(format!(
                "invalid {key}: not a keyword here ({})",
                refused_why
            )));
        }
        let value = to_value(&key, &value)?;
        match renamed.iter().find(|r| r.old == key) {
            Some(r) if !r.deprecated => {
                map.insert(r.new.to_string(), (r.value)(value));
            }
            Some(r) => {
                let message = format!("capsim: the keyword {} is now {}", r.old, r.new);
                PyErr::warn(
                    py,
                    &py.get_type::<PyDeprecationWarning>(),
                    &std::ffi::CString::new(message).unwrap_or_default(),
                    1,
                )?;
                map.insert(r.new.to_string(), (r.value)(value));
            }
            None => {
                map.insert(key, value);
            }
        }
    }
    for (key, value) in set {
        map.insert(key.to_string(), value.clone());
    }
    from_value(Value::Object(map)).map_err(error)
}
