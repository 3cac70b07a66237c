//! The rapier world of a rig: ground, base, two links and the probe, joined by revolute joints.

use super::RigConfig;
use crate::geometry::Vec2;
use crate::probe::ArmGeometry;
use crate::world::World;
use rapier2d::parry::shape::PolylineFlags;
use rapier2d::prelude::*;

/// Collision group of the probe.
const PROBE_GROUP: Group = Group::GROUP_1;
/// Collision group of the environment.
const GROUND_GROUP: Group = Group::GROUP_2;

/// The bodies and colliders of a rig, in one owned rapier world.
pub struct Scene {
    /// The rapier world.
    pub physics: PhysicsWorld,
    /// The environment's collider (the world's solid as a closed, oriented polyline).
    pub ground: ColliderHandle,
    /// The probe's capsule.
    pub probe_collider: ColliderHandle,
    /// Base (fixed), upper arm, forearm, probe.
    pub bodies: [RigidBodyHandle; 4],
    /// The arm it was built for.
    pub arm: ArmGeometry,
}

pub(crate) fn v(p: Vec2) -> Vector {
    Vector::new(p.x as f32, p.y as f32)
}

pub(crate) fn p64(p: Vector) -> Vec2 {
    Vec2::new(p.x as f64, p.y as f64)
}

impl Scene {
    /// Build the scene with the arm at joint angles `q`.
    pub fn build(world: &World, arm: ArmGeometry, cfg: &RigConfig, q: [f64; 3]) -> Scene {
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::ZERO;
        let ip = &mut physics.integration_parameters;
        ip.dt = cfg.dt_s as f32;
        ip.num_solver_iterations = cfg.solver_iterations;
        ip.friction_in_bias_pass = true;
        let soft = SpringCoefficients::new(cfg.contact_hz as f32, cfg.contact_damping_ratio as f32);
        ip.contact_softness = soft;
        ip.static_contact_softness = soft;
        ip.normalized_prediction_distance = 0.005;

        // The solid as a closed loop, counter-clockwise so that its interior is solid.
        let mut loop_pts: Vec<Vector> = world.solid().iter().rev().map(|&p| v(p)).collect();
        loop_pts.dedup();
        let n = loop_pts.len() as u32;
        let indices: Vec<[u32; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
        let ground_body = physics.insert_body(RigidBodyBuilder::fixed());
        let ground = physics.insert_collider(
            ColliderBuilder::polyline_with_flags(
                loop_pts,
                Some(indices),
                PolylineFlags::ORIENTED | PolylineFlags::DEFORMABLE,
            )
            .collision_groups(InteractionGroups::new(
                GROUND_GROUP,
                PROBE_GROUP,
                InteractionTestMode::And,
            ))
            .friction(cfg.mu_k as f32),
            Some(ground_body),
        );

        let base = physics.insert_body(RigidBodyBuilder::fixed().translation(v(arm.base)));
        let rod = |m: f64, l: f64| {
            MassProperties::new(
                Vector::new(0.5 * l as f32, 0.0),
                m as f32,
                (m * l * l / 12.0) as f32,
            )
        };
        let body = |p: &mut PhysicsWorld, at: Vec2, angle: f64, mprops: Option<MassProperties>| {
            let mut b = RigidBodyBuilder::dynamic()
                .translation(v(at))
                .rotation(angle as f32)
                .can_sleep(false);
            if let Some(m) = mprops {
                b = b.additional_mass_properties(m);
            }
            p.insert_body(b)
        };
        let a = arm.link_angles(q);
        let elbow = arm.elbow(q);
        let joint = arm.joint(q);
        let link1 = body(
            &mut physics,
            arm.base,
            a[0],
            Some(rod(cfg.link_masses_kg[0], arm.link1_m)),
        );
        let link2 = body(
            &mut physics,
            elbow,
            a[1],
            Some(rod(cfg.link_masses_kg[1], arm.link2_m)),
        );
        let probe = body(&mut physics, joint, a[2], None);
        let r = arm.probe_radius_m.max(1e-4);
        let axis_end = (arm.probe_m - r).max(r);
        let probe_collider = physics.insert_collider(
            ColliderBuilder::capsule_from_endpoints(
                Vector::ZERO,
                Vector::new(axis_end as f32, 0.0),
                r as f32,
            )
            .mass(cfg.probe_mass_kg as f32)
            .friction(cfg.mu_k as f32)
            .collision_groups(InteractionGroups::new(
                PROBE_GROUP,
                GROUND_GROUP,
                InteractionTestMode::And,
            ))
            .active_hooks(ActiveHooks::MODIFY_SOLVER_CONTACTS),
            Some(probe),
        );
        let hinge = |anchor1: Vec2| {
            RevoluteJointBuilder::new()
                .local_anchor1(v(anchor1))
                .local_anchor2(Vector::ZERO)
                .contacts_enabled(false)
        };
        physics.insert_impulse_joint(base, link1, hinge(Vec2::zeros()));
        physics.insert_impulse_joint(link1, link2, hinge(Vec2::new(arm.link1_m, 0.0)));
        physics.insert_impulse_joint(link2, probe, hinge(Vec2::new(arm.link2_m, 0.0)));
        Scene {
            physics,
            ground,
            probe_collider,
            bodies: [base, link1, link2, probe],
            arm,
        }
    }

    /// Put the arm at joint angles `q` with zero velocity (reset only: this teleports).
    pub fn teleport(&mut self, q: [f64; 3]) {
        let a = self.arm.link_angles(q);
        let at = [self.arm.base, self.arm.elbow(q), self.arm.joint(q)];
        for k in 0..3 {
            let rb = &mut self.physics.bodies[self.bodies[k + 1]];
            rb.set_position(Pose::new(v(at[k]), a[k] as f32), true);
            rb.set_linvel(Vector::ZERO, true);
            rb.set_angvel(0.0, true);
            rb.reset_forces(true);
            rb.reset_torques(true);
        }
    }

    /// Absolute angles and angular speeds of the three moving bodies.
    pub fn link_state(&self) -> ([f64; 3], [f64; 3]) {
        let mut ang = [0.0; 3];
        let mut w = [0.0; 3];
        for k in 0..3 {
            let rb = &self.physics.bodies[self.bodies[k + 1]];
            ang[k] = rb.rotation().angle() as f64;
            w[k] = rb.angvel() as f64;
        }
        (ang, w)
    }

    /// Apply joint torques (shoulder, elbow, end joint): `+tau` on each child, `-tau` on its parent.
    /// Previous user torques are cleared first.
    pub fn apply_joint_torques(&mut self, tau: [f64; 3]) {
        let mut total = [0.0f64; 4];
        for k in 0..3 {
            total[k + 1] += tau[k];
            total[k] -= tau[k];
        }
        for (&h, &t) in self.bodies.iter().zip(&total).skip(1) {
            let rb = &mut self.physics.bodies[h];
            rb.reset_torques(false);
            rb.add_torque(t as f32, false);
        }
    }
}
