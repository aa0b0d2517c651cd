//! What the FMU crates share: the vehicle rows of the HalfCar and
//! ProfileEstimator tables and the checks both make on them, the contact
//! rows of the surface FMUs (Track, Bridge), the units and the terminal
//! kinds.

use std::path::{Path, PathBuf};

use driveby_core::{HalfCarParams, Newmark};
use fmu_export::{UnitDefinition, Values, Variable};

const fn unit(name: &'static str, base: [i32; 4], quantity: &'static str) -> UnitDefinition {
    UnitDefinition {
        name,
        base,
        quantity,
    }
}

/// The units of the FMUs, with their SI base-unit exponents (kg, m,
/// s, rad) and the quantity whose Float64Type carries each one.
pub const UNITS: &[UnitDefinition] = &[
    unit("s", [0, 0, 1, 0], "Time"),
    unit("m", [0, 1, 0, 0], "Length"),
    unit("rad", [0, 0, 0, 1], "Angle"),
    unit("kg", [1, 0, 0, 0], "Mass"),
    unit("N", [1, 1, -2, 0], "Force"),
    unit("m/s", [0, 1, -1, 0], "Velocity"),
    unit("m/s2", [0, 1, -2, 0], "Acceleration"),
    unit("rad/s", [0, 0, -1, 1], "AngularVelocity"),
    unit("N/m", [1, 0, -2, 0], "TranslationalSpringConstant"),
    unit("m/N", [-1, 0, 2, 0], "TranslationalCompliance"),
    unit("N.s/m", [1, 0, -1, 0], "TranslationalDampingConstant"),
    unit("kg.m2", [1, 2, 0, 0], "MomentOfInertia"),
    unit("kg/m", [1, -1, 0, 0], "MassPerLength"),
    unit("N.m2", [1, 3, -2, 0], "BendingStiffness"),
    unit("m3", [0, 3, 0, 0], "DisplacementSpectralDensity"),
    unit("1/m", [0, -1, 0, 0], "SpatialFrequency"),
];

/// A 2×2 matrix declared row by row from value reference `first`
/// (`*_11`, `*_12`, `*_21`, `*_22`): the interface Jacobians. The caller
/// checks the block with [`fmu_export::check_block`].
pub fn matrix(v: &Values, first: u32) -> nalgebra::Matrix2<f64> {
    nalgebra::Matrix2::from_fn(|i, j| v.f64(first + 2 * i as u32 + j as u32))
}

/// What a surface FMU (Track, Bridge) reads at its two wheel contacts, by
/// value reference: the wheels' positions, forces and speed, and the
/// vehicle's published map (`dF_dy_11` … `_22`, `y_ref`), so the contact
/// logic and the list of contact inputs are written once for every surface.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceInputs {
    /// `x_1`, `x_2`.
    pub x: [u32; 2],
    /// `F_1`, `F_2`.
    pub force: [u32; 2],
    /// `speed`.
    pub speed: u32,
    /// `dF_dy_11`, `_12`, `_21`, `_22`: read as one block, so they must
    /// follow each other ([`SurfaceInputs::new`] checks it at compile time).
    pub df_dy: [u32; 4],
    /// `y_1_ref`, `y_2_ref`.
    pub y_ref: [u32; 2],
}

impl SurfaceInputs {
    /// The inputs, the `dF_dy` block checked (in a `const`: at compile time).
    pub const fn new(
        x: [u32; 2],
        force: [u32; 2],
        speed: u32,
        df_dy: [u32; 4],
        y_ref: [u32; 2],
    ) -> Self {
        fmu_export::check_block(&df_dy);
        Self {
            x,
            force,
            speed,
            df_dy,
            y_ref,
        }
    }

    /// Every contact input, in the order the outputs' dependencies list them.
    pub const fn all(&self) -> [u32; 11] {
        let (x, f, d, y) = (self.x, self.force, self.df_dy, self.y_ref);
        [
            x[0], x[1], f[0], f[1], self.speed, d[0], d[1], d[2], d[3], y[0], y[1],
        ]
    }

    /// The load positions at this point: as set, or, while the inputs are
    /// held after a step, moved on at `speed` since they were set.
    pub fn positions(&self, v: &Values, point: &fmu_export::Point) -> [f64; 2] {
        let held = point.dt.is_some() && point.inputs_held();
        let advance = if held {
            v.f64(self.speed) * point.input_age
        } else {
            0.0
        };
        [v.f64(self.x[0]) + advance, v.f64(self.x[1]) + advance]
    }

    /// The loads on the surface whose deflections are `free + jt F`: as
    /// given, or, where the vehicle publishes its map (dF_dy ≠ 0), the
    /// contact state both units solve from what they exchange.
    pub fn forces(
        &self,
        v: &Values,
        free: nalgebra::Vector2<f64>,
        jt: nalgebra::Matrix2<f64>,
    ) -> Result<nalgebra::Vector2<f64>, String> {
        use driveby_core::track::interface::{solve_contact, AffineMap};
        let given = nalgebra::Vector2::new(v.f64(self.force[0]), v.f64(self.force[1]));
        let jh = matrix(v, self.df_dy[0]);
        if jh == nalgebra::Matrix2::zeros() {
            return Ok(given);
        }
        let vehicle = AffineMap {
            value: given,
            slope: jh,
            at: nalgebra::Vector2::new(v.f64(self.y_ref[0]), v.f64(self.y_ref[1])),
        };
        let surface = AffineMap {
            value: free,
            slope: jt,
            at: nalgebra::Vector2::zeros(),
        };
        Ok(solve_contact(&vehicle, &surface)
            .map_err(|e| e.to_string())?
            .1)
    }
}

/// Where a surface FMU's four loads are (`loads = 4`: a coach's
/// wheelsets), by value reference: [`surface_variables!`] writes it as
/// `Var::FOUR_LOADS`, so the contact rules at four loads are written once.
#[derive(Debug, Clone, Copy)]
pub struct FourLoads {
    /// The parameter `loads`.
    pub loads: u32,
    /// `speed`.
    pub speed: u32,
    /// `x_1` … `x_4`.
    pub x: [u32; 4],
    /// `F_1` … `F_4`.
    pub force: [u32; 4],
    /// `y_1_ref` … `y_4_ref`.
    pub y_ref: [u32; 4],
    /// `dF_dy_11` … `dF_dy_44`, row by row.
    pub df_dy: [[u32; 4]; 4],
    /// `w_1` … `w_4`.
    pub w: [u32; 4],
    /// `F_1_ref` … `F_4_ref`.
    pub force_ref: [u32; 4],
    /// `dw_dF_11` … `dw_dF_44`, row by row.
    pub dw_df: [[u32; 4]; 4],
}

impl FourLoads {
    /// Whether the FMU takes four loads, and an error for a `loads` other
    /// than 2 or 4.
    pub fn four(&self, v: &Values) -> Result<bool, String> {
        match v.i32(self.loads) {
            2 => Ok(false),
            4 => Ok(true),
            n => Err(format!(
                "loads = {n} must be 2 (a half-car) or 4 (a coach's wheelsets)"
            )),
        }
    }

    /// The load positions at this point, as [`SurfaceInputs::positions`].
    pub fn positions(&self, v: &Values, point: &fmu_export::Point) -> Vec<f64> {
        let held = point.dt.is_some() && point.inputs_held();
        let advance = if held {
            v.f64(self.speed) * point.input_age
        } else {
            0.0
        };
        self.x.iter().map(|&vr| v.f64(vr) + advance).collect()
    }

    /// The loads on the surface whose surface under them is `free + jt F`,
    /// as [`SurfaceInputs::forces`] at four loads.
    pub fn forces(
        &self,
        v: &Values,
        free: nalgebra::DVector<f64>,
        jt: &nalgebra::DMatrix<f64>,
    ) -> Result<nalgebra::DVector<f64>, String> {
        use driveby_core::track::interface::{solve_contacts, AffineMaps};
        use nalgebra::{DMatrix, DVector};
        let given = DVector::from_iterator(4, self.force.iter().map(|&vr| v.f64(vr)));
        let jh = DMatrix::from_fn(4, 4, |i, j| v.f64(self.df_dy[i][j]));
        if jh.iter().all(|x| *x == 0.0) {
            return Ok(given);
        }
        let vehicle = AffineMaps {
            value: given,
            slope: jh,
            at: DVector::from_iterator(4, self.y_ref.iter().map(|&vr| v.f64(vr))),
        };
        let surface = AffineMaps {
            value: free,
            slope: jt.clone(),
            at: DVector::zeros(4),
        };
        Ok(solve_contacts(&vehicle, &surface)
            .map_err(|e| e.to_string())?
            .1)
    }

    /// Writes the surface under each load, the map and the loads it is for.
    pub fn write(
        &self,
        v: &mut Values,
        w: &[f64],
        jt: &nalgebra::DMatrix<f64>,
        f: &nalgebra::DVector<f64>,
    ) {
        for i in 0..4 {
            v.set_f64(self.w[i], w[i]);
            v.set_f64(self.force_ref[i], f[i]);
            for j in 0..4 {
                v.set_f64(self.dw_df[i][j], jt[(i, j)]);
            }
        }
    }
}

/// The four loads' map of a prepared step from its free deflections `z0`
/// and compliance `h` (row-major 4×4): w(F) = z0 − H F.
pub fn surface_map_four(z0: &[f64], h: &[f64]) -> (nalgebra::DVector<f64>, nalgebra::DMatrix<f64>) {
    (
        nalgebra::DVector::from_column_slice(z0),
        -nalgebra::DMatrix::from_row_slice(4, 4, h),
    )
}

/// `a` then `b`, as one array of `N` (= A + B, checked at compile time):
/// a surface's input lists.
pub const fn concat<const A: usize, const B: usize, const N: usize>(
    a: [u32; A],
    b: [u32; B],
) -> [u32; N] {
    assert!(A + B == N, "concat: N must be A + B");
    let mut out = [0; N];
    let mut i = 0;
    while i < A {
        out[i] = a[i];
        i += 1;
    }
    while i < N {
        out[i] = b[i - A];
        i += 1;
    }
    out
}

/// Positions within a picometre are the same load points: a master's
/// positions and a surface's prediction of them differ in rounding.
pub fn same_points(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| (p - q).abs() <= 1e-12)
}

/// The surface map of a prepared step from its free deflections `z0` and
/// compliance `h` (row-major 2×2, loads down positive): w(F) = z0 − H F,
/// so the slope is −H.
pub fn surface_map(z0: &[f64], h: &[f64]) -> (nalgebra::Vector2<f64>, nalgebra::Matrix2<f64>) {
    (
        nalgebra::Vector2::new(z0[0], z0[1]),
        nalgebra::Matrix2::new(-h[0], -h[1], -h[2], -h[3]),
    )
}

/// The default communication step of the paper's cases, s.
pub const DEFAULT_STEP: f64 = 1e-3;

/// [`fmu_export::variables!`] with the 15 [`VEHICLE`] rows, named as there,
/// in place of `..VEHICLE` after the first variable: the vehicle is declared
/// once for every FMU that carries it.
///
/// ```ignore
/// fmu_shared::vehicle_variables! {
///     pub enum Var { time = Variable::TIME, ..VEHICLE, g = Variable::parameter(..) }
/// }
/// ```
#[macro_export]
macro_rules! vehicle_variables {
    ($(#[$meta:meta])* $vis:vis enum $name:ident {
        $first:ident = $first_decl:expr, ..VEHICLE, $($var:ident = $decl:expr),+ $(,)?
    }) => {
        $crate::fmu_export::variables! {
            $(#[$meta])* $vis enum $name {
                $first = $first_decl,
                m_s = $crate::VEHICLE[0],
                I_s = $crate::VEHICLE[1],
                m_u1 = $crate::VEHICLE[2],
                m_u2 = $crate::VEHICLE[3],
                K_s1 = $crate::VEHICLE[4],
                K_s2 = $crate::VEHICLE[5],
                C_s1 = $crate::VEHICLE[6],
                C_s2 = $crate::VEHICLE[7],
                K_t1 = $crate::VEHICLE[8],
                K_t2 = $crate::VEHICLE[9],
                D_1 = $crate::VEHICLE[10],
                D_2 = $crate::VEHICLE[11],
                speed = $crate::VEHICLE[12],
                x_start = $crate::VEHICLE[13],
                gamma = $crate::VEHICLE[14],
                $($var = $decl),+
            }
        }
    };
}

/// The variable table of a surface FMU (Track, Bridge) with the contact
/// variables every surface declares, written once so that each has the
/// same contact interface: `x_1` … `y_2_ref` (19 rows, in this order) take
/// the place of `..SURFACE(DEPS, W_1, W_2)`, where DEPS are the inputs the
/// outputs depend on and W_1, W_2 the descriptions of `w_1`, `w_2` (what
/// the surface under a load is made of).
#[macro_export]
macro_rules! surface_variables {
    ($(#[$meta:meta])* $vis:vis enum $name:ident {
        $($before:ident = $before_decl:expr,)+
        ..SURFACE($deps:expr, $w_1:expr, $w_2:expr $(,)?),
        $($after:ident = $after_decl:expr,)+
        ..FOUR_LOADS($deps4:expr),
        $($last:ident = $last_decl:expr,)*
    }) => {
        $crate::fmu_export::variables! {
            $(#[$meta])* $vis enum $name {
                $($before = $before_decl,)+
                x_1 = $crate::fmu_export::Variable::input(
                    "x_1", 0.0, "m", "Position of load 1 (axle 1) on the line",
                ),
                x_2 = $crate::fmu_export::Variable::input(
                    "x_2", 0.0, "m", "Position of load 2 (axle 2) on the line",
                ),
                F_1 = $crate::fmu_export::Variable::input("F_1", 0.0, "N", "Load 1, down positive"),
                F_2 = $crate::fmu_export::Variable::input("F_2", 0.0, "N", "Load 2, down positive"),
                w_1 = $crate::fmu_export::Variable::output("w_1", "m", $w_1, $deps),
                w_2 = $crate::fmu_export::Variable::output("w_2", "m", $w_2, $deps),
                dw_dF_11 = $crate::fmu_export::Variable::output(
                    "dw_dF_11", "m/N", "dw_1/dF_1 of the pending step", $deps,
                ),
                dw_dF_12 = $crate::fmu_export::Variable::output(
                    "dw_dF_12", "m/N", "dw_1/dF_2 of the pending step", $deps,
                ),
                dw_dF_21 = $crate::fmu_export::Variable::output(
                    "dw_dF_21", "m/N", "dw_2/dF_1 of the pending step", $deps,
                ),
                dw_dF_22 = $crate::fmu_export::Variable::output(
                    "dw_dF_22", "m/N", "dw_2/dF_2 of the pending step", $deps,
                ),
                F_1_ref = $crate::fmu_export::Variable::output(
                    "F_1_ref",
                    "N",
                    "Load 1 that w_1, w_2 are for (the held one after a step): \
                     w(F) = w + dw_dF (F - F_ref)",
                    $deps,
                ),
                F_2_ref = $crate::fmu_export::Variable::output(
                    "F_2_ref", "N", "Load 2 that w_1, w_2 are for", $deps,
                ),
                speed = $crate::fmu_export::Variable::input(
                    "speed",
                    0.0,
                    "m/s",
                    "Speed of the loads along the line: while the inputs are held after a \
                     step, the positions are predicted to have moved on at it (0: held \
                     where they were)",
                ),
                dF_dy_11 = $crate::fmu_export::Variable::input(
                    "dF_dy_11",
                    0.0,
                    "N/m",
                    "Vehicle's dF_1/dy_1 (from its dF_dy_11; 0 when unconnected: F taken as it is)",
                ),
                dF_dy_12 = $crate::fmu_export::Variable::input(
                    "dF_dy_12", 0.0, "N/m", "Vehicle's dF_1/dy_2",
                ),
                dF_dy_21 = $crate::fmu_export::Variable::input(
                    "dF_dy_21", 0.0, "N/m", "Vehicle's dF_2/dy_1",
                ),
                dF_dy_22 = $crate::fmu_export::Variable::input(
                    "dF_dy_22", 0.0, "N/m", "Vehicle's dF_2/dy_2",
                ),
                y_1_ref = $crate::fmu_export::Variable::input(
                    "y_1_ref",
                    0.0,
                    "m",
                    "Vehicle's y_1_ref: its forces are F + dF_dy (y - y_ref)",
                ),
                y_2_ref = $crate::fmu_export::Variable::input(
                    "y_2_ref", 0.0, "m", "Vehicle's y_2_ref",
                ),
                $($after = $after_decl,)+
                loads = $crate::fmu_export::Variable::parameter(
                    "loads",
                    0.0,
                    None,
                    "How many loads: 2 (a half-car: x_1, x_2) or 4 (a coach's wheelsets: \
                     x_1 .. x_4, the one-exchange map 4x4)",
                )
                .with_start($crate::fmu_export::Kind::Int32, $crate::fmu_export::Start::I32(2)),
                x_3 = $crate::fmu_export::Variable::input("x_3", 0.0, "m", "Position of load 3 (loads = 4)"),
                x_4 = $crate::fmu_export::Variable::input("x_4", 0.0, "m", "Position of load 4 (loads = 4)"),
                F_3 = $crate::fmu_export::Variable::input("F_3", 0.0, "N", "Load 3, down positive (loads = 4)"),
                F_4 = $crate::fmu_export::Variable::input("F_4", 0.0, "N", "Load 4, down positive (loads = 4)"),
                w_3 = $crate::fmu_export::Variable::output("w_3", "m", "Surface under load 3, as w_1 (loads = 4; 0 otherwise)", $deps4),
                w_4 = $crate::fmu_export::Variable::output("w_4", "m", "Surface under load 4, as w_1 (loads = 4; 0 otherwise)", $deps4),
                dw_dF_13 = $crate::fmu_export::Variable::output("dw_dF_13", "m/N", "dw_1/dF_3 of the pending step (loads = 4)", $deps4),
                dw_dF_14 = $crate::fmu_export::Variable::output("dw_dF_14", "m/N", "dw_1/dF_4 of the pending step (loads = 4)", $deps4),
                dw_dF_23 = $crate::fmu_export::Variable::output("dw_dF_23", "m/N", "dw_2/dF_3 of the pending step (loads = 4)", $deps4),
                dw_dF_24 = $crate::fmu_export::Variable::output("dw_dF_24", "m/N", "dw_2/dF_4 of the pending step (loads = 4)", $deps4),
                dw_dF_31 = $crate::fmu_export::Variable::output("dw_dF_31", "m/N", "dw_3/dF_1 of the pending step (loads = 4)", $deps4),
                dw_dF_32 = $crate::fmu_export::Variable::output("dw_dF_32", "m/N", "dw_3/dF_2 of the pending step (loads = 4)", $deps4),
                dw_dF_33 = $crate::fmu_export::Variable::output("dw_dF_33", "m/N", "dw_3/dF_3 of the pending step (loads = 4)", $deps4),
                dw_dF_34 = $crate::fmu_export::Variable::output("dw_dF_34", "m/N", "dw_3/dF_4 of the pending step (loads = 4)", $deps4),
                dw_dF_41 = $crate::fmu_export::Variable::output("dw_dF_41", "m/N", "dw_4/dF_1 of the pending step (loads = 4)", $deps4),
                dw_dF_42 = $crate::fmu_export::Variable::output("dw_dF_42", "m/N", "dw_4/dF_2 of the pending step (loads = 4)", $deps4),
                dw_dF_43 = $crate::fmu_export::Variable::output("dw_dF_43", "m/N", "dw_4/dF_3 of the pending step (loads = 4)", $deps4),
                dw_dF_44 = $crate::fmu_export::Variable::output("dw_dF_44", "m/N", "dw_4/dF_4 of the pending step (loads = 4)", $deps4),
                F_3_ref = $crate::fmu_export::Variable::output("F_3_ref", "N", "Load 3 that w_1 .. w_4 are for (loads = 4)", $deps4),
                F_4_ref = $crate::fmu_export::Variable::output("F_4_ref", "N", "Load 4 that w_1 .. w_4 are for (loads = 4)", $deps4),
                dF_dy_13 = $crate::fmu_export::Variable::input("dF_dy_13", 0.0, "N/m", "Vehicle's dF_1/dy_3 (loads = 4)"),
                dF_dy_14 = $crate::fmu_export::Variable::input("dF_dy_14", 0.0, "N/m", "Vehicle's dF_1/dy_4 (loads = 4)"),
                dF_dy_23 = $crate::fmu_export::Variable::input("dF_dy_23", 0.0, "N/m", "Vehicle's dF_2/dy_3 (loads = 4)"),
                dF_dy_24 = $crate::fmu_export::Variable::input("dF_dy_24", 0.0, "N/m", "Vehicle's dF_2/dy_4 (loads = 4)"),
                dF_dy_31 = $crate::fmu_export::Variable::input("dF_dy_31", 0.0, "N/m", "Vehicle's dF_3/dy_1 (loads = 4)"),
                dF_dy_32 = $crate::fmu_export::Variable::input("dF_dy_32", 0.0, "N/m", "Vehicle's dF_3/dy_2 (loads = 4)"),
                dF_dy_33 = $crate::fmu_export::Variable::input("dF_dy_33", 0.0, "N/m", "Vehicle's dF_3/dy_3 (loads = 4)"),
                dF_dy_34 = $crate::fmu_export::Variable::input("dF_dy_34", 0.0, "N/m", "Vehicle's dF_3/dy_4 (loads = 4)"),
                dF_dy_41 = $crate::fmu_export::Variable::input("dF_dy_41", 0.0, "N/m", "Vehicle's dF_4/dy_1 (loads = 4)"),
                dF_dy_42 = $crate::fmu_export::Variable::input("dF_dy_42", 0.0, "N/m", "Vehicle's dF_4/dy_2 (loads = 4)"),
                dF_dy_43 = $crate::fmu_export::Variable::input("dF_dy_43", 0.0, "N/m", "Vehicle's dF_4/dy_3 (loads = 4)"),
                dF_dy_44 = $crate::fmu_export::Variable::input("dF_dy_44", 0.0, "N/m", "Vehicle's dF_4/dy_4 (loads = 4)"),
                y_3_ref = $crate::fmu_export::Variable::input("y_3_ref", 0.0, "m", "Vehicle's y_3_ref (loads = 4)"),
                y_4_ref = $crate::fmu_export::Variable::input("y_4_ref", 0.0, "m", "Vehicle's y_4_ref (loads = 4)"),
                $($last = $last_decl,)*
            }
        }

        impl $name {
            /// The inputs of loads 3 and 4 and their map (the outputs'
            /// dependencies list them with loads 1 and 2's).
            pub const FOUR_LOAD_INPUTS: [u32; 18] = [
                $name::x_3.vr(),
                $name::x_4.vr(),
                $name::F_3.vr(),
                $name::F_4.vr(),
                $name::dF_dy_13.vr(),
                $name::dF_dy_14.vr(),
                $name::dF_dy_23.vr(),
                $name::dF_dy_24.vr(),
                $name::dF_dy_31.vr(),
                $name::dF_dy_32.vr(),
                $name::dF_dy_33.vr(),
                $name::dF_dy_34.vr(),
                $name::dF_dy_41.vr(),
                $name::dF_dy_42.vr(),
                $name::dF_dy_43.vr(),
                $name::dF_dy_44.vr(),
                $name::y_3_ref.vr(),
                $name::y_4_ref.vr(),
            ];

            /// Where the four loads' values are, for [`$crate::FourLoads`].
            pub const FOUR_LOADS: $crate::FourLoads = $crate::FourLoads {
                loads: $name::loads.vr(),
                speed: $name::speed.vr(),
                x: [$name::x_1.vr(), $name::x_2.vr(), $name::x_3.vr(), $name::x_4.vr()],
                force: [$name::F_1.vr(), $name::F_2.vr(), $name::F_3.vr(), $name::F_4.vr()],
                y_ref: [$name::y_1_ref.vr(), $name::y_2_ref.vr(), $name::y_3_ref.vr(), $name::y_4_ref.vr()],
                df_dy: [
                    [$name::dF_dy_11.vr(), $name::dF_dy_12.vr(), $name::dF_dy_13.vr(), $name::dF_dy_14.vr()],
                    [$name::dF_dy_21.vr(), $name::dF_dy_22.vr(), $name::dF_dy_23.vr(), $name::dF_dy_24.vr()],
                    [$name::dF_dy_31.vr(), $name::dF_dy_32.vr(), $name::dF_dy_33.vr(), $name::dF_dy_34.vr()],
                    [$name::dF_dy_41.vr(), $name::dF_dy_42.vr(), $name::dF_dy_43.vr(), $name::dF_dy_44.vr()],
                ],
                w: [$name::w_1.vr(), $name::w_2.vr(), $name::w_3.vr(), $name::w_4.vr()],
                force_ref: [$name::F_1_ref.vr(), $name::F_2_ref.vr(), $name::F_3_ref.vr(), $name::F_4_ref.vr()],
                dw_df: [
                    [$name::dw_dF_11.vr(), $name::dw_dF_12.vr(), $name::dw_dF_13.vr(), $name::dw_dF_14.vr()],
                    [$name::dw_dF_21.vr(), $name::dw_dF_22.vr(), $name::dw_dF_23.vr(), $name::dw_dF_24.vr()],
                    [$name::dw_dF_31.vr(), $name::dw_dF_32.vr(), $name::dw_dF_33.vr(), $name::dw_dF_34.vr()],
                    [$name::dw_dF_41.vr(), $name::dw_dF_42.vr(), $name::dw_dF_43.vr(), $name::dw_dF_44.vr()],
                ],
            };
        }
    };
}

#[doc(hidden)]
pub use fmu_export;

/// The 12 Table 1 parameters, starting at the track column, in the order of
/// [`HalfCarParams::named`]; then `speed`, `x_start`, `gamma`.
pub const VEHICLE: [Variable; 15] = {
    let p = HalfCarParams::TRACK;
    [
        Variable::parameter("m_s", p.m_s, Some("kg"), "Body (sprung) mass"),
        Variable::parameter("I_s", p.i_s, Some("kg.m2"), "Pitch moment of inertia"),
        Variable::parameter("m_u1", p.m_u1, Some("kg"), "Axle mass, axle 1 (leading)"),
        Variable::parameter("m_u2", p.m_u2, Some("kg"), "Axle mass, axle 2"),
        Variable::parameter("K_s1", p.k_s1, Some("N/m"), "Suspension stiffness, axle 1"),
        Variable::parameter("K_s2", p.k_s2, Some("N/m"), "Suspension stiffness, axle 2"),
        Variable::parameter("C_s1", p.c_s1, Some("N.s/m"), "Suspension damping, axle 1"),
        Variable::parameter("C_s2", p.c_s2, Some("N.s/m"), "Suspension damping, axle 2"),
        Variable::parameter("K_t1", p.k_t1, Some("N/m"), "Tyre stiffness, axle 1"),
        Variable::parameter("K_t2", p.k_t2, Some("N/m"), "Tyre stiffness, axle 2"),
        Variable::parameter(
            "D_1",
            p.d_1,
            Some("m"),
            "Axle 1 ahead of the centre of gravity",
        ),
        Variable::parameter(
            "D_2",
            p.d_2,
            Some("m"),
            "Axle 2 behind the centre of gravity",
        ),
        Variable::input(
            "speed",
            20.0,
            "m/s",
            "Vehicle speed along the line, linear over each step (positions are its exact \
             integral); set once before initialisation, a constant speed",
        ),
        Variable::parameter(
            "x_start",
            0.0,
            Some("m"),
            "Position of axle 1 at the start time",
        ),
        Variable::parameter(
            "gamma",
            0.5,
            None,
            "Newmark gamma (beta = (0.5 + gamma)^2 / 4)",
        ),
    ]
};

/// The vehicle block read from `values`, its first row at value reference `first`.
#[derive(Debug, Clone, Copy)]
pub struct Vehicle {
    /// Table 1.
    pub params: HalfCarParams,
    /// m/s.
    pub speed: f64,
    /// m.
    pub x_start: f64,
    /// Newmark γ.
    pub gamma: f64,
}

impl Vehicle {
    /// Reads and checks the block [`vehicle_variables!`] declares from
    /// `first`, each row found by its name in [`VEHICLE`] (so reordering
    /// the rows cannot send a value to another parameter).
    pub fn read(values: &Values, first: u32) -> Result<Self, String> {
        let at = |name: &str| -> Result<f64, String> {
            let row = VEHICLE
                .iter()
                .position(|v| v.name == name)
                .ok_or_else(|| format!("the vehicle block has no row {name}"))?;
            Ok(values.f64(first + row as u32))
        };
        let mut table = [0.0; 12];
        for (value, (name, _)) in table.iter_mut().zip(HalfCarParams::TRACK.named()) {
            *value = at(name)?;
        }
        let params = HalfCarParams::from_array(table);
        params.validate().map_err(|e| e.to_string())?;
        let gamma = at("gamma")?;
        Newmark::new(gamma).map_err(|e| e.to_string())?;
        Ok(Self {
            params,
            speed: at("speed")?,
            x_start: at("x_start")?,
            gamma,
        })
    }

    /// Where the vehicle is at the start.
    pub fn start(&self) -> Travel {
        Travel {
            excess: 0.0,
            speed: self.speed,
        }
    }

    /// Axle positions `elapsed` seconds after the start, having come
    /// `travel`; axle 1 leads.
    pub fn positions(&self, travel: &Travel, elapsed: f64) -> [f64; 2] {
        let x1 = self.x_start + self.speed * elapsed + travel.excess;
        [x1, x1 - self.params.wheelbase()]
    }
}

/// How far the vehicle has come, as the distance beyond what the start
/// speed would have covered, and the speed at a communication point. The
/// position is the exact integral of a speed that is linear over each
/// step; at a constant speed the excess stays exactly 0, so positions are
/// x_start + speed · elapsed to the last bit, as the monolithic references
/// compute them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Travel {
    /// Distance beyond start speed × elapsed time, m.
    pub excess: f64,
    /// Speed, m/s.
    pub speed: f64,
}

impl Travel {
    /// The point after a step of `dt` (None: the start, where it stays)
    /// that ends at `speed`, for a vehicle that started at `start_speed`.
    pub fn step(&self, dt: Option<f64>, speed: f64, start_speed: f64) -> Result<Travel, String> {
        if !speed.is_finite() {
            return Err(format!("speed = {speed} must be finite"));
        }
        let excess = match dt {
            None => self.excess,
            Some(h) => self.excess + h * (0.5 * (self.speed + speed) - start_speed),
        };
        Ok(Travel { excess, speed })
    }

    /// As numbers, for the serialized state.
    pub fn to_array(&self) -> [f64; 2] {
        [self.excess, self.speed]
    }

    /// From [`Self::to_array`]'s numbers, if finite.
    pub fn from_slice(s: &[f64]) -> Option<Travel> {
        match s {
            [x, v] if x.is_finite() && v.is_finite() => Some(Travel {
                excess: *x,
                speed: *v,
            }),
            _ => None,
        }
    }
}

/// Where a data file named by a String parameter is: a relative name is
/// looked up in the working directory, then in the FMU's resources folder
/// (so a file shipped inside the FMU is found by its name alone).
pub fn locate(file: &str, resources: Option<&Path>) -> PathBuf {
    let p = PathBuf::from(file);
    if p.is_absolute() || p.exists() {
        return p;
    }
    match resources {
        Some(r) if r.join(&p).exists() => r.join(p),
        _ => p,
    }
}

/// The terminal kinds the FMUs share (terminalsAndIcons.xml): a tool that
/// connects terminals of one kind by member name couples a vehicle to a
/// track or road, or the estimator to the vehicle, in one step.
/// A terminal of this FMU's variables: `terminal!("contact_1", CONTACT,
/// "what it is", { position: Var::x_1, force: Var::F_1 })`, each member
/// named once, as its peers name it, and bound to the variable's value
/// reference.
#[macro_export]
macro_rules! terminal {
    ($name:literal, $kind:ident, $description:expr, { $($member:ident: $var:expr),+ $(,)? }) => {
        $crate::fmu_export::Terminal {
            name: $name,
            kind: $crate::terminal::$kind,
            description: $description,
            members: &[$($crate::fmu_export::TerminalMember {
                member: stringify!($member),
                vr: $var.vr(),
            }),+],
        }
    };
}

/// The terminal kinds the FMUs share.
pub mod terminal {
    /// One wheel's contact with the surface. Members: `position`, `force`,
    /// `surface` (the profile or rail displacement under the wheel), and
    /// the one-exchange coupling's `surface_ref`, `dF_dy_1`, `dF_dy_2`,
    /// `force_ref`, `dw_dF_1`, `dw_dF_2`.
    pub const CONTACT: &str = "org.driveby.wheel-contact";
    /// The speed along the line: `speed`.
    pub const TRAVEL: &str = "org.driveby.travel";
    /// The body's measured motion: `acc_s`, `pitch_rate`.
    pub const SENSORS: &str = "org.driveby.body-sensors";
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_export::variables::Variable;

    #[test]
    fn the_vehicle_block_reads_back_its_start_values_by_name() {
        let mut table = vec![Variable::TIME];
        table.extend(VEHICLE);
        let v = Vehicle::read(&Values::from_table(&table), 1).unwrap();
        assert_eq!(v.params, HalfCarParams::TRACK);
        let start = |name: &str| match VEHICLE.iter().find(|r| r.name == name).unwrap().start {
            fmu_export::variables::Start::F64(x) => x,
            other => panic!("{name}: {other:?}"),
        };
        assert_eq!(
            (v.speed, v.x_start, v.gamma),
            (start("speed"), start("x_start"), start("gamma"))
        );
        assert_eq!(v.gamma, 0.5);
    }
}
