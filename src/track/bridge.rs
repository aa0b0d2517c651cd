//! A bridge under the wheels: an Euler–Bernoulli beam on point supports,
//! simply supported over one span or continuous over several, with rigid
//! ground before and after it (a load off the bridge deflects nothing).
//!
//! The beam is meshed with the rail's Hermite elements (consistent mass),
//! the supports pin the deflection of their nodes, and a local damage is a
//! loss of EI over the elements whose middle lies in [start, end]. The
//! motion is integrated in the beam's modal coordinates: the generalised
//! eigenproblem K φ = ω² M φ of the constrained mesh gives mass-normalised
//! modes, and each mode is a damped oscillator stepped by Newmark-β. With
//! every mode kept this is the direct FE solution (Rayleigh damping is
//! diagonal in the modes, Newmark is linear), at O(modes × loads) a step
//! instead of a banded solve, and each mode's damping ratio is explicit:
//! Rayleigh's from two given ratios, ζ_n = α / (2 ω_n) + β ω_n / 2.
//!
//! The contact interface is the rail's: [`Bridge::prepare`] solves what
//! does not depend on the load magnitudes (the free response and the
//! compliance between the load points), [`Bridge::deflections`] gives the
//! deflection under the loads for any forces, [`Bridge::commit`] accepts
//! the step.

use nalgebra::{DMatrix, Matrix2, SymmetricEigen, Vector2};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::beam::{element_matrices, hermite};
use super::interface::{solve_contact, AffineMap, InterfaceError, LoadError, LoadPoints};
use crate::numerics::invalid::Invalid;
use crate::numerics::newmark::{Constants, Newmark, NewmarkError};
use crate::profile::road::{Profile, ProfileError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams};

/// Errors of the bridge model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BridgeError {
    /// A parameter broke its rule.
    #[error("bridge parameter {0}")]
    Parameter(Invalid),
    /// A load position or magnitude is NaN or infinite.
    #[error("bridge input {name} = {value} is not finite")]
    Input {
        /// The input's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// Forces given for a different number of loads than were prepared.
    #[error("{got} forces given for {expected} prepared load positions")]
    LoadCount {
        /// Loads prepared.
        expected: usize,
        /// Forces given.
        got: usize,
    },
    /// `commit` or `deflections` before `prepare`.
    #[error("no step prepared")]
    NotPrepared,
    /// The road under a wheel of [`ride`] could not be read there.
    #[error("the road under the ride: {0}")]
    Road(#[from] ProfileError),
    /// The mesh's mass matrix is not positive definite (cannot happen for
    /// valid parameters; kept rather than a panic).
    #[error("the bridge's mass matrix is not positive definite")]
    Mass,
    /// A saved state of another bridge, or not finite.
    #[error(
        "a bridge state of {got} numbers where this bridge's modes take {expected} finite ones"
    )]
    State {
        /// Numbers given.
        got: usize,
        /// Numbers this bridge takes.
        expected: usize,
    },
    /// Bad γ or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// The vehicle refused a parameter or a step.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// The coupled contact problem had no unique solution.
    #[error(transparent)]
    Contact(#[from] InterfaceError),
}

fn invalid(name: &'static str, value: f64, rule: &'static str) -> BridgeError {
    BridgeError::Parameter(Invalid { name, value, rule })
}

/// The most spans a bridge may have.
pub const MAX_SPANS: usize = 4;

/// A bridge's properties. Lengths in m along the line; serde names follow
/// the FMU's variables.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BridgeParams {
    /// Position of the first support on the line, m: the approach lies
    /// before it.
    pub start: f64,
    /// The spans' lengths, m; a span of 0 and the ones after it are absent.
    pub spans: [f64; MAX_SPANS],
    /// Bending stiffness EI, N m².
    #[serde(rename = "EI")]
    pub ei: f64,
    /// Mass per length, kg/m.
    pub mass: f64,
    /// Damping ratios of the first two modes (Rayleigh damping through
    /// both; with one span of one mode only, the first ratio for all).
    pub damping: [f64; 2],
    /// Beam elements per span.
    pub elements_per_span: usize,
    /// Damage: the fraction of EI lost over [damage_start, damage_end].
    pub damage_loss: f64,
    /// Damage zone start, m along the line.
    pub damage_start: f64,
    /// Damage zone end, m along the line.
    pub damage_end: f64,
}

impl Default for BridgeParams {
    /// A 20 m simply supported concrete deck: EI 2.55e10 N m², 12.5 t/m
    /// (first frequency 5.6 Hz), 2 % damping, 40 elements, 20 m of approach.
    fn default() -> Self {
        Self {
            start: 20.0,
            spans: [20.0, 0.0, 0.0, 0.0],
            ei: 2.55e10,
            mass: 12_500.0,
            damping: [0.02, 0.02],
            elements_per_span: 40,
            damage_loss: 0.0,
            damage_start: 0.0,
            damage_end: 0.0,
        }
    }
}

impl BridgeParams {
    /// The spans present.
    pub fn span_lengths(&self) -> &[f64] {
        let n = self.spans.iter().take_while(|&&l| l > 0.0).count();
        &self.spans[..n]
    }

    /// Where the bridge ends on the line, m.
    pub fn end(&self) -> f64 {
        self.start + self.span_lengths().iter().sum::<f64>()
    }

    /// Checks every parameter.
    pub fn validate(&self) -> Result<(), BridgeError> {
        let finite_positive = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(invalid(name, v, "finite and > 0"))
            }
        };
        if !self.start.is_finite() {
            return Err(invalid("start", self.start, "finite"));
        }
        let present = self.span_lengths().len();
        if present == 0 {
            return Err(invalid("span_1", self.spans[0], "finite and > 0"));
        }
        const NAMES: [&str; MAX_SPANS] = ["span_1", "span_2", "span_3", "span_4"];
        for (i, &l) in self.spans.iter().enumerate() {
            let rule_ok = if i < present { l.is_finite() } else { l == 0.0 };
            if !rule_ok {
                return Err(invalid(
                    NAMES[i],
                    l,
                    "finite and > 0, and 0 after the first span of 0",
                ));
            }
        }
        finite_positive("EI", self.ei)?;
        finite_positive("mass", self.mass)?;
        for (name, z) in [("zeta_1", self.damping[0]), ("zeta_2", self.damping[1])] {
            if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                return Err(invalid(name, z, "finite and in [0, 1)"));
            }
        }
        if !(1..=1000).contains(&self.elements_per_span) {
            return Err(invalid(
                "elements_per_span",
                self.elements_per_span as f64,
                "between 1 and 1000",
            ));
        }
        if !(self.damage_loss.is_finite() && (0.0..1.0).contains(&self.damage_loss)) {
            return Err(invalid("damage_loss", self.damage_loss, "in [0, 1)"));
        }
        if !(self.damage_start.is_finite()
            && self.damage_end.is_finite()
            && self.damage_end >= self.damage_start)
        {
            return Err(invalid(
                "damage_end",
                self.damage_end,
                "finite and at least damage_start",
            ));
        }
        Ok(())
    }
}

/// Where a load meets the bridge: the element's first node and the four
/// Hermite shape values there, or nothing on the approach and the exit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Contact {
    node: usize,
    shape: [f64; 4],
}

/// A support's rows of the stiffness and mass matrices in modal
/// coordinates: its reaction is K_s u + C_s u̇ + M_s ü plus the share of a
/// load on its own deflection's DOF.
#[derive(Debug, Clone)]
struct SupportRow {
    node: usize,
    stiffness: Vec<f64>,
    mass: Vec<f64>,
}

/// The step being solved.
#[derive(Debug, Clone, Default)]
struct Prepared {
    ready: bool,
    consts: Option<Constants>,
    // Per mode: the load-free increment and 1 / k̄.
    free: Vec<f64>,
    flexibility: Vec<f64>,
    // Per load and mode: the mode's shape at the load.
    shapes: Vec<Vec<f64>>,
    positions: Vec<f64>,
    points: LoadPoints,
}

/// The bridge with its committed state, in modal coordinates.
#[derive(Debug, Clone)]
pub struct Bridge {
    params: BridgeParams,
    newmark: Newmark,
    // Node positions along the line.
    nodes: Vec<f64>,
    // Mass-normalised modes at every DOF (w, θ per node; supports' w 0),
    // mode-major: modes[n * dofs + i].
    modes: Vec<f64>,
    omega: Vec<f64>,
    zeta: Vec<f64>,
    // Rayleigh's C = α M + β K, for the supports' rows.
    rayleigh: (f64, f64),
    // Per support: its node, and its rows of K and M times each mode
    // (the force each mode's q and q̈ put on it).
    supports: Vec<SupportRow>,
    // Modal displacement, velocity, acceleration.
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    prepared: Option<Prepared>,
}

impl Bridge {
    /// Meshes the bridge and finds its modes; at rest and unloaded.
    pub fn new(params: BridgeParams, gamma: f64) -> Result<Self, BridgeError> {
        params.validate()?;
        let newmark = Newmark::new(gamma)?;
        let mut nodes = vec![params.start];
        let mut supports = vec![0usize];
        for &l in params.span_lengths() {
            let x0 = *nodes.last().expect("the first node");
            let per = params.elements_per_span;
            for e in 1..=per {
                nodes.push(x0 + l * e as f64 / per as f64);
            }
            supports.push(nodes.len() - 1);
        }
        let dofs = 2 * nodes.len();
        let mut k = DMatrix::<f64>::zeros(dofs, dofs);
        let mut m = DMatrix::<f64>::zeros(dofs, dofs);
        for e in 0..nodes.len() - 1 {
            let (a, b) = (nodes[e], nodes[e + 1]);
            let middle = 0.5 * (a + b);
            let damaged = params.damage_loss > 0.0
                && (params.damage_start..=params.damage_end).contains(&middle);
            let ei = params.ei
                * if damaged {
                    1.0 - params.damage_loss
                } else {
                    1.0
                };
            let (me, ke) = element_matrices(ei, params.mass, b - a);
            for i in 0..4 {
                for j in 0..4 {
                    m[(2 * e + i, 2 * e + j)] += me[i][j];
                    k[(2 * e + i, 2 * e + j)] += ke[i][j];
                }
            }
        }
        // The free DOFs: all but the supports' deflections.
        let free: Vec<usize> = (0..dofs)
            .filter(|i| !(i % 2 == 0 && supports.contains(&(i / 2))))
            .collect();
        let nf = free.len();
        let kf = DMatrix::from_fn(nf, nf, |i, j| k[(free[i], free[j])]);
        let mf = DMatrix::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
        // K φ = ω² M φ through M = L Lᵀ: (L⁻¹ K L⁻ᵀ) y = ω² y, φ = L⁻ᵀ y.
        let l = mf.cholesky().ok_or(BridgeError::Mass)?.l();
        let l_inv = l.clone().try_inverse().ok_or(BridgeError::Mass)?;
        let a = &l_inv * kf * l_inv.transpose();
        let eig = SymmetricEigen::new(0.5 * (&a + a.transpose()));
        let mut order: Vec<usize> = (0..nf).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let phi_free = l_inv.transpose() * &eig.eigenvectors;
        let mut modes = vec![0.0; nf * dofs];
        let mut omega = Vec::with_capacity(nf);
        for (n, &col) in order.iter().enumerate() {
            omega.push(eig.eigenvalues[col].max(0.0).sqrt());
            for (r, &dof) in free.iter().enumerate() {
                modes[n * dofs + dof] = phi_free[(r, col)];
            }
        }
        let rayleigh = rayleigh_coefficients(&omega, params.damping);
        let zeta = omega
            .iter()
            .map(|&w| rayleigh.0 / (2.0 * w) + rayleigh.1 * w / 2.0)
            .collect();
        let row = |matrix: &DMatrix<f64>, dof: usize| -> Vec<f64> {
            (0..nf)
                .map(|n| {
                    (0..dofs)
                        .map(|j| matrix[(dof, j)] * modes[n * dofs + j])
                        .sum()
                })
                .collect()
        };
        let supports = supports
            .iter()
            .map(|&node| SupportRow {
                node,
                stiffness: row(&k, 2 * node),
                mass: row(&m, 2 * node),
            })
            .collect();
        Ok(Self {
            params,
            newmark,
            nodes,
            rayleigh,
            supports,
            q: vec![0.0; nf],
            qd: vec![0.0; nf],
            qdd: vec![0.0; nf],
            modes,
            omega,
            zeta,
            prepared: None,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &BridgeParams {
        &self.params
    }

    /// The natural circular frequencies, rad/s, ascending.
    pub fn omegas(&self) -> &[f64] {
        &self.omega
    }

    /// The damping ratio of each mode.
    pub fn damping_ratios(&self) -> &[f64] {
        &self.zeta
    }

    fn dofs(&self) -> usize {
        2 * self.nodes.len()
    }

    fn contact(&self, x: f64) -> Option<Contact> {
        let (first, last) = (self.nodes[0], *self.nodes.last()?);
        if !(first..=last).contains(&x) {
            return None;
        }
        let e = self
            .nodes
            .partition_point(|&n| n <= x)
            .clamp(1, self.nodes.len() - 1)
            - 1;
        let le = self.nodes[e + 1] - self.nodes[e];
        let xi = (x - self.nodes[e]) / le;
        Some(Contact {
            node: e,
            shape: hermite(xi, le),
        })
    }

    /// Mode `n`'s shape at `x` (0 off the bridge).
    pub fn mode_shape(&self, n: usize, x: f64) -> f64 {
        let Some(c) = self.contact(x) else {
            return 0.0;
        };
        let at = n * self.dofs() + 2 * c.node;
        c.shape
            .iter()
            .zip(&self.modes[at..at + 4])
            .map(|(s, p)| s * p)
            .sum()
    }

    /// Every mode's shape at `x`, in mode order (all 0 off the bridge):
    /// the element under `x` found once, not once a mode.
    fn shapes_at(&self, x: f64) -> impl Iterator<Item = f64> + '_ {
        let contact = self.contact(x);
        let dofs = self.dofs();
        (0..self.omega.len()).map(move |n| match &contact {
            None => 0.0,
            Some(c) => {
                let at = n * dofs + 2 * c.node;
                c.shape
                    .iter()
                    .zip(&self.modes[at..at + 4])
                    .map(|(s, p)| s * p)
                    .sum()
            }
        })
    }

    fn sum_modes(&self, x: f64, coords: &[f64]) -> f64 {
        self.shapes_at(x).zip(coords).map(|(s, q)| s * q).sum()
    }

    /// Committed deflection at `x`, m (upward positive; 0 off the bridge).
    pub fn deflection_at(&self, x: f64) -> f64 {
        self.sum_modes(x, &self.q)
    }

    /// Committed vertical velocity at `x`, m/s.
    pub fn velocity_at(&self, x: f64) -> f64 {
        self.sum_modes(x, &self.qd)
    }

    /// Committed vertical acceleration at `x`, m/s².
    pub fn acceleration_at(&self, x: f64) -> f64 {
        self.sum_modes(x, &self.qdd)
    }

    /// Prepares the step to t + `dt` (or, with `dt = None`, the static
    /// problem) with loads at `positions`: after this,
    /// [`Self::deflections`] and [`Self::commit`] take the load magnitudes.
    pub fn prepare(&mut self, dt: Option<f64>, positions: &[f64]) -> Result<(), BridgeError> {
        if let Some(x) = positions.iter().find(|x| !x.is_finite()) {
            return Err(BridgeError::Input {
                name: "position",
                value: *x,
            });
        }
        let consts = dt.map(|dt| self.newmark.constants(dt)).transpose()?;
        let mut p = self.prepared.take().unwrap_or_default();
        let nm = self.omega.len();
        p.free.clear();
        p.flexibility.clear();
        for n in 0..nm {
            let (w, z) = (self.omega[n], self.zeta[n]);
            let (k, c) = (w * w, 2.0 * z * w);
            // Increment form, as the rail: k̄ Δq = p − k q + (a2 q̇ + a3 q̈) + c (a4 q̇ + a5 q̈).
            let (k_eff, history) = match &consts {
                None => (k, -k * self.q[n]),
                Some(cs) => (
                    k + cs.a0 + cs.a1 * c,
                    -k * self.q[n]
                        + cs.inertia_increment_history(self.qd[n], self.qdd[n])
                        + c * cs.damping_increment_history(self.qd[n], self.qdd[n]),
                ),
            };
            p.flexibility.push(1.0 / k_eff);
            p.free.push(history / k_eff);
        }
        let m = positions.len();
        p.shapes.resize_with(m, Vec::new);
        p.positions.clear();
        p.positions.extend_from_slice(positions);
        for (shape, &x) in p.shapes.iter_mut().zip(positions) {
            shape.clear();
            shape.extend(self.shapes_at(x));
        }
        // A downward force F on the load point is a modal force −F φ_n(x).
        let (shapes, free, flexibility) = (&p.shapes, &p.free, &p.flexibility);
        let z0 = positions.iter().enumerate().map(|(i, &x)| {
            let moved: f64 = (0..nm).map(|n| shapes[i][n] * free[n]).sum();
            self.deflection_at(x) + moved
        });
        p.points.set(z0, |i, j| {
            (0..nm)
                .map(|n| shapes[i][n] * shapes[j][n] * flexibility[n])
                .sum()
        });
        p.consts = consts;
        p.ready = true;
        self.prepared = Some(p);
        Ok(())
    }

    fn checked(&self, forces: &[f64]) -> Result<&Prepared, BridgeError> {
        let p = self
            .prepared
            .as_ref()
            .filter(|p| p.ready)
            .ok_or(BridgeError::NotPrepared)?;
        p.points.check(forces).map_err(|e| match e {
            LoadError::Count { expected, got } => BridgeError::LoadCount { expected, got },
            LoadError::NotFinite(value) => BridgeError::Input {
                name: "force",
                value,
            },
        })?;
        Ok(p)
    }

    /// Deflection under each prepared load for the forces `forces`
    /// (downward positive): w_i = z0_i − Σ_j H_ij F_j.
    pub fn deflections(&self, forces: &[f64]) -> Result<Vec<f64>, BridgeError> {
        Ok(self.checked(forces)?.points.deflections(forces))
    }

    /// The prepared step's deflection under load i with all forces zero,
    /// and the compliance H_ij between load points (m/N).
    pub fn free_deflection_and_compliance(&self) -> Option<(&[f64], &[f64])> {
        self.prepared
            .as_ref()
            .filter(|p| p.ready)
            .map(|p| p.points.free_and_compliance())
    }

    /// Accepts the prepared step with the forces `forces`.
    pub fn commit(&mut self, forces: &[f64]) -> Result<(), BridgeError> {
        self.checked(forces)?;
        let mut p = self.prepared.take().expect("checked above");
        for n in 0..self.omega.len() {
            let load: f64 = forces.iter().zip(&p.shapes).map(|(f, s)| f * s[n]).sum();
            let dq = p.free[n] - load * p.flexibility[n];
            match &p.consts {
                None => {
                    self.q[n] += dq;
                    self.qd[n] = 0.0;
                    self.qdd[n] = 0.0;
                }
                Some(c) => c.advance(dq, &mut self.q[n], &mut self.qd[n], &mut self.qdd[n]),
            }
        }
        p.ready = false;
        self.prepared = Some(p);
        Ok(())
    }

    /// The pending step's deflection (m) and acceleration (m/s²) at `x`
    /// for the prepared loads' forces `forces`, before [`Self::commit`]:
    /// what sensors on the bridge read at the step's end.
    pub fn pending_at(&self, x: f64, forces: &[f64]) -> Result<(f64, f64), BridgeError> {
        let p = self.checked(forces)?;
        let (mut w, mut a) = (0.0, 0.0);
        for (n, shape) in self.shapes_at(x).enumerate() {
            let load: f64 = forces.iter().zip(&p.shapes).map(|(f, s)| f * s[n]).sum();
            let dq = p.free[n] - load * p.flexibility[n];
            w += shape * (self.q[n] + dq);
            a += shape
                * match &p.consts {
                    None => 0.0,
                    Some(c) => c.acceleration_from_increment(dq, self.qd[n], self.qdd[n]),
                };
        }
        Ok((w, a))
    }

    /// The pending step's support reactions (N, upward on the deck
    /// positive; one per support, in order along the line) for the
    /// prepared loads' forces `forces`, before [`Self::commit`]: the
    /// supports' rows of K u + C u̇ + M ü, plus the part of a load standing
    /// on a support's own deflection.
    pub fn pending_reactions(&self, forces: &[f64]) -> Result<Vec<f64>, BridgeError> {
        let p = self.checked(forces)?;
        let (alpha, beta) = self.rayleigh;
        let mut out: Vec<f64> = self.supports.iter().map(|_| 0.0).collect();
        for n in 0..self.omega.len() {
            let load: f64 = forces.iter().zip(&p.shapes).map(|(f, s)| f * s[n]).sum();
            let dq = p.free[n] - load * p.flexibility[n];
            let (mut q, mut qd, mut qdd) = (self.q[n], self.qd[n], self.qdd[n]);
            match &p.consts {
                None => (q, qd, qdd) = (q + dq, 0.0, 0.0),
                Some(c) => c.advance(dq, &mut q, &mut qd, &mut qdd),
            }
            for (r, s) in out.iter_mut().zip(&self.supports) {
                *r += s.stiffness[n] * (q + beta * qd) + s.mass[n] * (qdd + alpha * qd);
            }
        }
        for (f, x) in forces.iter().zip(&p.positions) {
            let Some(c) = self.contact(*x) else { continue };
            for (r, s) in out.iter_mut().zip(&self.supports) {
                if s.node == c.node {
                    *r += f * c.shape[0];
                } else if s.node == c.node + 1 {
                    *r += f * c.shape[2];
                }
            }
        }
        Ok(out)
    }

    /// The committed modal state: q, q̇, q̈ of every mode, one after the other.
    pub fn state(&self) -> Vec<f64> {
        [self.q.as_slice(), &self.qd, &self.qdd].concat()
    }

    /// Restores a state [`Self::state`] gave for a bridge of the same modes.
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), BridgeError> {
        let n = self.omega.len();
        if state.len() != 3 * n || !state.iter().all(|x| x.is_finite()) {
            return Err(BridgeError::State {
                got: state.len(),
                expected: 3 * n,
            });
        }
        self.q.copy_from_slice(&state[..n]);
        self.qd.copy_from_slice(&state[n..2 * n]);
        self.qdd.copy_from_slice(&state[2 * n..]);
        self.prepared = None;
        Ok(())
    }

    /// Puts the bridge at rest in static equilibrium under the loads.
    pub fn rest_under(&mut self, positions: &[f64], forces: &[f64]) -> Result<(), BridgeError> {
        self.prepare(None, positions)?;
        self.commit(forces)
    }

    /// Prepares, reads the deflections and commits one step with known
    /// loads; returns the deflection under each load.
    pub fn step(
        &mut self,
        dt: f64,
        positions: &[f64],
        forces: &[f64],
    ) -> Result<Vec<f64>, BridgeError> {
        self.prepare(Some(dt), positions)?;
        let w = self.deflections(forces)?;
        self.commit(forces)?;
        Ok(w)
    }
}

/// One communication point of [`ride`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RideSample {
    /// Time, s.
    pub t: f64,
    /// Axle positions, m.
    pub x: [f64; 2],
    /// The loaded surface under each wheel, m: the road's height plus
    /// the deck's deflection (0 off the bridge).
    pub w: [f64; 2],
    /// Wheel forces on the deck, N, downward positive.
    pub force: [f64; 2],
    /// The body's bounce acceleration, m/s².
    pub acc_s: f64,
    /// The body's pitch rate, rad/s.
    pub pitch_rate: f64,
    /// Deflection at the first span's middle, m.
    pub w_mid: f64,
}

/// The half-car `car` (Newmark γ ½, gravity `g`) riding at `speed` over
/// `bridge` on an otherwise rigid line, front axle from `x_start`,
/// `steps` steps of `dt`: each step solved for car and deck together
/// (both are linear within a step, so the contact closes in one 2 × 2
/// solve). The road's profile (None: flat) lies on the approach, the deck
/// and the exit alike. The car starts at rest in static equilibrium on it,
/// the deck under it too. The reference a co-simulation of HalfCar and
/// Bridge must meet.
pub fn ride(
    car: HalfCarParams,
    bridge: BridgeParams,
    road: Option<&Profile>,
    speed: f64,
    x_start: f64,
    (dt, steps): (f64, usize),
    g: f64,
) -> Result<Vec<RideSample>, BridgeError> {
    if !(speed.is_finite() && x_start.is_finite() && g.is_finite()) {
        return Err(BridgeError::Input {
            name: "speed, x_start or g",
            value: speed + x_start + g,
        });
    }
    let wheelbase = car.wheelbase();
    let loads = car.static_wheel_loads(g);
    let kt = car.tyre_stiffness();
    let mut deck = Bridge::new(bridge, 0.5)?;
    let mut vehicle = HalfCar::new(car, 0.5)?;
    let at = |t: f64| [x_start + speed * t, x_start + speed * t - wheelbase];
    let height =
        |x: f64| -> Result<f64, BridgeError> { road.map_or(Ok(0.0), |p| Ok(p.elevation(x)?)) };
    let x0 = at(0.0);
    deck.rest_under(&x0, &[loads[0], loads[1]])?;
    let w0 = [
        height(x0[0])? + deck.deflection_at(x0[0]),
        height(x0[1])? + deck.deflection_at(x0[1]),
    ];
    vehicle.rest_on(w0[0], w0[1])?;
    let middle = bridge.start + 0.5 * bridge.spans[0];
    let sample =
        |t: f64, x: [f64; 2], w: [f64; 2], force: [f64; 2], car: &HalfCar, deck: &Bridge| {
            RideSample {
                t,
                x,
                w,
                force,
                acc_s: car.state().acc_s(),
                pitch_rate: car.state().pitch_rate(),
                w_mid: deck.deflection_at(middle),
            }
        };
    let mut out = vec![sample(0.0, x0, w0, [loads[0], loads[1]], &vehicle, &deck)];
    for k in 1..=steps {
        let t = k as f64 * dt;
        let x = at(t);
        // The car's wheel forces at t + Δt as an affine map of the profile:
        // F = W + K_t (y − u_u(y)), u_u(y) = u_u + free + influence y.
        let (c, free, influence) = vehicle.step_response(dt)?;
        let u = vehicle.state().u;
        let f0 = Vector2::new(
            loads[0] - kt[0] * (u[2] + free[2]),
            loads[1] - kt[1] * (u[3] + free[3]),
        );
        let slope =
            Matrix2::from_fn(|i, j| kt[i] * (f64::from(u8::from(i == j)) - influence[(2 + i, j)]));
        let forces = AffineMap {
            value: f0,
            slope,
            at: Vector2::zeros(),
        };
        deck.prepare(Some(dt), &x)?;
        let (z0, h) = deck
            .free_deflection_and_compliance()
            .ok_or(BridgeError::NotPrepared)?;
        let deflections = AffineMap {
            value: Vector2::new(z0[0] + height(x[0])?, z0[1] + height(x[1])?),
            slope: Matrix2::new(-h[0], -h[1], -h[2], -h[3]),
            at: Vector2::zeros(),
        };
        let (y, f) = solve_contact(&forces, &deflections)?;
        deck.commit(&[f[0], f[1]])?;
        let next = vehicle.state().advanced(&c, free + influence * y);
        vehicle.commit(next);
        out.push(sample(t, x, [y[0], y[1]], [f[0], f[1]], &vehicle, &deck));
    }
    Ok(out)
}

/// Rayleigh's α, β (C = α M + β K) that give the first two modes the
/// ratios `zeta`; each mode's ratio is then ζ_n = α / (2 ω_n) + β ω_n / 2.
/// With a single distinct mode, mass-proportional damping at ζ_1.
fn rayleigh_coefficients(omega: &[f64], zeta: [f64; 2]) -> (f64, f64) {
    match omega {
        [w1, w2, ..] if w2 > w1 => {
            let d = w2 * w2 - w1 * w1;
            (
                2.0 * w1 * w2 * (zeta[0] * w2 - zeta[1] * w1) / d,
                2.0 * (zeta[1] * w2 - zeta[0] * w1) / d,
            )
        }
        [w1, ..] => (2.0 * zeta[0] * w1, 0.0),
        [] => (0.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_typed_errors() {
        let bad = |p: BridgeParams, name: &str| match Bridge::new(p, 0.5) {
            Err(BridgeError::Parameter(i)) => assert_eq!(i.name, name),
            other => panic!("{name}: {other:?}"),
        };
        let d = BridgeParams::default();
        bad(BridgeParams { ei: -1.0, ..d }, "EI");
        bad(
            BridgeParams {
                spans: [0.0; 4],
                ..d
            },
            "span_1",
        );
        bad(
            BridgeParams {
                spans: [20.0, 0.0, 5.0, 0.0],
                ..d
            },
            "span_3",
        );
        bad(
            BridgeParams {
                damping: [0.02, 1.5],
                ..d
            },
            "zeta_2",
        );
        bad(
            BridgeParams {
                damage_loss: 1.0,
                ..d
            },
            "damage_loss",
        );
        let mut b = Bridge::new(d, 0.5).unwrap();
        assert!(matches!(b.commit(&[1.0]), Err(BridgeError::NotPrepared)));
        b.prepare(Some(1e-3), &[30.0]).unwrap();
        assert!(matches!(
            b.commit(&[1.0, 2.0]),
            Err(BridgeError::LoadCount { .. })
        ));
        assert!(matches!(
            b.commit(&[f64::NAN]),
            Err(BridgeError::Input { .. })
        ));
    }

    #[test]
    fn rayleigh_damping_gives_the_two_ratios_asked() {
        let (alpha, beta) = rayleigh_coefficients(&[10.0, 40.0, 90.0], [0.02, 0.03]);
        let z: Vec<f64> = [10.0, 40.0, 90.0]
            .iter()
            .map(|w| alpha / (2.0 * w) + beta * w / 2.0)
            .collect();
        assert!((z[0] - 0.02).abs() < 1e-15 && (z[1] - 0.03).abs() < 1e-15);
        assert!(z[2] > z[1]);
    }
}
