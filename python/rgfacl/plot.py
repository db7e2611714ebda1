"""Figures: the paper's path plots (Figs. 4-9), learning curves across trials, the membership
functions of a :class:`rgfacl.Fis` before and after training, Baird's counterexample
(:func:`baird`), a slice of the game's value with played paths over it (:func:`value_slice`);
and :func:`animate`, a GIF or MP4 of one game.

matplotlib is optional (``pip install .[plot]``); it is imported when a function here is called.
Every function but :func:`animate` returns the matplotlib ``Figure`` (drawn into ``ax`` when one
is given); :func:`animate` needs only Pillow (which matplotlib depends on).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rgfacl import _core
from rgfacl._core import Fis

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

PURSUER_COLOUR = "tab:red"
"""The pursuer's colour in the path figures."""
EVADER_COLOUR = "tab:blue"
"""The evader's colour in the path figures."""

#: A played game: a result of :func:`rgfacl.play` (with its ``path``) or the path dict itself.
PathLike = Mapping[str, Any]
Paths = Union[PathLike, Sequence[PathLike], None]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise ImportError(
            "rgfacl.plot needs matplotlib, which is not installed: "
            "pip install 'rgfacl[plot]' (or pip install matplotlib)"
        ) from e
    return plt


def _axes(ax: Axes | None, **subplots: Any) -> tuple[Figure, Axes]:
    plt = _pyplot()
    if ax is None:
        fig, ax = plt.subplots(**subplots)
        return fig, ax
    return cast("Figure", ax.figure), ax


def _path_of(game: PathLike) -> Mapping[str, NDArray[np.float64]]:
    path = game.get("path", game)
    missing = {"x_p", "y_p", "x_e", "y_e"} - set(path)
    if missing:
        raise ValueError(
            "a path needs the arrays x_p, y_p, x_e, y_e (a result of rgfacl.play or its 'path'); "
            f"missing {sorted(missing)}"
        )
    return path


def _as_list(games: Paths) -> list[PathLike]:
    if games is None:
        return []
    if isinstance(games, Mapping):
        return [games]
    return list(games)


def paths(
    learned: Paths = None,
    classical: Paths = None,
    ax: Axes | None = None,
    title: str | None = None,
    stars: int = 12,
) -> Figure:
    """The paths of the pursuer (red) and the evader (blue) in the style of the paper's Figs. 4-9:
    ``learned`` games as solid lines with star markers (``stars`` per path), ``classical`` games
    dotted. Each argument is a result of :func:`rgfacl.play` (or its ``path`` dict) or a list of
    them. Starts are marked with circles, the end of each path with a cross."""
    fig, ax = _axes(ax, figsize=(6, 6))
    learned_l, classical_l = _as_list(learned), _as_list(classical)
    if not learned_l and not classical_l:
        raise ValueError("nothing to draw: give learned and/or classical paths")
    for games, style in ((classical_l, "classical"), (learned_l, "learned")):
        for i, game in enumerate(games):
            path = _path_of(game)
            for who, colour in (("p", PURSUER_COLOUR), ("e", EVADER_COLOUR)):
                x = np.asarray(path[f"x_{who}"], dtype=np.float64)
                y = np.asarray(path[f"y_{who}"], dtype=np.float64)
                name = "pursuer" if who == "p" else "evader"
                label = f"{name} ({style})" if i == 0 else None
                if style == "learned":
                    every = max(len(x) // max(stars, 1), 1)
                    ax.plot(x, y, "-", color=colour, marker="*", markevery=every, markersize=8, lw=1.2, label=label)
                else:
                    ax.plot(x, y, ":", color=colour, lw=1.6, label=label)
                ax.plot(x[:1], y[:1], "o", color=colour, markersize=5)
                ax.plot(x[-1:], y[-1:], "x", color=colour, markersize=7)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return fig


def value_slice(
    values: ArrayLike,
    xs: ArrayLike,
    ys: ArrayLike,
    games: Mapping[str, PathLike] | None = None,
    ax: Axes | None = None,
    title: str | None = None,
    levels: int = 12,
) -> Figure:
    """A slice of the game's value $V^*(x, y)$ (from :func:`rgfacl.game_value_slice`:
    shape ``(len(ys), len(xs))``, ``nan`` beyond the grid's domain) as filled contours in
    seconds, with played ``games`` drawn over it: a dict from a label to a result of
    :func:`rgfacl.play` (or its ``path``). Each game gets its own line style; the pursuer is
    red and the evader blue, as in :func:`paths`. ``levels`` is about the number of contour
    levels (matplotlib picks round values)."""
    v = np.asarray(values, dtype=np.float64)
    x = np.asarray(xs, dtype=np.float64)
    y = np.asarray(ys, dtype=np.float64)
    if v.ndim != 2 or v.shape != (len(y), len(x)):
        raise ValueError(f"values must have shape (len(ys), len(xs)) = ({len(y)}, {len(x)}), got {v.shape}")
    finite = v[np.isfinite(v)]
    if finite.size == 0:
        raise ValueError("values has no finite value to draw")
    if not isinstance(levels, int) or isinstance(levels, bool) or levels < 2:
        raise ValueError(f"levels must be a whole number >= 2, got {levels!r}")
    fig, ax = _axes(ax, figsize=(6.4, 5.6))
    shown = np.where(np.isfinite(v), v, np.nan)
    cs = ax.contourf(x, y, shown, levels=levels, vmin=0.0, cmap="viridis")
    ax.contour(x, y, shown, levels=cs.levels, colors="white", linewidths=0.3, alpha=0.5)
    fig.colorbar(cs, ax=ax, label="V* (s)")
    styles = ["-", "--", "-.", ":"]
    for i, (label, game) in enumerate((games or {}).items()):
        path = _path_of(game)
        style = styles[i % len(styles)]
        for who, colour in (("p", PURSUER_COLOUR), ("e", EVADER_COLOUR)):
            px = np.asarray(path[f"x_{who}"], dtype=np.float64)
            py = np.asarray(path[f"y_{who}"], dtype=np.float64)
            name = "pursuer" if who == "p" else "evader"
            ax.plot(px, py, style, color=colour, lw=1.6, label=f"{label}: {name}")
            ax.plot(px[-1:], py[-1:], "x", color=colour, markersize=7)
        ax.plot(np.asarray(path["x_e"])[:1], np.asarray(path["y_e"])[:1], "o", color=EVADER_COLOUR, markersize=5)
    ax.set_xlabel("evader x (m)")
    ax.set_ylabel("evader y (m)")
    ax.set_aspect("equal")
    if games:
        ax.legend(loc="lower right", fontsize="x-small")
    if title:
        ax.set_title(title)
    return fig


def learning_curves(
    curves: ArrayLike | Mapping[str, ArrayLike],
    ax: Axes | None = None,
    xlabel: str = "episode",
    ylabel: str = "capture time (s)",
    title: str | None = None,
) -> Figure:
    """Learning curves across trials: for an array of shape ``(trials, episodes)`` (or a mapping
    name -> such array, one curve each) the median over trials as a line and the interquartile
    range (25th-75th percentile) as a band. NaN entries (say, episodes without capture) are left
    out of the statistics; an episode that is NaN in every trial leaves a gap."""
    fig, ax = _axes(ax, figsize=(7, 4))
    items = curves.items() if isinstance(curves, Mapping) else [(None, curves)]
    for name, values in items:
        a = np.asarray(values, dtype=np.float64)
        if a.ndim == 1:
            a = a[None, :]
        if a.ndim != 2 or a.shape[1] == 0:
            raise ValueError(f"curves must have shape (trials, episodes), got {a.shape}")
        episodes = np.arange(1, a.shape[1] + 1)
        any_finite = np.asarray(np.isfinite(a).any(axis=0))
        safe = np.where(any_finite[None, :], a, 0.0)
        with np.errstate(all="ignore"):
            q25, med, q75 = np.nanpercentile(safe, [25, 50, 75], axis=0)
        med, q25, q75 = (np.where(any_finite, q, np.nan) for q in (med, q25, q75))
        (line,) = ax.plot(episodes, med, lw=1.5, label=None if name is None else f"{name} (median)")
        ax.fill_between(episodes, q25, q75, color=line.get_color(), alpha=0.25, lw=0,
                        label=None if name is None else f"{name} (interquartile)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if isinstance(curves, Mapping):
        ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return fig


def membership_functions(
    before: Fis,
    after: Fis | None = None,
    input_names: Sequence[str] | None = None,
    ranges: Sequence[tuple[float, float]] | None = None,
    points: int = 400,
) -> Figure:
    """The Gaussian MFs ``mu(x) = exp(-((x - m) / sigma)^2)`` (Eq. 12) of each input of ``before``
    and, beside them, of ``after`` (the same FIS after training): one row per input, one column
    per FIS. ``ranges`` fixes the x range of each input (default: every mean +- 3 sigma of both
    FIS); ``input_names`` labels the rows (default: delta (rad), delta-dot (rad/s) for two inputs)."""
    plt = _pyplot()
    systems = [("before", before)] + ([("after", after)] if after is not None else [])
    n, h = before.n_inputs, before.n_mfs
    if after is not None and (after.n_inputs, after.n_mfs) != (n, h):
        raise ValueError(
            f"before and after must have the same shape, got ({n}, {h}) and "
            f"({after.n_inputs}, {after.n_mfs})"
        )
    if input_names is None:
        input_names = [r"$\delta$ (rad)", r"$\dot\delta$ (rad/s)"] if n == 2 else [f"s{i + 1}" for i in range(n)]
    if len(input_names) != n:
        raise ValueError(f"input_names has {len(input_names)} names, the FIS has {n} inputs")
    if ranges is not None and len(ranges) != n:
        raise ValueError(f"ranges has {len(ranges)} entries, the FIS has {n} inputs")
    fig, axes = plt.subplots(n, len(systems), figsize=(4.5 * len(systems), 2.6 * n), squeeze=False,
                             sharex="row")
    for i in range(n):
        if ranges is not None:
            lo, hi = (float(v) for v in ranges[i])
        else:
            m = np.concatenate([f.means[i] for _, f in systems])
            s = np.concatenate([f.sigmas[i] for _, f in systems])
            lo, hi = float((m - 3 * s).min()), float((m + 3 * s).max())
        x = np.linspace(lo, hi, points)
        for c, (label, fis) in enumerate(systems):
            ax = axes[i, c]
            for a, (m_a, s_a) in enumerate(zip(fis.means[i], fis.sigmas[i])):
                ax.plot(x, np.exp(-(((x - m_a) / s_a) ** 2)), lw=1.5, label=f"mf{a}")
            ax.set_ylim(-0.02, 1.05)
            ax.set_xlabel(input_names[i])
            ax.grid(True, alpha=0.3)
            if i == 0:
                ax.set_title(label)
            if c == 0:
                ax.set_ylabel(r"$\mu$")
    axes[0, -1].legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    return fig


BAIRD_COLOURS = {"direct": "tab:red", "residual": "tab:blue"}
"""Colours of the two critic updates in :func:`baird`."""


def baird(
    result: Mapping[str, Any],
    ax: Axes | None = None,
    logx: bool = False,
    title: str | None = None,
) -> Figure:
    """A result of :func:`rgfacl.baird` against sweeps on a log scale: for the direct (red) and
    the residual gradient (blue) update, the weight norm ``|w|`` (solid) and the RMS value error
    (dashed; the true values are all zero). A run whose weights overflowed ends with a cross.
    ``logx`` puts the sweeps on a log scale too (sweep 0 is then left out)."""
    missing = {"direct", "residual"} - set(result)
    if missing:
        raise ValueError(f"result must be a result of rgfacl.baird; missing {sorted(missing)}")
    fig, ax = _axes(ax, figsize=(7, 4))
    for kind in ("direct", "residual"):
        run = result[kind]
        sweep = np.asarray(run["sweep"], dtype=np.float64)
        keep = sweep > 0 if logx else np.ones(sweep.shape, dtype=bool)
        colour = BAIRD_COLOURS[kind]
        for key, style, label in (("weight_norm", "-", "|w|"), ("value_rms", "--", "rms value error")):
            y = np.asarray(run[key], dtype=np.float64)
            y = np.where(y > 0, y, np.nan)
            ax.plot(sweep[keep], y[keep], style, color=colour, lw=1.5, label=f"{kind}: {label}")
            if run["overflowed_at"] is not None and keep.any():
                ax.plot(sweep[keep][-1], y[keep][-1], "x", color=colour, ms=8)
    ax.set_yscale("log")
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel("sweep")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return fig


def _rows_of(rows: Any) -> list[Mapping[str, Any]]:
    """Rows as a list of mappings: a list of dicts (:func:`rgfacl.sweep`), or a pandas
    ``DataFrame`` of them."""
    if hasattr(rows, "to_dict") and not isinstance(rows, Mapping):
        return list(rows.to_dict("records"))
    if isinstance(rows, Mapping) or not isinstance(rows, Sequence):
        raise TypeError("rows must be a list of row dicts (rgfacl.sweep) or a pandas DataFrame")
    return list(rows)


def _axis_values(values: list[Any]) -> list[Any]:
    uniq: list[Any] = []
    for v in values:
        if v not in uniq:
            uniq.append(v)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in uniq):
        uniq.sort()
    return uniq


def heatmap(
    rows: Any,
    x: str,
    y: str,
    metric: str = "capture_rate",
    *,
    algorithm: str | None = "rgfacl",
    starts: str | None = "validation",
    ax: Axes | None = None,
    annotate: bool = True,
    cmap: str = "viridis",
) -> Figure:
    """A heatmap of ``metric`` over two grid axes of a sweep's rows (:func:`rgfacl.sweep`, or
    ``rows.json`` read back), for one ``algorithm`` and one start set (``"evaluation"`` or
    ``"validation"``; ``None`` keeps every row). Each (x, y) cell must hold one row: filter rows
    that vary along other axes first. Empty metric values (no capture) are blank cells."""
    kept = _rows_of(rows)
    if not kept:
        raise ValueError("rows is empty")
    for name, key in (("x", x), ("y", y), ("metric", metric)):
        if key not in kept[0]:
            raise ValueError(f"{name}: the rows have no column {key!r}; columns: {sorted(kept[0])}")
    if algorithm is not None:
        kept = [r for r in kept if r.get("algorithm") == algorithm]
    if starts is not None:
        kept = [r for r in kept if r.get("starts") == starts]
    if not kept:
        raise ValueError(f"no rows with algorithm={algorithm!r} and starts={starts!r}")
    xs = _axis_values([r[x] for r in kept])
    ys = _axis_values([r[y] for r in kept])
    grid = np.full((len(ys), len(xs)), np.nan)
    filled = np.zeros_like(grid, dtype=bool)
    for r in kept:
        i, j = ys.index(r[y]), xs.index(r[x])
        if filled[i, j]:
            raise ValueError(
                f"several rows for {x}={r[x]!r}, {y}={r[y]!r}: the rows vary along another axis; "
                "keep one value of it first"
            )
        filled[i, j] = True
        v = r[metric]
        grid[i, j] = np.nan if v is None else float(v)
    fig, ax = _axes(ax, figsize=(1.2 * len(xs) + 2.5, 0.8 * len(ys) + 1.8))
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap=cmap)
    ax.set_xticks(range(len(xs)), [str(v) for v in xs])
    ax.set_yticks(range(len(ys)), [str(v) for v in ys])
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    title = metric if algorithm is None else f"{algorithm}: {metric}"
    ax.set_title(title if starts is None else f"{title} ({starts} starts)")
    fig.colorbar(im, ax=ax)
    if annotate:
        for i in range(len(ys)):
            for j in range(len(xs)):
                if not np.isnan(grid[i, j]):
                    ax.text(j, i, f"{grid[i, j]:.3g}", ha="center", va="center", color="w")
    return fig


# -- animation -------------------------------------------------------------------------------

ANIMATION_COLUMNS = ("t", "x_p", "y_p", "theta_p", "x_e", "y_e", "theta_e")
"""The arrays :func:`animate` reads from a path: time (s), both poses (m, m, rad)."""
ANIMATION_FORMATS = (".gif", ".mp4")
"""The file suffixes :func:`animate` writes: a GIF (Pillow) or an MP4 (ffmpeg)."""


def animation_frames(n_samples: int, every: int = 1) -> list[int]:
    """The samples of a path :func:`animate` draws, one frame each: every ``every``-th sample
    from the start, and always the last one. A game of ``steps`` steps has ``steps + 1``
    samples, so it gives ``1 + ceil(steps / every)`` frames (``steps + 1`` for ``every = 1``)."""
    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ValueError(f"every must be a whole number >= 1, got {every!r}")
    if n_samples < 1:
        raise ValueError(f"a path needs at least one sample, got {n_samples}")
    frames = list(range(0, n_samples, int(every)))
    if frames[-1] != n_samples - 1:
        frames.append(n_samples - 1)
    return frames


def _ffmpeg() -> str | None:
    import shutil

    exe = shutil.which("ffmpeg")
    if exe is not None:
        return exe
    try:  # the ffmpeg binary that moviepy / imageio use, if installed
        import imageio_ffmpeg
    except ImportError:
        return None
    try:
        return str(imageio_ffmpeg.get_ffmpeg_exe())
    except RuntimeError:
        return None


def _animation_arrays(game: PathLike) -> dict[str, NDArray[np.float64]]:
    if not isinstance(game, Mapping):
        raise ValueError(
            f"animate needs a played game (a result of rgfacl.play or its 'path'), got {type(game).__name__}"
        )
    path = game.get("path", game)
    if not isinstance(path, Mapping):
        raise ValueError("the game's 'path' must be a dict of arrays (a result of rgfacl.play)")
    missing = [c for c in ANIMATION_COLUMNS if c not in path]
    if missing:
        raise ValueError(
            f"a path to animate needs the arrays {', '.join(ANIMATION_COLUMNS)} "
            f"(a result of rgfacl.play or its 'path'); missing {missing}"
        )
    arrays: dict[str, NDArray[np.float64]] = {}
    for c in ANIMATION_COLUMNS:
        try:
            a = np.asarray(path[c], dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise ValueError(f"path[{c!r}] must be an array of numbers") from None
        if not np.isfinite(a).all():
            raise ValueError(f"path[{c!r}] holds a value that is not finite")
        arrays[c] = a
    lengths = {len(a) for a in arrays.values()}
    if len(lengths) != 1 or 0 in lengths:
        raise ValueError(
            "the path's arrays must be non-empty and of one length, got lengths "
            + ", ".join(f"{c}: {len(a)}" for c, a in arrays.items())
        )
    return arrays


def _positive(name: str, value: Any, default: float | None = None) -> float:
    if value is None and default is not None:
        return default
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number > 0, got {value!r}") from None
    if isinstance(value, bool) or not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return v


def animate(
    game: PathLike,
    out: str | os.PathLike[str] = "game.gif",
    *,
    every: int = 1,
    fps: float | None = None,
    size: int = 400,
    capture_radius: float | None = None,
    title: str | None = None,
) -> Path:
    """Write an animation of one played or evaluated game to ``out``: a GIF (through Pillow,
    which matplotlib brings) or, for an ``.mp4`` name, an MP4 (H.264 through ``ffmpeg`` on the
    PATH, or the one of the ``imageio-ffmpeg`` package; a ``ValueError`` says so when neither
    is there). Returns the path written.

    Each frame shows both trails so far, both cars with their headings (a tick in the direction
    of travel) and the capture circle (radius ``capture_radius``, default the paper's 0.1 m)
    around the pursuer, to scale unless it would be under 9 px (then drawn at 9 px and the
    legend says so); above the arena, the time, the distance and a legend. The view is fixed and
    fits the whole game.

    Parameters
    ----------
    game:
        A result of :func:`rgfacl.play` (with its ``path``), its ``path`` dict, or a path read
        from a CSV by :func:`rgfacl.figures.read_path` (``rgfacl play/eval --path``, a run
        folder's ``learned_path_trial<NN>.csv``): arrays ``t, x_p, y_p, theta_p, x_e, y_e,
        theta_e``.
    out:
        The file to write; its suffix, ``.gif`` or ``.mp4``, picks the format.
    every:
        Draw every ``every``-th sample (and always the last): the animation has
        ``len(animation_frames(samples, every))`` = ``1 + ceil(steps / every)`` frames
        (:func:`animation_frames`).
    fps:
        Frames per second; default real time, ``1 / (every * dt)`` with ``dt`` the path's time
        step (20 frames/s for the paper's T = 0.05 s and ``every = 1``).
    size:
        The arena's width and height in pixels, an even number from 64 to 2000; the frames are
        that wide and a text band (title, time, distance, legend) taller.
    capture_radius:
        The radius of the capture circle in m (default :attr:`rgfacl.GameConfig.capture_radius` of
        the paper's game, 0.1 m).
    title:
        A line of text drawn at the top of every frame.
    """
    try:
        target = Path(os.fspath(out))
    except TypeError:
        raise ValueError(f"out must be a file name ending in .gif or .mp4, got {out!r}") from None
    suffix = target.suffix.lower()
    if suffix not in ANIMATION_FORMATS:
        raise ValueError(f"out must end in .gif or .mp4, got {str(target)!r}")
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or not 64 <= size <= 2000 or size % 2:
        raise ValueError(f"size must be an even whole number of pixels from 64 to 2000, got {size!r}")
    if title is not None and not isinstance(title, str):
        raise ValueError(f"title must be a str, got {type(title).__name__}")
    arrays = _animation_arrays(game)
    frames = animation_frames(len(arrays["t"]), every)
    t = arrays["t"]
    steps = np.diff(t)
    if len(t) > 1 and not (steps > 0).all():
        raise ValueError("the path's times t must increase")
    dt = float(np.median(steps)) if len(t) > 1 else 0.05
    rate = _positive("fps", fps, default=1.0 / (every * dt))
    radius = _positive(
        "capture_radius", capture_radius, default=_core.GameConfig().capture_radius
    )
    ffmpeg = _ffmpeg() if suffix == ".mp4" else None
    if suffix == ".mp4" and ffmpeg is None:
        raise ValueError(
            "writing an .mp4 needs ffmpeg, which is neither on the PATH nor installed as the "
            "imageio-ffmpeg package; write a .gif instead (Pillow) or pip install imageio-ffmpeg"
        )
    if not target.parent.is_dir():
        raise ValueError(f"cannot write {str(target)!r}: {str(target.parent)!r} is not a folder")
    try:
        import PIL  # noqa: F401
    except ImportError as e:
        raise ImportError(
            "rgfacl.plot.animate needs Pillow, which is not installed: pip install pillow "
            "(or pip install 'rgfacl[plot]')"
        ) from e
    images = list(_animation_images(arrays, frames, int(size), radius, title))
    if suffix == ".gif":
        _write_gif(images, target, rate)
    else:
        _write_mp4(images, target, rate, str(ffmpeg))
    return target


def _animation_images(
    arrays: Mapping[str, NDArray[np.float64]],
    frames: Sequence[int],
    size: int,
    capture_radius: float,
    title: str | None,
) -> Any:
    from PIL import Image, ImageDraw, ImageFont

    from rgfacl.envs import _common

    xy_p = np.stack([arrays["x_p"], arrays["y_p"]], axis=-1)
    xy_e = np.stack([arrays["x_e"], arrays["y_e"]], axis=-1)
    view = _common.fit_view(np.concatenate([xy_p, xy_e]))
    font_size = max(size // 30, 10)
    try:
        font: Any = ImageFont.load_default(size=font_size)
    except TypeError:  # Pillow < 10.1: a fixed bitmap font
        font = ImageFont.load_default()
    trail_p = [(float(x), float(y)) for x, y in xy_p]
    trail_e = [(float(x), float(y)) for x, y in xy_e]
    pad = max(size // 80, 3)
    lines = 3 if title else 2
    band = lines * (font_size + pad) + pad
    band += band % 2  # even frame heights, which H.264 needs
    scale = size / (2 * view[2])  # pixels per metre
    ring = capture_radius * scale
    ring_min = 9.0  # the car discs are 5 px: a smaller circle would hide under them
    ring_note = "" if ring >= ring_min else " (enlarged)"
    for i in frames:
        pose_p = (float(xy_p[i, 0]), float(xy_p[i, 1]), float(arrays["theta_p"][i]))
        pose_e = (float(xy_e[i, 0]), float(xy_e[i, 1]), float(arrays["theta_e"][i]))
        rgb = _common.render_frame(
            trail_p[: i + 1], trail_e[: i + 1], pose_p, pose_e, capture_radius, size=size, view=view
        )
        img = Image.new("RGB", (size, size + band), (255, 255, 255))
        img.paste(Image.fromarray(rgb), (0, band))
        draw = ImageDraw.Draw(img)
        # The capture circle around the pursuer (to scale unless too small to see).
        col = (pose_p[0] - view[0] + view[2]) * scale
        row = band + (view[1] + view[2] - pose_p[1]) * scale
        r = max(ring, ring_min)
        draw.ellipse((col - r, row - r, col + r, row + r), outline=_common.PURSUER_RGB, width=1)
        draw.line((0, band - 1, size, band - 1), fill=_common.AXIS_RGB)
        d = float(np.hypot(*(xy_e[i] - xy_p[i])))
        y = pad
        if title:
            draw.text((pad, y), title, fill=(0, 0, 0), font=font)
            y += font_size + pad
        status = "   captured" if d < capture_radius else ""
        draw.text((pad, y), f"t = {arrays['t'][i]:.2f} s   distance {d:.2f} m{status}", fill=(0, 0, 0), font=font)
        y += font_size + pad
        x = pad
        for text, colour in (("pursuer", _common.PURSUER_RGB), ("evader", _common.EVADER_RGB),
                             (f"ring: capture radius {capture_radius:g} m{ring_note}", (0, 0, 0))):
            draw.text((x, y), text, fill=colour, font=font)
            x += int(draw.textlength(text, font=font)) + font_size
        yield img


def _write_gif(images: list[Any], target: Path, fps: float) -> None:
    from PIL import Image

    duration = max(int(round(1000.0 / fps)), 10)  # GIF delays are in 10 ms steps
    durations = [duration] * len(images)
    durations[-1] = max(duration, 1500)  # hold the end before the loop restarts
    # One palette for every frame, from the last one (it holds every colour drawn): a third of
    # the size of per-frame palettes. Each frame shows a new time, so no two are equal and
    # Pillow keeps every one.
    palette = images[-1].quantize(colors=32, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    frames = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    frames[0].save(target, save_all=True, append_images=frames[1:], duration=durations, loop=0)


def _write_mp4(images: list[Any], target: Path, fps: float, ffmpeg: str) -> None:
    import subprocess

    w, h = images[0].size
    cmd = [
        ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
        "-s", f"{w}x{h}", "-r", f"{fps:.6g}", "-i", "-",
        "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", str(target),
    ]
    data = b"".join(img.convert("RGB").tobytes() for img in images)
    proc = subprocess.run(cmd, input=data, capture_output=True)
    if proc.returncode != 0:
        raise OSError(f"ffmpeg failed writing {target}: {proc.stderr.decode(errors='replace').strip()}")
