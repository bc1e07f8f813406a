//! Supported ranges of values and how messages print numbers, as the
//! Tether FMU's variable table does: `(0, 1e8]`, with `(` `)` excluding a
//! bound and `[` `]` including it.

use std::fmt;

/// An interval of supported values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Range {
    lo: f64,
    hi: f64,
    lo_open: bool,
    hi_open: bool,
}

impl Range {
    /// `(0, hi]`.
    pub const fn positive(hi: f64) -> Range {
        Range {
            lo: 0.0,
            hi,
            lo_open: true,
            hi_open: false,
        }
    }

    /// `[0, hi]`.
    pub const fn non_negative(hi: f64) -> Range {
        Range::closed(0.0, hi)
    }

    /// `[-h, h]`.
    pub const fn symmetric(h: f64) -> Range {
        Range::closed(-h, h)
    }

    /// `[lo, hi]`.
    pub const fn closed(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            hi,
            lo_open: false,
            hi_open: false,
        }
    }

    /// `[lo, hi)`.
    pub const fn right_open(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            hi,
            lo_open: false,
            hi_open: true,
        }
    }

    /// `x` is in the range (never a NaN).
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.lo_open {
            x > self.lo
        } else {
            x >= self.lo
        };
        let below = if self.hi_open {
            x < self.hi
        } else {
            x <= self.hi
        };
        above && below
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}, {}{}",
            if self.lo_open { "(" } else { "[" },
            number(self.lo),
            number(self.hi),
            if self.hi_open { ")" } else { "]" }
        )
    }
}

/// A number as messages print it: plain between 1e-4 and 1e7, else in
/// exponent form (`1e8`, `2.5e-6`), as the Tether FMU prints its values.
pub(crate) fn number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_print_and_hold_like_the_fmus() {
        assert_eq!(Range::positive(1e8).to_string(), "(0, 1e8]");
        assert_eq!(Range::right_open(0.0, 1.0).to_string(), "[0, 1)");
        assert_eq!(Range::symmetric(10.0).to_string(), "[-10, 10]");
        assert!(!Range::positive(1.0).contains(0.0));
        assert!(Range::non_negative(1.0).contains(0.0));
        assert!(!Range::right_open(0.0, 1.0).contains(1.0));
        assert!(!Range::closed(0.0, 1.0).contains(f64::NAN));
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(2.5e-6), "2.5e-6");
        assert_eq!(number(1e13), "1e13");
    }
}
