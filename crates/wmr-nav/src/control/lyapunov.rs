//! 2x2 matrices, the Hurwitz test and the Lyapunov equation of Lemma 1.
//!
//! # References
//! Lemma 1: for Hurwitz Lambda and symmetric positive definite Q, Lambda^T Gamma + Gamma Lambda = -Q
//! has a unique symmetric positive definite solution Gamma.

use super::ControlError;

/// A 2x2 matrix, row-major: `m[row][col]`.
pub type Mat2 = [[f64; 2]; 2];

/// The determinant.
#[inline]
pub fn det(m: &Mat2) -> f64 {
    m[0][0] * m[1][1] - m[0][1] * m[1][0]
}

/// m v.
#[inline]
pub fn mul_vec(m: &Mat2, v: [f64; 2]) -> [f64; 2] {
    [m[0][0] * v[0] + m[0][1] * v[1], m[1][0] * v[0] + m[1][1] * v[1]]
}

/// Solves m x = b by Cramer's rule; `None` if |det| is not above `eps`.
#[inline]
pub fn solve(m: &Mat2, b: [f64; 2], eps: f64) -> Option<[f64; 2]> {
    let d = det(m);
    if d.is_nan() || d.abs() <= eps {
        return None;
    }
    Some([(b[0] * m[1][1] - m[0][1] * b[1]) / d, (m[0][0] * b[1] - b[0] * m[1][0]) / d])
}

/// A diagonal matrix.
#[inline]
pub fn diag(a: f64, b: f64) -> Mat2 {
    [[a, 0.0], [0.0, b]]
}

/// The rule [`is_hurwitz`] checks, for parameter errors.
pub const HURWITZ: &str = "Hurwitz (finite, trace < 0 and det > 0)";
/// The rule [`is_spd`] checks, for parameter errors.
pub const SPD: &str = "symmetric positive definite (finite, m12 = m21, m11 > 0 and det > 0)";

/// True if every eigenvalue of `m` has a negative real part (for 2x2: trace < 0 and det > 0).
pub fn is_hurwitz(m: &Mat2) -> bool {
    let tr = m[0][0] + m[1][1];
    m.iter().flatten().all(|v| v.is_finite()) && tr < 0.0 && det(m) > 0.0
}

/// True if `m` is symmetric (to 1e-12 relative) and positive definite.
pub fn is_spd(m: &Mat2) -> bool {
    let sym = (m[0][1] - m[1][0]).abs() <= 1e-12 * (m[0][1].abs() + m[1][0].abs()).max(1.0);
    m.iter().flatten().all(|v| v.is_finite()) && sym && m[0][0] > 0.0 && det(m) > 0.0
}

/// Gamma = Gamma^T > 0 solving Lambda^T Gamma + Gamma Lambda = -Q (Lemma 1).
///
/// Writing Lambda = [[a, b], [c, d]] and Gamma = [[g11, g12], [g12, g22]], the equation is the
/// 3x3 linear system 2a g11 + 2c g12 = -q11, b g11 + (a + d) g12 + c g22 = -q12,
/// 2b g12 + 2d g22 = -q22, solved by Cramer's rule. Its determinant is
/// 4 tr(Lambda) det(Lambda), nonzero for a Hurwitz Lambda.
///
/// # Errors
/// [`ControlError::NotHurwitz`] if Lambda is not Hurwitz, [`ControlError::NotPositiveDefinite`]
/// if Q is not symmetric positive definite.
///
/// # References
/// Lemma 1.
pub fn solve_lyapunov(lambda: &Mat2, q: &Mat2) -> Result<Mat2, ControlError> {
    if !is_hurwitz(lambda) {
        return Err(ControlError::NotHurwitz { matrix: *lambda });
    }
    if !is_spd(q) {
        return Err(ControlError::NotPositiveDefinite { name: "q", matrix: *q });
    }
    let [[a, b], [c, d]] = *lambda;
    let m = [[2.0 * a, 2.0 * c, 0.0], [b, a + d, c], [0.0, 2.0 * b, 2.0 * d]];
    let rhs = [-q[0][0], -0.5 * (q[0][1] + q[1][0]), -q[1][1]];
    let det3 = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let dm = det3(&m);
    let mut g = [0.0; 3];
    for (col, gi) in g.iter_mut().enumerate() {
        let mut mc = m;
        for row in 0..3 {
            mc[row][col] = rhs[row];
        }
        *gi = det3(&mc) / dm;
    }
    Ok([[g[0], g[1]], [g[1], g[2]]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn residual(l: &Mat2, g: &Mat2, q: &Mat2) -> f64 {
        let mut r = 0.0f64;
        for i in 0..2 {
            for j in 0..2 {
                let mut s = q[i][j];
                for k in 0..2 {
                    s += l[k][i] * g[k][j] + g[i][k] * l[k][j];
                }
                r = r.max(s.abs());
            }
        }
        r
    }

    #[test]
    fn diagonal_case_has_the_closed_form() {
        let g = solve_lyapunov(&diag(-4.0, -2.5), &diag(3.0, 5.0)).unwrap();
        assert_relative_eq!(g[0][0], 3.0 / 8.0, epsilon = 1e-14);
        assert_relative_eq!(g[1][1], 5.0 / 5.0, epsilon = 1e-14);
        assert_relative_eq!(g[0][1], 0.0, epsilon = 1e-14);
    }

    #[test]
    fn general_case_solves_the_equation_and_is_spd() {
        let cases: [(Mat2, Mat2); 4] = [
            ([[-1.0, 2.0], [-3.0, -0.5]], [[2.0, 0.5], [0.5, 1.0]]),
            ([[0.5, 4.0], [-2.0, -3.0]], [[1.0, 0.0], [0.0, 1.0]]),
            ([[-2.0, 0.0], [7.0, -0.1]], [[1.0, -0.9], [-0.9, 1.0]]),
            ([[-10.0, 1.0], [1.0, -10.0]], [[100.0, 3.0], [3.0, 0.2]]),
        ];
        for (l, q) in cases {
            assert!(is_hurwitz(&l));
            let g = solve_lyapunov(&l, &q).unwrap();
            assert!(residual(&l, &g, &q) < 1e-10, "residual for {l:?}");
            assert!(is_spd(&g), "Gamma {g:?} not SPD");
        }
    }

    #[test]
    fn rejects_non_hurwitz_lambda_and_indefinite_q() {
        assert!(matches!(
            solve_lyapunov(&diag(1.0, -1.0), &diag(1.0, 1.0)),
            Err(ControlError::NotHurwitz { .. })
        ));
        assert!(solve_lyapunov(&diag(0.0, -1.0), &diag(1.0, 1.0)).is_err());
        assert!(solve_lyapunov(&[[0.0, 1.0], [-1.0, 0.0]], &diag(1.0, 1.0)).is_err());
        assert!(matches!(
            solve_lyapunov(&diag(-1.0, -1.0), &[[1.0, 2.0], [2.0, 1.0]]),
            Err(ControlError::NotPositiveDefinite { .. })
        ));
    }

    #[test]
    fn solve_2x2() {
        let x = solve(&[[2.0, 1.0], [1.0, 3.0]], [3.0, 5.0], 1e-12).unwrap();
        assert_relative_eq!(x[0], 0.8, epsilon = 1e-14);
        assert_relative_eq!(x[1], 1.4, epsilon = 1e-14);
        assert!(solve(&[[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0], 1e-12).is_none());
    }
}
