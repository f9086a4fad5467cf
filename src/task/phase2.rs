//! Phase 2 (SPEC §8): placeholder until the phase-2 evaluation lands (issue #3).

use crate::brain::Genome;
use crate::model::Model;

/// False until phase 2 is implemented; `evolve::run::create` refuses phase 2 meanwhile.
pub const IMPLEMENTED: bool = false;

pub struct Setups;

impl Setups {
    pub fn new(_model: &Model, _seed: u64, _generation: u64, _salt: u64) -> Setups {
        Setups
    }
}

pub struct Evaluation {
    pub fitness: f64,
}

pub fn evaluate(
    _model: &Model,
    _genome: &Genome,
    _setups: &Setups,
    _seed: u64,
    _generation: u64,
    _index: u64,
) -> Evaluation {
    Evaluation { fitness: 0.0 }
}
