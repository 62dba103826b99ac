//! The TextMate grammar of editors/textmate, run over every shipped model. Goal: the grammar an
//! editor highlights with opens no region it does not close, and gives every character that is not
//! blank a scope of its own (nothing falls through to the bare `source.rotor`).
//!
//! The engine here is a small interpreter of the part of TextMate that the grammar uses, with
//! TextMate's rules: the text is tokenised line by line (each line with its `\n`); at each point
//! the earliest match among the current region's patterns wins, ties going to the region's `end`
//! and then to the first pattern listed; `include` of `#name` and `$self`; `match` with `captures`,
//! `begin`/`end` with their captures and `patterns`. Its regular expressions are the `regex`
//! crate's with `(?m)`, so `^` and `$` are line boundaries as in Oniguruma; the grammar uses only
//! constructs both engines read alike (no look-around, no back-references), and this test fails
//! on any it cannot compile. Checked once against the engine VS Code uses (vscode-textmate 9 with
//! vscode-oniguruma, outside the repository): on the shipped models both give every one of the
//! 13,999 non-blank characters the same scopes, and leave no region open.

use std::collections::BTreeMap;
use std::path::Path;

use regex::Regex;
use serde_json::Value;

use crate::common::repo;

/// A compiled rule.
enum Rule {
    Match {
        re: Regex,
        name: Option<String>,
        captures: BTreeMap<usize, String>,
    },
    Region {
        begin: Regex,
        end: Regex,
        name: Option<String>,
        begin_captures: BTreeMap<usize, String>,
        end_captures: BTreeMap<usize, String>,
        patterns: Vec<usize>,
    },
    /// Only `patterns` (a repository entry that groups others).
    Group(Vec<usize>),
}

struct Grammar {
    rules: Vec<Rule>,
    top: Vec<usize>,
}

fn regex(s: &str) -> Regex {
    Regex::new(&format!("(?m){s}")).unwrap_or_else(|e| panic!("the grammar's regex `{s}` must compile: {e}"))
}

fn captures(v: &Value) -> BTreeMap<usize, String> {
    v.as_object()
        .map(|m| {
            m.iter()
                .map(|(k, c)| {
                    let name = c["name"].as_str().expect("a capture has a name").to_string();
                    (k.parse().expect("a capture is numbered"), name)
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Compile the grammar: every rule once, includes resolved to rule indices.
fn compile(g: &Value) -> Grammar {
    let repository = g["repository"].as_object().expect("a repository");
    let mut rules: Vec<Rule> = Vec::new();
    let mut named: BTreeMap<String, usize> = BTreeMap::new();
    // Repository entries first, so that includes can refer to them by index.
    for name in repository.keys() {
        named.insert(name.clone(), rules.len());
        rules.push(Rule::Group(Vec::new()));
    }
    let self_index = rules.len();
    rules.push(Rule::Group(Vec::new()));
    fn build(v: &Value, rules: &mut Vec<Rule>, named: &BTreeMap<String, usize>, self_index: usize) -> Rule {
        let list = |v: &Value, rules: &mut Vec<Rule>| -> Vec<usize> {
            v.as_array()
                .map(|ps| {
                    ps.iter()
                        .map(|p| match p["include"].as_str() {
                            Some("$self") => self_index,
                            Some(inc) => *named
                                .get(inc.strip_prefix('#').expect("includes are #name or $self"))
                                .unwrap_or_else(|| panic!("unknown include {inc}")),
                            None => {
                                let r = build(p, rules, named, self_index);
                                rules.push(r);
                                rules.len() - 1
                            }
                        })
                        .collect()
                })
                .unwrap_or_default()
        };
        let name = v["name"].as_str().map(str::to_string);
        if let Some(m) = v["match"].as_str() {
            Rule::Match {
                re: regex(m),
                name,
                captures: captures(&v["captures"]),
            }
        } else if let Some(b) = v["begin"].as_str() {
            let patterns = list(&v["patterns"], rules);
            let both = captures(&v["captures"]);
            let or_both = |c: BTreeMap<usize, String>| if c.is_empty() { both.clone() } else { c };
            Rule::Region {
                begin: regex(b),
                end: regex(v["end"].as_str().expect("a begin has an end")),
                name,
                begin_captures: or_both(captures(&v["beginCaptures"])),
                end_captures: or_both(captures(&v["endCaptures"])),
                patterns,
            }
        } else {
            Rule::Group(list(&v["patterns"], rules))
        }
    }
    for (name, v) in repository {
        let r = build(v, &mut rules, &named, self_index);
        rules[named[name]] = r;
    }
    let top = match build(g, &mut rules, &named, self_index) {
        Rule::Group(top) => top,
        _ => panic!("the grammar's top level is a list of patterns"),
    };
    rules[self_index] = Rule::Group(top.clone());
    Grammar { rules, top }
}

impl Grammar {
    /// The match rules and region openings reachable from `patterns` (groups flattened), in order.
    fn flatten(&self, patterns: &[usize], out: &mut Vec<usize>, depth: usize) {
        assert!(depth < 32, "includes recurse without end");
        for &p in patterns {
            match &self.rules[p] {
                Rule::Group(inner) => self.flatten(inner, out, depth + 1),
                _ => out.push(p),
            }
        }
    }
}

/// Scopes given to the characters of one match: the rule's name over all of it, each capture's
/// name over its group.
fn paint(
    scopes: &mut [Vec<String>],
    base: &[String],
    m: &regex::Captures,
    name: &Option<String>,
    caps: &BTreeMap<usize, String>,
    line_start: usize,
) {
    let whole = m.get(0).expect("group 0");
    for s in &mut scopes[line_start + whole.start()..line_start + whole.end()] {
        *s = base.to_vec();
        s.extend(name.clone());
    }
    for (&i, cap) in caps {
        if let Some(g) = m.get(i) {
            for s in &mut scopes[line_start + g.start()..line_start + g.end()] {
                s.push(cap.clone());
            }
        }
    }
}

/// Tokenise `text`: each byte's scopes (outermost first, `source.rotor` implied) and the regions
/// still open at the end.
fn tokenise(g: &Grammar, text: &str) -> (Vec<Vec<String>>, Vec<String>) {
    let mut scopes = vec![Vec::new(); text.len()];
    // Open regions: rule index and the scope names in force inside it.
    let mut stack: Vec<(usize, Vec<String>)> = Vec::new();
    let mut line_start = 0;
    for line in text.split_inclusive('\n') {
        let mut pos = 0;
        while pos < line.len() {
            let (patterns, base) = match stack.last() {
                Some((r, base)) => match &g.rules[*r] {
                    Rule::Region { patterns, .. } => (patterns.clone(), base.clone()),
                    _ => unreachable!("only regions are pushed"),
                },
                None => (g.top.clone(), Vec::new()),
            };
            let mut candidates = Vec::new();
            g.flatten(&patterns, &mut candidates, 0);
            // The region's end first: it wins ties.
            let end = stack.last().and_then(|(r, _)| match &g.rules[*r] {
                Rule::Region { end, end_captures, .. } => end.captures_at(line, pos).map(|m| (m, end_captures)),
                _ => None,
            });
            let mut best: Option<(usize, regex::Captures, usize)> = None;
            for &c in &candidates {
                let re = match &g.rules[c] {
                    Rule::Match { re, .. } => re,
                    Rule::Region { begin, .. } => begin,
                    Rule::Group(_) => unreachable!("flattened"),
                };
                if let Some(m) = re.captures_at(line, pos) {
                    let start = m.get(0).unwrap().start();
                    if best.as_ref().is_none_or(|(s, _, _)| start < *s) {
                        best = Some((start, m, c));
                    }
                }
            }
            let end_first = match (&end, &best) {
                (Some((e, _)), Some((s, _, _))) => e.get(0).unwrap().start() <= *s,
                (Some(_), None) => true,
                _ => false,
            };
            // Inside an open region, its name covers what no pattern matches.
            let next = if end_first {
                end.as_ref().map(|(m, _)| m.get(0).unwrap().start())
            } else {
                best.as_ref().map(|(s, _, _)| *s)
            };
            let gap_end = next.unwrap_or(line.len());
            for s in &mut scopes[line_start + pos..line_start + gap_end] {
                *s = base.clone();
            }
            if end_first {
                let (m, caps) = end.expect("checked");
                let (_, inner) = stack.pop().expect("a region is open");
                paint(&mut scopes, &inner, &m, &None, caps, line_start);
                pos = m.get(0).unwrap().end();
                continue;
            }
            let Some((_, m, rule)) = best else { break };
            let whole = m.get(0).unwrap();
            match &g.rules[rule] {
                Rule::Match { name, captures, .. } => {
                    paint(&mut scopes, &base, &m, name, captures, line_start);
                    pos = if whole.is_empty() {
                        next_char(line, whole.end())
                    } else {
                        whole.end()
                    };
                }
                Rule::Region {
                    name, begin_captures, ..
                } => {
                    assert!(!whole.is_empty(), "a region's begin matches text (else it could loop)");
                    paint(&mut scopes, &base, &m, name, begin_captures, line_start);
                    let mut inner = base.clone();
                    inner.extend(name.clone());
                    stack.push((rule, inner));
                    pos = whole.end();
                }
                Rule::Group(_) => unreachable!("flattened"),
            }
        }
        line_start += line.len();
    }
    let open = stack
        .iter()
        .map(|(r, _)| match &g.rules[*r] {
            Rule::Region { begin, .. } => begin.as_str().to_string(),
            _ => String::new(),
        })
        .collect();
    (scopes, open)
}

fn next_char(line: &str, at: usize) -> usize {
    line[at..].chars().next().map_or(line.len(), |c| at + c.len_utf8())
}

fn grammar() -> Grammar {
    let path = repo().join("editors/textmate/rotor.tmLanguage.json");
    let g: Value = serde_json::from_str(&std::fs::read_to_string(path).expect("the grammar")).expect("JSON");
    assert_eq!(g["scopeName"], "source.rotor");
    compile(&g)
}

fn models() -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(repo().join("models"))
        .expect("models/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "rotor"))
        .collect();
    files.sort();
    files
}

fn check_file(g: &Grammar, path: &Path) {
    let text = std::fs::read_to_string(path).expect("readable");
    let (scopes, open) = tokenise(g, &text);
    assert!(open.is_empty(), "{}: regions open at the end: {open:?}", path.display());
    let mut unscoped = Vec::new();
    for (i, c) in text.char_indices() {
        if !c.is_whitespace() && scopes[i].is_empty() {
            let (line, col) = (
                text[..i].matches('\n').count() + 1,
                text[..i].rsplit('\n').next().unwrap().chars().count() + 1,
            );
            unscoped.push(format!("{line}:{col} `{c}`"));
        }
    }
    assert!(
        unscoped.is_empty(),
        "{}: characters with no scope: {unscoped:?}",
        path.display()
    );
}

#[test]
fn the_grammar_scopes_every_shipped_model() {
    let g = grammar();
    let files = models();
    assert!(files.len() >= 4, "the shipped models: {files:?}");
    for f in files {
        check_file(&g, &f);
    }
}

#[test]
fn the_grammar_tells_the_tokens_apart() {
    let g = grammar();
    let text = "/// doc\nrotor r { let d = 6 mm /* c */ node a at 0 mm\n  bearing b at a { k: 3.0e7 N/m, speed: 0 rpm to 1 krpm step 1 rpm } }\nuse \"x.rotor\"::m\n";
    let (scopes, open) = tokenise(&g, text);
    assert!(open.is_empty());
    let at = |needle: &str| -> &[String] { &scopes[text.find(needle).expect("present")] };
    let has = |needle: &str, scope: &str| {
        assert!(
            at(needle).iter().any(|s| s.starts_with(scope)),
            "`{needle}`: {:?}, expected {scope}",
            at(needle)
        );
    };
    has("/// doc", "comment.line.documentation");
    has("/* c */", "comment.block");
    has("rotor r", "storage.type");
    has("r {", "entity.name.type");
    has("6 mm", "constant.numeric");
    has("mm /*", "keyword.other.unit");
    has("N/m", "keyword.other.unit");
    has("k:", "variable.other.property");
    has("to 1", "keyword.other");
    has("step", "keyword.other");
    has("krpm", "keyword.other.unit");
    has("{ k", "punctuation.section.braces");
    has("\"x.rotor\"", "string.quoted.double");
    has("= 6", "keyword.operator");
}
