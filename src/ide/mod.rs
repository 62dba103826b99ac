//! Editor features on a compiled program, without I/O: what `rotor lsp` answers, testable alone.
//! Each works on the root file of the program of an `Analysis` (`rotor::analyse`) and a byte offset; `position` converts
//! offsets to the editor's lines and UTF-16 columns. Completion reads the text itself (`lex`,
//! `context`), so it works on the line being typed, which does not parse yet.

pub mod complete;
pub mod context;
pub mod definition;
pub mod hover;
pub mod lex;
pub mod locate;
pub mod names;
pub mod position;
pub mod symbols;
pub mod value;
