"""rgfacl.plot.animate and `python -m rgfacl.figures DIR --animate`: the files are opened and
their frames counted against the game's steps; the env's rgb_array frames through
gymnasium.wrappers.RecordVideo; bad input is a ValueError (an `error:` line and exit 2 on the
command line)."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import rgfacl
from reference import write_path
from rgfacl import figures, plot

Image = pytest.importorskip("PIL.Image")


@pytest.fixture(scope="module")
def game() -> dict:
    # 60 steps of game 2 from a near start: short enough to animate quickly.
    return rgfacl.play(game=2, evader_start=(-3.0, 2.0), steps=60)


def gif_frames(path: Path) -> tuple[int, list[int]]:
    with Image.open(path) as im:
        assert im.format == "GIF"
        durations = []
        for k in range(im.n_frames):
            im.seek(k)
            durations.append(int(im.info["duration"]))
        return im.n_frames, durations


def test_animation_frames_rule() -> None:
    assert plot.animation_frames(61) == list(range(61))
    assert plot.animation_frames(61, 7) == [0, 7, 14, 21, 28, 35, 42, 49, 56, 60]
    assert plot.animation_frames(61, 6)[-2:] == [54, 60]
    assert plot.animation_frames(1, 5) == [0]
    for steps in range(0, 40):
        for every in range(1, 12):
            assert len(plot.animation_frames(steps + 1, every)) == 1 + math.ceil(steps / every)


def test_gif_has_a_frame_per_step(game: dict, tmp_path: Path) -> None:
    steps = game["steps"]
    assert steps == len(game["path"]["t"]) - 1 == 60
    out = plot.animate(game, tmp_path / "game.gif")
    assert out == tmp_path / "game.gif"
    n, durations = gif_frames(out)
    assert n == steps + 1
    assert durations[:-1] == [50] * steps  # real time: T = 0.05 s a frame
    assert durations[-1] >= 1000  # the end is held
    with Image.open(out) as im:
        assert im.size[0] == 400 and 400 < im.size[1] < 480


def test_gif_subsampled(game: dict, tmp_path: Path) -> None:
    out = plot.animate(game["path"], tmp_path / "every7.gif", every=7, fps=10, size=200, title="game 2")
    n, durations = gif_frames(out)
    assert n == 1 + math.ceil(game["steps"] / 7) == 10
    assert durations[0] == 100
    with Image.open(out) as im:
        assert im.size[0] == 200 and 200 < im.size[1] < 260
        im.seek(n - 1)
        last = np.asarray(im.convert("RGB"))
    # The last frame shows both cars: pursuer red and evader blue pixels are present.
    assert ((last == (214, 39, 40)).all(axis=-1)).any()
    assert ((last == (31, 119, 180)).all(axis=-1)).any()


def test_mp4_frames(game: dict, tmp_path: Path) -> None:
    ffmpeg = plot._ffmpeg()
    if ffmpeg is None:
        with pytest.raises(ValueError, match="needs ffmpeg"):
            plot.animate(game, tmp_path / "game.mp4")
        pytest.skip("no ffmpeg: checked the error instead")
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = plot.animate(game, tmp_path / "game.mp4", every=2)
    frames, _secs = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert frames == 1 + math.ceil(game["steps"] / 2)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"out": "game.avi"}, "must end in .gif or .mp4"),
        ({"out": 3}, "out must be a file name"),
        ({"every": 0}, "every must be a whole number"),
        ({"every": 1.5}, "every must be a whole number"),
        ({"fps": 0}, "fps must be a finite number > 0"),
        ({"fps": "fast"}, "fps must be a number"),
        ({"size": 401}, "size must be an even"),
        ({"size": 10}, "size must be an even"),
        ({"capture_radius": -1}, "capture_radius"),
        ({"title": 5}, "title must be a str"),
        ({"out": "no/such/folder/game.gif"}, "is not a folder"),
    ],
)
def test_animate_rejects_bad_arguments(game: dict, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                       kwargs: dict, match: str) -> None:
    monkeypatch.chdir(tmp_path)
    kwargs = {"out": "game.gif", **kwargs}
    with pytest.raises(ValueError, match=match):
        plot.animate(game, **kwargs)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        ([1, 2], "needs a played game"),
        ({"t": [0.0, 0.05]}, "missing"),
        ({"path": 3}, "must be a dict"),
        ({c: [] for c in plot.ANIMATION_COLUMNS}, "non-empty"),
        ({**{c: [0.0, 1.0] for c in plot.ANIMATION_COLUMNS}, "x_p": [0.0]}, "of one length"),
        ({**{c: [0.0, 1.0] for c in plot.ANIMATION_COLUMNS}, "x_e": [0.0, float("nan")]}, "not finite"),
        ({**{c: [0.0, 1.0] for c in plot.ANIMATION_COLUMNS}, "t": [1.0, 0.0]}, "must increase"),
    ],
)
def test_animate_rejects_bad_games(bad: object, match: str, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=match):
        plot.animate(bad, tmp_path / "x.gif")  # type: ignore[arg-type]


def test_record_video_of_the_env(tmp_path: Path) -> None:
    pytest.importorskip("moviepy")
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    env = gym.make(rgfacl.ENV_ID, game=2, max_steps=40, render_mode="rgb_array")
    env = gym.wrappers.RecordVideo(env, str(tmp_path / "videos"), episode_trigger=lambda e: True, disable_logger=True)
    env.reset(seed=3, options={"evader_start": (-6.0, 4.0)})
    steps, done = 0, False
    while not done:
        _, _, terminated, truncated, _ = env.step(np.array([0.1]))
        steps += 1
        done = terminated or truncated
    env.close()
    assert steps == 40
    videos = sorted((tmp_path / "videos").glob("*.mp4"))
    assert len(videos) == 1
    frames, secs = imageio_ffmpeg.count_frames_and_secs(str(videos[0]))
    assert frames == steps + 1  # the reset frame and one a step, at render_fps = 20
    assert secs == pytest.approx((steps + 1) / 20, abs=0.06)


def test_figures_animate(game: dict, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write_path(tmp_path / "eval_path.csv", game)
    (tmp_path / "notes.csv").write_text("a,b\n1,2\n")  # not a path: left alone
    assert figures.main([str(tmp_path), "--animate", "--every", "4"]) == 0
    out = capsys.readouterr().out
    n, _ = gif_frames(tmp_path / "eval_path.gif")
    assert n == 1 + math.ceil(game["steps"] / 4) == 16
    assert f"drew {tmp_path / 'eval_path.gif'}: animation of eval_path.csv: 16 frames" in out
    assert not (tmp_path / "notes.gif").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--every", "2"], "error: --every only go with --animate"),
        (["--animate", "--every", "0"], "error: --every must be a whole number >= 1, got '0'"),
        (["--animate", "--every", "x"], "error: --every must be a whole number >= 1, got 'x'"),
        (["--animate", "--fps", "-3"], "error: --fps must be a number > 0, got '-3'"),
        (["--animate", "--format", "avi"], "error: --format must be gif or mp4, got 'avi'"),
    ],
)
def test_figures_animate_errors(game: dict, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                args: list[str], message: str) -> None:
    write_path(tmp_path / "eval_path.csv", game)
    assert figures.main([str(tmp_path), *args]) == 2
    err = capsys.readouterr().err
    assert err.strip() == message
    assert not (tmp_path / "eval_path.gif").exists()


def test_figures_animate_empty_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert figures.main([str(tmp_path), "--animate"]) == 2
    assert capsys.readouterr().err.strip() == f"error: no figure, table or path data under {tmp_path}"
