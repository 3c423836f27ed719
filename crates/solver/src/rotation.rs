//! Plane rotations of the paper's eq. 1 (docs/model.md#frames-and-angles), as passive (coordinate) matrices.

use nalgebra::Matrix3;

/// Rotation of the coordinate frame by `a` about z: `Az(a)`.
pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rotation of the coordinate frame by `a` about y: `Ay(a)`.
pub fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// Rotation of the coordinate frame by `a` about x: `Ax(a)`.
pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// Earth (NED) to body coordinates: `C = Az(φ)·Ay(θ)·Az(α)` (paper eq. 1).
pub fn body_from_earth(inclination: f64, azimuth: f64, toolface: f64) -> Matrix3<f64> {
    rot_z(toolface) * rot_y(inclination) * rot_z(azimuth)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_orthonormal() {
        for m in [
            rot_x(0.3),
            rot_y(-1.1),
            rot_z(2.9),
            body_from_earth(0.4, 2.0, -0.7),
        ] {
            let e = (m * m.transpose() - Matrix3::identity()).abs().max();
            assert!(e < 1e-15, "{e}");
            assert!((m.determinant() - 1.0).abs() < 1e-15);
        }
    }
}
