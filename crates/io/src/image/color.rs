//! Colours: LAMMPS colour names and default type colours, and colour maps for fields.

/// An 8-bit RGB colour.
pub type Rgb = [u8; 3];

/// Colour names understood by [`named_color`] (HTML/X11 values, as LAMMPS's `color2rgb`
/// table uses them). Lower-case; matching ignores case.
const NAMED: &[(&str, Rgb)] = &[
    ("white", [255, 255, 255]),
    ("black", [0, 0, 0]),
    ("red", [255, 0, 0]),
    ("green", [0, 128, 0]),
    ("lime", [0, 255, 0]),
    ("blue", [0, 0, 255]),
    ("yellow", [255, 255, 0]),
    ("aqua", [0, 255, 255]),
    ("cyan", [0, 255, 255]),
    ("magenta", [255, 0, 255]),
    ("fuchsia", [255, 0, 255]),
    ("orange", [255, 165, 0]),
    ("purple", [128, 0, 128]),
    ("gray", [128, 128, 128]),
    ("grey", [128, 128, 128]),
    ("silver", [192, 192, 192]),
    ("lightgray", [211, 211, 211]),
    ("darkgray", [169, 169, 169]),
    ("maroon", [128, 0, 0]),
    ("navy", [0, 0, 128]),
    ("olive", [128, 128, 0]),
    ("teal", [0, 128, 128]),
    ("brown", [165, 42, 42]),
    ("tan", [210, 180, 140]),
    ("pink", [255, 192, 203]),
    ("gold", [255, 215, 0]),
    ("orchid", [218, 112, 214]),
    ("salmon", [250, 128, 114]),
    ("skyblue", [135, 206, 235]),
    ("steelblue", [70, 130, 180]),
    ("darkblue", [0, 0, 139]),
    ("darkred", [139, 0, 0]),
    ("darkgreen", [0, 100, 0]),
    ("violet", [238, 130, 238]),
    ("indigo", [75, 0, 130]),
    ("coral", [255, 127, 80]),
    ("khaki", [240, 230, 140]),
];

/// The colour called `name` (`white`, `black`, `red`, ...), as in LAMMPS `backcolor` /
/// `acolor`; `None` for unknown names.
pub fn named_color(name: &str) -> Option<Rgb> {
    let lower = name.to_ascii_lowercase();
    NAMED.iter().find(|(n, _)| *n == lower).map(|&(_, c)| c)
}

/// LAMMPS's default colour of atom type `t` in `dump image`: red, green, blue, yellow,
/// aqua, cyan, repeating every 6 types. Types below 1 get grey.
pub fn lammps_type_color(t: i64) -> Rgb {
    if t < 1 {
        return [128, 128, 128];
    }
    match t % 6 {
        1 => [255, 0, 0],
        2 => [0, 128, 0],
        3 => [0, 0, 255],
        4 => [255, 255, 0],
        5 => [0, 255, 255],
        _ => [0, 255, 255],
    }
}

/// Colour maps for colouring particles (or anything) by a scalar.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ColorMap {
    /// Perceptually uniform dark-blue → green → yellow, like matplotlib's viridis
    /// (default).
    #[default]
    Viridis,
    /// Blue at the minimum to red at the maximum, linear in RGB: LAMMPS's default `amap`.
    BlueRed,
    /// Diverging blue → white → red, for signed fields.
    BlueWhiteRed,
    /// Black to white.
    Grey,
}

/// Viridis sampled at 0, 0.1, ..., 1 (the familiar 11-step hex values), interpolated
/// linearly in between.
const VIRIDIS: [Rgb; 11] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x24, 0x75],
    [0x41, 0x44, 0x87],
    [0x35, 0x5f, 0x8d],
    [0x2a, 0x78, 0x8e],
    [0x21, 0x91, 0x8c],
    [0x22, 0xa8, 0x84],
    [0x44, 0xbf, 0x70],
    [0x7a, 0xd1, 0x51],
    [0xbd, 0xdf, 0x26],
    [0xfd, 0xe7, 0x25],
];

fn lerp(a: Rgb, b: Rgb, t: f64) -> Rgb {
    let mut c = [0; 3];
    for k in 0..3 {
        c[k] = (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8;
    }
    c
}

fn piecewise(stops: &[Rgb], t: f64) -> Rgb {
    let s = t * (stops.len() - 1) as f64;
    let i = (s.floor() as usize).min(stops.len() - 2);
    lerp(stops[i], stops[i + 1], s - i as f64)
}

impl ColorMap {
    /// The colour at `t` in 0..=1 (clamped); NaN gives grey.
    pub fn at(&self, t: f64) -> Rgb {
        if t.is_nan() {
            return [128, 128, 128];
        }
        let t = t.clamp(0.0, 1.0);
        match self {
            ColorMap::Viridis => piecewise(&VIRIDIS, t),
            ColorMap::BlueRed => lerp([0, 0, 255], [255, 0, 0], t),
            ColorMap::BlueWhiteRed => piecewise(&[[0, 0, 255], [255, 255, 255], [255, 0, 0]], t),
            ColorMap::Grey => lerp([0, 0, 0], [255, 255, 255], t),
        }
    }

    /// The map by name: `viridis`, `bluered`, `bwr`, `grey`/`gray`.
    pub fn from_name(name: &str) -> Option<ColorMap> {
        match name.to_ascii_lowercase().as_str() {
            "viridis" => Some(ColorMap::Viridis),
            "bluered" | "blue-red" => Some(ColorMap::BlueRed),
            "bwr" | "bluewhitered" => Some(ColorMap::BlueWhiteRed),
            "grey" | "gray" => Some(ColorMap::Grey),
            _ => None,
        }
    }

    /// 256 colours for t = i/255, for fast lookup.
    pub fn table(&self) -> [Rgb; 256] {
        let mut lut = [[0u8; 3]; 256];
        for (i, c) in lut.iter_mut().enumerate() {
            *c = self.at(i as f64 / 255.0);
        }
        lut
    }
}

/// Black or white, whichever reads better on `bg`.
pub fn contrast_color(bg: Rgb) -> Rgb {
    let lum = 0.299 * bg[0] as f64 + 0.587 * bg[1] as f64 + 0.114 * bg[2] as f64;
    if lum > 140.0 {
        [0, 0, 0]
    } else {
        [255, 255, 255]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_types() {
        assert_eq!(named_color("White"), Some([255, 255, 255]));
        assert_eq!(named_color("nonesuch"), None);
        assert_eq!(lammps_type_color(1), [255, 0, 0]);
        assert_eq!(lammps_type_color(7), [255, 0, 0]);
        assert_eq!(lammps_type_color(3), [0, 0, 255]);
    }

    #[test]
    fn maps_hit_their_ends() {
        assert_eq!(ColorMap::Viridis.at(0.0), [0x44, 0x01, 0x54]);
        assert_eq!(ColorMap::Viridis.at(1.0), [0xfd, 0xe7, 0x25]);
        assert_eq!(ColorMap::Viridis.at(0.5), [0x21, 0x91, 0x8c]);
        assert_eq!(ColorMap::BlueRed.at(-3.0), [0, 0, 255]);
        assert_eq!(ColorMap::BlueWhiteRed.at(0.5), [255, 255, 255]);
        assert_eq!(ColorMap::Grey.at(f64::NAN), [128, 128, 128]);
    }
}
