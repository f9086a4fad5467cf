//! A battery split over machines: slice K of N of the repetitions is evaluated on its own
//! (`--chunk K/N`) and saved as a partial result holding only integer counts; merging the N
//! partials adds the counts and builds the table exactly as one machine does, so the
//! printed table and CSV are the same bytes. Trials are keyed by repetition index, never by
//! machine, thread or slice, so a slice evaluates exactly the trials the whole battery would.

use super::{individual, repetition, report, social, sweep, Options};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::evolve::store::FORMAT_VERSION;
use crate::task::Behaviour;
use serde::{Deserialize, Serialize};
use std::ops::Range;

impl Counts {
    /// A Table-2 slice's counts (of a battery with the trained demonstrator).
    pub fn social(spec: social::Spec, counts: &[social::GroupCounts]) -> Counts {
        let control = spec.control;
        Counts::Social {
            behaviours: spec.behaviours.to_vec(),
            control,
            counts: counts.iter().map(|g| (g.real, g.ghost)).collect(),
            still: if control { counts.iter().map(|g| g.still).collect() } else { vec![] },
        }
    }
}

/// Which battery, with its settings, and the counts of one slice.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Counts {
    /// Per condition F, B, per group.
    Individual(Vec<Vec<individual::Counts>>),
    /// Per behaviour, per group, (real, ghost), and with `control` the still
    /// demonstrator's per group (absent from partials written before that control, which
    /// `check` then refuses).
    Social {
        /// The behaviours run, in order.
        behaviours: Vec<Behaviour>,
        /// The ghost and still controls were run too.
        control: bool,
        /// Per behaviour and group: the counts with the demonstrator as trained and with a ghost.
        counts: Vec<(social::Counts, social::Counts)>,
        /// Per behaviour and group: the still demonstrator's counts (empty without `control`).
        #[serde(default)]
        still: Vec<social::Counts>,
    },
    /// Per behaviour, per group, per L.
    Sweep {
        /// The behaviours run, in order.
        behaviours: Vec<Behaviour>,
        /// The longest demo length L swept (L = 1..=max_len).
        max_len: u32,
        /// Per behaviour, per group FL FR BL BR, per L: the copy-trial counts.
        counts: Vec<Vec<sweep::Counts>>,
    },
}

/// One slice of a battery: a `--out-partial` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    /// The saved-file format version it was written in
    /// ([`FORMAT_VERSION`]).
    pub format: u32,
    /// The mimic version that wrote it.
    pub mimic_version: String,
    /// The genome evaluated (informational: its file).
    pub genome_file: String,
    /// Its genes and the model settings: slices of different genomes or settings never merge.
    pub genes: Vec<f64>,
    /// The model settings the battery ran with.
    pub config: Config,
    /// The battery's seed.
    pub seed: u64,
    /// Repetitions of the whole battery.
    pub reps: u32,
    /// This is slice `chunk` of `chunks`: repetitions `first_rep..end_rep`.
    pub chunk: u32,
    /// The number of slices the repetitions are cut into.
    pub chunks: u32,
    /// The first repetition of this slice.
    pub first_rep: u32,
    /// One past this slice's last repetition.
    pub end_rep: u32,
    /// Which battery, with its settings, and this slice's counts.
    pub counts: Counts,
}

/// A slice's per-cluster sums of one count (`interval`): `clusters` of the `want`
/// expected, each of `m` trials, and each count's Σ y² possible. A cluster's count lies in
/// 0..=m, so y ≤ Σ y² ≤ m·y.
fn check_spread(what: &str, clusters: u64, want: u64, m: u64, ys: &[u64], sq: &[u64]) -> Result<()> {
    if want > 0 && clusters == 0 {
        return Err(Error::input(format!(
            "{what}: no per-repetition sums (written by a mimic before the 95 % intervals): evaluate the slice again"
        )));
    }
    if clusters != want {
        return Err(Error::input(format!("{what}: {clusters} repetitions counted, {want} expected")));
    }
    for (y, q) in ys.iter().zip(sq) {
        if q < y || *q > m.saturating_mul(*y) {
            return Err(Error::input(format!(
                "{what}: a sum of squares {q} is impossible for a count of {y} in clusters of {m}"
            )));
        }
    }
    Ok(())
}

/// Parses `K/N` (K in 0..N).
pub fn parse_chunk(s: &str) -> Result<(u32, u32)> {
    let bad = || Error::input(format!("--chunk {s:?}: expected K/N with 0 ≤ K < N, e.g. 0/8"));
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (u32, u32) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if n == 0 || k >= n {
        return Err(bad());
    }
    Ok((k, n))
}

/// The repetitions of slice `k` of `n` (slices differ in size by at most one).
pub fn slice(reps: u32, k: u32, n: u32) -> Range<u32> {
    let at = |i: u32| (reps as u64 * i as u64 / n as u64) as u32;
    at(k)..at(k + 1)
}

impl Partial {
    /// Everything but the slice and its counts: what must agree for two slices to merge.
    fn identity(&self) -> (u32, &[f64], &Config, u64, u32, u32, String) {
        let kind = match &self.counts {
            Counts::Individual(_) => "individual".to_string(),
            Counts::Social { behaviours, control, .. } => format!("social {behaviours:?} control {control}"),
            Counts::Sweep { behaviours, max_len, .. } => format!("sweep {behaviours:?} L 1..{max_len}"),
        };
        (self.format, &self.genes, &self.config, self.seed, self.reps, self.chunks, kind)
    }

    /// What a partial file must be before it is merged: this format, a whole genome and
    /// valid settings, a slice of at most `MAX_REPS` repetitions in 1..=reps chunks, counts
    /// of the battery's shape (conditions × groups, behaviours × conditions, × L), and
    /// counts that add up: every trial a success or one failure class, `reps_in_slice × 8`
    /// copy-trials per Table-2 group (0 for an absent control) and per sweep length.
    /// `Err` says what is wrong, for the caller to name the file.
    pub(crate) fn check(&self) -> Result<()> {
        if self.format != FORMAT_VERSION {
            return Err(Error::input(format!(
                "format {} (written by mimic {}); this mimic {} reads format {FORMAT_VERSION}",
                self.format,
                self.mimic_version,
                env!("CARGO_PKG_VERSION")
            )));
        }
        crate::brain::Genome::check(&self.genes).map_err(|e| Error::from(e).context("genes"))?;
        self.config.validate()?;
        let max = super::MAX_REPS;
        if self.reps == 0 || self.reps > max {
            return Err(Error::input(format!("reps {} outside 1..={max}", self.reps)));
        }
        if self.chunks == 0 || self.chunks > self.reps {
            return Err(Error::input(format!("chunks {} outside 1..={} (the reps)", self.chunks, self.reps)));
        }
        let n = (self.end_rep.saturating_sub(self.first_rep)) as u64;
        let copies = n * repetition::COPIES as u64;
        match &self.counts {
            Counts::Individual(c) => {
                if c.len() != 2 || c.iter().any(|g| g.len() != individual::GROUPS) {
                    return Err(Error::input(format!(
                        "Table 1 counts must be 2 conditions × {} groups",
                        individual::GROUPS
                    )));
                }
                for (i, k) in c.iter().flatten().enumerate() {
                    if k.successes + k.e1 + k.e2 != k.scored {
                        return Err(Error::input(format!(
                            "Table 1 count {i}: S + E1 + E2 = {} ≠ {} scored",
                            k.successes + k.e1 + k.e2,
                            k.scored
                        )));
                    }
                    let m = (individual::GROUP_TRIALS - 1) as u64;
                    check_spread(&format!("Table 1 count {i}"), k.runs, n, m, &k.classes(), &k.sq)?;
                }
            }
            Counts::Social { behaviours, control, counts, still } => {
                if behaviours.is_empty() || counts.len() != behaviours.len() * 4 {
                    return Err(Error::input(format!(
                        "Table 2 counts must be {} behaviour(s) × 4 conditions",
                        behaviours.len()
                    )));
                }
                if *control && still.is_empty() {
                    return Err(Error::input("a Table 2 with --control but no still-demonstrator counts (written by a mimic before S_still): evaluate the slice again"));
                }
                if still.len() != if *control { counts.len() } else { 0 } {
                    return Err(Error::input(format!(
                        "{} still-demonstrator counts for {} groups{}",
                        still.len(),
                        counts.len(),
                        if *control { "" } else { " without --control" }
                    )));
                }
                let zero = social::Counts::default();
                for (i, (real, ghost)) in counts.iter().enumerate() {
                    let st = still.get(i).unwrap_or(&zero);
                    let want_control = if *control { copies } else { 0 };
                    for (what, k, want) in
                        [("", real, copies), (" (control)", ghost, want_control), (" (still)", st, want_control)]
                    {
                        if k.successes + k.e3 + k.e4 + k.e5 != k.copy_trials || k.copy_trials != want {
                            return Err(Error::input(format!(
                                "Table 2 count {i}{what}: {} copy-trials (S + E3 + E4 + E5 = {}), {want} expected for {n} repetitions",
                                k.copy_trials,
                                k.successes + k.e3 + k.e4 + k.e5
                            )));
                        }
                        let m = repetition::COPIES as u64;
                        check_spread(&format!("Table 2 count {i}{what}"), k.reps, want / m, m, &k.classes(), &k.sq)?;
                    }
                }
            }
            Counts::Sweep { behaviours, max_len, counts } => {
                if *max_len == 0 || *max_len > self.config.max_steps {
                    return Err(Error::input(format!("sweep max_len {max_len} outside 1..={}", self.config.max_steps)));
                }
                if behaviours.is_empty()
                    || counts.len() != behaviours.len() * 4
                    || counts.iter().any(|c| c.len() != *max_len as usize)
                {
                    return Err(Error::input(format!(
                        "sweep counts must be {} behaviour(s) × 4 conditions × {max_len} lengths",
                        behaviours.len()
                    )));
                }
                for (i, k) in counts.iter().flatten().enumerate() {
                    if k.copy_trials != copies || k.successes > k.copy_trials || k.forward + k.backward > k.steps {
                        return Err(Error::input(format!("sweep count {i}: {} copy-trials ({copies} expected), {} successes, forward + backward {} of {} steps", k.copy_trials, k.successes, k.forward + k.backward, k.steps)));
                    }
                    let m = repetition::COPIES as u64;
                    check_spread(&format!("sweep count {i}"), k.reps, n, m, &[k.successes], &[k.sq_successes])?;
                }
            }
        }
        Ok(())
    }

    /// Whether `self` is the same unit of work as `o` (a rerun of it would do nothing).
    pub fn same_unit(&self, o: &Partial) -> bool {
        self.identity() == o.identity() && self.chunk == o.chunk
    }
}

/// A merged battery, as one machine would have produced it.
pub enum Merged {
    /// Table 1 (individual battery).
    Table1(individual::Table1),
    /// Table 2 (social battery).
    Table2(social::Table2),
    /// The demo-length sweep (Fig. 6 and 7).
    Sweep(sweep::Sweep),
}

impl Merged {
    /// The printed table (what `mimic post-eval` prints) and its CSV.
    pub fn text_and_csv(&self) -> (String, String) {
        match self {
            Merged::Table1(t) => (report::table1(t), individual::csv(t)),
            Merged::Table2(t) => (report::table2(t), social::csv(t)),
            Merged::Sweep(t) => (report::sweep(t), sweep::csv(t)),
        }
    }
}

fn add_all<T>(into: &mut [T], from: &[T], add: impl Fn(&mut T, &T)) {
    into.iter_mut().zip(from).for_each(|(a, b)| add(a, b));
}

/// Merges the slices of one battery; `names[i]` names `parts[i]` in errors. All slices
/// 0..N must be there, each once.
pub fn merge(parts: &[Partial], names: &[String]) -> Result<Merged> {
    let first = parts.first().ok_or_else(|| Error::input("merge: no partial result files given"))?;
    for (p, name) in parts.iter().zip(names) {
        p.check().map_err(|e| e.context(name))?;
    }
    let mut seen = vec![None::<usize>; first.chunks as usize];
    for (i, p) in parts.iter().enumerate() {
        if p.identity() != first.identity() {
            return Err(Error::input(format!(
                "{}: not a slice of the same battery as {} (genome, settings, seed, reps, battery or number of chunks differ)",
                names[i], names[0]
            )));
        }
        if p.chunk >= p.chunks || (p.first_rep..p.end_rep) != slice(p.reps, p.chunk, p.chunks) {
            return Err(Error::input(format!("{}: repetitions do not match chunk {}/{}", names[i], p.chunk, p.chunks)));
        }
        if let Some(j) = seen[p.chunk as usize].replace(i) {
            return Err(Error::input(format!(
                "{} and {}: both are chunk {}/{}",
                names[j], names[i], p.chunk, p.chunks
            )));
        }
    }
    let missing: Vec<String> =
        seen.iter().enumerate().filter(|(_, s)| s.is_none()).map(|(k, _)| format!("{k}/{}", first.chunks)).collect();
    if !missing.is_empty() {
        return Err(Error::input(format!("merge: missing chunk(s) {}", missing.join(", "))));
    }
    let mut total = first.counts.clone();
    for p in &parts[1..] {
        match (&mut total, &p.counts) {
            (Counts::Individual(a), Counts::Individual(b)) => {
                a.iter_mut().zip(b).for_each(|(x, y)| add_all(x, y, individual::Counts::add))
            }
            (Counts::Social { counts: a, still: sa, .. }, Counts::Social { counts: b, still: sb, .. }) => {
                add_all(a, b, |x, y| {
                    x.0.merge(&y.0);
                    x.1.merge(&y.1);
                });
                add_all(sa, sb, social::Counts::merge);
            }
            (Counts::Sweep { counts: a, .. }, Counts::Sweep { counts: b, .. }) => {
                a.iter_mut().zip(b).for_each(|(x, y)| add_all(x, y, sweep::Counts::add))
            }
            _ => unreachable!("identity() compares the battery"),
        }
    }
    Ok(match total {
        Counts::Individual(c) => Merged::Table1(individual::table(first.reps, first.seed, &c)),
        Counts::Social { behaviours, control, counts, still } => {
            let zero = social::Counts::default();
            let groups: Vec<social::GroupCounts> = counts
                .iter()
                .enumerate()
                .map(|(i, &(real, ghost))| social::GroupCounts { real, ghost, still: *still.get(i).unwrap_or(&zero) })
                .collect();
            let spec = social::Spec { behaviours: &behaviours, control, ..Default::default() };
            Merged::Table2(social::table(first.reps, first.seed, spec, &groups))
        }
        Counts::Sweep { behaviours, max_len, counts } => {
            Merged::Sweep(sweep::table(first.reps, first.seed, max_len, &behaviours, &counts))
        }
    })
}

/// A fresh partial's header: slice `chunk` of `chunks` of the battery `opt` sets (its
/// seed and repetitions) of the genome `genes` (from `genome_file`) under `config`; the
/// caller fills in the counts.
pub fn new(
    genome_file: String,
    genes: Vec<f64>,
    config: Config,
    opt: &Options,
    (chunk, chunks): (u32, u32),
    counts: Counts,
) -> Partial {
    let Options { seed, reps, .. } = *opt;
    let r = slice(reps, chunk, chunks);
    Partial {
        format: FORMAT_VERSION,
        mimic_version: env!("CARGO_PKG_VERSION").to_string(),
        genome_file,
        genes,
        config,
        seed,
        reps,
        chunk,
        chunks,
        first_rep: r.start,
        end_rep: r.end,
        counts,
    }
}
