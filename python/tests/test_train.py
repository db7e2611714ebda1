"""rgfacl.train, rgfacl.reproduce and rgfacl.load_checkpoint: the binary's JSON and files for the
same arguments (when the binary is built), determinism bit for bit, trained controllers that
replay their evaluation games, figure paths, run configurations, argument checking.

Runs are kept small (a few episodes of a few hundred steps) so the whole file takes seconds."""

from __future__ import annotations

import csv
import json
import math
import os
import pickle
import re
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import rgfacl

ROOT = Path(__file__).resolve().parents[2]
CURVE_KEYS = {"capture_time", "return", "mean_abs_td", "steps", "captured"}
PATH_KEYS = {"t", "x_p", "y_p", "theta_p", "x_e", "y_e", "theta_e", "d"}
CONTROLLER_KEYS = {"algorithm", "game", "trial", "seed", "episodes", "steps", "actor", "critic",
                   "evader_actor", "evader_critic"}
#: Keys a run adds to the binary's JSON.
EXTRA_KEYS = {"text", "curves", "trial_rows", "controllers"}
FIGURE_EXTRA_KEYS = EXTRA_KEYS | {"learned_paths", "classical_path"}
CONFIG = "[learner]\ngamma = 0.9\n\n[starts]\nmin_distance = 4.0\nmax_distance = 9.0\n"


def binary() -> Path:
    """The rgfacl binary (RGFACL_BIN, else target/release, else target/debug), or skip."""
    candidates = [os.environ.get("RGFACL_BIN")] + [
        str(ROOT / "target" / p / "rgfacl") for p in ("release", "debug")
    ]
    for c in candidates:
        if c and Path(c).is_file():
            return Path(c)
    pytest.skip("the rgfacl binary is not built (cargo build --release -p rgfacl-cli)")


def run_binary(*args: str) -> dict[str, Any]:
    out = subprocess.run([str(binary()), *args, "--json", "--quiet"], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    result: dict[str, Any] = json.loads(out.stdout)
    return result


def same_bits(a: Any, b: Any) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def small_train(**kw: Any) -> dict[str, Any]:
    args: dict[str, Any] = dict(algo="rgfacl", game=1, episodes=4, steps=300, trials=3, seed=3)
    args.update(kw)
    return rgfacl.train(**args)


# --- against the binary ------------------------------------------------------------------------


def test_the_defaults_are_the_binarys(tmp_path: Path) -> None:
    """`rgfacl play`, `train` and `reproduce` with only their required arguments, and the Python
    functions with the same: the defaults exist once (the library's requests), so the JSON is
    equal key for key and value for value."""
    play = rgfacl.play()
    del play["path"]
    assert json.loads(json.dumps(play)) == run_binary("play")
    train = rgfacl.train()
    assert {k: v for k, v in train.items() if k not in EXTRA_KEYS} == run_binary("train", "--out", str(tmp_path / "train"))
    table = rgfacl.reproduce(table=2)
    assert {k: v for k, v in table.items() if k not in EXTRA_KEYS} == run_binary(
        "reproduce", "--table", "2", "--out", str(tmp_path / "table2"))
    assert (play["game"], play["evader"], play["evader_start"]) == (1, "simple", [-10.0, -10.0])
    assert (train["game"], train["episodes"], train["steps"], train["trials"], train["seed"]) == (
        2, 200, 3000, 20, 1)



def test_train_equals_the_binary_json_and_files(tmp_path: Path) -> None:
    config = tmp_path / "run.toml"
    config.write_text(CONFIG)
    args = ["train", "--algo", "qlfis", "--game", "2", "--episodes", "3", "--steps", "400",
            "--trials", "3", "--seed", "7", "--config", str(config), "--eval-start=-5,9",
            "--eval-start=3.5,-4", "--out", str(tmp_path / "binary")]
    expected = run_binary(*args)
    got = rgfacl.train(algo="qlfis", game=2, episodes=3, steps=400, trials=3, seed=7,
                       config=config, eval_starts=[(-5, 9), (3.5, -4)], out=tmp_path / "python")
    assert set(got) == set(expected) | EXTRA_KEYS
    assert {k: got[k] for k in expected} == expected
    assert "table" not in got and [r["start"] for r in got["rows"]] == [[-5.0, 9.0], [3.5, -4.0]]
    # The run folder is the binary's, byte for byte (config.toml's rerun line included).
    b, p = tmp_path / "binary", tmp_path / "python"
    files = sorted(str(f.relative_to(b)) for f in b.rglob("*") if f.is_file())
    assert files == sorted(str(f.relative_to(p)) for f in p.rglob("*") if f.is_file())
    assert "controllers/qlfis_trial02.json" in files and "config.toml" in files
    for f in files:
        assert (b / f).read_bytes() == (p / f).read_bytes(), f
    # curves.csv and trials.csv hold exactly the arrays and the trial rows.
    c = got["curves"]["qlfis"]
    for row in read_csv(b / "curves.csv"):
        k, e = int(row["trial"]), int(row["episode"])
        assert c["captured"][k, e] == (row["captured"] == "true")
        assert c["steps"][k, e] == int(row["steps"])
        assert c["return"][k, e] == float(row["return"])
        assert c["mean_abs_td"][k, e] == float(row["mean_abs_td"])
        t = c["capture_time"][k, e]
        assert (math.isnan(t) and row["capture_time"] == "") or t == float(row["capture_time"])
    trials = read_csv(b / "trials.csv")
    assert len(trials) == len(got["trial_rows"]) == 6
    for row, mine in zip(trials, got["trial_rows"]):
        assert float(row["min_distance"]) == mine["min_distance"]
        assert (int(row["trial"]), float(row["start_x"])) == (mine["trial"], mine["start_x"])


def test_reproduce_table_equals_the_binary_json(tmp_path: Path) -> None:
    expected = run_binary("reproduce", "--table", "2", "--trials", "2", "--seed", "5",
                          "--episodes", "2", "--steps", "150", "--out", str(tmp_path / "t2"))
    got = rgfacl.reproduce(table=2, trials=2, seed=5, _episodes=2, _steps=150)
    assert set(got) == set(expected) | EXTRA_KEYS
    assert {k: got[k] for k in expected} == expected
    assert got["table"] == 2 and got["rows"][0]["paper"] == {"capture_time": 10.7, "capture_rate": 1.0}
    assert list(got["curves"]) == ["rgfacl", "qlfis", "facl"]
    assert [c["algorithm"] for c in got["controllers"]] == ["rgfacl"] * 2 + ["qlfis"] * 2 + ["facl"] * 2
    assert got["text"].startswith("Table 2: game 1")


def test_reproduce_figure_equals_the_binary_json_and_paths(tmp_path: Path) -> None:
    out = tmp_path / "fig"
    expected = run_binary("reproduce", "--figure", "5", "--trials", "2", "--episodes", "2",
                          "--steps", "250", "--out", str(out))
    got = rgfacl.reproduce(figure=5, trials=2, _episodes=2, _steps=250)
    assert set(got) == set(expected) | FIGURE_EXTRA_KEYS
    assert {k: got[k] for k in expected} == expected
    for k, path in enumerate(got["learned_paths"]):
        rows = read_csv(out / f"learned_path_trial{k:02}.csv")
        assert set(path) == PATH_KEYS and set(rows[0]) == PATH_KEYS
        for key in PATH_KEYS:
            assert same_bits(path[key], np.array([float(r[key]) for r in rows]))
    rows = read_csv(out / "classical_path.csv")
    assert same_bits(got["classical_path"]["d"], np.array([float(r["d"]) for r in rows]))


# --- determinism -------------------------------------------------------------------------------


def test_same_seed_gives_identical_results_bit_for_bit() -> None:
    a, b = small_train(game=3), small_train(game=3)
    assert a["rows"] == b["rows"] and a["trial_rows"] == b["trial_rows"]
    for key in CURVE_KEYS:
        assert same_bits(a["curves"]["rgfacl"][key], b["curves"]["rgfacl"][key])
    for ca, cb in zip(a["controllers"], b["controllers"]):
        for who in ("actor", "critic", "evader_actor", "evader_critic"):
            assert same_bits(ca[who].params, cb[who].params)
    c = small_train(game=3, seed=4)
    assert not same_bits(a["curves"]["rgfacl"]["return"], c["curves"]["rgfacl"]["return"])


def test_trial_k_does_not_depend_on_the_number_of_trials() -> None:
    three, one = small_train(trials=3), small_train(trials=1)
    for key in CURVE_KEYS:
        assert same_bits(three["curves"]["rgfacl"][key][:1], one["curves"]["rgfacl"][key])


# --- what comes back ---------------------------------------------------------------------------


def test_curves_are_trials_by_episodes_arrays() -> None:
    r = small_train(game=2, episodes=5, trials=2)
    c = r["curves"]["rgfacl"]
    assert set(r["curves"]) == {"rgfacl"} and set(c) == CURVE_KEYS
    assert all(v.shape == (2, 5) for v in c.values())
    assert [c[k].dtype for k in ("capture_time", "return", "steps", "captured")] == [
        np.float64, np.float64, np.int64, np.bool_]
    assert np.array_equal(np.isnan(c["capture_time"]), ~c["captured"])
    assert (c["steps"] >= 1).all() and (c["steps"] <= 300).all()
    assert np.array_equal(c["steps"] == 300, ~c["captured"])


def test_controllers_are_fis_that_replay_their_evaluation_games() -> None:
    for game in (1, 3):
        r = small_train(game=game, episodes=6, steps=400, trials=2)
        assert len(r["controllers"]) == 2
        for ctl, k in zip(r["controllers"], range(2)):
            assert set(ctl) == CONTROLLER_KEYS
            assert (ctl["algorithm"], ctl["game"], ctl["trial"], ctl["seed"]) == ("rgfacl", game, k, 3)
            assert isinstance(ctl["actor"], rgfacl.Fis) and isinstance(ctl["critic"], rgfacl.Fis)
            assert math.isfinite(ctl["actor"].evaluate([0.3, -0.5]))
            assert ctl["critic"].evaluate(np.zeros((4, 2))).shape == (4,)
            assert (ctl["evader_actor"] is None) == (game != 3)
            for row in (t for t in r["trial_rows"] if t["trial"] == k):
                evader = ctl["evader_actor"] if game == 3 else None
                played = rgfacl.play(game, pursuer=ctl["actor"], evader=evader,
                                     evader_start=(row["start_x"], row["start_y"]), steps=400)
                assert played["capture_time"] == row["capture_time"]
                assert played["min_distance"] == row["min_distance"]


def test_load_checkpoint_reads_the_controllers_back_exactly(tmp_path: Path) -> None:
    r = small_train(game=3, trials=2, out=tmp_path)
    files = sorted((tmp_path / "controllers").glob("*.json"))
    assert [f.name for f in files] == ["rgfacl_trial00.json", "rgfacl_trial01.json"]
    for f, ctl in zip(files, r["controllers"]):
        back = rgfacl.load_checkpoint(f)
        assert set(back) == CONTROLLER_KEYS
        assert back == ctl  # Fis compare equal field by field
        assert same_bits(back["evader_critic"].params, ctl["evader_critic"].params)
    with pytest.raises(FileNotFoundError, match="cannot read"):
        rgfacl.load_checkpoint(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text('{"algorithm": "rgfacl"}')
    with pytest.raises(ValueError, match="invalid checkpoint"):
        rgfacl.load_checkpoint(str(tmp_path / "bad.json"))


def test_figure_paths_have_the_columns_of_rgfacl_play() -> None:
    r = rgfacl.reproduce(figure=9, _episodes=2, _steps=300)
    assert r["trials"] == 1 and len(r["learned_paths"]) == 1 and r["algorithm"] == "rgfacl"
    for path, summary in ((r["learned_paths"][0], r["learned"][0]), (r["classical_path"], r["classical"])):
        assert set(path) == PATH_KEYS
        assert all(v.dtype == np.float64 and v.shape == (summary["steps"] + 1,) for v in path.values())
        assert (path["x_e"][0], path["y_e"][0]) == (-10.0, -10.0)
        assert path["d"].min() == summary["min_distance"] and path["d"][-1] == summary["final_distance"]
    classical = rgfacl.play(3, evader_start=(-10.0, -10.0), steps=300)["path"]
    assert all(same_bits(classical[k], r["classical_path"][k]) for k in PATH_KEYS)
    assert r["controllers"][0]["evader_actor"] is not None


def test_figure_paths_plot(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    import rgfacl.plot

    r = rgfacl.reproduce(figure=6, _episodes=1, _steps=100)
    fig = rgfacl.plot.paths(learned=r["learned_paths"], classical=r["classical_path"])
    fig.savefig(tmp_path / "figure6.png")


def test_progress_goes_to_stderr(capsys: pytest.CaptureFixture[str]) -> None:
    small_train(trials=1, episodes=2, progress=True)
    err = capsys.readouterr().err
    assert err.endswith("\n") and "rgfacl train --algo rgfacl --game 1: 2/2 episodes (100%)" in err
    small_train(trials=1, episodes=2)
    assert capsys.readouterr().err == ""


# --- run configurations ------------------------------------------------------------------------


def test_run_config_forms_agree(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_text(CONFIG)
    mapping = {"learner": {"gamma": 0.9}, "starts": {"min_distance": 4.0, "max_distance": 9.0}}
    forms: list[rgfacl._train.RunConfigLike] = [CONFIG, path, str(path), mapping]
    configs = [rgfacl.run_config(f) for f in forms]
    assert all(c == configs[0] for c in configs) and configs[0] != rgfacl.RunConfig()
    assert rgfacl.RunConfig.from_toml(configs[0].to_toml()) == configs[0]
    assert pickle.loads(pickle.dumps(configs[0])) == configs[0]
    assert configs[0].game == rgfacl.GameConfig()
    assert json.loads(configs[0].to_json())["learner"]["gamma"] == 0.9
    a, b = small_train(config=CONFIG), small_train(config=mapping)
    assert same_bits(a["curves"]["rgfacl"]["return"], b["curves"]["rgfacl"]["return"])
    assert not same_bits(a["curves"]["rgfacl"]["return"], small_train()["curves"]["rgfacl"]["return"])
    with pytest.raises(TypeError, match="config must be"):
        rgfacl.run_config(3)  # type: ignore[arg-type]


# --- bad arguments -----------------------------------------------------------------------------

BAD_TRAIN = [
    (dict(algo="sarsa"), "unknown algorithm 'sarsa'"),
    (dict(game=4), "the paper has no game 4"),
    (dict(trials=0), "trials must be a whole number >= 1, found 0"),
    (dict(trials=-2), "trials must be a whole number >= 1, got -2"),
    (dict(episodes=0), "episodes must be"),
    (dict(steps=0), "steps must be"),
    (dict(trials=2**80), "out of range"),
    (dict(seed=-1), "seed must be"),
    (dict(eval_starts=[(float("nan"), 0.0)]), "eval_starts must be two finite numbers"),
    (dict(eval_starts=[(1e308, 0.0)]), "within +-10000 m"),
    (dict(eval_starts=[]), "at least one start"),
    (dict(eval_starts=[(1.0, 2.0, 3.0)]), "eval_starts must hold"),
    (dict(config="[learner]\ngama = 0.9\n"), "unknown field `gama`"),
    (dict(config="[learner]\ngamma = 1.5\n"), "gamma = 1.5"),
    (dict(config={"fis": {"n_mfs": 0}}), "fis"),
    (dict(config={"learner": {"gama": 0.9}}), "unknown field `gama`"),
]


@pytest.mark.parametrize("kwargs,message", BAD_TRAIN)
def test_bad_train_arguments_are_value_errors(kwargs: dict[str, Any], message: str) -> None:
    args: dict[str, Any] = dict(episodes=1, steps=10, trials=1)
    args.update(kwargs)
    with pytest.raises(ValueError, match=re.escape(message)):
        rgfacl.train(**args)


@pytest.mark.parametrize("kwargs,message", [
    (dict(), "exactly one of table"),
    (dict(table=2, all=True), "exactly one of table"),
    (dict(table=2, figure=4), "exactly one of table"),
    (dict(table=1), "no table 1"),
    (dict(figure=10), "no figure 10"),
    (dict(figure=2**70), "out of range"),
    (dict(table=3, trials=0), "trials must be"),
    (dict(table=3, _episodes=0), "episodes must be"),
    (dict(figure=4, config="[fis]\nn_mfs = -1\n"), "invalid config"),
])
def test_bad_reproduce_arguments_are_value_errors(kwargs: dict[str, Any], message: str) -> None:
    with pytest.raises(ValueError, match=re.escape(message)):
        rgfacl.reproduce(**kwargs)


def test_the_toml_error_names_the_line_as_the_binary_does(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text("[learner]\ngama = 0.9\n")
    with pytest.raises(ValueError) as info:
        rgfacl.train(config=path, episodes=1, steps=10, trials=1)
    out = subprocess.run([str(binary()), "train", "--algo", "rgfacl", "--game", "2", "--config",
                          str(path), "--quiet"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and out.stderr.strip() == f"error: {info.value}"


def test_an_unwritable_out_is_a_value_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ValueError, match="cannot create output directory"):
        small_train(trials=1, episodes=1, out=blocker / "run")


GARBAGE = [None, "x", [], [[]], np.zeros((2, 2, 2)), float("nan"), -1, 10**30, 1e308, object(), {"a": 1}]


def test_garbage_arguments_raise_python_errors_never_panic_exception(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every argument of train, reproduce, load_checkpoint and RunConfig, many wrong values:
    only ordinary exceptions (ValueError, TypeError), each with a message, or a (small) run. A
    PanicException derives from BaseException and would fail this test."""
    monkeypatch.chdir(tmp_path)  # `out="x"` is a valid folder
    base_train: dict[str, Any] = dict(algo="facl", game=1, episodes=1, steps=10, trials=1)
    base_reproduce: dict[str, Any] = dict(table=2, trials=1, _episodes=1, _steps=10)
    calls: dict[str, Any] = {}
    for slot in ("algo", "game", "episodes", "steps", "trials", "seed", "config", "eval_starts",
                 "out", "progress"):
        calls[f"train.{slot}"] = lambda g, slot=slot: rgfacl.train(**{**base_train, slot: g})
    for slot in ("table", "figure", "trials", "seed", "config", "out", "progress", "_episodes",
                 "_steps"):
        calls[f"reproduce.{slot}"] = lambda g, slot=slot: rgfacl.reproduce(**{**base_reproduce, slot: g})
    calls["load_checkpoint"] = rgfacl.load_checkpoint
    calls["RunConfig.from_toml"] = rgfacl.RunConfig.from_toml
    calls["RunConfig.from_toml_file"] = rgfacl.RunConfig.from_toml_file
    calls["RunConfig.from_json"] = rgfacl.RunConfig.from_json
    for name, call in calls.items():
        for g in GARBAGE:
            try:
                call(g)
            except (ValueError, TypeError) as e:
                assert str(e), (name, g)
            except BaseException as e:  # a PanicException lands here
                raise AssertionError(f"{name}({g!r}) raised {type(e).__name__}: {e}") from e


def _folder_bytes(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_a_table_folder_is_the_same_bytes_whatever_the_thread_count(tmp_path: Path) -> None:
    """The whole folder of `rgfacl reproduce --table 2 --out DIR` (the paper's full table 2) with
    1 and with 2 threads: every file byte-identical (no timings live in a table's folder)."""
    folders = []
    for threads in ("1", "2"):
        out = tmp_path / f"threads{threads}"
        done = subprocess.run([str(binary()), "reproduce", "--table", "2", "--out", str(out),
                               "--quiet"], capture_output=True, text=True, timeout=300,
                              env={**os.environ, "RAYON_NUM_THREADS": threads})
        assert done.returncode == 0, done.stderr
        folders.append(_folder_bytes(out))
    assert len(folders[0]) == 5 + 60  # manifest, config, curves, trials, result; 60 controllers
    assert folders[0] == folders[1]
