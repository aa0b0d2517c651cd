//! The monolithic reference of any described vehicle on the FE rail
//! ([`crate::vehicle::description`] on [`WindowedTrack`]): one implicit
//! Newmark system, coupled by the contact springs at the moving wheels, as
//! [`crate::track::coupled`] is for the half-car. Its rail displacement
//! under each wheel is the true loaded profile of a pass.
//!
//! Condensed to the rail's displacements z under the wheels: the rail gives
//! z = z0 − H F (its free response and compliance), the vehicle its wheel
//! points' displacements q = q0 + P y for the surface y = z + r they ride
//! (r the rail's unloaded geometry; [`Vehicle::step_response`]), the
//! contacts F = W + K_c (y − q). That w × w system is the whole coupling.
//!
//! The rail model is one rail. A vehicle in the pitch plane lumps both
//! sides, so each of its wheels stands for the two of a wheelset on two
//! identical rails: the rail model carries the share 1/`rails` of each
//! wheel's force (2 for the coach; 1 for a vehicle described per rail, as
//! the paper's half-car is).

use nalgebra::{DMatrix, DVector};
use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::profile::road::{Profile, ProfileError};
use crate::track::rail::{TrackError, TrackParams};
use crate::track::window::WindowedTrack;
use crate::vehicle::description::{Description, DescriptionError, Vehicle, VehicleError};

/// What stops the described vehicle–track solver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DescribedTrackError {
    /// The vehicle's description or step.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The description cannot be assembled.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// Bad track parameters, or a wheel off the rail.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// A wheel beyond the rail geometry given.
    #[error("rail geometry: {0}")]
    Geometry(#[from] ProfileError),
    /// A run parameter broke its rule.
    #[error("parameter {0}")]
    Parameter(Invalid),
    /// The leading wheel moved backwards.
    #[error("the leading wheel moves back from {from} m to {to} m")]
    Reversing {
        /// Where it was, m.
        from: f64,
        /// Where it was asked to go, m.
        to: f64,
    },
    /// The condensed contact system is singular.
    #[error("the vehicle-track contact system is singular")]
    Singular,
}

/// The coupled solution at one time point, wheels in the description's
/// order.
#[derive(Debug, Clone, PartialEq)]
pub struct DescribedTrackSample {
    /// Time, s.
    pub t: f64,
    /// Each wheel's position, m.
    pub x: Vec<f64>,
    /// The rail's displacement under each wheel (its deflection), m.
    pub w: Vec<f64>,
    /// The rail's unloaded geometry under each wheel, m.
    pub r: Vec<f64>,
    /// Each wheel's force on the rails, downward positive, N (the rail
    /// model carries 1/`rails` of it).
    pub force: Vec<f64>,
    /// What each sensor of the description reads.
    pub readings: Vec<f64>,
}

impl DescribedTrackSample {
    /// What each wheel rides on, the loaded profile: geometry plus
    /// deflection, m.
    pub fn profile(&self) -> Vec<f64> {
        self.w.iter().zip(&self.r).map(|(w, r)| w + r).collect()
    }
}

/// Each wheel's static load, N, downward positive, of `description` under
/// gravity `g` on a rigid surface: W = K_c Pᵀ K⁻¹ (g m) on the bounce
/// degrees of freedom.
pub fn static_wheel_loads(description: &Description, g: f64) -> Result<Vec<f64>, DescriptionError> {
    let a = description.assemble()?;
    let n = a.dofs.len();
    let weight = DVector::from_fn(n, |i, _| {
        if a.dofs[i].ends_with("bounce") {
            g * a.mass[(i, i)]
        } else {
            0.0
        }
    });
    // −u_g = K⁻¹ (g m); each wheel's spring is compressed by −p·u_g.
    let sag = a
        .stiffness
        .clone()
        .cholesky()
        .expect("assembled: K is positive definite")
        .solve(&weight);
    Ok(description
        .wheels
        .iter()
        .enumerate()
        .map(|(j, _)| a.wheel_input.column(j).dot(&sag))
        .collect())
}

/// The monolithic described vehicle–track solver.
#[derive(Debug, Clone)]
pub struct DescribedTrack {
    vehicle: Vehicle,
    track: WindowedTrack,
    geometry: Option<Profile>,
    /// Each wheel's distance behind the leading one, m.
    behind: Vec<f64>,
    /// Each wheel's point: the columns p_j of K_w = P diag(k).
    points: DMatrix<f64>,
    contact: DVector<f64>,
    loads: DVector<f64>,
    rails: f64,
    sample: DescribedTrackSample,
}

impl DescribedTrack {
    /// The vehicle with its leading wheel at `x_lead` in full static
    /// equilibrium under gravity `g` on the rail of `track` (with the
    /// unloaded `geometry`, if any), each wheel's force shared by `rails`
    /// rails; the rail stepped with Newmark `rail_gamma` in a window of
    /// `window_half_length` either side of the wheels (None: the whole
    /// line).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        description: Description,
        track: TrackParams,
        geometry: Option<Profile>,
        x_lead: f64,
        g: f64,
        rails: f64,
        rail_gamma: f64,
        window_half_length: Option<f64>,
    ) -> Result<Self, DescribedTrackError> {
        for (name, value, ok) in [
            ("x_lead", x_lead, x_lead.is_finite()),
            ("g", g, g.is_finite() && g >= 0.0),
            ("rails", rails, rails.is_finite() && rails >= 1.0),
        ] {
            if !ok {
                return Err(DescribedTrackError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite (g >= 0, rails >= 1)",
                }));
            }
        }
        let loads = DVector::from_vec(static_wheel_loads(&description, g)?);
        let mut vehicle = Vehicle::new(description, 0.5)?;
        let d = vehicle.description();
        let lead = d
            .wheels
            .iter()
            .map(|w| w.x)
            .fold(f64::NEG_INFINITY, f64::max);
        let behind: Vec<f64> = d.wheels.iter().map(|w| lead - w.x).collect();
        let contact = DVector::from_iterator(d.wheels.len(), d.wheels.iter().map(|w| w.stiffness));
        let points = vehicle.model().wheel_points.clone();
        let mut track = WindowedTrack::new(track, rail_gamma, window_half_length)?;
        let mut s = Self {
            vehicle: vehicle.clone(),
            track: track.clone(),
            geometry,
            behind,
            points,
            contact,
            loads,
            rails,
            sample: DescribedTrackSample {
                t: 0.0,
                x: Vec::new(),
                w: Vec::new(),
                r: Vec::new(),
                force: Vec::new(),
                readings: Vec::new(),
            },
        };
        let x = s.positions(x_lead);
        let r = s.under(&x)?;
        track.prepare(None, &x)?;
        // At rest: u = K⁻¹ K_w y, so q = Pᵀ K⁻¹ K_w y and q0 = 0.
        let influence = vehicle.model().static_response();
        let n_wheels = s.behind.len();
        let (z, force) = s.contact_solve(&track, &DVector::zeros(n_wheels), &influence, &r)?;
        track.commit(&s.rail_share(&force))?;
        let y = &z + &r;
        vehicle.rest_on(y.as_slice())?;
        s.sample = DescribedTrackSample {
            t: 0.0,
            x,
            w: z.iter().copied().collect(),
            r: r.iter().copied().collect(),
            force: force.iter().copied().collect(),
            readings: vehicle.read(vehicle.state()),
        };
        s.vehicle = vehicle;
        s.track = track;
        Ok(s)
    }

    /// The solution at the current time.
    pub fn sample(&self) -> &DescribedTrackSample {
        &self.sample
    }

    /// The rail model and its committed state.
    pub fn track(&self) -> &WindowedTrack {
        &self.track
    }

    /// Advances by `dt` with the leading wheel moved to `x_lead` (not
    /// behind where it was: the vehicle may stop, not reverse). An error
    /// leaves the state as it was.
    pub fn step(
        &mut self,
        dt: f64,
        x_lead: f64,
    ) -> Result<&DescribedTrackSample, DescribedTrackError> {
        let from = self.sample.x[0] + self.behind[0];
        if x_lead.is_nan() || x_lead < from {
            return Err(DescribedTrackError::Reversing { from, to: x_lead });
        }
        let x = self.positions(x_lead);
        let r = self.under(&x)?;
        self.track.prepare(Some(dt), &x)?;
        let (free, influence) = self.vehicle.step_response(dt)?;
        let q0 = self.points.transpose() * free;
        let (z, force) = self.contact_solve(&self.track, &q0, &influence, &r)?;
        self.track.commit(&self.rail_share(&force))?;
        let y = &z + &r;
        self.vehicle.step(dt, y.as_slice())?;
        self.sample = DescribedTrackSample {
            t: self.sample.t + dt,
            x,
            w: z.iter().copied().collect(),
            r: r.iter().copied().collect(),
            force: force.iter().copied().collect(),
            readings: self.vehicle.read(self.vehicle.state()),
        };
        Ok(&self.sample)
    }

    fn positions(&self, x_lead: f64) -> Vec<f64> {
        self.behind.iter().map(|b| x_lead - b).collect()
    }

    fn under(&self, x: &[f64]) -> Result<DVector<f64>, DescribedTrackError> {
        let mut r = DVector::zeros(x.len());
        if let Some(g) = &self.geometry {
            for (ri, &xi) in r.iter_mut().zip(x) {
                *ri = g.elevation(xi)?;
            }
        }
        Ok(r)
    }

    fn rail_share(&self, force: &DVector<f64>) -> Vec<f64> {
        force.iter().map(|f| f / self.rails).collect()
    }

    /// The condensed contact problem of the prepared rail step:
    /// z = z0 − H F / rails, q = q0 + P' y with P' = Pᵀ G, y = z + r,
    /// F = W + K_c (y − q).
    fn contact_solve(
        &self,
        track: &WindowedTrack,
        q0: &DVector<f64>,
        influence: &DMatrix<f64>,
        r: &DVector<f64>,
    ) -> Result<(DVector<f64>, DVector<f64>), DescribedTrackError> {
        let w = self.behind.len();
        let (z0, h) = track
            .free_deflection_and_compliance()
            .ok_or(TrackError::NotPrepared)?;
        let z0 = DVector::from_column_slice(z0);
        let h = DMatrix::from_row_slice(w, w, h) / self.rails;
        let kc = DMatrix::from_diagonal(&self.contact);
        let i_p = DMatrix::identity(w, w) - self.points.transpose() * influence;
        let a = DMatrix::identity(w, w) + &h * &kc * &i_p;
        let rhs = z0 - &h * (&self.loads - &kc * q0 + &kc * &i_p * r);
        let z = a.lu().solve(&rhs).ok_or(DescribedTrackError::Singular)?;
        let y = &z + r;
        let force = &self.loads + &kc * (&i_p * &y - q0);
        Ok((z, force))
    }
}
