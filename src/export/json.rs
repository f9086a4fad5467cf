//! The JSON export (docs/export.md, "JSON"; its schema `schemas/controller.schema.json`):
//! the decoded controller in the model's units, the 69 raw genes with the decoding rule,
//! and the genome's whole `Config`, so that an exported file reads back as a genome
//! ([`read`]: every `--genome` takes it) with the same genes and settings, bit for bit
//! (serde_json writes the shortest decimal that reads back to the same f64, and reads
//! with `float_roundtrip`).

use super::controller::{
    connected, input_name, input_reading, neuron_name, Controller, Role, ACTIVATION, DECODING, MOTOR_OFFSET,
    MOTOR_SCALE, RESET, UPDATE, WHEEL_CM_PER_STEP,
};
use super::FORMAT_VERSION;
use crate::brain::ctrnn::{FIRST_MOTOR, NEURONS, SENSORY};
use crate::brain::genome::Genome;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::evolve::store::GenomeFile;
use crate::phase::Phase;
use serde::{Deserialize, Serialize};

/// What `format` says in every export.
pub(crate) const FORMAT: &str = "mimic-ctrnn-controller";

/// The whole JSON export.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Document {
    pub(crate) format: String,
    pub(crate) format_version: u32,
    pub(crate) mimic_version: String,
    pub(crate) source: Source,
    pub(crate) controller: ControllerDoc,
    pub(crate) genome: GenomeDoc,
    /// Every model setting the genome runs under (docs/model.md), the kernel included.
    pub(crate) config: Config,
}

/// Where the genome came from, and its genome file's record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Source {
    /// The `--genome` path as given.
    pub(crate) path: String,
    /// What it was: genome file, run directory, agent file, exported controller, shipped.
    pub(crate) form: String,
    pub(crate) fitness: Option<f64>,
    pub(crate) generation: Option<u32>,
    pub(crate) phase: Option<Phase>,
    pub(crate) note: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ControllerDoc {
    pub(crate) kind: String,
    pub(crate) neurons: usize,
    /// "f32" (kernel batched-f32) or "f64".
    pub(crate) precision: String,
    pub(crate) kernel: String,
    pub(crate) dt_s: f64,
    pub(crate) activation: String,
    pub(crate) update: String,
    pub(crate) reset: String,
    pub(crate) neuron: Vec<NeuronDoc>,
    pub(crate) weights: WeightsDoc,
    pub(crate) inputs: Vec<InputDoc>,
    pub(crate) outputs: Vec<OutputDoc>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct NeuronDoc {
    pub(crate) index: usize,
    pub(crate) name: String,
    pub(crate) role: String,
    pub(crate) tau_s: f64,
    /// dt/τ, the Euler factor (computed in f64 as dt / τ).
    pub(crate) rate: f64,
    pub(crate) bias: f64,
    pub(crate) gain: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WeightsDoc {
    pub(crate) layout: String,
    /// `matrix[i][j]`: from neuron j to neuron i.
    pub(crate) matrix: Vec<Vec<f64>>,
    /// 1 where neuron j feeds neuron i, else 0.
    pub(crate) connected: Vec<Vec<u8>>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct InputDoc {
    pub(crate) index: usize,
    pub(crate) name: String,
    pub(crate) neuron: usize,
    pub(crate) range: [f64; 2],
    pub(crate) reading: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct OutputDoc {
    pub(crate) neuron: usize,
    pub(crate) wheel: String,
    pub(crate) command: String,
    pub(crate) unit: String,
    pub(crate) range: [f64; 2],
    pub(crate) motor_scale: f64,
    pub(crate) motor_offset: f64,
    pub(crate) wheel_cm_per_s_per_step: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct GenomeDoc {
    /// The 69 genes in [0, 1], SPEC §5 order.
    pub(crate) genes: Vec<f64>,
    pub(crate) decoding: Vec<DecodingDoc>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct DecodingDoc {
    pub(crate) first_gene: usize,
    pub(crate) count: usize,
    pub(crate) meaning: String,
    pub(crate) mapping: String,
}

const LAYOUT: &str = "matrix[i][j] is the weight from neuron j (source, column) to neuron i (target, row); 16 x 16, \
     0 where connected[i][j] is 0: sensory 0-10 and inter 11-13 feed inter 11-13, inter 11-13 feed motor 14-15";

impl Document {
    /// The export of `genome` under `cfg`; `path` and `form` say where it came from.
    pub(crate) fn new(genome: &GenomeFile, cfg: &Config, path: &str, form: &str) -> Document {
        let c = Controller::new(&genome.genes, cfg);
        Document {
            format: FORMAT.into(),
            format_version: FORMAT_VERSION,
            mimic_version: env!("CARGO_PKG_VERSION").into(),
            source: Source {
                path: path.into(),
                form: form.into(),
                fitness: genome.fitness,
                generation: genome.generation,
                phase: genome.phase,
                note: genome.note.clone(),
            },
            controller: controller_doc(&c, cfg),
            genome: GenomeDoc {
                genes: c.genes.clone(),
                decoding: DECODING
                    .iter()
                    .map(|&(first_gene, count, meaning, mapping)| DecodingDoc {
                        first_gene,
                        count,
                        meaning: meaning.into(),
                        mapping: mapping.into(),
                    })
                    .collect(),
            },
            config: cfg.clone(),
        }
    }

    /// Pretty JSON with a final newline.
    pub(crate) fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("an export serialises");
        s.push('\n');
        s
    }

    /// The genome file it records (genes and record, bit for bit) and its settings.
    pub(crate) fn genome_file(&self) -> Result<GenomeFile> {
        Ok(GenomeFile {
            genes: Genome::new(self.genome.genes.clone())?,
            fitness: self.source.fitness,
            generation: self.source.generation,
            phase: self.source.phase,
            note: self.source.note.clone(),
        })
    }
}

fn controller_doc(c: &Controller, cfg: &Config) -> ControllerDoc {
    let (w, gain) = (c.weights(), c.gain());
    ControllerDoc {
        kind: "CTRNN, forward Euler, synchronous".into(),
        neurons: NEURONS,
        precision: c.precision.name().into(),
        kernel: c.kernel.into(),
        dt_s: c.dt,
        activation: ACTIVATION.into(),
        update: UPDATE.into(),
        reset: RESET.into(),
        neuron: (0..NEURONS)
            .map(|i| NeuronDoc {
                index: i,
                name: neuron_name(i),
                role: Role::of(i).name().into(),
                tau_s: c.tau[i],
                rate: c.params.rate[i],
                bias: c.params.bias[i],
                gain: gain[i],
            })
            .collect(),
        weights: WeightsDoc {
            layout: LAYOUT.into(),
            matrix: w.iter().map(|r| r.to_vec()).collect(),
            connected: (0..NEURONS).map(|i| (0..NEURONS).map(|j| connected(i, j) as u8).collect()).collect(),
        },
        inputs: (0..SENSORY)
            .map(|k| InputDoc {
                index: k,
                name: input_name(k).into(),
                neuron: k,
                range: [0.0, 1.0],
                reading: input_reading(k, cfg),
            })
            .collect(),
        outputs: ["left", "right"]
            .iter()
            .enumerate()
            .map(|(k, wheel)| OutputDoc {
                neuron: FIRST_MOTOR + k,
                wheel: (*wheel).into(),
                command: format!("m = {MOTOR_SCALE}*sigma(y_{}) + ({MOTOR_OFFSET})", FIRST_MOTOR + k),
                unit: "motor steps/s (e-puck: 1000 steps per wheel turn)".into(),
                range: [MOTOR_OFFSET, MOTOR_SCALE + MOTOR_OFFSET],
                motor_scale: MOTOR_SCALE,
                motor_offset: MOTOR_OFFSET,
                wheel_cm_per_s_per_step: WHEEL_CM_PER_STEP,
            })
            .collect(),
    }
}

/// Whether `text` is JSON rather than RON (a genome file is a RON struct or list; a
/// JSON export is an object).
pub(crate) fn looks_like(text: &str) -> bool {
    text.trim_start().starts_with('{')
}

/// Reads an exported JSON back: its genome file and its settings. Refused, in one line:
/// JSON that does not parse or is not an export, another format version, a bad gene, or
/// a controller that is not what its genes decode to (an edited weight: mimic runs the
/// genes, so it says so rather than run something else).
pub fn read(text: &str) -> Result<(GenomeFile, Config)> {
    let v: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| Error::input(format!("not valid JSON (line {}, column {}: {e})", e.line(), e.column())))?;
    if v.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
        return Err(Error::input(format!("not a mimic controller export (no \"format\": \"{FORMAT}\")")));
    }
    match v.get("format_version").and_then(|f| f.as_u64()) {
        Some(n) if n == FORMAT_VERSION as u64 => {}
        n => {
            return Err(Error::input(format!(
                "format_version {} is not {FORMAT_VERSION}, the one this mimic reads",
                n.map_or("missing".into(), |n| n.to_string())
            )))
        }
    }
    let doc: Document =
        serde_json::from_value(v).map_err(|e| Error::input(format!("not a valid controller export: {e}")))?;
    let genome = doc.genome_file()?;
    doc.config.validate()?;
    let again = Document::new(&genome, &doc.config, &doc.source.path, &doc.source.form);
    if numbers(&again.controller) != numbers(&doc.controller) {
        return Err(Error::input(
            "its controller is not what its genes decode to (edited?): mimic runs the genes, so change those, or export again",
        ));
    }
    Ok((genome, doc.config))
}

/// What running the controller depends on (its precision and the bits of its numbers),
/// for [`read`]'s check.
fn numbers(c: &ControllerDoc) -> (&str, Vec<u64>) {
    let n = c.neuron.iter().flat_map(|n| [n.tau_s, n.rate, n.bias, n.gain]);
    let w = c.weights.matrix.iter().flatten().copied();
    (&c.precision, std::iter::once(c.dt_s).chain(n).chain(w).map(f64::to_bits).collect())
}
