//! Correction for testing several comparisons at once: Holm–Bonferroni (Holm 1979).
//!
//! Sort the $m$ p-values, $p_{(1)} \le \dots \le p_{(m)}$; the adjusted values are
//! $\tilde p_{(i)} = \max_{j \le i} \min\bigl(1, (m - j + 1)\thinspace p_{(j)}\bigr)$, returned in the
//! input order. Rejecting every hypothesis with $\tilde p \le \alpha$ controls the family-wise
//! error rate at $\alpha$ under any dependence.

use crate::StatsError;

/// Holm–Bonferroni adjusted p-values, in the order given. Each must be in [0, 1]; an empty slice
/// gives an empty vector.
pub fn holm(p_values: &[f64]) -> Result<Vec<f64>, StatsError> {
    if let Some(i) = p_values.iter().position(|p| !(0.0..=1.0).contains(p)) {
        return Err(StatsError::Range {
            field: "p_values",
            value: p_values[i],
            expected: "every p-value must be in [0, 1]",
        });
    }
    let m = p_values.len();
    let mut order: Vec<usize> = (0..m).collect();
    // Stable, so tied p-values keep their input order (their adjusted values are equal anyway).
    order.sort_by(|&a, &b| p_values[a].total_cmp(&p_values[b]));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        let scaled = ((m - rank) as f64 * p_values[i]).min(1.0);
        running = running.max(scaled);
        adjusted[i] = running;
    }
    Ok(adjusted)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::close;

    #[test]
    fn holm_adjusts_and_stays_monotone() {
        let adj = holm(&[0.01, 0.04, 0.03, 0.005]).unwrap();
        let want = [0.03, 0.06, 0.06, 0.02];
        for (a, w) in adj.iter().zip(want) {
            assert!(close(*a, w, 1e-14), "{adj:?}");
        }
        assert_eq!(holm(&[0.6, 0.9]).unwrap(), vec![1.0, 1.0]);
        assert_eq!(holm(&[]).unwrap(), Vec::<f64>::new());
        assert_eq!(holm(&[0.2]).unwrap(), vec![0.2]);
        // Monotone in the order of the raw p-values, and never below them.
        let ps = [0.001, 0.5, 0.02, 0.019, 0.3, 0.0001];
        let adj = holm(&ps).unwrap();
        let mut idx: Vec<usize> = (0..ps.len()).collect();
        idx.sort_by(|&a, &b| ps[a].total_cmp(&ps[b]));
        assert!(idx.windows(2).all(|w| adj[w[0]] <= adj[w[1]]));
        assert!(ps.iter().zip(&adj).all(|(p, a)| a >= p));
        assert!(holm(&[0.1, 1.5])
            .unwrap_err()
            .to_string()
            .contains("p_values"));
        assert!(holm(&[f64::NAN]).is_err());
    }
}
