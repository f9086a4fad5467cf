//! The configured model: a `Config` plus the IR table it names, ready to build trials.

use crate::config::{Config, DemoLength};
use crate::sim::ir::IrTable;
use crate::sim::sensors::SensorModel;
use std::sync::Arc;

/// The configured model: the settings ([`Config`]) and the sensor model built from them (the IR
/// table they name), what every trial, evaluation and battery runs. Build one with [`Model::new`].
#[derive(Clone, Debug)]
pub struct Model {
    /// The settings.
    pub cfg: Config,
    /// The sensors: the IR table, the light sensors and their noise, as the settings make them.
    pub sensors: SensorModel,
}

impl Model {
    /// Validates the config and loads (or builds) its IR table.
    /// Its errors are the user's (`Error::Input`): a setting out of range, an IR table
    /// file that is missing, unreadable or not a table.
    pub fn new(cfg: Config) -> crate::Result<Model> {
        cfg.validate()?;
        let table: Arc<IrTable> = match &cfg.ir_table_file {
            None => IrTable::generated(),
            Some(path) => {
                let text = crate::io::read_text(std::path::Path::new(path), "IR table")?;
                let t = IrTable::parse_sample(&text).map_err(|e| e.context(path))?;
                check_ir_table(&t).map_err(|e| e.context(path))?;
                Arc::new(t)
            }
        };
        let sensors = SensorModel::new(&cfg, table);
        Ok(Model { cfg, sensors })
    }

    /// The model the social batteries run (SPEC §9: "1 demo-trial (600 steps, C-14)"):
    /// C-16's random demo length is a training setting, so an agent evolved under it is
    /// tested, like the paper's, with full-length demos. Every other setting is kept.
    pub fn for_batteries(&self) -> Model {
        let mut m = self.clone();
        if let DemoLength::Random { .. } = m.cfg.demo_length {
            m.cfg.demo_length = DemoLength::Full;
        }
        m
    }

    /// The SPEC defaults.
    pub fn default_model() -> Model {
        Model::new(Config::default()).expect("default config is valid")
    }
}

/// What the `.sample` parser takes but the sensors cannot use: a first distance or an
/// interval that is not a finite number of mm (an interval of 0 divides by zero when a
/// gap is looked up), and readings that are not numbers (NaN would reach every IR input).
fn check_ir_table(t: &IrTable) -> crate::Result<()> {
    if !(t.gap0_cm.is_finite() && t.gap0_cm >= 0.0) {
        return Err(crate::Error::input(format!(
            "header: the first distance must be a finite number of mm ≥ 0, not {}",
            t.gap0_cm * 10.0
        )));
    }
    if !(t.gap_step_cm.is_finite() && t.gap_step_cm > 0.0) {
        return Err(crate::Error::input(format!(
            "header: the distance interval must be a finite number of mm > 0, not {}",
            t.gap_step_cm * 10.0
        )));
    }
    if let Some(i) = t.cells.iter().position(|c| c.iter().any(|v| !v.is_finite())) {
        let (d, a) = (i / t.bearings + 1, i % t.bearings + 1);
        return Err(crate::Error::input(format!("TURN block {d}, angle {a}: a reading is not a number")));
    }
    Ok(())
}
