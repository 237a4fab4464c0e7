//! Typed readouts: the numbers, counts, flags and texts a demo shows beside the 3D view.
//!
//! A readout has a stable `id` (kebab-case, never translated, what tests and
//! `kaiten shot --readouts` address it by), a display `label`, and a typed [`Value`]. The one
//! formatting rule for an audience lives here ([`Value::display`], [`format_number`]):
//! significant digits that mean something, integers for counts, yes/no for flags, never "-0".
//! Headless, so the claims engine, the widgets (`ui::readouts` shows them) and the CLI share it.

use serde_json::json;

crate::text::table! {
    /// The readout panel's own strings.
    pub TEXT: Strings {
        yes: "yes", "はい";
        no: "no", "いいえ";
        timing: "(timing)", "（計測値）";
    }
}

/// What a readout holds.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A computed quantity and its unit ("°", "cm", "" for a plain ratio); reproducible run to
    /// run.
    Quantity {
        /// The value.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A wall-clock measurement (µs per solve, ms per frame): differs run to run, so the
    /// deterministic mode of the snapshot tests hides it.
    Timing {
        /// The value.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A count (iterations, threads, a frame index).
    Count(u64),
    /// A yes/no fact (converged, locked).
    Flag(bool),
    /// A name or a short phrase.
    Text(String),
}

impl Value {
    /// The kind as written in JSON: `quantity`, `timing`, `count`, `flag` or `text`.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Quantity { .. } => "quantity",
            Value::Timing { .. } => "timing",
            Value::Count(_) => "count",
            Value::Flag(_) => "flag",
            Value::Text(_) => "text",
        }
    }

    /// The number it holds (a count as f64), if it is one.
    pub fn number(&self) -> Option<f64> {
        match *self {
            Value::Quantity { value, .. } | Value::Timing { value, .. } => Some(value),
            Value::Count(n) => Some(n as f64),
            Value::Flag(_) | Value::Text(_) => None,
        }
    }

    /// The unit ("" for counts, flags and texts).
    pub fn unit(&self) -> &'static str {
        match *self {
            Value::Quantity { unit, .. } | Value::Timing { unit, .. } => unit,
            _ => "",
        }
    }

    /// False for a quantity or timing that is NaN or infinite (the smoke test's check).
    pub fn is_finite(&self) -> bool {
        self.number().is_none_or(f64::is_finite)
    }

    /// The value as a person reads it, with its unit: see [`format_number`].
    pub fn display(&self) -> String {
        let with_unit = |s: String, unit: &str| match unit {
            "" => s,
            u if u.starts_with(':') || u == "%" || u == "°" => format!("{s}{u}"),
            u => format!("{s} {u}"),
        };
        match self {
            Value::Quantity { value, unit } | Value::Timing { value, unit } => {
                with_unit(format_number(*value), unit)
            }
            Value::Count(n) => n.to_string(),
            Value::Flag(b) => if *b { TEXT.yes } else { TEXT.no }.get().to_string(),
            Value::Text(t) => t.clone(),
        }
    }
}

/// `s` without the zeros that end its decimals, nor a point left bare ("2.500" → "2.5",
/// "60.00" → "60"); whole numbers as they are.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// Significant digits of a shown quantity.
const SIGNIFICANT: i32 = 4;

/// Significant digits of a number shown in scientific notation: its power of ten is what a
/// reader takes in (9.4×10⁻⁵, not 9.353×10⁻⁵).
const SCIENTIFIC_SIGNIFICANT: usize = 2;

/// `value` with at most `SIGNIFICANT` (4) significant digits for an audience: fixed notation
/// from 1e-3 to below 1e6 (379.2, 41.03, 0.05123, 12345), scientific outside it with two
/// significant digits and the power of ten as a superscript (3×10⁻¹¹, 9.4×10⁻⁵, 1.2×10⁷), no
/// trailing zeros (60, not 60.00; 2.5, not 2.500), "0" for zero and for anything that rounds
/// to it, never "−0"; a negative with the minus sign U+2212 (−21.17, not the hyphen of
/// "-21.17"); "NaN", "∞" and "−∞" as themselves.
pub fn format_number(value: f64) -> String {
    if value.is_nan() {
        return "NaN".into();
    }
    if value.is_infinite() {
        return if value > 0.0 { "∞" } else { "−∞" }.into();
    }
    if value == 0.0 {
        return "0".into();
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        let s = format!("{:.*e}", SCIENTIFIC_SIGNIFICANT - 1, value);
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let exponent: i32 = exponent.parse().unwrap_or(0);
        return minus(&format!(
            "{}×10{}",
            trim_zeros(mantissa),
            superscript(exponent)
        ));
    }
    let decimals = (SIGNIFICANT - 1 - magnitude).max(0) as usize;
    fixed(value, decimals, true)
}

/// `value` with exactly `decimals` decimals (a plot's tick, whose step sets them: 1.0, 1.5,
/// 2.0), its minus typeset as [`format_number`]'s, never "−0".
pub fn format_fixed(value: f64, decimals: usize) -> String {
    fixed(value, decimals, false)
}

/// `value` at `decimals` decimals, without its trailing zeros where `trim`; "0" where it
/// rounds to zero (no "−0.000"), else a typeset minus.
fn fixed(value: f64, decimals: usize, trim: bool) -> String {
    let s = format!("{value:.decimals$}");
    let s = if trim { trim_zeros(&s) } else { &s };
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".into()
    } else {
        minus(s)
    }
}

/// `s` with a leading ASCII hyphen-minus as the minus sign U+2212, the one type sets.
fn minus(s: &str) -> String {
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s.to_string(),
    }
}

/// `n` in superscript digits, with a superscript minus where it is negative (⁻⁵, ¹¹).
pub fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let digits = n.unsigned_abs().to_string();
    let sign = if n < 0 { "⁻" } else { "" };
    sign.chars()
        .chain(digits.bytes().map(|b| DIGITS[usize::from(b - b'0')]))
        .collect()
}

/// One readout.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    /// Stable id (kebab-case; `kaiten shot --readouts`, tests).
    pub id: String,
    /// What a person reads beside the value.
    pub label: String,
    /// The value.
    pub value: Value,
    /// A headline readout (the figure the slide is about), in this colour (linear RGBA, from
    /// the palette): shown first and large (`ui::readouts::show_headlines`).
    pub headline: Option<[f32; 4]>,
    /// Below this magnitude the value is shown as 0 (rounding noise of a quantity that is 0
    /// in exact arithmetic, 1.4e-14°); the value itself, in JSON and tests, is kept.
    pub resolution: f64,
}

impl Readout {
    /// A quantity `value` in `unit`.
    pub fn quantity(
        id: impl Into<String>,
        label: impl Into<String>,
        value: f64,
        unit: &'static str,
    ) -> Self {
        Self::with(id, label, Value::Quantity { value, unit })
    }

    /// A wall-clock measurement `value` in `unit` (hidden in deterministic mode).
    pub fn timing(
        id: impl Into<String>,
        label: impl Into<String>,
        value: f64,
        unit: &'static str,
    ) -> Self {
        Self::with(id, label, Value::Timing { value, unit })
    }

    /// A count.
    pub fn count(id: impl Into<String>, label: impl Into<String>, n: usize) -> Self {
        Self::with(id, label, Value::Count(n as u64))
    }

    /// A yes/no flag.
    pub fn flag(id: impl Into<String>, label: impl Into<String>, b: bool) -> Self {
        Self::with(id, label, Value::Flag(b))
    }

    /// A text.
    pub fn text(id: impl Into<String>, label: impl Into<String>, text: impl Into<String>) -> Self {
        Self::with(id, label, Value::Text(text.into()))
    }

    fn with(id: impl Into<String>, label: impl Into<String>, value: Value) -> Self {
        Self {
            id: id.into(),
            label: label.into(),
            value,
            headline: None,
            resolution: 0.0,
        }
    }

    /// Shows magnitudes below `resolution` as 0 (the value is kept as computed).
    pub fn resolution(mut self, resolution: f64) -> Self {
        self.resolution = resolution;
        self
    }

    /// This readout as a headline in `color` (linear RGBA from the palette).
    pub fn headline(mut self, color: [f32; 4]) -> Self {
        self.headline = Some(color);
        self
    }

    /// The JSON object of `kaiten shot --readouts`: id, label, value, unit, kind, headline.
    pub fn to_json(&self) -> serde_json::Value {
        let value = match &self.value {
            Value::Quantity { value, .. } | Value::Timing { value, .. } => json!(value),
            Value::Count(n) => json!(n),
            Value::Flag(b) => json!(b),
            Value::Text(t) => json!(t),
        };
        json!({
            "id": self.id,
            "label": self.label,
            "value": value,
            "unit": self.value.unit(),
            "kind": self.value.kind(),
            "headline": self.headline.is_some(),
        })
    }
}

/// A readout id made from a display name: lower case, every run of other characters one `-`
/// ("Vec3+Quat" → "vec3-quat", "linear Euler" → "linear-euler").
pub fn slug(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for c in name.chars() {
        if c.is_alphanumeric() {
            out.extend(c.to_lowercase());
        } else if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    out.trim_end_matches('-').to_string()
}

/// The readout `id` of `readouts`.
pub fn find<'a>(readouts: &'a [Readout], id: &str) -> Option<&'a Readout> {
    readouts.iter().find(|r| r.id == id)
}

/// The number of readout `id`; the error lists the ids there are (what a test prints).
pub fn number(readouts: &[Readout], id: &str) -> Result<f64, String> {
    let r = find(readouts, id).ok_or_else(|| {
        let ids: Vec<&str> = readouts.iter().map(|r| r.id.as_str()).collect();
        format!("no readout {id:?}; there are {ids:?}")
    })?;
    r.value
        .number()
        .ok_or_else(|| format!("readout {id:?} is a {}, not a number", r.value.kind()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_four_significant_digits_and_no_negative_zero() {
        assert_eq!(superscript(-5), "⁻⁵");
        assert_eq!(superscript(12), "¹²");
        assert_eq!(format_number(379.234), "379.2");
        assert_eq!(format_number(41.0312), "41.03");
        assert_eq!(format_number(0.051234), "0.05123");
        assert_eq!(format_number(12345.6), "12346");
        assert_eq!(format_number(3.0e-11), "3×10⁻¹¹");
        assert_eq!(format_number(9.353e-5), "9.4×10⁻⁵");
        assert_eq!(format_number(-0.0), "0");
        assert_eq!(format_number(-0.00000001), "−1×10⁻⁸");
        assert_eq!(format_number(-0.00099999), "−1×10⁻³");
        assert_eq!(format_number(-0.0012344), "−0.001234");
        assert_eq!(format_number(-0.00001), "−1×10⁻⁵");
        assert_eq!(format_number(-0.00004), "−4×10⁻⁵");
        assert_eq!(format_number(0.0), "0");
        assert_eq!(format_number(-2.5), "−2.5");
        assert_eq!(format_number(-21.1749), "−21.17");
        assert_eq!(format_number(f64::INFINITY), "∞");
        assert_eq!(format_number(f64::NEG_INFINITY), "−∞");
        assert_eq!(format_fixed(-20.0, 0), "−20");
        assert_eq!(format_fixed(1.0, 1), "1.0");
        assert_eq!(format_fixed(-0.04, 1), "0");
        assert_eq!(format_number(60.0), "60");
        assert_eq!(format_number(100.0), "100");
        assert_eq!(format_number(1.2e7), "1.2×10⁷");
        assert_eq!(format_number(1500.0), "1500");
    }

    #[test]
    fn counts_and_flags_are_not_floats() {
        assert_eq!(Readout::count("i", "iterations", 3).value.display(), "3");
        assert_eq!(Readout::flag("c", "converged", true).value.display(), "yes");
        assert_eq!(
            Readout::quantity("a", "angle", 41.03, "°").value.display(),
            "41.03°"
        );
        assert_eq!(
            Readout::quantity("r", "residual", 379.0, "mm")
                .value
                .display(),
            "379 mm"
        );
    }

    #[test]
    fn json_carries_id_kind_and_unit() {
        let j = Readout::count("karcher-iterations", "Karcher iterations", 3).to_json();
        assert_eq!(j["id"], "karcher-iterations");
        assert_eq!(j["kind"], "count");
        assert_eq!(j["value"], 3);
        let j = Readout::timing("solve", "solve", 12.5, "µs").to_json();
        assert_eq!(j["kind"], "timing");
        assert_eq!(j["unit"], "µs");
    }

    #[test]
    fn slugs_are_kebab_case() {
        assert_eq!(slug("Vec3+Quat"), "vec3-quat");
        assert_eq!(slug("linear Euler"), "linear-euler");
        assert_eq!(slug("quat+expmap"), "quat-expmap");
        assert_eq!(slug("RK4"), "rk4");
    }

    #[test]
    fn number_names_the_ids_there_are() {
        let r = [Readout::quantity("a", "A", 1.0, "")];
        assert_eq!(number(&r, "a"), Ok(1.0));
        assert!(number(&r, "b").unwrap_err().contains("\"a\""));
    }
}
