//! Measurement noise of E3: every component of the measured state gets an
//! independent sample, uniform in `[−A, A]`, drawn anew every `dt` seconds and
//! held in between (Simulink's "Uniform Random Number" block with a sample
//! time, as in the paper's footnote). Seeded, so a run is reproducible.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Held uniform noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise {
    /// Amplitude `A > 0`: samples lie in `[−A, A]`.
    pub amplitude: f64,
    /// Sample time `dt > 0`: a new sample at `t = 0, dt, 2dt, …`.
    pub dt: f64,
    /// Seed of the generator.
    pub seed: u64,
}

impl Noise {
    /// The number of hold intervals covering `[0, t_end]`: `ceil(t_end/dt)`, at least 1.
    pub fn count(&self, t_end: f64) -> usize {
        super::limits::intervals(t_end, self.dt) as usize
    }

    /// Hold interval `k` of the `count` covering `[0, t_end]`:
    /// `[k·dt, min((k+1)·dt, t_end)]`.
    pub fn interval(&self, k: usize, count: usize, t_end: f64) -> (f64, f64) {
        (k as f64 * self.dt, if k + 1 == count { t_end } else { (k + 1) as f64 * self.dt })
    }

    /// The hold intervals covering `[0, t_end]`: `[k·dt, min((k+1)·dt, t_end)]`.
    /// The last one is shorter when `t_end` is not a multiple of `dt`.
    pub fn intervals(&self, t_end: f64) -> Vec<(f64, f64)> {
        let count = self.count(t_end);
        (0..count).map(|k| self.interval(k, count, t_end)).collect()
    }

    /// One sample of dimension `n` per interval, in order.
    pub fn samples(&self, n: usize, intervals: usize) -> Vec<Vec<f64>> {
        let mut stream = self.stream(n);
        (0..intervals).map(|_| stream.next_sample()).collect()
    }

    /// The samples of [`Noise::samples`] one at a time, without storing them.
    pub fn stream(&self, n: usize) -> Samples {
        Samples { rng: StdRng::seed_from_u64(self.seed), n, amplitude: self.amplitude }
    }
}

/// The noise samples of one run, drawn in order ([`Noise::stream`]).
#[derive(Clone, Debug)]
pub struct Samples {
    rng: StdRng,
    n: usize,
    amplitude: f64,
}

impl Samples {
    /// The next sample: `n` values uniform in `[−A, A]`.
    pub fn next_sample(&mut self) -> Vec<f64> {
        let a = self.amplitude;
        (0..self.n).map(|_| self.rng.random_range(-a..=a)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_cover_the_horizon_and_end_exactly_there() {
        let noise = Noise { amplitude: 0.1, dt: 0.01, seed: 1 };
        let iv = noise.intervals(1.0);
        assert_eq!(iv.len(), 100);
        assert_eq!(iv[0].0, 0.0);
        assert_eq!(iv.last().unwrap().1, 1.0);
        let iv = noise.intervals(0.025);
        assert_eq!(iv.len(), 3);
        assert_eq!(iv[2], (0.02, 0.025));
    }

    #[test]
    fn samples_are_bounded_seeded_and_not_constant() {
        let noise = Noise { amplitude: 0.1, dt: 0.01, seed: 7 };
        let a = noise.samples(3, 500);
        assert_eq!(a, noise.samples(3, 500), "same seed, same samples");
        assert_ne!(a, Noise { seed: 8, ..noise }.samples(3, 500));
        assert!(a.iter().flatten().all(|v| v.abs() <= 0.1));
        let max = a.iter().flatten().cloned().fold(f64::MIN, f64::max);
        let min = a.iter().flatten().cloned().fold(f64::MAX, f64::min);
        assert!(max > 0.09 && min < -0.09, "spread over the interval: [{min}, {max}]");
        let mut stream = noise.stream(3);
        assert_eq!((0..500).map(|_| stream.next_sample()).collect::<Vec<_>>(), a, "the stream draws the same samples");
    }
}
