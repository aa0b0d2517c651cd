//! Symmetric banded matrices and their Cholesky factor: the linear solver
//! of the FE track. A beam with two DOFs per node has half-bandwidth 3, so
//! factorising costs O(n b²) and a solve O(n b), never a dense O(n³).

use thiserror::Error;

/// Errors of the banded solver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BandedError {
    /// The matrix is not positive definite (pivot at this row ≤ 0).
    #[error("matrix is not positive definite (pivot {pivot} at row {row})")]
    NotPositiveDefinite {
        /// The row whose pivot failed.
        row: usize,
        /// The pivot value.
        pivot: f64,
    },
}

/// A symmetric matrix of size n with half-bandwidth b, lower band stored
/// row by row: entry (i, j), i − b ≤ j ≤ i, sits at `i·(b+1) + j + b − i`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymBand {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

impl SymBand {
    /// The zero matrix.
    pub fn zeros(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            data: vec![0.0; n * (b + 1)],
        }
    }

    /// Size n.
    pub fn size(&self) -> usize {
        self.n
    }

    /// Half-bandwidth b.
    pub fn bandwidth(&self) -> usize {
        self.b
    }

    fn index(&self, i: usize, j: usize) -> usize {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        assert!(i - j <= self.b, "entry ({i}, {j}) is outside the band");
        i * (self.b + 1) + j + self.b - i
    }

    /// Entry (i, j); zero outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i.abs_diff(j) > self.b {
            0.0
        } else {
            self.data[self.index(i, j)]
        }
    }

    /// Adds `v` to entries (i, j) and (j, i).
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let k = self.index(i, j);
        self.data[k] += v;
    }

    /// The linear combination Σ cᵢ Aᵢ of matrices of one shape.
    pub fn combination(terms: &[(f64, &SymBand)]) -> Self {
        let (_, first) = terms[0];
        let mut out = Self::zeros(first.n, first.b);
        for (c, m) in terms {
            assert_eq!((m.n, m.b), (first.n, first.b), "matrices of one shape");
            for (o, x) in out.data.iter_mut().zip(&m.data) {
                *o += c * x;
            }
        }
        out
    }

    /// y += A x.
    pub fn mul_add(&self, x: &[f64], y: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        for i in 0..n {
            let row = &self.data[i * (b + 1)..(i + 1) * (b + 1)];
            let j0 = i.saturating_sub(b);
            let mut acc = 0.0;
            for j in j0..i {
                let aij = row[j + b - i];
                acc += aij * x[j];
                y[j] += aij * x[i];
            }
            y[i] += acc + row[b] * x[i];
        }
    }

    /// y += B z − A x in one pass over the band (B of the same shape).
    pub fn mul_sub_add_pair(&self, x: &[f64], other: &SymBand, z: &[f64], y: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        assert_eq!((other.n, other.b), (n, b), "matrices of one shape");
        if b == 3 && n >= 4 {
            return self.mul_sub_add_pair_b3(x, other, z, y);
        }
        let w = b + 1;
        for i in 0..n {
            let ra = &self.data[i * w..(i + 1) * w];
            let rb = &other.data[i * w..(i + 1) * w];
            let j0 = i.saturating_sub(b);
            let (xi, zi) = (x[i], z[i]);
            let mut acc = rb[b] * zi - ra[b] * xi;
            for j in j0..i {
                let (aij, bij) = (ra[j + b - i], rb[j + b - i]);
                acc += bij * z[j] - aij * x[j];
                y[j] += bij * zi - aij * xi;
            }
            y[i] += acc;
        }
    }

    // The beam's half-bandwidth 3 with fixed-size rows: no bounds checks
    // or loop bookkeeping in the inner loop (same arithmetic, same order).
    fn mul_sub_add_pair_b3(&self, x: &[f64], other: &SymBand, z: &[f64], y: &mut [f64]) {
        let n = self.n;
        let (x, z, y) = (&x[..n], &z[..n], &mut y[..n]);
        for i in 0..3 {
            let (ra, rb) = (&self.data[i * 4..i * 4 + 4], &other.data[i * 4..i * 4 + 4]);
            let (xi, zi) = (x[i], z[i]);
            let mut acc = rb[3] * zi - ra[3] * xi;
            for j in 0..i {
                let (aij, bij) = (ra[j + 3 - i], rb[j + 3 - i]);
                acc += bij * z[j] - aij * x[j];
                y[j] += bij * zi - aij * xi;
            }
            y[i] += acc;
        }
        for i in 3..n {
            let ra: &[f64; 4] = self.data[i * 4..i * 4 + 4].try_into().expect("row of 4");
            let rb: &[f64; 4] = other.data[i * 4..i * 4 + 4].try_into().expect("row of 4");
            let xs: &[f64; 4] = x[i - 3..=i].try_into().expect("4 entries");
            let zs: &[f64; 4] = z[i - 3..=i].try_into().expect("4 entries");
            let ys: &mut [f64; 4] = (&mut y[i - 3..=i]).try_into().expect("4 entries");
            let (xi, zi) = (xs[3], zs[3]);
            let mut acc = rb[3] * zi - ra[3] * xi;
            for j in 0..3 {
                acc += rb[j] * zs[j] - ra[j] * xs[j];
                ys[j] += rb[j] * zi - ra[j] * xi;
            }
            ys[3] += acc;
        }
    }

    /// The Cholesky factor L (A = L Lᵀ), with the same band.
    pub fn cholesky(&self) -> Result<BandCholesky, BandedError> {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        let mut l = self.data.clone();
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            for j in j0..=i {
                let mut sum = l[i * w + j + b - i];
                for k in j0.max(j.saturating_sub(b))..j {
                    sum -= l[i * w + k + b - i] * l[j * w + k + b - j];
                }
                if i == j {
                    if !(sum > 0.0 && sum.is_finite()) {
                        return Err(BandedError::NotPositiveDefinite { row: i, pivot: sum });
                    }
                    l[i * w + b] = sum.sqrt();
                } else {
                    l[i * w + j + b - i] = sum / l[j * w + b];
                }
            }
        }
        // Reciprocal pivots: the solves multiply instead of divide, which
        // is most of their cost otherwise.
        let inv = (0..n).map(|i| 1.0 / l[i * w + b]).collect();
        Ok(BandCholesky { n, b, l, inv })
    }
}

/// Two symmetric matrices of half-bandwidth 3 (the beam's) stored as full
/// rows: entries (i, i−3) … (i, i+3) and a zero pad. A product then writes
/// each y_i once from a sliding window, instead of scattering into the rows
/// above as the symmetric storage must, and the eight products of a row are
/// independent: the pass runs about twice as fast.
#[derive(Debug, Clone, PartialEq)]
pub struct FullRowPair3 {
    n: usize,
    a: Vec<[f64; 8]>,
    b: Vec<[f64; 8]>,
}

impl FullRowPair3 {
    /// The pair (A, B); None unless both have half-bandwidth 3 and size ≥ 8.
    pub fn new(a: &SymBand, b: &SymBand) -> Option<Self> {
        if a.b != 3 || b.b != 3 || a.n != b.n || a.n < 8 {
            return None;
        }
        let rows = |m: &SymBand| -> Vec<[f64; 8]> {
            (0..m.n)
                .map(|i| {
                    let mut r = [0.0; 8];
                    for (d, rd) in r.iter_mut().enumerate().take(7) {
                        if let Some(j) = (i + d).checked_sub(3).filter(|&j| j < m.n) {
                            *rd = m.get(i, j);
                        }
                    }
                    r
                })
                .collect()
        };
        Some(Self {
            n: a.n,
            a: rows(a),
            b: rows(b),
        })
    }

    /// y += B z − A x.
    pub fn mul_sub_add(&self, x: &[f64], z: &[f64], y: &mut [f64]) {
        let n = self.n;
        let (x, z, y) = (&x[..n], &z[..n], &mut y[..n]);
        let edge = |i: usize| -> f64 {
            let mut acc = 0.0;
            for d in 0..7 {
                if let Some(j) = (i + d).checked_sub(3).filter(|&j| j < n) {
                    acc += self.b[i][d] * z[j] - self.a[i][d] * x[j];
                }
            }
            acc
        };
        for (i, yi) in y.iter_mut().enumerate().take(3) {
            *yi += edge(i);
        }
        for i in 3..n - 4 {
            let xs: &[f64; 8] = x[i - 3..i + 5].try_into().expect("8 entries");
            let zs: &[f64; 8] = z[i - 3..i + 5].try_into().expect("8 entries");
            let (ra, rb) = (&self.a[i], &self.b[i]);
            let mut p = [0.0; 8];
            for d in 0..8 {
                p[d] = rb[d] * zs[d] - ra[d] * xs[d];
            }
            // A fixed tree: the same sum on every machine.
            y[i] += ((p[0] + p[4]) + (p[1] + p[5])) + ((p[2] + p[6]) + (p[3] + p[7]));
        }
        for (i, yi) in y.iter_mut().enumerate().skip(n - 4) {
            *yi += edge(i);
        }
    }
}

/// The lower Cholesky factor of a [`SymBand`], in the same storage.
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    n: usize,
    b: usize,
    l: Vec<f64>,
    inv: Vec<f64>,
}

impl BandCholesky {
    /// Size n.
    pub fn size(&self) -> usize {
        self.n
    }

    /// Solves L y = x in place, with x[..start] known to be zero (a sparse
    /// load vector starts late and its leading zeros stay zero).
    pub fn forward_in_place(&self, x: &mut [f64], start: usize) {
        let (b, w) = (self.b, self.b + 1);
        if b == 3 && start == 0 && self.n >= 4 {
            // Fixed-size rows past the first three (same arithmetic order).
            let x = &mut x[..self.n];
            for i in 0..3 {
                let row = &self.l[i * 4 + 3 - i..i * 4 + 3];
                let mut sum = x[i];
                for (lik, xk) in row.iter().zip(&x[..i]) {
                    sum -= lik * xk;
                }
                x[i] = sum * self.inv[i];
            }
            for i in 3..self.n {
                let row: &[f64; 4] = self.l[i * 4..i * 4 + 4].try_into().expect("row of 4");
                let sum = x[i] - row[0] * x[i - 3] - row[1] * x[i - 2] - row[2] * x[i - 1];
                x[i] = sum * self.inv[i];
            }
            return;
        }
        for i in start..self.n {
            let row = &self.l[i * w..(i + 1) * w];
            let mut sum = x[i];
            for k in i.saturating_sub(b).max(start)..i {
                sum -= row[k + b - i] * x[k];
            }
            x[i] = sum * self.inv[i];
        }
    }

    /// Solves Lᵀ z = y in place.
    pub fn backward_in_place(&self, y: &mut [f64]) {
        self.backward_each(y, |_, _| {});
    }

    /// Solves Lᵀ z = y in place, handing each z_i to `done` as soon as it
    /// is final (from the last to the first): a caller that only consumes
    /// z saves a pass over it.
    pub fn backward_each(&self, y: &mut [f64], mut done: impl FnMut(usize, f64)) {
        let (b, w) = (self.b, self.b + 1);
        if b == 3 && self.n >= 4 {
            let y = &mut y[..self.n];
            for i in (3..self.n).rev() {
                let zi = y[i] * self.inv[i];
                y[i] = zi;
                done(i, zi);
                let row: &[f64; 4] = self.l[i * 4..i * 4 + 4].try_into().expect("row of 4");
                let ys: &mut [f64; 3] = (&mut y[i - 3..i]).try_into().expect("3 entries");
                for k in 0..3 {
                    ys[k] -= row[k] * zi;
                }
            }
            for i in (0..3).rev() {
                let zi = y[i] * self.inv[i];
                y[i] = zi;
                done(i, zi);
                let row = &self.l[i * 4 + 3 - i..i * 4 + 3];
                for (yk, lik) in y[..i].iter_mut().zip(row) {
                    *yk -= lik * zi;
                }
            }
            return;
        }
        for i in (0..self.n).rev() {
            let zi = y[i] * self.inv[i];
            y[i] = zi;
            done(i, zi);
            // Column i of Lᵀ z: subtract from the rows above within the band.
            let k0 = i.saturating_sub(b);
            let row = &self.l[i * w + k0 + b - i..i * w + b];
            for (yk, lik) in y[k0..i].iter_mut().zip(row) {
                *yk -= lik * zi;
            }
        }
    }

    /// Solves L y = x in place for a sparse x that is zero before `start`,
    /// stopping once b consecutive entries have fallen below 1e-20 of the
    /// largest one: L⁻¹ of a beam on springs decays exponentially away from
    /// the load, so the rest is zero to far below round-off. Returns the
    /// end of the entries written (the rest of x stays zero).
    pub fn forward_sparse_in_place(&self, x: &mut [f64], start: usize) -> usize {
        let (b, w) = (self.b, self.b + 1);
        let (mut peak, mut quiet) = (0.0f64, 0usize);
        for i in start..self.n {
            let row = &self.l[i * w..(i + 1) * w];
            let mut sum = x[i];
            for k in i.saturating_sub(b).max(start)..i {
                sum -= row[k + b - i] * x[k];
            }
            let xi = sum * self.inv[i];
            x[i] = xi;
            peak = peak.max(xi.abs());
            // Past the load's own entries, count the negligible ones.
            if i >= start + 4 && xi.abs() <= 1e-20 * peak {
                quiet += 1;
                if quiet > b {
                    return i + 1;
                }
            } else {
                quiet = 0;
            }
        }
        self.n
    }

    /// Solves A x = rhs in place.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        self.forward_in_place(x, 0);
        self.backward_in_place(x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example(n: usize, b: usize) -> SymBand {
        let mut a = SymBand::zeros(n, b);
        for i in 0..n {
            a.add(i, i, 10.0 + i as f64);
            for d in 1..=b.min(i) {
                a.add(i, i - d, 1.0 / (1.0 + d as f64 + i as f64 * 0.1));
            }
        }
        a
    }

    #[test]
    fn full_rows_give_the_symmetric_product() {
        let (a, b) = (
            example(40, 3),
            SymBand::combination(&[(0.5, &example(40, 3))]),
        );
        let pair = FullRowPair3::new(&a, &b).unwrap();
        let x: Vec<f64> = (0..40).map(|i| (i as f64 * 0.37).sin()).collect();
        let z: Vec<f64> = (0..40).map(|i| (i as f64 * 0.11).cos()).collect();
        let (mut y1, mut y2) = (vec![1.0; 40], vec![1.0; 40]);
        a.mul_sub_add_pair(&x, &b, &z, &mut y1);
        pair.mul_sub_add(&x, &z, &mut y2);
        for (p, q) in y1.iter().zip(&y2) {
            assert!((p - q).abs() <= 1e-13 * (1.0 + p.abs()), "{p} vs {q}");
        }
        assert!(FullRowPair3::new(&example(40, 2), &example(40, 2)).is_none());
    }

    #[test]
    fn solve_matches_dense() {
        let (n, b) = (17, 3);
        let a = example(n, b);
        let dense = nalgebra::DMatrix::from_fn(n, n, |i, j| a.get(i, j));
        let rhs = nalgebra::DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin());
        let expected = dense.clone().lu().solve(&rhs).unwrap();
        let mut x: Vec<f64> = rhs.iter().copied().collect();
        a.cholesky().unwrap().solve_in_place(&mut x);
        for i in 0..n {
            assert!((x[i] - expected[i]).abs() < 1e-13, "row {i}");
        }
        let mut y = vec![0.0; n];
        a.mul_add(&x, &mut y);
        for i in 0..n {
            assert!((y[i] - rhs[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn sparse_forward_start_gives_the_same_solution() {
        let a = example(20, 3);
        let ch = a.cholesky().unwrap();
        let mut x = vec![0.0; 20];
        x[9] = 1.0;
        x[11] = -2.0;
        let mut full = x.clone();
        ch.forward_in_place(&mut full, 0);
        ch.forward_in_place(&mut x, 9);
        assert_eq!(x, full);
    }

    #[test]
    fn indefinite_matrix_is_an_error() {
        let mut a = SymBand::zeros(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 1, -1.0);
        a.add(2, 2, 1.0);
        assert!(matches!(
            a.cholesky(),
            Err(BandedError::NotPositiveDefinite { row: 1, .. })
        ));
    }
}
