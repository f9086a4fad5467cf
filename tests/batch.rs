//! The batched kernel (`mimic::batch`) gives the one-trial kernel's bits: a phase-1
//! evaluation of random and evolved genomes, and every compiled variant of the lane step.

use mimic::batch::lanes::Lanes;
use mimic::batch::{phase1 as bphase1, rng::seed_state, LANES};
use mimic::brain::{CtrnnState, Genome};
use mimic::config::Kernel;
use mimic::evolve::{ga, store};
use mimic::rng::{key, stream, Purpose};
use mimic::sim::robot::{Body, Pose};
use mimic::sim::world::World;
use mimic::task::demo::Demonstrator;
use mimic::task::{phase1, Trial};
use mimic::Model;
use std::path::Path;

fn genomes() -> Vec<Genome> {
    let mut g: Vec<Genome> =
        (0..5).map(|k| ga::random_genome(&mut stream(11, Purpose::InitialPopulation, &[k]))).collect();
    for s in 0..3 {
        let f = store::load_genome(Path::new(&format!("saved/replications/seed-2026/champions/phase1/seed-{s}.ron")))
            .unwrap();
        g.push(f.genes);
    }
    g.push(store::load_genome(Path::new("saved/replications/seed-2026/champions/phase2/agent-0.ron")).unwrap().genes);
    g
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
}

fn model(kernel: Kernel) -> Model {
    Model::new(mimic::Config { kernel, ..Default::default() }).unwrap()
}

#[test]
fn batched_phase1_fitness_is_the_one_trial_kernels_bits() {
    for kernel in [Kernel::Scalar, Kernel::Batched, Kernel::BatchedF32] {
        phase1_same_bits(&model(kernel));
    }
}

fn phase1_same_bits(model: &Model) {
    let model = model.clone();
    let gs = genomes();
    for generation in [0u64, 7] {
        let setups = phase1::setups(&model, 5, generation, 0);
        let jobs: Vec<bphase1::Job> = gs
            .iter()
            .enumerate()
            .map(|(i, g)| bphase1::Job {
                params: g.decode(model.cfg.dt),
                setups: &setups,
                seed: 5,
                generation,
                index: i as u64,
            })
            .collect();
        // One thread, and two and three sharing one queue of lives (`lives::run_shared`).
        let batched = pool(1).install(|| bphase1::evaluate(&model, &jobs));
        for threads in [2, 3] {
            let shared = pool(threads).install(|| bphase1::evaluate(&model, &jobs));
            let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&shared), bits(&batched), "{:?} gen {generation}: {threads} threads", model.cfg.kernel);
        }
        for (i, g) in gs.iter().enumerate() {
            let one = phase1::evaluate(&model, g, &setups, 5, generation, i as u64);
            assert_eq!(
                batched[i].to_bits(),
                one.to_bits(),
                "{:?} genome {i} gen {generation}: {} vs {one}",
                model.cfg.kernel,
                batched[i]
            );
        }
        // A batch of one gives the same as a batch of many.
        let alone = bphase1::evaluate(&model, &jobs[6..7]);
        assert_eq!(alone[0].to_bits(), batched[6].to_bits());
    }
}

/// Every compiled variant of the lane step ends 8 crowded 3-robot worlds (different
/// genomes, poses and noise, the tone on for a while) on the bits of `Trial::step`.
#[test]
fn lane_step_variants_agree_with_trial() {
    let scalar = lane_steps(&model(Kernel::Scalar));
    let batched = lane_steps(&model(Kernel::Batched));
    let f32_brain = lane_steps(&model(Kernel::BatchedF32));
    assert_ne!(scalar, batched, "the two kernels' arithmetic differs in the last bits");
    assert_ne!(batched, f32_brain, "the f32 controller is not the f64 one");
}

/// The end positions of the lanes (all variants being equal), for comparing kernels.
fn lane_steps(model: &Model) -> Vec<u64> {
    let model = model.clone();
    let gs = genomes();
    let mut lanes = Lanes::<3>::new(model.sensors.clone(), model.cfg.dt);
    let mut trials = Vec::new();
    for l in 0..LANES {
        let params = gs[l % gs.len()].decode(model.cfg.dt);
        let mut r = stream(3, Purpose::SingleTrial, &[l as u64]);
        #[allow(clippy::approx_constant)] // 6.28 is a round range of headings, not τ
        let bodies: Vec<Body> = (0..3)
            .map(|i| {
                let (x, y) = [(-3.75, 0.0), (3.75, 0.0), (0.0, 6.0)][i];
                Body::new(Pose { x, y, theta: mimic::rng::uniform(&mut r, 0.0, 6.28) })
            })
            .collect();
        let light = (40.0 - l as f64, -30.0 + 3.0 * l as f64);
        let seed = key(3, Purpose::SensorNoise, &[l as u64]);
        let world = World::new(model.sensors.clone(), &bodies, light);
        let reset = CtrnnState::reset(&params);
        trials.push(Trial::new(world, [reset; 3], params.clone(), mimic::rng::raw(0), model.cfg.dt));
        // The trial's noise is the stream the lane gets.
        trials[l].noise = <mimic::rng::Rng as rand::SeedableRng>::seed_from_u64(seed);
        lanes.params.set(l, &params);
        for (i, b) in bodies.iter().enumerate() {
            lanes.set_body(l, i, b);
            lanes.set_brain(l, i, &reset);
        }
        lanes.light_x[l] = light.0;
        lanes.light_y[l] = light.1;
        lanes.noise.set(l, seed_state(seed));
        lanes.live[l] = true;
    }
    let mut want = trials.clone();
    for s in 0..600 {
        for t in want.iter_mut() {
            t.tone = (300..335).contains(&s);
            t.step();
        }
    }
    let mut compared = 0;
    for v in 0..3 {
        let mut ln = lanes.clone();
        let mut ran = true;
        for s in 0..600 {
            ln.tone = [if (300..335).contains(&s) { 1.0 } else { 0.0 }; LANES];
            ran = ln.step_variant(v);
            if !ran {
                break;
            }
        }
        if !ran {
            eprintln!("note: lane-step variant {v} is not available on this machine; not compared");
            continue;
        }
        compared += 1;
        for (l, t) in want.iter().enumerate() {
            for i in 0..3 {
                let (b, w) = (ln.body(l, i), t.world.bodies[i]);
                assert_eq!(
                    (b.x.to_bits(), b.y.to_bits(), b.theta.to_bits()),
                    (w.x.to_bits(), w.y.to_bits(), w.theta.to_bits()),
                    "variant {v} lane {l} robot {i}"
                );
                assert_eq!(ln.brain(l, i), t.brains[i], "variant {v} lane {l} robot {i} neurons");
            }
            assert_eq!(ln.collisions[l], t.world.collisions, "variant {v} lane {l}");
            assert_eq!(ln.ir_lookups[l], t.world.ir_lookups, "variant {v} lane {l}");
        }
    }
    assert!(compared >= 1);
    assert!(want.iter().map(|t| t.world.collisions).sum::<u64>() > 0, "the worlds are crowded");
    want.iter().flat_map(|t| t.world.bodies[..3].iter().map(|b| b.x.to_bits())).collect()
}

/// Table 1's groups in lanes count what `group_run` counts, group by group.
#[test]
fn batched_table1_groups_are_group_run() {
    use mimic::posteval::individual::{group_run, group_runs};
    for kernel in [Kernel::Scalar, Kernel::Batched, Kernel::BatchedF32] {
        let m = model(kernel);
        let params = genomes()[8].decode(m.cfg.dt);
        let units: Vec<(bool, usize, u32)> = (0..40).map(|i| (i % 3 != 0, i % 8, 100 + i as u32 / 8)).collect();
        let batched = group_runs(&m, &params, 2027, &units);
        for (u, c) in units.iter().zip(&batched) {
            assert_eq!(*c, group_run(&m, &params, 2027, u.0, u.1, u.2), "{kernel:?} unit {u:?}");
        }
        assert!(batched.iter().map(|c| c.successes).sum::<u64>() > 100);
    }
}

/// A phase-2 evaluation in lanes (the gate, then the pairs as episodes) is
/// `phase2::evaluate`, bit for bit, under both demo-length rules.
#[test]
fn batched_phase2_is_phase2_evaluate() {
    use mimic::batch::phase2 as bphase2;
    use mimic::config::DemoLength;
    use mimic::config::Phase2Fitness::{Controls, Paper};
    use mimic::task::phase2;
    for (kernel, demo_length, phase2_fitness) in [
        (Kernel::Scalar, DemoLength::Full, Paper),
        (Kernel::Batched, DemoLength::Random { min: 300, max: 600 }, Paper),
        (Kernel::Batched, DemoLength::Random { min: 300, max: 600 }, Controls),
        (Kernel::Batched, DemoLength::PaperEarlyEnd, Paper),
        (Kernel::BatchedF32, DemoLength::Random { min: 300, max: 600 }, Paper),
    ] {
        // Every genome passes the gate, so random ones meet failed training and failed
        // demonstrators too. Under `controls` the probes (still, circling) share lanes
        // with the real demonstrators.
        let gate = mimic::config::Gate::Successes(0);
        let m = Model::new(mimic::Config { kernel, demo_length, gate, phase2_fitness, ..Default::default() }).unwrap();
        let gs = genomes();
        let setups = phase2::Setups::new(&m, 8, 3, 0);
        let jobs: Vec<bphase2::Job> = gs
            .iter()
            .enumerate()
            .map(|(i, g)| bphase2::Job {
                params: g.decode(m.cfg.dt),
                setups: &setups,
                seed: 8,
                generation: 3,
                index: i as u64,
            })
            .collect();
        let gates = bphase2::gate(&m, &jobs);
        // Three threads sharing one queue of lives and one of episodes; one and two give
        // the same.
        let all = pool(3).install(|| bphase2::evaluate(&m, &jobs));
        for threads in [1, 2] {
            let again = pool(threads).install(|| bphase2::evaluate(&m, &jobs));
            assert_eq!(format!("{again:?}"), format!("{all:?}"), "{kernel:?}: {threads} threads");
        }
        let mut passed = 0;
        for (i, g) in gs.iter().enumerate() {
            let want = phase2::evaluate(&m, g, &setups, 8, 3, i as u64);
            let got = phase2::finish(&m, &jobs[i].params, &setups, i as u64, &gates[i].0, gates[i].1);
            assert_eq!(format!("{got:?}"), format!("{want:?}"), "{kernel:?} genome {i}: gate in lanes");
            assert_eq!(format!("{:?}", all[i]), format!("{want:?}"), "{kernel:?} genome {i}: pairs in lanes");
            passed += want.gate_passed as u32;
        }
        assert_eq!(passed, gs.len() as u32);
        let kinds: std::collections::HashSet<String> =
            all.iter().flat_map(|e| e.pairs.iter().map(|p| format!("{:?} {}", p.outcome, p.attempts))).collect();
        assert!(kinds.len() >= 4, "pairs end in several ways: {kinds:?}");
    }
}

/// Battery episodes in lanes (Table 2's repetitions, the ghost control, the sweep's cut
/// demos, retried demos) end exactly as `Episode::run` ends them: every summary, score
/// and count, bit for bit.
#[test]
fn battery_episodes_in_lanes_are_episode_run() {
    use mimic::posteval::repetition::{self, RepSource};
    use mimic::task::episode::{Episode, Rules};
    use mimic::task::{Behaviour, Condition};
    fn print(e: &Episode<RepSource>) -> String {
        format!("{:?} {} {:?} {:?} {:?}", e.outcome, e.attempts, e.demo, e.copies, e.copy_scores)
    }
    for (kernel, retries) in
        [(Kernel::Scalar, false), (Kernel::Batched, false), (Kernel::Batched, true), (Kernel::BatchedF32, false)]
    {
        let m = Model::new(mimic::Config { kernel, post_demo_retries: retries, ..Default::default() }).unwrap();
        let gs = genomes();
        for ghost in [false, true] {
            let mut eps = Vec::new();
            for (n, g) in [&gs[8], &gs[6], &gs[1]].into_iter().enumerate() {
                let params = g.decode(m.cfg.dt);
                for rep in 0..6u32 {
                    let b = if rep % 2 == 0 { Behaviour::Phototaxis } else { Behaviour::Antiphototaxis };
                    let c = Condition::ALL[(rep as usize + n) % 4];
                    let src = RepSource { seed: 31, behaviour: b, condition: c, rep };
                    let length = [None, Some(1), Some(40)][(rep as usize / 2 + n) % 3];
                    // A ghost batch is ghosts only; still demonstrators (a per-lane flag)
                    // share their batch with moving ones.
                    // So do the probes whose scripts drive their wheels (circle, walk).
                    let who = match (ghost, (rep as usize + n) % 6) {
                        (true, _) => Demonstrator::Ghost,
                        (false, 2) => Demonstrator::Still,
                        (false, 3) => Demonstrator::StopsAfter(5 + 20 * rep),
                        (false, 4) => Demonstrator::Circle,
                        (false, 5) => Demonstrator::Walk,
                        _ => Demonstrator::Real,
                    };
                    eps.push(repetition::episode(&m, &params, src, who, length));
                    if rep < 2 {
                        let tr = repetition::training(&m, &params, src);
                        let rules = Rules::battery(&m.cfg, who).cut_after(7);
                        eps.push(Episode::taught(&m, &params, rules, src, tr));
                    }
                }
            }
            let want: Vec<String> = eps
                .iter()
                .map(|e| {
                    let mut e = e.clone();
                    e.run();
                    print(&e)
                })
                .collect();
            let mut lanes = eps.clone();
            mimic::batch::episodes::run(&m, &mut lanes);
            for (k, (e, w)) in lanes.iter().zip(&want).enumerate() {
                assert_eq!(&print(e), w, "{kernel:?} ghost {ghost} retries {retries}: episode {k}");
            }
            let copied = lanes.iter().flat_map(|e| &e.copies).filter(|c| c.success).count();
            assert!(copied > 20, "agent 0 copies often ({copied})");
        }
    }
}

/// Which kernel a file means: a run.ron or whole config written before the setting is
/// `Scalar` (what it was computed under), a partial `--config` gets the default for new
/// runs, a file that names one gets it.
#[test]
fn config_files_get_the_kernel_they_were_written_under() {
    let whole = store::load_config(Path::new("saved/replications/seed-2026/config-2.ron")).unwrap();
    assert_eq!(whole.kernel, Kernel::Scalar, "the shipped replication's phase-2 settings");
    let t = tempfile::tempdir().unwrap();
    let part = t.path().join("part.ron");
    std::fs::write(&part, "(population: 40)").unwrap();
    assert_eq!(store::load_config(&part).unwrap().kernel, Kernel::BatchedF32, "the default for new runs");
    std::fs::write(&part, "(population: 40, kernel: Scalar)").unwrap();
    assert_eq!(store::load_config(&part).unwrap().kernel, Kernel::Scalar);
    let info = store::RunDir::new("tests/fixtures/run-before-kernel").load_info().unwrap();
    assert_eq!(
        info.config.kernel,
        Kernel::Scalar,
        "a run made before the setting (the run.ron of the shipped replication's phase-1 run 10)"
    );
}

/// Table 2's repetitions (with the ghost control) and the sweep's lengths in lanes are
/// the one-trial kernel's, repetition for repetition.
#[test]
fn table2_and_sweep_in_lanes_are_the_one_trial_kernels() {
    use mimic::posteval::repetition::{rep_outcome, rep_outcomes, Controls, RepSource};
    use mimic::posteval::sweep::{lengths, lengths_in_lanes};
    use mimic::task::{Behaviour, Condition};
    let m = model(Kernel::Batched).for_batteries();
    let params = genomes()[8].decode(m.cfg.dt);
    let units: Vec<RepSource> = (0..20u32)
        .map(|rep| RepSource {
            seed: 2027,
            behaviour: if rep % 3 == 0 { Behaviour::Phototaxis } else { Behaviour::Antiphototaxis },
            condition: Condition::ALL[rep as usize % 4],
            rep,
        })
        .collect();
    let lanes = rep_outcomes(&m, &params, &units, Controls::GhostAndStill);
    for (u, got) in units.iter().zip(&lanes) {
        assert_eq!(format!("{got:?}"), format!("{:?}", rep_outcome(&m, &params, *u, Controls::GhostAndStill)), "{u:?}");
    }
    let swept = lengths_in_lanes(&m, &params, &units[..5], 12);
    for (u, got) in units.iter().zip(&swept) {
        assert_eq!(format!("{got:?}"), format!("{:?}", lengths(&m, &params, *u, 12)), "{u:?}");
    }
}
