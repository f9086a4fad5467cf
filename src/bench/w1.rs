//! Workload W1, exactly as `bench/README.md` defines it: a seed-1 random genotype,
//! k = 1, 2, 3 clones, 600 fixed steps per trial with the tone at steps 300..334, one
//! seed-2 stream for trial starts and noise. It steps the same `Trial` as everything
//! else, so its check sums compare our reading of SPEC §1–5 with the C reference's.

use crate::brain::{CtrnnState, Genome, GENES};
use crate::model::Model;
use crate::rng::{raw, u01, uniform};
use crate::sim::robot::{Body, Pose, BODY_RADIUS_CM};
use crate::sim::world::{World, MAX_ROBOTS};
use crate::task::Trial;
use std::f64::consts::PI;
use std::time::Instant;

pub(crate) const GENE_SEED: u64 = 1;
pub(crate) const NOISE_SEED: u64 = 2;
pub(crate) const STEPS: u32 = 600;

/// W1's check sums, compared with the C reference's: over all trials, the robots' final poses
/// summed, and the world's counters.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CheckSums {
    /// Σ of the robots' final x, cm.
    pub sum_x: f64,
    /// Σ of the robots' final y, cm.
    pub sum_y: f64,
    /// Σ of the robots' final headings, radians.
    pub sum_theta: f64,
    /// Pair collisions, summed over trials.
    pub collisions: u64,
    /// IR look-ups, summed over trials.
    pub ir_lookups: u64,
}

/// The W1 genotype: `gene[i]` = u01 of seed 1, in order.
pub fn genome() -> Genome {
    let mut r = raw(GENE_SEED);
    Genome::new((0..GENES).map(|_| u01(&mut r)).collect()).expect("u01 draws are in [0,1]")
}

/// W1 start positions: k = 1 at the origin; k = 2 at (±3.75, 0); k = 3 on an equilateral
/// triangle of side 7.5 (0.5 cm gaps), centroid at the origin.
fn positions(k: usize) -> [(f64, f64); MAX_ROBOTS] {
    let side = 2.0 * BODY_RADIUS_CM + 0.5;
    let mut p = [(0.0, 0.0); MAX_ROBOTS];
    for (i, q) in p.iter_mut().enumerate().take(k) {
        *q = match k {
            1 => (0.0, 0.0),
            2 => ((if i == 0 { -0.5 } else { 0.5 }) * side, 0.0),
            _ => {
                let (rho, a) = (side / 3f64.sqrt(), PI / 2.0 + i as f64 * (2.0 * PI / 3.0));
                (rho * a.cos(), rho * a.sin())
            }
        };
    }
    p
}

/// Runs `trials` W1 trials with k robots and returns the check sums.
pub fn run(model: &Model, k: usize, trials: u64) -> CheckSums {
    let params = genome().decode(model.cfg.dt);
    let pos = positions(k);
    let mut noise = raw(NOISE_SEED);
    let mut c = CheckSums::default();
    let reset = CtrnnState::reset(&params);
    for _ in 0..trials {
        let psi = uniform(&mut noise, 0.0, 2.0 * PI);
        let light = (60.0 * psi.cos(), 60.0 * psi.sin());
        let mut bodies = [Body::default(); MAX_ROBOTS];
        for i in 0..k {
            let theta = uniform(&mut noise, 0.0, 2.0 * PI);
            bodies[i] = Body::new(Pose { x: pos[i].0, y: pos[i].1, theta });
        }
        let world = World::new(model.sensors.clone(), &bodies[..k], light);
        let mut t = Trial::new(world, [reset; MAX_ROBOTS], params.clone(), noise, model.cfg.dt);
        for s in 0..STEPS {
            t.tone = (300..335).contains(&s);
            t.step();
        }
        for b in &t.world.bodies[..k] {
            c.sum_x += b.x;
            c.sum_y += b.y;
            c.sum_theta += b.theta;
        }
        c.collisions += t.world.collisions;
        c.ir_lookups += t.world.ir_lookups;
        noise = t.noise;
    }
    c
}

/// [`run`] on the batched kernel: 8 trials at a time in SIMD lanes. Trial t's draws
/// start where trial t − 1's end in the one seed-2 stream, so each lane's stream is
/// jumped there (`batch::rng::Jump`). Under `Kernel::Scalar` the check sums are the same
/// bits as [`run`]'s.
pub fn run_batched(model: &Model, k: usize, trials: u64) -> CheckSums {
    match k {
        1 => run_lanes::<1>(model, trials),
        2 => run_lanes::<2>(model, trials),
        _ => run_lanes::<3>(model, trials),
    }
}

fn run_lanes<const K: usize>(model: &Model, trials: u64) -> CheckSums {
    use crate::batch::{lanes::Lanes, rng, LANES};
    let params = genome().decode(model.cfg.dt);
    let pos = positions(K);
    let reset = CtrnnState::reset(&params);
    // Draws per trial: ψ, K headings, 10 per robot-step.
    let jump = rng::Jump::new(1 + K as u64 + 10 * K as u64 * STEPS as u64);
    let mut start = rng::seed_state(NOISE_SEED);
    let mut lanes = Lanes::<K>::new(model.sensors.clone(), model.cfg.dt);
    for l in 0..LANES {
        lanes.params.set(l, &params);
    }
    let mut c = CheckSums::default();
    let mut done = 0;
    while done < trials {
        let batch = (trials - done).min(LANES as u64) as usize;
        for l in 0..LANES {
            lanes.live[l] = l < batch;
            if l >= batch {
                continue;
            }
            let mut s = start;
            start = jump.apply(start);
            let psi = 2.0 * PI * rng::u01(&mut s);
            lanes.light_x[l] = 60.0 * psi.cos();
            lanes.light_y[l] = 60.0 * psi.sin();
            for (i, p) in pos.iter().enumerate().take(K) {
                let theta = 2.0 * PI * rng::u01(&mut s);
                lanes.set_body(l, i, &Body::new(Pose { x: p.0, y: p.1, theta }));
                lanes.set_brain(l, i, &reset);
            }
            lanes.noise.set(l, s);
            lanes.collisions[l] = 0;
            lanes.ir_lookups[l] = 0;
        }
        for st in 0..STEPS {
            lanes.tone = [if (300..335).contains(&st) { 1.0 } else { 0.0 }; LANES];
            lanes.step();
        }
        for l in 0..batch {
            for i in 0..K {
                let b = lanes.body(l, i);
                c.sum_x += b.x;
                c.sum_y += b.y;
                c.sum_theta += b.theta;
            }
            c.collisions += lanes.collisions[l];
            c.ir_lookups += lanes.ir_lookups[l];
        }
        done += batch as u64;
    }
    c
}

/// The C reference's check sums (strict build, 100 trials per k; bench/README.md).
#[allow(clippy::excessive_precision)] // reference values typed as the reference printed them
pub const REFERENCE: [(f64, f64, f64, u64); 3] = [
    (295.44579925788821, 525.06674707819877, 2750.8304131105351, 0),
    (-2662.9984556659783, -2427.1939993102965, 5769.8342913454853, 2749),
    (3184.8760572971137, -1592.6934407907354, 9017.4231349740312, 7573),
];

/// ns per robot-step for k robots on the batched kernel: median of `reps` runs of about
/// `target_s` seconds.
pub fn time(model: &Model, k: usize, target_s: f64, reps: usize) -> f64 {
    time_with(model, k, target_s, reps, run_batched)
}

/// As [`time`], with `run` doing the trials (the one-trial kernel: [`run`]).
pub(crate) fn time_with(
    model: &Model,
    k: usize,
    target_s: f64,
    reps: usize,
    run: fn(&Model, usize, u64) -> CheckSums,
) -> f64 {
    let mut n = 20u64;
    let mut el = 0.0;
    while el < 0.3 {
        n *= 2;
        let t0 = Instant::now();
        std::hint::black_box(run(model, k, n));
        el = t0.elapsed().as_secs_f64();
    }
    let n = ((n as f64 * target_s / el) as u64).max(1);
    let mut ns: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let t0 = Instant::now();
            std::hint::black_box(run(model, k, n));
            t0.elapsed().as_secs_f64() * 1e9 / (k as f64 * STEPS as f64 * n as f64)
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    ns[ns.len() / 2]
}
