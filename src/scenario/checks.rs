//! Broken rules as they are found: the one collector that every options struct's `validate`
//! and the scenario validator push to.

use crate::error::{Issue, Rule};
use crate::geom::num;

/// Issues collected so far, in the order found.
#[derive(Debug, Default)]
pub(crate) struct Checks {
    pub(crate) issues: Vec<Issue>,
}

impl Checks {
    /// Records one broken rule: the item, the field, its value as written, what is wrong and
    /// the fix.
    pub(crate) fn push(
        &mut self,
        rule: Rule,
        item: &str,
        field: &str,
        value: String,
        problem: &str,
        fix: &str,
    ) {
        self.issues.push(Issue {
            rule,
            item: item.to_owned(),
            field: field.to_owned(),
            value,
            problem: problem.to_owned(),
            fix: fix.to_owned(),
        });
    }

    /// An out-of-range issue for `field` = `value` of `item` unless `ok`.
    pub(crate) fn range(
        &mut self,
        ok: bool,
        item: &str,
        field: &str,
        value: f64,
        problem: &str,
        fix: &str,
    ) {
        if !ok {
            self.push(Rule::OutOfRange, item, field, num(value), problem, fix);
        }
    }

    /// Each `(field, value, lo, hi)` of `item` inside [lo, hi]. Values ≤ 0 have their own
    /// rule (positive, at least 1), so only positive values below `lo` are reported here.
    pub(crate) fn in_ranges(&mut self, item: &str, fields: &[(&str, f64, f64, f64)]) {
        for &(field, v, lo, hi) in fields {
            if v > hi || (v < lo && v > 0.0) {
                self.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    num(v),
                    &format!("is outside [{}, {}]", num(lo), num(hi)),
                    "give a value inside that range (docs/scenario-format.md gives every field's range)",
                );
            }
        }
    }
}
