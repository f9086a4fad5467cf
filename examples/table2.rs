//! Table 2 with its controls for a shipped agent, through the library alone: the genome
//! file resolves to its replication's phase-2 settings (as `--genome` does), and the
//! battery prints as `mimic post-eval social --behaviour both --control` prints it.
//!
//! ```text
//! cargo run --release --example table2 [GENOME.ron] [REPS]
//! ```
//! (default: the lab's opening agent, 200 repetitions, seed 7022 as its replication's
//! batteries).

use mimic::genome_source::GenomeSource;
use mimic::posteval::{report, social};
use mimic::task::demo::Demonstrator;
use mimic::task::Behaviour;
use mimic::{BatteryOptions, Model, SocialSpec};
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

fn main() -> mimic::Result<()> {
    let mut args = std::env::args().skip(1);
    let genome = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("saved/replications/seed-7021-controls/champions/phase2/agent-3.ron")
    });
    let reps: u32 = match args.next() {
        Some(r) => r.parse().map_err(|_| mimic::Error::input(format!("REPS must be a whole number, not {r:?}")))?,
        None => 200,
    };
    // The genome and the settings it was evolved under (its replication's config-2.ron).
    let found = GenomeSource::resolve(&genome)?;
    let model = Model::new(found.settings(None, None)?)?;
    let params = found.genome.genes.decode(model.cfg.dt);
    let spec = SocialSpec {
        behaviours: &[Behaviour::Phototaxis, Behaviour::Antiphototaxis],
        demonstrator: Demonstrator::Real,
        control: true,
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let opt = BatteryOptions { reps, seed: 7022, threads };
    let table = social::run(&model, &params, &opt, spec, &AtomicBool::new(false), |_, _| {})?;
    println!("{}", genome.display());
    print!("{}", report::table2(&table));
    Ok(())
}
