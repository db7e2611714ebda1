//! The fixed-size and generic kernels behind [`Fis`](super::Fis): firing (Eqs. 12-16, shifted
//! by each input's largest exponent), the gradients (Eqs. 39, 61, 77), two 2x3 evaluations side
//! by side, and the parameter steps. Written once over a [`Shape`]: [`Fixed`] gives the
//! compiler the paper's 2-input, 3-MF sizes to unroll, [`Dyn`] serves every other shape.

use rgfacl_math as math;

use super::{FireMemo, FisError, Scratch};

/// Two evaluations of the 2-input, 3-MF FIS side by side (lane `k` is input `x[k]`), each
/// with exactly the operations, in exactly the order, of `fire_impl` and `grad_impl` for that shape (the
/// shift by the maximum exponent, `exp(0) = 1`, the outer product, the sums and Eqs. 39, 61,
/// 77). Storing the lanes next to each other lets the compiler pair the arithmetic in SIMD
/// registers. Returns `None`, having written nothing, when an input is non-finite or too far
/// from every mean; the caller then takes the plain path, which reports the error.
#[inline(always)]
pub(super) fn pair_2x3(
    p: &[f64; 21],
    inv: &[f64; 6],
    x: [[f64; 2]; 2],
    g: [&mut [f64; 21]; 2],
) -> Option<(f64, f64)> {
    const K: usize = 2;
    if !x.iter().flatten().all(|v| v.is_finite()) {
        return None;
    }
    let (m, k) = (&p[..6], &p[12..]);
    // Exponents e[j][lane], then memberships.
    let mut mu = [[0.0f64; K]; 6];
    for i in 0..2 {
        let mut emax = [f64::NEG_INFINITY; K];
        for j in 3 * i..3 * i + 3 {
            for l in 0..K {
                let d = (x[l][i] - m[j]) * inv[j];
                let e = -(d * d);
                mu[j][l] = e;
                emax[l] = emax[l].max(e);
            }
        }
        if !emax.iter().all(|e| e.is_finite()) {
            return None;
        }
        for row in &mut mu[3 * i..3 * i + 3] {
            for l in 0..K {
                row[l] -= emax[l];
            }
        }
    }
    exp_all(mu.as_flattened_mut());
    // Firing strengths w[rule][lane] (first input slowest) and their sum, summed from -0.0
    // in rule order as `Iterator::sum` does.
    let mut w = [[0.0f64; K]; 9];
    let mut s = [-0.0f64; K];
    for r in 0..9 {
        for l in 0..K {
            w[r][l] = 1.0 * mu[r / 3][l] * mu[3 + r % 3][l];
            s[l] += w[r][l];
        }
    }
    let mut inv_s = [0.0f64; K];
    let mut z = [0.0f64; K];
    for l in 0..K {
        inv_s[l] = 1.0 / s[l];
    }
    for r in 0..9 {
        for l in 0..K {
            let phi = w[r][l] * inv_s[l];
            g[l][12 + r] = phi; // Eq. 39
            z[l] += phi * k[r];
        }
    }
    // c_r = (k_r - Z) omega_r / sum(omega), reusing w.
    for r in 0..9 {
        for l in 0..K {
            w[r][l] = (k[r] - z[l]) * w[r][l] * inv_s[l];
        }
    }
    // Per-MF sums in the kernel's order: for input 1 one rule per block, blocks added in turn
    // onto 0.0; for input 0 one block of three rules (summed from -0.0) added onto 0.0.
    let mut acc = [[0.0f64; K]; 6];
    for a in 0..3 {
        for l in 0..K {
            let mut t = 0.0;
            for outer in [0, 3, 6] {
                t += -0.0 + w[outer + a][l];
            }
            acc[3 + a][l] = t;
            acc[a][l] = 0.0 + (-0.0 + w[3 * a][l] + w[3 * a + 1][l] + w[3 * a + 2][l]);
        }
    }
    for j in 0..6 {
        for l in 0..K {
            let dx = x[l][j / 3] - m[j];
            let t = 2.0 * dx * inv[j] * inv[j] * acc[j][l];
            g[l][j] = t; // Eq. 77
            g[l][6 + j] = t * dx * inv[j]; // Eq. 61
        }
    }
    Some((z[0], z[1]))
}

/// `exp` of every element in place, lane-wise (SIMD) for the 2x3 shape's 6 and 12
/// exponents: each element gets exactly [`math::exp`]'s bits either way.
#[inline(always)]
pub(super) fn exp_all(v: &mut [f64]) {
    if let Ok(v) = <&mut [f64; 6]>::try_from(&mut *v) {
        math::exp_lanes(v);
    } else if let Ok(v) = <&mut [f64; 12]>::try_from(&mut *v) {
        math::exp_lanes(v);
    } else {
        for m in v {
            *m = math::exp(*m);
        }
    }
}

/// Raise every width to at least `floor`, then refresh the cached reciprocals.
#[inline(always)]
pub(super) fn floor_and_refresh(sigmas: &mut [f64], inv_sigma: &mut [f64], floor: f64) {
    for s in sigmas.iter_mut() {
        if *s < floor {
            *s = floor;
        }
    }
    for (inv, s) in inv_sigma.iter_mut().zip(sigmas.iter()) {
        *inv = 1.0 / s;
    }
}

/// [`step_slice`] for a compile-time length: the new values go to a stack array first, and
/// one probe per lane pair, $\sum (v - v)$, is 0 exactly when every new value is finite ($v - v$
/// is $+0$ for a finite $v$ and NaN otherwise), so the check is a few packed subtractions and
/// the values are computed once.
#[inline(always)]
#[allow(clippy::eq_op)] // `v - v` is the finiteness probe, not a mistake.
pub(super) fn step_fixed<const N: usize>(
    params: &mut [f64; N],
    grad: &[f64; N],
    scale: f64,
) -> Result<(), usize> {
    let mut new = [0.0f64; N];
    let mut probe = [0.0f64; 2];
    for i in 0..N {
        new[i] = params[i] + scale * grad[i];
        probe[i % 2] += new[i] - new[i];
    }
    if probe[0] == 0.0 && probe[1] == 0.0 {
        *params = new;
        Ok(())
    } else {
        Err(new.iter().position(|v| !v.is_finite()).unwrap_or(0))
    }
}

/// `params += scale * grad` if every result is finite; otherwise nothing changes and the first
/// offending index is returned.
#[inline(always)]
pub(super) fn step_slice(params: &mut [f64], grad: &[f64], scale: f64) -> Result<(), usize> {
    let grad = &grad[..params.len()];
    // A branch-free check first (it vectorises); the index is looked for only on failure.
    let all_finite = params
        .iter()
        .zip(grad)
        .fold(true, |ok, (p, g)| ok & (p + scale * g).is_finite());
    if !all_finite {
        let i = (0..params.len())
            .find(|&i| !(params[i] + scale * grad[i]).is_finite())
            .unwrap_or(0);
        return Err(i);
    }
    for (p, g) in params.iter_mut().zip(grad) {
        *p += scale * g;
    }
    Ok(())
}

/// The FIS shape seen by the kernels below. The kernels are written once; [`Fixed`] makes the
/// loop bounds compile-time constants for the paper's shape (2 inputs, 3 MFs, 9 rules) so the
/// compiler unrolls them, [`Dyn`] serves every other shape.
pub(super) trait Shape: Copy {
    fn n(self) -> usize;
    fn h(self) -> usize;
    /// The number of rules, $h^n$.
    fn l(self) -> usize;
}

#[derive(Clone, Copy)]
pub(super) struct Fixed<const N: usize, const H: usize, const L: usize>;
impl<const N: usize, const H: usize, const L: usize> Shape for Fixed<N, H, L> {
    #[inline(always)]
    fn n(self) -> usize {
        N
    }
    #[inline(always)]
    fn h(self) -> usize {
        H
    }
    #[inline(always)]
    fn l(self) -> usize {
        L
    }
}

#[derive(Clone, Copy)]
pub(super) struct Dyn {
    pub(super) n: usize,
    pub(super) h: usize,
    pub(super) l: usize,
}
impl Shape for Dyn {
    #[inline(always)]
    fn n(self) -> usize {
        self.n
    }
    #[inline(always)]
    fn h(self) -> usize {
        self.h
    }
    #[inline(always)]
    fn l(self) -> usize {
        self.l
    }
}

/// Working memory of one gradient pass: the FIS's own scratch vectors, or stack arrays for the
/// fixed shape.
pub(super) struct Bufs<'a> {
    /// $1/\sigma_j$, length H.
    pub(super) inv_sigma: &'a [f64],
    /// Shifted firing strengths, length L.
    pub(super) w: &'a mut [f64],
    /// Per-MF sums, length H.
    pub(super) acc: &'a mut [f64],
}

/// Fill `mu` with shifted memberships and `w` with shifted firing strengths
/// $\tilde\omega_l = \omega_l / \max_l \omega_l$; return $\sum_l \tilde\omega_l \ge 1$.
#[inline(always)]
pub(super) fn fire_impl<S: Shape>(
    shape: S,
    params: &[f64],
    inv_sigma: &[f64],
    mu: &mut [f64],
    w: &mut [f64],
    x: &[f64],
) -> Result<f64, FisError> {
    let (n, h, l) = (shape.n(), shape.h(), shape.l());
    if x.len() != n {
        return Err(FisError::InputLength {
            expected: n,
            found: x.len(),
        });
    }
    let ht = n * h;
    let means = &params[..ht];
    let inv_sigma = &inv_sigma[..ht];
    let mu = &mut mu[..ht];
    let w = &mut w[..l];
    for i in 0..n {
        let xi = x[i];
        if !xi.is_finite() {
            return Err(FisError::NonFiniteInput {
                index: i,
                value: xi,
            });
        }
        let base = i * h;
        let mut emax = f64::NEG_INFINITY;
        for j in base..base + h {
            let d = (xi - means[j]) * inv_sigma[j];
            let e = -(d * d);
            mu[j] = e;
            emax = emax.max(e);
        }
        if !emax.is_finite() {
            return Err(FisError::InputOutOfRange {
                index: i,
                value: xi,
            });
        }
        for m in &mut mu[base..base + h] {
            // The largest exponent shifts to exactly 0, and exp(0) = 1 exactly.
            *m -= emax;
        }
    }
    exp_all(mu);
    // Outer product, first input slowest: after input i, w[0..h^(i+1)] holds the partial
    // products, built in place from the back.
    w[0] = 1.0;
    let mut len = 1;
    for i in 0..n {
        let mu_i = &mu[i * h..(i + 1) * h];
        for p in (0..len).rev() {
            let wp = w[p];
            for a in (0..h).rev() {
                w[p * h + a] = wp * mu_i[a];
            }
        }
        len *= h;
    }
    Ok(w[..len].iter().sum())
}

/// [`fire_impl`] for the 2x3 shape, reusing the remembered firing when `x` is, bit for bit,
/// the input it was taken at (the premises have not changed since: every premise change
/// drops it). A hit returns exactly what firing again would.
#[inline(always)]
pub(super) fn fire_2x3(
    params: &[f64],
    sc: &mut Scratch,
    mu: &mut [f64; 6],
    w: &mut [f64; 9],
    x: &[f64],
) -> Result<f64, FisError> {
    let key = match x {
        [a, b] => Some([a.to_bits(), b.to_bits()]),
        _ => None,
    };
    if let (true, Some(key)) = (sc.memo_valid, key) {
        if sc.memo.x == key {
            *w = sc.memo.w;
            return Ok(sc.memo.s);
        }
    }
    let s = fire_impl(Fixed::<2, 3, 9>, params, &sc.inv_sigma, mu, w, x)?;
    if let (true, Some(x)) = (sc.remember, key) {
        *sc.memo = FireMemo { x, w: *w, s };
        sc.memo_valid = true;
    }
    Ok(s)
}

/// Output and gradient (Eqs. 14, 39, 61, 77) in one pass over the shifted firing strengths
/// `bufs.w` (their sum `s`) that [`fire_impl`] left.
#[inline(always)]
pub(super) fn grad_impl<S: Shape>(
    shape: S,
    params: &[f64],
    bufs: Bufs<'_>,
    s: f64,
    x: &[f64],
    grad: &mut [f64],
) -> f64 {
    let (n, h, l) = (shape.n(), shape.h(), shape.l());
    let ht = n * h;
    let means = &params[..ht];
    let k = &params[2 * ht..2 * ht + l];
    let w = &mut bufs.w[..l];
    let grad = &mut grad[..2 * ht + l];
    let inv_s = 1.0 / s;
    let mut z = 0.0;
    let (g_prem, g_k) = grad.split_at_mut(2 * ht);
    for ((g, w), k) in g_k.iter_mut().zip(w.iter()).zip(k) {
        let phi = w * inv_s;
        *g = phi; // Eq. 39
        z += phi * k;
    }
    // c_l = (k_l - Z) * omega_l / sum(omega), the summand shared by Eqs. 61 and 77.
    for (wl, k) in w.iter_mut().zip(k) {
        *wl = (k - z) * *wl * inv_s;
    }
    // Input i's MF a takes part in the rules whose i-th digit (base h, first input most
    // significant) is a: blocks of `stride = h^(n-1-i)` consecutive rules, every h*stride.
    let acc = &mut bufs.acc[..ht];
    acc.fill(0.0);
    let mut stride = 1;
    for i in (0..n).rev() {
        let block = stride * h;
        let acc_i = &mut acc[i * h..(i + 1) * h];
        let mut outer = 0;
        while outer < l {
            for (a, acc_ia) in acc_i.iter_mut().enumerate() {
                let start = outer + a * stride;
                *acc_ia += w[start..start + stride].iter().sum::<f64>();
            }
            outer += block;
        }
        stride = block;
    }
    let inv_sigma = &bufs.inv_sigma[..ht];
    let (g_m, g_s) = g_prem.split_at_mut(ht);
    for i in 0..n {
        let xi = x[i];
        for j in i * h..(i + 1) * h {
            let dx = xi - means[j];
            let inv_sig = inv_sigma[j];
            let t = 2.0 * dx * inv_sig * inv_sig * acc[j];
            g_m[j] = t; // Eq. 77
            g_s[j] = t * dx * inv_sig; // Eq. 61
        }
    }
    z
}
