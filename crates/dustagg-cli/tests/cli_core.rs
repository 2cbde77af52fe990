//! Black-box tests of `dustagg grow`, `info` and `export`, each in a temporary folder.

mod common;
use common::{assert_refused, dustagg, stderr, stdout};

use std::path::Path;
use std::process::Command;

fn info_json(dir: &Path, file: &str) -> serde_json::Value {
    let output = dustagg(dir, &["info", file, "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    serde_json::from_str(&stdout(&output)).expect("info prints JSON")
}

#[test]
fn grow_info_and_export_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let output = dustagg(
        d,
        &[
            "grow", "--mode", "pca", "--n", "500", "--seed", "3", "-o", "a.npz",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let info = info_json(d, "a.npz");
    for key in ["n", "r_g", "r_out", "phi_out", "phi_c", "mode", "seed"] {
        assert!(info.get(key).is_some(), "info --json lacks {key}");
    }
    assert_eq!(info["n"], 500);
    assert_eq!(info["mode"], "pca");
    assert_eq!(info["seed"], 3);
    let phi_out = info["phi_out"].as_f64().unwrap();
    let r_out = info["r_out"].as_f64().unwrap();
    assert!((phi_out - 500.0 / r_out.powi(3)).abs() < 1e-12);

    assert!(dustagg(d, &["export", "a.npz", "-o", "a.txt"])
        .status
        .success());
    let text_info = info_json(d, "a.txt");
    for key in ["n", "r_g", "r_out", "phi_out", "phi_c", "mode", "seed"] {
        assert_eq!(
            text_info[key], info[key],
            "{key} differs after the text round trip"
        );
    }
    let text = std::fs::read_to_string(d.join("a.txt")).unwrap();
    let spheres: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(spheres.len(), 500);
    assert!(spheres
        .iter()
        .all(|l| l.split_whitespace().count() == 4 && l.ends_with(" 1")));

    assert!(
        dustagg(d, &["export", "a.npz", "--format", "ply", "-o", "a.ply"])
            .status
            .success()
    );
    let ply = std::fs::read(d.join("a.ply")).unwrap();
    let header_end = ply.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
    assert!(String::from_utf8_lossy(&ply[..header_end]).contains("element vertex 500"));
    assert_eq!(ply.len() - header_end, 500 * (4 * 8 + 4));

    let check = dustagg(d, &["info", "a.npz", "--check", "--json"]);
    let check: serde_json::Value = serde_json::from_str(&stdout(&check)).unwrap();
    assert_eq!(check["contacts"]["valid"], true);
}

#[test]
fn run_file_and_flags_override_it() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("run.toml"),
        "mode = \"cca\"\nn = 256\nseed = 9\noutput = \"c.npz\"\n",
    )
    .unwrap();
    let output = dustagg(d, &["grow", "run.toml"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let info = info_json(d, "c.npz");
    assert_eq!(
        (
            info["n"].as_u64(),
            info["mode"].as_str(),
            info["seed"].as_u64()
        ),
        (Some(256), Some("cca"), Some(9))
    );
    let output = dustagg(
        d,
        &[
            "grow", "run.toml", "--n", "64", "--seed", "2", "-o", "d.npz",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let info = info_json(d, "d.npz");
    assert_eq!(
        (
            info["n"].as_u64(),
            info["mode"].as_str(),
            info["seed"].as_u64()
        ),
        (Some(64), Some("cca"), Some(2))
    );
}

#[test]
fn thread_count_does_not_change_the_aggregate() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (threads, name) in [("1", "t1.npz"), ("2", "t2.npz")] {
        let output = dustagg(
            d,
            &[
                "grow",
                "--mode",
                "cca",
                "--n",
                "4096",
                "--threads",
                threads,
                "-o",
                name,
            ],
        );
        assert!(output.status.success(), "{}", stderr(&output));
    }
    let one = dustagg::io::read_npz(&d.join("t1.npz")).unwrap();
    let two = dustagg::io::read_npz(&d.join("t2.npz")).unwrap();
    assert_eq!(one.aggregate, two.aggregate);
}

#[test]
fn embedded_default_run_writes_under_out_and_is_repeatable() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let first = dustagg(d, &["grow"]);
    assert!(first.status.success(), "{}", stderr(&first));
    assert!(stdout(&first).contains("100000 monomers (pca)"));
    let info = info_json(d, "out/bpca-100000-seed1.npz");
    assert_eq!(info["n"], 100_000);
    let second = dustagg(d, &["grow"]);
    assert!(second.status.success(), "{}", stderr(&second));
    assert!(stdout(&second).contains("already holds this run"));
}

#[test]
fn bad_input_is_one_line_exit_two_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    assert!(
        dustagg(d, &["grow", "--mode", "pca", "--n", "50", "-o", "ok.npz"])
            .status
            .success()
    );
    let bytes = std::fs::read(d.join("ok.npz")).unwrap();
    std::fs::write(d.join("truncated.npz"), &bytes[..bytes.len() / 2]).unwrap();
    std::fs::write(d.join("junk.npz"), b"not a zip").unwrap();
    std::fs::write(
        d.join("bad-mode.toml"),
        "mode = \"dla\"\nn = 10\noutput = \"x.npz\"\n",
    )
    .unwrap();
    std::fs::write(d.join("bad-field.toml"), "mode = \"pca\"\nsize = 10\n").unwrap();
    std::fs::write(
        d.join("negative.toml"),
        "mode = \"pca\"\nn = -3\noutput = \"x.npz\"\n",
    )
    .unwrap();
    std::fs::write(d.join("broken.txt"), "# header\n1 2 3 1\n4 5 six 1\n").unwrap();

    assert_refused(
        d,
        &["grow", "--mode", "dla", "--n", "10", "-o", "x.npz"],
        "--mode",
    );
    assert_refused(d, &["grow", "bad-mode.toml"], "mode");
    assert_refused(d, &["grow", "bad-field.toml"], "size");
    assert_refused(d, &["grow", "negative.toml"], "line 2");
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "0", "-o", "x.npz"],
        "n = 0",
    );
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "-5", "-o", "x.npz"],
        "--n",
    );
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "ten", "-o", "x.npz"],
        "--n",
    );
    assert_refused(
        d,
        &["grow", "--mode", "cca", "--n", "1000", "-o", "x.npz"],
        "power of two",
    );
    assert_refused(
        d,
        &[
            "grow",
            "--mode",
            "pca",
            "--n",
            "10",
            "--threads",
            "0",
            "-o",
            "x.npz",
        ],
        "threads",
    );
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "10", "-o", "missing/x.npz"],
        "missing",
    );
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "10", "-o", "x.txt"],
        ".npz",
    );
    assert_refused(
        d,
        &["grow", "--mode", "pca", "--n", "10", "-o", "ok.npz"],
        "--force",
    );
    assert_refused(d, &["grow", "no-such-run.toml"], "no-such-run.toml");
    assert_refused(d, &["grow", "--mode", "pca", "--n", "10"], "-o");
    assert_refused(d, &["info", "no-such.npz"], "no-such.npz");
    assert_refused(d, &["info", "truncated.npz"], "truncated.npz");
    assert_refused(d, &["info", "junk.npz"], "junk.npz");
    assert_refused(d, &["info", "broken.txt"], "line 3");
    assert_refused(d, &["info", "run.csv"], "run.csv");
    assert_refused(d, &["export", "ok.npz", "-o", "ok.npz.bin"], "--format");
    assert_refused(d, &["export", "ok.npz", "-o", "missing/x.txt"], "missing");
    assert_refused(
        d,
        &["export", "truncated.npz", "-o", "x.txt"],
        "truncated.npz",
    );
    assert_refused(
        d,
        &["export", "ok.npz", "-o", "y.txt", "--r0-um", "-1"],
        "--r0-um",
    );

    // An existing output is replaced only with --force.
    let output = dustagg(
        d,
        &[
            "grow", "--mode", "pca", "--n", "60", "-o", "ok.npz", "--force",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(info_json(d, "ok.npz")["n"], 60);
}

#[test]
fn numpy_reads_the_npz() {
    let has_numpy = Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_numpy {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI must provide numpy (pip install numpy)"
        );
        eprintln!("skipped: python3 with numpy is not installed");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    assert!(dustagg(
        d,
        &["grow", "--mode", "cca", "--n", "128", "--seed", "4", "-o", "a.npz"]
    )
    .status
    .success());
    let a = dustagg::io::read_npz(&d.join("a.npz")).unwrap();
    let script = "import json, numpy as np\n\
                  f = np.load('a.npz')\n\
                  p, e, m = f['positions'], f['event'], json.loads(f['meta.json'])\n\
                  assert p.dtype == np.float64 and p.shape == (128, 3), (p.dtype, p.shape)\n\
                  assert e.dtype == np.uint64 and e.shape == (128,)\n\
                  assert m['n'] == 128 and m['mode'] == 'cca' and m['seed'] == 4\n\
                  print(repr(float(p[17, 1])), int(e[-1]))\n";
    let output = Command::new("python3")
        .args(["-c", script])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", stderr(&output));
    let expected = format!("{:?} 127", a.aggregate.positions()[17].y);
    assert_eq!(stdout(&output).trim(), expected);
}

#[test]
fn bam_runs_grow_from_flags_and_run_files_and_analyze_reports_their_coordination() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("bam2.toml"), "mode = \"bam2\"\nn = 400\nseed = 2\n").unwrap();
    for args in [
        &["grow", "--mode", "bam1", "--n", "400", "-o", "bam1.npz"][..],
        &["grow", "bam2.toml", "-o", "bam2.npz"][..],
    ] {
        let output = dustagg(d, args);
        assert!(output.status.success(), "{}", stderr(&output));
    }
    for (file, mode, least) in [("bam1.npz", "bam1", 3.5), ("bam2.npz", "bam2", 4.8)] {
        let output = dustagg(d, &["analyze", file, "--json", "-", "--orientations", "4"]);
        assert!(output.status.success(), "{}", stderr(&output));
        let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
        assert_eq!(json["mode"], mode);
        let coordination = json["coordination"].as_f64().unwrap();
        // Measured means over 16 seeds at N = 256: 3.75 (BAM1), 5.35 (BAM2); BPCA has 2 - 2/N.
        assert!(
            coordination > least && coordination < 6.0,
            "{file}: {coordination}"
        );
    }
    assert_refused(
        d,
        &[
            "grow",
            "--mode",
            "bam2",
            "--n",
            "50",
            "--rotation",
            "-o",
            "x.npz",
        ],
        "--rotation",
    );
}

#[test]
fn tunable_runs_follow_their_law_and_bad_laws_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = [
        "grow", "--mode", "tunable", "--df", "1.8", "--kf", "1.3", "--n", "2000", "-o", "t.npz",
    ];
    let output = dustagg(d, &args);
    assert!(output.status.success(), "{}", stderr(&output));
    let output = dustagg(
        d,
        &["analyze", "t.npz", "--json", "-", "--orientations", "4"],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let r_g = json["r_g"].as_f64().unwrap();
    let law = (2000.0f64 / 1.3).powf(1.0 / 1.8);
    assert!((r_g / law - 1.0).abs() < 1e-9, "{r_g} against {law}");
    // The growth-history fit sees prefixes on the law.
    let df = json["df"].as_f64().unwrap();
    assert!((df - 1.8).abs() < 1e-6, "{df}");
    assert_refused(
        d,
        &["grow", "--mode", "tunable", "--n", "50", "-o", "x.npz"],
        "--df",
    );
    assert_refused(
        d,
        &[
            "grow", "--mode", "tunable", "--df", "2.1", "--kf", "2.5", "--n", "50", "-o", "x.npz",
        ],
        "cannot go past 2 monomers",
    );
    assert_refused(
        d,
        &[
            "grow", "--mode", "pca", "--kf", "1.3", "--n", "50", "-o", "x.npz",
        ],
        "--kf",
    );
}

#[test]
fn polydisperse_tunable_runs_keep_their_radii_through_analyze_export_and_view() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = [
        "grow",
        "--mode",
        "tunable",
        "--df",
        "1.8",
        "--kf",
        "1.3",
        "--radius-sd",
        "1.5",
        "--n",
        "1500",
        "-o",
        "p.npz",
    ];
    let output = dustagg(d, &args);
    assert!(output.status.success(), "{}", stderr(&output));
    let output = dustagg(
        d,
        &["analyze", "p.npz", "--json", "-", "--orientations", "4"],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let r_g = json["r_g"].as_f64().unwrap();
    let law = (1500.0f64 / 1.3).powf(1.0 / 1.8);
    assert!((r_g / law - 1.0).abs() < 1e-9, "{r_g} against {law}");
    assert_eq!(json["parameters"]["radius_sd"].as_f64(), Some(1.5));
    let output = dustagg(d, &["info", "p.npz", "--check", "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let info: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(info["contacts"]["valid"], serde_json::json!(true), "{info}");
    assert_eq!(info["polydisperse"], serde_json::json!(true));
    for out in ["p.txt", "p.mstm", "p.vtp", "p.pos"] {
        let output = dustagg(d, &["export", "p.npz", "-o", out]);
        assert!(output.status.success(), "{out}: {}", stderr(&output));
    }
    let output = dustagg(
        d,
        &[
            "export",
            "p.npz",
            "--format",
            "ddscat-shape",
            "--dipoles-per-diameter",
            "4",
            "-o",
            "shape.dat",
        ],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).contains("dipoles"), "{}", stdout(&output));
    // The pictures draw each monomer with its radius: the page carries the radii.
    let output = dustagg(d, &["view", "p.npz", "-o", "p.html"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let html = std::fs::read_to_string(d.join("p.html")).unwrap();
    assert!(html.contains("\"radii\":\""), "no radii in the page");
    let output = dustagg(d, &["render", "p.npz", "--size", "120", "-o", "p.png"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(d.join("p.png").exists());
    // The text list reads back with the same radii.
    let output = dustagg(d, &["info", "p.txt", "--check", "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let back: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(back["r_g"], info["r_g"]);
    assert_eq!(back["contacts"]["valid"], serde_json::json!(true));
    assert_refused(
        d,
        &[
            "grow",
            "--mode",
            "tunable",
            "--df",
            "1.8",
            "--kf",
            "1.3",
            "--radius-sd",
            "0.5",
            "--n",
            "50",
            "-o",
            "x.npz",
        ],
        "--radius-sd",
    );
    assert_refused(
        d,
        &[
            "grow",
            "--mode",
            "pca",
            "--radius-sd",
            "1.5",
            "--n",
            "50",
            "-o",
            "x.npz",
        ],
        "--radius-sd",
    );
}

#[test]
fn cluster_cluster_tunable_runs_follow_their_law_and_run_files_agree_with_flags() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let law = [
        "--mode", "tunable", "--df", "1.8", "--kf", "1.3", "--n", "1500",
    ];
    let mut args = vec!["grow", "--tunable-method", "cc", "-o", "cc.npz"];
    args.extend(law);
    let output = dustagg(d, &args);
    assert!(output.status.success(), "{}", stderr(&output));
    std::fs::write(
        d.join("run.toml"),
        "mode = \"tunable\"\ndf = 1.8\nkf = 1.3\nn = 1500\ntunable_method = \"cc\"\n",
    )
    .unwrap();
    let output = dustagg(d, &["grow", "run.toml", "-o", "file.npz"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let member = |file: &str, name: &str| {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(d.join(file)).unwrap()).unwrap();
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut zip.by_name(name).unwrap(), &mut bytes).unwrap();
        bytes
    };
    assert_eq!(
        member("cc.npz", "positions.npy"),
        member("file.npz", "positions.npy")
    );
    let output = dustagg(
        d,
        &["analyze", "cc.npz", "--json", "-", "--orientations", "4"],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let r_g = json["r_g"].as_f64().unwrap();
    let target = (1500.0f64 / 1.3).powf(1.0 / 1.8);
    assert!((r_g / target - 1.0).abs() < 1e-9, "{r_g} against {target}");
    assert_eq!(json["parameters"]["tunable_method"], "cc");
    // Prefixes are not growth stages here: no fractal fit is reported.
    assert!(json["df"].is_null(), "{}", json["df"]);
    // The particle-cluster run (no method named) is another aggregate.
    let mut args = vec!["grow", "-o", "pc.npz"];
    args.extend(law);
    assert!(dustagg(d, &args).status.success());
    assert_ne!(
        member("cc.npz", "positions.npy"),
        member("pc.npz", "positions.npy")
    );
    let mut args = vec!["grow", "--subcluster-size", "20", "-o", "x.npz"];
    args.extend(law);
    assert_refused(d, &args, "--subcluster-size");
    let mut args = vec![
        "grow",
        "--tunable-method",
        "cc",
        "--subcluster-size",
        "1",
        "-o",
        "x.npz",
    ];
    args.extend(law);
    assert_refused(d, &args, "--subcluster-size");
    let args = [
        "grow",
        "--mode",
        "tunable",
        "--tunable-method",
        "cc",
        "--df",
        "2.5",
        "--kf",
        "1.6",
        "--n",
        "1000",
        "-o",
        "x.npz",
    ];
    assert_refused(d, &args, "stops at level 0");
}
