//! A block on a plane under the rig's friction hook: the bench that proves static/kinetic friction.

use super::friction::StickSlipFriction;
use super::scene::p64;
use rapier2d::prelude::*;

/// How the block is pulled sideways.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LabDrive {
    /// A horizontal force rising at `rate_n_per_s`, applied at the block's centre.
    Ramp {
        /// Force rate, N/s.
        rate_n_per_s: f64,
    },
    /// A spring of stiffness `k_n_per_m` and damping `c_ns_per_m` whose far end moves at `speed_mps`.
    Spring {
        /// Stiffness, N/m.
        k_n_per_m: f64,
        /// Damping, N·s/m.
        c_ns_per_m: f64,
        /// Speed of the spring's far end, m/s.
        speed_mps: f64,
    },
}

/// One step of the lab.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabSample {
    /// Time, seconds.
    pub time_s: f64,
    /// Block position along the plane, metres.
    pub x_m: f64,
    /// Block speed along the plane, m/s.
    pub speed_mps: f64,
    /// Sideways force applied to the block, N.
    pub applied_n: f64,
    /// Normal force measured at the contact, N.
    pub normal_n: f64,
    /// Friction force measured at the contact, N (magnitude).
    pub friction_n: f64,
}

/// A block of `mass_kg` pressed on a fixed plane by `normal_n`, with the rig's friction hook.
pub struct FrictionLab {
    physics: PhysicsWorld,
    hooks: StickSlipFriction,
    block: RigidBodyHandle,
    block_collider: ColliderHandle,
    ground: ColliderHandle,
    normal_n: f64,
    drive: LabDrive,
    time: f64,
}

impl FrictionLab {
    /// A lab with friction coefficients `mu_s >= mu_k`, slip threshold `slip_mps` and time step `dt_s`.
    pub fn new(
        mu_s: f64,
        mu_k: f64,
        slip_mps: f64,
        normal_n: f64,
        drive: LabDrive,
        dt_s: f64,
    ) -> FrictionLab {
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::ZERO;
        physics.integration_parameters.dt = dt_s as f32;
        physics.integration_parameters.num_solver_iterations = 4;
        physics.integration_parameters.friction_in_bias_pass = true;
        let soft = SpringCoefficients::new(500.0, 1.0);
        physics.integration_parameters.contact_softness = soft;
        physics.integration_parameters.static_contact_softness = soft;
        let gb =
            physics.insert_body(RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.05)));
        let ground = physics.insert_collider(ColliderBuilder::cuboid(5.0, 0.05), Some(gb));
        let mut rb = RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.01))
            .can_sleep(false)
            .build();
        rb.lock_rotations(true, true);
        let block = physics.insert_body(rb);
        let block_collider = physics.insert_collider(
            ColliderBuilder::cuboid(0.025, 0.01)
                .mass(0.5)
                .active_hooks(ActiveHooks::MODIFY_SOLVER_CONTACTS),
            Some(block),
        );
        let hooks = StickSlipFriction {
            mu_s: mu_s as f32,
            mu_k: mu_k as f32,
            slip_threshold_mps: slip_mps as f32,
        };
        FrictionLab {
            physics,
            hooks,
            block,
            block_collider,
            ground,
            normal_n,
            drive,
            time: 0.0,
        }
    }

    /// Advance one step and report what the contact carried.
    pub fn step(&mut self) -> LabSample {
        let dt = self.physics.integration_parameters.dt as f64;
        let (x, vx) = {
            let rb = &self.physics.bodies[self.block];
            (rb.translation().x as f64, rb.linvel().x as f64)
        };
        let applied = match self.drive {
            LabDrive::Ramp { rate_n_per_s } => rate_n_per_s * self.time,
            LabDrive::Spring {
                k_n_per_m,
                c_ns_per_m,
                speed_mps,
            } => k_n_per_m * (speed_mps * self.time - x) + c_ns_per_m * (speed_mps - vx),
        };
        let rb = &mut self.physics.bodies[self.block];
        rb.reset_forces(false);
        rb.add_force(Vector::new(applied as f32, -(self.normal_n as f32)), true);
        self.physics.step_with_events(&self.hooks, &());
        self.time += dt;
        let (mut normal, mut friction) = (0.0, 0.0);
        if let Some(pair) = self
            .physics
            .narrow_phase
            .contact_pair(self.ground, self.block_collider)
        {
            for m in pair.manifolds() {
                for sc in m.data.solver_contacts.iter() {
                    if let Some(p) = m.points.get(sc.contact_indices()[0] as usize) {
                        normal += p.data.impulse as f64 / dt;
                        friction += p.data.tangent_impulse[0] as f64 / dt;
                    }
                }
            }
        }
        let rb = &self.physics.bodies[self.block];
        let pos = p64(rb.translation());
        LabSample {
            time_s: self.time,
            x_m: pos.x,
            speed_mps: rb.linvel().x as f64,
            applied_n: applied,
            normal_n: normal,
            friction_n: friction.abs(),
        }
    }
}
