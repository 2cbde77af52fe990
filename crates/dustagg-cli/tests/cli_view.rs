//! Black-box test of `dustagg view`: the page is opened in headless Chromium (software WebGL
//! through SwiftShader), which must report the monomer count, mark the page drawn, log no error,
//! and leave a screenshot with the aggregate in the middle and background at the edges.
//!
//! Chromium is Debian's `chromium` (`.ci/run` installs it); `DUSTAGG_CHROMIUM` names another
//! binary. Without one the test fails, unless `DUSTAGG_SKIP_BROWSER=1` says to skip it.

mod common;
use common::{dustagg, stderr};

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn chromium() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("DUSTAGG_CHROMIUM") {
        return Some(PathBuf::from(path));
    }
    ["/usr/bin/chromium", "/usr/bin/chromium-browser"]
        .iter()
        .map(PathBuf::from)
        .find(|p| p.exists())
}

/// Runs Chromium headless on `page` with `extra` flags, in a fresh profile, killed after two
/// minutes.
fn run_chromium(browser: &Path, dir: &Path, page: &Path, extra: &[String]) -> Output {
    let profile = tempfile::tempdir_in(dir).unwrap();
    let mut child = Command::new(browser)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-gpu-sandbox",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
            "--window-size=800,600",
            "--virtual-time-budget=10000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(format!("file://{}", page.display()))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("chromium starts");
    let started = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if started.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium did not finish within two minutes");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().unwrap()
}

/// Whether a pixel differs from the page's background (#1f1f24).
fn is_background(p: &[u8]) -> bool {
    let bg = [0x1f, 0x1f, 0x24];
    (0..3).all(|c| (i32::from(p[c]) - bg[c]).abs() <= 3)
}

/// The browser, or `None` when it is missing and `DUSTAGG_SKIP_BROWSER=1` says to skip.
fn browser_or_skip() -> Option<PathBuf> {
    if let Some(browser) = chromium() {
        return Some(browser);
    }
    if std::env::var("DUSTAGG_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("skipped: no chromium and DUSTAGG_SKIP_BROWSER=1");
        return None;
    }
    panic!(
        "chromium is not installed: apt-get install -y --no-install-recommends chromium \
         (or set DUSTAGG_CHROMIUM, or DUSTAGG_SKIP_BROWSER=1 to skip this test)"
    );
}

/// A decoded screenshot: width, height, and RGB rows.
struct Shot {
    width: u32,
    height: u32,
    rgb: Vec<[u8; 3]>,
}

impl Shot {
    fn read(path: &Path) -> Shot {
        let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size()];
        let frame = reader.next_frame(&mut pixels).unwrap();
        let channels = frame.line_size / frame.width as usize;
        let mut rgb = Vec::with_capacity((frame.width * frame.height) as usize);
        for y in 0..frame.height as usize {
            for x in 0..frame.width as usize {
                let at = y * frame.line_size + x * channels;
                rgb.push([pixels[at], pixels[at + 1], pixels[at + 2]]);
            }
        }
        Shot {
            width: frame.width,
            height: frame.height,
            rgb,
        }
    }

    fn pixel(&self, x: u32, y: u32) -> &[u8; 3] {
        &self.rgb[(y * self.width + x) as usize]
    }
}

#[test]
fn the_page_draws_the_aggregate_in_headless_chromium() {
    let Some(browser) = browser_or_skip() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let grown = dustagg(
        d,
        &[
            "grow", "--mode", "pca", "--n", "1000", "--seed", "5", "-o", "a.npz",
        ],
    );
    assert!(grown.status.success(), "{}", stderr(&grown));
    let written = dustagg(d, &["view", "a.npz", "-o", "a.html"]);
    assert!(written.status.success(), "{}", stderr(&written));
    let page = d.join("a.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        !html.contains("<script src") && !html.contains("http"),
        "the page loads nothing"
    );

    let started = Instant::now();
    let dom = run_chromium(&browser, d, &page, &["--dump-dom".to_string()]);
    let dom_time = started.elapsed();
    let dump = String::from_utf8_lossy(&dom.stdout);
    let log = String::from_utf8_lossy(&dom.stderr);
    assert!(
        dump.contains("<span id=\"count\">1000</span>"),
        "count: {dump}"
    );
    assert!(
        dump.contains("<body data-ready=\"true\">"),
        "not drawn: {dump}\n{log}"
    );
    assert!(
        dump.contains("<div id=\"errors\"></div>"),
        "page errors: {dump}"
    );
    assert!(!log.contains("Uncaught"), "console error: {log}");
    assert!(
        dump.contains("<title>a.npz (1000 monomers)</title>"),
        "title: {dump}"
    );

    let shot = d.join("shot.png");
    let started = Instant::now();
    let output = run_chromium(
        &browser,
        d,
        &page,
        &[format!("--screenshot={}", shot.display())],
    );
    let shot_time = started.elapsed();
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let image = Shot::read(&shot);
    assert_eq!((image.width, image.height), (800, 600));
    let pixel = |x: u32, y: u32| image.pixel(x, y);
    let share = |x0: u32, x1: u32, y0: u32, y1: u32| {
        let mut drawn = 0;
        for y in y0..y1 {
            for x in x0..x1 {
                drawn += usize::from(!is_background(pixel(x, y)));
            }
        }
        drawn as f64 / ((x1 - x0) * (y1 - y0)) as f64
    };
    // The aggregate fills the middle; the right edge, past its outer radius, is background.
    let middle = share(300, 500, 200, 400);
    let edge = share(720, 800, 200, 400);
    eprintln!(
        "view: middle {:.0} % drawn, right edge {:.0} %; dump-dom {:.1} s, screenshot {:.1} s",
        100.0 * middle,
        100.0 * edge,
        dom_time.as_secs_f64(),
        shot_time.as_secs_f64()
    );
    assert!(middle > 0.6, "middle of the screenshot {middle:.2} drawn");
    assert!(edge < 0.02, "right edge {edge:.2} drawn");
    // Coloured by event: not one grey.
    let colours: std::collections::HashSet<[u8; 3]> = (300..500)
        .map(|x| {
            let p = pixel(x, 300);
            [p[0] / 32, p[1] / 32, p[2] / 32]
        })
        .collect();
    assert!(colours.len() >= 4, "{colours:?}");
}

/// Unequal monomers: two spheres of radii 3 and 1 (far apart, so their discs do not overlap
/// from any direction) are drawn as two round discs whose radii are in the ratio 3.
#[test]
fn the_page_draws_unequal_monomers_with_their_radii() {
    let Some(browser) = browser_or_skip() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("two.txt"), "0 0 0 3\n30 0 0 1\n").unwrap();
    let written = dustagg(d, &["view", "two.txt", "-o", "two.html"]);
    assert!(written.status.success(), "{}", stderr(&written));
    let page = d.join("two.html");
    let shot = d.join("two.png");
    let output = run_chromium(
        &browser,
        d,
        &page,
        &[format!("--screenshot={}", shot.display())],
    );
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let image = Shot::read(&shot);
    let (w, h) = (image.width as usize, image.height as usize);
    // Connected parts of drawn pixels (4-neighbours), with area and bounding box.
    let mut part = vec![usize::MAX; w * h];
    let mut discs = Vec::new();
    for start in 0..w * h {
        if part[start] != usize::MAX || is_background(&image.rgb[start]) {
            continue;
        }
        let id = start;
        let mut stack = vec![start];
        part[start] = id;
        let (mut area, mut x0, mut x1, mut y0, mut y1) = (0usize, w, 0, h, 0);
        while let Some(p) = stack.pop() {
            let (x, y) = (p % w, p / w);
            area += 1;
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
            let mut visit = |q: usize| {
                if part[q] == usize::MAX && !is_background(&image.rgb[q]) {
                    part[q] = id;
                    stack.push(q);
                }
            };
            if x > 0 {
                visit(p - 1);
            }
            if x + 1 < w {
                visit(p + 1);
            }
            if y > 0 {
                visit(p - w);
            }
            if y + 1 < h {
                visit(p + w);
            }
        }
        let (bw, bh) = ((x1 - x0 + 1) as f64, (y1 - y0 + 1) as f64);
        let fill = area as f64 / (bw * bh);
        // Round: a square box about three quarters filled (a disc fills pi/4); the page's text
        // and its rectangular panel and scale bar are not.
        let round = (bw / bh - 1.0).abs() < 0.15 && (0.70..0.86).contains(&fill);
        if area > 100 && round {
            discs.push(((area as f64 / std::f64::consts::PI).sqrt(), bw, bh));
        }
    }
    eprintln!("discs (equivalent radius px, box): {discs:?}");
    assert_eq!(discs.len(), 2, "{discs:?}");
    discs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let ratio = discs[0].0 / discs[1].0;
    assert!((ratio - 3.0).abs() < 0.25, "radius ratio {ratio:.3}");
}
