//! Subscripts in a chart's title: `S_{yy}(β)` is drawn as S with "yy" lowered and smaller, as
//! the page's captions write `S<sub>yy</sub>` in HTML. Only titles are rich; everything else
//! is drawn as written.

/// The size of a subscript run against the text's.
pub const SUB_SCALE: f64 = 0.72;
/// How far a subscript's centre sits below the text's centre, in the text's size.
pub const SUB_DROP: f64 = 0.28;

/// The runs of `text`: `(run, subscript)`; `_{…}` opens and closes a subscript (unmatched
/// braces are kept as written).
///
/// ```
/// use groundvib_chart::rich::runs;
/// assert_eq!(runs("S_{yy}(β)"), vec![("S".into(), false), ("yy".into(), true), ("(β)".into(), false)]);
/// assert_eq!(runs("plain"), vec![("plain".into(), false)]);
/// assert_eq!(runs("a_{b"), vec![("a_{b".into(), false)]);
/// ```
pub fn runs(text: &str) -> Vec<(String, bool)> {
    let mut out: Vec<(String, bool)> = Vec::new();
    let mut rest = text;
    let mut plain = String::new();
    while let Some(i) = rest.find("_{") {
        let Some(j) = rest[i + 2..].find('}') else {
            break;
        };
        plain.push_str(&rest[..i]);
        if !plain.is_empty() {
            out.push((std::mem::take(&mut plain), false));
        }
        out.push((rest[i + 2..i + 2 + j].to_owned(), true));
        rest = &rest[i + 3 + j..];
    }
    plain.push_str(rest);
    if !plain.is_empty() || out.is_empty() {
        out.push((plain, false));
    }
    out
}

/// `text` as plain words, for a screen reader and the page: `S_{yy}` becomes `S_yy`.
///
/// ```
/// assert_eq!(groundvib_chart::rich::plain("Road roughness S_{yy}(β)"), "Road roughness S_yy(β)");
/// ```
pub fn plain(text: &str) -> String {
    runs(text)
        .into_iter()
        .map(|(r, sub)| if sub { format!("_{r}") } else { r })
        .collect()
}

/// The width of `text` drawn with its subscripts, from `measure(run, size) -> (w, h)`.
pub fn width(text: &str, size: f64, measure: &dyn Fn(&str, f64) -> (f64, f64)) -> f64 {
    runs(text)
        .iter()
        .map(|(r, sub)| measure(r, if *sub { size * SUB_SCALE } else { size }).0)
        .sum()
}
