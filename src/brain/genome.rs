//! 69 genes in \[0,1\] ↔ CTRNN parameters: the SPEC §5 table, in one place.
//! The gene order is part of every saved file.

use super::ctrnn::{CtrnnParams, INTER, MOTOR_LANE, NEURONS, SENSORY};
use serde::{Deserialize, Serialize};

/// Genes in a genome (SPEC §5): 69 values in [0, 1].
pub const GENES: usize = 69;
/// First gene of each block (SPEC §5).
pub(crate) const SENS_TO_INTER: usize = 0;
pub(crate) const INTER_TO_INTER: usize = 33;
pub(crate) const INTER_TO_MOTOR: usize = 42;
pub(crate) const TAU: usize = 48;
pub(crate) const SENSORY_BIAS: usize = 64;
pub(crate) const INTER_BIAS: usize = 65;
pub(crate) const GAIN: usize = 68;

/// 69 genes, each in \[0,1\]: built only through [`Genome::new`]'s check (deserializing
/// one runs it too), so every `Genome` decodes. On disk it is the bare list of genes.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(try_from = "Vec<f64>")]
pub struct Genome(Vec<f64>);

impl Serialize for Genome {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(s)
    }
}

/// Why a list of genes is not a genome: a fault of the file it came from (so an input
/// error, exit code 2, once it reaches the library's `Error`).
#[derive(thiserror::Error, Debug, Clone, PartialEq)]
pub enum GenomeError {
    /// The genome does not have 69 genes: how many it has.
    #[error("a genome has {GENES} genes, this one has {0}")]
    Length(usize),
    /// A gene outside [0, 1]: its index and its value.
    #[error("gene {0} is {1}, outside [0,1]")]
    OutOfRange(usize, f64),
}

impl From<GenomeError> for crate::Error {
    fn from(e: GenomeError) -> crate::Error {
        crate::Error::input(e.to_string())
    }
}

impl TryFrom<Vec<f64>> for Genome {
    type Error = GenomeError;
    fn try_from(genes: Vec<f64>) -> Result<Genome, GenomeError> {
        Genome::new(genes)
    }
}

impl Genome {
    /// Checks length and range; the error names what is wrong.
    pub fn check(genes: &[f64]) -> Result<(), GenomeError> {
        if genes.len() != GENES {
            return Err(GenomeError::Length(genes.len()));
        }
        if let Some((i, g)) = genes.iter().enumerate().find(|(_, g)| !(0.0..=1.0).contains(*g)) {
            return Err(GenomeError::OutOfRange(i, *g));
        }
        Ok(())
    }

    /// A genome of `genes`, checked: 69 values, each in [0, 1].
    pub fn new(genes: Vec<f64>) -> Result<Genome, GenomeError> {
        Genome::check(&genes)?;
        Ok(Genome(genes))
    }

    /// The genes, in the SPEC §5 order.
    pub fn genes(&self) -> &[f64] {
        &self.0
    }

    /// SPEC §5 with the controller's dt folded into the rates (dt/τ).
    pub fn decode(&self, dt: f64) -> CtrnnParams {
        let x = &self.0;
        let mut w_sens = [[0.0; 4]; SENSORY];
        for (j, row) in w_sens.iter_mut().enumerate() {
            for (i, w) in row.iter_mut().take(INTER).enumerate() {
                *w = -8.0 + 16.0 * x[SENS_TO_INTER + j * 3 + i];
            }
        }
        let mut w_inter = [[0.0; 8]; INTER];
        for (j, row) in w_inter.iter_mut().enumerate() {
            for i in 0..INTER {
                row[i] = -8.0 + 16.0 * x[INTER_TO_INTER + j * 3 + i];
            }
            for i in 0..2 {
                row[MOTOR_LANE + i] = -10.0 + 20.0 * x[INTER_TO_MOTOR + j * 2 + i];
            }
        }
        let mut rate = [0.0; NEURONS];
        for (n, r) in rate.iter_mut().enumerate() {
            *r = dt / tau(x[TAU + n]);
        }
        let mut bias = [0.0; NEURONS];
        for b in bias.iter_mut().take(SENSORY) {
            *b = -4.0 + 2.0 * x[SENSORY_BIAS];
        }
        for i in 0..INTER {
            bias[SENSORY + i] = -5.0 + 10.0 * x[INTER_BIAS + i];
        }
        CtrnnParams { rate, bias, gain: 1.0 + 12.0 * x[GAIN], w_sens, w_inter }
    }
}

/// τ = 10^(−1 + 2.6x) ∈ [0.1, 10^1.6].
pub(crate) fn tau(x: f64) -> f64 {
    10f64.powf(-1.0 + 2.6 * x)
}

#[cfg(test)]
mod tests {
    use super::*;
    fn at(v: f64) -> CtrnnParams {
        Genome::new(vec![v; GENES]).unwrap().decode(0.1)
    }
    #[test]
    fn every_block_at_0_half_1() {
        for (x, w8, w10, t, sb, ib, g) in [
            (0.0, -8.0, -10.0, 0.1, -4.0, -5.0, 1.0),
            (0.5, 0.0, 0.0, 10f64.powf(0.3), -3.0, 0.0, 7.0),
            (1.0, 8.0, 10.0, 10f64.powf(1.6), -2.0, 5.0, 13.0),
        ] {
            let p = at(x);
            assert!((0..14).all(|j| (0..3).all(|i| p.w_in(j, i) == w8)), "x={x}");
            assert!((0..3).all(|j| (0..2).all(|i| p.w_out(j, i) == w10)), "x={x}");
            assert!(p.rate.iter().all(|&r| (r - 0.1 / t).abs() < 1e-12), "x={x}");
            assert!(p.bias[..11].iter().all(|&b| b == sb), "x={x}");
            assert!(p.bias[11..14].iter().all(|&b| b == ib), "x={x}");
            assert!(p.bias[14..].iter().all(|&b| b == 0.0), "C-4: motors have no bias");
            assert_eq!(p.gain, g);
        }
    }
    #[test]
    #[allow(clippy::identity_op)] // gene indices as the table writes them (`+ 0`, `1 *`)
    fn gene_indices_follow_the_table() {
        let mut genes = vec![0.5; GENES];
        genes[2 * 3 + 1] = 1.0; // sensory 2 → inter 12
        genes[33 + 2 * 3 + 0] = 1.0; // inter 13 → inter 11
        genes[42 + 1 * 2 + 1] = 1.0; // inter 12 → motor 15
        genes[48 + 15] = 0.0; // τ of neuron 15
        genes[65 + 2] = 1.0; // bias of inter 13
        let p = Genome::new(genes).unwrap().decode(0.1);
        assert_eq!(p.w_in(2, 1), 8.0);
        assert_eq!(p.w_in(13, 0), 8.0);
        assert_eq!(p.w_in(2, 0), 0.0);
        assert_eq!(p.w_out(1, 1), 10.0);
        assert!((p.rate[15] - 1.0).abs() < 1e-12);
        assert_eq!(p.bias[13], 5.0);
    }
    #[test]
    fn rejects_bad_genomes() {
        assert!(Genome::new(vec![0.5; 68]).unwrap_err().to_string().contains("68"));
        let mut g = vec![0.5; GENES];
        g[7] = 1.5;
        assert!(Genome::new(g).unwrap_err().to_string().contains("gene 7"));
    }
    #[test]
    fn deserializing_checks_and_the_format_is_the_bare_list() {
        let list = format!("[{}]", vec!["0.5"; GENES].join(","));
        let g: Genome = ron::from_str(&list).unwrap();
        assert_eq!(ron::to_string(&g).unwrap(), ron::to_string(&vec![0.5; GENES]).unwrap());
        assert!(ron::from_str::<Genome>("[0.5]").unwrap_err().to_string().contains("69"));
        let mut bad = vec![0.5; GENES];
        bad[3] = 2.0;
        assert!(ron::from_str::<Genome>(&ron::to_string(&bad).unwrap()).unwrap_err().to_string().contains("gene 3"));
    }
}
