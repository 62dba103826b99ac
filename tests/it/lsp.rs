//! `rotor lsp` driven over its stdio protocol, as an editor does: JSON-RPC messages with
//! Content-Length framing. Goal: an editor connected to it shows the diagnostics of `rotor check`
//! at the right ranges (UTF-16 columns), hover with a field's schema doc and SI value, completion
//! of fields and names, definitions through imports and variants, and document symbols. Every
//! read has a timeout, so a hung server fails the test instead of hanging CI.

use std::collections::{BTreeSet, VecDeque};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

use rotor::check::schema;
use serde_json::{json, Value};

use crate::common::repo;

/// How long one answer may take (a debug build compiles the test rig in well under a second).
const TIMEOUT: Duration = Duration::from_secs(30);

struct Server {
    child: Child,
    stdin: ChildStdin,
    messages: Receiver<Value>,
    /// Notifications that arrived while waiting for a response.
    pending: VecDeque<Value>,
    next_id: i64,
}

impl Server {
    /// Start `rotor lsp` and initialize it.
    fn start() -> (Server, Value) {
        let mut child = Command::new(env!("CARGO_BIN_EXE_rotor"))
            .arg("lsp")
            .current_dir(repo())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("rotor lsp starts");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            while let Some(message) = read_message(&mut reader) {
                if tx.send(message).is_err() {
                    break;
                }
            }
        });
        let mut server = Server {
            child,
            stdin,
            messages: rx,
            pending: VecDeque::new(),
            next_id: 1,
        };
        let init = server.request(
            "initialize",
            json!({ "processId": null, "rootUri": null, "capabilities": {} }),
        );
        server.notify("initialized", json!({}));
        (server, init)
    }

    fn send(&mut self, message: &Value) {
        let body = message.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write to the server");
        self.stdin.flush().expect("flush");
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(&json!({ "jsonrpc": "2.0", "method": method, "params": params }));
    }

    fn next(&mut self) -> Value {
        self.messages
            .recv_timeout(TIMEOUT)
            .expect("the server answered within the timeout")
    }

    /// Send a request and wait for its response's `result`.
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(&json!({ "jsonrpc": "2.0", "id": id, "method": method, "params": params }));
        loop {
            let m = self.next();
            if m.get("method").is_none() && m["id"] == json!(id) {
                assert!(m.get("error").is_none(), "{method} failed: {m}");
                return m["result"].clone();
            }
            self.pending.push_back(m);
        }
    }

    /// The next diagnostics published for `uri`.
    fn diagnostics(&mut self, uri: &str) -> Vec<Value> {
        let is_it = |m: &Value| m["method"] == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri;
        if let Some(i) = self.pending.iter().position(is_it) {
            let m = self.pending.remove(i).expect("present");
            return m["params"]["diagnostics"].as_array().cloned().unwrap_or_default();
        }
        loop {
            let m = self.next();
            if is_it(&m) {
                return m["params"]["diagnostics"].as_array().cloned().unwrap_or_default();
            }
            self.pending.push_back(m);
        }
    }

    fn open(&mut self, uri: &str, text: &str) {
        self.notify(
            "textDocument/didOpen",
            json!({ "textDocument": { "uri": uri, "languageId": "rotor", "version": 1, "text": text } }),
        );
    }

    fn change(&mut self, uri: &str, version: i64, text: &str) {
        self.notify(
            "textDocument/didChange",
            json!({ "textDocument": { "uri": uri, "version": version }, "contentChanges": [{ "text": text }] }),
        );
    }

    fn at(&mut self, method: &str, uri: &str, pos: (u32, u32)) -> Value {
        self.request(
            method,
            json!({ "textDocument": { "uri": uri }, "position": { "line": pos.0, "character": pos.1 } }),
        )
    }

    /// Shut down and exit as an editor does; the process must end with status 0.
    fn stop(mut self) {
        assert_eq!(self.request("shutdown", Value::Null), Value::Null);
        self.notify("exit", Value::Null);
        let deadline = Instant::now() + TIMEOUT;
        loop {
            if let Some(status) = self.child.try_wait().expect("wait") {
                assert!(status.success(), "rotor lsp exited with {status}");
                return;
            }
            assert!(Instant::now() < deadline, "rotor lsp did not exit");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// One framed message: headers, a blank line, then Content-Length bytes of JSON.
fn read_message(reader: &mut impl BufRead) -> Option<Value> {
    let mut length = None;
    loop {
        let mut line = String::new();
        if reader.read_line(&mut line).ok()? == 0 {
            return None;
        }
        let line = line.trim_end();
        if line.is_empty() {
            break;
        }
        if let Some(n) = line.strip_prefix("Content-Length: ") {
            length = n.parse::<usize>().ok();
        }
    }
    let mut body = vec![0; length?];
    reader.read_exact(&mut body).ok()?;
    serde_json::from_slice(&body).ok()
}

fn uri(path: &Path) -> String {
    format!("file://{}", path.display())
}

fn model(name: &str) -> (PathBuf, String) {
    let path = repo().join("models").join(name);
    let text = std::fs::read_to_string(&path).expect("the model is readable");
    (path, text)
}

/// The 0-based line and UTF-16 column of byte `offset`, counted here independently of the server.
fn pos(text: &str, offset: usize) -> (u32, u32) {
    let before = &text[..offset];
    let line = before.matches('\n').count();
    let col = before.rsplit('\n').next().unwrap_or("").encode_utf16().count();
    (line as u32, col as u32)
}

/// The position just inside the `n`th (0-based) occurrence of `needle`, `into` bytes in.
fn find(text: &str, needle: &str, n: usize, into: usize) -> (u32, u32) {
    let offset = text.match_indices(needle).nth(n).expect("the needle occurs").0;
    pos(text, offset + into)
}

fn range(d: &Value) -> ((u32, u32), (u32, u32)) {
    let p = |v: &Value| {
        (
            v["line"].as_u64().unwrap() as u32,
            v["character"].as_u64().unwrap() as u32,
        )
    };
    (p(&d["range"]["start"]), p(&d["range"]["end"]))
}

fn labels(items: &Value) -> BTreeSet<String> {
    items
        .as_array()
        .expect("a completion list")
        .iter()
        .map(|i| i["label"].as_str().expect("a label").to_string())
        .collect()
}

#[test]
fn diagnostics_match_rotor_check_and_clear_when_fixed() {
    let (mut server, init) = Server::start();
    let caps = &init["capabilities"];
    for cap in [
        "hoverProvider",
        "completionProvider",
        "definitionProvider",
        "documentSymbolProvider",
    ] {
        assert!(!caps[cap].is_null(), "{cap} is advertised: {caps}");
    }
    let (path, good) = model("test_rig.rotor");
    let u = uri(&path);
    server.open(&u, &good);
    assert_eq!(
        server.diagnostics(&u),
        Vec::<Value>::new(),
        "the shipped model checks clean"
    );

    // A misspelt material after non-ASCII text on the same line: `ø` is one UTF-16 unit, `𝜔` two.
    let line = "shaft free_end -> damper { diameter: d, material: steel, elements: 1 }";
    let broken_line = "shaft free_end -> damper { /* ø, 𝜔 */ diameter: d, material: steal, elements: 1 }";
    assert!(good.contains(line), "the model still has the line the test edits");
    let broken = good.replacen(line, broken_line, 1);
    server.change(&u, 2, &broken);
    let diags = server.diagnostics(&u);
    assert_eq!(diags.len(), 1, "{diags:?}");

    // The same code as `rotor check` prints for the same text.
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lsp-diagnostics");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    std::fs::write(dir.join("broken.rotor"), &broken).expect("write");
    let check = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(["check", "--color", "never"])
        .arg(dir.join("broken.rotor"))
        .output()
        .expect("rotor check runs");
    let printed = String::from_utf8_lossy(&check.stderr);
    let code = diags[0]["code"].as_str().expect("a code");
    assert_eq!(code, "rotor::name::unknown");
    assert!(printed.contains(code), "rotor check prints {code}: {printed}");
    assert!(diags[0]["message"]
        .as_str()
        .unwrap()
        .contains("help: did you mean `steel`?"));

    // The range is `steal`, in UTF-16 columns.
    let at = broken.find("steal").expect("the typo");
    assert_eq!(range(&diags[0]), (pos(&broken, at), pos(&broken, at + "steal".len())));
    let (line_no, col) = pos(&broken, at);
    let line_text = broken.lines().nth(line_no as usize).unwrap();
    assert_eq!(
        col as usize,
        line_text.find("steal").unwrap() - 3,
        "ø saves 1 unit of 2 bytes, 𝜔 2 of 4"
    );

    server.change(&u, 3, &good);
    assert_eq!(
        server.diagnostics(&u),
        Vec::<Value>::new(),
        "fixed: the diagnostics are cleared"
    );

    // A syntax error is reported too, with the parser's code.
    server.change(
        &u,
        4,
        &good.replacen("node mid      at 175 mm", "node mid      at 175 mm )", 1),
    );
    let diags = server.diagnostics(&u);
    assert_eq!(diags[0]["code"], "rotor::syntax::unexpected", "{diags:?}");
    server.stop();
}

#[test]
fn hover_shows_a_fields_schema_and_its_si_value() {
    let (mut server, _) = Server::start();
    let (path, text) = model("test_rig.rotor");
    let u = uri(&path);
    server.open(&u, &text);
    server.diagnostics(&u);

    // `outer_radius: 100 mm` of the flexible disk: 100 × 1e-3 m (mm = 1/1000 m).
    let at = find(&text, "outer_radius: 100 mm", 0, 3);
    let hover = server.at("textDocument/hover", &u, at);
    let shown = hover["contents"]["value"].as_str().expect("markdown");
    let spec = schema::FLEXIBLE_DISK.field("outer_radius").expect("in the schema");
    assert!(shown.contains(spec.doc), "{shown}");
    assert!(shown.contains("length (m)"), "the expected dimension: {shown}");
    let written: f64 = "100".parse().unwrap();
    let si = rotor::number::sig(written * 1e-3, 6);
    assert_eq!(si, "0.1");
    assert!(shown.contains(&format!("`100 mm` = {si} m")), "{shown}");

    // `diameter: d` reads the rotor's `let d = 6 mm`: 0.006 m.
    let at = find(&text, "diameter: d", 0, 2);
    let shown = server.at("textDocument/hover", &u, at)["contents"]["value"].clone();
    assert!(shown.as_str().unwrap().contains("`d` = 0.006 m"), "{shown}");
    // The schema's default: a shaft's `diameter` has none.
    assert!(shown.as_str().unwrap().contains("default: required"), "{shown}");

    // A name: its declaration as written, here from the embedded stdlib.
    let at = find(&text, "material: steel", 0, "material: ".len() + 1);
    let shown = server.at("textDocument/hover", &u, at)["contents"]["value"].clone();
    let shown = shown.as_str().unwrap();
    assert!(
        shown.contains("material steel") && shown.contains("<std>/materials.rotor"),
        "{shown}"
    );
    server.stop();
}

#[test]
fn completion_offers_the_kinds_fields_and_the_names_in_scope() {
    let (mut server, _) = Server::start();
    let (path, text) = model("test_rig.rotor");
    let text = format!("{text}\nmaterial alu {{ E: 70 GPa, nu: 0.33, rho: 2700 kg/m^3 }}\n");
    let u = uri(&path);
    server.open(&u, &text);
    server.diagnostics(&u);

    // Inside a bearing's record, after `k: …,`: the bearing's other fields, from its schema.
    let at = find(
        &text,
        "bearing left  at brg_l { k: 3.0e7 N/m, ",
        0,
        "bearing left  at brg_l { k: 3.0e7 N/m, ".len(),
    );
    let got = labels(&server.at("textDocument/completion", &u, at));
    let want: BTreeSet<String> = schema::BEARING
        .fields
        .iter()
        .map(|f| f.name.to_string())
        .filter(|n| n != "k")
        .collect();
    assert_eq!(got, want);

    // After `material:` in a half-written line (the text does not parse): the materials in scope
    // (the imported `steel`, the declared `alu`), not the fluid `er_fluid`.
    let line = "shaft free_end -> damper { diameter: d, material: steel, elements: 1 }";
    assert!(text.contains(line), "the model still has the line the test edits");
    let typing = text.replacen(line, "shaft free_end -> damper { diameter: d, material: ", 1);
    server.change(&u, 2, &typing);
    server.diagnostics(&u);
    let at = find(&typing, "material: \n", 0, "material: ".len());
    let got = labels(&server.at("textDocument/completion", &u, at));
    assert_eq!(got, BTreeSet::from(["alu".to_string(), "steel".to_string()]));

    // A unit after a number, of the field's dimension: stiffness is written in `N/m`.
    let typing = text.replacen("k: 3.0e7 N/m, c: 100", "k: 3.0e7 , c: 100", 1);
    server.change(&u, 3, &typing);
    server.diagnostics(&u);
    let at = find(&typing, "k: 3.0e7 ,", 0, "k: 3.0e7 ".len());
    let got = labels(&server.at("textDocument/completion", &u, at));
    assert!(got.contains("N/m") && !got.contains("mm"), "{got:?}");
    server.stop();
}

#[test]
fn definitions_follow_nodes_materials_imports_and_variants() {
    let (mut server, _) = Server::start();
    let (path, text) = model("test_rig.rotor");
    let u = uri(&path);
    server.open(&u, &text);
    server.diagnostics(&u);

    // A node: `bearing left at brg_l` → `node brg_l at 60 mm`.
    let at = find(&text, "at brg_l {", 0, 4);
    let def = server.at("textDocument/definition", &u, at);
    assert_eq!(def["uri"], u.as_str());
    let decl = text.find("node brg_l").unwrap() + "node ".len();
    assert_eq!(range(&def), (pos(&text, decl), pos(&text, decl + "brg_l".len())));

    // A material from the stdlib (no file to open): its `use` in this file.
    let at = find(&text, "material: steel", 0, "material: ".len());
    let def = server.at("textDocument/definition", &u, at);
    let decl = text.find("use std::materials::steel").unwrap() + "use std::materials::".len();
    assert_eq!(range(&def).0, pos(&text, decl));

    // A variant's base, imported from a file: `test_rig` in test_rig.rotor.
    let (vpath, vtext) = model("damper_as_bearing.rotor");
    let vu = uri(&vpath);
    server.open(&vu, &vtext);
    assert_eq!(server.diagnostics(&vu), Vec::<Value>::new());
    let at = find(&vtext, "= test_rig with", 0, 3);
    let def = server.at("textDocument/definition", &vu, at);
    assert_eq!(def["uri"], u.as_str());
    let decl = text.find("rotor test_rig").unwrap() + "rotor ".len();
    assert_eq!(range(&def).0, pos(&text, decl));
    // The import itself leads there too.
    let at = find(&vtext, "::test_rig", 0, 3);
    assert_eq!(server.at("textDocument/definition", &vu, at)["uri"], u.as_str());
    server.stop();
}

#[test]
fn document_symbols_list_rotors_and_studies() {
    let (mut server, _) = Server::start();
    let (path, text) = model("test_rig.rotor");
    let u = uri(&path);
    server.open(&u, &text);
    server.diagnostics(&u);
    let symbols = server.request("textDocument/documentSymbol", json!({ "textDocument": { "uri": u } }));
    let names: Vec<&str> = symbols
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    // Independently: the words after `rotor ` and `study ` at the start of a line.
    let want: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("rotor ").or(l.strip_prefix("study ")))
        .map(|l| l.split([' ', ':']).next().unwrap())
        .collect();
    assert_eq!(names, want);
    let rig = &symbols[0];
    let children: Vec<&str> = rig["children"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert!(
        children.contains(&"brg_l") && children.contains(&"plate") && children.contains(&"gap"),
        "{children:?}"
    );
    server.stop();
}

#[test]
fn imported_files_get_their_diagnostics_and_definitions() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lsp-imports");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    // `E` in kilograms: a unit mismatch inside the imported file.
    let parts = "material alu { E: 70 kg, nu: 0.33, rho: 2700 kg/m^3 }\n";
    std::fs::write(dir.join("parts.rotor"), parts).expect("write");
    let main = "use \"parts.rotor\"::alu\n\nrotor r {\n    node a at 0 mm\n    node b at 100 mm\n    \
                shaft a -> b { diameter: 10 mm, material: alu }\n    bearing l at a { k: 1e7 N/m }\n    \
                bearing m at b { k: 1e7 N/m }\n}\n";
    let main_path = dir.join("main.rotor");
    let (mut server, _) = Server::start();
    let u = uri(&main_path);
    let pu = uri(&dir.join("parts.rotor"));
    server.open(&u, main);

    // In the imported file, at `70 kg`, with the code `rotor check` gives it.
    let in_parts = server.diagnostics(&pu);
    assert_eq!(in_parts.len(), 1, "{in_parts:?}");
    let code = in_parts[0]["code"].as_str().expect("a code").to_string();
    std::fs::write(&main_path, main).expect("write");
    let check = Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(["check", "--color", "never"])
        .arg(&main_path)
        .output()
        .expect("rotor check runs");
    assert!(
        String::from_utf8_lossy(&check.stderr).contains(&code),
        "rotor check prints {code}"
    );
    let at = parts.find("70 kg").unwrap();
    assert_eq!(range(&in_parts[0]), (pos(parts, at), pos(parts, at + "70 kg".len())));

    // Summarised at the `use` in the open file, with the same code.
    let in_main = server.diagnostics(&u);
    assert_eq!(in_main.len(), 1, "{in_main:?}");
    assert_eq!(in_main[0]["code"], code.as_str());
    assert_eq!(
        range(&in_main[0]),
        (pos(main, 0), pos(main, "use \"parts.rotor\"::alu".len()))
    );

    // `material: alu` leads into parts.rotor.
    let at = find(main, "material: alu", 0, "material: ".len());
    let def = server.at("textDocument/definition", &u, at);
    assert_eq!(def["uri"], pu.as_str());
    assert_eq!(range(&def), (pos(parts, 9), pos(parts, 12)));
    server.stop();
}

#[test]
fn formatting_replaces_the_document_with_its_canonical_layout() {
    let (mut server, init) = Server::start();
    assert_eq!(init["capabilities"]["documentFormattingProvider"], true);
    let (path, text) = model("test_rig.rotor");
    // The shipped model with its layout disturbed: blanks doubled inside a line, one statement indented oddly.
    let messy = text
        .replacen(
            "bearing left  at brg_l { k: 3.0e7 N/m, c: 100 N*s/m }",
            "bearing left at brg_l {k:3.0e7 N/m,c:100 N*s/m}",
            1,
        )
        .replacen("    let d = 6 mm", "          let d   =   6 mm", 1);
    let u = uri(&path);
    server.open(&u, &messy);
    server.diagnostics(&u);
    let edits = server.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": u }, "options": { "tabSize": 4, "insertSpaces": true } }),
    );
    let edits = edits.as_array().expect("a list of edits");
    assert_eq!(edits.len(), 1, "one whole-document edit");
    assert_eq!(range(&edits[0]), ((0, 0), pos(&messy, messy.len())));
    let formatted = edits[0]["newText"].as_str().expect("the new text");
    // What the library's formatter gives (the same function `rotor fmt` uses).
    assert_eq!(
        Ok(formatted.to_string()),
        rotor::format::format_source(&messy).map_err(|_| ())
    );
    assert!(
        formatted.contains("let d = 6 mm"),
        "the messy statement is laid out again"
    );

    // Formatted text needs no edit.
    server.change(&u, 2, formatted);
    server.diagnostics(&u);
    let again = server.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": u }, "options": { "tabSize": 4, "insertSpaces": true } }),
    );
    assert_eq!(again, json!([]));

    // A text that does not parse gets no edits (its error is in the diagnostics), not a failed
    // request an editor would pop up on every format-on-save.
    let broken = format!("{formatted}\nrotor half {{ node a at\n");
    server.change(&u, 3, &broken);
    server.diagnostics(&u);
    let none = server.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": u }, "options": { "tabSize": 4, "insertSpaces": true } }),
    );
    assert_eq!(none, json!([]));
    server.stop();
}
