//! `mimic bench`'s workloads: W1 (the speed anchor of the C reference), phase-1
//! generations and evaluations (`generation`, `evolved`), and the batteries and phase 2
//! on the lab's opening agent (`batteries`).
pub mod batteries;
pub mod evolved;
pub mod generation;
pub mod w1;
