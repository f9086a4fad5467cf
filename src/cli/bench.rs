//! `mimic bench`: W1 (ns per robot-step, k = 1, 2, 3) with its check sums, one phase-1
//! generation of random and of evolved genomes at 1 and 2 threads, and 200 fresh
//! evaluations of the seeding genome seed-0 — on the batched kernel, under the kernel
//! of `--kernel` (default: batched-f32, the default of new runs).

use mimic::bench::{evolved, generation, w1};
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
    let ev = evolved::eval_seed0(&model, 200, 1)?;
    if a.json {
        println!(
            "{{\"w1_ns_per_robot_step_1\": {:.2}, \"w1_ns_per_robot_step_2\": {:.2}, \"w1_ns_per_robot_step_3\": {:.2}, \"generation_s_threads_1\": {g1:.4}, \"generation_s_threads_2\": {g2:.4}, \"generation_evolved_s_threads_1\": {e1:.4}, \"generation_evolved_s_threads_2\": {e2:.4}, \"eval_seed0_s_threads_1\": {ev:.4}, \"kernel\": \"{kernel}\"}}",
            w[0], w[1], w[2]
        );
    } else {
        println!("phase-1 generation, median of {}:", a.generation_reps);
        println!("  80 random genomes (seed 1):   1 thread {g1:.3} s, 2 threads {g2:.3} s (speed-up {:.2}×)", g1 / g2);
        println!("  seed-0 and 79 mutants:        1 thread {e1:.3} s, 2 threads {e2:.3} s (speed-up {:.2}×)", e1 / e2);
        println!("200 fresh phase-1 evaluations of seed-0, 1 thread: {ev:.3} s");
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
