//! The vector (SVG) form of renders: well-formed, one circle per visible monomer, back to front,
//! at the camera's projected positions, hidden monomers left out, panels kept, deterministic.

use dustagg_viz::render::{render, render_with_vector, RenderOptions, ScaleBar, Scene};
use dustagg_viz::{Camera, ColorMode, SvgOptions, ViewDirection};
use glam::DVec3;

fn options(size: usize) -> RenderOptions {
    RenderOptions {
        size,
        scale_bar: None,
        ..RenderOptions::default()
    }
}

fn scene<'a>(positions: &'a [DVec3], events: &'a [u64]) -> Scene<'a> {
    Scene {
        positions,
        events,
        radii: None,
        label: None,
    }
}

/// Checks that `svg` is well-formed XML as far as this writer goes (one `<svg>` root, tags
/// balanced, no stray `<` or `&` in text) and returns the names of its elements, in order.
fn elements(svg: &str) -> Vec<String> {
    assert!(svg.starts_with("<svg"), "starts with <svg");
    let mut stack: Vec<String> = Vec::new();
    let mut names = Vec::new();
    let mut rest = svg;
    let mut roots = 0;
    while let Some(open) = rest.find('<') {
        let text = &rest[..open];
        assert!(!text.contains('>'), "stray > in {text:?}");
        for (i, _) in text.match_indices('&') {
            let entity = &text[i..text[i..].find(';').map_or(text.len(), |e| i + e + 1)];
            assert!(
                ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;"].contains(&entity),
                "bad entity {entity:?}"
            );
        }
        rest = &rest[open..];
        if let Some(comment) = rest.strip_prefix("<!--") {
            let end = comment.find("-->").expect("comment closed");
            rest = &comment[end + 3..];
            continue;
        }
        let close = rest.find('>').expect("tag closed");
        let tag = &rest[1..close];
        rest = &rest[close + 1..];
        assert!(!tag.contains('<'), "< inside tag {tag:?}");
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "quotes balanced in {tag:?}"
        );
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name), "closing {name}");
            continue;
        }
        let name: String = tag
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        assert!(!name.is_empty(), "tag name in {tag:?}");
        if stack.is_empty() {
            roots += 1;
        }
        names.push(name.clone());
        if !tag.ends_with('/') {
            stack.push(name);
        }
    }
    assert!(rest.trim().is_empty(), "nothing after the root");
    assert!(stack.is_empty(), "unclosed {stack:?}");
    assert_eq!(roots, 1, "one root element");
    assert_eq!(names[0], "svg");
    names
}

/// `(cx, cy, r, fill)` of every circle, in file order.
fn circles(svg: &str) -> Vec<(f64, f64, f64, String)> {
    let attr = |tag: &str, name: &str| -> String {
        let key = format!(" {name}=\"");
        let from = tag.find(&key).expect("attribute") + key.len();
        tag[from..from + tag[from..].find('"').expect("closed")].to_string()
    };
    svg.split('<')
        .filter(|t| t.starts_with("circle "))
        .map(|t| {
            let num = |n| attr(t, n).parse::<f64>().expect("number");
            (num("cx"), num("cy"), num("r"), attr(t, "fill"))
        })
        .collect()
}

/// Screen position (panel pixels) of `p` for a one-panel render without label or bar.
fn projected(camera: &Camera, p: DVec3, com: DVec3, scale: f64, size: usize) -> (f64, f64, f64) {
    let s = camera.project(p - com);
    let c = size as f64 / 2.0;
    (c + s.x * scale, c - s.y * scale, s.z)
}

fn com(positions: &[DVec3]) -> DVec3 {
    positions.iter().copied().sum::<DVec3>() / positions.len() as f64
}

/// Three touching monomers on a diagonal that climbs toward the viewer, and a fourth straight
/// behind the middle one (hidden).
fn three_and_a_hidden_one() -> Vec<DVec3> {
    vec![
        DVec3::new(-1.6, 0.0, -1.2),
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.6, 0.0, 1.2),
        DVec3::new(0.0, 0.0, -2.0),
    ]
}

#[test]
fn three_in_a_row_give_three_circles_far_to_near_where_the_camera_puts_them() {
    let positions = three_and_a_hidden_one();
    let events = [0, 1, 2, 3];
    let o = options(200);
    let (rendered, vector) = render_with_vector(&[scene(&positions, &events)], &o).unwrap();
    assert_eq!(
        rendered,
        render(&[scene(&positions, &events)], &o).unwrap(),
        "the raster is unchanged"
    );
    let order: Vec<u32> = vector.panels[0].circles().iter().map(|c| c.index).collect();
    assert_eq!(order, [0, 1, 2], "the hidden monomer 3 is left out");
    let svg = vector.to_svg(&SvgOptions::default());
    assert_eq!((svg.circles, svg.left_out), (3, 0));
    elements(&svg.text);
    let drawn = circles(&svg.text);
    assert_eq!(drawn.len(), 3);
    let camera = Camera::new(o.view).unwrap();
    let c = com(&positions);
    for (k, (x, y, r, fill)) in drawn.iter().enumerate() {
        let (ex, ey, _) = projected(&camera, positions[k], c, rendered.pixels_per_r0, 200);
        assert!(
            (x - ex).abs() < 0.006 && (y - ey).abs() < 0.006,
            "circle {k}"
        );
        assert!((r - rendered.pixels_per_r0).abs() < 0.006);
        assert_ne!(fill, "#fff", "shaded, not background");
    }
    // Uniform warm grey: every fill has r >= g >= b.
    for (_, _, _, fill) in &drawn {
        let rgb: Vec<u8> = if fill.len() == 4 {
            fill[1..]
                .chars()
                .map(|c| 17 * c.to_digit(16).unwrap() as u8)
                .collect()
        } else {
            (0..3)
                .map(|i| u8::from_str_radix(&fill[1 + 2 * i..3 + 2 * i], 16).unwrap())
                .collect()
        };
        assert!(rgb[0] >= rgb[1] && rgb[1] >= rgb[2], "{fill}");
    }
}

#[test]
fn an_oblique_view_keeps_positions_and_depth_order() {
    let positions = three_and_a_hidden_one();
    let events = [0, 1, 2, 3];
    let o = RenderOptions {
        view: ViewDirection::Seeded(5),
        ..options(160)
    };
    let (rendered, vector) = render_with_vector(&[scene(&positions, &events)], &o).unwrap();
    let camera = Camera::new(o.view).unwrap();
    let c = com(&positions);
    let circles = vector.panels[0].circles();
    assert!(!circles.is_empty());
    let mut last_depth = f64::NEG_INFINITY;
    for circle in circles {
        let (x, y, z) = projected(
            &camera,
            positions[circle.index as usize],
            c,
            rendered.pixels_per_r0,
            160,
        );
        assert!((f64::from(circle.x) - x).abs() < 1e-3);
        assert!((f64::from(circle.y) - y).abs() < 1e-3);
        assert!(z >= last_depth, "back to front");
        last_depth = z;
    }
    let svg = vector.to_svg(&SvgOptions::default()).text;
    assert_eq!(
        elements(&svg).iter().filter(|n| *n == "circle").count(),
        circles.len()
    );
}

#[test]
fn a_monomer_straight_behind_another_is_not_emitted() {
    let positions = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 0.0, -1.0)];
    for view in [DVec3::Z, -DVec3::Z] {
        let o = RenderOptions {
            view: ViewDirection::Along(view),
            ..options(64)
        };
        let (_, vector) = render_with_vector(&[scene(&positions, &[0, 1])], &o).unwrap();
        let front = if view.z > 0.0 { 0 } else { 1 };
        let shown: Vec<u32> = vector.panels[0].circles().iter().map(|c| c.index).collect();
        assert_eq!(shown, [front]);
        assert_eq!(
            circles(&vector.to_svg(&SvgOptions::default()).text).len(),
            1
        );
    }
}

/// A cube of `k^3` touching monomers: most are hidden.
fn lattice(k: usize) -> Vec<DVec3> {
    let mut v = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                v.push(DVec3::new(i as f64, j as f64, l as f64) * 2.0);
            }
        }
    }
    v
}

#[test]
fn a_lattice_shows_its_visible_monomers_only_deterministically_and_under_a_cap() {
    let positions = lattice(10);
    let events: Vec<u64> = (0..positions.len() as u64).collect();
    let o = RenderOptions {
        view: ViewDirection::Along(DVec3::new(1.0, 0.7, 0.4)),
        color: ColorMode::Event,
        ..options(240)
    };
    let (_, vector) = render_with_vector(&[scene(&positions, &events)], &o).unwrap();
    let visible = vector.circle_count();
    assert!(
        visible > 100 && visible < positions.len() / 2,
        "{visible} visible"
    );
    let svg = vector.to_svg(&SvgOptions::default());
    let names = elements(&svg.text);
    assert_eq!(names.iter().filter(|n| *n == "circle").count(), visible);
    let (_, again) = render_with_vector(&[scene(&positions, &events)], &o).unwrap();
    assert_eq!(
        again.to_svg(&SvgOptions::default()).text,
        svg.text,
        "same bytes"
    );

    // A cap below the visible count: a coarser level, whose circles are visible monomers in the
    // same back-to-front order, drawn no smaller.
    let all = circles(&svg.text);
    let capped = vector.to_svg(&SvgOptions {
        max_circles: visible - 1,
        ..SvgOptions::default()
    });
    elements(&capped.text);
    let coarse = circles(&capped.text);
    assert!(capped.cell > 1 && coarse.len() == capped.circles && capped.circles < visible);
    assert_eq!(capped.left_out, visible - capped.circles);
    assert!(!capped.thinned);
    assert!(capped
        .text
        .contains(&format!("{0}x{0}-pixel cell", capped.cell)));
    let mut cursor = 0;
    for c in &coarse {
        let at = all[cursor..]
            .iter()
            .position(|a| (a.0, a.1) == (c.0, c.1))
            .expect("a visible monomer, in order")
            + cursor;
        assert!(c.2 >= all[at].2);
        cursor = at + 1;
    }

    // A cap below the coarsest level: the circles that stand for the most pixels, in order.
    let coarsest = vector.panels[0].levels.last().expect("levels");
    assert!(coarsest.circles.len() <= 64 && coarsest.circles.len() > 10);
    let tiny = vector.to_svg(&SvgOptions {
        max_circles: 10,
        ..SvgOptions::default()
    });
    elements(&tiny.text);
    assert_eq!(
        (tiny.circles, tiny.cell, tiny.thinned),
        (10, coarsest.cell, true)
    );
    assert!(tiny.text.contains("fewest pixels left out"));
    let mut by_pixels: Vec<u32> = coarsest.circles.iter().map(|c| c.pixels).collect();
    by_pixels.sort_unstable_by(|a, b| b.cmp(a));
    let mut cursor = 0;
    for c in circles(&tiny.text) {
        let at = coarsest.circles[cursor..]
            .iter()
            .position(|a| {
                let at_2 = |v: f32| (f64::from(v) * 100.0).round() / 100.0;
                (at_2(a.x) - c.0).abs() < 1e-9 && (at_2(a.y) - c.1).abs() < 1e-9
            })
            .expect("same order")
            + cursor;
        assert!(coarsest.circles[at].pixels >= by_pixels[9]);
        cursor = at + 1;
    }
}

#[test]
fn panels_keep_their_grid_labels_and_scale_bar() {
    let a = three_and_a_hidden_one();
    let b = lattice(3);
    let ea: Vec<u64> = (0..a.len() as u64).collect();
    let eb: Vec<u64> = (0..b.len() as u64).collect();
    let scenes = [
        Scene {
            positions: &a,
            events: &ea,
            radii: None,
            label: Some("A"),
        },
        Scene {
            positions: &b,
            events: &eb,
            radii: None,
            label: Some("<B&>"),
        },
    ];
    let o = RenderOptions {
        size: 120,
        grid: Some((2, 1)),
        color: ColorMode::Projectile,
        scale_bar: Some(ScaleBar {
            length_um: 2.0,
            r0_um: 0.5,
        }),
        ..RenderOptions::default()
    };
    let (rendered, vector) = render_with_vector(&scenes, &o).unwrap();
    let svg = vector.to_svg(&SvgOptions::default()).text;
    let names = elements(&svg);
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"240\" height=\"120\"")
    );
    assert!(svg.contains("<g transform=\"translate(0 0)\" clip-path=\"url(#panel)\">"));
    assert!(svg.contains("<g transform=\"translate(120 0)\" clip-path=\"url(#panel)\">"));
    assert!(svg.contains(">A</text>") && svg.contains(">&lt;B&amp;&gt;</text>"));
    assert_eq!(
        svg.matches("µm</text>").count(),
        2,
        "a bar caption per panel"
    );
    let bar = rendered.scale_bar.expect("bar");
    assert!(svg.contains(&format!(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#000\"/>",
        bar.x0, bar.y0, bar.length_px, bar.thickness
    )));
    assert_eq!(
        names.iter().filter(|n| *n == "circle").count(),
        vector.circle_count()
    );
    // Panel B's circles sit inside its 120 px panel (panel-local coordinates).
    let second = svg.split("translate(120 0)").nth(1).expect("panel B");
    for (x, y, _, _) in circles(second) {
        assert!((0.0..120.0).contains(&x) && (0.0..120.0).contains(&y));
    }
}

#[test]
fn sub_pixel_monomers_are_drawn_no_smaller_than_a_pixel_and_solid_faces_without_gaps() {
    let positions = lattice(20);
    let events = vec![0; positions.len()];
    let (rendered, vector) =
        render_with_vector(&[scene(&positions, &events)], &options(24)).unwrap();
    let r0 = rendered.pixels_per_r0;
    assert!(r0 < 0.7, "{r0}");
    let radii: Vec<f64> = circles(&vector.to_svg(&SvgOptions::default()).text)
        .iter()
        .map(|c| c.2)
        .collect();
    let disc_around_a_pixel = 0.71;
    assert!(radii.iter().all(|&r| r >= disc_around_a_pixel));
    // Inside the solid face, discs reach the far corner of their pixel; at its rim they do not.
    assert!(radii.iter().any(|&r| r > disc_around_a_pixel + 0.01));
    assert!(radii.contains(&disc_around_a_pixel));
    assert!(radii.iter().all(|&r| r <= 2f64.sqrt() * (0.5 + r0) + 0.01));
}
