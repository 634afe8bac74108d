//! What a check says: per entry right, wrong or unparsed, with the state where a
//! wrong entry differs and a hint where one is known.

use std::collections::BTreeMap;

use serde::Serialize;

/// The verdict on one answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Report {
    /// Every entry right.
    pub all_right: bool,
    /// What was checked, as Craig writes it (`³₄T`).
    pub title: String,
    /// Rows checked.
    pub rows: usize,
    /// Columns checked.
    pub cols: usize,
    /// One per entry, row by row.
    pub entries: Vec<Entry>,
    /// Remarks on the whole answer: extra rows, a reflection where a rotation
    /// belongs, several matrices pasted.
    pub notes: Vec<String>,
}

impl Report {
    /// The report without the kit's values: every entry's `expected` gone
    /// (the messages of wrong entries were made without it, see
    /// [`wrong_message`]). What an exercise's check gives: at the exercise's
    /// state the kit's value *is* the answer, so one wrong try would show it.
    pub fn withhold_values(&mut self) {
        for e in &mut self.entries {
            e.expected = None;
        }
    }
}

/// The line of a wrong entry: the kit's value and the typed one, and where
/// (`at`, if the check has a state to name). With `withhold` the kit's value
/// is left out (an exercise's check: [`Report::withhold_values`]).
#[must_use]
pub fn wrong_message(
    expected: Option<f64>,
    typed: f64,
    at: Option<&str>,
    withhold: bool,
) -> String {
    let what = match (withhold, expected) {
        (true, _) => format!("not the kit's value: {} typed", short(typed)),
        (false, Some(e)) => format!("{} expected, {} typed", short(e), short(typed)),
        (false, None) => format!("no branch expected, {} typed", short(typed)),
    };
    match at {
        Some(at) => format!("{what}, at {at}"),
        None => what,
    }
}

/// Right, wrong or unparsed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Equal to the right value at every state checked.
    Right,
    /// Different at some state.
    Wrong,
    /// Missing, or could not be read.
    Unparsed,
}

/// The verdict on one entry.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Entry {
    /// 1-based.
    pub row: usize,
    /// 1-based.
    pub col: usize,
    /// The verdict.
    pub status: Status,
    /// The entry as typed.
    pub text: String,
    /// The right value at `at` (for a right entry, at the first state).
    pub expected: Option<f64>,
    /// The typed entry's value there.
    pub got: Option<f64>,
    /// Where a wrong entry differs (for a right one, the first state checked).
    pub at: Option<At>,
    /// What the mistake probably is, where it is known.
    pub hint: Option<String>,
    /// One line for the student.
    pub message: String,
    /// For an unparsed entry: where reading stopped.
    pub position: Option<Position>,
}

/// A state of the check, in the answer's units: joint values (rad, or mm or m
/// for a prismatic joint), and the constants the entry names if they were moved.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct At {
    /// Joint values.
    pub q: Vec<f64>,
    /// Joint rates, for quantities that depend on them.
    pub qd: Option<Vec<f64>>,
    /// Joint accelerations, likewise.
    pub qdd: Option<Vec<f64>>,
    /// Constants moved from the arm's values, by name (`a2`).
    pub constants: BTreeMap<String, f64>,
}

/// A place in the answer's text (or in one entry's own text, for a JSON array).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Position {
    /// UTF-16 code units from the start: what a JavaScript string's indices count.
    pub offset: usize,
    /// UTF-16 code units of the part meant (0 at the end of the text).
    pub length: usize,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// The place counts within the entry's own text (a JSON array's string),
    /// not within the whole answer.
    pub in_entry: bool,
}

impl Position {
    /// Bytes `start..end` of `source` as a position.
    #[must_use]
    pub fn of(source: &str, start: usize, end: usize, in_entry: bool) -> Position {
        let mut start = start.min(source.len());
        while !source.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = end.clamp(start, source.len());
        while !source.is_char_boundary(end) {
            end += 1;
        }
        let before = &source[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |k| k + 1);
        Position {
            offset: before.encode_utf16().count(),
            length: source[start..end].encode_utf16().count(),
            line,
            column: source[line_start..start].chars().count() + 1,
            in_entry,
        }
    }
}

/// A number for messages: six significant figures, no trailing zeros.
#[must_use]
pub fn short(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&magnitude) {
        return format!("{x:.5e}");
    }
    let decimals = (5 - magnitude).max(0) as usize;
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers() {
        assert_eq!(short(70.0), "70");
        assert_eq!(short(-0.5), "-0.5");
        assert_eq!(short(0.123456789), "0.123457");
        assert_eq!(short(9810.0), "9810");
        assert_eq!(short(1.5e-7), "1.50000e-7");
    }

    #[test]
    fn positions_count_utf16_and_lines() {
        let p = Position::of("ab\nθ₁ + )", 11, 12, false);
        assert_eq!((p.line, p.column, p.offset, p.length), (2, 6, 8, 1));
    }
}
