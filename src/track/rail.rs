//! The beam-on-elastic-foundation railway track of section 2.3: a UIC60
//! rail as Euler–Bernoulli beam elements (consistent mass), a discrete
//! spring (and optional damper) at every sleeper, free ends, and a damage
//! zone where the sleeper springs lose a fraction of their stiffness.
//!
//! Moving point loads (downward positive) are distributed to the nodes with
//! the cubic Hermite shape functions of the element under the load, and the
//! rail displacement under a load (upward positive) is read with the same
//! functions. The effective stiffness K̄ = K + a0 M + a1 C is constant for
//! a step size, so it is factorised once (banded Cholesky) and each step
//! costs O(number of DOF).
//!
//! A step is split in two so a co-simulation master can iterate: [`Track::prepare`]
//! solves everything that does not depend on the load magnitudes (the free
//! response and the compliance between the load points), after which
//! [`Track::deflections`] gives the rail displacement under the loads for
//! any forces in O(loads²), and [`Track::commit`] accepts the step.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::beam::{element_matrices, hermite};
use super::interface::{LoadError, LoadPoints};
use crate::numerics::banded::{BandCholesky, BandedError, FullRowPair3, SymBand};
use crate::numerics::invalid::Invalid;
use crate::numerics::newmark::{Constants, Newmark, NewmarkError};

/// Errors of the track model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrackError {
    /// A parameter broke its physical rule.
    #[error("track parameter {0}")]
    Parameter(Invalid),
    /// A load position outside the rail span [0, length].
    #[error("load position {x} m is outside the rail [0, {length}] m")]
    OffRail {
        /// The position given.
        x: f64,
        /// The rail length.
        length: f64,
    },
    /// A load magnitude or position is NaN or infinite.
    #[error("track input {name} = {value} is not finite")]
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
    /// The system matrix is not positive definite.
    #[error(transparent)]
    Band(#[from] BandedError),
    /// Bad γ or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
}

/// Track properties. Serde names follow the FMU variable names.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackParams {
    /// Length of the rail span where loads may stand, m.
    pub length: f64,
    /// Sleeper spacing L_s, m.
    pub sleeper_spacing: f64,
    /// Beam elements per sleeper spacing (the paper: 1).
    pub elements_per_spacing: usize,
    /// Rail bending stiffness EI, N m² (UIC60: 210 GPa × 30.55e-6 m⁴).
    #[serde(rename = "EI")]
    pub ei: f64,
    /// Rail mass per length, kg/m.
    pub rail_mass: f64,
    /// Sleeper support stiffness k, N/m per sleeper.
    pub k_support: f64,
    /// Sleeper support damping, N s/m per sleeper.
    pub c_support: f64,
    /// Start of the damage zone, m.
    pub damage_start: f64,
    /// End of the damage zone, m.
    pub damage_end: f64,
    /// Fraction of support stiffness lost in the damage zone, in [0, 1).
    pub damage_loss: f64,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            length: 140.0,
            sleeper_spacing: 0.6,
            elements_per_spacing: 1,
            ei: 210.0e9 * 30.55e-6,
            rail_mass: 60.21,
            k_support: 7.0e7,
            c_support: 0.0,
            damage_start: 60.0,
            damage_end: 65.0,
            damage_loss: 0.0,
        }
    }
}

impl TrackParams {
    /// The paper's damaged track: 50 % loss of support stiffness from 60 m to 65 m.
    pub fn paper_damaged() -> Self {
        Self {
            damage_loss: 0.5,
            ..Self::default()
        }
    }

    /// Checks every parameter against its physical rule.
    pub fn validate(&self) -> Result<(), TrackError> {
        let positive = [
            ("length", self.length),
            ("sleeper_spacing", self.sleeper_spacing),
            ("EI", self.ei),
            ("rail_mass", self.rail_mass),
            ("k_support", self.k_support),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(param(name, value, "finite and > 0"));
            }
        }
        if !(self.c_support.is_finite() && self.c_support >= 0.0) {
            return Err(param("c_support", self.c_support, "finite and >= 0"));
        }
        if self.sleeper_spacing > self.length {
            return Err(param(
                "sleeper_spacing",
                self.sleeper_spacing,
                "no longer than the rail",
            ));
        }
        if self.elements_per_spacing == 0 || self.elements_per_spacing > 64 {
            return Err(param(
                "elements_per_spacing",
                self.elements_per_spacing as f64,
                "between 1 and 64",
            ));
        }
        // Bounds memory (about 0.3 kB per element): 10^6 elements is 600 km
        // of track at 0.6 m.
        let elements =
            (self.length / self.sleeper_spacing).ceil() * self.elements_per_spacing as f64;
        if elements > MAX_ELEMENTS as f64 {
            return Err(param(
                "length",
                self.length,
                "at most 1e6 beam elements long (length / sleeper_spacing * elements_per_spacing)",
            ));
        }
        if !(self.damage_loss.is_finite() && (0.0..1.0).contains(&self.damage_loss)) {
            return Err(param("damage_loss", self.damage_loss, "in [0, 1)"));
        }
        for (name, value) in [
            ("damage_start", self.damage_start),
            ("damage_end", self.damage_end),
        ] {
            if !value.is_finite() {
                return Err(param(name, value, "finite"));
            }
            // A healthy track ignores its damage zone, wherever it is.
            if self.damage_loss > 0.0 && !(0.0..=self.length).contains(&value) {
                return Err(param(name, value, "on the rail, in [0, length]"));
            }
        }
        if self.damage_end < self.damage_start {
            return Err(param("damage_end", self.damage_end, ">= damage_start"));
        }
        Ok(())
    }

    /// Number of sleeper spacings modelled: the rail spans whole spacings,
    /// [0, n·L_s] ⊇ [0, length], so no element is shorter than the others.
    pub fn spacings(&self) -> usize {
        ((self.length / self.sleeper_spacing) - 1e-9)
            .ceil()
            .max(1.0) as usize
    }

    /// Support stiffness of the sleeper at `x`, N/m.
    pub fn support_stiffness_at(&self, x: f64) -> f64 {
        let damaged =
            self.damage_loss > 0.0 && x >= self.damage_start - 1e-9 && x <= self.damage_end + 1e-9;
        if damaged {
            self.k_support * (1.0 - self.damage_loss)
        } else {
            self.k_support
        }
    }
}

/// Most beam elements a track may have.
pub const MAX_ELEMENTS: usize = 1_000_000;

fn param(name: &'static str, value: f64, rule: &'static str) -> TrackError {
    TrackError::Parameter(Invalid { name, value, rule })
}

/// Where a point load meets the rail: the element's first DOF and the four
/// Hermite shape-function values there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Index of the element's first DOF (w of its left node).
    pub dof: usize,
    /// N1…N4 at the load point (w_i, θ_i, w_j, θ_j).
    pub shape: [f64; 4],
}

impl Contact {
    /// Nᵀ u: the rail displacement at the contact point.
    pub fn displacement(&self, u: &[f64]) -> f64 {
        self.shape
            .iter()
            .zip(&u[self.dof..self.dof + 4])
            .map(|(n, x)| n * x)
            .sum()
    }
}

/// Rail displacement, velocity and acceleration at every DOF
/// (w, θ per node, from x = 0).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RailState {
    /// Displacements.
    pub u: Vec<f64>,
    /// Velocities.
    pub v: Vec<f64>,
    /// Accelerations.
    pub a: Vec<f64>,
}

/// The step being solved: its constants (None for the static problem) and
/// the load-independent part of its solution.
#[derive(Debug, Clone, Default)]
struct Prepared {
    // False once committed: the buffers stay for reuse, the step does not.
    ready: bool,
    consts: Option<Constants>,
    contacts: Vec<Contact>,
    // L⁻¹ (history force) and L⁻¹ N_j: the increment is
    // Δu = L⁻ᵀ (free − Σ F_j unit_j).
    free: Vec<f64>,
    unit: Vec<Vec<f64>>,
    // Nonzero range [start, end) of each unit vector.
    starts: Vec<usize>,
    ends: Vec<usize>,
    points: LoadPoints,
}

/// The FE track with its committed state.
#[derive(Debug, Clone)]
pub struct Track {
    params: TrackParams,
    newmark: Newmark,
    element_length: f64,
    n_elements: usize,
    mass: SymBand,
    stiffness: SymBand,
    // K and M as full rows, for the history pass of every step.
    rows: Option<FullRowPair3>,
    // Support dampers act on the translational DOF of sleeper nodes only.
    damping: Vec<f64>,
    // The DOFs with a damper (most rails have none): the history loop visits only these.
    damped: Vec<usize>,
    static_factor: BandCholesky,
    dynamic_factor: Option<(Constants, BandCholesky)>,
    state: RailState,
    prepared: Option<Prepared>,
    scratch: Vec<f64>,
    scratch2: Vec<f64>,
    contact_buffer: Vec<Contact>,
}

impl Track {
    /// Assembles the rail, at rest and unloaded.
    pub fn new(params: TrackParams, gamma: f64) -> Result<Self, TrackError> {
        params.validate()?;
        let newmark = Newmark::new(gamma)?;
        let per = params.elements_per_spacing;
        let n_elements = params.spacings() * per;
        let le = params.sleeper_spacing / per as f64;
        let n_dof = 2 * (n_elements + 1);
        let mut mass = SymBand::zeros(n_dof, 3);
        let mut stiffness = SymBand::zeros(n_dof, 3);
        let (me, ke) = element_matrices(params.ei, params.rail_mass, le);
        for e in 0..n_elements {
            for i in 0..4 {
                for j in 0..=i {
                    mass.add(2 * e + i, 2 * e + j, me[i][j]);
                    stiffness.add(2 * e + i, 2 * e + j, ke[i][j]);
                }
            }
        }
        let mut damping = vec![0.0; n_dof];
        for s in 0..=params.spacings() {
            let node = s * per;
            let x = s as f64 * params.sleeper_spacing;
            stiffness.add(2 * node, 2 * node, params.support_stiffness_at(x));
            damping[2 * node] = params.c_support;
        }
        let static_factor = stiffness.cholesky()?;
        let rows = FullRowPair3::new(&stiffness, &mass);
        Ok(Self {
            params,
            newmark,
            element_length: le,
            n_elements,
            mass,
            stiffness,
            damped: damped_dofs(&damping),
            damping,
            static_factor,
            dynamic_factor: None,
            state: RailState {
                u: vec![0.0; n_dof],
                v: vec![0.0; n_dof],
                a: vec![0.0; n_dof],
            },
            prepared: None,
            scratch: vec![0.0; n_dof],
            scratch2: vec![0.0; n_dof],
            contact_buffer: Vec::new(),
            rows,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// Number of beam elements.
    pub fn elements(&self) -> usize {
        self.n_elements
    }

    /// Number of DOFs.
    pub fn dofs(&self) -> usize {
        self.state.u.len()
    }

    /// The committed state.
    pub fn state(&self) -> &RailState {
        &self.state
    }

    /// Replaces the committed state (FMU restore). The vectors must have
    /// one entry per DOF.
    pub fn set_state(&mut self, state: RailState) -> Result<(), TrackError> {
        let n = self.dofs();
        for v in [&state.u, &state.v, &state.a] {
            if v.len() != n {
                return Err(TrackError::LoadCount {
                    expected: n,
                    got: v.len(),
                });
            }
        }
        self.state = state;
        self.prepared = None;
        Ok(())
    }

    /// The element and shape functions under a point at `x`.
    pub fn contact(&self, x: f64) -> Result<Contact, TrackError> {
        if !x.is_finite() {
            return Err(TrackError::Input {
                name: "position",
                value: x,
            });
        }
        if !(0.0..=self.params.length).contains(&x) {
            return Err(TrackError::OffRail {
                x,
                length: self.params.length,
            });
        }
        let le = self.element_length;
        let e = ((x / le).floor() as usize).min(self.n_elements - 1);
        let xi = (x - e as f64 * le) / le;
        Ok(Contact {
            dof: 2 * e,
            shape: hermite(xi, le),
        })
    }

    /// Committed rail displacement at `x`.
    pub fn displacement_at(&self, x: f64) -> Result<f64, TrackError> {
        Ok(self.contact(x)?.displacement(&self.state.u))
    }

    fn dynamic_factor(&mut self, dt: f64) -> Result<(Constants, &BandCholesky), TrackError> {
        let fresh = !matches!(&self.dynamic_factor, Some((c, _)) if c.dt == dt);
        if fresh {
            let c = self.newmark.constants(dt)?;
            let mut k_eff = SymBand::combination(&[(1.0, &self.stiffness), (c.a0, &self.mass)]);
            for (i, d) in self.damping.iter().enumerate() {
                if *d != 0.0 {
                    k_eff.add(i, i, c.a1 * d);
                }
            }
            self.dynamic_factor = Some((c, k_eff.cholesky()?));
        }
        let (c, f) = self.dynamic_factor.as_ref().expect("factor just made");
        Ok((*c, f))
    }

    /// Prepares the step to t + `dt` (or, with `dt = None`, the static
    /// problem) with loads at `positions`: after this, [`Self::deflections`]
    /// and [`Self::commit`] take the load magnitudes.
    pub fn prepare(&mut self, dt: Option<f64>, positions: &[f64]) -> Result<(), TrackError> {
        // Buffers are reused from step to step: a step allocates nothing.
        let mut contacts = std::mem::take(&mut self.contact_buffer);
        contacts.clear();
        for &x in positions {
            match self.contact(x) {
                Ok(c) => contacts.push(c),
                Err(e) => {
                    self.contact_buffer = contacts;
                    return Err(e);
                }
            }
        }
        let mut p = self.prepared.take().unwrap_or_default();
        let n = self.dofs();
        // Increment form: K̄ Δu = f − K u + M(a2 u̇ + a3 ü) + C(a4 u̇ + a5 ü),
        // so round-off in u is not amplified by a0 (static: K Δu = f − K u).
        p.free.clear();
        p.free.resize(n, 0.0);
        let (consts, factor) = match dt {
            None => {
                self.stiffness.mul_add(&self.state.u, &mut p.free);
                p.free.iter_mut().for_each(|x| *x = -*x);
                (None, &self.static_factor)
            }
            Some(dt) => {
                let (c, _) = self.dynamic_factor(dt)?;
                let s = &self.state;
                // One band pass gives M(a2 u̇ + a3 ü) − K u.
                let hist = &mut self.scratch2[..n];
                for ((h, v), a) in hist.iter_mut().zip(&s.v).zip(&s.a) {
                    *h = c.inertia_increment_history(*v, *a);
                }
                match &self.rows {
                    Some(rows) => rows.mul_sub_add(&s.u, hist, &mut p.free),
                    None => self
                        .stiffness
                        .mul_sub_add_pair(&s.u, &self.mass, hist, &mut p.free),
                }
                for &i in &self.damped {
                    p.free[i] += self.damping[i] * c.damping_increment_history(s.v[i], s.a[i]);
                }
                let (_, f) = self.dynamic_factor.as_ref().expect("factor made above");
                (Some(c), f)
            }
        };
        factor.forward_in_place(&mut p.free, 0);
        p.unit.resize_with(contacts.len(), Vec::new);
        p.starts.resize(contacts.len(), 0);
        p.ends.resize(contacts.len(), 0);
        for (k, (unit, c)) in p.unit.iter_mut().zip(&contacts).enumerate() {
            // Only [start, end) of the last step's vector is nonzero.
            if unit.len() == n {
                unit[p.starts[k]..p.ends[k]].fill(0.0);
            } else {
                unit.clear();
                unit.resize(n, 0.0);
            }
            unit[c.dof..c.dof + 4].copy_from_slice(&c.shape);
            p.ends[k] = factor.forward_sparse_in_place(unit, c.dof);
            p.starts[k] = c.dof;
        }
        // z0_i = N_iᵀ (u + K̄⁻¹ f) = N_iᵀu + (L⁻¹N_i)·(L⁻¹f); H_ij = (L⁻¹N_i)·(L⁻¹N_j).
        let z0 = contacts.iter().enumerate().map(|(i, c)| {
            c.displacement(&self.state.u) + dot_range(&p.unit[i], &p.free, p.starts[i], p.ends[i])
        });
        let (unit, starts, ends) = (&p.unit, &p.starts, &p.ends);
        p.points.set(z0, |i, j| {
            dot_range(
                &unit[i],
                &unit[j],
                starts[i].max(starts[j]),
                ends[i].min(ends[j]),
            )
        });
        p.consts = consts;
        self.contact_buffer = std::mem::replace(&mut p.contacts, contacts);
        p.ready = true;
        self.prepared = Some(p);
        Ok(())
    }

    /// Rail displacement under each prepared load for the forces `forces`
    /// (downward positive): w_i = z0_i − Σ_j H_ij F_j.
    pub fn deflections(&self, forces: &[f64]) -> Result<Vec<f64>, TrackError> {
        Ok(self.checked_prepared(forces)?.points.deflections(forces))
    }

    /// The prepared step's displacement under load i with all forces zero,
    /// and the compliance H_ij between load points (m/N).
    pub fn free_deflection_and_compliance(&self) -> Option<(&[f64], &[f64])> {
        self.prepared
            .as_ref()
            .map(|p| p.points.free_and_compliance())
    }

    fn checked_prepared(&self, forces: &[f64]) -> Result<&Prepared, TrackError> {
        let p = self
            .prepared
            .as_ref()
            .filter(|p| p.ready)
            .ok_or(TrackError::NotPrepared)?;
        p.points.check(forces).map_err(|e| match e {
            LoadError::Count { expected, got } => TrackError::LoadCount { expected, got },
            LoadError::NotFinite(value) => TrackError::Input {
                name: "force",
                value,
            },
        })?;
        Ok(p)
    }

    /// Accepts the prepared step with the forces `forces`: the state moves
    /// to t + Δt (or to the static equilibrium, at rest).
    pub fn commit(&mut self, forces: &[f64]) -> Result<(), TrackError> {
        self.checked_prepared(forces)?;
        let p = self.prepared.take().expect("checked above");
        let x = &mut self.scratch;
        x.copy_from_slice(&p.free);
        for (k, (unit, f)) in p.unit.iter().zip(forces).enumerate() {
            let (s, e) = (p.starts[k], p.ends[k]);
            for (xi, ui) in x[s..e].iter_mut().zip(&unit[s..e]) {
                *xi -= f * ui;
            }
        }
        let s = &mut self.state;
        match p.consts {
            None => {
                self.static_factor.backward_in_place(x);
                s.u.iter_mut().zip(x.iter()).for_each(|(u, du)| *u += du);
                s.v.fill(0.0);
                s.a.fill(0.0);
            }
            Some(c) => {
                let (_, f) = self.dynamic_factor.as_ref().expect("prepared with it");
                let (u, v, a) = (&mut s.u, &mut s.v, &mut s.a);
                f.backward_each(x, |i, du| c.advance(du, &mut u[i], &mut v[i], &mut a[i]));
            }
        }
        self.prepared = Some(Prepared { ready: false, ..p });
        Ok(())
    }

    /// Puts the rail at rest in static equilibrium under the loads.
    pub fn rest_under(&mut self, positions: &[f64], forces: &[f64]) -> Result<(), TrackError> {
        self.prepare(None, positions)?;
        self.commit(forces)
    }

    /// Prepares, reads the deflections and commits one step with known
    /// loads (no iteration); returns the rail displacement under each load.
    pub fn step(
        &mut self,
        dt: f64,
        positions: &[f64],
        forces: &[f64],
    ) -> Result<Vec<f64>, TrackError> {
        self.prepare(Some(dt), positions)?;
        let w = self.deflections(forces)?;
        self.commit(forces)?;
        Ok(w)
    }

    /// Adds support damping rising linearly to `c` (N s/m) at the end over
    /// the last `length` m at the left and/or right end: an absorbing layer
    /// where a truncated rail would continue (the ramp keeps the layer
    /// itself from reflecting).
    pub fn damp_ends(&mut self, length: f64, c: f64, left: bool, right: bool) {
        let per = self.params.elements_per_spacing;
        let s = self.params.sleeper_spacing;
        let total = self.params.spacings();
        for j in 0..=total {
            let x = j as f64 * s;
            let end = total as f64 * s;
            let depth = match (left && x < length, right && x > end - length) {
                (true, _) => (length - x) / length,
                (_, true) => (x - (end - length)) / length,
                _ => 0.0,
            };
            self.damping[2 * j * per] += c * depth;
        }
        self.damped = damped_dofs(&self.damping);
        self.dynamic_factor = None;
        self.prepared = None;
    }

    /// Replaces the committed acceleration by the one the equation of motion
    /// gives for the committed u, u̇ and the loads `forces` at `positions`:
    /// M ü = f − C u̇ − K u. A state carried into a new model (a moved
    /// window) must satisfy its equation of motion, or the average
    /// acceleration scheme keeps the mismatch as an undamped oscillation.
    pub fn make_acceleration_consistent(
        &mut self,
        positions: &[f64],
        forces: &[f64],
    ) -> Result<(), TrackError> {
        let n = self.dofs();
        let mut rhs = vec![0.0; n];
        self.stiffness.mul_add(&self.state.u, &mut rhs);
        for (i, d) in self.damping.iter().enumerate() {
            rhs[i] += d * self.state.v[i];
        }
        rhs.iter_mut().for_each(|x| *x = -*x);
        for (&x, &f) in positions.iter().zip(forces) {
            let c = self.contact(x)?;
            for (k, nk) in c.shape.iter().enumerate() {
                rhs[c.dof + k] -= f * nk;
            }
        }
        self.mass.cholesky()?.solve_in_place(&mut rhs);
        self.state.a = rhs;
        self.prepared = None;
        Ok(())
    }

    /// Mechanical energy ½u̇ᵀMu̇ + ½uᵀKu of the committed state.
    pub fn energy(&self) -> f64 {
        let n = self.dofs();
        let mut mv = vec![0.0; n];
        let mut ku = vec![0.0; n];
        self.mass.mul_add(&self.state.v, &mut mv);
        self.stiffness.mul_add(&self.state.u, &mut ku);
        0.5 * dot_from(&mv, &self.state.v, 0) + 0.5 * dot_from(&ku, &self.state.u, 0)
    }
}

fn damped_dofs(damping: &[f64]) -> Vec<usize> {
    (0..damping.len()).filter(|&i| damping[i] != 0.0).collect()
}

fn dot_range(a: &[f64], b: &[f64], start: usize, end: usize) -> f64 {
    if start >= end {
        return 0.0;
    }
    a[start..end]
        .iter()
        .zip(&b[start..end])
        .map(|(x, y)| x * y)
        .sum()
}

fn dot_from(a: &[f64], b: &[f64], start: usize) -> f64 {
    a[start..].iter().zip(&b[start..]).map(|(x, y)| x * y).sum()
}
