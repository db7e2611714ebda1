//! `rgfacl._core.Fis`, the binding of [`fuzzy_core::Fis`] (zero-order TSK FIS, Eqs. 12-17, with
//! the exact gradients of Eqs. 39, 61 and 77).
//!
//! Shapes on the Python side: means and widths are `(n, h)` arrays (row `i` holds input `i`'s
//! MFs, the Rust input-major order), consequents an `(h**n,)` array in the Rust rule order (first
//! input slowest). Every method converts, calls the library, and converts back.

use fuzzy_core::Tuned;
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple, PyType};

use crate::convert::{array_out, shape_str, take, take_ndim, whole, ArrayIn};
use crate::error::{arg, json, Error, Result};

/// Zero-order Takagi-Sugeno fuzzy inference system with Gaussian MFs, product inference and the
/// centre-average defuzzifier (the paper's Eqs. 12-17).
#[pyclass(module = "rgfacl._core", name = "Fis", eq)]
#[derive(Clone, PartialEq)]
pub struct Fis {
    pub inner: fuzzy_core::Fis,
}

/// Inputs of one call: a single point (`(n,)`) or a batch (`(N, n)`), flattened row by row.
struct Points {
    batch: Option<usize>,
    values: Vec<f64>,
}

impl Fis {
    fn h_total(&self) -> usize {
        self.inner.n_inputs() * self.inner.n_mfs()
    }

    fn points(&self, x: &ArrayIn<'_>) -> Result<Points> {
        let n = self.inner.n_inputs();
        let (shape, values) = take(x);
        match shape[..] {
            [m] if m == n => Ok(Points {
                batch: None,
                values,
            }),
            [rows, m] if m == n => Ok(Points {
                batch: Some(rows),
                values,
            }),
            _ => Err(arg(format!(
                "x must have shape (n,) or (N, n) with n = {n} inputs, got shape {}",
                shape_str(&shape)
            ))),
        }
    }
}

/// Prefix a library error with the batch row it came from.
fn in_row(row: usize, e: fuzzy_core::FisError) -> Error {
    arg(format!("x[{row}]: {e}"))
}

#[pymethods]
impl Fis {
    /// `Fis(means, sigmas, consequents)`: means and sigmas of shape `(n, h)`, consequents of
    /// shape `(h**n,)` (first input slowest).
    #[new]
    fn py_new(means: ArrayIn<'_>, sigmas: ArrayIn<'_>, consequents: ArrayIn<'_>) -> Result<Self> {
        let (ms, m) = take_ndim(&means, 2, "means must have shape (n, h)")?;
        let (ss, s) = take_ndim(&sigmas, 2, "sigmas must have shape (n, h)")?;
        let (_, k) = take_ndim(&consequents, 1, "consequents must have shape (h**n,)")?;
        if ss != ms {
            return Err(arg(format!(
                "sigmas must have the shape of means {}, got {}",
                shape_str(&ms),
                shape_str(&ss)
            )));
        }
        Ok(Fis {
            inner: fuzzy_core::Fis::new(ms[0], ms[1], m, s, k)?,
        })
    }

    /// `Fis.grid(ranges, n_mfs, consequent=0.0)`: `n_mfs` means spread evenly over each input's
    /// `(lo, hi)` range (end points included), neighbours crossing at 1/2.
    #[staticmethod]
    #[pyo3(signature = (ranges, n_mfs, consequent = 0.0))]
    fn grid(ranges: ArrayIn<'_>, n_mfs: &Bound<'_, PyAny>, consequent: f64) -> Result<Self> {
        let n_mfs = whole(n_mfs, "n_mfs")?;
        let (shape, r) = take_ndim(&ranges, 2, "ranges must have shape (n, 2)")?;
        if shape[1] != 2 {
            return Err(arg(format!(
                "ranges must have shape (n, 2), one (lo, hi) pair per input, got shape {}",
                shape_str(&shape)
            )));
        }
        let h =
            usize::try_from(n_mfs).map_err(|_| arg(format!("n_mfs must be >= 1, got {n_mfs}")))?;
        if !consequent.is_finite() {
            return Err(arg(format!("consequent = {consequent} is not finite")));
        }
        let pairs: Vec<(f64, f64)> = r.chunks_exact(2).map(|p| (p[0], p[1])).collect();
        Ok(Fis {
            inner: fuzzy_core::Fis::grid(&pairs, h, consequent)?,
        })
    }

    /// Number of inputs `n`.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.inner.n_inputs()
    }

    /// Membership functions per input `h`.
    #[getter]
    fn n_mfs(&self) -> usize {
        self.inner.n_mfs()
    }

    /// Number of rules `L = h**n`.
    #[getter]
    fn n_rules(&self) -> usize {
        self.inner.n_rules()
    }

    /// Number of parameters `2 n h + L`.
    #[getter]
    fn n_params(&self) -> usize {
        self.inner.n_params()
    }

    /// Means, shape `(n, h)` (a copy).
    #[getter]
    fn means<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let shape = [self.inner.n_inputs(), self.inner.n_mfs()];
        array_out(py, &shape, self.inner.means().to_vec())
    }

    /// Widths sigma, shape `(n, h)` (a copy).
    #[getter]
    fn sigmas<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let shape = [self.inner.n_inputs(), self.inner.n_mfs()];
        array_out(py, &shape, self.inner.sigmas().to_vec())
    }

    /// Consequents, shape `(L,)` (a copy); assigning checks length and finiteness.
    #[getter]
    fn consequents<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        array_out(
            py,
            &[self.inner.n_rules()],
            self.inner.consequents().to_vec(),
        )
    }

    #[setter(consequents)]
    fn set_consequents(&mut self, k: ArrayIn<'_>) -> Result<()> {
        let (_, k) = take_ndim(&k, 1, "consequents must have shape (h**n,)")?;
        Ok(self.inner.set_consequents(&k)?)
    }

    /// All parameters as one flat array `[means (n*h), sigmas (n*h), consequents (L)]`, the
    /// layout of the flat gradient (a copy).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        array_out(py, &[self.inner.n_params()], self.inner.params().to_vec())
    }

    /// Replace all parameters at once from a flat array in the layout of `params`; checked, and
    /// nothing changes on error.
    fn set_params(&mut self, params: ArrayIn<'_>) -> Result<()> {
        let (_, p) = take_ndim(&params, 1, "params must have shape (n_params,)")?;
        Ok(self.inner.set_params(&p)?)
    }

    /// The lower bound `apply_step` keeps on every width.
    #[getter]
    fn sigma_floor(&self) -> f64 {
        self.inner.sigma_floor()
    }

    #[setter(sigma_floor)]
    fn set_sigma_floor(&mut self, floor: f64) -> Result<()> {
        Ok(self.inner.set_sigma_floor(floor)?)
    }

    /// The output Z(x) (Eq. 14): a float for `x` of shape `(n,)`, an array of shape `(N,)` for
    /// `x` of shape `(N, n)`.
    fn evaluate<'py>(&mut self, py: Python<'py>, x: ArrayIn<'py>) -> Result<Bound<'py, PyAny>> {
        let pts = self.points(&x)?;
        drop(x);
        match pts.batch {
            None => Ok(PyFloat::new(py, self.inner.eval(&pts.values)?).into_any()),
            Some(rows) => {
                let n = self.inner.n_inputs();
                let fis = &mut self.inner;
                let out = py.detach(|| {
                    let mut out = Vec::with_capacity(rows);
                    for (r, xr) in pts.values.chunks_exact(n).enumerate() {
                        out.push(fis.eval(xr).map_err(|e| in_row(r, e))?);
                    }
                    Ok::<_, Error>(out)
                })?;
                Ok(array_out(py, &[rows], out)?.into_any())
            }
        }
    }

    /// `(output, d_consequents, d_means, d_sigmas)`: the output and its exact gradient
    /// (Eqs. 39, 77, 61). For `x` of shape `(n,)`: a float and arrays of shapes `(L,)`, `(n, h)`,
    /// `(n, h)`; for `x` of shape `(N, n)`: arrays of shapes `(N,)`, `(N, L)`, `(N, n, h)`,
    /// `(N, n, h)`.
    fn gradient<'py>(&mut self, py: Python<'py>, x: ArrayIn<'py>) -> Result<Bound<'py, PyTuple>> {
        let pts = self.points(&x)?;
        drop(x);
        let (n, h, l) = (
            self.inner.n_inputs(),
            self.inner.n_mfs(),
            self.inner.n_rules(),
        );
        let ht = self.h_total();
        let rows = pts.batch.unwrap_or(1);
        let fis = &mut self.inner;
        let mut run = || {
            let mut z = Vec::with_capacity(rows);
            let (mut dk, mut dm, mut ds) = (
                Vec::with_capacity(rows * l),
                Vec::with_capacity(rows * ht),
                Vec::with_capacity(rows * ht),
            );
            let mut g = vec![0.0; 2 * ht + l];
            for (r, xr) in pts.values.chunks_exact(n).enumerate() {
                let zr = fis.eval_grad(xr, &mut g).map_err(|e| match pts.batch {
                    Some(_) => in_row(r, e),
                    None => Error::Fis(e),
                })?;
                z.push(zr);
                let (gm, gs, gk) = fis.split(&g);
                dm.extend_from_slice(gm);
                ds.extend_from_slice(gs);
                dk.extend_from_slice(gk);
            }
            Ok::<_, Error>((z, dk, dm, ds))
        };
        let (z, dk, dm, ds) = match pts.batch {
            None => run()?,
            Some(_) => py.detach(run)?,
        };
        let items: [Bound<'py, PyAny>; 4] = match pts.batch {
            None => [
                PyFloat::new(py, z[0]).into_any(),
                array_out(py, &[l], dk)?.into_any(),
                array_out(py, &[n, h], dm)?.into_any(),
                array_out(py, &[n, h], ds)?.into_any(),
            ],
            Some(rows) => [
                array_out(py, &[rows], z)?.into_any(),
                array_out(py, &[rows, l], dk)?.into_any(),
                array_out(py, &[rows, n, h], dm)?.into_any(),
                array_out(py, &[rows, n, h], ds)?.into_any(),
            ],
        };
        Ok(PyTuple::new(py, items)?)
    }

    /// The normalised firing strengths Phi_l(x) (Eq. 15): shape `(L,)` for `x` of shape `(n,)`,
    /// `(N, L)` for `x` of shape `(N, n)`.
    fn normalized_firing<'py>(
        &mut self,
        py: Python<'py>,
        x: ArrayIn<'py>,
    ) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let pts = self.points(&x)?;
        drop(x);
        let (n, l) = (self.inner.n_inputs(), self.inner.n_rules());
        let rows = pts.batch.unwrap_or(1);
        let mut out = vec![0.0; rows * l];
        for (r, (xr, o)) in pts
            .values
            .chunks_exact(n)
            .zip(out.chunks_exact_mut(l))
            .enumerate()
        {
            self.inner
                .normalized_firing(xr, o)
                .map_err(|e| match pts.batch {
                    Some(_) => in_row(r, e),
                    None => Error::Fis(e),
                })?;
        }
        match pts.batch {
            None => array_out(py, &[l], out),
            Some(rows) => array_out(py, &[rows, l], out),
        }
    }

    /// The incidence matrix xi (Eq. 60), shape `(n*h, L)`: 1 where MF j takes part in rule l.
    fn incidence<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let xi = self.inner.incidence();
        let (rows, cols) = xi.shape();
        let data = (0..rows)
            .flat_map(|j| (0..cols).map(move |l| (j, l)))
            .map(|(j, l)| xi[(j, l)])
            .collect();
        array_out(py, &[rows, cols], data)
    }

    /// One learning step `params += scale * grad` on the parameters selected by `tuned`
    /// (`"all"` or `"consequents"`), widths then kept at or above `sigma_floor`. `grad` is flat,
    /// in the layout of `params`. Rejected, with nothing changed, if any parameter would become
    /// non-finite.
    #[pyo3(signature = (scale, grad, tuned = "all"))]
    fn apply_step(&mut self, scale: f64, grad: ArrayIn<'_>, tuned: &str) -> Result<()> {
        let tuned: Tuned = tuned.parse().map_err(arg)?;
        let (_, g) = take_ndim(&grad, 1, "grad must have shape (n_params,)")?;
        Ok(self.inner.apply_step(scale, &g, tuned)?)
    }

    /// The FIS in fuzzylite's FLL language (Gaussian `s = sigma / sqrt(2)`, product
    /// conjunction, weighted-average TSK output, constant terms), every number exact. Inputs are
    /// named `input_names` (default `s1 .. sn`), MF terms `mf0 ..`, consequent terms `k0 ..`.
    #[pyo3(signature = (name = "rgfacl", input_names = None, output_name = "z"))]
    fn to_fll(
        &self,
        name: &str,
        input_names: Option<Vec<String>>,
        output_name: &str,
    ) -> Result<String> {
        let inputs = input_names.unwrap_or_else(|| {
            (1..=self.inner.n_inputs())
                .map(|i| format!("s{i}"))
                .collect()
        });
        fuzzy_core::fll::to_fll(&self.inner, name, &inputs, output_name).map_err(arg)
    }

    /// The FIS as JSON (every float exact); `Fis.from_json` reads it back.
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner).map_err(|e| json("FIS", e))
    }

    /// Read a FIS written by `to_json`, checked as in the constructor.
    #[classmethod]
    fn from_json(_cls: &Bound<'_, PyType>, text: &str) -> Result<Self> {
        Ok(Fis {
            inner: serde_json::from_str(text).map_err(|e| json("FIS", e))?,
        })
    }

    /// Pickle through the JSON form: `Fis.from_json(fis.to_json())`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Result<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let text = slf.borrow().to_json()?;
        let args = PyTuple::new(py, [text])?;
        Ok(PyTuple::new(py, [from_json, args.into_any()])?)
    }

    fn __repr__(&self) -> String {
        format!(
            "Fis(n_inputs={}, n_mfs={}, n_rules={})",
            self.inner.n_inputs(),
            self.inner.n_mfs(),
            self.inner.n_rules()
        )
    }
}
