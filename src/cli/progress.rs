//! A progress bar on stderr for long studies: only when stdout is a terminal and not under CI,
//! so pipes, files and CI logs stay clean and byte-identical.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

const STEPS: u64 = 1000;

pub struct Progress(Option<ProgressBar>);

impl Progress {
    pub fn new(label: &str) -> Progress {
        if !std::io::stdout().is_terminal() || std::env::var_os("CI").is_some() {
            return Progress(None);
        }
        let bar = ProgressBar::with_draw_target(Some(STEPS), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% {elapsed_precise}") {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(label.to_string());
        Progress(Some(bar))
    }

    /// Show `fraction` (0…1) done.
    pub fn set(&self, fraction: f64) {
        if let Some(bar) = &self.0 {
            bar.set_position((fraction.clamp(0.0, 1.0) * STEPS as f64) as u64);
        }
    }

    /// Remove the bar before the study's table is printed.
    pub fn finish(self) {
        if let Some(bar) = self.0 {
            bar.finish_and_clear();
        }
    }
}
