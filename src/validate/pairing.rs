//! One-to-one pairing of built-up modes with beam modes (docs/method.md, "Mode pairing"):
//! the assignment that maximises the total MAC of the pairs that match, so that no beam mode
//! stands for two built-up modes, and a threshold below which a pair is "no match" rather
//! than a frequency error.

/// The MAC below which a pair is not taken as the same mode.
pub const MATCH_MAC: f64 = 0.8;

/// The assignment of rows to distinct columns that maximises the sum of `score[row][col]`
/// (the linear assignment problem), by the Hungarian method with row and column potentials
/// (Kuhn 1955; Munkres 1957), O(n^2 m) for n rows and m >= n columns. With fewer columns
/// than rows the rows left over get `None`; every row has the same number of columns.
pub fn assign(score: &[Vec<f64>]) -> Vec<Option<usize>> {
    let n = score.len();
    let m = score.first().map_or(0, Vec::len);
    if n == 0 || m == 0 {
        return vec![None; n];
    }
    if m < n {
        // Assign the columns to rows instead, and read it back.
        let t: Vec<Vec<f64>> = (0..m)
            .map(|j| (0..n).map(|i| score[i][j]).collect())
            .collect();
        let mut rows = vec![None; n];
        for (j, i) in assign(&t).into_iter().enumerate() {
            if let Some(i) = i {
                rows[i] = Some(j);
            }
        }
        return rows;
    }
    // Minimise the cost -score. Index 0 is a sentinel row/column; rows and columns are
    // 1-based below. `owner[j]` is the row holding column j, `u`, `v` the potentials with
    // u[i] + v[j] <= cost(i, j), equal on the assigned pairs.
    let cost = |i: usize, j: usize| -score[i - 1][j - 1];
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; m + 1]);
    let mut owner = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    for row in 1..=n {
        // Grow an alternating tree from `row` until it reaches a free column, along the
        // shortest reduced-cost path (Dijkstra over the columns).
        owner[0] = row;
        let mut j0 = 0;
        let mut least = vec![f64::INFINITY; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[j0] = true;
            let i0 = owner[j0];
            let (mut delta, mut j1) = (f64::INFINITY, 0);
            for j in 1..=m {
                if used[j] {
                    continue;
                }
                let reduced = cost(i0, j) - u[i0] - v[j];
                if reduced < least[j] {
                    least[j] = reduced;
                    way[j] = j0;
                }
                if least[j] < delta {
                    delta = least[j];
                    j1 = j;
                }
            }
            if j1 == 0 {
                // Only a NaN score stops the search: leave the row unassigned.
                break;
            }
            for j in 0..=m {
                if used[j] {
                    u[owner[j]] += delta;
                    v[j] -= delta;
                } else {
                    least[j] -= delta;
                }
            }
            j0 = j1;
            if owner[j0] == 0 {
                break;
            }
        }
        if owner[j0] != 0 || j0 == 0 {
            continue;
        }
        // Flip the path back to the root.
        loop {
            let j1 = way[j0];
            owner[j0] = owner[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut rows = vec![None; n];
    for j in 1..=m {
        if owner[j] != 0 {
            rows[owner[j] - 1] = Some(j - 1);
        }
    }
    rows
}

/// The scores the pairing maximises: a MAC of at least `match_mac` as it is, one below it a
/// millionth of itself. A pair below the threshold is not the same mode, so it must not
/// weigh in which beam mode a built-up mode gets: with the MACs themselves, bwb's built-up
/// mode 2 gave its beam mode 2 (MAC 1.00) to mode 4 (0.75, then no match) and took beam
/// mode 9 (0.96, +243%) for the larger total. The millionth only orders the pairs left
/// over, which are reported as no match.
pub fn matched_scores(mac: &[Vec<f64>], match_mac: f64) -> Vec<Vec<f64>> {
    mac.iter()
        .map(|row| {
            row.iter()
                .map(|&m| if m >= match_mac { m } else { 1e-6 * m })
                .collect()
        })
        .collect()
}

/// The `k` columns of highest score in a row, best first: the candidates a "no match"
/// names.
pub fn best_candidates(row: &[f64], k: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..row.len()).collect();
    order.sort_by(|&a, &b| row[b].total_cmp(&row[a]));
    order.truncate(k);
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every assignment of n rows to distinct columns, for checking against.
    fn exhaustive(score: &[Vec<f64>]) -> f64 {
        fn go(score: &[Vec<f64>], row: usize, used: &mut Vec<bool>) -> f64 {
            if row == score.len() {
                return 0.0;
            }
            let mut best = f64::NEG_INFINITY;
            for j in 0..used.len() {
                if !used[j] {
                    used[j] = true;
                    best = best.max(score[row][j] + go(score, row + 1, used));
                    used[j] = false;
                }
            }
            best
        }
        go(score, 0, &mut vec![false; score[0].len()])
    }

    fn total(score: &[Vec<f64>], a: &[Option<usize>]) -> f64 {
        a.iter()
            .enumerate()
            .map(|(i, j)| j.map_or(0.0, |j| score[i][j]))
            .sum()
    }

    #[test]
    fn the_greedy_choice_is_not_taken_when_it_uses_a_column_twice() {
        // Both rows are best in column 0; the total is best with row 1 in column 1.
        let s = vec![vec![0.95, 0.30, 0.01], vec![0.85, 0.83, 0.02]];
        assert_eq!(assign(&s), vec![Some(0), Some(1)]);
    }

    /// The total of the MACs would give column 0 to row 1 (0.75, no match) and column 1 to
    /// row 0 (0.96): 1.71 against 1.00. Scored as matches only, row 0 keeps its MAC 1.00.
    #[test]
    fn a_pair_below_the_match_does_not_take_a_beam_mode_from_a_match() {
        let mac = vec![vec![1.0, 0.96], vec![0.75, 0.02]];
        assert_eq!(assign(&mac), vec![Some(1), Some(0)]);
        assert_eq!(
            assign(&matched_scores(&mac, MATCH_MAC)),
            vec![Some(0), Some(1)]
        );
        // Among pairs that are all matches, the total decides as before.
        let s = vec![vec![0.95, 0.94], vec![0.94, 0.10]];
        assert_eq!(
            assign(&matched_scores(&s, MATCH_MAC)),
            vec![Some(1), Some(0)]
        );
    }

    #[test]
    fn fewer_columns_than_rows_leave_the_weakest_rows_unassigned() {
        let s = vec![vec![0.2], vec![0.9], vec![0.5]];
        assert_eq!(assign(&s), vec![None, Some(0), None]);
    }

    #[test]
    fn the_hungarian_total_is_the_exhaustive_optimum() {
        // A small deterministic generator (no dependency on the test's order).
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..400 {
            let n = 1 + case % 5;
            let m = n + case % 3;
            let s: Vec<Vec<f64>> = (0..n).map(|_| (0..m).map(|_| next()).collect()).collect();
            let a = assign(&s);
            let mut cols: Vec<usize> = a.iter().map(|j| j.unwrap()).collect();
            cols.sort_unstable();
            cols.dedup();
            assert_eq!(cols.len(), n, "one column per row: {s:?} -> {a:?}");
            let (got, best) = (total(&s, &a), exhaustive(&s));
            assert!((got - best).abs() < 1e-12, "{s:?}: {got} against {best}");
        }
    }

    #[test]
    fn candidates_are_the_best_columns_in_order() {
        assert_eq!(best_candidates(&[0.1, 0.7, 0.3, 0.9], 3), vec![3, 1, 2]);
    }
}
