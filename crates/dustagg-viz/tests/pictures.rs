//! Pixel facts of tiny renders (1, 2, 13 monomers) and the validity of every plot.

use dustagg_viz::plot::input::{parse_report, Table};
use dustagg_viz::plot::{
    plot_bytes, FillingPlot, PlotFormat, ProfilePlot, ProfileSeries, ToothPlot, TransitionPlot,
};
use dustagg_viz::render::{render, RenderOptions, ScaleBar, Scene, ViewDirection};
use dustagg_viz::ColorMode;
use glam::DVec3;

const WHITE: [u8; 3] = [255, 255, 255];

fn options(size: usize) -> RenderOptions {
    RenderOptions {
        size,
        scale_bar: None,
        ..RenderOptions::default()
    }
}

fn one(positions: &[DVec3], events: &[u64], options: &RenderOptions) -> dustagg_viz::Rendered {
    render(
        &[Scene {
            positions,
            events,
            radii: None,
            label: None,
        }],
        options,
    )
    .unwrap()
}

/// Pixel of the screen point `(x, y)` (in r0 about the centre of mass) of a one-panel render
/// without label or bar (the picture is centred in the panel).
fn pixel_of(r: &dustagg_viz::Rendered, x: f64, y: f64) -> (usize, usize) {
    let c = r.image.width as f64 / 2.0;
    (
        (c + x * r.pixels_per_r0) as usize,
        (c - y * r.pixels_per_r0) as usize,
    )
}

/// A centre and the 12 vertices of an icosahedron at distance 2 (13 monomers, no overlap).
fn icosahedral_13() -> Vec<DVec3> {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v = vec![DVec3::ZERO];
    for (a, b) in [(1.0, g), (-1.0, g), (1.0, -g), (-1.0, -g)] {
        v.push(DVec3::new(0.0, a, b));
        v.push(DVec3::new(a, b, 0.0));
        v.push(DVec3::new(b, 0.0, a));
    }
    v.iter()
        .map(|p| p.normalize_or_zero() * if *p == DVec3::ZERO { 0.0 } else { 2.0 })
        .collect()
}

#[test]
fn one_monomer_is_a_disc_on_white() {
    let r = one(&[DVec3::new(5.0, 5.0, 5.0)], &[0], &options(64));
    // The monomer fills the picture: radius 1 r0 = half the picture.
    assert!((r.pixels_per_r0 - (64.0 - 2.0 * 3.0) / 2.0).abs() < 1e-9);
    let (cx, cy) = pixel_of(&r, 0.0, 0.0);
    assert_ne!(r.image.pixel(cx, cy), WHITE, "sphere at the centre");
    for (x, y) in [(0, 0), (63, 0), (0, 63), (63, 63)] {
        assert_eq!(r.image.pixel(x, y), WHITE, "background at ({x}, {y})");
    }
    // Inside the disc everywhere at 0.9 r0, outside at 1.1 r0.
    for k in 0..16 {
        let a = k as f64 * std::f64::consts::TAU / 16.0;
        let (x, y) = pixel_of(&r, 0.9 * a.cos(), 0.9 * a.sin());
        assert_ne!(r.image.pixel(x, y), WHITE);
        let (x, y) = pixel_of(&r, 1.1 * a.cos(), 1.1 * a.sin());
        assert_eq!(r.image.pixel(x, y), WHITE);
    }
}

#[test]
fn two_monomers_show_both_and_a_gap_around_them() {
    let positions = [DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)];
    let r = one(&positions, &[0, 1], &options(128));
    for x in [-1.0, 1.0] {
        let (px, py) = pixel_of(&r, x, 0.0);
        assert_ne!(r.image.pixel(px, py), WHITE);
    }
    for (x, y) in [(0.0, 1.3), (0.0, -1.3), (-1.0, 1.2), (1.0, -1.2)] {
        let (px, py) = pixel_of(&r, x, y);
        assert_eq!(r.image.pixel(px, py), WHITE, "background at ({x}, {y}) r0");
    }
    // Seen end-on (along x) the two overlap into one disc of radius 1.
    let end_on = RenderOptions {
        view: ViewDirection::Along(DVec3::X),
        ..options(128)
    };
    let r = one(&positions, &[0, 1], &end_on);
    let (px, py) = pixel_of(&r, 0.0, 0.0);
    assert_ne!(r.image.pixel(px, py), WHITE);
    // A thin slice through the centre holds neither (both centres are 1 r0 off along x).
    let sliced = RenderOptions {
        slice_width: Some(1.0),
        ..end_on
    };
    assert!(render(
        &[Scene {
            positions: &positions,
            events: &[0, 1],
            radii: None,
            label: None
        }],
        &sliced
    )
    .is_err());
}

/// Unequal monomers are drawn each with its radius: a sphere of radius 3 touching one of 0.5.
#[test]
fn unequal_monomers_are_drawn_with_their_own_radii() {
    let positions = [DVec3::ZERO, DVec3::new(3.5, 0.0, 0.0)];
    let radii = [3.0, 0.5];
    let r = render(
        &[Scene {
            positions: &positions,
            events: &[0, 1],
            radii: Some(&radii),
            label: None,
        }],
        &options(200),
    )
    .unwrap();
    // The picture fits the large sphere: extent 1.75 + 3 about the mean of the centres.
    assert!((r.pixels_per_r0 - (200.0 - 2.0 * 8.0) / 2.0 / 4.75).abs() < 1e-9);
    let drawn = |x: f64, y: f64| {
        let (px, py) = pixel_of(&r, x, y);
        r.image.pixel(px, py) != WHITE
    };
    for k in 0..16 {
        let a = k as f64 * std::f64::consts::TAU / 16.0;
        let (c, s) = (a.cos(), a.sin());
        assert!(
            drawn(-1.75 + 2.85 * c, 2.85 * s),
            "inside the large one at {a:.2}"
        );
        if c < 0.5 {
            assert!(
                !drawn(-1.75 + 3.15 * c, 3.15 * s),
                "outside the large one at {a:.2}"
            );
        }
        assert!(
            drawn(1.75 + 0.4 * c, 0.4 * s),
            "inside the small one at {a:.2}"
        );
        if c > -0.5 {
            assert!(
                !drawn(1.75 + 0.62 * c, 0.62 * s),
                "outside the small one at {a:.2}"
            );
        }
    }
    let bad = [1.0, -1.0];
    let refused = render(
        &[Scene {
            positions: &positions,
            events: &[0, 1],
            radii: Some(&bad),
            label: None,
        }],
        &options(200),
    );
    assert!(refused.unwrap_err().to_string().contains("radius -1"));
}

#[test]
fn thirteen_monomers_colour_by_event_and_scale_bar_length() {
    let positions = icosahedral_13();
    let events: Vec<u64> = (0..13).collect();
    let bar = ScaleBar {
        length_um: 2.0,
        r0_um: 0.5,
    };
    let o = RenderOptions {
        size: 200,
        color: ColorMode::Event,
        scale_bar: Some(bar),
        ..RenderOptions::default()
    };
    let r = one(&positions, &events, &o);
    let drawn = r.scale_bar.expect("bar drawn");
    assert_eq!(drawn.length_um, 2.0);
    let expected = bar.length_um / bar.r0_um * r.pixels_per_r0;
    let row = drawn.y0 + drawn.thickness / 2;
    let black = (0..r.image.width)
        .filter(|&x| r.image.pixel(x, row) == [0, 0, 0])
        .count();
    assert!(
        (black as f64 - expected).abs() <= 1.0,
        "bar {black} px, expected {expected:.2} px"
    );
    // The centre monomer is hidden; the front ones carry distinct gradient colours.
    let mut colours = std::collections::HashSet::new();
    for y in (0..r.image.height).step_by(3) {
        for x in (0..r.image.width).step_by(3) {
            colours.insert(r.image.pixel(x, y));
        }
    }
    assert!(colours.len() > 50, "shaded, coloured spheres");
    // Uniform colour gives a grey image (r >= g >= b everywhere, warm grey).
    let grey = one(
        &positions,
        &events,
        &RenderOptions {
            color: ColorMode::Uniform,
            ..o
        },
    );
    assert_ne!(grey.image, r.image);
}

#[test]
fn panels_share_one_scale_and_the_render_ignores_thread_count() {
    let small = [DVec3::ZERO];
    let large: Vec<DVec3> = (0..5)
        .map(|i| DVec3::new(2.0 * i as f64 - 4.0, 0.0, 0.0))
        .collect();
    let events: Vec<u64> = (0..5).collect();
    let scenes = [
        Scene {
            positions: &small,
            events: &events[..1],
            radii: None,
            label: Some("A"),
        },
        Scene {
            positions: &large,
            events: &events,
            radii: None,
            label: Some("B"),
        },
    ];
    let o = RenderOptions {
        size: 120,
        grid: Some((2, 1)),
        ..RenderOptions::default()
    };
    let r = render(&scenes, &o).unwrap();
    assert_eq!((r.image.width, r.image.height), (240, 120));
    assert_eq!(r.monomers_shown, vec![1, 5]);
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| render(&scenes, &o).unwrap());
    assert_eq!(one_thread.image, r.image);
    let too_small = RenderOptions {
        grid: Some((1, 1)),
        ..o
    };
    assert!(render(&scenes, &too_small).is_err());
}

fn report(n: usize, scale: f64, df: f64) -> String {
    let profile: Vec<String> = (0..40)
        .map(|i| {
            let r = i as f64 + 0.5;
            let phi = (0.15 * scale) / (1.0 + (r / 30.0).powi(8)) + 1.0 / (r + 10.0);
            format!(r#"{{"r":{r},"r_over_r_out":{},"phi":{phi}}}"#, r / 40.0)
        })
        .collect();
    format!(
        r#"{{"n":{n},"r_out":40.0,"df":{df},"df_err":0.05,"phi0":0.1,"r_tr_onset":28.0,"r_tr_over_r_out":0.3,"profile":[{}]}}"#,
        profile.join(",")
    )
}

fn series() -> Vec<ProfileSeries> {
    (0..3)
        .map(|k| ProfileSeries {
            label: format!("N_p = {}", 1 << k),
            report: parse_report(
                "r.json",
                &report(1000 << k, 1.0 / (k + 1) as f64, 3.0 - 0.2 * k as f64),
            )
            .unwrap(),
        })
        .collect()
}

/// Number of `<polyline>` elements stroked in `colour`.
fn polylines(svg: &str, colour: &str) -> usize {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| p.split('>').next().is_some_and(|tag| tag.contains(colour)))
        .count()
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |o: usize| u32::from_be_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]);
    (be(16), be(20))
}

#[test]
fn profile_and_transition_plots_draw_one_line_per_series() {
    let plot = ProfilePlot::new(series(), Some(vec![1.0, 2.0, 4.0]), false).unwrap();
    let svg = String::from_utf8(plot_bytes(&plot, PlotFormat::Svg).unwrap()).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains(r#"width="900""#),
        "{}",
        &svg[..100]
    );
    // One profile line per series colour (and its legend sample), plus the Df line of the
    // inset.
    for colour in ["#1F77B4", "#D62728", "#2CA02C"] {
        assert_eq!(polylines(&svg, colour), 2, "{colour}");
    }
    assert!(polylines(&svg, "#000000") >= 1, "the Df line of the inset");
    assert!(svg.contains("filling factor φ(r)") && svg.contains("N_p = 4") && svg.contains("D_f"));
    let png = plot_bytes(&plot, PlotFormat::Png).unwrap();
    assert_eq!(png_size(&png), (900, 650));

    let transition = TransitionPlot::new(series()).unwrap();
    let svg = String::from_utf8(plot_bytes(&transition, PlotFormat::Svg).unwrap()).unwrap();
    assert!(
        svg.contains("fit 1/r + φ0") && svg.contains("r_tr / r_out") && svg.contains("N_p = 4")
    );
    // Three stage lines and the fit (dashes), the inset line, legend samples, grid lines.
    assert!(svg.matches("<polyline").count() >= 5);
    assert!(ProfilePlot::new(series(), Some(vec![1.0]), false).is_err());
    assert!(ProfilePlot::new(Vec::new(), None, false).is_err());
}

#[test]
fn table_plots_are_valid_and_refuse_bad_tables() {
    let ff = Table::parse(
        "ff.csv",
        "series,np,phi,phi_p\nPCA,1,0.1,1\nPCA,4,0.07,0.3\nPCA,16,0.03,0.1\nCCA,1,0.1,1\nCCA,4,0.06,0.25\n",
    )
    .unwrap();
    let plot = FillingPlot::from_table(&ff).unwrap();
    assert_eq!(plot.series.len(), 2);
    let svg = String::from_utf8(plot_bytes(&plot, PlotFormat::Svg).unwrap()).unwrap();
    // Per series: the solid aggregate line, the dashes of the projectile line, two legend
    // samples.
    for colour in ["#1F77B4", "#D62728"] {
        assert!(polylines(&svg, colour) >= 4, "{colour}");
    }
    assert_eq!(polylines(&svg, "#2CA02C"), 0);
    assert!(svg.contains("projectile mass N_p [monomers]") && svg.contains("CCA: projectiles φ_p"));
    assert_eq!(
        png_size(&plot_bytes(&plot, PlotFormat::Png).unwrap()),
        (900, 650)
    );

    let tooth = Table::parse(
        "tooth.csv",
        "series,phi_p,phi,r_tooth\nA,0.3,0.066,3\nA,0.1,0.03,2.5\nB,0.04,0.018,2\nB,0.01,0.0065,1.5\n",
    )
    .unwrap();
    let plot = ToothPlot::from_table(&tooth).unwrap();
    assert!(plot.zeta.is_some() && plot.has_tooth);
    let png = plot_bytes(&plot, PlotFormat::Png).unwrap();
    assert_eq!(png_size(&png), (1400, 620));
    let svg = String::from_utf8(plot_bytes(&plot, PlotFormat::Svg).unwrap()).unwrap();
    assert!(svg.contains("ζ =") && svg.contains("toothing radius r_tooth [r0]"));

    let bad = Table::parse("bad.csv", "np,phi\n1,0.1\n").unwrap();
    let e = FillingPlot::from_table(&bad).unwrap_err().to_string();
    assert!(e.contains("phi_p"), "{e}");
    let bad = Table::parse("bad.csv", "phi_p,phi\n1.5,0.1\n").unwrap();
    assert!(ToothPlot::from_table(&bad).is_err());
}
