//! The vehicle description (`src/vehicle/description.rs`): the half-car
//! preset is the paper's half-car to round-off; the Manchester coach's
//! modes on rigid rails are those of an independent closed form; an
//! ill-posed vehicle is one clear error naming what is missing.

use driveby_core::vehicle::description::{
    coach_contact, hertz_contact, CoachParams, Description, DescriptionError, COACH_WHEEL_LOAD,
};
use driveby_core::HalfCarParams;
use nalgebra::{DMatrix, Matrix4};

/// Undamped natural frequencies, Hz, ascending, of (M, K).
fn frequencies(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let s = DMatrix::from_diagonal(&m.diagonal().map(|x| 1.0 / x.sqrt()));
    let mut w2: Vec<f64> = (&s * k * &s)
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .copied()
        .collect();
    w2.sort_by(f64::total_cmp);
    w2.iter()
        .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn the_half_car_preset_is_the_papers_half_car() {
    for p in [HalfCarParams::ROAD, HalfCarParams::TRACK] {
        let a = Description::half_car(&p).assemble().unwrap();
        assert_eq!(
            a.dofs,
            [
                "body bounce",
                "body pitch",
                "axle_1 bounce",
                "axle_2 bounce"
            ]
        );
        let dense = |m: Matrix4<f64>| DMatrix::from_iterator(4, 4, m.iter().copied());
        for (ours, paper, name) in [
            (&a.mass, dense(p.mass_matrix()), "M"),
            (&a.damping, dense(p.damping_matrix()), "C"),
            (&a.stiffness, dense(p.stiffness_matrix()), "K"),
        ] {
            // A handful of products and sums an entry: 8 ulps of the
            // matrix's largest entry.
            let bound = 8.0 * f64::EPSILON * max_abs(&paper);
            let diff = max_abs(&(ours - &paper));
            assert!(diff <= bound, "{name}: {diff:e} > {bound:e}");
        }
        // f = {0, 0, K_t1 y_1, K_t2 y_2}.
        let f = &a.wheel_input * nalgebra::DVector::from_vec(vec![0.01, -0.02]);
        let paper = p.interaction_force(0.01, -0.02);
        for i in 0..4 {
            assert!(
                (f[i] - paper[i]).abs() <= 4.0 * f64::EPSILON * p.k_t2 * 0.02,
                "{i}"
            );
        }
        let ours = frequencies(&a.mass, &a.stiffness);
        for (f, g) in ours.iter().zip(p.natural_frequencies()) {
            assert!((f / g - 1.0).abs() < 1e-12, "{f} {g}");
        }
    }
}

/// The closed form of the coach on rigid rails, wheelsets held: the two
/// bogies' pitch (the secondary acts at their centres, the primaries
/// symmetric about it), the body's bounce with both bogies in phase and
/// the body's pitch with them in antiphase, each a 2 × 2 problem.
fn coach_on_rigid_rails() -> Vec<f64> {
    let (m, j, mb, jb) = (32_000.0, 1.97e6, 2615.0, 1476.0);
    let (ks, kp, l, a) = (8.6e5, 2.4e6, 9.5, 1.28);
    let two = |k11: f64, k12: f64, k22: f64, m1: f64, m2: f64| {
        // det(K − λ M) = 0 for λ = ω².
        let (p, q, r) = (m1 * m2, -(k11 * m2 + k22 * m1), k11 * k22 - k12 * k12);
        let d = (q * q - 4.0 * p * r).sqrt();
        [(-q - d) / (2.0 * p), (-q + d) / (2.0 * p)]
    };
    let bounce = two(2.0 * ks, -2.0 * ks, 2.0 * ks + 4.0 * kp, m, 2.0 * mb);
    let pitch = two(
        2.0 * ks * l * l,
        -2.0 * ks * l,
        2.0 * ks + 4.0 * kp,
        j,
        2.0 * mb,
    );
    let bogie_pitch = 2.0 * kp * a * a / jb;
    let mut w2 = [
        bounce[0],
        bounce[1],
        pitch[0],
        pitch[1],
        bogie_pitch,
        bogie_pitch,
    ];
    w2.sort_by(f64::total_cmp);
    w2.iter()
        .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

#[test]
fn the_coach_on_rigid_rails_has_the_closed_forms_modes() {
    let d = Description::coach();
    let a = d.assemble().unwrap();
    assert_eq!(a.dofs.len(), 10);
    assert_eq!(d.wheels.len(), 4);
    let names: Vec<&str> = d.sensors.iter().map(|s| s.name()).collect();
    assert_eq!(
        names,
        [
            "acc_s",
            "pitch_rate",
            "acc_bogie_1",
            "pitch_rate_bogie_1",
            "acc_bogie_2",
            "pitch_rate_bogie_2",
            "acc_axle_1",
            "acc_axle_2",
            "acc_axle_3",
            "acc_axle_4"
        ]
    );
    // Wheelsets held: keep the six body and bogie degrees of freedom.
    let keep: Vec<usize> = (0..a.dofs.len())
        .filter(|&i| !a.dofs[i].starts_with("wheelset"))
        .collect();
    let sub =
        |m: &DMatrix<f64>| DMatrix::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])]);
    let ours = frequencies(&sub(&a.mass), &sub(&a.stiffness));
    let closed = coach_on_rigid_rails();
    eprintln!("coach on rigid rails, Hz: {ours:.4?}");
    for (f, g) in ours.iter().zip(&closed) {
        // Round-off of a 6 × 6 symmetric eigenproblem.
        assert!((f / g - 1.0).abs() < 1e-10, "{f} {g}");
    }
    // Body bounce and pitch near 1 Hz, the bogies' bounce and pitch 7-12 Hz.
    assert!(ours[0] > 0.5 && ours[1] < 1.5, "{ours:?}");
    // On its contact springs each wheelset hops far above the band.
    let all = frequencies(&a.mass, &a.stiffness);
    for f in &all[6..] {
        assert!((150.0..200.0).contains(f), "{all:?}");
    }
}

#[test]
fn the_coachs_contact_is_a_linearised_hertz_contact() {
    // 54.5 kN a wheel; Jenkins' G at R = 0.46 m; k = 3/2 P^(1/3) / G.
    assert!(
        (COACH_WHEEL_LOAD - 54_546.05).abs() < 0.01,
        "{COACH_WHEEL_LOAD}"
    );
    let g = 4.57e-8 * 0.46f64.powf(-0.149);
    let k = 1.5 * COACH_WHEEL_LOAD.powf(1.0 / 3.0) / g;
    assert!((hertz_contact(COACH_WHEEL_LOAD, 0.46) / k - 1.0).abs() < 1e-12);
    // 1.11e9 N/m a wheel, two a wheelset.
    assert!(
        (coach_contact() / 2.2e9 - 1.0).abs() < 0.01,
        "{}",
        coach_contact()
    );
    // The preset's constant (a const cannot take the cube root) is it.
    assert_eq!(CoachParams::MANCHESTER.contact_stiffness, coach_contact());
}

#[test]
fn an_ill_posed_vehicle_is_one_error_naming_what_is_missing() {
    let p = HalfCarParams::ROAD;
    // A body on one suspension pitches freely.
    let mut d = Description::half_car(&p);
    d.suspensions.remove(1);
    d.wheels.remove(1);
    d.bodies.remove(2);
    d.sensors.clear();
    let e = d.assemble().unwrap_err();
    assert_eq!(e, DescriptionError::Mechanism("body".into()), "{e}");
    assert!(
        e.to_string().starts_with("body body can move freely"),
        "{e}"
    );
    // An axle nothing holds.
    let mut d = Description::half_car(&p);
    d.suspensions.remove(1);
    d.wheels.remove(1);
    let e = d.assemble().unwrap_err();
    assert_eq!(e, DescriptionError::Unsupported("axle_2".into()), "{e}");
    // A gyro on an axle.
    let mut d = Description::half_car(&p);
    d.sensors
        .push(driveby_core::vehicle::description::Sensor::RateGyro {
            name: "pitch_rate_axle".into(),
            body: 1,
        });
    assert!(d
        .assemble()
        .unwrap_err()
        .to_string()
        .contains("pitch_rate_axle"));
    // A bad mass, and a suspension to a body that is not there.
    let mut d = Description::coach();
    d.bodies[1].mass = -1.0;
    assert_eq!(
        d.assemble().unwrap_err().to_string(),
        "vehicle bogie_1 mass = -1 is invalid: must be finite and > 0"
    );
    let mut d = Description::coach();
    d.suspensions[0].lower.0 = 42;
    assert!(matches!(
        d.assemble().unwrap_err(),
        DescriptionError::NoSuchBody { index: 42, .. }
    ));
}

/// A class A road (or rail surface) long enough for `length` m of travel
/// plus the vehicle.
fn surface(length: f64) -> driveby_core::profile::road::Profile {
    driveby_core::profile::road::RoadSpec {
        length: length + 40.0,
        ..Default::default()
    }
    .generate()
    .unwrap()
}

#[test]
fn the_half_car_presets_step_is_the_half_cars_step() {
    use driveby_core::vehicle::description::Vehicle;
    use driveby_core::vehicle::halfcar::HalfCar;
    let p = HalfCarParams::ROAD;
    let road = surface(1000.0);
    let mut theirs = HalfCar::new(p, 0.5).unwrap();
    let mut ours = Vehicle::new(Description::half_car(&p), 0.5).unwrap();
    let (dt, v) = (1e-3, 20.0);
    let x0 = p.wheelbase() + 1.0;
    let y = |x: f64| {
        [
            road.elevation(x).unwrap(),
            road.elevation(x - p.wheelbase()).unwrap(),
        ]
    };
    let y0 = y(x0);
    theirs.rest_on(y0[0], y0[1]).unwrap();
    ours.rest_on(&y0).unwrap();
    let (mut worst, mut scale) = ((0.0f64, 0.0f64), (0.0f64, 0.0f64));
    let mut du_max = 0.0f64;
    let n = 50_000; // 1 km
    for k in 1..=n {
        let yk = y(x0 + v * dt * k as f64);
        let before = theirs.state().u;
        let s = theirs.step(dt, yk[0], yk[1]).unwrap();
        du_max = du_max.max((s.u - before).amax());
        let read = ours.read(ours.clone().step(dt, &yk).unwrap());
        ours.step(dt, &yk).unwrap();
        worst.0 = worst.0.max((read[0] - s.acc_s()).abs());
        worst.1 = worst.1.max((read[1] - s.pitch_rate()).abs());
        scale.0 = scale.0.max(s.acc_s().abs());
        scale.1 = scale.1.max(s.pitch_rate().abs());
    }
    eprintln!(
        "half-car preset vs HalfCar over 1 km: acc_s {:.1e} of {:.2e}, pitch_rate {:.1e} of {:.2e}; a0 eps max|du| {:.1e}",
        worst.0, scale.0, worst.1, scale.1, 4e6 * f64::EPSILON * du_max
    );
    // Two inverses of the same K̄ (4 × 4 and dense) give Δu to a few ulps
    // of itself; ü = a0 Δu − a2 u̇ − a3 ü carries that times a0 (4e6 /s²),
    // u̇ times a1: the bound is 64 ulps of those scales (measured 2.1e-13
    // m/s² against a0 ε max|Δu| = 1.7e-13, 4e-16 rad/s), damped by the car,
    // not growing along the kilometre.
    let a0 = 4.0 / (dt * dt);
    let rate_scale = scale.1 + 2.0 / dt * du_max;
    assert!(
        worst.0 <= 64.0 * f64::EPSILON * (scale.0 + a0 * du_max),
        "{worst:?} {du_max:e}"
    );
    assert!(
        worst.1 <= 64.0 * f64::EPSILON * rate_scale,
        "{worst:?} {du_max:e}"
    );
}

/// The coach written out by hand, its degrees of freedom in the
/// description's order (body z, θ; bogie 1 z, θ; wheelsets 1, 2; bogie 2 z,
/// θ; wheelsets 3, 4): M, C, K and the contact input.
fn coach_by_hand() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (ks, cs, kp, cp) = (8.6e5, 4e4, 2.4e6, 8e3);
    let kc = coach_contact();
    let mut m = DMatrix::zeros(10, 10);
    for (i, x) in [
        32_000.0, 1.97e6, 2615.0, 1476.0, 1813.0, 1813.0, 2615.0, 1476.0, 1813.0, 1813.0,
    ]
    .into_iter()
    .enumerate()
    {
        m[(i, i)] = x;
    }
    let (mut c, mut k) = (DMatrix::zeros(10, 10), DMatrix::zeros(10, 10));
    let mut input = DMatrix::zeros(10, 4);
    // A spring s between u_i + p θ_j (upper, θ_j absent: None) and u_l + q θ_m.
    let mut add = |s: f64,
                   d: f64,
                   upper: (usize, Option<(usize, f64)>),
                   lower: (usize, Option<(usize, f64)>)| {
        let mut e = [0.0; 10];
        e[lower.0] += 1.0;
        if let Some((j, q)) = lower.1 {
            e[j] += q;
        }
        e[upper.0] -= 1.0;
        if let Some((j, p)) = upper.1 {
            e[j] -= p;
        }
        for a in 0..10 {
            for b in 0..10 {
                k[(a, b)] += s * e[a] * e[b];
                c[(a, b)] += d * e[a] * e[b];
            }
        }
    };
    for (bogie, lever) in [(2usize, 9.5), (6usize, -9.5)] {
        add(ks, cs, (0, Some((1, lever))), (bogie, None));
        for (wheelset, a) in [(bogie + 2, 1.28), (bogie + 3, -1.28)] {
            add(kp, cp, (bogie, Some((bogie + 1, a))), (wheelset, None));
        }
    }
    for (j, w) in [4usize, 5, 8, 9].into_iter().enumerate() {
        k[(w, w)] += kc;
        input[(w, j)] = kc;
    }
    (m, c, k, input)
}

#[test]
fn the_coachs_forward_model_is_an_independent_monolithic_formulations() {
    use driveby_core::vehicle::description::Vehicle;
    let (m, c, k, input) = coach_by_hand();
    let mut ours = Vehicle::new(Description::coach(), 0.5).unwrap();
    let a = ours.model().clone();
    for (name, mine, theirs) in [
        ("M", &a.mass, &m),
        ("C", &a.damping, &c),
        ("K", &a.stiffness, &k),
        ("K_w", &a.wheel_input, &input),
    ] {
        let d = max_abs(&(mine - theirs));
        assert!(d <= 8.0 * f64::EPSILON * max_abs(theirs), "{name}: {d:e}");
    }
    // 1 km at 30 m/s over a class A surface, by both: the description's
    // increment step, and the textbook total-displacement Newmark (γ = ½,
    // β = ¼) on the hand-written matrices, LU each step.
    let rail = surface(1000.0);
    let offsets = [10.78, 8.22, -8.22, -10.78];
    let x0 = 12.0;
    let y = |x: f64| offsets.map(|o| rail.elevation(x + o).unwrap());
    ours.rest_on(&y(x0)).unwrap();
    let f0 = &input * nalgebra::DVector::from_column_slice(&y(x0));
    let mut u = k.clone().lu().solve(&f0).unwrap();
    let (mut v, mut acc) = (nalgebra::DVector::zeros(10), nalgebra::DVector::zeros(10));
    let (dt, speed) = (1e-3, 30.0);
    let (b, g) = (0.25, 0.5);
    let (a0, a1, a2, a3, a4, a5) = (
        1.0 / (b * dt * dt),
        g / (b * dt),
        1.0 / (b * dt),
        1.0 / (2.0 * b) - 1.0,
        g / b - 1.0,
        dt / 2.0 * (g / b - 2.0),
    );
    let k_eff = &k + &m * a0 + &c * a1;
    let lu = k_eff.lu();
    let n = (1000.0 / speed / dt) as usize;
    let (mut worst, mut scale, mut u_max) = (0.0f64, 0.0f64, 0.0f64);
    for step in 1..=n {
        let yk = y(x0 + speed * dt * step as f64);
        let f = &input * nalgebra::DVector::from_column_slice(&yk)
            + &m * (&u * a0 + &v * a2 + &acc * a3)
            + &c * (&u * a1 + &v * a4 + &acc * a5);
        let u_new = lu.solve(&f).unwrap();
        let acc_new = (&u_new - &u) * a0 - &v * a2 - &acc * a3;
        v = &v + (&acc + &acc_new) * (dt / 2.0);
        acc = acc_new;
        u = u_new;
        let s = ours.step(dt, &yk).unwrap().clone();
        // Every degree of freedom's acceleration: what the accelerometers read.
        worst = worst.max(max_abs(&DMatrix::from_column_slice(
            10,
            1,
            (&s.a - &acc).as_slice(),
        )));
        scale = scale.max(acc.amax());
        u_max = u_max.max(u.amax());
    }
    let cancellation = f64::EPSILON * a0 * u_max;
    eprintln!(
        "coach, 1 km at 30 m/s: accelerations within {worst:.1e} of {scale:.2e} m/s2 ({:.0} x eps a0 max|u|)",
        worst / cancellation
    );
    // The total-displacement form's ü = a0 (u_new − u) − ... cancels u (a
    // static deflection of centimetres) against steps of microns: ε a0
    // max|u| a step; 64 of those.
    assert!(worst <= 64.0 * cancellation, "{worst:e} {cancellation:e}");
}

fn unobservable(e: DescriptionError) -> driveby_core::vehicle::description::Unobservable {
    match e {
        DescriptionError::Unobservable(u) => u,
        other => panic!("{other}"),
    }
}

#[test]
fn a_sensor_set_that_cannot_tell_the_wheels_apart_is_refused_naming_it() {
    let keep =
        |d: &mut Description, names: &[&str]| d.sensors.retain(|s| names.contains(&s.name()));
    // The half-car's two sensors tell its two wheels apart; one does not.
    let p = HalfCarParams::ROAD;
    Description::half_car(&p)
        .check_observes_each_wheel(20.0)
        .unwrap();
    let mut d = Description::half_car(&p);
    keep(&mut d, &["acc_s"]);
    let e = unobservable(d.check_observes_each_wheel(20.0).unwrap_err());
    assert_eq!((e.wheels, e.rank), (2, 1), "{e}");
    // The coach: its body's two sensors cannot give four wheels; with the
    // bogie frames' (the set that works in service) or the axle boxes' they can.
    let mut body = Description::coach();
    keep(&mut body, &["acc_s", "pitch_rate"]);
    let e = unobservable(body.check_observes_each_wheel(30.0).unwrap_err());
    assert_eq!((e.wheels, e.rank), (4, 2), "{e}");
    assert!(
        e.to_string()
            .starts_with("the sensors (acc_s, pitch_rate) cannot tell"),
        "{e}"
    );
    let mut bogies = Description::coach();
    keep(
        &mut bogies,
        &[
            "acc_s",
            "pitch_rate",
            "acc_bogie_1",
            "pitch_rate_bogie_1",
            "acc_bogie_2",
            "pitch_rate_bogie_2",
        ],
    );
    for speed in [20.0, 30.0, 40.0] {
        bogies.check_observes_each_wheel(speed).unwrap();
        Description::coach()
            .check_observes_each_wheel(speed)
            .unwrap();
    }
}

#[test]
fn a_vehicle_file_reads_back_the_description_it_was_written_from() {
    // The coach as a file, and back.
    let coach = Description::coach();
    let text = serde_json::to_string_pretty(&coach).unwrap();
    let back: Description = serde_json::from_str(&text).unwrap();
    assert_eq!(back, coach);
    // A half-car written by hand is the preset's model.
    let p = HalfCarParams::ROAD;
    let file = format!(
        r#"{{
        "bodies": [
            {{"name": "body", "mass": {}, "pitch_inertia": {}, "x": 0.0}},
            {{"name": "axle_1", "mass": {}, "pitch_inertia": 0.0, "x": {}}},
            {{"name": "axle_2", "mass": {}, "pitch_inertia": 0.0, "x": {}}}
        ],
        "suspensions": [
            {{"upper": [0, {}], "lower": [1, {}], "stiffness": {}, "damping": {}}},
            {{"upper": [0, {}], "lower": [2, {}], "stiffness": {}, "damping": {}}}
        ],
        "wheels": [
            {{"body": 1, "x": {}, "stiffness": {}}},
            {{"body": 2, "x": {}, "stiffness": {}}}
        ],
        "sensors": [
            {{"kind": "accelerometer", "name": "acc_s", "body": 0, "x": 0.0}},
            {{"kind": "rate_gyro", "name": "pitch_rate", "body": 0}}
        ]
    }}"#,
        p.m_s,
        p.i_s,
        p.m_u1,
        p.d_1,
        p.m_u2,
        -p.d_2,
        p.d_1,
        p.d_1,
        p.k_s1,
        p.c_s1,
        -p.d_2,
        -p.d_2,
        p.k_s2,
        p.c_s2,
        p.d_1,
        p.k_t1,
        -p.d_2,
        p.k_t2
    );
    let read: Description = serde_json::from_str(&file).unwrap();
    assert_eq!(read, Description::half_car(&p));
    // A misspelt field is refused, naming it.
    let bad = file.replace("\"stiffness\": 400000", "\"stifness\": 400000");
    assert_ne!(bad, file);
    let e = serde_json::from_str::<Description>(&bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stifness"), "{e}");
}

/// The round-off bound of a direct inverse over `steps` samples of a
/// surface of size `scale`: 2²⁰ ε a step (the a0 M terms, 10⁶–10¹⁰ N/m,
/// cancel to the contact's force each step), carried on undamped by γ = ½.
fn round_off(scale: f64, steps: usize) -> f64 {
    (1u64 << 20) as f64 * f64::EPSILON * scale * steps as f64
}

/// The coach's description with only the sensors named.
fn coach_with(sensors: &[&str]) -> Description {
    let mut d = Description::coach();
    d.sensors.retain(|s| sensors.contains(&s.name()));
    d
}

/// The coach's body and bogie sensors (set b of issue 40).
const COACH_BOGIES: [&str; 6] = [
    "acc_s",
    "pitch_rate",
    "acc_bogie_1",
    "acc_bogie_2",
    "pitch_rate_bogie_1",
    "pitch_rate_bogie_2",
];

/// [`COACH_BOGIES`] and the four axle boxes' accelerometers (set c).
fn coach_axles() -> Vec<&'static str> {
    COACH_BOGIES
        .iter()
        .copied()
        .chain(["acc_axle_1", "acc_axle_2", "acc_axle_3", "acc_axle_4"])
        .collect()
}

/// The coach's four wheelsets, m ahead of the body's centre.
const COACH_WHEELS: [f64; 4] = [10.78, 8.22, -8.22, -10.78];

#[test]
fn the_described_inverse_of_the_half_car_is_the_papers() {
    use driveby_core::estimate::described::DescribedInverse;
    use driveby_core::estimate::inverse::estimate_profile;
    use driveby_core::vehicle::description::Vehicle;
    let p = HalfCarParams::ROAD;
    let road = surface(200.0);
    let (dt, v, x0) = (1e-3, 20.0, p.wheelbase() + 1.0);
    let y = |x: f64| {
        [
            road.elevation(x).unwrap(),
            road.elevation(x - p.wheelbase()).unwrap(),
        ]
    };
    let mut car = Vehicle::new(Description::half_car(&p), 0.5).unwrap();
    car.rest_on(&y(x0)).unwrap();
    let n = (200.0 / v / dt) as usize;
    let (mut t, mut acc, mut rate, mut truth) = (vec![0.0], vec![0.0], vec![0.0], vec![y(x0)]);
    for k in 1..=n {
        let yk = y(x0 + v * dt * k as f64);
        let read = car.read(car.clone().step(dt, &yk).unwrap());
        car.step(dt, &yk).unwrap();
        t.push(k as f64 * dt);
        acc.push(read[0]);
        rate.push(read[1]);
        truth.push(yk);
    }
    let papers = estimate_profile(p, 0.5, &t, &acc, &rate, (truth[0][0], truth[0][1])).unwrap();
    let mut ours = DescribedInverse::new(Description::half_car(&p), 0.5, &truth[0], dt).unwrap();
    let (mut apart, mut off, mut theirs_off, mut scale) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 1..=n {
        let yk = ours.step(dt, &[acc[k], rate[k]]).unwrap();
        for w in 0..2 {
            let theirs = if w == 0 { papers[k].0 } else { papers[k].1 };
            apart = apart.max((yk[w] - theirs).abs());
            off = off.max((yk[w] - truth[k][w]).abs());
            theirs_off = theirs_off.max((theirs - truth[k][w]).abs());
            scale = scale.max(truth[k][w].abs());
        }
    }
    eprintln!("the paper's inverse on the same readings: {theirs_off:.1e} m from the truth");
    eprintln!(
        "described inverse of the half-car over 200 m: {apart:.1e} m from the paper's eqs 9-23, {off:.1e} m from the truth (profile up to {scale:.1e} m), condition {:.1e}",
        ours.condition()
    );
    // Both solve the same step (the paper's eliminations; least squares on
    // the stacked equations), exactly but for round-off, which γ = ½'s
    // undamped recursion carries on: measured 9.4e-9 m from the truth over
    // 10 000 samples, within the round-off bound. The paper's inverse is
    // 6.6e-8 m off on these readings (5.7e-8 m from ours): they are the
    // description's forward model's, which differs from the half-car's
    // own by 2e-13 m/s², and its recursion carries that on too (on its own
    // model's readings 2.5e-9 m over 100 m, docs/benchmarks.md).
    assert!(off <= round_off(scale, n), "{off:e}");
    assert!(off <= theirs_off, "{off:e} {theirs_off:e}");
}

#[test]
fn the_described_inverse_gives_each_wheelset_of_the_coach_from_bogie_sensors() {
    use driveby_core::estimate::described::{DescribedInverse, DescribedInverseError};
    use driveby_core::vehicle::description::Vehicle;
    let rail = surface(500.0);
    let (dt, v, x0) = (1e-3, 30.0, 12.0);
    let y = |x: f64| COACH_WHEELS.map(|o| rail.elevation(x + o).unwrap());
    let body = ["acc_s", "pitch_rate"];
    let (bogies, axles) = (COACH_BOGIES, coach_axles());
    // The body's two sensors cannot give four wheels sample by sample.
    match DescribedInverse::new(coach_with(&body), 0.5, &y(x0), dt) {
        Err(e @ DescribedInverseError::Undetermined { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("acc_s, pitch_rate") && text.contains("4 wheels"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
    let n = (500.0 / v / dt) as usize;
    for set in [&bogies[..], &axles[..]] {
        let mut coach = Vehicle::new(coach_with(set), 0.5).unwrap();
        coach.rest_on(&y(x0)).unwrap();
        let mut inverse = DescribedInverse::new(coach_with(set), 0.5, &y(x0), dt).unwrap();
        let (mut off, mut scale) = (0.0f64, 0.0f64);
        for k in 1..=n {
            let yk = y(x0 + v * dt * k as f64);
            let read = coach.read(coach.clone().step(dt, &yk).unwrap());
            coach.step(dt, &yk).unwrap();
            let found = inverse.step(dt, &read).unwrap();
            for w in 0..4 {
                off = off.max((found[w] - yk[w]).abs());
                scale = scale.max(yk[w].abs());
            }
        }
        eprintln!(
            "coach, sensors {set:?}: the surface under each wheelset over 500 m within {off:.1e} m (up to {scale:.1e} m), condition {:.1e}",
            inverse.condition()
        );
        // The forward model's own readings: round-off carried on, as on the
        // half-car (measured 3.5e-11 m with bogie sensors, 2.3e-9 m with
        // axle boxes: their accelerations integrated twice).
        assert!(off <= round_off(scale, n), "{set:?}: {off:e}");
    }
}

#[test]
fn the_described_inverse_of_the_coach_from_a_finer_truth() {
    use driveby_core::estimate::described::DescribedInverse;
    use driveby_core::signal::band::{band_pass, remove_polynomial, rms, BAND};
    use driveby_core::vehicle::description::Vehicle;
    // The truth stepped at 0.1 ms, the sensors read every 1 ms: what the
    // inverse gets wrong is then its own discretisation, not round-off.
    let rail = surface(1000.0);
    let (dt, sub, v, x0) = (1e-3, 10, 30.0, 12.0);
    let y = |x: f64| COACH_WHEELS.map(|o| rail.elevation(x + o).unwrap());
    let (bogies, axles) = (COACH_BOGIES, coach_axles());
    let n = (1000.0 / v / dt) as usize;
    let mut worst_of = Vec::new();
    for set in [&bogies[..], &axles[..]] {
        let mut truth = Vehicle::new(coach_with(set), 0.5).unwrap();
        truth.rest_on(&y(x0)).unwrap();
        let mut inverse = DescribedInverse::new(coach_with(set), 0.5, &y(x0), dt).unwrap();
        let (mut err, mut true_y) = (vec![Vec::new(); 4], vec![Vec::new(); 4]);
        for k in 1..=n {
            for j in 1..=sub {
                let x = x0 + v * dt * ((k - 1) as f64 + j as f64 / sub as f64);
                truth.step(dt / sub as f64, &y(x)).unwrap();
            }
            let read = truth.read(truth.state());
            let found = inverse.step(dt, &read).unwrap();
            let yk = y(x0 + v * dt * k as f64);
            for w in 0..4 {
                err[w].push(found[w] - yk[w]);
                true_y[w].push(yk[w]);
            }
        }
        // The band error of each wheelset, in time at 30 m/s (a sample is
        // 3 cm of line), a cubic removed from the error first.
        let dx = v * dt;
        let band: Vec<f64> = (0..4)
            .map(|w| {
                let e = band_pass(&remove_polynomial(&err[w], 3), dx, BAND.0, BAND.1).unwrap();
                let t = band_pass(&true_y[w], dx, BAND.0, BAND.1).unwrap();
                100.0 * rms(&e) / rms(&t)
            })
            .collect();
        let worst = band.iter().copied().fold(0.0, f64::max);
        eprintln!(
            "coach from a truth stepped 10x finer, sensors {set:?}: band error per wheelset {band:.3?} %"
        );
        worst_of.push(worst);
    }
    // Measured over 1 km: with axle boxes 4.7 / 4.5 / 1.3 / 1.3 % (leading
    // wheelset first); with the bogies' sensors alone 90 / 89 / 11 / 11 %:
    // their step is ill-conditioned (3.7e3, against 9 with axle boxes) and
    // γ = ½ carries the discretisation's error on undamped, so the direct
    // method wants axle boxes (the smoothers are for the rest). Why the
    // leading bogie's wheelsets fare 3–8x worse than the trailing one's is
    // not yet known.
    assert!(worst_of[1] < 9.5, "{worst_of:?}");
}
