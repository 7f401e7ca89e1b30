//! The geometry of a chart in device pixels: rectangles, axis scales, a curve cut to the axis
//! range ([`clip`]), label rows above the plot ([`layout_rows`]), entries flowing in rows
//! ([`flow`]), text wrapped to a width ([`wrap`]) and how much of a line falls in a box
//! ([`crossings`]).

use serde::Serialize;

/// A rectangle in device pixels (`x0 < x1`, `y0 < y1`, y down).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rect {
    /// Left.
    pub x0: f64,
    /// Top.
    pub y0: f64,
    /// Right.
    pub x1: f64,
    /// Bottom.
    pub y1: f64,
}

impl Rect {
    /// The rectangle at `(x0, y0)` of width `w` and height `h`.
    pub fn new(x0: f64, y0: f64, w: f64, h: f64) -> Self {
        Self {
            x0,
            y0,
            x1: x0 + w,
            y1: y0 + h,
        }
    }
    /// Width.
    pub fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    /// Height.
    pub fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    /// Whether the interiors of `self` and `o` meet.
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    /// Whether `self` lies within `o` (a half-pixel of rounding allowed).
    pub fn within(&self, o: &Rect) -> bool {
        self.x0 >= o.x0 - 0.5
            && self.x1 <= o.x1 + 0.5
            && self.y0 >= o.y0 - 0.5
            && self.y1 <= o.y1 + 0.5
    }
    /// `self` grown by `d` on every side.
    pub(crate) fn grown(&self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    /// The corners rounded to whole pixels, for a `plotters` rectangle.
    pub(crate) fn corners(&self) -> [(i32, i32); 2] {
        [
            (self.x0.round() as i32, self.y0.round() as i32),
            (self.x1.round() as i32, self.y1.round() as i32),
        ]
    }
}

/// A linear or log axis scale `lo..hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// Low end.
    pub lo: f64,
    /// High end.
    pub hi: f64,
    /// Logarithmic.
    pub log: bool,
}

impl Scale {
    /// Position of `v` as a fraction of the axis (0 at `lo`, 1 at `hi`; `-∞` for a
    /// non-positive value on a log axis).
    pub fn t(&self, v: f64) -> f64 {
        if self.log {
            if v > 0.0 {
                (v / self.lo).ln() / (self.hi / self.lo).ln()
            } else {
                f64::NEG_INFINITY
            }
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }
    /// The value at fraction `t`.
    pub fn at(&self, t: f64) -> f64 {
        if self.log {
            self.lo * (self.hi / self.lo).powf(t)
        } else {
            self.lo + t * (self.hi - self.lo)
        }
    }
}

/// Which edge of the axis range a curve crosses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Below the range.
    Below,
    /// Above the range.
    Above,
}

/// Where a curve crosses the edge of the y range: at `x`, leaving it (going right) or
/// entering it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClipMark {
    /// Where, in x data units.
    pub x: f64,
    /// The edge crossed.
    pub side: Side,
    /// Leaving the range (going right), else entering it.
    pub leaving: bool,
}

/// Cut `points` to the y range of `y` (and drop points outside the x range of `x`): the
/// pieces inside, each ending exactly where the curve crosses the edge (interpolated on the
/// axes' scales), and a mark at every crossing. A non-positive value on a log axis is below
/// the range; a non-finite point breaks the line without a mark.
pub fn clip(points: &[(f64, f64)], x: Scale, y: Scale) -> (Vec<Vec<(f64, f64)>>, Vec<ClipMark>) {
    #[derive(Clone, Copy, PartialEq)]
    enum Z {
        In,
        Out(Side),
    }
    let zone = |t: f64| {
        if t < -1e-9 {
            Z::Out(Side::Below)
        } else if t > 1.0 + 1e-9 {
            Z::Out(Side::Above)
        } else {
            Z::In
        }
    };
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut marks = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<((f64, f64), f64, Z)> = None;
    let (xlo, xhi) = (x.lo.min(x.hi), x.lo.max(x.hi));
    // The x where the segment p→q (y fractions tp, tq) crosses the edge at fraction `edge`.
    let cross = |p: (f64, f64), tp: f64, q: (f64, f64), tq: f64, edge: f64| -> f64 {
        if !(tp.is_finite() && tq.is_finite()) || tp == tq {
            return if tp.is_finite() { p.0 } else { q.0 };
        }
        let s = ((edge - tp) / (tq - tp)).clamp(0.0, 1.0);
        let (xp, xq) = (x.t(p.0), x.t(q.0));
        x.at(xp + s * (xq - xp))
    };
    let edge = |s: Side| if s == Side::Below { 0.0 } else { 1.0 };
    for &p in points {
        if !(p.0.is_finite() && p.0 >= xlo && p.0 <= xhi) || p.1.is_nan() {
            if cur.len() > 1 {
                pieces.push(std::mem::take(&mut cur));
            }
            cur.clear();
            prev = None;
            continue;
        }
        let tp = y.t(p.1);
        let z = zone(tp);
        let clamp = |v: f64| y.at(y.t(v).clamp(0.0, 1.0));
        match prev {
            None => {
                if z == Z::In {
                    cur.push(p);
                }
            }
            Some((q, tq, zq)) => match (zq, z) {
                (Z::In, Z::In) => cur.push(p),
                (Z::In, Z::Out(s)) => {
                    let xc = cross(q, tq, p, tp, edge(s));
                    cur.push((xc, y.at(edge(s))));
                    if cur.len() > 1 {
                        pieces.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    marks.push(ClipMark {
                        x: xc,
                        side: s,
                        leaving: true,
                    });
                }
                (Z::Out(s), Z::In) => {
                    let xc = cross(q, tq, p, tp, edge(s));
                    cur = vec![(xc, y.at(edge(s))), p];
                    marks.push(ClipMark {
                        x: xc,
                        side: s,
                        leaving: false,
                    });
                }
                (Z::Out(a), Z::Out(b)) if a != b => {
                    // straight across the range
                    let x1 = cross(q, tq, p, tp, edge(a));
                    let x2 = cross(q, tq, p, tp, edge(b));
                    pieces.push(vec![(x1, clamp(q.1)), (x2, clamp(p.1))]);
                    marks.push(ClipMark {
                        x: x1,
                        side: a,
                        leaving: false,
                    });
                    marks.push(ClipMark {
                        x: x2,
                        side: b,
                        leaving: true,
                    });
                }
                (Z::Out(_), Z::Out(_)) => {}
            },
        }
        prev = Some((p, tp, z));
    }
    if cur.len() > 1 {
        pieces.push(cur);
    }
    (pieces, marks)
}

/// Lay out labels of sizes `(w, h)` (all of one row height) near the x positions `anchors`,
/// in rows above a plot: each label goes right of its anchor, left of it, or slid up to the
/// row's last label while still over its anchor, in the lowest row where its box (widened by
/// `gap`) meets no other label's, stays within `x0..x1`, and lets every connector from a line
/// up to its label pass free (no label over the anchor of a label in a higher row). Returns,
/// per label, its left edge and its row (0 is the lowest).
pub fn layout_rows(
    anchors: &[f64],
    sizes: &[(f64, f64)],
    (x0, x1): (f64, f64),
    gap: f64,
) -> Vec<(f64, usize)> {
    struct Placed {
        left: f64,
        right: f64,
        row: usize,
        anchor: f64,
    }
    let mut order: Vec<usize> = (0..anchors.len()).collect();
    order.sort_by(|a, b| anchors[*a].total_cmp(&anchors[*b]));
    let mut placed: Vec<Placed> = Vec::new();
    let mut out = vec![(0.0, 0); anchors.len()];
    let n = anchors.len();
    for (k, &i) in order.iter().enumerate() {
        let (w, _) = sizes[i];
        let a = anchors[i];
        let fit = |left: f64| left.min(x1 - w).max(x0);
        let over = |l: f64, r: f64, x: f64| x >= l - gap && x <= r + gap;
        // lines whose connectors a label must leave free: the lines still to label, and
        // those labelled in higher rows (not the lines at this one's own position)
        let waiting: Vec<f64> = order[k + 1..]
            .iter()
            .map(|&j| anchors[j])
            .filter(|x| (x - a).abs() > gap)
            .collect();
        let pick = |strict: bool| -> Option<(f64, usize)> {
            for row in 0..=n {
                let last = placed
                    .iter()
                    .filter(|p| p.row == row)
                    .map(|p| p.right + gap)
                    .fold(f64::NEG_INFINITY, f64::max);
                let mut candidates = vec![fit(a + gap), fit(a - gap - w)];
                if last > a - w && last <= a {
                    candidates.push(fit(last));
                }
                // this label's connector passes the lower rows' labels
                let column_free = placed.iter().all(|p| {
                    p.row >= row || !over(p.left, p.right, a) || (p.anchor - a).abs() <= gap
                });
                if strict && !column_free {
                    continue;
                }
                let ok = |left: f64| {
                    let right = left + w;
                    let apart = placed
                        .iter()
                        .all(|p| p.row != row || right + gap <= p.left || left >= p.right + gap);
                    let clears = !strict
                        || (placed.iter().all(|p| {
                            p.row <= row
                                || (p.anchor - a).abs() <= gap
                                || !over(left, right, p.anchor)
                        }) && waiting.iter().all(|x| !over(left, right, *x)));
                    apart && clears
                };
                if let Some(left) = candidates.into_iter().find(|l| ok(*l)) {
                    return Some((left, row));
                }
            }
            None
        };
        let (left, row) = pick(true)
            .or_else(|| pick(false))
            .unwrap_or((fit(a + gap), n));
        placed.push(Placed {
            left,
            right: left + w,
            row,
            anchor: a,
        });
        out[i] = (left, row);
    }
    out
}

/// Entries of widths `widths` flowing left to right in rows of width `avail`: per entry its
/// left offset and its row.
pub fn flow(widths: &[f64], avail: f64, gap: f64) -> Vec<(f64, usize)> {
    let (mut x, mut row) = (0.0, 0);
    widths
        .iter()
        .map(|&w| {
            if x > 0.0 && x + w > avail {
                x = 0.0;
                row += 1;
            }
            let at = (x, row);
            x += w + gap;
            at
        })
        .collect()
}

/// `text` broken at spaces into lines no wider than `max_w` (a word wider than that stands
/// alone on its line).
pub fn wrap(text: &str, max_w: f64, width: &dyn Fn(&str) -> f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in text.split(' ') {
        let trial = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if !cur.is_empty() && width(&trial) > max_w {
            lines.push(std::mem::replace(&mut cur, word.to_string()));
        } else {
            cur = trial;
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

/// Number of sample points of the line pieces (every 2 px along them) that fall in `r`.
pub fn crossings(pieces: &[Vec<Vec<(f64, f64)>>], r: &Rect) -> usize {
    let mut n = 0;
    for piece in pieces.iter().flatten() {
        for s in piece.windows(2) {
            let (a, b) = (s[0], s[1]);
            let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / 2.0)
                .ceil()
                .min(2000.0) as usize;
            for k in 0..=steps {
                let t = if steps == 0 {
                    0.0
                } else {
                    k as f64 / steps as f64
                };
                let (px, py) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                if px >= r.x0 && px <= r.x1 && py >= r.y0 && py <= r.y1 {
                    n += 1;
                }
            }
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::measure;

    #[test]
    fn close_marker_labels_do_not_overlap_and_stay_inside() {
        // the integrand at 1.9 Hz (paper parameters): the (+Ω1 − ω)/v line 1 px from the
        // +ω/v_R peak, on a desktop canvas and on a phone's at 3 device pixels per CSS pixel
        let gammas = [-2.15, -0.73, -0.398, -0.0662, 0.0662, 0.0608, 1.36];
        let texts = [
            "(−Ω2 − ω)/v",
            "(−Ω1 − ω)/v",
            "−ω/v",
            "−ω/v_R",
            "+ω/v_R",
            "(+Ω1 − ω)/v",
            "(+Ω2 − ω)/v",
        ];
        for (x0, x1, font, gap) in [(60.0, 1160.0, 12.0, 4.0), (180.0, 1280.0, 36.0, 12.0)] {
            let anchors: Vec<f64> = gammas
                .iter()
                .map(|g| x0 + (g + 2.6) / 5.2 * (x1 - x0))
                .collect();
            let sizes: Vec<(f64, f64)> = texts.iter().map(|t| measure(t, font)).collect();
            let at = layout_rows(&anchors, &sizes, (x0, x1), gap);
            let row_h = sizes[0].1 + 2.0;
            let boxes: Vec<Rect> = at
                .iter()
                .zip(&sizes)
                .map(|(&(x, row), &(w, h))| Rect::new(x, 400.0 - (row as f64 + 1.0) * row_h, w, h))
                .collect();
            for (i, a) in boxes.iter().enumerate() {
                assert!(a.x0 >= x0 && a.x1 <= x1, "{a:?}");
                for b in &boxes[i + 1..] {
                    assert!(!a.intersects(b), "{a:?} meets {b:?}");
                }
            }
            // the connector from each line up to its label crosses no label of a lower row
            // (lines closer than the gap count as one)
            for (i, &(_, row)) in at.iter().enumerate() {
                for (j, b) in boxes.iter().enumerate() {
                    if at[j].1 < row && (anchors[i] - anchors[j]).abs() > gap {
                        assert!(
                            anchors[i] < b.x0 - gap || anchors[i] > b.x1 + gap,
                            "{} covers the line of {}",
                            texts[j],
                            texts[i]
                        );
                    }
                }
            }
            // the two lines far from the others are labelled right of themselves, in row 0
            assert_eq!(at[0], (anchors[0] + gap, 0));
            assert_eq!(at[6].1, 0);
        }
    }

    #[test]
    fn curves_below_the_range_are_cut_with_a_mark() {
        let x = Scale {
            lo: 1.0,
            hi: 100.0,
            log: true,
        };
        let y = Scale {
            lo: 1e-16,
            hi: 1e-8,
            log: true,
        };
        let inside: Vec<(f64, f64)> = (1..=100).map(|f| (f as f64, 1e-10)).collect();
        let (pieces, marks) = clip(&inside, x, y);
        assert!(marks.is_empty());
        assert_eq!(pieces.len(), 1);
        assert_eq!(pieces[0].len(), 100);
        // falling from 1e-10 at 30 Hz to 1e-20 at 50 Hz, then zero
        let falling: Vec<(f64, f64)> = (1..=100)
            .map(|f| {
                let f = f as f64;
                let v = if f <= 30.0 {
                    1e-10
                } else if f <= 50.0 {
                    1e-10 * 10f64.powf(-10.0 * (f - 30.0) / 20.0)
                } else {
                    0.0
                };
                (f, v)
            })
            .collect();
        let (pieces, marks) = clip(&falling, x, y);
        assert_eq!(marks.len(), 1, "{marks:?}");
        assert_eq!(marks[0].side, Side::Below);
        assert!(marks[0].leaving);
        // 1e-16 is reached at 30 + 20·6/10 = 42 Hz
        assert!((marks[0].x - 42.0).abs() < 0.6, "{}", marks[0].x);
        let last = *pieces[0].last().unwrap();
        assert!((last.1 / 1e-16 - 1.0).abs() < 1e-9);
        assert!(pieces.iter().flatten().all(|p| p.1 >= 1e-16 * 0.999));
        // rising out of the floor and falling again: two marks
        let bump: Vec<(f64, f64)> = (1..=100)
            .map(|f| (f as f64, if (40..=60).contains(&f) { 1e-9 } else { 1e-20 }))
            .collect();
        let (pieces, marks) = clip(&bump, x, y);
        assert_eq!(pieces.len(), 1);
        assert_eq!(marks.len(), 2);
        assert!(!marks[0].leaving && marks[1].leaving);
    }
}
