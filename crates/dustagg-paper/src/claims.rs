//! The claims table: one row per quantitative statement of the paper's results, discussion and
//! relevance sections, with the paper's value, ours, our uncertainty and a verdict.
//!
//! Verdict rule: `agrees` when `|ours - paper| <= max(2 sigma, the paper's stated precision)`
//! (for a bound: when ours is on the right side of it within that margin), else `differs`,
//! and the size of the difference is always given.

use serde::Serialize;
use std::fmt;

/// Whether our value agrees with the paper's (the rule above). Serialised, and displayed, as
/// `agrees` or `differs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// Within the margin.
    Agrees,
    /// Outside it, or not measured.
    Differs,
}

impl Verdict {
    /// `agrees` or `differs`.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Differs => "differs",
        }
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One row of the claims table (and of `summary.json`'s `claims`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Claim {
    /// Stable identifier.
    pub id: String,
    /// The paper's sentence, shortened.
    pub claim: String,
    /// The paper's section label.
    pub section: String,
    /// The paper's value, as stated.
    pub paper: String,
    /// Our value.
    pub measured: String,
    /// Our uncertainty and where it comes from.
    pub uncertainty: String,
    /// Whether ours agrees with the paper's.
    pub verdict: Verdict,
    /// Ours minus the paper's (or the bound's), with the margin used.
    pub difference: String,
    /// How the sentence was turned into a number and a tolerance, where that is an
    /// interpretation (written under "Readings" in `report.md`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reading: Option<String>,
}

/// A number with three significant digits (scientific outside 1e-3 .. 1e5).
pub fn sig(x: f64) -> String {
    if !x.is_finite() {
        return "n/a".into();
    }
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        return format!("{x:.2e}");
    }
    let digits = if a == 0.0 {
        2
    } else {
        (2 - a.log10().floor() as i32).max(0) as usize
    };
    format!("{x:.digits$}")
}

/// What is compared.
pub(crate) enum Check {
    /// `paper` with stated `precision`; ours `measured` +- `sigma`.
    Near {
        paper: f64,
        precision: f64,
        measured: f64,
        sigma: f64,
    },
    /// Ours must not exceed `bound` (within `precision` or 2 sigma).
    AtMost {
        bound: f64,
        precision: f64,
        measured: f64,
        sigma: f64,
    },
    /// Ours must not fall below `bound` (within `precision` or 2 sigma).
    AtLeast {
        bound: f64,
        precision: f64,
        measured: f64,
        sigma: f64,
    },
    /// Every value of ours (value, sigma) in `[low, high]`, each within `precision` or its
    /// own 2 sigma.
    Range {
        low: f64,
        high: f64,
        precision: f64,
        points: Vec<(f64, f64)>,
    },
    /// Orders of magnitude: `|log10(measured / paper)| <= dex`.
    Log { paper: f64, dex: f64, measured: f64 },
    /// A yes/no statement with what decided it.
    Holds { holds: bool, why: String },
    /// Could not be measured at this size.
    Missing { why: String },
}

impl Check {
    /// (verdict agrees, difference text).
    fn judge(&self) -> (bool, String) {
        let margin = |precision: f64, sigma: f64| precision.max(2.0 * sigma);
        match *self {
            Check::Near {
                paper,
                precision,
                measured,
                sigma,
            } => {
                let d = measured - paper;
                let m = margin(precision, sigma);
                let relative = if paper != 0.0 {
                    format!(" ({:+.0}%)", 100.0 * d / paper)
                } else {
                    String::new()
                };
                let in_sigma = if sigma > 0.0 {
                    format!(", {:.1} sigma", d.abs() / sigma)
                } else {
                    String::new()
                };
                (
                    d.abs() <= m,
                    format!("{}{relative}{in_sigma}; margin {}", signed(d), sig(m)),
                )
            }
            Check::AtMost {
                bound,
                precision,
                measured,
                sigma,
            } => {
                let m = margin(precision, sigma);
                let d = measured - bound;
                (
                    d <= m,
                    format!("{} from the bound; margin {}", signed(d), sig(m)),
                )
            }
            Check::AtLeast {
                bound,
                precision,
                measured,
                sigma,
            } => {
                let m = margin(precision, sigma);
                let d = measured - bound;
                (
                    d >= -m,
                    format!("{} from the bound; margin {}", signed(d), sig(m)),
                )
            }
            Check::Range {
                low,
                high,
                precision,
                ref points,
            } => {
                let mut worst: Option<(f64, f64, f64)> = None; // (excess / margin, x, margin)
                for &(x, sigma) in points {
                    let m = margin(precision, sigma);
                    let excess = (low - x).max(x - high).max(0.0);
                    let score = if m > 0.0 {
                        excess / m
                    } else {
                        excess * f64::INFINITY
                    };
                    let score = if excess == 0.0 { 0.0 } else { score };
                    if worst.is_none_or(|w| score > w.0) {
                        worst = Some((score, x, m));
                    }
                }
                match worst {
                    None => (false, "no values".into()),
                    Some((score, x, m)) if score > 0.0 => {
                        let side = if x < low { low - x } else { x - high };
                        let where_ = if x < low { "below" } else { "above" };
                        (
                            score <= 1.0,
                            format!(
                                "worst {} is {} {where_} the range; its margin {}",
                                sig(x),
                                sig(side),
                                sig(m)
                            ),
                        )
                    }
                    Some(_) => (true, "every value inside the range".into()),
                }
            }
            Check::Log {
                paper,
                dex,
                measured,
            } => {
                let d = (measured / paper).log10();
                (
                    d.abs() <= dex,
                    format!("{d:+.2} dex (x{}); margin {dex} dex", sig(measured / paper)),
                )
            }
            Check::Holds { holds, ref why } => (holds, why.clone()),
            Check::Missing { ref why } => (false, format!("not measured: {why}")),
        }
    }
}

fn signed(x: f64) -> String {
    if x >= 0.0 {
        format!("+{}", sig(x))
    } else {
        sig(x)
    }
}

/// What the paper says in one row: id, section, the sentence (shortened), its value with the
/// tolerance, and the reading where that is an interpretation (`""`: none).
pub(crate) struct Statement<'a> {
    /// Stable identifier.
    pub id: &'a str,
    /// The paper's section label.
    pub section: &'a str,
    /// The sentence, quoted and shortened.
    pub text: &'a str,
    /// The paper's value and the tolerance used.
    pub paper: &'a str,
    /// The reading, or `""`.
    pub reading: &'a str,
}

/// Builds a claim row from a statement and what we measured.
pub(crate) fn claim(s: &Statement, measured: String, uncertainty: String, check: Check) -> Claim {
    let (agrees, difference) = check.judge();
    Claim {
        id: s.id.to_string(),
        claim: s.text.to_string(),
        section: s.section.to_string(),
        paper: s.paper.to_string(),
        measured,
        uncertainty,
        verdict: if agrees {
            Verdict::Agrees
        } else {
            Verdict::Differs
        },
        difference,
        reading: (!s.reading.is_empty()).then(|| s.reading.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_follow_the_margin() {
        let near = |measured: f64, sigma: f64| {
            Check::Near {
                paper: 0.04,
                precision: 0.005,
                measured,
                sigma,
            }
            .judge()
            .0
        };
        assert!(near(0.042, 0.001));
        assert!(!near(0.05, 0.001));
        assert!(near(0.05, 0.006));
        let at_most = Check::AtMost {
            bound: 0.65,
            precision: 0.005,
            measured: 0.64,
            sigma: 0.0,
        };
        assert!(at_most.judge().0);
        let range = |points: Vec<(f64, f64)>| {
            Check::Range {
                low: 2.9,
                high: 3.0,
                precision: 0.005,
                points,
            }
            .judge()
            .0
        };
        assert!(range(vec![(2.89, 0.006), (2.97, 0.006)]));
        assert!(!range(vec![(2.88, 0.001), (2.97, 0.5)]));
        assert!(
            !Check::Log {
                paper: 1e4,
                dex: 0.5,
                measured: 1e5
            }
            .judge()
            .0
        );
    }

    #[test]
    fn verdicts_serialise_as_words() {
        let s = Statement {
            id: "x",
            section: "ch2-pca",
            text: "t",
            paper: "p",
            reading: "",
        };
        let holds = |holds| Check::Holds {
            holds,
            why: "w".into(),
        };
        let yes = claim(&s, "m".into(), "u".into(), holds(true));
        let no = claim(&s, "m".into(), "u".into(), holds(false));
        let missing = Check::Missing { why: "w".into() };
        assert_eq!(yes.verdict, Verdict::Agrees);
        assert_eq!(no.verdict, Verdict::Differs);
        assert_eq!(
            claim(&s, "m".into(), "u".into(), missing).verdict,
            Verdict::Differs
        );
        let json = serde_json::to_value(&yes).unwrap();
        assert_eq!(json["verdict"], "agrees");
        assert!(json.get("reading").is_none());
        assert_eq!(serde_json::to_value(&no).unwrap()["verdict"], "differs");
        assert_eq!(format!("**{}**", Verdict::Differs), "**differs**");
    }

    #[test]
    fn numbers_have_three_significant_digits() {
        assert_eq!(sig(0.04213), "0.0421");
        assert_eq!(sig(2.9345), "2.93");
        assert_eq!(sig(35000.0), "35000");
        assert_eq!(sig(1.5e6), "1.50e6");
    }
}
