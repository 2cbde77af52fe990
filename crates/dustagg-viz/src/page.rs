//! A self-contained HTML page that draws an aggregate in 3-D with WebGL2: one instanced quad per
//! monomer, shaded in the fragment shader as a sphere impostor (with its true depth, so that
//! spheres intersect correctly; unequal monomers each with its radius), orbit by dragging, zoom with the wheel, colour by growth event,
//! by depth or by projectile, and a scale bar in r0 or micrometres. Everything (the positions as
//! base64 little-endian float32, the event ids as uint32, the radii as float32 when they are
//! unequal, the shaders and the script) is inside
//! the one file, so it opens without a network.
//!
//! Level of detail: the page embeds at most [`PageOptions::max_monomers`] monomers (an even
//! random subset beyond that, which the page says), stored in a shuffled order so that any
//! prefix is itself an even subset. While the view is dragged, the page draws a shorter prefix
//! whenever a frame takes longer than about 40 ms, and the whole set again once the mouse is
//! released.

use dustagg::math::Point;

/// The page's HTML, with `{{...}}` fields filled in by [`view_page`].
const TEMPLATE: &str = include_str!("page/view.html");
/// The page's script.
const SCRIPT: &str = include_str!("page/view.js");

/// How the page starts.
#[derive(Clone, Debug, PartialEq)]
pub struct PageOptions {
    /// Title shown in the page and its tab.
    pub title: String,
    /// Monomer radius in micrometres, for the scale bar (in r0 when `None`).
    pub r0_um: Option<f64>,
    /// Most monomers embedded; beyond it an even random subset is.
    pub max_monomers: usize,
    /// Initial colouring: `event`, `depth` or `projectile`.
    pub color: &'static str,
}

impl Default for PageOptions {
    fn default() -> Self {
        Self {
            title: "dustagg aggregate".to_string(),
            r0_um: None,
            max_monomers: 1_000_000,
            color: "event",
        }
    }
}

/// A written page.
#[derive(Clone, Debug, PartialEq)]
pub struct Page {
    /// The HTML document.
    pub html: String,
    /// Monomers embedded (and drawn when the view is still).
    pub shown: usize,
}

/// Builds the page for monomers at `positions` (r0) with growth events `events` and, for
/// unequal monomers, `radii` (one per monomer, in the unit of `positions`; `None`: unit
/// spheres).
pub fn view_page(
    positions: &[Point],
    events: &[u64],
    radii: Option<&[f64]>,
    options: &PageOptions,
) -> Page {
    let n = positions.len();
    let com = if n == 0 {
        Point::ZERO
    } else {
        positions.iter().copied().sum::<Point>() / n as f64
    };
    let mut order: Vec<u32> = (0..n as u32).collect();
    shuffle(&mut order, 0x5eed_da57_a66e_u64);
    order.truncate(options.max_monomers.max(1).min(n));
    let mut coordinates = Vec::with_capacity(order.len() * 12);
    let mut ids = Vec::with_capacity(order.len() * 4);
    let mut sizes = Vec::with_capacity(radii.map_or(0, |_| order.len() * 4));
    let mut radius: f64 = 1.0;
    for &i in &order {
        let p = positions[i as usize] - com;
        let r = radii
            .and_then(|r| r.get(i as usize))
            .copied()
            .unwrap_or(1.0);
        radius = radius.max(p.length() + r);
        if radii.is_some() {
            sizes.extend_from_slice(&(r as f32).to_le_bytes());
        }
        for v in [p.x, p.y, p.z] {
            coordinates.extend_from_slice(&(v as f32).to_le_bytes());
        }
        let event = events.get(i as usize).copied().unwrap_or(0);
        ids.extend_from_slice(&u32::try_from(event).unwrap_or(u32::MAX).to_le_bytes());
    }
    let max_event = events
        .iter()
        .copied()
        .max()
        .unwrap_or(0)
        .min(u32::MAX as u64);
    let data = serde_json::json!({
        "total": n,
        "shown": order.len(),
        "radius": radius,
        "max_event": max_event,
        "r0_um": options.r0_um,
        "color": options.color,
        "title": options.title,
        "positions": base64(&coordinates),
        "events": base64(&ids),
        "radii": radii.map(|_| base64(&sizes)),
    });
    // JSON inside a script element: `</` must not close it early.
    let data = data.to_string().replace("</", "<\\/");
    let html = TEMPLATE
        .replace("{{TITLE}}", &escape_html(&options.title))
        .replace("{{COUNT}}", &n.to_string())
        .replace("{{SCRIPT}}", SCRIPT)
        .replace("{{DATA}}", &data);
    Page {
        html,
        shown: order.len(),
    }
}

/// Fisher-Yates shuffle driven by splitmix64, so that a page is the same for the same input.
fn shuffle(items: &mut [u32], seed: u64) {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    for i in (1..items.len()).rev() {
        let j = (next() % (i as u64 + 1)) as usize;
        items.swap(i, j);
    }
}

/// Standard base64 (RFC 4648) with padding.
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let word = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ALPHABET[((word >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_examples() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn subsamples_beyond_the_limit_and_says_so() {
        let positions: Vec<Point> = (0..100)
            .map(|i| Point::new(2.0 * i as f64, 0.0, 0.0))
            .collect();
        let events: Vec<u64> = (0..100).collect();
        let page = view_page(
            &positions,
            &events,
            None,
            &PageOptions {
                max_monomers: 10,
                title: "a <b>".into(),
                ..PageOptions::default()
            },
        );
        assert_eq!(page.shown, 10);
        assert!(page.html.contains("<span id=\"count\">100</span>"));
        assert!(page.html.contains("\"shown\":10"));
        assert!(page.html.contains("a &lt;b&gt;"));
        // 10 monomers of 12 bytes: 120 bytes, 160 base64 characters.
        let start = page.html.find("\"positions\":\"").unwrap() + 13;
        let end = start + page.html[start..].find('"').unwrap();
        assert_eq!(end - start, 160);
        assert!(!page.html.contains("http://") && !page.html.contains("https://"));
        assert!(page.html.contains("\"radii\":null"));
    }

    #[test]
    fn unequal_radii_are_embedded_in_the_shown_order() {
        let positions = [Point::new(-4.0, 0.0, 0.0), Point::new(3.0, 0.0, 0.0)];
        let radii = [3.0, 0.5];
        let page = view_page(&positions, &[0, 1], Some(&radii), &PageOptions::default());
        let member = |name: &str| {
            let key = format!("\"{name}\":\"");
            let start = page.html.find(&key).unwrap() + key.len();
            let end = start + page.html[start..].find('"').unwrap();
            page.html[start..end].to_string()
        };
        // In the page's (shuffled) order, each radius beside its own position: the monomer at
        // x = -3.5 from the centre of mass has radius 3.
        let encode = |values: &[f32]| {
            base64(
                &values
                    .iter()
                    .flat_map(|v| v.to_le_bytes())
                    .collect::<Vec<u8>>(),
            )
        };
        let orders = [
            (
                encode(&[-3.5, 0.0, 0.0, 3.5, 0.0, 0.0]),
                encode(&[3.0, 0.5]),
            ),
            (
                encode(&[3.5, 0.0, 0.0, -3.5, 0.0, 0.0]),
                encode(&[0.5, 3.0]),
            ),
        ];
        let found = (member("positions"), member("radii"));
        assert!(orders.contains(&found), "{found:?}");
        // The view's radius reaches the far side of the larger sphere (centre of mass at -0.5).
        assert!(page.html.contains("\"radius\":6.5"), "{}", page.html);
    }
}
