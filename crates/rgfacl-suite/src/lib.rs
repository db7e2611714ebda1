//! # rgfacl-suite
//!
//! The learners on the suite's other games, scored against optimal play (`rgfacl suite`,
//! `docs/suite.md`). The games are `pe_sim::chauffeur` and `pe_sim::territory`, their values
//! `pe_value::chauffeur` and `pe_value::territory`.
//!
//! For each game (the homicidal chauffeur, guarding a territory), each role (pursuer/defender,
//! evader/invader) and each algorithm (RGFACL, QLFIS, FACL), `trials` independent learners
//! (a [`fuzzy_core::Agent`] each, seeded by the trial) train for `episodes` episodes against the
//! *optimal* opponent (the chauffeur's grid lookahead, the territory's closed-form player), from
//! random starts. Each trained learner then plays the same `eval_starts` fixed starts (the same
//! for every trial and algorithm), and its score is the mean over them of its ratio to the value:
//!
//! | game, role | ratio | 1 means |
//! |---|---|---|
//! | chauffeur, pursuer | $V / T$ ($0$ without capture) | captures as fast as the optimal car |
//! | chauffeur, evader | $T / V$ ($T$ the truncation time without capture) | survives as long as the optimal evader |
//! | territory, defender | $P / V$ | captures as far out as the optimal defender |
//! | territory, invader | $V / \max(P, 10^{-6})$ | gets as close as the optimal invader |
//!
//! A ratio above 1 means the learner did better than the value against the grid's optimal
//! player (its error, or that player's). Algorithms are compared by paired t tests on the
//! per-trial scores (trial $k$ of every algorithm uses the same seed).

#![warn(missing_docs)]

use std::f64::consts::PI;
use std::sync::Arc;

use fuzzy_core::episode::{self, Environment, LearnOptions, Outcome};
use fuzzy_core::{Agent, AgentConfig, AgentSpec, Algorithm};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use pe_sim::chauffeur::{ChauffeurConfig, ChauffeurGame};
use pe_sim::territory::{TerritoryConfig, TerritoryGame};
use pe_value::chauffeur::ChauffeurValue;
use pe_value::suite_api::{cached_chauffeur, chauffeur_spec, SuiteError};
use pe_value::territory::{optimal_defender, optimal_invader, solve_territory};
use pe_value::GridLevel;

/// Why the suite could not run.
#[derive(Debug, thiserror::Error)]
pub enum SuiteRunError {
    /// A setting is out of range.
    #[error("suite: `{field}` {message}")]
    Setting {
        /// The setting.
        field: &'static str,
        /// What is wrong.
        message: String,
    },
    /// A value could not be solved.
    #[error(transparent)]
    Value(#[from] SuiteError),
    /// A learner or a game step failed.
    #[error("suite: {0}")]
    Run(String),
    /// A statistic could not be computed.
    #[error("suite statistics: {0}")]
    Stats(#[from] rgfacl_stats::StatsError),
    /// `stop` asked to stop (e.g. Ctrl-C); nothing is written.
    #[error("interrupted: the suite stopped before its table was complete; nothing was written")]
    Stopped,
}

/// The suite's settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuiteSettings {
    /// Independent learners per game, role and algorithm.
    pub trials: usize,
    /// Training episodes per learner.
    pub episodes: usize,
    /// Fixed evaluation starts per game.
    pub eval_starts: usize,
    /// Base seed.
    pub seed: u64,
    /// The chauffeur's grid level (`ci`, or `0`: the standard grid).
    pub chauffeur_level: GridLevel,
}

impl Default for SuiteSettings {
    fn default() -> Self {
        SuiteSettings {
            trials: 100,
            episodes: 100,
            eval_starts: 10,
            seed: 2017,
            chauffeur_level: GridLevel::Ci,
        }
    }
}

/// The role learned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// The chauffeur's car, the territory's defender.
    Pursuer,
    /// The chauffeur's evader, the territory's invader.
    Evader,
}

/// One game of the suite, wrapped for a learner ([`Environment`]).
enum SuiteEnv {
    Chauffeur {
        value: Arc<ChauffeurValue>,
        game: ChauffeurGame,
        role: Role,
    },
    Territory {
        game: TerritoryGame,
        role: Role,
    },
}

const CHAUFFEUR_STEPS: usize = 150;
const TERRITORY_STEPS: usize = 300;

impl SuiteEnv {
    fn obs(&self, obs: &mut [f64]) {
        match self {
            SuiteEnv::Chauffeur { game, .. } => obs.copy_from_slice(&game.observe()),
            SuiteEnv::Territory { game, .. } => obs.copy_from_slice(&game.observe()),
        }
    }

    /// A start drawn from `rng`.
    fn start(&mut self, rng: &mut ChaCha8Rng) -> Result<(), String> {
        match self {
            SuiteEnv::Chauffeur { game, .. } => {
                let d = rng.random_range(1.0..3.0);
                let b: f64 = rng.random_range(-PI..PI);
                let (s, c) = rgfacl_math::sin_cos(b);
                let p = pe_sim::dynamics::CarState::new(0.0, 0.0, 0.0);
                game.reset(p, (d * c, d * s)).map_err(|e| e.to_string())
            }
            SuiteEnv::Territory { game, .. } => {
                let cfg = *game.config();
                loop {
                    let (ri, ai) = (rng.random_range(3.0..5.0), rng.random_range(-PI..PI));
                    let (rd, ad) = (rng.random_range(1.0..3.0), rng.random_range(-PI..PI));
                    let i = (ri * rgfacl_math::cos(ai), ri * rgfacl_math::sin(ai));
                    let d = (rd * rgfacl_math::cos(ad), rd * rgfacl_math::sin(ad));
                    let v = solve_territory(&cfg, d, i).map_err(|e| e.to_string())?;
                    if v.value > 0.3 {
                        return game.reset(d, i).map_err(|e| e.to_string());
                    }
                }
            }
        }
    }

    /// The value of the current state.
    fn value(&self) -> f64 {
        match self {
            SuiteEnv::Chauffeur { value, game, .. } => {
                let [x, y] = game.observe();
                value.value(x, y)
            }
            SuiteEnv::Territory { game, .. } => {
                solve_territory(game.config(), game.defender(), game.invader())
                    .map(|s| s.value)
                    .unwrap_or(f64::NAN)
            }
        }
    }

    fn spec(&self, algorithm: Algorithm) -> AgentSpec {
        let (obs_low, obs_high, act, n_mfs) = match self {
            SuiteEnv::Chauffeur { role, .. } => {
                let a = if *role == Role::Pursuer { 1.0 } else { PI };
                (vec![-4.0; 2], vec![4.0; 2], a, 7)
            }
            SuiteEnv::Territory { .. } => (vec![-6.0; 4], vec![6.0; 4], PI, 3),
        };
        AgentSpec {
            algorithm,
            obs_low,
            obs_high,
            act_low: vec![-act],
            act_high: vec![act],
            config: AgentConfig {
                n_mfs,
                ..AgentConfig::default()
            },
        }
    }

    /// The ratio to the value of the game just played from a start of value `v`.
    fn ratio(&self, v: f64) -> f64 {
        match self {
            SuiteEnv::Chauffeur { game, role, .. } => {
                let t = if game.is_captured() {
                    game.time()
                } else {
                    f64::INFINITY
                };
                match role {
                    Role::Pursuer => v / t,
                    Role::Evader => t.min(game.time()) / v,
                }
            }
            SuiteEnv::Territory { game, role } => {
                let p = game.payoff();
                match role {
                    Role::Pursuer => p / v,
                    Role::Evader => v / p.max(1e-6),
                }
            }
        }
    }
}

impl Environment for SuiteEnv {
    type Error = String;

    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), String> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.start(&mut rng)?;
        self.obs(obs);
        Ok(())
    }

    fn step(&mut self, action: &[f64], obs: &mut [f64]) -> Result<Outcome, String> {
        let a = action[0];
        let out = match self {
            SuiteEnv::Chauffeur { value, game, role } => {
                let (u, phi) = match role {
                    Role::Pursuer => (a, value.evader_heading(game)),
                    Role::Evader => (value.pursuer_turn(game), game.pursuer().theta + a),
                };
                let s = game.step(u, phi).map_err(|e| e.to_string())?;
                let r = if *role == Role::Pursuer {
                    s.reward_pursuer
                } else {
                    -s.reward_pursuer
                };
                Outcome {
                    reward: r,
                    terminated: s.captured,
                    truncated: game.steps() >= CHAUFFEUR_STEPS,
                }
            }
            SuiteEnv::Territory { game, role } => {
                let (d, i) = match role {
                    Role::Pursuer => (a, optimal_invader(game)),
                    Role::Evader => (optimal_defender(game), a),
                };
                let s = game.step(d, i).map_err(|e| e.to_string())?;
                let r = if *role == Role::Evader {
                    s.reward_invader
                } else {
                    -s.reward_invader
                };
                Outcome {
                    reward: r,
                    terminated: s.captured || s.reached,
                    truncated: game.steps() >= TERRITORY_STEPS,
                }
            }
        };
        self.obs(obs);
        Ok(out)
    }
}

/// One row of the suite's table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuiteRow {
    /// `homicidal_chauffeur` or `guarding_territory`.
    pub game: &'static str,
    /// The role learned.
    pub role: Role,
    /// `RGFACL`, `QLFIS`, `FACL`, or a reference player: `optimal` (the value's own player in
    /// the learner's seat) or the fixed strategy named.
    pub learner: String,
    /// Per-trial scores (mean ratio to the value over the evaluation starts); one for a
    /// reference player (deterministic).
    pub scores: Vec<f64>,
    /// Mean score.
    pub mean: f64,
    /// 95% confidence interval of the mean (Student t); `None` for a reference player.
    pub ci95: Option<(f64, f64)>,
    /// Two-sided p-value of the paired t test against RGFACL on the same trials (`None` for
    /// RGFACL itself, or where the differences are all equal).
    pub p_vs_rgfacl: Option<f64>,
}

/// The suite's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuiteTable {
    /// The settings.
    pub settings: SuiteSettings,
    /// The rows, game by game, role by role, algorithm by algorithm.
    pub rows: Vec<SuiteRow>,
}

fn make_env(
    game: &str,
    role: Role,
    value: &Option<Arc<ChauffeurValue>>,
) -> Result<SuiteEnv, String> {
    Ok(match (game, value) {
        ("homicidal_chauffeur", Some(v)) => {
            let cfg = ChauffeurConfig {
                dt: v.spec().dt,
                max_steps: CHAUFFEUR_STEPS,
                ..*v.config()
            };
            SuiteEnv::Chauffeur {
                value: Arc::clone(v),
                game: ChauffeurGame::from_relative(&cfg, 2.0, 0.0).map_err(|e| e.to_string())?,
                role,
            }
        }
        _ => {
            let cfg = TerritoryConfig {
                max_steps: TERRITORY_STEPS,
                ..TerritoryConfig::default()
            };
            SuiteEnv::Territory {
                game: TerritoryGame::new(&cfg, (1.0, 0.0), (4.0, 0.0))
                    .map_err(|e| e.to_string())?,
                role,
            }
        }
    })
}

/// A reference player in the learner's seat.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Reference {
    /// The value's own optimal player.
    Optimal,
    /// The literature's fixed strategy: pure pursuit or radial flight (the chauffeur), pure
    /// pursuit or a straight run (the territory).
    Fixed,
}

/// The reference player's action in the learner's units (the car's turn, the evader's heading
/// relative to the car, a heading).
fn reference_action(env: &SuiteEnv, reference: Reference) -> f64 {
    use pe_sim::chauffeur::{ChauffeurEvader, ChauffeurPursuer};
    use pe_sim::territory::{Defender, Invader};
    match (env, reference) {
        (SuiteEnv::Chauffeur { value, game, role }, r) => match (role, r) {
            (Role::Pursuer, Reference::Optimal) => value.pursuer_turn(game),
            (Role::Pursuer, Reference::Fixed) => ChauffeurPursuer::PurePursuit.turn(game),
            (Role::Evader, r) => {
                let phi = if r == Reference::Optimal {
                    value.evader_heading(game)
                } else {
                    ChauffeurEvader::Radial.heading(game)
                };
                pe_sim::dynamics::wrap_angle(phi - game.pursuer().theta)
            }
        },
        (SuiteEnv::Territory { game, role }, r) => match (role, r) {
            (Role::Pursuer, Reference::Optimal) => optimal_defender(game),
            (Role::Pursuer, Reference::Fixed) => Defender::PurePursuit.heading(game),
            (Role::Evader, Reference::Optimal) => optimal_invader(game),
            (Role::Evader, Reference::Fixed) => Invader::Straight.heading(game),
        },
    }
}

/// The reference player's name and mean ratio over the evaluation starts.
fn reference_score(
    env: &mut SuiteEnv,
    reference: Reference,
    eval_seeds: &[u64],
) -> Result<(&'static str, f64), String> {
    let name = match (&*env, reference) {
        (_, Reference::Optimal) => "optimal",
        (
            SuiteEnv::Chauffeur {
                role: Role::Pursuer,
                ..
            },
            _,
        ) => "pure pursuit",
        (SuiteEnv::Chauffeur { .. }, _) => "radial flight",
        (
            SuiteEnv::Territory {
                role: Role::Pursuer,
                ..
            },
            _,
        ) => "pure pursuit",
        (SuiteEnv::Territory { .. }, _) => "straight run",
    };
    let mut obs = vec![
        0.0;
        if matches!(env, SuiteEnv::Chauffeur { .. }) {
            2
        } else {
            4
        }
    ];
    let mut total = 0.0;
    for &s in eval_seeds {
        env.reset(s, &mut obs)?;
        let v = env.value();
        loop {
            let a = reference_action(env, reference);
            let o = env.step(&[a], &mut obs)?;
            if o.terminated || o.truncated {
                break;
            }
        }
        total += env.ratio(v);
    }
    Ok((name, total / eval_seeds.len() as f64))
}

/// One trial: train a learner, return its mean ratio over the evaluation starts.
fn trial(
    env: &mut SuiteEnv,
    algorithm: Algorithm,
    settings: &SuiteSettings,
    k: usize,
    eval_seeds: &[u64],
) -> Result<f64, String> {
    let seed = settings.seed.wrapping_mul(1_000_003).wrapping_add(k as u64);
    let mut agent = Agent::new(env.spec(algorithm), seed).map_err(|e| e.to_string())?;
    let opts = LearnOptions {
        episodes: settings.episodes,
        seed: Some(seed),
        ..LearnOptions::default()
    };
    episode::learn(&mut agent, env, &opts, |_| Ok(true)).map_err(|e| format!("{e:?}"))?;
    let mut total = 0.0;
    let mut obs = vec![0.0; agent.n_obs()];
    let mut act = vec![0.0; 1];
    for &s in eval_seeds {
        env.reset(s, &mut obs)?;
        let v = env.value();
        loop {
            agent.predict(&obs, &mut act).map_err(|e| e.to_string())?;
            let o = env.step(&act, &mut obs)?;
            if o.terminated || o.truncated {
                break;
            }
        }
        total += env.ratio(v);
    }
    Ok(total / eval_seeds.len() as f64)
}

/// Runs the suite (the module's documentation gives the protocol); `progress` gets a line per
/// finished row; `stop` is asked before every trial and ends the run with
/// [`SuiteRunError::Stopped`] when it says so.
pub fn run_suite(
    settings: &SuiteSettings,
    mut progress: impl FnMut(&str),
    stop: &dyn Fn() -> bool,
) -> Result<SuiteTable, SuiteRunError> {
    let bad = |field, message: &str| SuiteRunError::Setting {
        field,
        message: message.into(),
    };
    if !(2..=10_000).contains(&settings.trials) {
        return Err(bad("trials", "must be in 2..=10000"));
    }
    if !(1..=100_000).contains(&settings.episodes) {
        return Err(bad("episodes", "must be in 1..=100000"));
    }
    if !(1..=1000).contains(&settings.eval_starts) {
        return Err(bad("eval_starts", "must be in 1..=1000"));
    }
    let spec = chauffeur_spec(settings.chauffeur_level)?;
    let value = Some(cached_chauffeur(&ChauffeurConfig::default(), &spec)?);
    let eval_seeds: Vec<u64> = (0..settings.eval_starts as u64)
        .map(|k| 7_000_000 + k)
        .collect();
    let mut rows = Vec::new();
    for game in ["homicidal_chauffeur", "guarding_territory"] {
        for role in [Role::Pursuer, Role::Evader] {
            let mut block: Vec<SuiteRow> = Vec::new();
            for algorithm in Algorithm::ALL {
                let mut env = make_env(game, role, &value).map_err(SuiteRunError::Run)?;
                let mut scores = Vec::with_capacity(settings.trials);
                for k in 0..settings.trials {
                    if stop() {
                        return Err(SuiteRunError::Stopped);
                    }
                    scores.push(
                        trial(&mut env, algorithm, settings, k, &eval_seeds)
                            .map_err(SuiteRunError::Run)?,
                    );
                }
                let mi = rgfacl_stats::mean_interval(&scores, 0.95)?;
                let p_vs_rgfacl = block
                    .first()
                    .and_then(|r| rgfacl_stats::paired_t_test(&r.scores, &scores).ok())
                    .map(|t| t.p_value);
                let row = SuiteRow {
                    game,
                    role,
                    learner: format!("{algorithm:?}").to_uppercase(),
                    mean: mi.mean,
                    ci95: Some((mi.interval.lo, mi.interval.hi)),
                    scores,
                    p_vs_rgfacl,
                };
                progress(&format!(
                    "{game} {role:?} {}: mean ratio {:.3}",
                    row.learner, row.mean
                ));
                block.push(row);
            }
            for reference in [Reference::Optimal, Reference::Fixed] {
                let mut env = make_env(game, role, &value).map_err(SuiteRunError::Run)?;
                let (name, score) = reference_score(&mut env, reference, &eval_seeds)
                    .map_err(SuiteRunError::Run)?;
                block.push(SuiteRow {
                    game,
                    role,
                    learner: name.into(),
                    mean: score,
                    ci95: None,
                    scores: vec![score],
                    p_vs_rgfacl: None,
                });
            }
            rows.extend(block);
        }
    }
    Ok(SuiteTable {
        settings: settings.clone(),
        rows,
    })
}

/// The table as markdown.
pub fn markdown(t: &SuiteTable) -> String {
    let mut s = String::from(
        "| game | role | learner | mean ratio to the value | 95% CI | paired t vs RGFACL (p) |\n|---|---|---|---|---|---|\n",
    );
    for r in &t.rows {
        let ci = r
            .ci95
            .map(|(lo, hi)| format!("[{lo:.3}, {hi:.3}]"))
            .unwrap_or_else(|| "(reference)".into());
        let role = match (r.game, r.role) {
            ("homicidal_chauffeur", Role::Pursuer) => "pursuer",
            ("homicidal_chauffeur", Role::Evader) => "evader",
            (_, Role::Pursuer) => "defender",
            (_, Role::Evader) => "invader",
        };
        s.push_str(&format!(
            "| {} | {role} | {} | {:.3} | {ci} | {} |\n",
            r.game,
            r.learner,
            r.mean,
            r.p_vs_rgfacl
                .map(|p| format!("{p:.3}"))
                .unwrap_or_else(|| "-".into())
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_suite_runs_and_scores_are_ratios() {
        let settings = SuiteSettings {
            trials: 2,
            episodes: 2,
            eval_starts: 2,
            ..SuiteSettings::default()
        };
        let t = run_suite(&settings, |_| {}, &|| false).unwrap();
        assert_eq!(t.rows.len(), 20);
        for r in &t.rows {
            let n = if r.ci95.is_some() { 2 } else { 1 };
            assert_eq!(r.scores.len(), n);
            assert!(r.scores.iter().all(|s| s.is_finite() && *s >= 0.0), "{r:?}");
        }
        let md = markdown(&t);
        assert_eq!(md.lines().count(), 22);
        // The optimal player in the territory's seats scores about 1 by construction.
        for r in t
            .rows
            .iter()
            .filter(|r| r.learner == "optimal" && r.game == "guarding_territory")
        {
            assert!((r.mean - 1.0).abs() < 0.1, "{r:?}");
        }
        let bad = SuiteSettings {
            trials: 1,
            ..settings.clone()
        };
        assert!(run_suite(&bad, |_| {}, &|| false).is_err());
        assert!(matches!(
            run_suite(&settings, |_| {}, &|| true),
            Err(SuiteRunError::Stopped)
        ));
    }
}
