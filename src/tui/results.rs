//! Post-evaluation results in the paper's layout, with the paper's own numbers (§8,
//! Tables 1 and 2) kept beside ours. The batteries compute; this only holds rows.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TableKind {
    /// Table 1: individual learning, light in front (F) / behind (B): S E1 E2.
    Individual,
    /// Table 2: social learning, antiphototaxis demonstrated: S E3 E4 E5 per FL FR BL BR.
    SocialAnti,
    /// Table 2's phototaxis twin (the paper gives no numbers, only "≈ 0.9 L, ≈ 0.6 R").
    SocialPhoto,
    /// Fig. 6b: copy success per demo length L, antiphototaxis demonstrated.
    SweepAnti,
    /// Fig. 6a: the same, phototaxis demonstrated.
    SweepPhoto,
}

impl TableKind {
    pub fn title(self) -> &'static str {
        match self {
            TableKind::Individual => "Table 1 · individual learning",
            TableKind::SocialAnti => "Table 2 · social learning, antiphototaxis",
            TableKind::SocialPhoto => "Table 2' · social learning, phototaxis",
            TableKind::SweepAnti => "Fig. 6b · copy success per demo length, antiphototaxis",
            TableKind::SweepPhoto => "Fig. 6a · copy success per demo length, phototaxis",
        }
    }
    /// Column groups (F, B) and the columns inside each.
    pub fn columns(self) -> &'static [&'static str] {
        match self {
            TableKind::Individual => &["S", "E1", "E2"],
            TableKind::SweepAnti | TableKind::SweepPhoto => &["S L", "S R"],
            _ => &["S", "E3", "E4", "E5"],
        }
    }
}

/// What the columns and rows of a table mean, in plain words (the Tables pane's footer).
pub fn legend(kind: TableKind) -> &'static [&'static str] {
    match kind {
        TableKind::Individual => &[
            "F / B: light in front of / behind the robot · S: share of trials succeeded",
            "E1: failed an antiphototaxis trial (after the tone) · E2: failed a phototaxis trial",
            "±95%: the 95 % interval's half-width",
        ],
        TableKind::SocialAnti | TableKind::SocialPhoto => &[
            "F / B: light ahead of / behind the learner · L / R: demonstrator on its left / right",
            "S: share of copy-trials succeeded · E3: learner lost its demonstrator in the demo",
            "E4: demonstrator never reached its goal · E5: any other failed copy-trial",
            "S ghost (S_control): S after a ghost demonstrator, no contact · S still (S_still): after a still one",
            "±95%: the 95 % interval's half-width (8 copies of a repetition count as one)",
        ],
        TableKind::SweepAnti | TableKind::SweepPhoto => &[
            "L n: the demo-trial cut after n steps · F / B: light ahead of / behind the learner",
            "S L / S R: share of copy-trials succeeded, demonstrator on the left / right",
        ],
    }
}

/// One row: a label ("I1", "demo L") and, per group F then B, the columns' values, with
/// their 95 % intervals where the battery gives them (none for the paper's rows).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub label: String,
    pub values: Vec<Option<f64>>,
    #[serde(default)]
    pub ci: Vec<Option<(f64, f64)>>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableView {
    pub kind: TableKind,
    /// What was evaluated: genome name and repetitions.
    pub about: String,
    pub ours: Vec<Row>,
}

impl TableView {
    pub fn empty(kind: TableKind) -> TableView {
        TableView { kind, about: String::new(), ours: vec![] }
    }
}

fn row(label: &str, v: &[f64]) -> Row {
    Row { label: label.into(), values: v.iter().map(|x| Some(*x)).collect(), ..Default::default() }
}

/// What the paper says where it gives a figure, not numbers.
pub fn paper_note(kind: TableKind) -> Option<&'static str> {
    match kind {
        TableKind::SweepAnti => Some("Fig. 6b (I2): S ≈ 0 for L < 10, rising between 10 and 25, flat after 25"),
        TableKind::SweepPhoto => Some("Fig. 6a (I2): S high at every L; a slight drop after L = 10 in FR and BR"),
        _ => None,
    }
}

/// The paper's rows of a table.
pub fn paper(kind: TableKind) -> Vec<Row> {
    match kind {
        TableKind::Individual => vec![
            row("I1", &[1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
            row("I2", &[0.965, 0.00, 0.035, 0.965, 0.00, 0.035]),
            row("I3", &[1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
            row("I4", &[1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
        ],
        TableKind::SocialAnti => vec![
            row("I1 L", &[0.99, 0.01, 0.00, 0.00, 0.70, 0.30, 0.00, 0.00]),
            row("I1 R", &[0.88, 0.12, 0.00, 0.00, 0.89, 0.11, 0.00, 0.00]),
            row("I2 L", &[1.00, 0.00, 0.00, 0.00, 0.99, 0.01, 0.00, 0.00]),
            row("I2 R", &[0.95, 0.05, 0.00, 0.00, 0.98, 0.02, 0.00, 0.00]),
            row("I3 L", &[0.65, 0.35, 0.00, 0.00, 0.70, 0.30, 0.00, 0.00]),
            row("I3 R", &[0.83, 0.17, 0.00, 0.00, 0.48, 0.52, 0.00, 0.00]),
            row("I4 L", &[1.00, 0.00, 0.00, 0.00, 0.769, 0.215, 0.016, 0.00]),
            row("I4 R", &[0.46, 0.54, 0.00, 0.00, 0.90, 0.10, 0.00, 0.00]),
        ],
        TableKind::SweepAnti | TableKind::SweepPhoto => vec![],
        TableKind::SocialPhoto => vec![
            Row {
                label: "L".into(),
                values: vec![Some(0.9), None, None, None, Some(0.9), None, None, None],
                ..Default::default()
            },
            Row {
                label: "R".into(),
                values: vec![Some(0.6), None, None, None, Some(0.6), None, None, None],
                ..Default::default()
            },
        ],
    }
}
