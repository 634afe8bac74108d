//! "place: problem" messages, collected while reading input.
//!
//! Every reader of outside input (a model's JSON, the JavaScript API's arguments,
//! the page's URL hash) reports what is wrong as a list of problems, each with the
//! place where it was found: `joints[3].alpha: not a finite number (the text
//! "ninety")`. A [`Problems`] collects them in the order found and writes them as
//! one message.
//!
//! Bad input can be large (a pasted model of thousands of joints whose every field
//! is wrong), so collecting stays linear in the problems found and the message
//! stays short: it lists the first [`LISTED`] problems and counts the rest
//! ("and 5,612 more").

use std::collections::HashSet;
use std::fmt;

use glam::DVec3;

/// How many problems a message lists before it counts the rest.
pub const LISTED: usize = 30;

/// The most characters of a piece of the input a message quotes.
pub const QUOTED: usize = 40;

/// Problems found in one piece of input, each as `(place, problem)`.
///
/// A place has at most one problem: the first found there. So a field that could
/// not be read is not reported again, as "not a finite number", by the checks of
/// its value.
#[derive(Clone, Debug, Default)]
pub struct Problems {
    /// The first [`LISTED`] problems, in the order found.
    listed: Vec<(String, String)>,
    /// Every place that has a problem.
    places: HashSet<String>,
}

impl Problems {
    /// No problems yet.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Records `problem` at `place` (empty for the input as a whole), unless
    /// `place` already has one.
    pub fn add(&mut self, place: impl Into<String>, problem: impl Into<String>) {
        let place = place.into();
        if self.places.contains(&place) {
            return;
        }
        if self.listed.len() < LISTED {
            self.listed.push((place.clone(), problem.into()));
        }
        self.places.insert(place);
    }

    /// Whether nothing was found.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.places.is_empty()
    }

    /// How many problems were found, listed or not.
    #[must_use]
    pub fn len(&self) -> usize {
        self.places.len()
    }

    /// The problems the message lists, in the order found.
    #[must_use]
    pub fn listed(&self) -> &[(String, String)] {
        &self.listed
    }

    /// How many problems were found beyond those listed.
    #[must_use]
    pub fn more(&self) -> usize {
        self.len() - self.listed.len()
    }

    /// Each listed problem as `place: problem`, then `and N more problems` if some
    /// were left out.
    #[must_use]
    pub fn messages(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .listed
            .iter()
            .map(|(place, problem)| message(place, problem))
            .collect();
        if self.more() > 0 {
            out.push(and_more(self.more()));
        }
        out
    }
}

/// `place: problem`, or the problem alone for the input as a whole.
#[must_use]
pub fn message(place: &str, problem: &str) -> String {
    if place.is_empty() {
        problem.to_string()
    } else {
        format!("{place}: {problem}")
    }
}

/// `and 1 more problem`, `and 5612 more problems`.
#[must_use]
pub fn and_more(n: usize) -> String {
    format!("and {n} more problem{}", if n == 1 { "" } else { "s" })
}

/// A number as a message writes it: `0.25`, `-3`, and in exponent form beyond
/// `1e15` or below `1e-6` (`1e308`, `5e-324`), never a hundred digits.
#[must_use]
pub fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-6..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `text` cut to its first [`QUOTED`] characters, with `...` after if it was
/// longer: a piece of the input as a message names it.
#[must_use]
pub fn shorten(text: &str) -> String {
    match text.char_indices().nth(QUOTED) {
        Some((end, _)) => format!("{}...", &text[..end]),
        None => text.to_string(),
    }
}

/// `text` as a message quotes it: at most [`QUOTED`] characters, in quotes, with
/// `...` after if it was longer.
#[must_use]
pub fn quote(text: &str) -> String {
    match text.char_indices().nth(QUOTED) {
        Some((end, _)) => format!("{:?}...", &text[..end]),
        None => format!("{text:?}"),
    }
}

// The checks of one value, each Err a "place: problem" message naming `what`: the
// specs' numbers (a trajectory's, a simulation's, a controller's gains).

/// A finite number > 0.
pub fn positive(what: &str, x: f64) -> Result<(), String> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(format!("{what}: must be a finite number > 0 (got {x})"))
    }
}

/// A finite number >= 0.
pub fn non_negative(what: &str, x: f64) -> Result<(), String> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(format!("{what}: must be a finite number >= 0 (got {x})"))
    }
}

/// Three finite numbers.
pub fn finite3(what: &str, v: DVec3) -> Result<(), String> {
    match v.to_array().iter().position(|x| !x.is_finite()) {
        Some(k) => Err(format!("{what}[{k}]: not a finite number ({})", v[k])),
        None => Ok(()),
    }
}

impl fmt::Display for Problems {
    /// The messages joined by `; `.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.messages().join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_place_keeps_its_first_problem() {
        let mut p = Problems::new();
        p.add("joints[0].a", "not a finite number (the text \"x\")");
        p.add("joints[0].a", "not a finite number (NaN)");
        p.add("", "malformed");
        assert_eq!(p.len(), 2);
        assert_eq!(
            p.to_string(),
            "joints[0].a: not a finite number (the text \"x\"); malformed"
        );
    }

    #[test]
    fn long_lists_are_cut_and_counted() {
        let mut p = Problems::new();
        for i in 0..LISTED + 7 {
            p.add(format!("joints[{i}].a"), "bad");
        }
        assert_eq!(
            (p.len(), p.listed().len(), p.more()),
            (LISTED + 7, LISTED, 7)
        );
        let messages = p.messages();
        assert_eq!(messages.len(), LISTED + 1);
        assert_eq!(messages[LISTED], "and 7 more problems");
        assert_eq!(and_more(1), "and 1 more problem");
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(1e308), "1e308");
        assert_eq!(number(5e-324), "5e-324");
        assert_eq!(number(f64::NAN), "NaN");
    }

    #[test]
    fn quotes_are_short() {
        assert_eq!(quote("abc"), "\"abc\"");
        let long = "x".repeat(1000);
        assert_eq!(quote(&long), format!("\"{}\"...", "x".repeat(QUOTED)));
        assert_eq!(shorten(&long), format!("{}...", "x".repeat(QUOTED)));
        assert_eq!(shorten("abc"), "abc");
        // Characters, not bytes: no split inside a multi-byte character.
        assert_eq!(
            quote(&"é".repeat(QUOTED)),
            format!("\"{}\"", "é".repeat(QUOTED))
        );
    }
}
