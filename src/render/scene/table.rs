//! How a style table is declared, once: `tables!` writes the serde table, a [`Key`] for
//! every numeric key (its meaning and the values it allows), and, for each key bound to a
//! field of the scene, its parse (laid over a base), its print and its check.
//!
//! A key's line in a declaration reads
//! `height_mm: Option<f32> = "hair height" 1.0..=150.0 => height,`: the key, its type in
//! the file, its meaning, its range and the field it sets (`=> comb.length * 100.0` for a
//! field in metres given in centimetres). Keys without `=>` are read and written by hand.

use crate::error::{Error, Result};
use glam::{Vec2, Vec3};
use std::fmt::Display;

/// A numeric key of a style table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    /// The key as written in a style file.
    pub name: &'static str,
    /// What it sets, as docs/STYLE_FORMAT.md and `--help` say it.
    pub meaning: &'static str,
    /// Smallest value allowed.
    pub lo: f64,
    /// Largest value allowed.
    pub hi: f64,
    /// A three-component value, each component in range.
    pub each: bool,
    /// What else is required, after the range (empty for nothing).
    pub note: &'static str,
}

/// A number as the documents write it: a true minus, thousands grouped from 10,000.
fn number(v: f64) -> String {
    let digits = format!("{}", v.abs());
    let (int, frac) = digits.split_once('.').unwrap_or((&digits, ""));
    let int = match int.len() > 4 {
        true => {
            let mut grouped = String::new();
            for (i, c) in int.chars().enumerate() {
                if i > 0 && (int.len() - i) % 3 == 0 {
                    grouped.push(',');
                }
                grouped.push(c);
            }
            grouped
        }
        false => int.to_string(),
    };
    let sign = if v < 0.0 { "−" } else { "" };
    match frac {
        "" => format!("{sign}{int}"),
        f => format!("{sign}{int}.{f}"),
    }
}

impl Key {
    /// What is allowed, as the documents say it: `0.05 – 10`, `each 0 – 1`.
    pub fn allowed(&self) -> String {
        let each = if self.each { "each " } else { "" };
        let range = format!("{each}{} – {}", number(self.lo), number(self.hi));
        match self.note {
            "" => range,
            note => format!("{range} {note}"),
        }
    }

    /// The `--help` text of a flag that sets this key: its meaning and what is allowed.
    pub fn help(&self) -> String {
        format!("{}; allowed {}.", self.meaning, self.allowed())
    }

    /// `value` at the key path `path` (`layer[0].curly.height_mm`), refused unless finite
    /// and in range.
    pub fn check<T: Into<f64> + Display + Copy>(&self, path: &str, value: T) -> Result<()> {
        let v: f64 = value.into();
        if !v.is_finite() {
            return Err(Error::Input(format!(
                "{path} must be a finite number, got {value}"
            )));
        }
        if v < self.lo || v > self.hi {
            return Err(Error::Input(format!(
                "{path} must be between {} and {}, got {value}",
                self.lo, self.hi
            )));
        }
        Ok(())
    }

    /// [`Key::check`] of each component of a vector key.
    pub fn check_each(&self, path: &str, v: Vec3) -> Result<()> {
        for (axis, c) in ["x", "y", "z"].iter().zip(v.to_array()) {
            self.check(&format!("{path}.{axis}"), c)?;
        }
        Ok(())
    }

    /// [`Key::check`] at `prefix.name`.
    pub fn check_in<T: Into<f64> + Display + Copy>(&self, prefix: &str, value: T) -> Result<()> {
        self.check(&format!("{prefix}.{}", self.name), value)
    }
}

/// The f32 that, divided by `scale` as the parser does, gives `v` back exactly (a value in
/// mm or cm for one stored in metres), written as briefly as it can be.
pub fn scaled(v: f32, scale: f32) -> f32 {
    if scale == 1.0 {
        return v;
    }
    let mut c = v * scale;
    // The product can be an ulp off; step towards the value that divides back exactly.
    for _ in 0..8 {
        let back = c / scale;
        if back == v {
            return c;
        }
        c = if back < v { c.next_up() } else { c.next_down() };
    }
    v * scale
}

/// A value as a style file gives it (`Self`) for a scene field of type `T`, `scale` file
/// units to the field's one: how a bound key is read, written and checked.
pub trait Bound<T>: Sized {
    /// The field's value for this file value.
    fn read(self, scale: f32) -> T;
    /// The file value that reads back as `v` exactly.
    fn write(v: T, scale: f32) -> Self;
    /// What the file would say for `v`, for its range check (the field times the scale).
    fn of(v: T, scale: f32) -> Self;
}

/// A value of a numeric key as a file gives it, checked against the key's range.
pub trait Checked {
    /// Checks it against `key` at `prefix.key`.
    fn check(self, key: &Key, prefix: &str) -> Result<()>;
}

impl Bound<f32> for f32 {
    fn read(self, scale: f32) -> f32 {
        self / scale
    }
    fn write(v: f32, scale: f32) -> f32 {
        scaled(v, scale)
    }
    fn of(v: f32, scale: f32) -> f32 {
        v * scale
    }
}

impl Bound<f64> for f64 {
    fn read(self, scale: f32) -> f64 {
        self / f64::from(scale)
    }
    fn write(v: f64, scale: f32) -> f64 {
        v * f64::from(scale)
    }
    fn of(v: f64, scale: f32) -> f64 {
        v * f64::from(scale)
    }
}

impl Bound<u32> for u32 {
    fn read(self, _scale: f32) -> u32 {
        self
    }
    fn write(v: u32, _scale: f32) -> u32 {
        v
    }
    fn of(v: u32, _scale: f32) -> u32 {
        v
    }
}

impl Bound<Vec3> for [f32; 3] {
    fn read(self, scale: f32) -> Vec3 {
        Vec3::from(self) / scale
    }
    fn write(v: Vec3, scale: f32) -> [f32; 3] {
        v.to_array().map(|c| scaled(c, scale))
    }
    fn of(v: Vec3, scale: f32) -> [f32; 3] {
        (v * scale).to_array()
    }
}

impl Bound<Vec2> for [f32; 2] {
    fn read(self, scale: f32) -> Vec2 {
        Vec2::from(self) / scale
    }
    fn write(v: Vec2, scale: f32) -> [f32; 2] {
        v.to_array().map(|c| scaled(c, scale))
    }
    fn of(v: Vec2, scale: f32) -> [f32; 2] {
        (v * scale).to_array()
    }
}

impl Bound<[f32; 2]> for [f32; 2] {
    fn read(self, scale: f32) -> [f32; 2] {
        self.map(|c| c / scale)
    }
    fn write(v: [f32; 2], scale: f32) -> [f32; 2] {
        v.map(|c| scaled(c, scale))
    }
    fn of(v: [f32; 2], scale: f32) -> [f32; 2] {
        v.map(|c| c * scale)
    }
}

impl Checked for f32 {
    fn check(self, key: &Key, prefix: &str) -> Result<()> {
        key.check_in(prefix, self)
    }
}

impl Checked for f64 {
    fn check(self, key: &Key, prefix: &str) -> Result<()> {
        // Checked as the f32 the shaders get.
        key.check_in(prefix, self as f32)
    }
}

impl Checked for u32 {
    fn check(self, key: &Key, prefix: &str) -> Result<()> {
        key.check_in(prefix, self)
    }
}

impl Checked for [f32; 3] {
    fn check(self, key: &Key, prefix: &str) -> Result<()> {
        key.check_each(&format!("{prefix}.{}", key.name), Vec3::from(self))
    }
}

impl Checked for [f32; 2] {
    fn check(self, key: &Key, prefix: &str) -> Result<()> {
        let path = format!("{prefix}.{}", key.name);
        self.iter().try_for_each(|&c| key.check(&path, c))
    }
}

/// Declares each module's serde tables and, for every field given a meaning and a range,
/// a [`Key`] constant of the field's name, listed in order in the module's `TABLE`. A
/// table is declared `for` the scene type its bound keys (`=> field`) set: its
/// `lay_over`, `fill` and `check` read, write and check those keys.
// Its locals end in `_`: a key may be called `v` or `p`, and a constant of that name would
// be matched in their place. The expansion's `$(...)?` groups nest as the declaration's do: a binding lives inside its
// key's range, so that every bound key has a range to be checked against.
macro_rules! tables {
    ($(
        $(#[$mdoc:meta])* $module:ident {
            $(
                $(#[$sattr:meta])* $table:ident for $params:ty {
                    $(
                        $(#[$fattr:meta])* $field:ident: $ty:ty
                        $(= $meaning:literal $lo:tt..=$hi:tt $($each:ident)? $(($note:literal))?
                            $(=> $($path:ident).+ $(* $scale:literal)?)?)?,
                    )*
                }
            )*
        }
    )*) => {
        $(
            $(#[$mdoc])*
            pub mod $module {
                #![allow(non_upper_case_globals, unused_imports)]
                use super::*;
                use $crate::render::scene::table::{Bound, Checked, Key};
                $(
                    $(#[$sattr])*
                    pub struct $table {
                        $(
                            $(#[$fattr])*
                            $(#[doc = concat!($meaning, ".")])?
                            pub $field: $ty,
                        )*
                    }
                    impl $crate::render::scene::table::BoundTable<$params> for $table {
                        #[allow(unused_variables)]
                        fn lay_over(&self, p_: &mut $params) {
                            $($($(
                                if let Some(value_) = self.$field {
                                    p_.$($path).+ = value_.read(1.0 $(* $scale as f32)?);
                                }
                            )?)?)*
                        }
                        #[allow(unused_variables)]
                        fn fill(&mut self, p_: &$params) {
                            $($($(
                                self.$field = Some(Bound::write(p_.$($path).+, 1.0 $(* $scale as f32)?));
                            )?)?)*
                        }
                    }
                    impl $table {
                        /// Checks the fields of `p` the bound keys set against their
                        /// ranges, naming each `prefix.key`.
                        #[allow(unused_variables)]
                        pub fn check(p_: &$params, prefix_: &str) -> $crate::error::Result<()> {
                            $($($(
                                let value_: <$ty as $crate::render::scene::table::FileValue>::Value =
                                    Bound::of(p_.$($path).+, 1.0 $(* $scale as f32)?);
                                Checked::check(value_, &$field, prefix_)?;
                            )?)?)*
                            Ok(())
                        }
                    }
                    $($(
                        #[doc = concat!("`", stringify!($field), "`: ", $meaning, ".")]
                        pub const $field: Key = Key {
                            name: stringify!($field),
                            meaning: $meaning,
                            lo: $lo as f64,
                            hi: $hi as f64,
                            each: <[&str]>::len(&[$(stringify!($each)),*]) > 0,
                            note: concat!("" $(, $note)?),
                        };
                    )?)*
                )*
                /// The numeric keys, in order.
                pub const TABLE: &[Key] = &[$($($({
                    let _ = $meaning;
                    $field
                },)?)*)*];
            }
        )*
    };
}
pub(crate) use tables;

/// A table whose keys are bound to the fields of a scene type `P` (see `tables!`).
pub trait BoundTable<P> {
    /// Sets the fields of `p` that this table's bound keys give.
    fn lay_over(&self, p: &mut P);
    /// Writes every bound key from `p`.
    fn fill(&mut self, p: &P);
}

/// `table` with every key bound to a field of `p` written from it.
pub fn filled<P, T: BoundTable<P>>(mut table: T, p: &P) -> T {
    table.fill(p);
    table
}

/// The value inside a file's `Option<T>` key: what a bound key's check sees.
pub trait FileValue {
    /// `T`.
    type Value;
}

impl<T> FileValue for Option<T> {
    type Value = T;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_in_the_documents() {
        assert_eq!(number(-3600.0), "−3600");
        assert_eq!(number(2_000_000.0), "2,000,000");
        assert_eq!(number(10_000.0), "10,000");
        assert_eq!(number(0.000001), "0.000001");
    }

    #[test]
    fn a_scaled_value_reads_back_exactly() {
        for v in [0.0006f32, 0.011, 1.5, 0.07, 1e-6] {
            assert_eq!(scaled(v, 1000.0) / 1000.0, v);
            assert_eq!(scaled(v, 100.0) / 100.0, v);
        }
    }
}
