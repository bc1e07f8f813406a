//! Static equilibrium of a network: the positions at which every node's
//! acceleration vanishes at rest, by Newton's method on the network's own
//! Jacobian (the first part of the trim of a network; under uniform
//! gravity, a network hanging still).

use super::Network;
use crate::matrix::{NetworkLu, NetworkMatrix};
use tether_model::solver::{Mat3, SecondOrderSystem, Vec3};

/// A static solution: positions (m), iterations, and the largest
/// remaining acceleration (m/s^2).
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    pub q: Vec<Vec3>,
    pub iterations: usize,
    pub residual: f64,
}

/// Newton's method from the positions `q` (m), at rest, until the largest
/// acceleration is below `tolerance` (m/s^2), in at most `max_iterations`.
/// Each step is halved until the residual falls (at most 30 times). Fails,
/// saying why, when the Jacobian is singular (a slack segment with nothing
/// else holding its nodes) or when no step lowers the residual.
pub fn equilibrium(
    net: &Network,
    q: &[Vec3],
    tolerance: f64,
    max_iterations: usize,
) -> Result<Equilibrium, String> {
    let n = q.len();
    let rest = vec![Vec3::zeros(); n];
    let mut q = q.to_vec();
    let mut a = vec![Vec3::zeros(); n];
    let residual = |q: &[Vec3], a: &mut [Vec3]| {
        net.acceleration(0.0, q, &rest, a);
        a.iter().map(|x| x.amax()).fold(0.0, f64::max)
    };
    let mut r = residual(&q, &mut a);
    let (mut dq, mut dp) = (NetworkMatrix::default(), NetworkMatrix::default());
    let mut lu = NetworkLu::default();
    for iteration in 0..max_iterations {
        if r < tolerance {
            return Ok(Equilibrium {
                q,
                iterations: iteration,
                residual: r,
            });
        }
        net.jacobian(0.0, &q, &rest, &mut dq, &mut dp);
        // A reference block that does not move: an identity row.
        for b in (0..n).filter(|&b| !net.moves(b)) {
            *dq.block_mut(b, b) = Mat3::identity();
        }
        lu.factor(&dq).map_err(|e| {
            format!(
                "singular Jacobian at block {} (iteration {iteration})",
                e.row
            )
        })?;
        let mut step: Vec<Vec3> = a.iter().map(|x| -x).collect();
        lu.solve(&mut step);
        let mut scale = 1.0;
        let mut trial = vec![Vec3::zeros(); n];
        let mut a_trial = vec![Vec3::zeros(); n];
        loop {
            for ((t, x), s) in trial.iter_mut().zip(&q).zip(&step) {
                *t = x + s * scale;
            }
            let r_trial = residual(&trial, &mut a_trial);
            if r_trial.is_finite() && r_trial < r {
                q.copy_from_slice(&trial);
                a.copy_from_slice(&a_trial);
                r = r_trial;
                break;
            }
            scale *= 0.5;
            if scale < 1e-9 {
                return Err(format!(
                    "no Newton step lowers the residual {r:.3e} m/s^2 (iteration {iteration})"
                ));
            }
        }
    }
    if r < tolerance {
        return Ok(Equilibrium {
            q,
            iterations: max_iterations,
            residual: r,
        });
    }
    Err(format!(
        "not converged in {max_iterations} iterations: residual {r:.3e} m/s^2"
    ))
}
