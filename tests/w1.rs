//! Workload W1 (`bench/README.md`): our reading of SPEC §1–5 against the C reference's
//! check sums, 100 trials per k. The integers must match exactly; the float sums match
//! bit for bit with glibc's libm (compared here to 1e-9, as `mimic bench` reports).

use mimic::bench::w1;
use mimic::Model;

#[test]
fn w1_check_sums_equal_the_c_reference() {
    let model = Model::default_model();
    // bench/README.md: IR look-ups per robot-step 0.149 (k = 2) and 0.294 (k = 3).
    let lookups = [0.0, 0.149, 0.294];
    for k in 1..=3 {
        let c = w1::run(&model, k, 100);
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
    assert_eq!(g.0[0], 0.81161215888188476);
    assert_eq!(g.0[68], 0.16355033714890932);
}
