//! The linear state-space model: the Newmark half-car transition with the
//! profile as a random walk, and the measurement of bounce acceleration and
//! pitch rate.

use super::*;

/// The transition of one step size: x(k+1) = A x(k) + B w, w the profile
/// increments under the two axles.
#[derive(Debug, Clone, Copy)]
pub(super) struct Transition {
    pub(super) dt: f64,
    pub(super) a: Cov,
    pub(super) b: Input,
}

/// The linear state-space model: matrices of the half-car, the
/// measurement matrix and noise, and the transition of the last step size.
#[derive(Debug, Clone)]
pub(crate) struct Model {
    pub(crate) params: HalfCarParams,
    pub(crate) kalman: KalmanParams,
    pub(crate) newmark: Newmark,
    pub(crate) m: Matrix4<f64>,
    m_inv: Matrix4<f64>,
    pub(crate) c: Matrix4<f64>,
    pub(crate) k: Matrix4<f64>,
    pub(crate) h: Observation,
    pub(crate) r: Matrix2<f64>,
    transition: Option<Transition>,
}

impl Model {
    pub(crate) fn new(
        params: HalfCarParams,
        gamma: f64,
        kalman: KalmanParams,
    ) -> Result<Self, KalmanError> {
        kalman.validate()?;
        let car = HalfCar::new(params, gamma)?;
        let (m, c, k) = (
            params.mass_matrix(),
            params.damping_matrix(),
            params.stiffness_matrix(),
        );
        let m_inv = Matrix4::from_diagonal(&m.diagonal().map(|x| 1.0 / x));
        let mut h = Observation::zeros();
        // ü_s + e θ̈_s: the body's rows of M⁻¹ (−C u̇ − K u); the profile's
        // force acts on the axles only.
        let e = kalman.sensor_offset;
        for j in 0..4 {
            h[(0, j)] = -k[(0, j)] / params.m_s - e * k[(1, j)] / params.i_s;
            h[(0, 4 + j)] = -c[(0, j)] / params.m_s - e * c[(1, j)] / params.i_s;
        }
        h[(1, 5)] = 1.0;
        // Each sensor reads its bias on top (0 while the biases are off).
        h[(0, 10)] = 1.0;
        h[(1, 11)] = 1.0;
        let r = Matrix2::from_diagonal(&Vector2::new(
            kalman.noise_acc.powi(2),
            kalman.noise_pitch_rate.powi(2),
        ));
        Ok(Self {
            params,
            kalman,
            newmark: car.newmark(),
            m,
            m_inv,
            c,
            k,
            h,
            r,
            transition: None,
        })
    }

    /// Acceleration from the equation of motion.
    pub(crate) fn acceleration(
        &self,
        u: &Vector4<f64>,
        v: &Vector4<f64>,
        y: &Vector2<f64>,
    ) -> Vector4<f64> {
        let f = self.params.interaction_force(y[0], y[1]);
        self.m_inv * (f - self.c * v - self.k * u)
    }

    /// The vehicle state behind a filter state.
    pub(super) fn vehicle(&self, x: &State) -> VehicleState {
        let u = x.fixed_rows::<4>(0).into_owned();
        let v = x.fixed_rows::<4>(4).into_owned();
        let y = x.fixed_rows::<2>(8).into_owned();
        VehicleState {
            a: self.acceleration(&u, &v, &y),
            u,
            v,
        }
    }

    /// The transition of step size `dt`, built by stepping unit states
    /// through the Newmark increment form (the step is linear).
    pub(super) fn transition(&mut self, dt: f64) -> Result<Transition, KalmanError> {
        if let Some(t) = self.transition.filter(|t| t.dt == dt) {
            return Ok(t);
        }
        let consts = self.newmark.constants(dt)?;
        let k_eff = self.k + consts.a0 * self.m + consts.a1 * self.c;
        let k_eff_inv = k_eff
            .cholesky()
            .map(|ch| ch.inverse())
            .ok_or(NewmarkError::Step(dt))?;
        let step = |x: &State, w: &Vector2<f64>| -> State {
            let u = x.fixed_rows::<4>(0).into_owned();
            let v = x.fixed_rows::<4>(4).into_owned();
            let y = x.fixed_rows::<2>(8).into_owned();
            let a = self.acceleration(&u, &v, &y);
            let y_new = y + w;
            let inertia = v.zip_map(&a, |v, a| consts.inertia_increment_history(v, a));
            let damping = v.zip_map(&a, |v, a| consts.damping_increment_history(v, a));
            let f = self.params.interaction_force(y_new[0], y_new[1]);
            let du = k_eff_inv * (f - self.k * u + self.m * inertia + self.c * damping);
            let v_new = du.zip_zip_map(&v, &a, |du, v, a| {
                consts.velocity_from_displacement(du, 0.0, v, a)
            });
            let mut next = State::zeros();
            next.fixed_rows_mut::<4>(0).copy_from(&(u + du));
            next.fixed_rows_mut::<4>(4).copy_from(&v_new);
            next.fixed_rows_mut::<2>(8).copy_from(&y_new);
            // The biases stay (their walk is process noise).
            next[10] = x[10];
            next[11] = x[11];
            next
        };
        let mut a = Cov::zeros();
        for j in 0..STATE_SIZE {
            a.set_column(j, &step(&State::ith(j, 1.0), &Vector2::zeros()));
        }
        let mut b = Input::zeros();
        for j in 0..2 {
            b.set_column(j, &step(&State::zeros(), &Vector2::ith(j, 1.0)));
        }
        let t = Transition { dt, a, b };
        self.transition = Some(t);
        Ok(t)
    }

    /// The biases' random-walk variance over a step of `dt`.
    pub(super) fn bias_walk(&self, dt: f64) -> (f64, f64) {
        let b = &self.kalman.bias;
        (b.acc_walk.powi(2) * dt, b.pitch_rate_walk.powi(2) * dt)
    }

    /// The prior: static equilibrium on the initial profile (plus the
    /// entry's deviation from it, see [`Start`], at `speed`, m/s), the
    /// biases independent of it with mean 0.
    pub(super) fn prior(
        &self,
        y_start: (f64, f64),
        speed: f64,
    ) -> Result<(State, Cov), KalmanError> {
        let car = HalfCar::new(self.params, self.newmark.gamma())?;
        let s = car.static_state(y_start.0, y_start.1)?;
        let mut x = State::zeros();
        x.fixed_rows_mut::<4>(0).copy_from(&s.u);
        x[8] = y_start.0;
        x[9] = y_start.1;
        // x = S y with S = {K⁻¹ T; 0; I}: the prior covariance is σ² S Sᵀ.
        let mut s_map = Input::zeros();
        s_map
            .fixed_view_mut::<4, 2>(0, 0)
            .copy_from(&car.static_influence());
        s_map[(8, 0)] = 1.0;
        s_map[(9, 1)] = 1.0;
        let mut p = s_map * s_map.transpose() * self.kalman.initial_std.powi(2);
        match self.kalman.start {
            Start::Rest | Start::Detect => {}
            Start::Moving => {
                for (i, sd) in MOVING_ENTRY_STD.iter().enumerate() {
                    p[(i, i)] += sd * sd;
                }
            }
            Start::Stationary => {
                let sigma = stationary_deviation(
                    &self.params,
                    self.kalman.increment_variance_per_metre(),
                    speed,
                )?;
                let mut block = p.fixed_view_mut::<8, 8>(0, 0);
                block += sigma;
            }
        }
        p[(10, 10)] = self.kalman.bias.acc_std.powi(2);
        p[(11, 11)] = self.kalman.bias.pitch_rate_std.powi(2);
        Ok((x, p))
    }
}
