//! `dustagg_paper::reproduce` at the test size: what the reporter hears, the summary it
//! returns against `summary.json`, the refusal to replace a report, and the cache.

mod common;

use common::{test_options, Recorder};
use dustagg_paper::{
    reproduce, Message, Options, PaperError, RunOutcome, Silent, Verdict, FIGURES,
};
use std::sync::atomic::Ordering;

/// The outcomes of the `RunReady` messages.
fn outcomes(messages: &[Message]) -> Vec<RunOutcome> {
    messages
        .iter()
        .filter_map(|m| match m {
            Message::RunReady { outcome, .. } => Some(*outcome),
            _ => None,
        })
        .collect()
}

#[test]
fn a_reproduction_reports_its_runs_and_returns_what_it_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("p");
    let recorder = Recorder::default();
    let summary = reproduce(&test_options(&folder), &recorder).unwrap();

    let total = recorder.total.load(Ordering::Relaxed);
    assert!(total > 0);
    assert_eq!(recorder.advanced.load(Ordering::Relaxed), total);
    let messages = recorder.messages();
    assert!(
        matches!(&messages[0], Message::Plan { runs: 27, monomers, folder: f, .. } if *monomers == total && *f == folder),
        "{:?}",
        messages[0]
    );
    assert!(matches!(
        messages.last().unwrap(),
        Message::AllReady {
            runs: 27,
            reused: 0,
            resumed: 0,
            ..
        }
    ));
    assert_eq!(outcomes(&messages), vec![RunOutcome::Grew; 27]);
    assert!(messages.iter().all(|m| !m.is_warning()), "{messages:?}");

    assert_eq!(summary.runs, 27);
    assert_eq!(summary.report, folder.join("report.md"));
    assert_eq!(summary.figure_files.len(), 3 * FIGURES.len());
    assert!(summary.figure_files.iter().all(|f| f.exists()));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary.summary).unwrap()).unwrap();
    let claims = json["claims"].as_array().unwrap();
    assert_eq!(claims.len(), summary.claims.len());
    for (c, ours) in claims.iter().zip(&summary.claims) {
        assert_eq!(c["id"], ours.id.as_str());
        assert_eq!(c["verdict"], ours.verdict.as_str());
    }
    let agreeing = claims.iter().filter(|c| c["verdict"] == "agrees").count();
    assert_eq!(summary.agreeing(), agreeing);
    assert!(summary.claims.iter().any(|c| c.verdict == Verdict::Differs));

    // The report and figures are not replaced without force, and nothing is grown.
    let refused = Recorder::default();
    match reproduce(&test_options(&folder), &refused) {
        Err(PaperError::OutputExists { path, .. }) => assert!(path.starts_with(&folder)),
        other => panic!("{other:?}"),
    }
    assert!(refused.messages().is_empty());

    // With force, every run comes from the cache, with the same claims.
    let again = Recorder::default();
    let options = Options {
        force: true,
        ..test_options(&folder)
    };
    let second = reproduce(&options, &again).unwrap();
    assert_eq!(outcomes(&again.messages()), vec![RunOutcome::Reused; 27]);
    assert_eq!(second.reused, 27);
    assert_eq!(second.claims, summary.claims);
}

#[test]
fn invalid_options_are_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("p");
    let options = Options {
        threads: Some(0),
        ..test_options(&folder)
    };
    assert!(matches!(
        reproduce(&options, &Silent),
        Err(PaperError::InvalidOption {
            name: "threads",
            ..
        })
    ));
    assert!(!folder.exists());
}
