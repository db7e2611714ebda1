//! A [`crate::Fis`] written in fuzzylite's FLL language, so that an independent
//! implementation (pyfuzzylite, or the fuzzylite C++/Java libraries and their Qt front end) can
//! load and evaluate it.
//!
//! The mapping, term by term:
//!
//! | ours (Eqs. 12-16) | FLL |
//! |---|---|
//! | $\mu_j(s_i) = \exp(-((s_i - m_j)/\sigma_j)^2)$ | `Gaussian m s` with $s = \sigma/\sqrt 2$, since fuzzylite's Gaussian is $\exp(-(x-m)^2/(2s^2))$ |
//! | product inference (Eq. 16) | `conjunction: AlgebraicProduct` |
//! | centre-average output (Eq. 14) | `defuzzifier: WeightedAverage TakagiSugeno`, `aggregation: none`, `activation: General` |
//! | consequent $k_l$ | `Constant k_l` |
//!
//! Every number is written with Rust's shortest round-trip formatting, so parsing the text gives
//! back exactly the same `f64` (the widths are the exact `f64` quotient $\sigma/\sqrt 2$). Input
//! ranges are only informative (`lock-range: false`): fuzzylite does not clip the inputs.
//!
//! Used by `Fis.to_fll` in Python; from Rust, [`to_fll`].

use std::fmt::Write as _;

use crate::error::FllError;
use crate::Fis;

/// Words of FLL's rule grammar (and its hedges) that cannot name a variable.
const RESERVED: &[&str] = &[
    "if",
    "is",
    "then",
    "and",
    "or",
    "with",
    "not",
    "any",
    "extremely",
    "seldom",
    "somewhat",
    "very",
    "none",
];

/// Names a variable may take: an identifier of ASCII letters, digits and `_`, not starting with a
/// digit, not a grammar word.
pub fn check_name(what: &str, name: &str) -> Result<(), FllError> {
    let mut chars = name.chars();
    let ok_start = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    let ok_rest = chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !(ok_start && ok_rest) {
        return Err(FllError::BadName {
            what: what.to_string(),
            name: name.to_string(),
        });
    }
    if RESERVED.contains(&name) {
        return Err(FllError::ReservedName {
            what: what.to_string(),
            name: name.to_string(),
        });
    }
    Ok(())
}

/// Write `fis` as an FLL engine called `engine`, with input variables `inputs` (one per FIS
/// input), output variable `output`, MF terms `mf0..mf{h-1}` per input and consequent terms
/// `k0..k{L-1}`, one rule per consequent in the FIS's rule order (first input slowest).
pub fn to_fll(
    fis: &Fis,
    engine: &str,
    inputs: &[String],
    output: &str,
) -> Result<String, FllError> {
    if engine.contains(['\n', '\r']) {
        return Err(FllError::MultiLineEngine);
    }
    if inputs.len() != fis.n_inputs() {
        return Err(FllError::InputCount {
            names: inputs.len(),
            inputs: fis.n_inputs(),
        });
    }
    for name in inputs {
        check_name("input name", name)?;
    }
    check_name("output name", output)?;
    for (i, a) in inputs.iter().enumerate() {
        if inputs[..i].contains(a) || a == output {
            return Err(FllError::DuplicateName { name: a.clone() });
        }
    }
    let (n, h) = (fis.n_inputs(), fis.n_mfs());
    let (means, sigmas, k) = (fis.means(), fis.sigmas(), fis.consequents());
    let mut s = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(s, "Engine: {engine}");
    for (i, name) in inputs.iter().enumerate() {
        let m = &means[i * h..(i + 1) * h];
        let sg = &sigmas[i * h..(i + 1) * h];
        let lo = m
            .iter()
            .zip(sg)
            .map(|(m, s)| m - 3.0 * s)
            .fold(f64::INFINITY, f64::min);
        let hi = m
            .iter()
            .zip(sg)
            .map(|(m, s)| m + 3.0 * s)
            .fold(f64::NEG_INFINITY, f64::max);
        let _ = writeln!(s, "InputVariable: {name}");
        let _ = writeln!(s, "  enabled: true");
        let _ = writeln!(s, "  range: {lo:?} {hi:?}");
        let _ = writeln!(s, "  lock-range: false");
        for a in 0..h {
            let std_dev = sg[a] / std::f64::consts::SQRT_2;
            let _ = writeln!(s, "  term: mf{a} Gaussian {:?} {std_dev:?}", m[a]);
        }
    }
    let kmin = k.iter().copied().fold(f64::INFINITY, f64::min);
    let kmax = k.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if kmax > kmin {
        (kmin, kmax)
    } else {
        (kmin - 1.0, kmax + 1.0)
    };
    let _ = writeln!(s, "OutputVariable: {output}");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  range: {lo:?} {hi:?}");
    let _ = writeln!(s, "  lock-range: false");
    let _ = writeln!(s, "  aggregation: none");
    let _ = writeln!(s, "  defuzzifier: WeightedAverage TakagiSugeno");
    let _ = writeln!(s, "  default: nan");
    let _ = writeln!(s, "  lock-previous: false");
    for (l, kl) in k.iter().enumerate() {
        let _ = writeln!(s, "  term: k{l} Constant {kl:?}");
    }
    let _ = writeln!(s, "RuleBlock: rules");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  conjunction: AlgebraicProduct");
    let _ = writeln!(s, "  disjunction: none");
    let _ = writeln!(s, "  implication: none");
    let _ = writeln!(s, "  activation: General");
    for l in 0..fis.n_rules() {
        let _ = write!(s, "  rule: if ");
        for (i, name) in inputs.iter().enumerate() {
            if i > 0 {
                let _ = write!(s, " and ");
            }
            let _ = write!(s, "{name} is mf{}", fis.rule_mf(l, i));
        }
        let _ = writeln!(s, " then {output} is k{l}");
    }
    debug_assert_eq!(n, inputs.len());
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn numbers_round_trip_exactly() {
        let fis = Fis::new(
            1,
            2,
            vec![-0.1, 1e-300],
            vec![0.3, 7.0],
            vec![1.0 / 3.0, -2e17],
        )
        .unwrap();
        let text = to_fll(&fis, "e", &names(&["a"]), "z").unwrap();
        let field = |line: &str, k: usize| -> f64 {
            line.split_whitespace().nth(k).unwrap().parse().unwrap()
        };
        let gauss: Vec<&str> = text.lines().filter(|l| l.contains(" Gaussian ")).collect();
        assert_eq!(field(gauss[1], 3), 1e-300);
        assert_eq!(field(gauss[0], 4), 0.3 / std::f64::consts::SQRT_2);
        let consts: Vec<f64> = text
            .lines()
            .filter(|l| l.contains(" Constant "))
            .map(|l| field(l, 3))
            .collect();
        assert_eq!(consts, vec![1.0 / 3.0, -2e17]);
    }

    #[test]
    fn rules_follow_the_fis_order() {
        let fis = Fis::grid(&[(-1.0, 1.0), (-1.0, 1.0)], 3, 0.0).unwrap();
        let text = to_fll(&fis, "e", &names(&["d", "dd"]), "u").unwrap();
        let rules: Vec<&str> = text.lines().filter(|l| l.contains("rule:")).collect();
        assert_eq!(rules.len(), 9);
        assert_eq!(
            rules[7].trim(),
            "rule: if d is mf2 and dd is mf1 then u is k7"
        );
    }

    #[test]
    fn bad_names_are_rejected() {
        let fis = Fis::grid(&[(-1.0, 1.0)], 2, 0.0).unwrap();
        for bad in ["", "1a", "a b", "very", "x-y"] {
            assert!(to_fll(&fis, "e", &names(&[bad]), "z").is_err(), "{bad:?}");
        }
        assert!(to_fll(&fis, "e", &names(&["z"]), "z").is_err());
        assert!(to_fll(&fis, "two\nlines", &names(&["a"]), "z").is_err());
        assert!(to_fll(&fis, "e", &names(&["_ok9"]), "out").is_ok());
    }
}
