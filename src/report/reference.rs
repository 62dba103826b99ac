//! Reference tables for docs/language.md, generated from the code that enforces them (the field
//! schemas and the unit registry), so the manual cannot drift: a test compares them.

use std::fmt::Write;

use crate::check::fields_doc::{bounds_text, default_text, type_text};
use crate::check::schema;
use crate::units;

/// A Markdown table of every declaration kind's fields, one `####` section per kind.
pub fn field_tables() -> String {
    let mut out = String::new();
    for s in schema::all() {
        let _ = writeln!(out, "#### `{}`\n\n{}\n", s.kind, s.doc);
        let _ = writeln!(out, "| field | type | default | bounds | meaning |");
        let _ = writeln!(out, "|---|---|---|---|---|");
        for f in s.fields {
            let _ = writeln!(
                out,
                "| `{}` | {} | {} | {} | {} |",
                f.name,
                type_text(f),
                default_text(f),
                bounds_text(f),
                f.doc.replace('|', "\\|")
            );
        }
        out.push('\n');
    }
    out
}

/// The unit table and the prefix table.
pub fn unit_tables() -> String {
    let mut out = String::from("| unit | name | SI value | dimension | prefixes |\n|---|---|---|---|---|\n");
    for u in units::units() {
        let _ = writeln!(
            out,
            "| `{}` | {} | {} {} | {} | {} |",
            u.symbol,
            u.name,
            crate::number::sig(u.factor, 9),
            u.dim.base_units(),
            u.dim.describe(),
            if u.prefixable { "yes" } else { "no" }
        );
    }
    out.push_str("\n| prefix | name | factor |\n|---|---|---|\n");
    for (symbol, name, factor) in units::prefixes() {
        let _ = writeln!(out, "| `{symbol}` | {name} | {} |", crate::number::sig(*factor, 3));
    }
    out
}
