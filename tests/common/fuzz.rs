//! Shared by the fuzz tests (tests/fuzz_*.rs): a valid text with one number replaced or one
//! line dropped, and [`property`], which runs a property for a count of cases or for a time.
#![allow(dead_code)]

/// What a JSON fuzzer puts in a number's place: zero, -1, huge values, a string, null, any
/// number, or an id below `ids`.
pub fn json_replacement(ids: u32) -> impl proptest::strategy::Strategy<Value = String> {
    use proptest::prelude::*;
    prop_oneof![
        Just("0".to_string()),
        Just("-1".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("\"x\"".to_string()),
        Just("null".to_string()),
        (-1e9f64..1e9).prop_map(|v| format!("{v:e}")),
        (0u32..ids).prop_map(|v| v.to_string()),
    ]
}

/// The byte ranges of the numbers in `text` (a leading minus included), for replacing one.
pub fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !b[i - 1].is_ascii_alphanumeric()) {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.' || b[j] == b'e') {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// `text` with its `k`-th number (modulo how many there are) replaced by `v`.
pub fn with_number_replaced(text: &str, k: usize, v: &str) -> String {
    let spots = numbers(text);
    let (a, b) = spots[k % spots.len()];
    format!("{}{}{}", &text[..a], v, &text[b..])
}

/// `text` without its `k`-th line (modulo how many there are).
pub fn with_line_dropped(text: &str, k: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let drop = k % lines.len();
    lines
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != drop)
        .map(|(_, l)| *l)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Runs `test` over values of `strategy` as a proptest property named `name` (its failures
/// persisted beside `source`, the caller's `file!()`): `cases` cases, or PROPTEST_CASES. With
/// FEM2BEAM_FUZZ_SECONDS=S it runs batch after batch of 64 cases, each batch from a fresh
/// seed, until S seconds have passed, and prints the count of cases it ran (run with
/// `--nocapture` to see it, `--test-threads=1` to give each property the time in turn). A
/// failure panics with proptest's shrunk input, in either mode.
pub fn property<S>(
    source: &'static str,
    name: &str,
    cases: u32,
    strategy: S,
    test: impl Fn(S::Value) -> proptest::test_runner::TestCaseResult,
) where
    S: proptest::strategy::Strategy,
    S::Value: std::fmt::Debug,
{
    use proptest::test_runner::{Config, FileFailurePersistence, TestRunner};
    // Failures kept beside the test file (tests/<name>.proptest-regressions), where proptest!
    // kept them; SourceParallel would look for a lib.rs above tests/ and warn each batch.
    let config = |cases: u32| Config {
        cases,
        source_file: Some(source),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..Config::default()
    };
    let seconds: Option<f64> = std::env::var("FEM2BEAM_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok());
    let Some(seconds) = seconds else {
        let cases = std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|c| c.parse().ok())
            .unwrap_or(cases);
        if let Err(e) = TestRunner::new(config(cases)).run(&strategy, &test) {
            panic!("{name}: {e}");
        }
        return;
    };
    let start = std::time::Instant::now();
    let mut ran: u64 = 0;
    while start.elapsed().as_secs_f64() < seconds {
        if let Err(e) = TestRunner::new(config(64)).run(&strategy, &test) {
            panic!("{name}: after {ran} passing cases: {e}");
        }
        ran += 64;
    }
    eprintln!(
        "fuzz {name}: {ran} cases in {:.0} s, none failed",
        start.elapsed().as_secs_f64()
    );
}

/// A replacement for one number of a valid text: huge, zero, negative, tiny, `word` (a
/// string where a number should be), not a number, infinite, each of `extra` (values
/// that matter to the kind: a node count at its limit, say), or any finite double, each
/// choice as likely as another.
pub fn replacement(
    word: &'static str,
    extra: &'static [&'static str],
) -> impl proptest::strategy::Strategy<Value = String> {
    use proptest::prelude::*;
    let mut fixed = vec!["1e308", "0", "-1", "-0.0", "1e-300", word, "nan", "inf"];
    fixed.extend_from_slice(extra);
    let n = fixed.len() as u32;
    prop_oneof![
        n => proptest::sample::select(fixed).prop_map(String::from),
        1 => any::<f64>().prop_map(|f| format!("{f:e}")),
    ]
}
