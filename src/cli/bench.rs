//! `mimic bench`: W1 (ns per robot-step, k = 1, 2, 3) with its check sums, one phase-1
//! generation of random and of evolved genomes at 1 and 2 threads, and 200 fresh
//! evaluations of the seeding genome seed-0 (with its ns per robot-step, the C
//! reference's unit); then, on the lab's opening agent, the decision table, Table 2 with
//! its controls and Table 1 at `--battery-reps`, 100 phase-2 evaluations, one phase-2
//! generation, and a replication's evaluation hours estimated from the generation times
//! — on the batched kernel, under the kernel of `--kernel` (default: batched-f32, the
//! default of new runs).

use mimic::bench::{batteries, evolved, generation, w1};
use mimic::config::Kernel;
use mimic::{Config, Error, Model, Result};

#[derive(clap::Args)]
pub struct Args {
    /// Print one JSON object instead of the tables.
    #[arg(long)]
    json: bool,
    /// Target seconds per timed W1 run (W1 says 3).
    #[arg(long, default_value_t = 3.0)]
    seconds: f64,
    /// Timed runs per k (the median is reported; W1 says 5).
    #[arg(long, default_value_t = 5)]
    reps: usize,
    /// Timed generations per thread count (median).
    #[arg(long, default_value_t = 3)]
    generation_reps: usize,
    /// The simulation kernel: batched-f32 (default), batched (its controller in f64) or
    /// scalar (libm's sincos/atan2; the check sums are then the C reference's bits).
    #[arg(long, default_value = "batched-f32")]
    kernel: Kernel,
    /// Repetitions of the battery workloads (decision table, Table 2 with controls, Table
    /// 1; the replications' batteries run 1000); 0 leaves them out.
    #[arg(long, default_value_t = 1000)]
    battery_reps: u32,
}

pub fn main(a: Args) -> Result<()> {
    if !(a.seconds.is_finite() && a.seconds > 0.0 && a.seconds <= 600.0) {
        return Err(Error::input(format!("--seconds must be in (0, 600], not {}", a.seconds)));
    }
    if a.reps == 0 || a.reps > 1000 || a.generation_reps == 0 || a.generation_reps > 1000 {
        return Err(Error::input("--reps and --generation-reps must be in 1..=1000"));
    }
    let model = Model::new(Config { kernel: a.kernel, ..Config::default() })?;
    let kernel = a.kernel.name();
    let mut w = [0.0; 3];
    if !a.json {
        println!("kernel: {kernel}");
        println!("W1 check sums (100 trials per k) vs the C reference (strict build):");
    }
    for k in 1..=3 {
        let c = w1::run_batched(&model, k, 100);
        let (rx, ry, rt, rc) = w1::REFERENCE[k - 1];
        if !a.json {
            println!(
                "  k={k}: sum_x {:.17} ({}) sum_y {:.17} ({}) sum_th {:.17} ({}) collisions {} ({}) IR look-ups/robot-step {:.4}",
                c.sum_x, same(c.sum_x, rx), c.sum_y, same(c.sum_y, ry), c.sum_theta, same(c.sum_theta, rt),
                c.collisions, if c.collisions == rc { "same" } else { "different" },
                c.ir_lookups as f64 / (100.0 * 600.0 * k as f64)
            );
        }
    }
    if !a.json && a.kernel != Kernel::Scalar {
        println!(
            "  (the {} kernel's sincos/atan2{} differ from libm's in the last bits, so its sums differ; --kernel scalar gives the C reference's)",
            a.kernel.name(),
            if a.kernel.f32_brain() { " and f32 controller" } else { "" }
        );
    }
    if !a.json {
        println!("W1 timing, single thread, median of {} runs of ~{} s:", a.reps, a.seconds);
        println!("  k  ns/robot-step  robot-steps/s");
    }
    for k in 1..=3 {
        w[k - 1] = w1::time(&model, k, a.seconds, a.reps);
        if !a.json {
            println!("  {k}  {:>13.1}  {:>13.3e}", w[k - 1], 1e9 / w[k - 1]);
        }
    }
    let g1 = generation::time(&model, 1, a.generation_reps)?;
    let g2 = generation::time(&model, 2, a.generation_reps)?;
    let e1 = evolved::generation(&model, 1, a.generation_reps)?;
    let e2 = evolved::generation(&model, 2, a.generation_reps)?;
    let mut ev = 0.0;
    let mut evt = batteries::timed(|| {
        ev = evolved::eval_seed0(&model, 200, 1)?;
        Ok(())
    })?;
    evt.seconds = ev;
    // The batteries and phase 2, on the opening agent under its own phase-2 settings.
    let m2 = batteries::model(a.kernel)?;
    let p2g1 = batteries::phase2_generation(&m2, 1, a.generation_reps)?;
    let p2g2 = batteries::phase2_generation(&m2, 2, a.generation_reps)?;
    let p2e = batteries::phase2_evals(&m2, 100, 2)?;
    let r = a.battery_reps;
    let bat = |f: fn(&Model, u32, usize) -> Result<batteries::Timed>| -> Result<Option<[batteries::Timed; 2]>> {
        if r == 0 {
            return Ok(None);
        }
        Ok(Some([f(&m2, r, 1)?, f(&m2, r, 2)?]))
    };
    let dec = bat(batteries::decision)?;
    let t2 = bat(batteries::table2_control)?;
    let t1 = bat(batteries::table1)?;
    // A replication's evaluation time: the shipped plan's generations (12 runs × 2,000 of
    // phase 1, 12 × 3,000 of phase 2) at the evolved populations' 2-thread generation
    // times; batteries and I/O not included.
    let hours = (12.0 * 2000.0 * e2 + 12.0 * 3000.0 * p2g2) / 3600.0;
    if a.json {
        let mut o = format!(
            "{{\"w1_ns_per_robot_step_1\": {:.2}, \"w1_ns_per_robot_step_2\": {:.2}, \"w1_ns_per_robot_step_3\": {:.2}, \"generation_s_threads_1\": {g1:.4}, \"generation_s_threads_2\": {g2:.4}, \"generation_evolved_s_threads_1\": {e1:.4}, \"generation_evolved_s_threads_2\": {e2:.4}, \"eval_seed0_s_threads_1\": {ev:.4}",
            w[0], w[1], w[2]
        );
        o += &format!(
            ", \"eval_seed0_ns_per_robot_step\": {:.2}, \"eval_seed0_lane_occupancy\": {:.4}",
            evt.ns_per_robot_step(),
            evt.counts.occupancy()
        );
        o += &format!(
            ", \"phase2_generation_s_threads_1\": {p2g1:.4}, \"phase2_generation_s_threads_2\": {p2g2:.4}, \"phase2_evals_100_s_threads_2\": {:.4}, \"phase2_lane_occupancy\": {:.4}",
            p2e.seconds,
            p2e.counts.occupancy()
        );
        for (name, t) in [("decision", &dec), ("table2_control", &t2), ("table1", &t1)] {
            if let Some([one, two]) = t {
                o += &format!(
                    ", \"{name}_s_threads_1\": {:.4}, \"{name}_s_threads_2\": {:.4}, \"{name}_ns_per_robot_step\": {:.2}, \"{name}_lane_occupancy\": {:.4}",
                    one.seconds,
                    two.seconds,
                    one.ns_per_robot_step(),
                    one.counts.occupancy()
                );
            }
        }
        o +=
            &format!(", \"battery_reps\": {r}, \"replication_hours_estimate\": {hours:.3}, \"kernel\": \"{kernel}\"}}");
        println!("{o}");
    } else {
        println!("phase-1 generation, median of {}:", a.generation_reps);
        println!("  80 random genomes (seed 1):   1 thread {g1:.3} s, 2 threads {g2:.3} s (speed-up {:.2}×)", g1 / g2);
        println!("  seed-0 and 79 mutants:        1 thread {e1:.3} s, 2 threads {e2:.3} s (speed-up {:.2}×)", e1 / e2);
        println!(
            "200 fresh phase-1 evaluations of seed-0, 1 thread: {ev:.3} s ({:.1} ns per robot-step, lanes {:.1} % full)",
            evt.ns_per_robot_step(),
            100.0 * evt.counts.occupancy()
        );
        println!("the lab's opening agent (shipped/7021-controls/agent-3), its phase-2 settings:");
        println!(
            "  phase-2 generation of it and 79 mutants: 1 thread {p2g1:.3} s, 2 threads {p2g2:.3} s (speed-up {:.2}×)",
            p2g1 / p2g2
        );
        println!(
            "  100 fresh phase-2 evaluations, 2 threads: {:.3} s (lanes {:.1} % full)",
            p2e.seconds,
            100.0 * p2e.counts.occupancy()
        );
        for (name, t) in [("decision table", &dec), ("Table 2 + controls", &t2), ("Table 1", &t1)] {
            if let Some([one, two]) = t {
                println!(
                    "  {name}, {r} reps: 1 thread {:.2} s, 2 threads {:.2} s (speed-up {:.2}×); {:.1} ns per robot-step, lanes {:.1} % full",
                    one.seconds,
                    two.seconds,
                    one.seconds / two.seconds,
                    one.ns_per_robot_step(),
                    100.0 * one.counts.occupancy()
                );
            }
        }
        println!(
            "a replication's evaluations (12 × 2,000 phase-1 and 12 × 3,000 phase-2 generations at the 2-thread times above): {hours:.2} h"
        );
    }
    Ok(())
}

fn same(a: f64, b: f64) -> &'static str {
    if a == b {
        "same bits"
    } else if (a - b).abs() <= 1e-9 * b.abs().max(1.0) {
        "same to 1e-9"
    } else {
        "different"
    }
}
