//! The one random generator every synthetic input draws from (road phases,
//! sensor noise, the baseline's samples): seeded, so a seed gives the same
//! numbers on every machine.

/// `n` samples of seeded Gaussian white noise of standard deviation `std`:
/// the sensor noise added to 'measured' signals. The same seed gives the
/// same samples on every machine.
pub fn white_noise(seed: u64, std: f64, n: usize) -> Vec<f64> {
    let mut rng = SplitMix64(seed);
    (0..n).map(|_| std * rng.normal()).collect()
}

/// SplitMix64 (Steele, Lea and Flood 2014): small, fast, fully specified.
pub(crate) struct SplitMix64(pub(crate) u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    pub(crate) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A standard normal sample (Box–Muller).
    pub(crate) fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.next_f64(); // in (0, 1]
        let u2 = self.next_f64();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}
