//! The Okabe–Ito palette, safe for colour-blind readers (yellow left out: hard to see on
//! white), defined once for every chart of the explorer.

use plotters::style::RGBColor;

use crate::spec::Dash;

/// Blue.
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Vermillion.
pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Bluish green.
pub const GREEN: RGBColor = RGBColor(0, 158, 115);
/// Reddish purple.
pub const PURPLE: RGBColor = RGBColor(204, 121, 167);
/// Orange.
pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Sky blue.
pub const SKY: RGBColor = RGBColor(86, 180, 233);
/// Black.
pub const BLACK_OI: RGBColor = RGBColor(0, 0, 0);

/// Colours and dash patterns of the extra lines of a plot (pins, criteria), in order: each
/// colour once, and no two neighbours with the same pattern.
pub const LINE_STYLES: [(RGBColor, Dash); 6] = [
    (VERMILLION, Dash::Dashed),
    (GREEN, Dash::Dotted),
    (PURPLE, Dash::Long),
    (ORANGE, Dash::Dashed),
    (SKY, Dash::Dotted),
    (BLACK_OI, Dash::Long),
];

/// Colours of measuring stations, in column order: the palette after blue (the model's
/// colour): vermillion, bluish green, reddish purple, orange, sky blue, black.
pub const STATION_COLORS: [RGBColor; 6] = [VERMILLION, GREEN, PURPLE, ORANGE, SKY, BLACK_OI];

/// The station colour of data column `i` (0-based), cycling.
pub fn station_color(i: usize) -> RGBColor {
    STATION_COLORS[i % STATION_COLORS.len()]
}

/// `#rrggbb` of a colour, for the page's HTML legends.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}
