//! numpy's default random stream in Rust: `np.random.SeedSequence` feeding `np.random.PCG64`,
//! and `Generator.uniform`, reproduced draw for draw.
//!
//! The Gymnasium environment draws its random evader starts from `env.np_random`, which
//! Gymnasium builds as `Generator(PCG64(SeedSequence(seed)))`. The batched game
//! ([`crate::vec_game`]) runs many environments without calling back into Python, so it needs the
//! same numbers from the same seed: [`NpRandom::from_seed`] gives a generator whose
//! [`NpRandom::uniform`] returns exactly what `np.random.default_rng(seed).uniform(low, high)`
//! returns, one call after another.
//!
//! What is reproduced (numpy 1.17 and later; the algorithms have not changed since):
//!
//! - `SeedSequence(entropy)` for a non-negative integer entropy and no spawn key: the entropy
//!   split into 32-bit words (least significant first), mixed into a pool of four words, and
//!   `generate_state(4, uint64)`;
//! - `PCG64`: a 128-bit linear congruential generator with the XSL-RR output function, seeded
//!   from those four words (state from the first two, increment from the last two);
//! - `Generator.random()` = the top 53 bits of one 64-bit output over $2^{53}$, and
//!   `Generator.uniform(low, high)` = `low + (high - low) * random()`.

/// The 128-bit LCG multiplier of PCG64.
const PCG_MULT: u128 = 0x2360_ED05_1FC6_5DA4_4385_DF64_9FCC_F645;

const POOL_SIZE: usize = 4;
const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;

/// The 32-bit words of a non-negative integer, least significant first; `[0]` for zero (as
/// numpy's `_int_to_uint32_array`).
fn entropy_words(mut entropy: u128) -> Vec<u32> {
    if entropy == 0 {
        return vec![0];
    }
    let mut words = Vec::with_capacity(4);
    while entropy > 0 {
        words.push(entropy as u32);
        entropy >>= 32;
    }
    words
}

fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut v = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    v = v.wrapping_mul(*hash_const);
    v ^ (v >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let r = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    r ^ (r >> XSHIFT)
}

/// The entropy pool of `SeedSequence(entropy)` (no spawn key).
fn seed_sequence_pool(entropy: u128) -> [u32; POOL_SIZE] {
    let words = entropy_words(entropy);
    let mut pool = [0u32; POOL_SIZE];
    let mut hash_const = INIT_A;
    for (i, slot) in pool.iter_mut().enumerate() {
        *slot = hashmix(words.get(i).copied().unwrap_or(0), &mut hash_const);
    }
    for src in 0..POOL_SIZE {
        for dst in 0..POOL_SIZE {
            if src != dst {
                let h = hashmix(pool[src], &mut hash_const);
                pool[dst] = mix(pool[dst], h);
            }
        }
    }
    for &w in words.iter().skip(POOL_SIZE) {
        for slot in pool.iter_mut() {
            let h = hashmix(w, &mut hash_const);
            *slot = mix(*slot, h);
        }
    }
    pool
}

/// `SeedSequence(entropy).generate_state(N, np.uint64)`.
fn generate_state_u64<const N: usize>(entropy: u128) -> [u64; N] {
    let pool = seed_sequence_pool(entropy);
    let mut hash_const = INIT_B;
    let mut out = [0u64; N];
    for (k, slot) in out.iter_mut().enumerate() {
        let mut pair = [0u32; 2];
        for (j, half) in pair.iter_mut().enumerate() {
            let mut v = pool[(2 * k + j) % POOL_SIZE] ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_B);
            v = v.wrapping_mul(hash_const);
            *half = v ^ (v >> XSHIFT);
        }
        // Little-endian pairs of 32-bit words make one 64-bit word.
        *slot = u64::from(pair[0]) | (u64::from(pair[1]) << 32);
    }
    out
}

/// A PCG64 generator seeded as numpy seeds it, with numpy's `random()` and `uniform()`.
/// Serialises its state (for saving an environment part-way).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct NpRandom {
    state: u128,
    inc: u128,
}

impl NpRandom {
    /// The generator of `np.random.default_rng(seed)` (equivalently Gymnasium's
    /// `gymnasium.utils.seeding.np_random(seed)`), for any seed in `0 ..= 2**128 - 1`.
    pub fn from_seed(seed: u128) -> Self {
        let s = generate_state_u64::<4>(seed);
        let init_state = (u128::from(s[0]) << 64) | u128::from(s[1]);
        let init_seq = (u128::from(s[2]) << 64) | u128::from(s[3]);
        let mut rng = NpRandom {
            state: 0,
            inc: (init_seq << 1) | 1,
        };
        rng.step();
        rng.state = rng.state.wrapping_add(init_state);
        rng.step();
        rng
    }

    #[inline]
    fn step(&mut self) {
        self.state = self.state.wrapping_mul(PCG_MULT).wrapping_add(self.inc);
    }

    /// The next 64-bit output (`bit_generator.random_raw()`).
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.step();
        let s = self.state;
        let rot = (s >> 122) as u32;
        (((s >> 64) as u64) ^ (s as u64)).rotate_right(rot)
    }

    /// A double uniform in $[0, 1)$ (`Generator.random()`).
    #[inline]
    pub fn random(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// A double uniform in $[low, high)$ (`Generator.uniform(low, high)`).
    #[inline]
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.random()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entropy_is_split_into_little_endian_words() {
        assert_eq!(entropy_words(0), vec![0]);
        assert_eq!(entropy_words(7), vec![7]);
        assert_eq!(entropy_words(1 << 32), vec![0, 1]);
        assert_eq!(entropy_words(u128::MAX), vec![u32::MAX; 4]);
    }

    #[test]
    fn streams_are_deterministic_and_differ_by_seed() {
        let draws = |seed| {
            let mut r = NpRandom::from_seed(seed);
            (0..8).map(|_| r.next_u64()).collect::<Vec<_>>()
        };
        assert_eq!(draws(3), draws(3));
        assert_ne!(draws(3), draws(4));
        assert_ne!(draws(0), draws(1 << 64), "words beyond the first matter");
        assert_ne!(draws(1 << 64), draws(1 << 96));
    }

    #[test]
    fn uniform_stays_in_its_interval() {
        let mut r = NpRandom::from_seed(11);
        for _ in 0..10_000 {
            let u = r.random();
            assert!((0.0..1.0).contains(&u));
            let x = r.uniform(-10.0, 10.0);
            assert!((-10.0..10.0).contains(&x));
        }
    }

    #[test]
    fn random_uses_the_top_53_bits() {
        let mut a = NpRandom::from_seed(5);
        let mut b = a.clone();
        let raw = a.next_u64();
        assert_eq!(b.random(), (raw >> 11) as f64 / (1u64 << 53) as f64);
    }
}
