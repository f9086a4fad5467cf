//! Workload W1 (`bench/README.md`): our reading of SPEC §1–5 against the C reference's
//! check sums, 100 trials per k. The integers must match exactly; the float sums match
//! bit for bit with glibc's libm (compared here to 1e-9, as `mimic bench` reports).

#![allow(clippy::excessive_precision)] // the reference sums and genes, typed as the C reference prints them

use mimic::bench::w1;
use mimic::config::Kernel;
use mimic::{Config, Model};

fn model(kernel: Kernel) -> Model {
    Model::new(Config { kernel, ..Config::default() }).unwrap()
}

#[test]
fn w1_check_sums_equal_the_c_reference() {
    if !mimic::libm_bits::pinned_test_can_run("W1's check sums (the C reference's, made with this glibc)") {
        return;
    }
    // The C reference computes with libm: the scalar kernel, one trial at a time and in
    // lanes.
    let model = model(Kernel::Scalar);
    // bench/README.md: IR look-ups per robot-step 0.149 (k = 2) and 0.294 (k = 3).
    let lookups = [0.0, 0.149, 0.294];
    for (k, run) in [1, 2, 3]
        .into_iter()
        .flat_map(|k| [(k, w1::run as fn(&Model, usize, u64) -> w1::CheckSums), (k, w1::run_batched)])
    {
        let c = run(&model, k, 100);
        let (x, y, th, coll) = w1::REFERENCE[k - 1];
        assert_eq!(c.collisions, coll, "k={k} collisions");
        for (name, got, want) in [("sum_x", c.sum_x, x), ("sum_y", c.sum_y, y), ("sum_theta", c.sum_theta, th)] {
            assert!((got - want).abs() <= 1e-9 * want.abs().max(1.0), "k={k} {name}: {got:.17} vs C {want:.17}");
            if got != want {
                eprintln!("note: k={k} {name} equals the C reference to 1e-9 but not bit for bit");
            }
        }
        let per = c.ir_lookups as f64 / (100.0 * 600.0 * k as f64);
        assert!((per - lookups[k - 1]).abs() < 5e-4, "k={k} IR look-ups per robot-step {per}");
    }
}

/// Under the batched kernel, W1 in lanes gives the one-trial kernel's bits (100 trials:
/// 12 full batches and a part-filled one), and the same integers as the scalar kernel
/// to within a few collisions: the kernels differ in the last bits of headings and
/// bearings, which chaos amplifies over 600 steps, not in the model.
#[test]
fn w1_batched_kernel_lanes_match_one_trial() {
    let m = model(Kernel::Batched);
    for k in 1..=3 {
        let (a, b) = (w1::run(&m, k, 100), w1::run_batched(&m, k, 100));
        assert_eq!(
            (a.sum_x.to_bits(), a.sum_y.to_bits(), a.sum_theta.to_bits(), a.collisions, a.ir_lookups),
            (b.sum_x.to_bits(), b.sum_y.to_bits(), b.sum_theta.to_bits(), b.collisions, b.ir_lookups),
            "k={k}"
        );
        let per = b.ir_lookups as f64 / (100.0 * 600.0 * k as f64);
        let want = [0.0, 0.149, 0.294][k - 1];
        assert!((per - want).abs() < 0.03, "k={k} IR look-ups per robot-step {per} (scalar {want})");
    }
}

#[test]
fn w1_reference_is_the_readme_table() {
    // The numbers of bench/README.md, typed in again so an edit of either is caught.
    let readme = [
        (295.44579925788821, 525.06674707819877, 2750.8304131105351, 0),
        (-2662.9984556659783, -2427.1939993102965, 5769.8342913454853, 2749),
        (3184.8760572971137, -1592.6934407907354, 9017.4231349740312, 7573),
    ];
    assert_eq!(w1::REFERENCE, readme);
    let g = w1::genome();
    assert_eq!(g.genes()[0], 0.81161215888188476);
    assert_eq!(g.genes()[68], 0.16355033714890932);
}
