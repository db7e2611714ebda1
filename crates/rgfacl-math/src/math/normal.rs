//! Standard normal draws by the ziggurat method (Marsaglia & Tsang, 2000, "The Ziggurat Method
//! for Generating Random Variables", J. Stat. Softw. 5(8)), in the exact form of `rand_distr` 0.5's
//! `StandardNormal` (256 layers, one `u64` per try: 8 bits pick the layer, 52 give the
//! coordinate; the same tables), with its two float calls, the density's `exp` in the wedge test
//! and the tail's `ln`, taken from this module. So a draw is the same number on every platform,
//! and it is `rand_distr`'s draw wherever the platform's `exp` and `ln` agree with ours (a test
//! counts how often they do not).

use rand::distr::Open01;
use rand::{Rng, RngCore};

use super::ziggurat_tables::{ZIG_NORM_F, ZIG_NORM_R, ZIG_NORM_X};
use super::{exp, ln};

/// One draw from $\mathcal N(0, 1)$.
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
/// let z = rgfacl_math::standard_normal(&mut rng);
/// assert!(z.is_finite());
/// ```
pub fn standard_normal<R: RngCore + ?Sized>(rng: &mut R) -> f64 {
    loop {
        let bits = rng.next_u64();
        let i = bits as usize & 0xff;
        // (bits >> 12) as the fraction of a number in [2, 4), minus 3: u in [-1, 1).
        let u = f64::from_bits((bits >> 12) | (1024u64 << 52)) - 3.0;
        let x = u * ZIG_NORM_X[i];
        if x.abs() < ZIG_NORM_X[i + 1] {
            return x;
        }
        if i == 0 {
            return tail(rng, u);
        }
        let f = ZIG_NORM_F[i + 1] + (ZIG_NORM_F[i] - ZIG_NORM_F[i + 1]) * rng.random::<f64>();
        if f < exp(-x * x / 2.0) {
            return x;
        }
    }
}

/// A draw beyond $R$ (Marsaglia's tail method), with the sign of `u`.
#[cold]
fn tail<R: RngCore + ?Sized>(rng: &mut R, u: f64) -> f64 {
    let mut x = 1.0f64;
    let mut y = 0.0f64;
    while -2.0 * y < x * x {
        let x_: f64 = rng.sample(Open01);
        let y_: f64 = rng.sample(Open01);
        x = ln(x_) / ZIG_NORM_R;
        y = ln(y_);
    }
    if u < 0.0 {
        x - ZIG_NORM_R
    } else {
        ZIG_NORM_R - x
    }
}
