//! SplitMix64 (Steele, Lea & Flood 2014): a fixed, portable stream of well-mixed 64-bit
//! numbers, the same on every machine and every version of coplan (the generator's scenarios,
//! the branch and bound's failure injection and the simulated radar noise depend on it). Kept
//! by hand: `rand`'s generators promise no stream across versions.

/// The golden-ratio increment of the stream.
const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// The finaliser: a well-mixed hash of `z`.
pub fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The hash of a pair, e.g. (seed, item).
pub fn mix2(seed: u64, item: u64) -> u64 {
    mix(seed ^ item.wrapping_mul(GAMMA))
}

/// `z`'s top 53 bits as a number in [0, 1).
pub fn unit(z: u64) -> f64 {
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// A standard normal number from the hash `z` (Box–Muller on two numbers derived from it).
pub fn normal(z: u64) -> f64 {
    let u1 = 1.0 - unit(mix(z)); // (0, 1]: the logarithm stays finite
    let u2 = unit(mix(z.wrapping_add(GAMMA)));
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The stream.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The stream from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next number.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(GAMMA);
        mix(self.0)
    }
}
