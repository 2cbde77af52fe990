//! Black-box tests of hierarchical growth, `analyze`, and a run killed with SIGKILL and resumed.

mod common;
use common::{dustagg, stderr};

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn hierarchical_run_and_its_analysis() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let grow = [
        "grow",
        "--mode",
        "hierarchical",
        "--projectile",
        "pca",
        "--projectile-size",
        "16",
        "--projectiles",
        "300",
        "-o",
        "h.npz",
    ];
    let output = dustagg(d, &grow);
    assert!(output.status.success(), "{}", stderr(&output));
    let output = dustagg(
        d,
        &[
            "analyze",
            "h.npz",
            "--json",
            "h.json",
            "--profile",
            "h.csv",
            "--orientations",
            "16",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("h.json")).unwrap()).unwrap();
    for key in [
        "n",
        "r_g",
        "r_out",
        "phi_out",
        "phi_c",
        "phi_core",
        "df",
        "df_err",
        "k0",
        "k0_err",
        "r_tr_over_r_out",
        "v_tr_over_v",
        "cross_section",
        "cross_section_err",
        "profile",
        "transition_stages",
        "phi_p",
        "r_tooth_over_r_out",
    ] {
        assert!(report.get(key).is_some(), "analyze JSON lacks {key}");
    }
    assert_eq!(report["n"], 4800);
    let profile = report["profile"].as_array().unwrap();
    assert!(profile.iter().all(|p| p.get("r").is_some()
        && p.get("r_over_r_out").is_some()
        && p.get("phi").is_some()));
    let csv = std::fs::read_to_string(d.join("h.csv")).unwrap();
    assert_eq!(csv.lines().next(), Some("r,r_over_r_out,phi"));
    assert_eq!(csv.lines().count(), profile.len() + 1);
    // Mode pca is hierarchical growth with N_p = 1: its analysis has no projectile part.
    assert!(
        dustagg(d, &["grow", "--mode", "pca", "--n", "3000", "-o", "p.npz"])
            .status
            .success()
    );
    let output = dustagg(
        d,
        &["analyze", "p.npz", "--json", "-", "--orientations", "0"],
    );
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert!(report.get("phi_p").is_none());
    assert!(report["df"].as_f64().is_some());
}

#[test]
fn zeta_fit_over_analyze_reports() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut reports = Vec::new();
    for (kind, size) in [("pca", "4"), ("pca", "16"), ("cca", "16")] {
        let file = format!("{kind}-{size}.npz");
        let report = format!("{kind}-{size}.json");
        let grow = [
            "grow",
            "--mode",
            "hierarchical",
            "--projectile",
            kind,
            "--projectile-size",
            size,
            "--projectiles",
            "200",
            "-o",
            &file,
        ];
        assert!(dustagg(d, &grow).status.success());
        assert!(dustagg(
            d,
            &["analyze", &file, "--orientations", "0", "--json", &report]
        )
        .status
        .success());
        reports.push(report);
    }
    let mut args = vec!["zeta", "--json"];
    args.extend(reports.iter().map(String::as_str));
    let output = dustagg(d, &args);
    assert!(output.status.success(), "{}", stderr(&output));
    let fit: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(fit["runs"], 3);
    let fits = fit["fits"].as_array().unwrap();
    assert_eq!(fits.len(), 4);
    // zeta in log10 is ln(10) times zeta in ln for the same weighting.
    let (log10, ln) = (
        fits[0]["zeta"].as_f64().unwrap(),
        fits[1]["zeta"].as_f64().unwrap(),
    );
    assert!((log10 - std::f64::consts::LN_10 * ln).abs() < 1e-9 * log10.abs().max(1.0));
    let output = dustagg(d, &["zeta", "missing.json"]);
    assert_eq!(output.status.code(), Some(2));
}

#[test]
fn bad_hierarchical_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (args, needle) in [
        (
            vec![
                "grow",
                "--mode",
                "hierarchical",
                "--projectile-size",
                "8",
                "--projectiles",
                "10",
                "-o",
                "x.npz",
            ],
            "projectile",
        ),
        (
            vec![
                "grow",
                "--mode",
                "hierarchical",
                "--projectile",
                "cca",
                "--projectile-size",
                "12",
                "--projectiles",
                "10",
                "-o",
                "x.npz",
            ],
            "power of two",
        ),
        (
            vec![
                "grow",
                "--mode",
                "hierarchical",
                "--projectile",
                "pca",
                "--n",
                "100",
                "--projectiles",
                "10",
                "-o",
                "x.npz",
            ],
            "only one",
        ),
        (
            vec![
                "grow",
                "--mode",
                "pca",
                "--n",
                "100",
                "--projectiles",
                "10",
                "-o",
                "x.npz",
            ],
            "hierarchical",
        ),
        (
            vec![
                "grow", "--mode", "pca", "--n", "100", "--resume", "-o", "x.npz",
            ],
            "--resume",
        ),
        (
            vec![
                "grow",
                "--mode",
                "cca",
                "--n",
                "128",
                "--checkpoint-every",
                "0",
                "-o",
                "x.npz",
            ],
            "checkpoint_every = 0",
        ),
        (vec!["analyze", "missing.npz"], "missing.npz"),
        (vec!["analyze", "x.npz", "--bin-width", "-1"], "--bin-width"),
    ] {
        let output = dustagg(d, &args);
        let message = stderr(&output);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {message}");
        assert_eq!(message.trim_end().lines().count(), 1, "{args:?}: {message}");
        assert!(
            message.contains(needle),
            "{args:?}: {message:?} lacks {needle:?}"
        );
        assert_eq!(
            std::fs::read_dir(d).unwrap().count(),
            0,
            "{args:?} wrote something"
        );
    }
}

/// A moment in [0, 1) s that differs from run to run.
fn random_delay() -> Duration {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .subsec_nanos();
    Duration::from_nanos(u64::from(nanos.wrapping_mul(2_654_435_761)) % 1_000_000_000)
}

#[test]
fn a_run_killed_with_sigkill_resumes_to_the_same_aggregate() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let run = |output: &str| {
        vec![
            "grow",
            "--mode",
            "hierarchical",
            "--projectile",
            "pca",
            "--projectile-size",
            "64",
            "--projectiles",
            "12000",
            "--checkpoint-every",
            "300",
            "-o",
            output,
        ]
        .into_iter()
        .map(String::from)
        .collect::<Vec<String>>()
    };
    let whole = dustagg(
        d,
        &run("whole.npz")
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert!(whole.status.success(), "{}", stderr(&whole));

    let mut child = Command::new(env!("CARGO_BIN_EXE_dustagg"))
        .args(run("killed.npz"))
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let checkpoint = d.join("killed.npz.checkpoint");
    let started = Instant::now();
    while !checkpoint.exists() && started.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(5));
    }
    std::thread::sleep(random_delay());
    let killed_early = child.try_wait().unwrap().is_none();
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    assert!(
        killed_early,
        "the run finished within a second of its first checkpoint: make it longer"
    );
    assert!(
        !d.join("killed.npz").exists(),
        "a killed run wrote its output"
    );
    assert!(checkpoint.exists());
    let resumed = dustagg(
        d,
        &run("killed.npz")
            .iter()
            .map(String::as_str)
            .chain(["--resume"])
            .collect::<Vec<_>>(),
    );
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert!(
        !checkpoint.exists(),
        "the checkpoint is removed once the run is complete"
    );

    // The aggregate members are byte-identical.
    let member = |file: &str, name: &str| {
        let mut archive = zip::ZipArchive::new(std::fs::File::open(d.join(file)).unwrap()).unwrap();
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut archive.by_name(name).unwrap(), &mut bytes).unwrap();
        bytes
    };
    for name in ["positions.npy", "event.npy"] {
        assert!(
            member("whole.npz", name) == member("killed.npz", name),
            "{name} differs after resume"
        );
    }
    // meta.json differs in its timing fields and in recording where the run was resumed.
    let meta = |file: &str| {
        let mut meta: serde_json::Value =
            serde_json::from_slice(&member(file, "meta.json")).unwrap();
        let resumed = meta["resumed_from_event"].as_u64();
        for key in ["wall_time_s", "created_unix_s", "resumed_from_event"] {
            meta.as_object_mut().unwrap().remove(key);
        }
        (meta, resumed)
    };
    let (whole_meta, whole_resumed) = meta("whole.npz");
    let (killed_meta, killed_resumed) = meta("killed.npz");
    assert_eq!(whole_meta, killed_meta);
    assert_eq!(whole_resumed, None);
    assert!(killed_resumed.is_some_and(|event| event > 0));
}

#[test]
fn the_target_can_stop_spinning_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let run = |extra: &[&str], output: &str| {
        let mut args = vec![
            "grow",
            "--mode",
            "hierarchical",
            "--projectile",
            "pca",
            "--projectile-size",
            "4",
            "--projectiles",
            "30",
            "-o",
            output,
        ];
        args.extend_from_slice(extra);
        dustagg(d, &args)
    };
    let output = run(&["--rotation", "--no-target-spin"], "still.npz");
    assert!(output.status.success(), "{}", stderr(&output));
    let info = dustagg(d, &["info", "still.npz", "--json"]);
    let info: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
    assert_eq!(info["metadata"]["parameters"]["target_spin"], false);
    let refused = run(&["--no-target-spin"], "x.npz");
    assert_eq!(refused.status.code(), Some(2));
    let message = stderr(&refused);
    assert!(
        message.contains("target_spin applies to") && message.lines().count() == 1,
        "{message}"
    );
    assert!(!d.join("x.npz").exists());
}
