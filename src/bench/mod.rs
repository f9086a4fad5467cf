//! `mimic bench`: workload W1 (the speed anchor of `bench/README.md`) and the time of
//! one phase-1 generation at 1 and 2 threads.
pub mod evolved;
pub mod generation;
pub mod w1;
