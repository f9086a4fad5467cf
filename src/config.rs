//! Every setting of the model in one struct: the paper's constants and the SPEC's
//! numbered choices (C-n). A run writes this whole struct into its `run.ron`, so any
//! number can be traced back to the model that produced it.

use serde::{Deserialize, Serialize};

/// How the per-step reward of Eq. 3/4 is read (SPEC §7, Choice C-12).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RewardRule {
    /// C-12 (default): pay only for a new best distance, so a trial sums to at most 1.
    NewBestDistance,
    /// The paper's literal Eq. 3/4: every step toward (away from) the light pays;
    /// circling on the spot then out-scores the paper's stated maximum.
    Literal,
}

/// The "moved the wrong way" end rule (SPEC §7, Choice C-8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum WrongWayRule {
    /// C-8 (default): `d_t > d_{t-1}` (phototaxis) / `d_t < d_{t-1}` (antiphototaxis)
    /// for more than `wrong_way_steps` consecutive steps; an equal step breaks the streak.
    DistanceStreak,
    /// Harsher reading: no new best distance for more than `wrong_way_steps` steps.
    NoNewBest,
}

/// The phase-2 gate on the first 32 individual trials (SPEC §8).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Gate {
    /// The paper's formula (default): stop with fitness 0 unless the mean F' > threshold.
    MeanScore(f64),
    /// The paper's gloss: at least this many of the 32 trials successful.
    Successes(u32),
}

/// How long a phase-2 demo-trial lasts (SPEC §8, Choices C-14 and C-16).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DemoLength {
    /// C-14 (default): always the full trial length, so its length carries no cue.
    Full,
    /// C-16: a length drawn from U{min..=max} steps per demo-trial.
    Random {
        /// The shortest demo-trial, steps.
        min: u32,
        /// The longest demo-trial, steps.
        max: u32,
    },
    /// The paper's literal rules: ends on the goal rules and on `ddl > 100 cm`
    /// (lets a learner read the behaviour from the demo's length).
    PaperEarlyEnd,
}

/// How the copy-trial part of the phase-2 fitness is aggregated (SPEC §8, C-15).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum CopyScore {
    /// The paper's form (default): plain sum of the 32 F''' scores.
    Sum,
    /// C-15: 16 × min(phototaxis mean, antiphototaxis mean) per behaviour half, removing
    /// the floor a learner that always does one behaviour earns.
    MinOfBehaviours,
}

/// What phase 2's fitness rewards (docs/model.md, "Phase 2's fitness: paper or
/// controls"). Recorded in every phase-2 run's files and in a replication's summary.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase2Fitness {
    /// The paper's (default): 32 demo/copy pairs with the trained demonstrator, each of
    /// the 8 (behaviour × light × side) combinations 4 times.
    #[default]
    Paper,
    /// Closes the presence cue: per condition, 4 antiphototaxis pairs, 2 phototaxis pairs
    /// and 2 pairs whose demonstrator is a probe (1 still, 1 circling, scripts drawn per
    /// set-up), after which the copy-trial is run and scored as phototaxis, the naive
    /// default. The random-walk probe is kept out of it (the batteries' held-out probe).
    Controls,
}

impl Phase2Fitness {
    fn is_paper(&self) -> bool {
        *self == Phase2Fitness::Paper
    }

    /// "paper" or "controls" (summary.json, reports).
    pub fn name(self) -> &'static str {
        match self {
            Phase2Fitness::Paper => "paper",
            Phase2Fitness::Controls => "controls",
        }
    }
}

/// Which arithmetic computes the headings and bearings of the world step: the one
/// setting of the simulation kernel (docs/model.md, "Kernels"). A run records it in
/// its run.ron and is only ever resumed under it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kernel {
    /// libm's `sincos` and `atan2` (glibc): the bits of the C reference (W1) and of every
    /// run made before this setting existed. Files that do not name a kernel were
    /// written under it.
    Scalar,
    /// `sincos` and `atan2` of `sim::vmath`, vectorised across
    /// the batched kernel's lanes (within a few ulp of libm's), so the whole step runs in
    /// SIMD lanes. The lab and `mimic trial` compute the same bits one trial at a time.
    Batched,
    /// The default for new runs (since 2026-12-22): `Batched`'s world step with the
    /// controller in f32: the CTRNN's parameters, state
    /// and sums in single precision and σ by `brain::sigma32` (within 2·10^-7 of the f64
    /// σ), twice the lanes per vector. Everything else — sensing, noise, motion, contacts,
    /// the rules — is `Batched`'s f64. The same model within sampling error
    /// (docs/speed.md, "Adopting a new kernel"; the comparison in docs/notebook.md); not
    /// the same bits.
    BatchedF32,
}

impl Kernel {
    /// What a file that does not name the kernel was written under.
    pub(crate) fn unnamed() -> Kernel {
        Kernel::Scalar
    }

    /// "scalar", "batched" or "batched-f32", as the CLI spells it.
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Scalar => "scalar",
            Kernel::Batched => "batched",
            Kernel::BatchedF32 => "batched-f32",
        }
    }

    /// Whether the controller runs in f32 (`CtrnnState::step_f32`).
    pub fn f32_brain(self) -> bool {
        self == Kernel::BatchedF32
    }
}

impl std::str::FromStr for Kernel {
    type Err = String;
    fn from_str(s: &str) -> Result<Kernel, String> {
        match s {
            "scalar" | "Scalar" => Ok(Kernel::Scalar),
            "batched" | "Batched" => Ok(Kernel::Batched),
            "batched-f32" | "BatchedF32" => Ok(Kernel::BatchedF32),
            _ => Err(format!("unknown kernel {s:?} (scalar, batched or batched-f32)")),
        }
    }
}

/// All model settings. Field docs cite the SPEC (and the paper's section in brackets).
/// A setting it does not have is refused (`deny_unknown_fields`), so a typo in a config
/// or a run.ron is never dropped silently (`evolve::store` names it to the user).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// §1: world and controller time step, s.
    pub dt: f64,
    /// §1: maximum trial length, steps (60 s).
    pub max_steps: u32,
    /// §3 (C-2): IR look-up table: `None` = generated from Enki's response; `Some(path)`
    /// = a sampled table in evorobotpy2's `.sample` format.
    pub ir_table_file: Option<String>,
    /// §3: IR noise half-width, added uniformly then clamped to \[0,1\] \[§4: 20%\].
    pub ir_noise: f64,
    /// §3: IR range used by the dispersal penalty, cm surface to surface.
    pub ir_range_cm: f64,
    /// §3: ambient-light range, cm.
    pub al_range_cm: f64,
    /// §3: half-width of the ambient-light receptive field, degrees (60° field).
    pub al_half_field_deg: f64,
    /// §3: relative noise on the light distance.
    pub al_distance_noise: f64,
    /// §3 (C-3): noise on the light bearing, as a fraction of a half turn.
    pub al_bearing_noise: f64,
    /// §7: initial light distance range, cm.
    pub d0_min_cm: f64,
    /// The upper end of the initial light distance range, cm.
    pub d0_max_cm: f64,
    /// §7 [Eq. 3 d_min]: phototaxis goal distance, cm.
    pub goal_cm: f64,
    /// §7 [Eq. 4 d_max]: antiphototaxis goal as a multiple of d0.
    pub anti_goal_factor: f64,
    /// §7: every pair of a group starts with a body gap below this, cm.
    pub group_gap_max_cm: f64,
    /// §7: tone onset when d_t ≤ this fraction of d0.
    pub tone_onset_fraction: f64,
    /// §7 (C-7): the tone starts at this step at the latest.
    pub tone_latest_onset: u32,
    /// §7: tone length U{min..=max} steps (3–4 s).
    pub tone_len_min: u32,
    /// The upper end of the tone length range, steps.
    pub tone_len_max: u32,
    /// §7 (C-12).
    pub reward: RewardRule,
    /// §7 (C-8).
    pub wrong_way: WrongWayRule,
    /// §7: more consecutive wrong-way steps than this end a trial.
    pub wrong_way_steps: u32,
    /// §7 \[c_max\]: collisions allowed per robot.
    pub c_max: f64,
    /// §6: population size.
    pub population: usize,
    /// §6: genomes copied unchanged.
    pub elite: usize,
    /// §6 (C-6): probability of one-point crossover.
    pub crossover_prob: f64,
    /// §6: per-gene mutation probability.
    pub mutation_prob: f64,
    /// §6: standard deviation of the Gaussian mutation.
    pub mutation_sigma: f64,
    /// §7 (C-13): the trial set-ups of a generation are shared by all genomes.
    pub shared_setups: bool,
    /// §8: the gate on the first 32 individual trials.
    pub gate: Gate,
    /// §8 (C-14, C-16).
    pub demo_length: DemoLength,
    /// §8 (C-15).
    pub copy_score: CopyScore,
    /// §8 (C-9): demonstrator training tries.
    pub train_tries: u32,
    /// §8 (C-10): demo-trial attempts after demonstrator failures.
    pub demo_attempts: u32,
    /// §8: demo-trial body gap U[min, max], cm.
    pub demo_gap_min_cm: f64,
    /// The upper end of the demo-trial body gap range, cm.
    pub demo_gap_max_cm: f64,
    /// §8 [Eq. 5]: ddl cap, cm.
    pub ddl_cap_cm: f64,
    /// §9 (C-11): the learner "followed" if its distance to the demonstrator at the end
    /// of the demo-trial is at most this, cm.
    pub follow_cm: f64,
    /// §9: initial heading noise in post-evaluation, ± degrees.
    pub post_heading_noise_deg: f64,
    /// §9 (a choice; SPEC is silent): in the Social battery and the sweep, stop a
    /// demo-trial on demonstrator failure and teach again, up to `demo_attempts`
    /// times, as in evolution (C-10). Off (default): the one demo-trial runs its length
    /// whatever the demonstrator does, and a failing demonstrator shows up as E4.
    pub post_demo_retries: bool,
    /// The simulation kernel's arithmetic (see [`Kernel`]); `BatchedF32` for new runs, and
    /// `Scalar` for any file that does not name it.
    #[serde(default = "Kernel::unnamed")]
    pub kernel: Kernel,
    /// What phase 2's fitness rewards: the paper's pairs, or with probe demonstrators
    /// that close the presence cue ([`Phase2Fitness`]). Files that do not name it are
    /// the paper's; it is written only when it is not (so every earlier file keeps its bytes).
    #[serde(default, skip_serializing_if = "Phase2Fitness::is_paper")]
    pub phase2_fitness: Phase2Fitness,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            dt: 0.1,
            max_steps: 600,
            ir_table_file: None,
            ir_noise: 0.2,
            ir_range_cm: 5.0,
            al_range_cm: 150.0,
            al_half_field_deg: 30.0,
            al_distance_noise: 0.05,
            al_bearing_noise: 0.05,
            d0_min_cm: 55.0,
            d0_max_cm: 65.0,
            goal_cm: 5.0,
            anti_goal_factor: 1.5,
            group_gap_max_cm: 1.0,
            tone_onset_fraction: 0.5,
            tone_latest_onset: 560,
            tone_len_min: 30,
            tone_len_max: 40,
            reward: RewardRule::NewBestDistance,
            wrong_way: WrongWayRule::DistanceStreak,
            wrong_way_steps: 25,
            c_max: 20.0,
            population: 80,
            elite: 3,
            crossover_prob: 0.03,
            mutation_prob: 0.08,
            mutation_sigma: 0.1,
            shared_setups: true,
            gate: Gate::MeanScore(0.87),
            demo_length: DemoLength::Full,
            copy_score: CopyScore::Sum,
            train_tries: 5,
            demo_attempts: 3,
            demo_gap_min_cm: 0.5,
            demo_gap_max_cm: 1.0,
            ddl_cap_cm: 100.0,
            follow_cm: 20.0,
            post_heading_noise_deg: 10.0,
            post_demo_retries: false,
            kernel: Kernel::BatchedF32,
            phase2_fitness: Phase2Fitness::Paper,
        }
    }
}

impl Config {
    /// Checks ranges a user could break in a hand-edited `run.ron`.
    pub(crate) fn validate(&self) -> crate::Result<()> {
        let bad = |w: &str| Err(crate::Error::input(format!("config: {w}")));
        // Every number in a range, named in the message (NaN fails every range).
        let reals: [(&str, f64, f64, f64); 22] = [
            ("dt", self.dt, 1e-6, 10.0),
            ("ir_noise", self.ir_noise, 0.0, 1.0),
            ("ir_range_cm", self.ir_range_cm, 0.0, 100.0),
            ("al_range_cm", self.al_range_cm, 0.0, 1e4),
            ("al_half_field_deg", self.al_half_field_deg, 1e-6, 180.0),
            ("al_distance_noise", self.al_distance_noise, 0.0, 1.0),
            ("al_bearing_noise", self.al_bearing_noise, 0.0, 1.0),
            ("d0_min_cm", self.d0_min_cm, 1e-6, 1e4),
            ("d0_max_cm", self.d0_max_cm, 1e-6, 1e4),
            ("goal_cm", self.goal_cm, 0.0, 1e4),
            ("anti_goal_factor", self.anti_goal_factor, 1.0 + 1e-9, 100.0),
            ("group_gap_max_cm", self.group_gap_max_cm, 0.0, 100.0),
            ("tone_onset_fraction", self.tone_onset_fraction, 1e-9, 1.0),
            ("c_max", self.c_max, 1e-9, 1e6),
            ("crossover_prob", self.crossover_prob, 0.0, 1.0),
            ("mutation_prob", self.mutation_prob, 0.0, 1.0),
            ("mutation_sigma", self.mutation_sigma, 0.0, 10.0),
            ("demo_gap_min_cm", self.demo_gap_min_cm, 0.0, 100.0),
            ("demo_gap_max_cm", self.demo_gap_max_cm, 0.0, 100.0),
            ("ddl_cap_cm", self.ddl_cap_cm, 1e-9, 1e4),
            ("follow_cm", self.follow_cm, 0.0, 1e4),
            ("post_heading_noise_deg", self.post_heading_noise_deg, 0.0, 180.0),
        ];
        for (name, v, lo, hi) in reals {
            if !(v >= lo && v <= hi) {
                return bad(&format!("{name} must be in [{lo}, {hi}], not {v}"));
            }
        }
        let ints: [(&str, u64, u64, u64); 8] = [
            ("max_steps", self.max_steps as u64, 1, 100_000),
            ("tone_latest_onset", self.tone_latest_onset as u64, 0, 100_000),
            ("tone_len_min", self.tone_len_min as u64, 1, 100_000),
            ("tone_len_max", self.tone_len_max as u64, 1, 100_000),
            ("wrong_way_steps", self.wrong_way_steps as u64, 0, 100_000),
            ("population", self.population as u64, 2, 100_000),
            ("train_tries", self.train_tries as u64, 1, 10_000),
            ("demo_attempts", self.demo_attempts as u64, 1, 10_000),
        ];
        for (name, v, lo, hi) in ints {
            if !(lo..=hi).contains(&v) {
                return bad(&format!("{name} must be in {lo}..={hi}, not {v}"));
            }
        }
        if self.elite >= self.population {
            return bad(&format!("elite must be below population ({}), not {}", self.population, self.elite));
        }
        match self.gate {
            Gate::MeanScore(t) if !(0.0..=1.0).contains(&t) => {
                return bad(&format!("gate MeanScore must be in [0, 1], not {t}"));
            }
            Gate::Successes(n) if n > 32 => return bad(&format!("gate Successes must be in 0..=32, not {n}")),
            _ => {}
        }
        if self.tone_len_min > self.tone_len_max {
            return bad("tone_len_min exceeds tone_len_max");
        }
        if self.d0_min_cm > self.d0_max_cm {
            return bad("d0_min_cm exceeds d0_max_cm");
        }
        if self.demo_gap_min_cm > self.demo_gap_max_cm {
            return bad("demo_gap_min_cm exceeds demo_gap_max_cm");
        }
        if self.tone_latest_onset as u64 + self.tone_len_max as u64 > self.max_steps as u64 {
            return bad(
                "tone_latest_onset + tone_len_max must not exceed max_steps (every tone trial must hear its tone)",
            );
        }
        if self.goal_cm >= self.d0_min_cm {
            return bad("goal_cm must be below d0_min_cm");
        }
        if let DemoLength::Random { min, max } = self.demo_length {
            if min == 0 || min > max || max > self.max_steps {
                return bad("demo_length Random needs 1 ≤ min ≤ max ≤ max_steps");
            }
        }
        Ok(())
    }

    /// The settings that differ from the SPEC defaults, as `name=value` strings, for
    /// reports that quote numbers.
    pub fn differences_from_default(&self) -> Vec<String> {
        self.differences_from(&Config::default())
    }

    /// The settings of `self` that differ from `base`, as `name=value` strings, in
    /// [`Config::FIELDS`] order; a value is its RON text with every `:` read as `=`
    /// (`demo_length=Random(min=300,max=600)`).
    pub(crate) fn differences_from(&self, base: &Config) -> Vec<String> {
        self.settings()
            .into_iter()
            .zip(base.settings())
            .filter(|((_, a), (_, b))| a != b)
            .map(|((name, v), _)| format!("{name}={}", v.replace(':', "=")))
            .collect()
    }
}

/// [`Config::FIELDS`] and [`Config::settings`] from one list of the settings.
macro_rules! settings {
    ($($f:ident),* $(,)?) => {
        impl Config {
            /// The settings' names, in the struct's (and a run.ron's) order.
            pub(crate) const FIELDS: &'static [&'static str] = &[$(stringify!($f)),*];

            /// Each setting's name and its value as RON text (as in the RON of the whole
            /// struct), in [`Config::FIELDS`] order.
            fn settings(&self) -> Vec<(&'static str, String)> {
                // Exhaustive: a setting added to `Config` but not to this list does not compile.
                let Config { $($f),* } = self;
                vec![$((stringify!($f), ron::to_string($f).unwrap_or_default())),*]
            }
        }
    };
}

settings!(
    dt,
    max_steps,
    ir_table_file,
    ir_noise,
    ir_range_cm,
    al_range_cm,
    al_half_field_deg,
    al_distance_noise,
    al_bearing_noise,
    d0_min_cm,
    d0_max_cm,
    goal_cm,
    anti_goal_factor,
    group_gap_max_cm,
    tone_onset_fraction,
    tone_latest_onset,
    tone_len_min,
    tone_len_max,
    reward,
    wrong_way,
    wrong_way_steps,
    c_max,
    population,
    elite,
    crossover_prob,
    mutation_prob,
    mutation_sigma,
    shared_setups,
    gate,
    demo_length,
    copy_score,
    train_tries,
    demo_attempts,
    demo_gap_min_cm,
    demo_gap_max_cm,
    ddl_cap_cm,
    follow_cm,
    post_heading_noise_deg,
    post_demo_retries,
    kernel,
    phase2_fitness,
);

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn default_is_valid_and_roundtrips() {
        let c = Config::default();
        c.validate().unwrap();
        let s = ron::to_string(&c).unwrap();
        let back: Config = ron::from_str(&s).unwrap();
        assert_eq!(back, c);
        assert!(c.differences_from_default().is_empty());
    }
    #[test]
    fn a_tone_that_cannot_sound_is_refused() {
        let c = Config { max_steps: 500, ..Config::default() };
        assert!(c.validate().unwrap_err().to_string().contains("tone_latest_onset"));
        let ok = Config { max_steps: 500, tone_latest_onset: 460, ..Config::default() };
        ok.validate().unwrap();
    }
    #[test]
    fn differences_name_the_changed_setting() {
        let c = Config { demo_length: DemoLength::Random { min: 300, max: 600 }, ..Config::default() };
        let d = c.differences_from_default();
        assert_eq!(d.len(), 1, "{d:?}");
        assert!(d[0].starts_with("demo_length"), "{d:?}");
    }
    #[test]
    fn settings_are_the_fields_of_the_struct_ron_in_order() {
        // The settings' list and texts are exactly the top-level `name:value` entries of
        // the RON of the whole struct, so `differences_from` reads what a run.ron holds.
        let c = Config {
            ir_table_file: Some("t.sample".into()),
            gate: Gate::Successes(20),
            demo_length: DemoLength::Random { min: 300, max: 600 },
            ir_noise: -0.0,
            phase2_fitness: Phase2Fitness::Controls,
            ..Config::default()
        };
        for c in [Config::default(), c] {
            // The paper's phase-2 fitness is not written (files before it keep their bytes).
            let written = |n: &str| n != "phase2_fitness" || c.phase2_fitness != Phase2Fitness::Paper;
            let whole: Vec<String> =
                c.settings().iter().filter(|(n, _)| written(n)).map(|(n, v)| format!("{n}:{v}")).collect();
            assert_eq!(format!("({})", whole.join(",")), ron::to_string(&c).unwrap());
        }
    }
    #[test]
    fn differences_print_names_and_values() {
        let c = Config {
            population: 16,
            ir_table_file: Some("t.sample".into()),
            gate: Gate::Successes(20),
            demo_length: DemoLength::Random { min: 300, max: 600 },
            ..Config::default()
        };
        assert_eq!(
            c.differences_from_default(),
            [
                "ir_table_file=Some(\"t.sample\")",
                "population=16",
                "gate=Successes(20)",
                "demo_length=Random(min=300,max=600)"
            ]
        );
        assert_eq!(
            Config::default().differences_from(&c),
            ["ir_table_file=None", "population=80", "gate=MeanScore(0.87)", "demo_length=Full"]
        );
        // An unknown setting is refused by name.
        let e = ron::from_str::<Config>("(populaton: 10)").unwrap_err();
        assert!(e.code.to_string().contains("`populaton`"), "{e}");
    }
}
