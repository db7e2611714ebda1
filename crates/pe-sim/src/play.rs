//! Playing one noise-free game between two controllers, with an optional recorded path.

use serde::{Deserialize, Serialize};

use crate::config::{ConfigError, GameConfig};
use crate::game::{Game, Side};
use crate::strategy::{Controller, Strategy, StrategyError};

/// Why a game could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum PlayError {
    /// The configuration failed [`GameConfig::validate`].
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A strategy was asked to steer a robot it is not defined for.
    #[error(transparent)]
    Strategy(#[from] StrategyError),
    /// The evader start is not two finite numbers.
    #[error("the evader start must be two finite numbers, found ({x}, {y})")]
    BadStart {
        /// The x found.
        x: f64,
        /// The y found.
        y: f64,
    },
}

/// Why a text is not an `X,Y` point ([`parse_point`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PointError {
    /// Not two finite numbers separated by one comma.
    #[error("expected X,Y (two finite numbers separated by a comma), found `{text}`")]
    NotTwoNumbers {
        /// The text given.
        text: String,
    },
}

/// One row of a recorded trajectory; the CSV columns are the field names in this order.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PathRow {
    /// Time (s).
    pub t: f64,
    /// Pursuer $x$ (m).
    pub x_p: f64,
    /// Pursuer $y$ (m).
    pub y_p: f64,
    /// Pursuer heading (rad).
    pub theta_p: f64,
    /// Evader $x$ (m).
    pub x_e: f64,
    /// Evader $y$ (m).
    pub y_e: f64,
    /// Evader heading (rad).
    pub theta_e: f64,
    /// Distance (m).
    pub d: f64,
}

impl PathRow {
    /// The current state of `game` as a row.
    pub fn from_game(game: &Game) -> Self {
        let (p, e) = (game.pursuer(), game.evader());
        Self {
            t: game.time(),
            x_p: p.x,
            y_p: p.y,
            theta_p: p.theta,
            x_e: e.x,
            y_e: e.y,
            theta_e: e.theta,
            d: game.distance(),
        }
    }
}

/// The outcome of one game. Serialises (without the path) to the JSON of `rgfacl play --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlayResult {
    /// Whether $d < d_c$ was reached.
    pub captured: bool,
    /// Steps $\times T$ at capture (s), `None` without capture.
    pub capture_time: Option<f64>,
    /// Steps played (the capturing step included).
    pub steps: usize,
    /// Smallest distance over the game, the start included (m).
    pub min_distance: f64,
    /// Distance at the end (m).
    pub final_distance: f64,
    /// The trajectory, the start and every step (empty unless recorded).
    #[serde(skip)]
    pub path: Vec<PathRow>,
}

/// Plays one game between two fixed strategies from `evader_start` (pursuer at its configured
/// pose), for at most `max_steps` steps or until capture.
///
/// Checks the configuration, the start and that each strategy can steer its side.
///
/// ```
/// use pe_sim::{config::GameConfig, play::play_game, strategy::Strategy};
/// let r = play_game(&GameConfig::default(), Strategy::Classical, Strategy::SimpleEvader,
///                   (7.0, 4.0), 600, false).unwrap();
/// assert!(r.captured);
/// assert!((r.capture_time.unwrap() - 8.05).abs() <= 0.05 + 1e-9); // Table 2
/// ```
pub fn play_game(
    cfg: &GameConfig,
    pursuer: Strategy,
    evader: Strategy,
    evader_start: (f64, f64),
    max_steps: usize,
    record_path: bool,
) -> Result<PlayResult, PlayError> {
    let cfg = cfg.clone().checked()?;
    pursuer.check_side(Side::Pursuer)?;
    evader.check_side(Side::Evader)?;
    if !(evader_start.0.is_finite() && evader_start.1.is_finite()) {
        return Err(PlayError::BadStart {
            x: evader_start.0,
            y: evader_start.1,
        });
    }
    let mut game = Game::new(&cfg, evader_start);
    let (mut p, mut e) = (pursuer, evader);
    Ok(play_controllers(
        &mut game,
        &mut p,
        &mut e,
        max_steps,
        record_path,
    ))
}

/// [`play_controllers`] handing each path row to `on_row` as it is made (the start, then one
/// row per step) instead of keeping the path: memory stays constant however many steps are
/// played. The returned result's `path` is empty.
pub fn play_controllers_streaming<P, E, F>(
    game: &mut Game,
    pursuer: &mut P,
    evader: &mut E,
    max_steps: usize,
    mut on_row: F,
) -> PlayResult
where
    P: Controller + ?Sized,
    E: Controller + ?Sized,
    F: FnMut(&PathRow),
{
    play_loop(game, pursuer, evader, max_steps, |g| {
        on_row(&PathRow::from_game(g))
    })
}

/// Plays `game` from its current state (normally fresh) with any two controllers until capture
/// or until `max_steps` steps have been taken in this call. Calls each controller's `reset`
/// first. Capture is checked after each step; a game that starts captured ends at once.
/// Allocates only the path, once, when `record_path` is set.
pub fn play_controllers<P: Controller + ?Sized, E: Controller + ?Sized>(
    game: &mut Game,
    pursuer: &mut P,
    evader: &mut E,
    max_steps: usize,
    record_path: bool,
) -> PlayResult {
    let mut path = Vec::new();
    if record_path {
        path.reserve_exact(max_steps + 1);
    }
    let mut result = play_loop(game, pursuer, evader, max_steps, |g| {
        if record_path {
            path.push(PathRow::from_game(g));
        }
    });
    result.path = path;
    result
}

/// The one loop of a game between two controllers, showing `at` the game at the start and
/// after every step.
fn play_loop<P, E, F>(
    game: &mut Game,
    pursuer: &mut P,
    evader: &mut E,
    max_steps: usize,
    mut at: F,
) -> PlayResult
where
    P: Controller + ?Sized,
    E: Controller + ?Sized,
    F: FnMut(&Game),
{
    pursuer.reset();
    evader.reset();
    at(game);
    let mut min_distance = game.distance();
    let mut captured = game.is_captured();
    let mut taken = 0;
    while !captured && taken < max_steps {
        let u_p = pursuer.steer(game.observe(Side::Pursuer), game, Side::Pursuer);
        let u_e = evader.steer(game.observe(Side::Evader), game, Side::Evader);
        let out = game.step(u_p, u_e);
        taken += 1;
        min_distance = min_distance.min(out.distance);
        captured = out.captured;
        at(game);
    }
    PlayResult {
        captured,
        capture_time: captured.then(|| game.capture_time()),
        steps: game.steps(),
        min_distance,
        final_distance: game.distance(),
        path: Vec::new(),
    }
}

/// Parses an `X,Y` point such as `-5,9` or `7.5, -4` (two finite numbers, one comma).
pub fn parse_point(s: &str) -> Result<(f64, f64), PointError> {
    let bad = || PointError::NotTwoNumbers {
        text: s.to_string(),
    };
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    let x: f64 = x.trim().parse().map_err(|_| bad())?;
    let y: f64 = y.trim().parse().map_err(|_| bad())?;
    if x.is_finite() && y.is_finite() {
        Ok((x, y))
    } else {
        Err(bad())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::strategy::FnController;

    #[test]
    fn points_parse() {
        assert_eq!(parse_point("-5,9"), Ok((-5.0, 9.0)));
        assert_eq!(parse_point(" 7.5 , -4e0 "), Ok((7.5, -4.0)));
        for bad in ["", "5", "5,", ",5", "1,2,3", "a,b", "nan,1", "1,inf", "5;9"] {
            assert!(parse_point(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn path_has_the_start_and_every_step() {
        let r = play_game(
            &GameConfig::default(),
            Strategy::Classical,
            Strategy::SimpleEvader,
            (7.0, 4.0),
            600,
            true,
        )
        .unwrap();
        assert!(r.captured);
        assert_eq!(r.path.len(), r.steps + 1);
        assert_eq!(r.path[0].t, 0.0);
        assert_eq!((r.path[0].x_e, r.path[0].y_e), (7.0, 4.0));
        let last = r.path.last().unwrap();
        assert_eq!(last.d, r.final_distance);
        assert!(last.d < 0.1);
        // The default counts the capture time as (steps + 1) x T; the path keeps sample times.
        assert!((r.capture_time.unwrap() - (last.t + 0.05)).abs() < 1e-12);
        assert!(r.path.iter().all(|row| row.d >= r.min_distance));
    }

    #[test]
    fn no_path_unless_asked() {
        let r = play_game(
            &GameConfig::default(),
            Strategy::Classical,
            Strategy::SimpleEvader,
            (7.0, 4.0),
            600,
            false,
        )
        .unwrap();
        assert!(r.path.is_empty());
    }

    #[test]
    fn truncation_reports_no_capture() {
        let r = play_game(
            &GameConfig::default(),
            Strategy::Classical,
            Strategy::SimpleEvader,
            (7.0, 4.0),
            10,
            false,
        )
        .unwrap();
        assert!(!r.captured);
        assert_eq!(r.capture_time, None);
        assert_eq!(r.steps, 10);
    }

    #[test]
    fn starting_inside_the_radius_is_an_immediate_capture() {
        let r = play_game(
            &GameConfig::default(),
            Strategy::Classical,
            Strategy::SimpleEvader,
            (0.05, 0.0),
            600,
            true,
        )
        .unwrap();
        assert!(r.captured);
        assert_eq!((r.steps, r.capture_time, r.path.len()), (0, Some(0.0), 1));
    }

    #[test]
    fn bad_setups_are_errors() {
        let cfg = GameConfig::default();
        let run = |cfg: &GameConfig, p, e, start| play_game(cfg, p, e, start, 10, false);
        assert!(matches!(
            run(
                &cfg,
                Strategy::SimpleEvader,
                Strategy::SimpleEvader,
                (1.0, 1.0)
            ),
            Err(PlayError::Strategy(_))
        ));
        assert!(matches!(
            run(
                &cfg,
                Strategy::Classical,
                Strategy::SimpleEvader,
                (f64::NAN, 1.0)
            ),
            Err(PlayError::BadStart { .. })
        ));
        let bad = GameConfig {
            dt: 0.0,
            ..GameConfig::default()
        };
        assert!(matches!(
            run(
                &bad,
                Strategy::Classical,
                Strategy::SimpleEvader,
                (1.0, 1.0)
            ),
            Err(PlayError::Config(_))
        ));
    }

    #[test]
    fn closures_play_too() {
        // A pursuer that never steers misses an evader sitting off its line.
        let mut game = Game::new(&Default::default(), (0.0, 5.0));
        let mut straight = FnController(|_: [f64; 2], _: &Game, _| 0.0);
        let mut evader = Strategy::SimpleEvader;
        let r = play_controllers(&mut game, &mut straight, &mut evader, 100, false);
        assert!(!r.captured);
        assert_eq!(r.steps, 100);
    }
}
