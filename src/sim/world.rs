//! Robots, the light and the tone; collisions (SPEC §1–2, Choice C-1).

use super::ir::IR_COUNT;
use super::robot::{Body, BODY_RADIUS_CM};
use super::sensors::{SensorModel, DRAWS_PER_STEP, SENSOR_COUNT};

/// At most this many robots share a world.
pub const MAX_ROBOTS: usize = 3;

/// The arena: up to three robot bodies, the light, and the sensor model that reads them.
#[derive(Clone, Debug)]
pub struct World {
    /// The robots' bodies (the first `n` are used).
    pub bodies: [Body; MAX_ROBOTS],
    /// Robots in the world (1 to 3).
    pub n: usize,
    /// The light's position, cm.
    pub(crate) light: nalgebra::Point2<f64>,
    /// §9 no-contact control: robots neither sense each other (IR) nor touch.
    pub(crate) ghost: bool,
    /// Robots whose motor commands are held (a probe demonstrator, `task::probe`: at
    /// zero for the still one): they sense, think and are pushed in contacts as usual,
    /// but their wheels follow these commands, not their controller.
    pub(crate) held: [Option<(f64, f64)>; MAX_ROBOTS],
    /// Pair collisions since the world was set up (one per overlapping pair per step).
    pub collisions: u64,
    /// (robot, other) pairs within IR range, summed over steps.
    pub ir_lookups: u64,
    pub(crate) sensors: SensorModel,
}

impl World {
    /// A world of `bodies` (1 to 3) and the light at `light` (x, y, cm), sensing through
    /// `sensors`.
    pub fn new(sensors: SensorModel, bodies: &[Body], light: (f64, f64)) -> World {
        assert!(!bodies.is_empty() && bodies.len() <= MAX_ROBOTS);
        let mut b = [Body::default(); MAX_ROBOTS];
        b[..bodies.len()].copy_from_slice(bodies);
        World {
            bodies: b,
            n: bodies.len(),
            light: nalgebra::Point2::new(light.0, light.1),
            ghost: false,
            held: [None; MAX_ROBOTS],
            collisions: 0,
            ir_lookups: 0,
            sensors,
        }
    }

    #[inline(always)]
    pub(crate) fn light_xy(&self) -> (f64, f64) {
        (self.light.x, self.light.y)
    }

    /// Sensory inputs of robot `i` from the current snapshot, written into `out`; `u` are
    /// its 10 draws.
    #[inline(always)]
    pub(crate) fn sense_into(
        &mut self,
        i: usize,
        u: &[f64; DRAWS_PER_STEP],
        tone: bool,
        out: &mut [f64; SENSOR_COUNT],
    ) {
        let me = self.bodies[i];
        let mut ir = [0.0; IR_COUNT];
        if !self.ghost {
            for j in 0..self.n {
                if j == i {
                    continue;
                }
                let (dx, dy) = (self.bodies[j].x - me.x, self.bodies[j].y - me.y);
                if self.sensors.add_robot(&me, dx, dy, &mut ir) {
                    self.ir_lookups += 1;
                }
            }
        }
        self.sensors.finish_ir(&ir, u, out);
        let (l, r) = self.sensors.ambient(&me, self.light_xy(), u[8], u[9]);
        out[8] = l;
        out[9] = r;
        out[10] = if tone { 1.0 } else { 0.0 };
    }

    /// Moves every robot, then resolves contacts. Returns this step's pair collisions.
    #[inline(always)]
    pub(crate) fn advance(&mut self, dt: f64) -> u32 {
        let kernel = self.sensors.kernel;
        for b in &mut self.bodies[..self.n] {
            b.advance(dt, kernel);
        }
        if self.ghost {
            0
        } else {
            self.collide()
        }
    }

    /// C-1: one pass over pairs (0,1), (0,2), (1,2); an overlapping pair is pushed apart
    /// symmetrically along the line of centres (along x if coincident) and counts once.
    pub(crate) fn collide(&mut self) -> u32 {
        let dmin = 2.0 * BODY_RADIUS_CM;
        let mut count = 0;
        for i in 0..self.n {
            for j in i + 1..self.n {
                let (a, b) = (self.bodies[i], self.bodies[j]);
                let (dx, dy) = (b.x - a.x, b.y - a.y);
                let d2 = dx * dx + dy * dy;
                if d2 >= dmin * dmin {
                    continue;
                }
                let d = d2.sqrt();
                let (mut ux, mut uy) = (1.0, 0.0);
                if d > 0.0 {
                    ux = dx / d;
                    uy = dy / d;
                }
                let h = 0.5 * (dmin - d);
                self.bodies[i].x -= ux * h;
                self.bodies[i].y -= uy * h;
                self.bodies[j].x += ux * h;
                self.bodies[j].y += uy * h;
                count += 1;
            }
        }
        self.collisions += count as u64;
        count
    }

    /// Body gap (surface to surface) between robots i and j, cm.
    pub(crate) fn gap(&self, i: usize, j: usize) -> f64 {
        let (a, b) = (&self.bodies[i], &self.bodies[j]);
        gap((a.x, a.y), (b.x, b.y))
    }

    /// The group's centroid, cm.
    pub(crate) fn centroid(&self) -> (f64, f64) {
        let mut pos = [(0.0, 0.0); MAX_ROBOTS];
        for (p, b) in pos.iter_mut().zip(&self.bodies[..self.n]) {
            *p = (b.x, b.y);
        }
        centroid(&pos[..self.n])
    }

    /// Distance from a point to the light, cm.
    pub fn light_distance(&self, p: (f64, f64)) -> f64 {
        distance(self.light_xy(), p)
    }
}

/// Body gap (surface to surface) of robots centred at `a` and `b`, cm.
#[inline(always)]
pub(crate) fn gap(a: (f64, f64), b: (f64, f64)) -> f64 {
    ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt() - 2.0 * BODY_RADIUS_CM
}

/// The centroid of `pos`, cm (summed in order from 0).
#[inline(always)]
pub(crate) fn centroid(pos: &[(f64, f64)]) -> (f64, f64) {
    let n = pos.len() as f64;
    let (sx, sy) = pos.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
    (sx / n, sy / n)
}

/// Distance from `light` to `p`, cm.
#[inline(always)]
pub(crate) fn distance(light: (f64, f64), p: (f64, f64)) -> f64 {
    ((light.0 - p.0).powi(2) + (light.1 - p.1).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::sim::{ir::IrTable, robot::Pose};
    fn world(ps: &[(f64, f64)]) -> World {
        let m = SensorModel::new(
            &Config { kernel: crate::config::Kernel::Scalar, ..Config::default() },
            IrTable::generated(),
        );
        let b: Vec<Body> = ps.iter().map(|&(x, y)| Body::new(Pose { x, y, theta: 0.0 })).collect();
        World::new(m, &b, (60.0, 0.0))
    }
    #[test]
    fn overlap_is_pushed_apart_and_counted_once() {
        let mut w = world(&[(0.0, 0.0), (5.0, 0.0)]);
        assert_eq!(w.collide(), 1);
        assert!((w.bodies[0].x + 1.0).abs() < 1e-12 && (w.bodies[1].x - 6.0).abs() < 1e-12);
        assert!((w.gap(0, 1)).abs() < 1e-12);
        assert_eq!(w.collide(), 0, "touching is not overlapping");
        assert_eq!(w.collisions, 1);
    }
    #[test]
    fn coincident_centres_push_along_x() {
        let mut w = world(&[(1.0, 1.0), (1.0, 1.0)]);
        assert_eq!(w.collide(), 1);
        assert!((w.bodies[0].x - (1.0 - 3.5)).abs() < 1e-12 && (w.bodies[1].x - 4.5).abs() < 1e-12);
        assert_eq!(w.bodies[0].y, 1.0);
    }
    #[test]
    fn three_robots_one_pass_in_pair_order() {
        let mut w = world(&[(0.0, 0.0), (6.0, 0.0), (12.0, 0.0)]);
        assert_eq!(w.collide(), 2, "(0,1) and (1,2) overlap, (0,2) not");
        let mut g = world(&[(0.0, 0.0), (1.0, 0.0)]);
        g.ghost = true;
        g.bodies[0].ml = 0.0;
        assert_eq!(g.advance(0.1), 0, "ghosts pass through each other");
    }
}
