//! `driveby road | track | damage | field | bridge | all`: the paper's
//! cases, run through the FMUs, the field case and the bridge case.

use clap::Args;
use driveby::cases::{self, DamageReport, TrackReport};
use driveby::cosim::{Options, Run};
use driveby::estimation::EstimationReport;
use driveby::field::{field, FieldOptions};
use driveby::Error;
use driveby_core::assess::damage::Zone;

use super::args::{BridgeArgs, CosimArgs, DamageArgs, FieldArgs, OutputArgs, RoadArgs, TrackArgs};

/// The healthy track run the damage case compares with.
type HealthyRun = (TrackReport, Run);

/// `driveby road`.
#[derive(Args, Debug, Clone)]
pub struct RoadCase {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// `driveby track`.
#[derive(Args, Debug, Clone)]
pub struct TrackCase {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    track: TrackArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// `driveby damage`.
#[derive(Args, Debug, Clone)]
pub struct DamageCase {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    track: TrackArgs,
    #[command(flatten)]
    damage: DamageArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// `driveby field`.
#[derive(Args, Debug, Clone)]
pub struct FieldCase {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    field: FieldArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// `driveby bridge`.
#[derive(Args, Debug, Clone)]
pub struct BridgeCase {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    bridge: BridgeArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// `driveby all` (and `driveby` alone).
#[derive(Args, Debug, Clone)]
pub struct AllCases {
    #[command(flatten)]
    cosim: CosimArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    track: TrackArgs,
    #[command(flatten)]
    damage: DamageArgs,
    #[command(flatten)]
    field: FieldArgs,
    #[command(flatten)]
    bridge: BridgeArgs,
    #[command(flatten)]
    output: OutputArgs,
}

impl RoadCase {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(Some(&self.road), !self.output.quiet)?;
        timed(&self.output, || {
            road(&o, &self.cosim, &self.road, &self.output)
        })
    }
}

impl TrackCase {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(None, !self.output.quiet)?;
        timed(&self.output, || {
            track(&o, &self.track, &self.output).map(drop)
        })
    }
}

impl DamageCase {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(None, !self.output.quiet)?;
        timed(&self.output, || {
            damage(&o, &self.track, &self.damage, None, &self.output)
        })
    }
}

impl FieldCase {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(Some(&self.road), !self.output.quiet)?;
        timed(&self.output, || {
            field_case(&o, &self.cosim, &self.road, &self.field, &self.output)
        })
    }
}

impl BridgeCase {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(Some(&self.road), !self.output.quiet)?;
        timed(&self.output, || {
            bridge(&o, &self.cosim, &self.road, &self.bridge, &self.output)
        })
    }
}

impl AllCases {
    pub fn run(&self) -> Result<(), Error> {
        let o = self.cosim.options(Some(&self.road), !self.output.quiet)?;
        timed(&self.output, || {
            road(&o, &self.cosim, &self.road, &self.output)?;
            let healthy = track(&o, &self.track, &self.output)?;
            damage(&o, &self.track, &self.damage, Some(healthy), &self.output)?;
            field_case(&o, &self.cosim, &self.road, &self.field, &self.output)?;
            bridge(&o, &self.cosim, &self.road, &self.bridge, &self.output)?;
            // The coach's damage case last, at the run's speed and damage zone.
            let t = driveby::train::TrainOptions {
                speed: self.cosim.speed,
                damage: (
                    self.damage.damage_start,
                    self.damage.damage_end,
                    self.damage.damage_loss,
                ),
                seed: self.cosim.seed.max(1),
                fmu_dir: Some(self.cosim.fmu_dir.clone()),
                ..driveby::train::TrainOptions::default()
            };
            let r = driveby::train::train(&t, &self.output.out)?;
            self.output.say(super::train::summary(&r, &self.output.out));
            Ok(())
        })
    }
}

/// Runs `cases` and says how long they took.
fn timed(output: &OutputArgs, cases: impl FnOnce() -> Result<(), Error>) -> Result<(), Error> {
    let start = std::time::Instant::now();
    cases()?;
    output.say(format!(
        "done in {:.2} s; files in {}",
        start.elapsed().as_secs_f64(),
        output.out.display()
    ));
    Ok(())
}

fn road(o: &Options, cosim: &CosimArgs, road: &RoadArgs, output: &OutputArgs) -> Result<(), Error> {
    let out = &output.out;
    let r = cases::road(o, &cosim.road(road), out)?;
    output.say(format!(
        "road:   {}; max error {:.2e} / {:.2e} m over {} steps ({:.0} steps/s) -> {}",
        band_text(&r.estimation),
        r.run.max_profile_error_m[0],
        r.run.max_profile_error_m[1],
        r.run.steps,
        r.run.steps_per_second,
        out.join("road.png").display()
    ));
    Ok(())
}

/// The healthy track case; its run serves the damage case's healthy pass.
fn track(o: &Options, track: &TrackArgs, output: &OutputArgs) -> Result<HealthyRun, Error> {
    let out = &output.out;
    let (r, run) = cases::track(o, &track.options(None), out)?;
    output.say(format!(
        "track:  {} -> {}",
        track_text(&r),
        out.join("track.png").display()
    ));
    Ok((r, run))
}

fn damage(
    o: &Options,
    track: &TrackArgs,
    damage: &DamageArgs,
    healthy: Option<HealthyRun>,
    output: &OutputArgs,
) -> Result<(), Error> {
    let out = &output.out;
    let d = cases::damage(o, &track.options(Some(damage)), out, healthy)?;
    output.say(format!(
        "damage: {} -> {}",
        damage_text(&d),
        out.join("damage.png").display()
    ));
    Ok(())
}

fn field_case(
    o: &Options,
    cosim: &CosimArgs,
    road: &RoadArgs,
    f: &FieldArgs,
    output: &OutputArgs,
) -> Result<(), Error> {
    let options = FieldOptions {
        truth_substeps: f.truth_substeps,
        bias: (f.bias_acc, f.bias_pitch_rate),
        bias_prior: f.bias_prior.prior(),
        grid: f.grid,
    };
    let r = field(o, &cosim.road(road), &options, &output.out)?;
    let methods: Vec<String> = r
        .methods
        .iter()
        .map(|m| format!("{} {:.3} %", m.method, m.band_error_percent))
        .collect();
    output.say(format!(
        "field:  truth at {} substeps, {:.1}-{:.1} m/s, 1-30 m band error: {} -> {}",
        f.truth_substeps,
        r.speed_min_max.0,
        r.speed_min_max.1,
        methods.join("; "),
        output.out.join("field.png").display()
    ));
    Ok(())
}

fn bridge(
    o: &Options,
    cosim: &CosimArgs,
    road: &RoadArgs,
    b: &BridgeArgs,
    output: &OutputArgs,
) -> Result<(), Error> {
    let class_a = cosim.road(road);
    let r = driveby::bridge::bridge(
        o,
        &b.options(class_a.clone())?,
        &class_a,
        b.passes,
        &output.out,
    )?;
    let p = &r.pass;
    output.say(format!(
        "bridge: first frequency {:.3} Hz; on the deck max error {:.2e} / {:.2e} m of a {:.2e} m \
         deflection; vs the core's ride {:.2e} / {:.2e} m -> {}",
        r.first_frequency_hz,
        p.max_error_on_bridge_m[0],
        p.max_error_on_bridge_m[1],
        p.max_deflection_m,
        p.monolithic_distance_m[0],
        p.monolithic_distance_m[1],
        output.out.join("bridge.png").display()
    ));
    let hz = |f: Option<f64>, e: Option<f64>| match (f, e) {
        (Some(f), Some(e)) => format!("{f:.2} Hz ({e:+.1} %)"),
        _ => "no peak".into(),
    };
    for f in &r.frequency {
        output.say(format!(
            "  {:>4.0} m/s, {:<11}: from the profile {}, from the body {}",
            f.speed,
            f.road,
            hz(f.from_profile_hz, f.from_profile_error_percent),
            hz(f.from_body_hz, f.from_body_error_percent)
        ));
    }
    for d in &r.damage {
        output.say(format!(
            "  EI -{:.0} % over {:.1}-{:.1} m: true peak {:.1} um at {:.1} m; found {:.1} um at {:.1} m \
             (two healthy passes differ by {:.2} um): {}",
            d.zone.2 * 100.0,
            d.zone.0,
            d.zone.1,
            d.true_peak_m * 1e6,
            d.true_at_m,
            d.found_peak_m * 1e6,
            d.found_at_m,
            r.repeatability_m * 1e6,
            if d.found { "found" } else { "not found" }
        ));
    }
    Ok(())
}

fn zone_text(z: &Option<Zone>) -> String {
    match z {
        Some(z) => format!("{:.2}-{:.2} m, peak {:.3} mm", z.start, z.end, z.peak * 1e3),
        None => "none found".into(),
    }
}

fn band_text(e: &EstimationReport) -> String {
    let mut s = format!(
        "1-30 m band error {:.2e} / {:.2e} m ({:.3} / {:.3} % of the band RMS {:.2e} / {:.2e} m)",
        e.band_error_m[0],
        e.band_error_m[1],
        e.band_error_percent[0],
        e.band_error_percent[1],
        e.band_rms_m[0],
        e.band_rms_m[1]
    );
    if let Some(l) = e.fixed_lag_vs_offline_percent {
        s += &format!("; FMU fixed lag vs offline {:.2} / {:.2} %", l[0], l[1]);
    }
    if let Some(u) = e.per_axle_band_error_percent {
        s += &format!(
            "; one profile under both axles (per axle: {:.2} / {:.2} %)",
            u[0], u[1]
        );
    }
    s
}

fn track_text(r: &TrackReport) -> String {
    format!(
        "{}; max error {:.2e} / {:.2e} m; {} coupling: {:.2} passes per point (max {}); \
         vs monolithic {:.2e} / {:.2e} m; {:.0} steps/s",
        band_text(&r.estimation),
        r.run.max_profile_error_m[0],
        r.run.max_profile_error_m[1],
        serde_json::to_value(r.coupling.mode)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default(),
        r.coupling.mean_passes,
        r.coupling.max_passes,
        r.monolithic_distance_m[0],
        r.monolithic_distance_m[1],
        r.run.steps_per_second
    )
}

fn damage_text(d: &DamageReport) -> String {
    format!(
        "true zone {:.2}-{:.2} m ({:.0} % loss)\n  from the difference: axle 1 {}; axle 2 {}; both axles (box fit) {}\n  single pass:         axle 1 {}; axle 2 {}; both axles (box fit) {}",
        d.true_zone.0,
        d.true_zone.1,
        d.true_zone.2 * 100.0,
        zone_text(&d.zone_from_difference[0]),
        zone_text(&d.zone_from_difference[1]),
        zone_text(&d.zone_from_difference_both_axles),
        zone_text(&d.zone_single_pass[0]),
        zone_text(&d.zone_single_pass[1]),
        zone_text(&d.zone_single_pass_both_axles),
    )
}
