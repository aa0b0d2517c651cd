//! The Euler–Bernoulli beam element the rail and the bridge are meshed
//! with: its consistent mass and stiffness, and the cubic Hermite shape
//! functions that spread a point load to its nodes and read the deflection
//! under it.

/// The four Hermite shape functions (w_i, θ_i, w_j, θ_j) at `xi` in [0, 1]
/// along an element of length `le`.
pub fn hermite(xi: f64, le: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        le * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        le * (x3 - x2),
    ]
}

/// Consistent mass and stiffness matrices of an Euler–Bernoulli beam
/// element of length `l` (DOFs w_i, θ_i, w_j, θ_j).
pub fn element_matrices(ei: f64, rho_a: f64, l: f64) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
    let m = rho_a * l / 420.0;
    let k = ei / (l * l * l);
    let (l2, l1) = (l * l, l);
    let mass = [
        [156.0 * m, 22.0 * l1 * m, 54.0 * m, -13.0 * l1 * m],
        [22.0 * l1 * m, 4.0 * l2 * m, 13.0 * l1 * m, -3.0 * l2 * m],
        [54.0 * m, 13.0 * l1 * m, 156.0 * m, -22.0 * l1 * m],
        [-13.0 * l1 * m, -3.0 * l2 * m, -22.0 * l1 * m, 4.0 * l2 * m],
    ];
    let stiff = [
        [12.0 * k, 6.0 * l1 * k, -12.0 * k, 6.0 * l1 * k],
        [6.0 * l1 * k, 4.0 * l2 * k, -6.0 * l1 * k, 2.0 * l2 * k],
        [-12.0 * k, -6.0 * l1 * k, 12.0 * k, -6.0 * l1 * k],
        [6.0 * l1 * k, 2.0 * l2 * k, -6.0 * l1 * k, 4.0 * l2 * k],
    ];
    (mass, stiff)
}
