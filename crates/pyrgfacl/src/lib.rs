//! Python bindings (`rgfacl._core`) for `fuzzy-core` and `pe-sim`. Bindings only: each class
//! converts its arguments, calls the library and converts the result back; class names mirror
//! the Rust types one to one (`fuzzy_core::Fis` is `rgfacl._core.Fis`). Errors are mapped to
//! Python exceptions in one place, [`error`].
//!
//! Built by maturin from the repository's `pyproject.toml` (`pip install .`), which also turns on
//! `pyo3/extension-module`; without it this crate still links for `cargo test`.

use pyo3::prelude::*;

pub mod convert;
pub mod error;
pub mod fis;
pub mod fll;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<fis::Fis>()?;
    Ok(())
}
