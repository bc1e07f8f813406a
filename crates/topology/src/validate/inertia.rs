//! The physical-inertia check of a rigid body, the Tether FMU's
//! (`BodyParams::check` in crates/model/src/model/params.rs): the tensor is positive
//! definite, and each principal moment is at most the sum of the other
//! two (what every real mass distribution gives). The principal moments
//! come from a cyclic Jacobi iteration on the symmetric 3x3 matrix: only
//! `sqrt`, which IEEE 754 rounds the same on every platform, so a tensor
//! on the border is accepted or refused alike everywhere.

use super::number;

/// Most Jacobi sweeps; a 3x3 matrix converges in about five.
const SWEEPS: usize = 64;

/// The principal moments (eigenvalues) of the symmetric tensor
/// `[xx, yy, zz, xy, xz, yz]` (kg m^2), ascending. The entries must be
/// finite.
pub(crate) fn principal_moments(inertia: [f64; 6]) -> [f64; 3] {
    let [xx, yy, zz, xy, xz, yz] = inertia;
    let mut a = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
    for _ in 0..SWEEPS {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diagonal = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off == 0.0 || off <= 1e-16 * diagonal {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            rotate(&mut a, p, q);
        }
    }
    let mut moments = [a[0][0], a[1][1], a[2][2]];
    moments.sort_by(f64::total_cmp);
    moments
}

/// One Jacobi rotation zeroing `a[p][q]` (Numerical Recipes' form).
fn rotate(a: &mut [[f64; 3]; 3], p: usize, q: usize) {
    let apq = a[p][q];
    if apq == 0.0 {
        return;
    }
    let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
    let t = if theta.abs() > 1e150 {
        0.5 / theta
    } else {
        let sign = if theta < 0.0 { -1.0 } else { 1.0 };
        sign / (theta.abs() + (theta * theta + 1.0).sqrt())
    };
    let c = 1.0 / (t * t + 1.0).sqrt();
    let s = t * c;
    let r = 3 - p - q;
    let (arp, arq) = (a[r][p], a[r][q]);
    a[p][p] -= t * apq;
    a[q][q] += t * apq;
    a[p][q] = 0.0;
    a[q][p] = 0.0;
    a[r][p] = c * arp - s * arq;
    a[p][r] = a[r][p];
    a[r][q] = s * arp + c * arq;
    a[q][r] = a[r][q];
}

/// Why `inertia` (finite entries) is not a physical inertia tensor, if it
/// is not.
pub(crate) fn check(inertia: [f64; 6]) -> Option<String> {
    let [a, b, c] = principal_moments(inertia);
    let listed: Vec<String> = inertia.iter().map(|x| number(*x)).collect();
    let listed = format!("inertia = [{}] kg.m2", listed.join(", "));
    let moments = format!("{}, {}, {}", number(a), number(b), number(c));
    if a.is_nan() || a <= 0.0 {
        Some(format!(
            "{listed} is not positive definite (principal moments {moments}); allowed: a positive definite tensor"
        ))
    } else if c > (a + b) * (1.0 + 1e-9) {
        Some(format!(
            "{listed} has principal moments {moments}: the largest exceeds the sum of the other two, which no mass distribution gives; allowed: I3 <= I1 + I2"
        ))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0))
    }

    #[test]
    fn principal_moments_of_known_tensors() {
        assert_eq!(
            principal_moments([3.0, 1.0, 2.0, 0.0, 0.0, 0.0]),
            [1.0, 2.0, 3.0]
        );
        // [[2, 1, 0], [1, 2, 0], [0, 0, 5]]: 1, 3, 5.
        let m = principal_moments([2.0, 2.0, 5.0, 1.0, 0.0, 0.0]);
        assert!(close(m, [1.0, 3.0, 5.0]), "{m:?}");
        // [[4, 1, 1], [1, 4, 1], [1, 1, 4]]: 3, 3, 6.
        let m = principal_moments([4.0, 4.0, 4.0, 1.0, 1.0, 1.0]);
        assert!(close(m, [3.0, 3.0, 6.0]), "{m:?}");
        // A rotated diag(1e7, 2e7, 2.5e7): 45 degrees about z mixes x and y.
        let m = principal_moments([1.5e7, 1.5e7, 2.5e7, -0.5e7, 0.0, 0.0]);
        assert!(close(m, [1e7, 2e7, 2.5e7]), "{m:?}");
    }

    #[test]
    fn the_fmus_cases_are_refused_with_the_fmus_words() {
        let msg = check([100.0, 100.0, 300.0, 0.0, 0.0, 0.0]).expect("refused");
        assert!(msg.contains("I3 <= I1 + I2"), "{msg}");
        let msg = check([100.0, 100.0, 100.0, 150.0, 0.0, 0.0]).expect("refused");
        assert!(msg.contains("not positive definite"), "{msg}");
        assert_eq!(check([100.0, 100.0, 200.0, 0.0, 0.0, 0.0]), None);
        assert_eq!(check([1e7, 1e7, 1e7, 0.0, 0.0, 0.0]), None);
        assert_eq!(check([125.0, 125.0, 125.0, 1.0, -2.0, 3.0]), None);
    }
}
