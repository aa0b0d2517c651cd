//! The rail's own geometry in the monolithic vehicle–track solver: the
//! wheels ride geometry plus deflection, and the paper's inverse recovers
//! that loaded profile.

use driveby_core::estimate::inverse::DirectInverse;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::Profile;
use driveby_core::track::coupled::{Coupled, CoupledParams, CoupledSample};
use driveby_core::vehicle::halfcar::HalfCarParams;
use measured::{record, sci};

/// Front axle from 20 m to 110 m at 20 m/s, 1 ms steps, on the default 140 m rail.
fn run(geometry: Option<Profile>) -> Vec<CoupledSample> {
    let mut sim = Coupled::with_geometry(CoupledParams::default(), geometry).unwrap();
    let mut out = vec![*sim.sample()];
    for _ in 0..4500 {
        out.push(sim.step(1e-3).unwrap());
    }
    out
}

fn class(class: u8) -> Profile {
    GeometrySpec {
        class,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap()
}

#[test]
fn the_inverse_recovers_geometry_plus_deflection() {
    let run = run(Some(class(6)));
    let s0 = run[0].profile();
    let mut inv = DirectInverse::new(HalfCarParams::TRACK, 0.5, s0[0], s0[1]).unwrap();
    let (mut err, mut r_max): (f64, f64) = (0.0, 0.0);
    for s in &run[1..] {
        let e = inv
            .step(1e-3, s.vehicle.acc_s(), s.vehicle.pitch_rate())
            .unwrap();
        let y = s.profile();
        err = err.max((e.y_1 - y[0]).abs()).max((e.y_2 - y[1]).abs());
        r_max = r_max.max(s.r[0].abs());
    }
    eprintln!(
        "FRA class 6 geometry (max {r_max:.2e} m): inverse vs geometry + deflection {err:.2e} m"
    );
    record("geometry_inverse", sci(err, 2));
    // Measured 4.3e-10 m: round-off, which in the inverse (roots at -1)
    // grows with the profile's content, as on the road case (2.5e-9 m);
    // on the flat rail, whose loaded profile is nearly constant, 1.3e-13 m.
    assert!(err < 1e-9, "{err:e}");
    assert!(r_max > 1e-3, "{r_max}");
}

#[test]
fn a_flat_geometry_is_the_flat_rail_to_the_bit() {
    let flat = run(None);
    let zero = Profile::new(vec![0.0, 140.0], vec![0.0, 0.0]).unwrap();
    assert_eq!(run(Some(zero)), flat);
    // And a rough one changes the deflection, not only the profile: the
    // wheel loads vary as the car rides it.
    let rough = run(Some(class(4)));
    let dw = rough
        .iter()
        .zip(&flat)
        .map(|(a, b)| (a.w[0] - b.w[0]).abs())
        .fold(0.0, f64::max);
    eprintln!("class 4 geometry: deflection differs from the flat rail's by up to {dw:.2e} m");
    // Measured 6.5e-5 m.
    record("geometry_deflection_change", sci(dw, 2));
    assert!(dw > 3e-5 && dw < 1.3e-4, "{dw:e}");
}
