//! The configured model: a `Config` plus the IR table it names, ready to build trials.

use crate::config::{Config, DemoLength};
use crate::sim::ir::IrTable;
use crate::sim::sensors::SensorModel;

#[derive(Clone, Debug)]
pub struct Model {
    pub cfg: Config,
    pub sensors: SensorModel,
}

impl Model {
    /// Validates the config and loads (or builds) its IR table.
    pub fn new(cfg: Config) -> Result<Model, String> {
        cfg.validate()?;
        let table: &'static IrTable = match &cfg.ir_table_file {
            None => IrTable::generated(),
            Some(path) => {
                let text = crate::evolve::store::read_text(std::path::Path::new(path), "IR table")
                    .map_err(|e| e.to_string())?;
                let t = IrTable::parse_sample(&text).map_err(|e| format!("{path}: {e}"))?;
                // One table per process and run: leaking it keeps trials free of lifetimes.
                Box::leak(Box::new(t))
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
