//! numpy in, plain Rust values out, and back: the conversions every binding shares.
//!
//! Inputs are taken as any array-like (numpy array, list, tuple; integers are cast to `float64`)
//! and their shape is checked here, so a wrong shape is a `ValueError` that names the argument
//! and the shape expected and found. Outputs are fresh numpy arrays that own their data (moved
//! out of a `Vec` with no copy), so no two calls ever share memory.

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{
    AllowTypeChange, Element, IntoPyArray, PyArrayDyn, PyArrayLikeDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyOverflowError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::{arg, Result};

/// Any array-like of floats, any number of dimensions.
pub type ArrayIn<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// Shape as Python prints it: `(2, 3)`, `(6,)`, `()`.
pub fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The shape and the values (in C order, whatever the memory layout) of an array argument.
pub fn take(a: &ArrayIn<'_>) -> (Vec<usize>, Vec<f64>) {
    (a.shape().to_vec(), a.as_array().iter().copied().collect())
}

/// The values of `a`, which must have `ndim` dimensions; `what` describes the expected shape in
/// the error message, e.g. `"means must have shape (n, h)"`.
pub fn take_ndim(a: &ArrayIn<'_>, ndim: usize, what: &str) -> Result<(Vec<usize>, Vec<f64>)> {
    let (shape, v) = take(a);
    if shape.len() != ndim {
        return Err(arg(format!(
            "{what}, got a {}-D array of shape {}",
            shape.len(),
            shape_str(&shape)
        )));
    }
    Ok((shape, v))
}

/// A fresh numpy array of the given shape owning `data` (which must hold exactly the product of
/// `shape` values): `float64`, `int64` or `bool` by the element type.
pub fn array_out<'py, T: Element>(
    py: Python<'py>,
    shape: &[usize],
    data: Vec<T>,
) -> Result<Bound<'py, PyArrayDyn<T>>> {
    let n = data.len();
    ArrayD::from_shape_vec(IxDyn(shape), data)
        .map(|a| a.into_pyarray(py))
        .map_err(|_| {
            arg(format!(
                "internal error: {n} values do not fill shape {}",
                shape_str(shape)
            ))
        })
}

/// `TypeError` if `obj` is a `bool`: `True` and `False` are Python `int`s, but never a count,
/// a level, a seed or a number here (`level=True` would otherwise be level 1). The one place
/// the bindings' whole-number conversions ([`whole`], [`count`], [`seed`]) and level names
/// refuse them.
pub fn reject_bool(obj: &Bound<'_, PyAny>, name: &str) -> Result<()> {
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(crate::error::Error::Py(
            pyo3::exceptions::PyTypeError::new_err(format!(
                "{name} must be a number, not a bool (got {obj})"
            )),
        ));
    }
    Ok(())
}

/// A whole-number argument as `i64`. An integer too large for `i64` is a `ValueError` naming the
/// argument (not the `OverflowError` of the default conversion); a non-integer stays a
/// `TypeError`.
pub fn whole(obj: &Bound<'_, PyAny>, name: &str) -> Result<i64> {
    reject_bool(obj, name)?;
    match obj.extract::<i64>() {
        Ok(v) => Ok(v),
        Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => {
            Err(arg(format!("{name} = {obj} is out of range")))
        }
        Err(e) => Err(e.into()),
    }
}

/// A count argument (trials, episodes, steps) as `usize`; a `bool` is a `TypeError`. Zero passes (the library says why it is
/// not allowed); a negative or huge integer is a `ValueError` naming the argument.
pub fn count(obj: &Bound<'_, PyAny>, name: &str) -> Result<usize> {
    let v = whole(obj, name)?;
    usize::try_from(v).map_err(|_| arg(format!("{name} must be a whole number >= 1, got {v}")))
}

/// A seed argument: a whole number in `0 ..= 2**64 - 1`, as on the command line.
pub fn seed(obj: &Bound<'_, PyAny>) -> Result<u64> {
    reject_bool(obj, "seed")?;
    match obj.extract::<u64>() {
        Ok(v) => Ok(v),
        Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => Err(arg(format!(
            "seed must be a whole number in 0 ..= 2**64 - 1, got {obj}"
        ))),
        Err(e) => Err(e.into()),
    }
}

/// Read `obj` (a mapping with the sections and keys of the TOML form, holding numbers, strings,
/// lists and mappings) into `T` with `T`'s own serde rules; an error names the dotted path of
/// the key that is wrong (`pursuer.speed`), not a position in some text. A `bool` where `T`
/// holds a number (`{"dt": True}`) is refused, naming its key, as TOML refuses it.
pub fn from_py<T: serde::de::DeserializeOwned + serde::Serialize>(
    obj: &Bound<'_, PyAny>,
    what: &str,
) -> Result<T> {
    let mut de = pythonize::Depythonizer::from_object(obj);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." || path.is_empty() {
            arg(format!("invalid {what}: {inner}"))
        } else {
            arg(format!("invalid {what}: `{path}`: {inner}"))
        }
    })?;
    if let Ok(read) = serde_json::to_value(&value) {
        if let Some(path) = bool_for_number(obj, &read, String::new()) {
            return Err(arg(format!(
                "invalid {what}: `{path}`: expected a number, found a bool"
            )));
        }
    }
    Ok(value)
}

/// The dotted path of a `bool` in `obj` that `read` (what it was read into) holds as a number.
fn bool_for_number(
    obj: &Bound<'_, PyAny>,
    read: &serde_json::Value,
    path: String,
) -> Option<String> {
    use pyo3::types::{PyDict, PyList, PyTuple};
    let join = |k: &str| {
        if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return read.is_number().then_some(path);
    }
    if let (Ok(d), serde_json::Value::Object(m)) = (obj.cast::<PyDict>(), read) {
        for (k, v) in d.iter() {
            let Ok(k) = k.extract::<String>() else {
                continue;
            };
            if let Some(r) = m.get(&k) {
                if let Some(p) = bool_for_number(&v, r, join(&k)) {
                    return Some(p);
                }
            }
        }
    } else if let serde_json::Value::Array(a) = read {
        let items: Vec<Bound<'_, PyAny>> = if let Ok(l) = obj.cast::<PyList>() {
            l.iter().collect()
        } else if let Ok(t) = obj.cast::<PyTuple>() {
            t.iter().collect()
        } else {
            return None;
        };
        for (i, (v, r)) in items.iter().zip(a).enumerate() {
            if let Some(p) = bool_for_number(v, r, join(&i.to_string())) {
                return Some(p);
            }
        }
    }
    None
}

/// A result serialised as the binary prints it with `--json` (`serde_json::to_string`), read
/// back by Python's `json.loads`.
pub(crate) fn json_value(
    py: Python<'_>,
    text: serde_json::Result<String>,
) -> Result<Bound<'_, PyAny>> {
    let text = text.map_err(|e| arg(format!("internal error: cannot serialise a result: {e}")))?;
    Ok(py.import("json")?.call_method1("loads", (text,))?)
}

pub(crate) fn json_dict(
    py: Python<'_>,
    text: serde_json::Result<String>,
) -> Result<Bound<'_, PyDict>> {
    Ok(json_value(py, text)?
        .cast_into::<PyDict>()
        .map_err(PyErr::from)?)
}
