//! The lab's trial is the batched kernel's (moved here from tests/batch.rs with the lab).

use mimic::config::Kernel;
use mimic::evolve::store;
use mimic::rng::{key, stream, Purpose};
use mimic::Model;
use std::path::Path;

fn model(kernel: Kernel) -> Model {
    Model::new(mimic::Config { kernel, ..Default::default() }).unwrap()
}

/// The lab steps one trial at a time (`tui::stepper::build`, the trial `mimic trial`
/// records); the same trial as one lane of a batched run ends on the same bits, under
/// either kernel: what the lab shows is what the batched kernel scores.
#[test]
fn a_lab_trial_is_the_batched_kernels_trial() {
    use crate::tui::stepper::{build, LightPlace, TrialSpec};
    use mimic::batch::lives::{self, Lives, TrialSpec as Spec};
    use mimic::brain::CtrnnParams;
    use mimic::task::{setup, TrialKind};
    struct One(CtrnnParams, Spec);
    impl Lives for One {
        fn count(&self) -> usize {
            1
        }
        fn params(&self, _: usize) -> &CtrnnParams {
            &self.0
        }
        fn trials(&self, _: usize) -> usize {
            1
        }
        fn trial(&self, _: usize, _: usize) -> Spec {
            self.1
        }
    }
    let genome = store::load_genome(Path::new("saved/replications/seed-2026/champions/phase2/agent-0.ron")).unwrap();
    for kernel in [Kernel::Scalar, Kernel::Batched, Kernel::BatchedF32] {
        let m = model(kernel);
        for (robots, kind, seed) in
            [(3, TrialKind::Phototaxis, 4u64), (2, TrialKind::Tone, 5), (1, TrialKind::Antiphototaxis, 6)]
        {
            let spec = TrialSpec { genome: 0, robots, kind, light: LightPlace::Front, seed, ..TrialSpec::default() };
            let mut lab = build(&m, &genome, &spec);
            while !lab.step() {}
            let (info, last) = (lab.info(), lab.record());
            let mut rng = stream(seed, Purpose::SingleTrial, &[robots as u64, 0]);
            let s = if robots == 1 {
                setup::facing(&m.cfg, true, &mut rng)
            } else {
                setup::individual(&m.cfg, robots, &mut rng)
            };
            let one = One(
                genome.genes.decode(m.cfg.dt),
                Spec { setup: s, kind, noise_seed: key(seed, Purpose::SingleTrial, &[robots as u64, 1]) },
            );
            let o = match robots {
                1 => lives::run::<1, _>(&m, &one),
                2 => lives::run::<2, _>(&m, &one),
                _ => lives::run::<3, _>(&m, &one),
            }[0][0];
            assert_eq!(o.steps, last.step, "{kernel:?} {robots} robots: steps");
            assert_eq!(Some(o.score.to_bits()), info.score.map(f64::to_bits), "{kernel:?} {robots} robots: score");
            assert_eq!(Some(format!("{:?}", o.end)), info.end, "{kernel:?} {robots} robots: end");
            assert!(o.steps > 20, "a real trial ({} steps)", o.steps);
        }
    }
}
