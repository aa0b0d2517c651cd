//! Bad input gives typed errors, never a panic or a NaN.

use driveby_core::estimate::inverse::{DirectInverse, InverseError};
use driveby_core::numerics::invalid::Invalid;
use driveby_core::profile::road::{Profile, ProfileError, RoadSpec};
use driveby_core::track::coupled::{Coupled, CoupledError, CoupledParams};
use driveby_core::track::rail::{Track, TrackError, TrackParams};
use driveby_core::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams};

#[test]
fn bad_vehicle_parameters_are_named() {
    let cases = [
        (
            HalfCarParams {
                m_s: -1.0,
                ..HalfCarParams::ROAD
            },
            "m_s",
        ),
        (
            HalfCarParams {
                i_s: 0.0,
                ..HalfCarParams::ROAD
            },
            "I_s",
        ),
        (
            HalfCarParams {
                k_t2: f64::NAN,
                ..HalfCarParams::ROAD
            },
            "K_t2",
        ),
        (
            HalfCarParams {
                c_s1: -5.0,
                ..HalfCarParams::ROAD
            },
            "C_s1",
        ),
        (
            HalfCarParams {
                d_2: f64::INFINITY,
                ..HalfCarParams::ROAD
            },
            "D_2",
        ),
    ];
    for (p, expected) in cases {
        match HalfCar::new(p, 0.5) {
            Err(HalfCarError::Parameter(Invalid { name, .. })) => assert_eq!(name, expected),
            other => panic!("{expected}: {other:?}"),
        }
    }
    // Zero damping is allowed.
    assert!(HalfCar::new(
        HalfCarParams {
            c_s1: 0.0,
            ..HalfCarParams::ROAD
        },
        0.5
    )
    .is_ok());
}

#[test]
fn non_finite_samples_are_refused_and_lose_nothing() {
    let mut car = HalfCar::new(HalfCarParams::ROAD, 0.5).unwrap();
    car.step(1e-3, 1e-3, 0.0).unwrap();
    let before = *car.state();
    assert!(matches!(
        car.step(1e-3, f64::NAN, 0.0),
        Err(HalfCarError::Input { name: "y_1", .. })
    ));
    assert!(matches!(
        car.step(-1e-3, 0.0, 0.0),
        Err(HalfCarError::Newmark(_))
    ));
    assert_eq!(*car.state(), before);

    let mut inv = DirectInverse::new(HalfCarParams::ROAD, 0.5, 0.0, 0.0).unwrap();
    assert!(matches!(
        inv.step(1e-3, 0.0, f64::INFINITY),
        Err(InverseError::Sample {
            name: "pitch_rate",
            ..
        })
    ));
    let e = inv.step(1e-3, 0.1, 0.0).unwrap();
    assert!(e.y_1.is_finite() && e.y_2.is_finite());
    // Found by fuzzing: finite samples that overflow the estimate.
    let before = *inv.state();
    assert!(matches!(
        inv.step(1e-3, 1e300, 1e300),
        Err(InverseError::Overflow { .. })
    ));
    assert_eq!(*inv.state(), before);
}

#[test]
fn bad_track_parameters_and_loads_are_named() {
    let d = TrackParams::default();
    let cases = [
        (TrackParams { ei: 0.0, ..d }, "EI"),
        (
            TrackParams {
                k_support: -1.0,
                ..d
            },
            "k_support",
        ),
        (
            TrackParams {
                damage_loss: 1.0,
                ..d
            },
            "damage_loss",
        ),
        (
            TrackParams {
                damage_loss: 0.5,
                damage_end: 150.0,
                ..d
            },
            "damage_end",
        ),
        (
            TrackParams {
                damage_loss: 0.5,
                damage_start: 66.0,
                ..d
            },
            "damage_end",
        ),
        (
            TrackParams {
                sleeper_spacing: 200.0,
                ..d
            },
            "sleeper_spacing",
        ),
    ];
    for (p, expected) in cases {
        match Track::new(p, 0.5) {
            Err(TrackError::Parameter(Invalid { name, .. })) => assert_eq!(name, expected),
            other => panic!("{expected}: {other:?}"),
        }
    }
    let mut track = Track::new(d, 0.5).unwrap();
    assert!(matches!(
        track.prepare(Some(1e-3), &[141.0]),
        Err(TrackError::OffRail { .. })
    ));
    assert!(matches!(track.commit(&[1.0]), Err(TrackError::NotPrepared)));
    track.prepare(Some(1e-3), &[10.0, 2.0]).unwrap();
    assert!(matches!(
        track.deflections(&[1.0]),
        Err(TrackError::LoadCount {
            expected: 2,
            got: 1
        })
    ));
    assert!(matches!(
        track.commit(&[1.0, f64::NAN]),
        Err(TrackError::Input { .. })
    ));
    track.commit(&[1e4, 1e4]).unwrap();
    assert!(matches!(
        track.commit(&[1e4, 1e4]),
        Err(TrackError::NotPrepared)
    ));
}

#[test]
fn a_wheel_leaving_the_rail_stops_the_coupled_run_cleanly() {
    let mut sim = Coupled::new(CoupledParams {
        x_start: 139.9,
        ..CoupledParams::default()
    })
    .unwrap();
    let before = *sim.sample();
    assert!(matches!(
        sim.step(0.01),
        Err(CoupledError::Track(TrackError::OffRail { .. }))
    ));
    assert_eq!(*sim.sample(), before);
}

#[test]
fn bad_profile_files_give_line_numbers() {
    assert!(matches!(
        Profile::from_csv_str("x,y\n0,0\n1,abc\n"),
        Err(ProfileError::NotNumeric { line: 3, .. })
    ));
    assert!(matches!(
        Profile::from_csv_str("0,0\n1,0.1\n1,0.2\n"),
        Err(ProfileError::NotIncreasing { line: 3, .. })
    ));
    assert!(matches!(
        Profile::from_csv_str("x,y\n0,0\n"),
        Err(ProfileError::TooShort(1))
    ));
    assert!(matches!(
        Profile::from_csv_str(""),
        Err(ProfileError::TooShort(0))
    ));
    assert!(matches!(
        Profile::from_csv_file(std::path::Path::new("/nonexistent/profile.csv")),
        Err(ProfileError::Io { .. })
    ));
    let p = Profile::from_csv_str("# measured\nx;y\n0;0\n2;0.004\n3;0.001\n").unwrap();
    assert!((p.elevation(1.0).unwrap() - 0.002).abs() < 1e-15);
    assert!((p.elevation(2.5).unwrap() - 0.0025).abs() < 1e-15);
    assert!(matches!(
        p.elevation(3.5),
        Err(ProfileError::OutOfRange { .. })
    ));
    assert!(matches!(
        p.elevation(f64::NAN),
        Err(ProfileError::OutOfRange { .. })
    ));
}

#[test]
fn bad_road_parameters_are_named() {
    let d = RoadSpec::default();
    for (spec, expected) in [
        (RoadSpec { gd_n0: -1.0, ..d }, "Gd_n0"),
        (RoadSpec { n_max: 0.001, ..d }, "n_max"),
        (RoadSpec { n_max: 100.0, ..d }, "n_max"),
        (
            RoadSpec {
                smoothing_length: f64::NAN,
                ..d
            },
            "smoothing_length",
        ),
        (RoadSpec { length: 0.0, ..d }, "length"),
    ] {
        match spec.generate() {
            Err(ProfileError::Parameter(Invalid { name, .. })) => assert_eq!(name, expected),
            other => panic!("{expected}: {other:?}"),
        }
    }
}
