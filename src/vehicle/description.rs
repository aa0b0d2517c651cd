//! A vehicle as a description instead of a file: rigid bodies that bounce
//! (and pitch, if they have a pitch inertia), suspensions (a spring and a
//! damper) between points of two bodies, wheels in contact with the surface
//! at points of a body, and sensors on the bodies. [`Description::assemble`]
//! turns it into the linear model M ü + C u̇ + K u = K_w y of the paper's
//! eqs 1–7, y the surface under each wheel.
//!
//! Sign and place: every position is along the vehicle, m, forward
//! positive, from one reference point of the vehicle; a point at x on a
//! body whose centre of gravity is at x_b moves by u_b + (x − x_b) θ_b (the
//! half-car's convention: its front axle at +D_1 from the body's centre of
//! gravity, the rear one at −D_2).
//!
//! It reads from and writes to any serde format (a vehicle file: TOML or
//! JSON of the same fields).
//!
//! Presets: the paper's half-car ([`Description::half_car`], Table 1, the
//! same matrices as [`HalfCarParams`]) and the Manchester Benchmark coach in
//! the pitch plane ([`Description::coach`]).

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::vehicle::halfcar::HalfCarParams;

/// A rigid body of the vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Its name (`body`, `bogie_1`, `wheelset_3`, ...).
    pub name: String,
    /// Mass, kg.
    pub mass: f64,
    /// Pitch moment of inertia about its centre of gravity, kg m²; 0: the
    /// body has no pitch freedom (an axle, a wheelset).
    pub pitch_inertia: f64,
    /// Where its centre of gravity is, m.
    pub x: f64,
}

/// A spring and a damper in parallel between a point of one body and a
/// point of another, vertical.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    /// The upper body (index into [`Description::bodies`]) and the point.
    pub upper: (usize, f64),
    /// The lower body and the point.
    pub lower: (usize, f64),
    /// Stiffness, N/m.
    pub stiffness: f64,
    /// Damping, N s/m.
    pub damping: f64,
}

/// A wheel: a contact spring between a point of a body and the surface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheel {
    /// The body it belongs to.
    pub body: usize,
    /// Where it touches, m.
    pub x: f64,
    /// Contact stiffness, N/m (a tyre's; a wheel–rail contact's, linearised).
    pub stiffness: f64,
}

/// What a sensor measures (in a file: `kind = "accelerometer"` or
/// `"rate_gyro"` beside its fields).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Sensor {
    /// An accelerometer at a point of a body: ü_b + (x − x_b) θ̈_b.
    Accelerometer {
        /// Its column name in a recorded pass (`acc_s`, `acc_bogie_1`, ...).
        name: String,
        /// The body.
        body: usize,
        /// Where on it, m.
        x: f64,
    },
    /// A rate gyro on a body: θ̇_b.
    RateGyro {
        /// Its column name (`pitch_rate`, `pitch_rate_bogie_1`, ...).
        name: String,
        /// The body (it must pitch).
        body: usize,
    },
}

impl Sensor {
    /// Its column name.
    pub fn name(&self) -> &str {
        match self {
            Sensor::Accelerometer { name, .. } | Sensor::RateGyro { name, .. } => name,
        }
    }
}

/// A vehicle: its bodies, suspensions, wheels and sensors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Description {
    /// The bodies; their degrees of freedom follow this order, each body's
    /// bounce and then (if it pitches) its pitch.
    pub bodies: Vec<Body>,
    /// The suspensions.
    pub suspensions: Vec<Suspension>,
    /// The wheels, leading first.
    pub wheels: Vec<Wheel>,
    /// The sensors.
    pub sensors: Vec<Sensor>,
}

/// A vehicle that cannot be assembled, each naming what is wrong.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DescriptionError {
    /// A mass, inertia, stiffness, damping or place breaks its rule.
    #[error("vehicle {what} = {value} is invalid: must be {rule}")]
    Parameter {
        /// Which value (`bogie_1 mass`, `suspension 3 stiffness`, ...).
        what: String,
        /// The value.
        value: f64,
        /// Its rule.
        rule: &'static str,
    },
    /// A suspension, wheel or sensor names a body that is not there.
    #[error("{what} names body {index}, but the vehicle has {bodies} bodies")]
    NoSuchBody {
        /// Which item.
        what: String,
        /// The index it names.
        index: usize,
        /// How many bodies there are.
        bodies: usize,
    },
    /// A body that nothing holds up: no suspension or wheel carries it.
    #[error("body {0} has no support: no suspension below it and no wheel on it")]
    Unsupported(String),
    /// The assembled stiffness is singular: a body can move without
    /// resistance (a mechanism) with the wheels held; it names the body
    /// that moves most in that motion.
    #[error(
        "body {0} can move freely with the wheels held: it lacks a support in bounce or pitch"
    )]
    Mechanism(String),
    /// The sensors cannot tell the surface under each wheel apart
    /// ([`Description::check_observes_each_wheel`]).
    #[error(transparent)]
    Unobservable(Unobservable),
    /// A rate gyro on a body that does not pitch.
    #[error("sensor {0} is a rate gyro on a body that does not pitch")]
    GyroOnNonPitching(String),
}

/// The linear model of a [`Description`]: M ü + C u̇ + K u = K_w y.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembled {
    /// Mass matrix (diagonal).
    pub mass: DMatrix<f64>,
    /// Damping matrix.
    pub damping: DMatrix<f64>,
    /// Stiffness matrix, the contact springs included.
    pub stiffness: DMatrix<f64>,
    /// The surface's input: degrees of freedom × wheels, the contact
    /// springs where each wheel's point moves.
    pub wheel_input: DMatrix<f64>,
    /// Each wheel's point as a column (degrees of freedom × wheels): how
    /// the point it touches at moves, so `wheel_input` = P diag(k).
    pub wheel_points: DMatrix<f64>,
    /// Each sensor's row (sensors × degrees of freedom): on ü for an
    /// accelerometer, on u̇ for a rate gyro ([`Self::reads_rate`]).
    pub sensor_rows: DMatrix<f64>,
    /// Whether each sensor reads a rate (a gyro) rather than an acceleration.
    pub reads_rate: Vec<bool>,
    /// Each degree of freedom's name (`body bounce`, `body pitch`, ...).
    pub dofs: Vec<String>,
}

impl Description {
    /// The paper's half-car (Table 1 `p`): a body that bounces and pitches
    /// on two axles, each on its tyre; an accelerometer at its centre of
    /// gravity (`acc_s`) and a rate gyro (`pitch_rate`). Its matrices are
    /// [`HalfCarParams`]' (eqs 5–7).
    pub fn half_car(p: &HalfCarParams) -> Self {
        let body = |name: &str, mass, pitch_inertia, x| Body {
            name: name.into(),
            mass,
            pitch_inertia,
            x,
        };
        let spring = |lower, x, stiffness, damping| Suspension {
            upper: (0, x),
            lower: (lower, x),
            stiffness,
            damping,
        };
        Self {
            bodies: vec![
                body("body", p.m_s, p.i_s, 0.0),
                body("axle_1", p.m_u1, 0.0, p.d_1),
                body("axle_2", p.m_u2, 0.0, -p.d_2),
            ],
            suspensions: vec![
                spring(1, p.d_1, p.k_s1, p.c_s1),
                spring(2, -p.d_2, p.k_s2, p.c_s2),
            ],
            wheels: vec![
                Wheel {
                    body: 1,
                    x: p.d_1,
                    stiffness: p.k_t1,
                },
                Wheel {
                    body: 2,
                    x: -p.d_2,
                    stiffness: p.k_t2,
                },
            ],
            sensors: vec![
                Sensor::Accelerometer {
                    name: "acc_s".into(),
                    body: 0,
                    x: 0.0,
                },
                Sensor::RateGyro {
                    name: "pitch_rate".into(),
                    body: 0,
                },
            ],
        }
    }

    /// The Manchester Benchmark coach (Iwnicki 1998, Vehicle System
    /// Dynamics 30, 295–313) in the pitch plane, both sides lumped: a car
    /// body (32 000 kg, 1.97e6 kg m²) on two bogies (2615 kg, 1476 kg m²)
    /// 19 m apart, each on two wheelsets (1813 kg) 2.56 m apart; primary
    /// suspension 2.4e6 N/m and 8e3 N s/m a wheelset, secondary 8.6e5 N/m
    /// and 4e4 N s/m a bogie; each wheelset on the rails through
    /// [`coach_contact`]. Sensors: the car body's accelerometer at its
    /// centre (`acc_s`) and rate gyro (`pitch_rate`), each bogie frame's
    /// (`acc_bogie_i`, `pitch_rate_bogie_i`, the leading bogie first) and
    /// each wheelset's axle box (`acc_axle_i`, the leading wheelset first).
    pub fn coach() -> Self {
        Self::coach_of(&CoachParams::MANCHESTER)
    }

    /// The coach of [`Description::coach`] with the parameters `p` (the
    /// same bodies, suspensions, wheels and sensors).
    pub fn coach_of(p: &CoachParams) -> Self {
        let bogie_half = 0.5 * p.bogie_spacing;
        let axle_half = 0.5 * p.bogie_wheelbase;
        let contact = p.contact_stiffness;
        let mut bodies = vec![Body {
            name: "body".into(),
            mass: p.body_mass,
            pitch_inertia: p.body_pitch_inertia,
            x: 0.0,
        }];
        let mut suspensions = Vec::new();
        let mut wheels = Vec::new();
        let mut sensors = vec![
            Sensor::Accelerometer {
                name: "acc_s".into(),
                body: 0,
                x: 0.0,
            },
            Sensor::RateGyro {
                name: "pitch_rate".into(),
                body: 0,
            },
        ];
        let mut axle_sensors = Vec::new();
        for (i, xb) in [bogie_half, -bogie_half].into_iter().enumerate() {
            let bogie = bodies.len();
            bodies.push(Body {
                name: format!("bogie_{}", i + 1),
                mass: p.bogie_mass,
                pitch_inertia: p.bogie_pitch_inertia,
                x: xb,
            });
            suspensions.push(Suspension {
                upper: (0, xb),
                lower: (bogie, xb),
                stiffness: p.secondary_stiffness,
                damping: p.secondary_damping,
            });
            sensors.push(Sensor::Accelerometer {
                name: format!("acc_bogie_{}", i + 1),
                body: bogie,
                x: xb,
            });
            sensors.push(Sensor::RateGyro {
                name: format!("pitch_rate_bogie_{}", i + 1),
                body: bogie,
            });
            for xa in [xb + axle_half, xb - axle_half] {
                let wheelset = bodies.len();
                let n = wheels.len() + 1;
                bodies.push(Body {
                    name: format!("wheelset_{n}"),
                    mass: p.wheelset_mass,
                    pitch_inertia: 0.0,
                    x: xa,
                });
                suspensions.push(Suspension {
                    upper: (bogie, xa),
                    lower: (wheelset, xa),
                    stiffness: p.primary_stiffness,
                    damping: p.primary_damping,
                });
                wheels.push(Wheel {
                    body: wheelset,
                    x: xa,
                    stiffness: contact,
                });
                axle_sensors.push(Sensor::Accelerometer {
                    name: format!("acc_axle_{n}"),
                    body: wheelset,
                    x: xa,
                });
            }
        }
        sensors.extend(axle_sensors);
        Self {
            bodies,
            suspensions,
            wheels,
            sensors,
        }
    }

    /// Each degree of freedom's body and whether it is a pitch.
    fn dofs(&self) -> Vec<(usize, bool)> {
        self.bodies
            .iter()
            .enumerate()
            .flat_map(|(b, body)| {
                let pitch = body.pitch_inertia > 0.0;
                std::iter::once((b, false)).chain(pitch.then_some((b, true)))
            })
            .collect()
    }

    /// How a point at `x` of body `b` moves with the degrees of freedom
    /// `dofs` (as [`Self::dofs`] gives them): its row of u_b + (x − x_b) θ_b.
    fn point(&self, dofs: &[(usize, bool)], b: usize, x: f64) -> DVector<f64> {
        let mut row = DVector::zeros(dofs.len());
        for (i, &(body, pitch)) in dofs.iter().enumerate() {
            if body == b {
                row[i] = if pitch { x - self.bodies[b].x } else { 1.0 };
            }
        }
        row
    }

    /// Checks the description: every value by its rule, every index, every
    /// body supported, no mechanism with the wheels held.
    pub fn validate(&self) -> Result<(), DescriptionError> {
        self.assemble().map(drop)
    }

    /// The linear model of a description that passes [`Self::validate`]'s
    /// checks (made once: the mechanism check reads its stiffness).
    pub fn assemble(&self) -> Result<Assembled, DescriptionError> {
        let rule = |what: String, value: f64, ok: bool, rule: &'static str| {
            if ok {
                Ok(())
            } else {
                Err(DescriptionError::Parameter { what, value, rule })
            }
        };
        let n = self.bodies.len();
        let body = |what: String, index: usize| {
            if index < n {
                Ok(())
            } else {
                Err(DescriptionError::NoSuchBody {
                    what,
                    index,
                    bodies: n,
                })
            }
        };
        for b in &self.bodies {
            rule(
                format!("{} mass", b.name),
                b.mass,
                b.mass.is_finite() && b.mass > 0.0,
                "finite and > 0",
            )?;
            rule(
                format!("{} pitch_inertia", b.name),
                b.pitch_inertia,
                b.pitch_inertia.is_finite() && b.pitch_inertia >= 0.0,
                "finite and >= 0",
            )?;
            rule(format!("{} x", b.name), b.x, b.x.is_finite(), "finite")?;
        }
        for (i, s) in self.suspensions.iter().enumerate() {
            body(format!("suspension {i}"), s.upper.0)?;
            body(format!("suspension {i}"), s.lower.0)?;
            rule(
                format!("suspension {i} stiffness"),
                s.stiffness,
                s.stiffness.is_finite() && s.stiffness > 0.0,
                "finite and > 0",
            )?;
            rule(
                format!("suspension {i} damping"),
                s.damping,
                s.damping.is_finite() && s.damping >= 0.0,
                "finite and >= 0",
            )?;
            rule(
                format!("suspension {i} upper point"),
                s.upper.1,
                s.upper.1.is_finite(),
                "finite",
            )?;
            rule(
                format!("suspension {i} lower point"),
                s.lower.1,
                s.lower.1.is_finite(),
                "finite",
            )?;
        }
        for (i, w) in self.wheels.iter().enumerate() {
            body(format!("wheel {}", i + 1), w.body)?;
            rule(
                format!("wheel {} stiffness", i + 1),
                w.stiffness,
                w.stiffness.is_finite() && w.stiffness > 0.0,
                "finite and > 0",
            )?;
            rule(format!("wheel {} x", i + 1), w.x, w.x.is_finite(), "finite")?;
        }
        for s in &self.sensors {
            match s {
                Sensor::Accelerometer { name, body: b, x } => {
                    body(format!("sensor {name}"), *b)?;
                    rule(format!("sensor {name} x"), *x, x.is_finite(), "finite")?;
                }
                Sensor::RateGyro { name, body: b } => {
                    body(format!("sensor {name}"), *b)?;
                    if self.bodies[*b].pitch_inertia == 0.0 {
                        return Err(DescriptionError::GyroOnNonPitching(name.clone()));
                    }
                }
            }
        }
        // Every body is held: a wheel on it, or a suspension at one of its
        // ends.
        for (b, body) in self.bodies.iter().enumerate() {
            let held = self.wheels.iter().any(|w| w.body == b)
                || self
                    .suspensions
                    .iter()
                    .any(|s| s.upper.0 == b || s.lower.0 == b);
            if !held {
                return Err(DescriptionError::Unsupported(body.name.clone()));
            }
        }
        // With the wheels on a rigid surface, K must be positive definite.
        let a = self.assemble_unchecked();
        let k = a.stiffness.clone();
        if k.clone().cholesky().is_none() {
            let eig = k.symmetric_eigen();
            let (i, _) = eig
                .eigenvalues
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(b.1))
                .expect("a vehicle has degrees of freedom");
            let v = eig.eigenvectors.column(i);
            let (j, _) = v
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .expect("a vector has entries");
            let (body, _) = self.dofs()[j];
            return Err(DescriptionError::Mechanism(self.bodies[body].name.clone()));
        }
        Ok(a)
    }

    fn assemble_unchecked(&self) -> Assembled {
        let dofs = self.dofs();
        let n = dofs.len();
        let mut mass = DMatrix::zeros(n, n);
        for (i, &(b, pitch)) in dofs.iter().enumerate() {
            mass[(i, i)] = if pitch {
                self.bodies[b].pitch_inertia
            } else {
                self.bodies[b].mass
            };
        }
        let mut damping = DMatrix::zeros(n, n);
        let mut stiffness = DMatrix::zeros(n, n);
        for s in &self.suspensions {
            // Its elongation is (lower point − upper point)·u.
            let e =
                self.point(&dofs, s.lower.0, s.lower.1) - self.point(&dofs, s.upper.0, s.upper.1);
            let ee = &e * e.transpose();
            stiffness += &ee * s.stiffness;
            damping += &ee * s.damping;
        }
        let mut wheel_input = DMatrix::zeros(n, self.wheels.len());
        let mut wheel_points = DMatrix::zeros(n, self.wheels.len());
        for (j, w) in self.wheels.iter().enumerate() {
            let p = self.point(&dofs, w.body, w.x);
            stiffness += &p * p.transpose() * w.stiffness;
            wheel_input.set_column(j, &(&p * w.stiffness));
            wheel_points.set_column(j, &p);
        }
        // Each sensor's row: an accelerometer's point (on ü), a gyro's pitch
        // (on u̇; validated: its body pitches).
        let mut sensor_rows = DMatrix::zeros(self.sensors.len(), n);
        let mut reads_rate = Vec::with_capacity(self.sensors.len());
        for (i, sensor) in self.sensors.iter().enumerate() {
            match sensor {
                Sensor::Accelerometer { body, x, .. } if *body < self.bodies.len() => {
                    sensor_rows.set_row(i, &self.point(&dofs, *body, *x).transpose());
                }
                Sensor::RateGyro { body, .. } => {
                    if let Some(d) = dofs.iter().position(|&(b, pitch)| b == *body && pitch) {
                        sensor_rows[(i, d)] = 1.0;
                    }
                }
                Sensor::Accelerometer { .. } => {}
            }
            reads_rate.push(matches!(sensor, Sensor::RateGyro { .. }));
        }
        let names = dofs
            .iter()
            .map(|&(b, pitch)| {
                format!(
                    "{} {}",
                    self.bodies[b].name,
                    if pitch { "pitch" } else { "bounce" }
                )
            })
            .collect();
        Assembled {
            mass,
            damping,
            stiffness,
            wheel_input,
            wheel_points,
            sensor_rows,
            reads_rate,
            dofs: names,
        }
    }
}

/// The coach's static wheel load, N: a quarter of the car body, half a
/// bogie and the wheelset, over its two wheels (g = 9.81 m/s²).
pub const COACH_WHEEL_LOAD: f64 = 9.81 * (32_000.0 / 4.0 + 2615.0 / 2.0 + 1813.0) / 2.0;

/// The benchmark's wheel rolling radius, m.
pub const COACH_ROLLING_RADIUS: f64 = 0.46;

/// The pitch-plane coach's parameters ([`Description::coach_of`]), both
/// sides lumped: each value is a wheelset's, a bogie's or the car body's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoachParams {
    /// Car body mass, kg.
    pub body_mass: f64,
    /// Car body pitch inertia, kg m².
    pub body_pitch_inertia: f64,
    /// Bogie frame mass, kg.
    pub bogie_mass: f64,
    /// Bogie frame pitch inertia, kg m².
    pub bogie_pitch_inertia: f64,
    /// Wheelset mass, kg.
    pub wheelset_mass: f64,
    /// Primary suspension stiffness a wheelset, N/m.
    pub primary_stiffness: f64,
    /// Primary suspension damping a wheelset, N s/m.
    pub primary_damping: f64,
    /// Secondary suspension stiffness a bogie, N/m.
    pub secondary_stiffness: f64,
    /// Secondary suspension damping a bogie, N s/m.
    pub secondary_damping: f64,
    /// Distance between a bogie's wheelsets, m.
    pub bogie_wheelbase: f64,
    /// Distance between the bogie centres, m.
    pub bogie_spacing: f64,
    /// Wheel–rail contact stiffness a wheelset, N/m.
    pub contact_stiffness: f64,
}

impl CoachParams {
    /// The Manchester Benchmark coach (Iwnicki 1998) with [`coach_contact`]
    /// (to its last digit: a const cannot take the cube root; a test holds
    /// the two equal).
    pub const MANCHESTER: Self = Self {
        body_mass: 32_000.0,
        body_pitch_inertia: 1.97e6,
        bogie_mass: 2615.0,
        bogie_pitch_inertia: 1476.0,
        wheelset_mass: 1813.0,
        primary_stiffness: 2.4e6,
        primary_damping: 8e3,
        secondary_stiffness: 8.6e5,
        secondary_damping: 4e4,
        bogie_wheelbase: 2.56,
        bogie_spacing: 19.0,
        contact_stiffness: 2_217_568_685.637_327_7,
    };
}

/// The coach's wheel–rail contact stiffness, N/m a wheelset (its two
/// wheels): [`hertz_contact`] at [`COACH_WHEEL_LOAD`] and
/// [`COACH_ROLLING_RADIUS`], 2.2e9 N/m. A linearised Hertz contact is the
/// usual choice of vertical vehicle–track models; stiffer than every
/// suspension by three orders, it puts the wheelsets' hop on the rail
/// (near 180 Hz on rigid rails) far above the band's frequencies.
pub fn coach_contact() -> f64 {
    2.0 * hertz_contact(COACH_WHEEL_LOAD, COACH_ROLLING_RADIUS)
}

/// One wheel's Hertz contact stiffness, N/m, linearised at `wheel_load`
/// (N): δ = G P^(2/3) with G = 4.57e-8 R^−0.149 m/N^(2/3) for worn wheel
/// and rail profiles (Jenkins et al. 1974), R the rolling radius (m), so
/// k = dP/dδ = 3/2 P^(1/3) / G.
pub fn hertz_contact(wheel_load: f64, rolling_radius: f64) -> f64 {
    let g = 4.57e-8 * rolling_radius.powf(-0.149);
    1.5 * wheel_load.cbrt() / g
}

/// The state of a described vehicle: u, u̇, ü of every degree of freedom.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Displacements (and pitch angles).
    pub u: DVector<f64>,
    /// Their rates.
    pub v: DVector<f64>,
    /// Their accelerations.
    pub a: DVector<f64>,
}

/// A described vehicle as a forward model: the paper's Newmark step (eq 8,
/// in increments as [`crate::vehicle::halfcar::HalfCar`] takes it) on its
/// assembled matrices, with the surface under each wheel as the input.
#[derive(Debug, Clone)]
pub struct Vehicle {
    description: Description,
    model: Assembled,
    newmark: crate::numerics::newmark::Newmark,
    state: State,
    // K̄⁻¹ of the last step size, with its constants.
    system: Option<(crate::numerics::newmark::Constants, DMatrix<f64>)>,
}

/// What stops a described vehicle's step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VehicleError {
    /// The description cannot be assembled.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// The Newmark scheme refused γ or the step.
    #[error(transparent)]
    Newmark(#[from] crate::numerics::newmark::NewmarkError),
    /// A state of another size than the vehicle's degrees of freedom.
    #[error("a state needs {dofs} degrees of freedom (got {got})")]
    State {
        /// How many the vehicle has.
        dofs: usize,
        /// How many were given.
        got: usize,
    },
    /// The surface under the wheels: one finite height a wheel.
    #[error("the surface needs {wheels} finite heights, one a wheel (got {got:?})")]
    Surface {
        /// How many wheels.
        wheels: usize,
        /// What was given.
        got: Vec<f64>,
    },
}

impl Vehicle {
    /// The vehicle at rest in static equilibrium on a flat surface.
    pub fn new(description: Description, gamma: f64) -> Result<Self, VehicleError> {
        let model = description.assemble()?;
        let newmark = crate::numerics::newmark::Newmark::new(gamma)?;
        let n = model.dofs.len();
        Ok(Self {
            description,
            model,
            newmark,
            state: State {
                u: DVector::zeros(n),
                v: DVector::zeros(n),
                a: DVector::zeros(n),
            },
            system: None,
        })
    }

    /// Its description.
    pub fn description(&self) -> &Description {
        &self.description
    }

    /// Its assembled matrices.
    pub fn model(&self) -> &Assembled {
        &self.model
    }

    /// The committed state.
    pub fn state(&self) -> &State {
        &self.state
    }

    fn surface(&self, y: &[f64]) -> Result<DVector<f64>, VehicleError> {
        if y.len() != self.description.wheels.len() || !y.iter().all(|v| v.is_finite()) {
            return Err(VehicleError::Surface {
                wheels: self.description.wheels.len(),
                got: y.to_vec(),
            });
        }
        Ok(DVector::from_column_slice(y))
    }

    /// Puts the vehicle at rest in static equilibrium, K u = K_w y, on the
    /// surface `y` under its wheels.
    pub fn rest_on(&mut self, y: &[f64]) -> Result<(), VehicleError> {
        self.state = self.static_state(y)?;
        Ok(())
    }

    /// The state at rest in static equilibrium on the surface `y`, K u =
    /// K_w y; nothing is committed.
    pub fn static_state(&self, y: &[f64]) -> Result<State, VehicleError> {
        let f = &self.model.wheel_input * self.surface(y)?;
        let u = self
            .model
            .stiffness
            .clone()
            .cholesky()
            .expect("validated: K is positive definite")
            .solve(&f);
        let n = u.len();
        Ok(State {
            u,
            v: DVector::zeros(n),
            a: DVector::zeros(n),
        })
    }

    /// Makes `state` the committed one (a trial's, or a saved one's; it
    /// must have the vehicle's degrees of freedom).
    pub fn set_state(&mut self, state: State) -> Result<(), VehicleError> {
        let n = self.model.dofs.len();
        if state.u.len() != n || state.v.len() != n || state.a.len() != n {
            return Err(VehicleError::State {
                dofs: n,
                got: state.u.len(),
            });
        }
        self.state = state;
        Ok(())
    }

    /// Each wheel's force on the surface, down positive, N, in `state` on
    /// the surface `y`, with `loads` the static wheel loads (the state is
    /// the deviation from the static equilibrium on a flat surface):
    /// F = W + k (y − pᵀ u).
    pub fn contact_forces(&self, state: &State, y: &[f64], loads: &[f64]) -> Vec<f64> {
        let points = &self.model.wheel_points;
        self.description
            .wheels
            .iter()
            .enumerate()
            .map(|(j, wheel)| loads[j] + wheel.stiffness * (y[j] - points.column(j).dot(&state.u)))
            .collect()
    }

    /// ∂F/∂y of [`Self::contact_forces`] after a step of `dt` from the
    /// committed state (None: in static equilibrium): k (I − Pᵀ G), G the
    /// step's (or the static) response of the displacements to y. The step
    /// is time-invariant, so it changes with the step size alone.
    pub fn force_sensitivity(&mut self, dt: Option<f64>) -> Result<DMatrix<f64>, VehicleError> {
        let g = match dt {
            Some(h) => self.step_response(h)?.1,
            None => self.model.static_response(),
        };
        let points = &self.model.wheel_points;
        let w = points.ncols();
        let mut s = DMatrix::identity(w, w) - points.transpose() * g;
        for (j, wheel) in self.description.wheels.iter().enumerate() {
            s.row_mut(j).scale_mut(wheel.stiffness);
        }
        Ok(s)
    }

    /// What one step of size `dt` makes of the displacements, linear in
    /// the surface y under the wheels at t + Δt: u(t + Δt) = free + G y
    /// (what a coupled solver condenses the vehicle to). Nothing is
    /// committed.
    pub fn step_response(&mut self, dt: f64) -> Result<(DVector<f64>, DMatrix<f64>), VehicleError> {
        self.prepare(dt)?;
        let (c, k_eff_inv) = self.system.as_ref().expect("prepared");
        let s = &self.state;
        let inertia = s.v.zip_map(&s.a, |v, a| c.inertia_increment_history(v, a));
        let damping = s.v.zip_map(&s.a, |v, a| c.damping_increment_history(v, a));
        let rhs = &self.model.mass * inertia + &self.model.damping * damping
            - &self.model.stiffness * &s.u;
        Ok((&s.u + k_eff_inv * rhs, k_eff_inv * &self.model.wheel_input))
    }

    /// Makes K̄⁻¹ of step size `dt` if the last step's was another.
    fn prepare(&mut self, dt: f64) -> Result<(), VehicleError> {
        if self.system.as_ref().is_none_or(|(c, _)| c.dt != dt) {
            let c = self.newmark.constants(dt)?;
            let k_eff =
                &self.model.stiffness + &self.model.mass * c.a0 + &self.model.damping * c.a1;
            let inv = k_eff
                .cholesky()
                .ok_or(crate::numerics::newmark::NewmarkError::Step(dt))?
                .inverse();
            self.system = Some((c, inv));
        }
        Ok(())
    }

    /// One step of size `dt` onto the surface `y` (its heights at t + Δt),
    /// committed; returns the new state.
    pub fn step(&mut self, dt: f64, y: &[f64]) -> Result<&State, VehicleError> {
        self.state = self.trial(dt, y)?;
        Ok(&self.state)
    }

    /// The state one step of size `dt` onto the surface `y` makes from the
    /// committed one; nothing is committed.
    pub fn trial(&mut self, dt: f64, y: &[f64]) -> Result<State, VehicleError> {
        let y = self.surface(y)?;
        self.prepare(dt)?;
        let (c, k_eff_inv) = self.system.as_ref().expect("prepared");
        let s = &self.state;
        // K̄ Δu = K_w y − K u + M(a2 u̇ + a3 ü) + C(a4 u̇ + a5 ü).
        let inertia = s.v.zip_map(&s.a, |v, a| c.inertia_increment_history(v, a));
        let damping = s.v.zip_map(&s.a, |v, a| c.damping_increment_history(v, a));
        let rhs = &self.model.wheel_input * y - &self.model.stiffness * &s.u
            + &self.model.mass * inertia
            + &self.model.damping * damping;
        let du = k_eff_inv * rhs;
        let mut next = self.state.clone();
        for i in 0..du.len() {
            let (mut u, mut v, mut a) = (next.u[i], next.v[i], next.a[i]);
            c.advance(du[i], &mut u, &mut v, &mut a);
            (next.u[i], next.v[i], next.a[i]) = (u, v, a);
        }
        Ok(next)
    }

    /// What each sensor of the description reads in `state`, in their
    /// order: an accelerometer the acceleration of its point, a rate gyro
    /// its body's pitch rate.
    pub fn read(&self, state: &State) -> Vec<f64> {
        let m = &self.model;
        (0..m.reads_rate.len())
            .map(|i| {
                let of = if m.reads_rate[i] { &state.v } else { &state.a };
                m.sensor_rows.row(i).transpose().dot(of)
            })
            .collect()
    }
}

/// Why a description's sensors cannot give the surface under each wheel.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(
    "the sensors ({sensors}) cannot tell the surface under each of the {wheels} wheels apart: \
     their response to the wheels has rank {rank} at {frequency_hz} Hz; add sensors nearer the \
     wheels (a bogie frame's accelerometer and gyro, an axle box's accelerometer)"
)]
pub struct Unobservable {
    /// The sensors there are.
    pub sensors: String,
    /// How many wheels.
    pub wheels: usize,
    /// The rank found.
    pub rank: usize,
    /// Where, Hz.
    pub frequency_hz: f64,
}

impl Assembled {
    /// The displacements of the static equilibrium under a unit surface
    /// height at each wheel, K⁻¹ K_w (degrees of freedom × wheels).
    pub fn static_response(&self) -> DMatrix<f64> {
        self.stiffness
            .clone()
            .cholesky()
            .expect("assembled: K is positive definite")
            .solve(&self.wheel_input)
    }

    /// The sensors' steady response to a unit harmonic surface under each
    /// wheel at `frequency_hz`: H(ω) = S (K − ω² M + iω C)⁻¹ K_w, S each
    /// sensor's row (an accelerometer's point times −ω², a gyro's pitch
    /// times iω). Sensors × wheels.
    pub fn response(&self, frequency_hz: f64) -> DMatrix<nalgebra::Complex<f64>> {
        use nalgebra::Complex;
        let w = 2.0 * std::f64::consts::PI * frequency_hz;
        let n = self.dofs.len();
        let dynamic = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(
                self.stiffness[(i, j)] - w * w * self.mass[(i, j)],
                w * self.damping[(i, j)],
            )
        });
        let input = self.wheel_input.map(|x| Complex::new(x, 0.0));
        let u = dynamic
            .lu()
            .solve(&input)
            .expect("a damped vehicle's dynamic stiffness is regular");
        // ü = −ω² u, u̇ = iω u.
        let s = DMatrix::from_fn(self.sensor_rows.nrows(), n, |i, j| {
            let scale = if self.reads_rate[i] {
                Complex::new(0.0, w)
            } else {
                Complex::new(-w * w, 0.0)
            };
            scale * self.sensor_rows[(i, j)]
        });
        s * u
    }
}

impl Description {
    /// Whether the sensors determine the surface under each wheel on its
    /// own: their response to the wheels has full column rank over the
    /// band's frequencies at `speed` m/s (waves of 1–30 m). A vehicle
    /// whose wheels ride one profile needs less; this is the per-wheel
    /// test.
    pub fn check_observes_each_wheel(&self, speed: f64) -> Result<(), DescriptionError> {
        let a = self.assemble()?;
        let names: Vec<&str> = self.sensors.iter().map(|s| s.name()).collect();
        let wheels = self.wheels.len();
        for wavelength in [30.0, 10.0, 3.0, 1.0] {
            let f = speed / wavelength;
            let h = a.response(f);
            let sv = h.svd(false, false).singular_values;
            let top = sv.iter().fold(0.0f64, |m, &x| m.max(x));
            let rank = sv.iter().filter(|&&x| x > 1e-9 * top).count();
            if rank < wheels {
                return Err(DescriptionError::Unobservable(Unobservable {
                    sensors: names.join(", "),
                    wheels,
                    rank,
                    frequency_hz: f,
                }));
            }
        }
        Ok(())
    }
}
