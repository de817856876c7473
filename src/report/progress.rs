//! A progress bar for long work (a solve of more than a few seconds, every node set of a
//! recipe), drawn on stderr only when stdout is a terminal, so that piped and scripted runs
//! stay quiet (docs/architecture.md's conventions).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// A bar over a known number of steps, each named as it starts.
pub struct Progress(ProgressBar);

impl Progress {
    pub fn new(steps: u64) -> Progress {
        if !std::io::stdout().is_terminal() {
            return Progress(ProgressBar::hidden());
        }
        let bar = ProgressBar::new(steps);
        if let Ok(style) =
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} {msg}")
        {
            bar.set_style(style);
        }
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        Progress(bar)
    }

    /// Marks the previous step done and names the next.
    pub fn step(&self, what: &str) {
        if self.0.position() > 0 || !self.0.message().is_empty() {
            self.0.inc(1);
        }
        self.0.set_message(what.to_string());
    }

    /// Marks one more step done, from any thread (the speeds of a parallel sweep).
    pub fn tick(&self) {
        self.0.inc(1);
    }

    /// Marks the last step done and clears the bar.
    pub fn finish(&self) {
        self.0.finish_and_clear();
    }
}

impl Drop for Progress {
    /// An early return (an error on the way) clears the bar too, so that it does not stay
    /// drawn over the message that follows.
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}
