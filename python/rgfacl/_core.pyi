"""Type stubs of the native module ``rgfacl._core`` (checked with ``mypy.stubtest``)."""

from os import PathLike
from typing import Any, Literal, Mapping, Sequence, final

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "DEFAULT_EVAL_EPISODES",
    "DEFAULT_EVAL_SEED",
    "DEFAULT_MIN_START_DISTANCE",
    "DEFAULT_START_RANGE",
    "Agent",
    "ChauffeurGame",
    "ChauffeurVecGame",
    "Fis",
    "Game",
    "GameConfig",
    "GameEnv",
    "OptimalPlayer",
    "PaperGame",
    "RunConfig",
    "Strategy",
    "TerritoryGame",
    "TerritoryVecGame",
    "VecGame",
    "__version__",
    "baird",
    "check_start_square",
    "exploit",
    "game_value",
    "game_value_slice",
    "load_checkpoint",
    "math",
    "play",
    "reproduce",
    "stats_Z95",
    "stats_binom_test",
    "stats_holm",
    "stats_mcnemar_exact",
    "stats_mcnemar_exact_counts",
    "stats_mean_interval",
    "stats_paired_t_test",
    "stats_t_cdf",
    "stats_t_quantile",
    "stats_t_sf",
    "stats_wilson",
    "sweep_open",
    "sweep_plan",
    "sweep_run",
    "sweep_store",
    "sweep_trials",
    "train",
]

__version__: str

_F64 = NDArray[np.float64]
_Bool = NDArray[np.bool_]

@final
class Fis:
    """Zero-order Takagi-Sugeno FIS with Gaussian MFs, product inference and the centre-average
    defuzzifier (Eqs. 12-17). Means and sigmas have shape ``(n, h)``, consequents ``(h**n,)``
    (first input slowest)."""

    def __new__(cls, means: ArrayLike, sigmas: ArrayLike, consequents: ArrayLike) -> Fis: ...
    @staticmethod
    def grid(ranges: ArrayLike, n_mfs: int, consequent: float = 0.0) -> Fis: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def n_mfs(self) -> int: ...
    @property
    def n_rules(self) -> int: ...
    @property
    def n_params(self) -> int: ...
    @property
    def means(self) -> _F64: ...
    @property
    def sigmas(self) -> _F64: ...
    @property
    def consequents(self) -> _F64: ...
    @consequents.setter
    def consequents(self, value: ArrayLike) -> None: ...
    @property
    def params(self) -> _F64: ...
    def set_params(self, params: ArrayLike) -> None: ...
    @property
    def sigma_floor(self) -> float: ...
    @sigma_floor.setter
    def sigma_floor(self, value: float) -> None: ...
    def evaluate(self, x: ArrayLike) -> Any:
        """``float`` for ``x`` of shape ``(n,)``; array ``(N,)`` for ``x`` of shape ``(N, n)``."""
    def gradient(self, x: ArrayLike) -> tuple[Any, _F64, _F64, _F64]:
        """``(output, d_consequents, d_means, d_sigmas)``; shapes ``((), (L,), (n, h), (n, h))``
        for one point, each with a leading ``N`` for a batch ``(N, n)``."""
    def normalized_firing(self, x: ArrayLike) -> _F64: ...
    def incidence(self) -> _F64: ...
    def apply_step(
        self, scale: float, grad: ArrayLike, tuned: Literal["all", "consequents"] | str = "all"
    ) -> None: ...
    def to_fll(
        self, name: str = "rgfacl", input_names: Sequence[str] | None = None, output_name: str = "z"
    ) -> str: ...
    def to_json(self) -> str: ...
    @classmethod
    def from_json(cls, text: str) -> Fis: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __ne__(self, other: object, /) -> bool: ...
    __hash__: None  # type: ignore[assignment]

@final
class Agent:
    """Fuzzy actor-critic agent for box spaces (Rust ``fuzzy_core::agent::Agent``) with the
    library's episode loop; :class:`rgfacl.FuzzyActorCritic` wraps it."""

    def __new__(
        cls,
        algorithm: str,
        obs_low: ArrayLike,
        obs_high: ArrayLike,
        act_low: ArrayLike,
        act_high: ArrayLike,
        config: str | None = None,
        seed: int | None = None,
    ) -> Agent: ...
    def spec_json(self) -> str: ...
    @property
    def n_obs(self) -> int: ...
    @property
    def n_actions(self) -> int: ...
    @property
    def episodes(self) -> int: ...
    @property
    def critic(self) -> Fis: ...
    @property
    def actors(self) -> list[Fis]: ...
    def params(self) -> _F64: ...
    def begin_episode(self) -> None: ...
    def act(self, obs: ArrayLike) -> _F64: ...
    def explored(self) -> _F64: ...
    def observe(
        self, reward: float, next_obs: ArrayLike, terminated: bool, truncated: bool
    ) -> _F64 | None: ...
    def learn_step(self, reward: float, next_obs: ArrayLike, terminated: bool) -> float: ...
    def predict(self, obs: ArrayLike) -> _F64: ...
    def value(self, obs: ArrayLike) -> float: ...
    def learn(
        self,
        env: Any,
        episodes: int,
        seed: int | None = None,
        callback: Any = None,
        eval_every: int = 0,
        eval_seeds: Any = None,
        keep_best: bool = False,
        max_steps: int | None = None,
        obs_transform: Any = None,
    ) -> dict[str, Any]: ...
    def evaluate(
        self, env: Any, seeds: Any, max_steps: int | None = None, obs_transform: Any = None
    ) -> _F64: ...
    def to_json(self) -> str: ...
    @classmethod
    def from_json(cls, text: str) -> Agent: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...

@final
class GameEnv:
    """One environment: ``GameEnv(config=None, evader="intelligent", max_steps=None,
    start_range=DEFAULT_START_RANGE, min_start_distance=DEFAULT_MIN_START_DISTANCE)``."""

    def __new__(
        cls,
        config: GameConfig | None = None,
        evader: str = "intelligent",
        max_steps: int | None = None,
        start_range: float = ...,
        min_start_distance: float = ...,
    ) -> GameEnv: ...
    def to_json(self) -> str: ...
    @classmethod
    def from_json(cls, text: str) -> GameEnv: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def seed(self, seed: int) -> None: ...
    def reset(self, start: tuple[float, float] | None = None) -> tuple[float, float]: ...
    def step(self, u_p: float) -> tuple[bool, bool, float, float, float, float]: ...
    def step_both(
        self, u_p: float, u_e: float
    ) -> tuple[bool, bool, float, float, float, float]: ...
    def observe(self, side: str) -> NDArray[np.float64]: ...
    @property
    def game(self) -> Game: ...
    @property
    def pursuer(self) -> tuple[float, float, float]: ...
    @property
    def evader(self) -> tuple[float, float, float]: ...
    @property
    def distance(self) -> float: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def max_steps(self) -> int: ...
    @property
    def start_range(self) -> float: ...
    @property
    def min_start_distance(self) -> float: ...

@final
class GameConfig:
    """The game's constants; ``GameConfig()`` is the paper's Section 6. Always validated."""

    def __new__(cls) -> GameConfig: ...
    @staticmethod
    def from_toml(text: str) -> GameConfig: ...
    @staticmethod
    def from_toml_file(path: str | PathLike[str]) -> GameConfig: ...
    @classmethod
    def from_json(cls, text: str) -> GameConfig: ...
    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> GameConfig: ...
    def to_toml(self) -> str: ...
    def to_json(self) -> str: ...
    @property
    def dt(self) -> float: ...
    @property
    def capture_radius(self) -> float: ...
    @property
    def d_bar(self) -> float: ...
    @property
    def pursuer_max_steer(self) -> float: ...
    @property
    def evader_max_steer(self) -> float: ...
    @property
    def evader_start(self) -> tuple[float, float]: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __ne__(self, other: object, /) -> bool: ...
    __hash__: None  # type: ignore[assignment]

_Side = Literal["pursuer", "evader"]

@final
class Game:
    """Both cars, one step every T: ``Game(config=None, evader_start=None)``."""

    def __new__(
        cls, config: GameConfig | None = None, evader_start: tuple[float, float] | None = None
    ) -> Game: ...
    def to_json(self) -> str: ...
    @classmethod
    def from_json(cls, text: str) -> Game: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def reset(self, evader_start: tuple[float, float]) -> None: ...
    def reset_states(
        self, pursuer: tuple[float, float, float], evader: tuple[float, float, float]
    ) -> None: ...
    def step(self, u_p: float, u_e: float) -> tuple[bool, float, float]:
        """``(captured, distance, reward_pursuer)``."""
    def observe(self, side: _Side | str) -> _F64: ...
    def delta(self, side: _Side | str) -> float: ...
    @property
    def los_angle(self) -> float: ...
    @property
    def distance(self) -> float: ...
    @property
    def is_captured(self) -> bool: ...
    @property
    def steps(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def pursuer(self) -> tuple[float, float, float]: ...
    @property
    def evader(self) -> tuple[float, float, float]: ...
    @property
    def d_bar(self) -> float: ...
    @property
    def config(self) -> GameConfig: ...
    def copy(self) -> Game: ...

_StrategyName = Literal["classical", "simple", "intelligent"]

@final
class Strategy:
    """A fixed strategy: ``classical`` (Eqs. 28-29), ``simple`` (Eq. 30), ``intelligent`` (Eqs. 30-32)."""

    def __new__(cls, name: _StrategyName | str) -> Strategy: ...
    @property
    def name(self) -> str: ...
    def supports(self, side: _Side | str) -> bool: ...
    def steer(self, game: Game, side: _Side | str) -> float: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __ne__(self, other: object, /) -> bool: ...
    __hash__: None  # type: ignore[assignment]

@final
class OptimalPlayer:
    """Either side's optimal strategy: lookahead on the game's value grid at ``level`` (0, 1, 2
    or ``"ci"``), read from the cache or solved there on first use."""

    def __new__(
        cls,
        side: _Side | str,
        *,
        level: int | str | None = None,
        config: GameConfig | None = None,
        cache_dir: str | PathLike[str] | None = None,
        quiet: bool = False,
    ) -> OptimalPlayer: ...
    @staticmethod
    def check_level_distance(
        side: _Side | str, level: int | str, distance: float, what: str
    ) -> None:
        """``ValueError`` unless the grid of ``level`` covers robots ``distance`` m apart
        (checked before any grid is read or solved)."""
    @property
    def side(self) -> str: ...
    @property
    def level(self) -> str: ...
    @property
    def r_max(self) -> float: ...
    def check_distance(self, distance: float, what: str) -> None: ...
    def steer(self, game: Game) -> float: ...

@final
class PaperGame:
    """One of the paper's games, 1, 2 or 3."""

    def __new__(cls, number: int) -> PaperGame: ...
    @property
    def number(self) -> int: ...
    @property
    def pursuer_strategy(self) -> str: ...
    @property
    def evader_strategy(self) -> str: ...
    @property
    def episode_steps(self) -> int: ...
    @property
    def evaluation_starts(self) -> list[tuple[float, float]]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __ne__(self, other: object, /) -> bool: ...
    __hash__: None  # type: ignore[assignment]

@final
class VecGame:
    """``num_envs`` games stepped together with the evader's fixed strategy, per-game seeds and
    autoreset on the next step: ``VecGame(num_envs, config=None, evader="intelligent",
    max_steps=None, start_range=10.0, min_start_distance=2.0)`` (``max_steps`` default 3000)."""

    def __new__(
        cls,
        num_envs: int,
        config: GameConfig | None = None,
        evader: _StrategyName | str = "intelligent",
        max_steps: int | None = None,
        start_range: float = ...,
        min_start_distance: float = ...,
    ) -> VecGame: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def max_steps(self) -> int: ...
    @property
    def evader(self) -> str: ...
    @property
    def config(self) -> GameConfig: ...
    def reset(
        self,
        seeds: Sequence[int | None] | None = None,
        evader_start: tuple[float, float] | None = None,
        mask: Sequence[bool] | None = None,
    ) -> tuple[_F64, _F64, _F64]:
        """``(obs (N, 2), distance (N,), starts (N, 2))``; starts are NaN for games not reset."""
    def step(
        self, actions: ArrayLike
    ) -> tuple[
        _F64, _F64, _Bool, _Bool, _F64, _F64, _F64, _Bool, _F64 | None
    ]:
        """``(obs, reward, terminated, truncated, distance, time, evader_action, reset, starts)``."""
    def observe(self) -> _F64: ...
    def poses(self) -> _F64: ...
    def steps(self) -> NDArray[np.int64]: ...
    def pending_reset(self) -> _Bool: ...

def play(
    game: int | None = None,
    pursuer: _StrategyName | Literal["optimal"] | str | Fis | OptimalPlayer | None = None,
    evader: _StrategyName | Literal["optimal"] | str | Fis | OptimalPlayer | None = None,
    evader_start: tuple[float, float] | None = None,
    steps: int | None = None,
    config: RunConfig | GameConfig | None = None,
    record_path: bool = True,
    optimal_level: int | str | None = None,
    cache_dir: str | PathLike[str] | None = None,
    quiet: bool = False,
) -> dict[str, Any]:
    """``rgfacl play``; ``None`` takes the library's default."""

@final
class RunConfig:
    """A run configuration (``--config``): sections game, learner, evader_learner, fis, starts,
    evader.
    ``RunConfig()`` is the default. Always validated."""

    def __new__(cls) -> RunConfig: ...
    @staticmethod
    def from_toml(text: str) -> RunConfig: ...
    @staticmethod
    def from_toml_file(path: str | PathLike[str]) -> RunConfig: ...
    @classmethod
    def from_json(cls, text: str) -> RunConfig: ...
    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> RunConfig: ...
    def to_toml(self) -> str: ...
    def to_json(self) -> str: ...
    @property
    def game(self) -> GameConfig: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __ne__(self, other: object, /) -> bool: ...
    __hash__: None  # type: ignore[assignment]

_Algo = Literal["rgfacl", "qlfis", "facl"]

def train(
    algo: _Algo | str | None = None,
    game: int | None = None,
    episodes: int | None = None,
    steps: int | None = None,
    trials: int | None = None,
    seed: int | None = None,
    config: RunConfig | None = None,
    eval_starts: Sequence[tuple[float, float]] | None = None,
    out: str | PathLike[str] | None = None,
    progress: bool = False,
    force: bool = False,
    resume: bool = False,
) -> dict[str, Any]:
    """``rgfacl train``; ``None`` takes the library's default (rgfacl, game 2, 200 episodes,
    the game's episode length, 20 trials, seed 1, the game's paper starts, no output folder)."""

def reproduce(
    table: int | None = None,
    figure: int | None = None,
    all: bool = False,
    trials: int | None = None,
    seed: int | None = None,
    config: RunConfig | None = None,
    out: str | PathLike[str] | None = None,
    progress: bool = False,
    episodes: int | None = None,
    steps: int | None = None,
    force: bool = False,
    resume: bool = False,
) -> dict[str, Any]:
    """``rgfacl reproduce --table N``, ``--figure N`` or ``--all``."""

def load_checkpoint(path: str | PathLike[str]) -> dict[str, Any]: ...
def exploit(
    controller: str | PathLike[str],
    episodes: int | None = None,
    trials: int | None = None,
    seed: int | None = None,
    algo: str | None = None,
    config: RunConfig | None = None,
    evader_starts: Sequence[tuple[float, float]] | None = None,
    optimal_level: int | str | None = None,
    cache_dir: str | PathLike[str] | None = None,
    steps: int | None = None,
) -> dict[str, Any]:
    """``rgfacl exploit --json``: evaders trained against the controller's pursuer (frozen)."""

def baird(
    sweeps: int | None = None,
    alpha: float = 0.01,
    gamma: float = 0.99,
    initial_weights: ArrayLike | None = None,
    record_every: int | None = None,
) -> dict[str, Any]:
    """Baird's counterexample through the critic, direct and residual updates (``rgfacl baird``):
    ``settings``, ``direct`` and ``residual`` (``sweep``, ``weight_norm``, ``value_rms``,
    ``bellman_rms``, ``weights`` arrays and ``overflowed_at``) and ``text``."""

def game_value_slice(
    xs: Sequence[float],
    ys: Sequence[float],
    *,
    pursuer: tuple[float, float, float] = ...,
    evader_heading: float = 0.0,
    level: int | str | None = None,
    config: GameConfig | None = None,
    cache_dir: str | PathLike[str] | None = None,
    quiet: bool = False,
) -> NDArray[np.float64]:
    """The game's value over the plane slice ``xs`` x ``ys`` (evader positions, heading
    ``evader_heading``), shape ``(len(ys), len(xs))``: ``inf`` on escape, ``nan`` beyond the
    grid's domain."""

def game_value(
    pursuer: Sequence[float],
    evader: Sequence[float],
    *,
    level: int | str | None = None,
    config: GameConfig | dict[str, float | tuple[float, float]] | None = None,
    cache_dir: str | PathLike[str] | None = None,
    quiet: bool = False,
    details: bool = False,
    game: str | None = None,
) -> Any:
    """The game's value (s) of two poses ``(x, y, theta)``: ``math.inf`` where the evader
    escapes; with ``details`` the dict ``rgfacl value --json`` prints. Grids are solved on first
    use and cached (``rgfacl optimal solve``).

    ``game="homicidal_chauffeur"``: ``pursuer`` the car's ``(x, y, theta)``, ``evader`` its
    ``(x, y)``, ``config`` a dict of ``pursuer_speed``, ``turn_radius``, ``evader_speed``,
    ``capture_radius``; seconds, ``math.inf`` where the evader escapes (``level`` ``"ci"`` or
    ``0``). ``game="guarding_territory"``: ``pursuer`` the defender's ``(x, y)``, ``evader`` the
    invader's, ``config`` a dict of ``defender_speed``, ``invader_speed``, ``territory``,
    ``territory_radius``; metres (closed form). ``docs/suite.md``."""

stats_Z95: float

def math(name: str, x: ArrayLike, y: ArrayLike | None = ...) -> _F64: ...
def stats_wilson(successes: int, trials: int, z: float = ...) -> dict[str, float]: ...
def stats_mean_interval(sample: ArrayLike, confidence: float = 0.95) -> dict[str, float]: ...
def stats_paired_t_test(first: ArrayLike, second: ArrayLike) -> dict[str, float]: ...
def stats_binom_test(successes: int, trials: int, p: float = 0.5) -> float: ...
def stats_mcnemar_exact(first: ArrayLike, second: ArrayLike) -> dict[str, float]: ...
def stats_mcnemar_exact_counts(first_only: int, second_only: int) -> dict[str, float]: ...
def stats_holm(p_values: ArrayLike) -> _F64: ...
def stats_t_cdf(t: float, df: float) -> float: ...
def stats_t_sf(t: float, df: float) -> float: ...
def stats_t_quantile(q: float, df: float) -> float: ...
DEFAULT_START_RANGE: float
DEFAULT_MIN_START_DISTANCE: float
DEFAULT_EVAL_SEED: int
DEFAULT_EVAL_EPISODES: int

def check_start_square(start_range: float, min_start_distance: float) -> tuple[float, float]:
    """Check the random-start settings; returns them."""

def sweep_plan(
    text: str,
    origin: str | PathLike[str] | None = None,
    trials: int | None = None,
    seed: int | None = None,
) -> tuple[str, int, list[str]]:
    """Resolve a grid: (resolved grid text, number of points, axes)."""

def sweep_open(
    resolved: str, out: str | PathLike[str], force: bool = False, resume: bool = False
) -> list[tuple[int, str, int]]:
    """Open ``out`` for the sweep; the trials still to run, ``(point, learner, trial)``."""

def sweep_trials(resolved: str, keys: Sequence[tuple[int, str, int]]) -> list[str]:
    """Train the trials ``(point, learner, trial)`` one after the other; their trial files'
    JSON texts, in order (every key is checked first)."""

def sweep_store(
    resolved: str, out: str | PathLike[str], point: int, algorithm: str, trial: int, unit: str
) -> None:
    """Check a trial file's text against the grid and record it in ``out/.partial``."""

def sweep_run(
    resolved: str,
    out: str | PathLike[str],
    force: bool = False,
    resume: bool = False,
    progress: bool = False,
) -> str:
    """The local backend: every trial still to run, then the rows; rows.json's text."""

@final
class ChauffeurGame:
    """Isaacs' homicidal chauffeur, one game (``pe_sim::chauffeur``; ``docs/suite.md``)."""

    def __new__(
        cls,
        pursuer: tuple[float, float, float] = ...,
        evader: tuple[float, float] = ...,
        config: dict[str, float] | None = None,
    ) -> ChauffeurGame: ...
    def reset(self, pursuer: tuple[float, float, float], evader: tuple[float, float]) -> None: ...
    def reset_polar(self, distance: float, bearing: float) -> None:
        """The car at the origin heading along x, the evader at ``distance`` along ``bearing``."""
    def step(self, u: float, phi: float) -> tuple[bool, bool, float, float]: ...
    def observe(self) -> tuple[float, float]: ...
    def strategy_action(self, name: str) -> float: ...
    def optimal_action(self, side: str, level: int | str | None = None) -> float: ...
    @property
    def pursuer(self) -> tuple[float, float, float]: ...
    @property
    def evader(self) -> tuple[float, float]: ...
    @property
    def distance(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def captured(self) -> bool: ...
    @property
    def config(self) -> dict[str, float]: ...

@final
class TerritoryGame:
    """Guarding a territory, one game (``pe_sim::territory``; ``docs/suite.md``)."""

    def __new__(
        cls,
        defender: tuple[float, float] = ...,
        invader: tuple[float, float] = ...,
        config: dict[str, float | tuple[float, float]] | None = None,
    ) -> TerritoryGame: ...
    def reset(self, defender: tuple[float, float], invader: tuple[float, float]) -> None: ...
    def reset_polar(self, defender: tuple[float, float], invader: tuple[float, float]) -> None:
        """Each player at ``(radius, bearing)`` about the territory's centre."""
    def step(self, phi_d: float, phi_i: float) -> tuple[bool, bool, bool, float, float]: ...
    def observe(self) -> tuple[float, float, float, float]: ...
    def strategy_action(self, name: str) -> float: ...
    def value(self) -> float: ...
    @property
    def payoff(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def capture_radius(self) -> float: ...
    @property
    def territory(self) -> tuple[float, float]: ...

@final
class ChauffeurVecGame:
    """``num_envs`` homicidal-chauffeur games against one opponent (computed in Rust), per-game
    seeds and autoreset on the next step (``pe_sim::suite_vec``; ``docs/suite.md``)."""

    def __new__(
        cls,
        num_envs: int,
        role: str = "pursuer",
        opponent: str | None = None,
        config: dict[str, float] | None = None,
        start_distance: tuple[float, float] = ...,
        level: int | str | None = None,
    ) -> ChauffeurVecGame: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def role(self) -> str: ...
    @property
    def opponent(self) -> str: ...
    @property
    def config(self) -> dict[str, float]: ...
    def reset(
        self, seeds: Sequence[int | None] | None = None, mask: Sequence[bool] | None = None
    ) -> tuple[_F64, _F64]:
        """``(obs (N, 2), distance (N,))``."""
    def step(self, actions: ArrayLike) -> tuple[_F64, _F64, _Bool, _Bool, _F64, _Bool]:
        """``(obs, reward, terminated, truncated, distance, reset)``."""
    def observe(self) -> _F64: ...

@final
class TerritoryVecGame:
    """``num_envs`` games of guarding a territory against one opponent (computed in Rust),
    per-game seeds and autoreset on the next step (``pe_sim::suite_vec``; ``docs/suite.md``)."""

    def __new__(
        cls,
        num_envs: int,
        role: str = "defender",
        opponent: str | None = None,
        config: dict[str, float | tuple[float, float]] | None = None,
    ) -> TerritoryVecGame: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def role(self) -> str: ...
    @property
    def opponent(self) -> str: ...
    @property
    def capture_radius(self) -> float: ...
    @property
    def territory(self) -> tuple[float, float]: ...
    def reset(
        self, seeds: Sequence[int | None] | None = None, mask: Sequence[bool] | None = None
    ) -> tuple[_F64, _F64, _F64]:
        """``(obs (N, 4), payoff (N,), value (N,))``; value is NaN for games not reset."""
    def step(
        self, actions: ArrayLike
    ) -> tuple[_F64, _F64, _Bool, _Bool, _F64, _Bool, _F64 | None]:
        """``(obs, reward, terminated, truncated, payoff, reset, value)``; ``value`` is ``None``
        if no game was reset, else NaN for the games not reset."""
    def observe(self) -> _F64: ...
