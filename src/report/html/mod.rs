//! The report page `DIR/index.html` of `rotor run`: one self-contained file (no network: its CSS
//! and script inline, the figures' SVG inline, each chart's data inline as JSON) with the model's
//! summary and figures, then a section per study with its table, its figures and interactive
//! charts (`assets/chart.js`: hover readout, drag to zoom, double-click to reset). Every text
//! from the model (names, doc comments, tables, messages) is escaped for HTML.

mod charts;
mod escape;

use std::fmt::Write;

pub use charts::charts;
use escape::{attr, script_json, text};

/// The page's file name inside the output folder.
pub const PAGE: &str = "index.html";

const STYLE: &str = include_str!("assets/style.css");
const SCRIPT: &str = include_str!("assets/chart.js");
/// Runs first: records every error and `console.error` the page meets, for its self-test.
const GUARD: &str = include_str!("assets/guard.js");

/// An SVG file of the run: its name in the folder and its text.
#[derive(Clone, Debug)]
pub struct Figure {
    pub name: String,
    pub svg: String,
}

/// What the page shows.
pub struct Page {
    /// The model file as given on the command line.
    pub file: String,
    /// `rotor check`'s summary of the model.
    pub summary: String,
    /// Figures of the model itself (a drawing), shown with the summary.
    pub model_figures: Vec<Figure>,
    pub studies: Vec<Section>,
}

/// One study's section.
pub struct Section {
    pub name: String,
    pub kind: String,
    pub rotor: String,
    /// The title its table and figure carry.
    pub title: String,
    /// Its doc comment (`///` before the declaration), if any.
    pub doc: Option<String>,
    pub outcome: Outcome,
    /// Its data files in the folder (linked, relative).
    pub files: Vec<String>,
    pub figures: Vec<Figure>,
}

/// A study's result as the page shows it, or why there is none.
pub enum Outcome {
    Done {
        /// The text table `rotor run` prints.
        table: String,
        /// Chart specifications for `assets/chart.js` ([`charts`]).
        charts: Vec<serde_json::Value>,
    },
    /// The study failed with this message.
    Failed(String),
}

/// The page's HTML.
pub fn page(page: &Page) -> String {
    let mut out = String::new();
    let title = format!("rotor report: {}", page.file);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; \
         style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\n\
         <meta name=\"generator\" content=\"rotor {}\">\n<title>{}</title>\n<style>\n{STYLE}</style>\n\
         <script>\n{GUARD}</script>\n</head>\n<body>\n",
        env!("CARGO_PKG_VERSION"),
        text(&title)
    );
    header(&mut out, page);
    model(&mut out, page);
    for s in &page.studies {
        section(&mut out, s);
    }
    let _ = write!(out, "<script>\n{SCRIPT}</script>\n</body>\n</html>\n");
    out
}

/// The file's name, the tool's version and a contents list.
fn header(out: &mut String, page: &Page) {
    let _ = writeln!(
        out,
        "<header>\n<h1>{}</h1>\n<p class=\"meta\">rotor {} · {} {}</p>\n<nav><ol>",
        text(&page.file),
        env!("CARGO_PKG_VERSION"),
        page.studies.len(),
        if page.studies.len() == 1 { "study" } else { "studies" }
    );
    let _ = writeln!(out, "<li><a href=\"#model\">Model</a></li>");
    for s in &page.studies {
        let _ = writeln!(
            out,
            "<li><a href=\"#{}\">{}</a> <span class=\"kind\">{}</span></li>",
            attr(&anchor(&s.name)),
            text(&s.name),
            text(&s.kind)
        );
    }
    let _ = writeln!(out, "</ol></nav>\n</header>");
}

fn model(out: &mut String, page: &Page) {
    let _ = writeln!(
        out,
        "<section id=\"model\">\n<h2>Model</h2>\n<pre class=\"summary\">{}</pre>",
        text(page.summary.trim_end())
    );
    for f in &page.model_figures {
        figure(out, f);
    }
    let _ = writeln!(out, "</section>");
}

fn section(out: &mut String, s: &Section) {
    let _ = writeln!(
        out,
        "<section class=\"study\" id=\"{}\" data-study=\"{}\">\n<h2>{}</h2>",
        attr(&anchor(&s.name)),
        attr(&s.name),
        text(&s.name)
    );
    if let Some(doc) = &s.doc {
        let _ = writeln!(out, "<p class=\"doc\">{}</p>", text(doc));
    }
    let mut meta = format!("{} of {}", text(&s.kind), text(&s.rotor));
    for f in s.files.iter().chain(s.figures.iter().map(|f| &f.name)) {
        let _ = write!(meta, " · <a href=\"{}\">{}</a>", attr(f), text(f));
    }
    let _ = writeln!(out, "<p class=\"meta\">{meta}</p>");
    match &s.outcome {
        Outcome::Failed(message) => {
            let _ = writeln!(out, "<p class=\"failed\">This study failed: {}</p>", text(message));
        }
        Outcome::Done { table, charts } => {
            if !charts.is_empty() {
                let _ = writeln!(
                    out,
                    "<div class=\"charts\"></div>\n<script type=\"application/json\" class=\"chart-data\">{}</script>",
                    script_json(&serde_json::Value::from(charts.clone()))
                );
            }
            let _ = writeln!(out, "<pre class=\"table\">{}</pre>", text(table.trim_end()));
            for f in &s.figures {
                figure(out, f);
            }
        }
    }
    let _ = writeln!(out, "</section>");
}

/// An SVG figure, inline. One that declares ids (which could clash with another figure's on
/// the page) is embedded as an image instead, where its ids stay its own.
fn figure(out: &mut String, f: &Figure) {
    let svg = f.svg.trim_start();
    let svg = match svg.strip_prefix("<?xml") {
        Some(rest) => rest.split_once("?>").map_or(svg, |(_, body)| body.trim_start()),
        None => svg,
    };
    out.push_str("<figure>\n");
    if svg.contains(" id=") {
        let _ = write!(
            out,
            "<img alt=\"{}\" src=\"data:image/svg+xml;base64,{}\">",
            attr(&f.name),
            escape::base64(svg.as_bytes())
        );
    } else {
        out.push_str(svg.trim_end());
    }
    let _ = writeln!(out, "\n<figcaption>{}</figcaption>\n</figure>", text(&f.name));
}

/// The section id of study `name` (`study-fig8`).
fn anchor(name: &str) -> String {
    format!("study-{name}")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A doc comment or message holding markup reaches the page as text: no element, attribute
    /// or script of its own.
    #[test]
    fn model_text_is_escaped() {
        let hostile = "</script><img src=x onerror=alert(1)> & \"q\"";
        let page = page(&Page {
            file: "a<b>.rotor".into(),
            summary: hostile.into(),
            model_figures: Vec::new(),
            studies: vec![Section {
                name: "s".into(),
                kind: "modes".into(),
                rotor: "r".into(),
                title: "study s: modes of r".into(),
                doc: Some(hostile.into()),
                outcome: Outcome::Failed(hostile.into()),
                files: Vec::new(),
                figures: Vec::new(),
            }],
        });
        assert!(!page.contains("<img"), "{page}");
        assert!(!page.contains("a<b>"));
        let escaped = "&lt;/script&gt;&lt;img src=x onerror=alert(1)&gt; &amp; &quot;q&quot;";
        assert_eq!(
            page.matches(escaped).count(),
            3,
            "summary, doc and failure, each escaped"
        );
        // The page's own script elements only: the guard and the charts.
        assert_eq!(page.matches("<script>").count(), 2);
    }
}
