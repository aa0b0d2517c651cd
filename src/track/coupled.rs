//! The monolithic vehicle–track reference: the half-car and the FE rail in
//! one implicit Newmark system, coupled by the tyre springs at the moving
//! contact points. It is the solution that a co-simulation of the HalfCar
//! and Track FMUs with a converged fixed-point iteration must reproduce,
//! and its rail displacement under each wheel is the 'true' loaded profile.
//!
//! The coupled system is solved exactly by condensing it to the two contact
//! displacements z: the rail gives z = z0 − H F (its free response and
//! compliance, [`crate::track::rail::Track::prepare`]), the car gives its axle displacements as
//! q = q0 + P z ([`HalfCar::step_response`]), and the tyres give
//! F = W + K_t (z − q). That 2×2 system is the whole coupling.

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::profile::road::{Profile, ProfileError};
use crate::track::rail::{TrackError, TrackParams};
use crate::track::window::WindowedTrack;
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};

/// Errors of the coupled solver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CoupledError {
    /// Bad vehicle parameters or input.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// Bad track parameters, or a wheel off the rail.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// A run parameter broke its rule.
    #[error("parameter {0}")]
    Parameter(Invalid),
    /// The condensed contact system is singular.
    #[error("the vehicle-track contact system is singular")]
    Singular,
    /// A wheel beyond the rail geometry given.
    #[error("rail geometry: {0}")]
    Geometry(#[from] ProfileError),
}

/// Everything the monolithic run needs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoupledParams {
    /// The vehicle.
    pub vehicle: HalfCarParams,
    /// The track.
    pub track: TrackParams,
    /// Vehicle speed, m/s (the paper's value is not given; 20 m/s here).
    pub speed: f64,
    /// Position of axle 1 at t = 0, m.
    pub x_start: f64,
    /// Gravity, m/s².
    pub g: f64,
    /// Newmark γ of the vehicle.
    pub gamma: f64,
    /// Newmark γ of the rail (> 0.5 when it is modelled in a moving window).
    pub rail_gamma: f64,
    /// Model only this far either side of the wheels, m (None: the whole line).
    pub window_half_length: Option<f64>,
}

impl Default for CoupledParams {
    fn default() -> Self {
        Self {
            vehicle: HalfCarParams::TRACK,
            track: TrackParams::default(),
            speed: 20.0,
            x_start: 20.0,
            g: 9.81,
            gamma: 0.5,
            rail_gamma: 0.5,
            window_half_length: None,
        }
    }
}

/// The coupled solution at one time point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledSample {
    /// Time, s.
    pub t: f64,
    /// Axle positions x_1, x_2, m.
    pub x: [f64; 2],
    /// Rail displacement under each wheel (its deflection), m.
    pub w: [f64; 2],
    /// The rail's unloaded geometry under each wheel, m (0 on a flat rail).
    pub r: [f64; 2],
    /// Force of each wheel on the rail, downward positive, N.
    pub force: [f64; 2],
    /// The vehicle state.
    pub vehicle: VehicleState,
}

impl CoupledSample {
    /// What each wheel rides on, the loaded profile: geometry plus deflection, m.
    pub fn profile(&self) -> [f64; 2] {
        [self.w[0] + self.r[0], self.w[1] + self.r[1]]
    }
}

/// The monolithic vehicle–track solver.
#[derive(Debug, Clone)]
pub struct Coupled {
    params: CoupledParams,
    geometry: Option<Profile>,
    car: HalfCar,
    track: WindowedTrack,
    loads: Vector2<f64>,
    sample: CoupledSample,
}

impl Coupled {
    /// The vehicle at `x_start` in full static equilibrium on a flat rail.
    pub fn new(params: CoupledParams) -> Result<Self, CoupledError> {
        Self::with_geometry(params, None)
    }

    /// The same on a rail of the given unloaded geometry (positions along
    /// the line, elevation up positive): the wheels ride geometry plus
    /// deflection, the loaded profile [`CoupledSample::profile`].
    pub fn with_geometry(
        params: CoupledParams,
        geometry: Option<Profile>,
    ) -> Result<Self, CoupledError> {
        for (name, value) in [
            ("speed", params.speed),
            ("x_start", params.x_start),
            ("g", params.g),
        ] {
            if !value.is_finite() {
                return Err(CoupledError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite",
                }));
            }
        }
        if params.g < 0.0 {
            return Err(CoupledError::Parameter(Invalid {
                name: "g",
                value: params.g,
                rule: ">= 0",
            }));
        }
        let mut car = HalfCar::new(params.vehicle, params.gamma)?;
        let mut track =
            WindowedTrack::new(params.track, params.rail_gamma, params.window_half_length)?;
        let loads = params.vehicle.static_wheel_loads(params.g);
        let x = positions(&params, 0.0);
        let r = under(&geometry, x)?;
        track.prepare(None, &x)?;
        let p = car.static_influence();
        let p = Matrix2::new(p[(2, 0)], p[(2, 1)], p[(3, 0)], p[(3, 1)]);
        let (z, force) = solve_contact(&track, &params.vehicle, loads, Vector2::zeros(), p, r)?;
        track.commit(force.as_slice())?;
        car.rest_on(z[0] + r[0], z[1] + r[1])?;
        let sample = CoupledSample {
            t: 0.0,
            x,
            w: [z[0], z[1]],
            r: [r[0], r[1]],
            force: [force[0], force[1]],
            vehicle: *car.state(),
        };
        Ok(Self {
            params,
            geometry,
            car,
            track,
            loads,
            sample,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &CoupledParams {
        &self.params
    }

    /// The rail model and its committed state.
    pub fn track(&self) -> &WindowedTrack {
        &self.track
    }

    /// The solution at the current time.
    pub fn sample(&self) -> &CoupledSample {
        &self.sample
    }

    /// Advances the coupled system by `dt`.
    pub fn step(&mut self, dt: f64) -> Result<CoupledSample, CoupledError> {
        let t = self.sample.t + dt;
        let x = positions(&self.params, t);
        let r = under(&self.geometry, x)?;
        // Prepare the rail before touching the car: an off-rail wheel
        // leaves both states as they were.
        self.track.prepare(Some(dt), &x)?;
        let (c, free, influence) = self.car.step_response(dt)?;
        // Axle displacements q = u_u(t) + Δu_u, with Δu_u = free + P z.
        let u = self.car.state().u;
        let q0 = Vector2::new(u[2] + free[2], u[3] + free[3]);
        let p = Matrix2::new(
            influence[(2, 0)],
            influence[(2, 1)],
            influence[(3, 0)],
            influence[(3, 1)],
        );
        let (z, force) = solve_contact(&self.track, &self.params.vehicle, self.loads, q0, p, r)?;
        self.track.commit(force.as_slice())?;
        let vehicle = self.car.state().advanced(&c, free + influence * (z + r));
        self.car.commit(vehicle);
        self.sample = CoupledSample {
            t,
            x,
            w: [z[0], z[1]],
            r: [r[0], r[1]],
            force: [force[0], force[1]],
            vehicle,
        };
        Ok(self.sample)
    }
}

/// Axle positions at time `t`; axle 1 leads.
fn positions(p: &CoupledParams, t: f64) -> [f64; 2] {
    let x1 = p.x_start + p.speed * t;
    [x1, x1 - p.vehicle.wheelbase()]
}

/// The geometry under the two wheels (0 without one).
fn under(geometry: &Option<Profile>, x: [f64; 2]) -> Result<Vector2<f64>, CoupledError> {
    match geometry {
        None => Ok(Vector2::zeros()),
        Some(g) => Ok(Vector2::new(g.elevation(x[0])?, g.elevation(x[1])?)),
    }
}

/// Solves the condensed contact problem for the prepared rail step, the
/// wheels riding y = z + r (deflection plus geometry):
/// z = z0 − H F, q = q0 + P y, F = W + K_t (y − q).
fn solve_contact(
    track: &WindowedTrack,
    vehicle: &HalfCarParams,
    loads: Vector2<f64>,
    q0: Vector2<f64>,
    p: Matrix2<f64>,
    r: Vector2<f64>,
) -> Result<(Vector2<f64>, Vector2<f64>), CoupledError> {
    let (z0, h) = track
        .free_deflection_and_compliance()
        .ok_or(TrackError::NotPrepared)?;
    let z0 = Vector2::new(z0[0], z0[1]);
    let h = Matrix2::new(h[0], h[1], h[2], h[3]);
    let kt = Matrix2::from_diagonal(&vehicle.tyre_stiffness());
    let i_p = Matrix2::identity() - p;
    let a = Matrix2::identity() + h * kt * i_p;
    let rhs = z0 - h * (loads - kt * q0 + kt * i_p * r);
    let z = a.lu().solve(&rhs).ok_or(CoupledError::Singular)?;
    let y = z + r;
    let force = loads + kt * (y - q0 - p * y);
    Ok((z, force))
}
