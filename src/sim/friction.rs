//! Coulomb friction with distinct static and kinetic coefficients, switched per contact pair.

use rapier2d::prelude::*;

/// A rapier hook that sets each probe contact manifold's friction coefficient every step: `mu_s`
/// while the contact sticks (tangential slip speed at every point below `slip_threshold_mps`),
/// `mu_k` once it slips. The slip speed is the relative velocity of the two bodies at the solver
/// contact point, minus its normal component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StickSlipFriction {
    /// Static coefficient.
    pub mu_s: f32,
    /// Kinetic coefficient.
    pub mu_k: f32,
    /// Slip speed threshold, m/s.
    pub slip_threshold_mps: f32,
}

impl PhysicsHooks for StickSlipFriction {
    fn modify_solver_contacts(&self, ctx: &mut ContactModificationContext) {
        let bodies = ctx.bodies;
        let (b1, b2) = (ctx.rigid_body1, ctx.rigid_body2);
        let Some(m) = ctx.rigid_mut() else { return };
        let n = *m.normal;
        let vel = |h: Option<RigidBodyHandle>, p: Vector| {
            h.and_then(|h| bodies.get(h))
                .map(|rb| rb.velocity_at_point(p))
                .unwrap_or(Vector::ZERO)
        };
        let mut slip: f32 = 0.0;
        for c in m.solver_contacts.iter() {
            // Inside this hook the anchors are world-space points.
            let p = (c.anchor1 + c.anchor2) * 0.5;
            let v = vel(b2, p) - vel(b1, p);
            let vt = v - n * v.dot(n);
            slip = slip.max(vt.length());
        }
        *m.friction = if slip > self.slip_threshold_mps {
            self.mu_k
        } else {
            self.mu_s
        };
    }
}
