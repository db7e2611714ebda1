//! The fdlibm functions (and musl's `hypot`), one original file each, as the Rust `libm` crate
//! 0.2.16 ports them, with its `i!`, `force_eval!` and `div!` helper macros written out, its
//! architecture dispatch and its tests removed. One change of substance: `atan2` passes the
//! rounding error of $y/x$ (computed exactly) to `atan_dd`, an `atan` that folds it in before
//! its last addition, and forms $\pi - z$ with one rounding; fdlibm's `atan2` carries that
//! error into the result (1.4 ulp measured, against the 1 ulp promised here). Every other
//! operation is fdlibm's. Each file keeps its original notice.

mod atan;
mod atan2;
mod cos;
mod hypot;
mod k_cos;
mod k_sin;
mod k_tan;
mod log;
mod log1p;
mod rem_pio2;
mod rem_pio2_large;
mod sin;
mod sincos;
mod tan;

pub use atan::atan;
pub use atan2::atan2;
pub use cos::cos;
pub use hypot::hypot;
pub use log::log;
pub use log1p::log1p;
pub use sin::sin;
pub use sincos::sincos;
pub use tan::tan;

use super::{floor, scalbn};
use k_cos::k_cos;
use k_sin::k_sin;
use k_tan::k_tan;
use rem_pio2::rem_pio2;
use rem_pio2_large::rem_pio2_large;

#[inline]
fn get_high_word(x: f64) -> u32 {
    (x.to_bits() >> 32) as u32
}

#[inline]
fn fabs(x: f64) -> f64 {
    x.abs()
}
