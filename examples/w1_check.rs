//! W1 check sums only (100 trials per k), like `w1_strict check` of the C reference:
//! a fixed amount of work for instruction counting (`valgrind --tool=callgrind`).
use mimic::bench::w1;
use mimic::Model;

fn main() {
    let model = Model::default_model();
    for k in 1..=3 {
        let c = w1::run(&model, k, 100);
        println!(
            "k={k} sum_x {:.17} sum_y {:.17} sum_th {:.17} collisions {}",
            c.sum_x, c.sum_y, c.sum_theta, c.collisions
        );
    }
}
