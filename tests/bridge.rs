//! The bridge against the analytical solutions of a beam: static
//! deflection, natural frequencies of one span and of two continuous
//! spans, and a constant force crossing a simply supported span (the
//! series solution of Frýba, damped and undamped).

use driveby_core::track::bridge::{Bridge, BridgeParams};
use measured::{record, sci};

const EI: f64 = 2.55e10;
const MASS: f64 = 12_500.0;

fn span(l: f64, damping: [f64; 2]) -> BridgeParams {
    BridgeParams {
        start: 10.0,
        spans: [l, 0.0, 0.0, 0.0],
        ei: EI,
        mass: MASS,
        damping,
        ..BridgeParams::default()
    }
}

#[test]
fn static_midspan_deflection_is_p_l3_over_48_ei() {
    let l: f64 = 20.0;
    let mut b = Bridge::new(span(l, [0.0, 0.0]), 0.5).unwrap();
    let p = 1.0e5;
    let mid = 10.0 + l / 2.0;
    b.rest_under(&[mid], &[p]).unwrap();
    let exact = -p * l.powi(3) / (48.0 * EI);
    let rel = (b.deflection_at(mid) / exact - 1.0).abs();
    eprintln!(
        "static midspan: {:.6e} m, P L^3/(48 EI) {exact:.6e} m, {rel:.1e} relative",
        b.deflection_at(mid)
    );
    record("bridge_static", sci(rel, 1));
    // Hermite elements are exact at the nodes for point loads; what is left
    // is the round-off of the modal decomposition, ε times the condition
    // number (ω_max / ω_1)² of the stiffness.
    let w = b.omegas();
    let condition = (w[w.len() - 1] / w[0]).powi(2);
    eprintln!(
        "condition {condition:.2e}: {:.1} ulps of it",
        rel / (f64::EPSILON * condition)
    );
    assert!(rel < 16.0 * f64::EPSILON * condition, "{rel:e}");
    // On the approach and the exit the ground is rigid.
    assert_eq!(b.deflection_at(5.0), 0.0);
    assert_eq!(b.deflection_at(35.0), 0.0);
}

#[test]
fn support_reactions_are_the_beams_statics() {
    let l: f64 = 20.0;
    let p = 1.0e5;
    // (bridge, load position, the reactions by statics).
    let one = span(l, [0.0, 0.0]);
    let two = BridgeParams {
        spans: [l, l, 0.0, 0.0],
        ..one
    };
    let cases = [
        (one, 10.0 + l / 4.0, vec![0.75 * p, 0.25 * p]),
        // A load right on a support goes into it.
        (one, 10.0, vec![p, 0.0]),
        // Two equal continuous spans, the load at the first one's middle:
        // 13/32, 22/32 and -3/32 of it (the far end holds the deck down).
        (
            two,
            10.0 + l / 2.0,
            [13.0, 22.0, -3.0].iter().map(|r| r / 32.0 * p).collect(),
        ),
    ];
    let mut worst: f64 = 0.0;
    let mut bar: f64 = 0.0;
    for (params, x, exact) in cases {
        let mut b = Bridge::new(params, 0.5).unwrap();
        b.prepare(None, &[x]).unwrap();
        let r = b.pending_reactions(&[p]).unwrap();
        b.commit(&[p]).unwrap();
        assert_eq!(r.len(), exact.len());
        let w = b.omegas();
        bar = bar.max(16.0 * f64::EPSILON * (w[w.len() - 1] / w[0]).powi(2));
        for (got, want) in r.iter().zip(&exact) {
            eprintln!("load at {x} m: reaction {got:.6} N, statics {want:.6} N");
            worst = worst.max((got - want).abs() / p);
        }
    }
    record("bridge_reactions", sci(worst, 1));
    // The same round-off as the static deflection's.
    assert!(worst < bar, "{worst:e} against {bar:e}");
}

#[test]
fn natural_frequencies_of_one_and_two_spans() {
    let l: f64 = 20.0;
    let root = (EI / MASS).sqrt();
    let one = Bridge::new(span(l, [0.0, 0.0]), 0.5).unwrap();
    let mut worst: f64 = 0.0;
    for n in 1..=5 {
        let exact = (n as f64 * std::f64::consts::PI / l).powi(2) * root;
        let rel = (one.omegas()[n - 1] / exact - 1.0).abs();
        eprintln!(
            "one span, mode {n}: {:.6} Hz, exact {:.6} Hz",
            one.omegas()[n - 1] / std::f64::consts::TAU,
            exact / std::f64::consts::TAU
        );
        worst = worst.max(rel);
    }
    // Two equal continuous spans: the antisymmetric mode is a simply
    // supported span's, the symmetric one a propped cantilever's
    // (λ L = 3.926602).
    let two = Bridge::new(
        BridgeParams {
            spans: [l, l, 0.0, 0.0],
            ..span(l, [0.0, 0.0])
        },
        0.5,
    )
    .unwrap();
    let exact2 = [std::f64::consts::PI / l, 3.926_602_312_047_919 / l].map(|k| k * k * root);
    for (n, e) in exact2.iter().enumerate() {
        let rel = (two.omegas()[n] / e - 1.0).abs();
        eprintln!(
            "two spans, mode {}: {:.6} Hz, exact {:.6} Hz",
            n + 1,
            two.omegas()[n] / std::f64::consts::TAU,
            e / std::f64::consts::TAU
        );
        worst = worst.max(rel);
    }
    record("bridge_frequencies", sci(worst, 1));
    eprintln!("worst frequency error {worst:.1e}");
    // Measured 1.6e-5 (mode 5; 40 elements a span, the error falls as h⁴).
    assert!(worst < 3.5e-5, "{worst:e}");
}

/// The free response of q'' + 2 z w q' + w² q = 0 from (q0, v0), after s.
fn free(w: f64, z: f64, (q0, v0): (f64, f64), s: f64) -> (f64, f64) {
    if z < 1.0 {
        let wd = w * (1.0 - z * z).sqrt();
        let e = (-z * w * s).exp();
        let (c, si) = ((wd * s).cos(), (wd * s).sin());
        let b = (v0 + z * w * q0) / wd;
        let q = e * (q0 * c + b * si);
        let v = e * (-z * w * (q0 * c + b * si) + wd * (-q0 * si + b * c));
        (q, v)
    } else {
        // Overdamped (the Rayleigh ratio of the high modes passes 1).
        let root = w * (z * z - 1.0).sqrt();
        let (r1, r2) = (-z * w + root, -z * w - root);
        let c1 = (v0 - r2 * q0) / (r1 - r2);
        let c2 = q0 - c1;
        (
            c1 * (r1 * s).exp() + c2 * (r2 * s).exp(),
            c1 * r1 * (r1 * s).exp() + c2 * r2 * (r2 * s).exp(),
        )
    }
}

/// q'' + 2 z w q' + w² q = a sin(big t) from rest: q and q' at t.
fn forced(w: f64, z: f64, a: f64, big: f64, t: f64) -> (f64, f64) {
    let den = (w * w - big * big).powi(2) + (2.0 * z * w * big).powi(2);
    if den <= 1e-24 * w.powi(4) {
        // Undamped resonance: q = a / (2 w²) (sin w t − w t cos w t).
        let q = a / (2.0 * w * w) * ((w * t).sin() - w * t * (w * t).cos());
        let v = a / 2.0 * t * (w * t).sin();
        return (q, v);
    }
    let qp = |t: f64| {
        a * ((w * w - big * big) * (big * t).sin() - 2.0 * z * w * big * (big * t).cos()) / den
    };
    let vp = |t: f64| {
        a * big * ((w * w - big * big) * (big * t).cos() + 2.0 * z * w * big * (big * t).sin())
            / den
    };
    // The homogeneous part cancels the particular one's start.
    let (qh, vh) = free(w, z, (-qp(0.0), -vp(0.0)), t);
    (qp(t) + qh, vp(t) + vh)
}

/// Frýba's series for a constant force `p` crossing a simply supported
/// span at `v` (modes with Rayleigh damping through ζ_1, ζ_2 at the exact
/// ω_1, ω_2): the midspan deflection at time t from the force's entry.
fn fryba_midspan(l: f64, v: f64, p: f64, zeta: [f64; 2], t: f64) -> f64 {
    let root = (EI / MASS).sqrt();
    let omega = |n: usize| (n as f64 * std::f64::consts::PI / l).powi(2) * root;
    let (w1, w2) = (omega(1), omega(2));
    let d = w2 * w2 - w1 * w1;
    let alpha = 2.0 * w1 * w2 * (zeta[0] * w2 - zeta[1] * w1) / d;
    let beta = 2.0 * (zeta[1] * w2 - zeta[0] * w1) / d;
    // Mass-normalised modes sqrt(2 / (m L)) sin(n π x / L).
    let norm = (2.0 / (MASS * l)).sqrt();
    let crossing = l / v;
    (1..=60)
        .map(|n| {
            let w = omega(n);
            let z = alpha / (2.0 * w) + beta * w / 2.0;
            let big = n as f64 * std::f64::consts::PI * v / l;
            // A downward force is the modal force −p φ_n(v t).
            let a = -p * norm;
            let q = if t <= crossing {
                forced(w, z, a, big, t).0
            } else {
                free(w, z, forced(w, z, a, big, crossing), t - crossing).0
            };
            norm * (n as f64 * std::f64::consts::PI / 2.0).sin() * q
        })
        .sum()
}

/// The bridge's midspan deflection under a force `p` crossing at `v`,
/// stepped at `dt` from its entry to `after` s past its exit; and the
/// series' at the same times.
fn crossing(l: f64, v: f64, p: f64, zeta: [f64; 2], dt: f64, after: f64) -> (Vec<f64>, Vec<f64>) {
    let params = span(l, zeta);
    let mut b = Bridge::new(params, 0.5).unwrap();
    let mid = params.start + l / 2.0;
    let steps = ((l / v + after) / dt).round() as usize;
    let (mut ours, mut series) = (Vec::new(), Vec::new());
    for k in 1..=steps {
        let t = k as f64 * dt;
        let x = params.start + v * t;
        b.step(dt, &[x], &[p]).unwrap();
        ours.push(b.deflection_at(mid));
        series.push(fryba_midspan(l, v, p, zeta, t));
    }
    (ours, series)
}

#[test]
fn a_force_crossing_a_span_follows_frybas_series() {
    let (l, p): (f64, f64) = (20.0, 1.0e5);
    let static_mid = p * l.powi(3) / (48.0 * EI);
    for (zeta, v, name) in [
        ([0.0, 0.0], 20.0, "undamped_20"),
        ([0.02, 0.02], 20.0, "damped_20"),
        ([0.0, 0.0], 60.0, "undamped_60"),
    ] {
        let (ours, series) = crossing(l, v, p, zeta, 2.5e-4, 0.5);
        let peak = series.iter().fold(0.0f64, |m, w| m.max(w.abs()));
        let diff = ours
            .iter()
            .zip(&series)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let rel = diff / peak;
        eprintln!(
            "crossing at {v} m/s, zeta {zeta:?}: peak {:.4e} m (DAF {:.4}), max difference {:.2e} of the peak",
            peak,
            peak / static_mid,
            rel
        );
        record(
            &format!("bridge_fryba_{name}"),
            format!("{:.3} %", 100.0 * rel),
        );
        // Measured 1.5e-4, 1.0e-5 and 2.8e-4 of the peak: Newmark's period
        // error (ω Δt)² / 12 on the first mode, which damping forgets.
        let bar = match name {
            "damped_20" => 2.5e-5,
            "undamped_20" => 3e-4,
            _ => 6e-4,
        };
        assert!(rel < bar, "{name}: {rel:e}");
    }
}

#[test]
fn the_dynamic_amplification_at_the_critical_speed() {
    // v_cr = ω_1 L / π: the force's first harmonic at the first frequency.
    let l: f64 = 20.0;
    let p = 1.0e5;
    let omega1 = (std::f64::consts::PI / l).powi(2) * (EI / MASS).sqrt();
    let v = omega1 * l / std::f64::consts::PI;
    let (ours, series) = crossing(l, v, p, [0.0, 0.0], 2.5e-5, 0.0);
    let static_mid = p * l.powi(3) / (48.0 * EI);
    let amp = |w: &[f64]| w.iter().fold(0.0f64, |m, x| m.max(x.abs())) / static_mid;
    let (a_ours, a_series) = (amp(&ours), amp(&series));
    let rel = (a_ours / a_series - 1.0).abs();
    eprintln!("critical speed {v:.1} m/s: DAF {a_ours:.5} (series {a_series:.5}), {rel:.1e} apart");
    record("bridge_daf", format!("{a_ours:.3} (series {a_series:.3})"));
    // Measured 2.2e-7 at Δt = 25 µs.
    assert!(rel < 5e-7, "{rel:e}");
    // The series' own value for one undamped crossing at α = 1.
    assert!((1.4..1.8).contains(&a_series), "{a_series}");
}

/// A sprung mass (1 DOF: `m` on a spring `k`, no damper) crossing the span
/// at `v`, integrated independently: the span's first `modes` analytical
/// modes and the mass as one first-order system, RK4 at `dt`. Returns the
/// mass's acceleration at every `every`-th step.
fn sprung_mass_reference(
    l: f64,
    v: f64,
    (m, k): (f64, f64),
    x0: f64,
    modes: usize,
    (dt, steps, every): (f64, usize, usize),
) -> Vec<f64> {
    const G: f64 = 9.81;
    let root = (EI / MASS).sqrt();
    let norm = (2.0 / (MASS * l)).sqrt();
    let omega: Vec<f64> = (1..=modes)
        .map(|n| (n as f64 * std::f64::consts::PI / l).powi(2) * root)
        .collect();
    let shape = |n: usize, x: f64| {
        if (0.0..=l).contains(&x) {
            norm * ((n + 1) as f64 * std::f64::consts::PI * x / l).sin()
        } else {
            0.0
        }
    };
    // y = [q (modes), q' (modes), z, z'] with z from the static equilibrium.
    let rhs = |t: f64, y: &[f64]| -> (Vec<f64>, f64) {
        let x = x0 + v * t;
        let wc: f64 = (0..modes).map(|n| shape(n, x) * y[n]).sum();
        let z = y[2 * modes];
        let force = m * G - k * (z - wc);
        let mut d = vec![0.0; y.len()];
        for n in 0..modes {
            d[n] = y[modes + n];
            d[modes + n] = -omega[n] * omega[n] * y[n] - force * shape(n, x);
        }
        d[2 * modes] = y[2 * modes + 1];
        let acc = -k * (z - wc) / m;
        d[2 * modes + 1] = acc;
        (d, acc)
    };
    let mut y = vec![0.0; 2 * modes + 2];
    let mut out = Vec::new();
    for s in 0..steps {
        let t = s as f64 * dt;
        let (k1, _) = rhs(t, &y);
        let y2: Vec<f64> = y.iter().zip(&k1).map(|(a, b)| a + 0.5 * dt * b).collect();
        let (k2, _) = rhs(t + 0.5 * dt, &y2);
        let y3: Vec<f64> = y.iter().zip(&k2).map(|(a, b)| a + 0.5 * dt * b).collect();
        let (k3, _) = rhs(t + 0.5 * dt, &y3);
        let y4: Vec<f64> = y.iter().zip(&k3).map(|(a, b)| a + dt * b).collect();
        let (k4, _) = rhs(t + dt, &y4);
        for i in 0..y.len() {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if (s + 1) % every == 0 {
            out.push(rhs(t + dt, &y).1);
        }
    }
    out
}

#[test]
fn a_sprung_mass_crossing_matches_the_coupled_modal_solution() {
    // 5 t on a 2.5 Hz spring at 20 m/s, from 10 m before the span to 10 m
    // past it, over an undamped span (the hardest case for the coupling).
    let (l, v): (f64, f64) = (20.0, 20.0);
    let m = 5000.0;
    let k = m * (std::f64::consts::TAU * 2.5).powi(2);
    let g = 9.81;
    let params = BridgeParams {
        start: 10.0,
        ..span(l, [0.0, 0.0])
    };
    let mut b = Bridge::new(params, 0.5).unwrap();
    let nm = driveby_core::Newmark::new(0.5).unwrap();
    let dt = 2.5e-4;
    let steps = ((l + 20.0) / v / dt).round() as usize;
    // The mass: z from its static equilibrium on rigid ground.
    let (mut z, mut zd, mut zdd) = (0.0, 0.0, 0.0);
    let mut ours = Vec::new();
    for s in 1..=steps {
        let x = v * s as f64 * dt;
        let c = nm.constants(dt).unwrap();
        b.prepare(Some(dt), &[x]).unwrap();
        let (z0, h) = {
            let (z0, h) = b.free_deflection_and_compliance().unwrap();
            (z0[0], h[0])
        };
        // The mass's step is affine in the contact's deflection w:
        // z = a + bw, so its force on the bridge mg − k (z − w) is too,
        // and w = z0 − h F closes the step exactly.
        let k_eff = k + c.a0 * m;
        let a = m * (c.a0 * z + c.a2 * zd + c.a3 * zdd) / k_eff;
        let bw = k / k_eff;
        let w = (z0 - h * (m * g - k * a)) / (1.0 + h * k * (1.0 - bw));
        let f = m * g - k * (a + bw * w - w);
        b.commit(&[f]).unwrap();
        let z_new = a + bw * w;
        let du = z_new - z;
        c.advance(du, &mut z, &mut zd, &mut zdd);
        ours.push(zdd);
    }
    let reference =
        sprung_mass_reference(l, v, (m, k), -params.start, 40, (dt / 10.0, steps * 10, 10));
    let peak = reference.iter().fold(0.0f64, |p, a| p.max(a.abs()));
    let diff = ours
        .iter()
        .zip(&reference)
        .fold(0.0f64, |d, (a, r)| d.max((a - r).abs()));
    eprintln!(
        "sprung mass: peak acceleration {peak:.4e} m/s^2, max difference {:.2e} of it",
        diff / peak
    );
    record(
        "bridge_sprung_mass",
        format!("{:.3} %", 100.0 * diff / peak),
    );
    // Measured 5.8e-4: Newmark at 0.25 ms on the mass and the span.
    assert!(diff / peak < 1.2e-3, "{:e}", diff / peak);
}
