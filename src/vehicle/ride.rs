//! A described vehicle's pass over a surface from a finer truth: the
//! forward model ([`Vehicle`]) stepped `substeps` times a sensor period,
//! its sensors read once a period. What the described smoother is tested
//! on, and what `driveby`'s coach passes are made of: the estimator's step
//! is the period, so its own discretisation is part of what it is scored
//! on.

use crate::profile::road::Profile;
use crate::vehicle::description::{Description, Vehicle, VehicleError};

/// A pass: the leading wheel's position and each sensor's reading, a
/// sensor period apart from the first sample (at rest in equilibrium).
#[derive(Debug, Clone, PartialEq)]
pub struct DescribedRide {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// The leading wheel's position, m.
    pub x_lead: Vec<f64>,
    /// Its speed, m/s.
    pub speed: Vec<f64>,
    /// Each sensor's readings, in the description's order.
    pub readings: Vec<Vec<f64>>,
}

/// Rides `description` over `surface` from the leading wheel at `x0` for
/// `seconds`, at the leading wheel's `speed(t)` m/s (≥ 0), read every `dt`
/// and stepped `substeps` times between (the speed taken at each
/// substep's midpoint). Starts at rest in static equilibrium; every wheel
/// must stay on `surface`.
pub fn ride_over(
    description: &Description,
    surface: &Profile,
    x0: f64,
    seconds: f64,
    dt: f64,
    substeps: usize,
    speed: impl Fn(f64) -> f64,
) -> Result<DescribedRide, VehicleError> {
    let lead = description
        .wheels
        .iter()
        .map(|w| w.x)
        .fold(f64::NEG_INFINITY, f64::max);
    let behind: Vec<f64> = description.wheels.iter().map(|w| lead - w.x).collect();
    let under = |x: f64| -> Vec<f64> {
        behind
            .iter()
            .map(|b| surface.elevation(x - b).unwrap_or(f64::NAN))
            .collect()
    };
    let mut truth = Vehicle::new(description.clone(), 0.5)?;
    truth.rest_on(&under(x0))?;
    let samples = (seconds / dt).round() as usize;
    let h = dt / substeps.max(1) as f64;
    let mut ride = DescribedRide {
        t: vec![0.0],
        x_lead: vec![x0],
        speed: vec![speed(0.0)],
        readings: truth
            .read(truth.state())
            .into_iter()
            .map(|r| vec![r])
            .collect(),
    };
    let (mut x, mut t) = (x0, 0.0);
    for k in 1..=samples {
        for _ in 0..substeps.max(1) {
            x += speed(t + 0.5 * h) * h;
            t += h;
            truth.step(h, &under(x))?;
        }
        let tk = k as f64 * dt;
        ride.t.push(tk);
        ride.x_lead.push(x);
        ride.speed.push(speed(tk));
        for (series, r) in ride.readings.iter_mut().zip(truth.read(truth.state())) {
            series.push(r);
        }
    }
    Ok(ride)
}
