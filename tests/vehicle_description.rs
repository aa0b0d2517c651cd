//! The vehicle description (`src/vehicle/description.rs`): the half-car
//! preset is the paper's half-car to round-off; the Manchester coach's
//! modes on rigid rails are those of an independent closed form; an
//! ill-posed vehicle is one clear error naming what is missing.

use driveby_core::vehicle::description::{
    coach_contact, hertz_contact, Description, DescriptionError, COACH_WHEEL_LOAD,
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
