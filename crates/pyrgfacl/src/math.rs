//! `rgfacl._core.math`, the binding of [`rgfacl_math`]: one of its functions applied
//! element-wise to an array, so that Python can check the functions against a high-precision
//! reference (the tests do, with mpmath) and use the very bits the simulation uses.

use pyo3::prelude::*;
use rgfacl_math as m;

use crate::convert::{array_out, shape_str, take, ArrayIn};
use crate::error::{arg, Result};

/// The unary functions, by their Python name.
type Unary = (&'static str, fn(f64) -> f64);
const UNARY: [Unary; 7] = [
    ("exp", m::exp),
    ("log", m::ln),
    ("log1p", m::ln_1p),
    ("sin", m::sin),
    ("cos", m::cos),
    ("tan", m::tan),
    ("atan", m::atan),
];

/// [`m::exp_lanes`] over consecutive groups of four (the last one padded with zeros).
fn exp_by_fours(xs: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(xs.len() + 3);
    for c in xs.chunks(4) {
        let mut v = [0.0; 4];
        v[..c.len()].copy_from_slice(c);
        m::exp_lanes(&mut v);
        out.extend_from_slice(&v[..c.len()]);
    }
    out
}

/// `name(x)` element-wise (`exp_lanes`: `exp` four lanes at a time, the FIS's SIMD path), or `name(y, x)` for `atan2` and `hypot` (`y` first, as in
/// `math.atan2`; arrays of one shape). NaN and infinities are valid inputs.
#[pyfunction]
#[pyo3(signature = (name, x, y=None))]
pub fn math<'py>(
    py: Python<'py>,
    name: &str,
    x: ArrayIn<'py>,
    y: Option<ArrayIn<'py>>,
) -> Result<Bound<'py, PyAny>> {
    let (shape, xs) = take(&x);
    let out: Vec<f64> = match (name, y) {
        ("atan2" | "hypot", Some(y)) => {
            let (y_shape, ys) = take(&y);
            if y_shape != shape {
                return Err(arg(format!(
                    "x and y must have one shape, got {} and {}",
                    shape_str(&shape),
                    shape_str(&y_shape)
                )));
            }
            let f = if name == "atan2" { m::atan2 } else { m::hypot };
            // atan2(y, x): the first argument given is y.
            xs.iter().zip(&ys).map(|(&a, &b)| f(a, b)).collect()
        }
        ("atan2" | "hypot", None) => {
            return Err(arg(format!("{name} takes two arrays, name(y, x)")));
        }
        ("sin_cos", None) => {
            let mut v = Vec::with_capacity(2 * xs.len());
            for &a in &xs {
                let (s, c) = m::sin_cos(a);
                v.push(s);
                v.push(c);
            }
            let mut s2 = shape.clone();
            s2.push(2);
            return Ok(array_out(py, &s2, v)?.into_any());
        }
        ("exp_lanes", None) => exp_by_fours(&xs),
        (_, Some(_)) => return Err(arg(format!("{name} takes one array, not two"))),
        (_, None) => match UNARY.iter().find(|(n, _)| *n == name) {
            Some((_, f)) => xs.iter().map(|&a| f(a)).collect(),
            None => {
                return Err(arg(format!(
                    "unknown function {name:?}; known: {}, exp_lanes, sin_cos, atan2, hypot",
                    UNARY.map(|(n, _)| n).join(", ")
                )))
            }
        },
    };
    Ok(array_out(py, &shape, out)?.into_any())
}
