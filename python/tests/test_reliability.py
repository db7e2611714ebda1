"""Long runs that can be stopped, resumed and trusted (issue 9): Ctrl-C inside a long
``rgfacl.train`` call, run folders with ``force`` / ``resume``, and a suite of bad inputs each
expecting its clear error (the tally is printed; run with ``-s`` to see it)."""

from __future__ import annotations

import copy
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

import rgfacl
from rgfacl import figures
from rgfacl.envs import PursuitEvasionEnv

SMALL: dict[str, Any] = dict(game=1, episodes=2, steps=40, trials=2)


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_sigint_inside_a_long_train_call_raises_keyboard_interrupt_within_one_second(tmp_path: Path) -> None:
    code = (
        "import sys, time, rgfacl\n"
        "print('calling', flush=True)\n"
        "try:\n"
        "    rgfacl.train(game=2, episodes=200000, trials=2, out=sys.argv[1])\n"
        "except KeyboardInterrupt:\n"
        "    print('KeyboardInterrupt', time.monotonic(), flush=True)\n"
        "    sys.exit(130)\n"
        "print('finished', flush=True)\n"
    )
    run = tmp_path / "run"
    p = subprocess.Popen([sys.executable, "-c", code, str(run)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    assert p.stdout is not None
    assert p.stdout.readline().strip() == "calling"
    time.sleep(1.5)  # well inside the call: 400,000 episodes of 3000 steps
    assert p.poll() is None
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    exited = time.monotonic() - t0
    assert p.returncode == 130, err
    line = out.strip().splitlines()[-1].split()
    assert line[0] == "KeyboardInterrupt"
    raised = float(line[1]) - t0
    print(f"\nSIGINT -> KeyboardInterrupt raised after {raised:.3f} s, process gone after {exited:.3f} s")
    assert raised < 0.5 and exited < 1.0
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["status"] == "running"


def test_a_run_folder_refuses_another_run_and_force_and_resume_work(tmp_path: Path) -> None:
    out = tmp_path / "run"
    a = rgfacl.train(**SMALL, out=out)
    assert json.loads((out / "manifest.json").read_text())["status"] == "complete"
    rgfacl.train(**SMALL, out=out)  # the same run again
    with pytest.raises(ValueError, match="holds another run"):
        rgfacl.train(**{**SMALL, "episodes": 3}, out=out)
    with pytest.raises(ValueError, match="already complete"):
        rgfacl.train(**SMALL, out=out, resume=True)
    with pytest.raises(ValueError, match="at most one of force=True and resume=True"):
        rgfacl.train(**SMALL, out=out, resume=True, force=True)
    b = rgfacl.train(**{**SMALL, "episodes": 3}, out=out, force=True)
    assert b["episodes"] == 3 and a["episodes"] == 2


def test_figures_draw_a_train_folder_and_say_what(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("matplotlib")
    out = tmp_path / "train"
    rgfacl.train(**SMALL, out=out)
    assert figures.main([str(out)]) == 0
    said = capsys.readouterr().out
    assert "drew" in said and "learning curves" in said and "rgfacl (2 trials)" in said
    assert (out / "learning_curves.png").stat().st_size > 1000
    fig = tmp_path / "figure4"
    rgfacl.reproduce(figure=4, trials=1, out=fig, _episodes=1, _steps=50)
    assert figures.main([str(fig)]) == 0
    said = capsys.readouterr().out
    assert "paths: 1 learned" in said and (fig / "figure4.png").exists()


def test_game_strategy_and_envs_pickle_and_deep_copy() -> None:
    import pickle

    g = rgfacl.Game(rgfacl.game_config({"dt": 0.1}), (-5.0, 9.0))
    for _ in range(7):
        g.step(0.3, -0.2)
    copies = [copy.deepcopy(g), pickle.loads(pickle.dumps(g)), copy.copy(g)]
    for h in copies:
        assert h.to_json() == g.to_json() and h.steps == 7
    outcomes = [h.step(0.1, 0.1) for h in [g, *copies]]  # the copies go on exactly alike
    assert all(o == outcomes[0] for o in outcomes)
    assert all(h.to_json() == g.to_json() for h in copies)
    with pytest.raises(ValueError, match="invalid game JSON"):
        rgfacl.Game.from_json('{"steps": 1}')
    s = rgfacl.Strategy("intelligent")
    assert pickle.loads(pickle.dumps(s)) == s and copy.deepcopy(s) == s
    env = PursuitEvasionEnv(game=2)
    env.reset(seed=3)
    env.step(np.array([0.2]))
    twin, dup = pickle.loads(pickle.dumps(env)), copy.deepcopy(env)
    ra, rb, rc = (e.step(np.array([0.1])) for e in (env, twin, dup))
    assert ra[0].tolist() == rb[0].tolist() == rc[0].tolist() and ra[1] == rb[1] == rc[1]
    assert ra[4]["distance"] == rb[4]["distance"] == rc[4]["distance"]


def _bad_cases(tmp_path: Path) -> list[tuple[str, Callable[[], Any], type[BaseException], str]]:
    ck = tmp_path / "ck"
    ck.mkdir()
    (ck / "v99.json").write_text('{"version": 99}')
    (ck / "nov.json").write_text('{"algorithm": "rgfacl"}')
    (ck / "trunc.json").write_text('{"version": 1, "algo')
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    env = PursuitEvasionEnv(game=1)
    env.reset(seed=0)
    fis3 = rgfacl.Fis.grid([(-1, 1)] * 3, 2, 0.0)
    t = rgfacl.train
    return [
        ("trials huge", lambda: t(trials=100_000_000), ValueError, "trials must be at most 10000"),
        ("episodes huge", lambda: t(episodes=10**9), ValueError, "episodes must be at most"),
        ("steps huge", lambda: t(steps=10**9), ValueError, "steps must be at most"),
        ("steps 2^64", lambda: t(steps=2**64), ValueError, "steps"),
        ("work huge", lambda: t(trials=10000, episodes=100000), ValueError, "learning-curve rows"),
        ("reproduce huge", lambda: rgfacl.reproduce(all=True, trials=5000), ValueError, "learning-curve rows"),
        ("trials 0", lambda: t(trials=0), ValueError, "trials"),
        ("episodes -1", lambda: t(episodes=-1), ValueError, "episodes"),
        ("dt 1e300", lambda: t(**SMALL, config={"game": {"dt": 1e300}}), ValueError, "`dt` must be in (0, 1] s"),
        ("alpha 1e308", lambda: t(**SMALL, config={"learner": {"alpha": {"start": 1e308}}}), ValueError, "alpha"),
        ("beta 2", lambda: t(**SMALL, config={"learner": {"beta": {"start": 2.0}}}), ValueError, "beta"),
        ("speed 1e12", lambda: t(**SMALL, config={"game": {"pursuer": {"speed": 1e12}}}), ValueError, "pursuer.speed"),
        ("schedule kind", lambda: t(**SMALL, config={"learner": {"alpha": {"kind": "cosine"}}}), ValueError, "unknown schedule kind"),
        ("eval start 1e308", lambda: t(**SMALL, eval_starts=[(1e308, 0.0)]), ValueError, "eval_starts must be"),
        ("play start 1e308", lambda: rgfacl.play(1, evader_start=(1e308, 0.0)), ValueError, "evader_start"),
        ("play 3-input fis", lambda: rgfacl.play(1, pursuer=fis3), ValueError, "2 inputs"),
        ("missing config", lambda: t(**SMALL, config="no-such-file.toml"), FileNotFoundError, "no-such-file.toml"),
        ("missing checkpoint", lambda: rgfacl.load_checkpoint(tmp_path / "none.json"), FileNotFoundError, "none.json"),
        ("checkpoint v99", lambda: rgfacl.load_checkpoint(ck / "v99.json"), ValueError, "format version 99"),
        ("checkpoint no version", lambda: rgfacl.load_checkpoint(ck / "nov.json"), ValueError, "no `version` field"),
        ("checkpoint truncated", lambda: rgfacl.load_checkpoint(ck / "trunc.json"), ValueError, "invalid checkpoint"),
        ("checkpoint a folder", lambda: rgfacl.load_checkpoint(ck), ValueError, "cannot read"),
        ("out not a run", lambda: t(**SMALL, out=foreign), ValueError, "holds no rgfacl run"),
        ("resume nothing", lambda: t(**SMALL, out=tmp_path / "nothing", resume=True), ValueError, "nothing to resume"),
        ("env action shape 2", lambda: env.step(np.array([0.1, 0.2])), ValueError, "exactly one steering angle"),
        ("env action shape 0", lambda: env.step(np.array([])), ValueError, "exactly one steering angle"),
        ("env action text", lambda: env.step("left"), ValueError, "steering angle"),
        ("env action nan", lambda: env.step(np.array([np.nan])), ValueError, "finite"),
        ("env human", lambda: PursuitEvasionEnv(render_mode="human"), ValueError, "pygame"),
        ("game step nan", lambda: rgfacl.Game().step(float("nan"), 0.0), ValueError, "u_p"),
    ]


def test_bad_python_inputs_each_raise_their_clear_error(tmp_path: Path) -> None:
    cases = _bad_cases(tmp_path)
    other = []
    for name, call, exc, message in cases:
        try:
            call()
        except exc as e:
            if message not in str(e):
                other.append(f"{name}: {type(e).__name__}: {e}")
        except BaseException as e:  # noqa: BLE001 - the point is to see anything else
            other.append(f"{name}: {type(e).__name__}: {e}")
        else:
            other.append(f"{name}: no error")
    left = [p for p in tmp_path.rglob("*") if p.is_file() and "ck" not in p.parts and "foreign" not in p.parts]
    print(f"\nPython bad inputs: tried {len(cases)}, clean errors {len(cases) - len(other)}, other {len(other)}")
    assert not other, "\n".join(other)
    assert not left, left
    assert os.listdir(tmp_path / "foreign") == ["notes.txt"]


def test_interrupting_a_jupyter_kernel_stops_a_long_train_call() -> None:
    jupyter_client = pytest.importorskip("jupyter_client")
    pytest.importorskip("ipykernel")
    km = jupyter_client.KernelManager(kernel_name="python3")
    km.kernel_cmd = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    km.start_kernel()
    try:
        kc = km.client()
        kc.start_channels()
        kc.wait_for_ready(timeout=60)
        kc.execute_interactive("import rgfacl", timeout=60)
        msg_id = kc.execute("rgfacl.train(game=2, episodes=200000, trials=2)")
        time.sleep(1.5)
        t0 = time.monotonic()
        km.interrupt_kernel()
        while True:
            reply = kc.get_shell_msg(timeout=10)
            if reply["parent_header"].get("msg_id") == msg_id:
                break
        elapsed = time.monotonic() - t0
        assert reply["content"]["status"] == "error"
        assert reply["content"]["ename"] == "KeyboardInterrupt"
        # Reported, not asserted: a wall time depends on the machine's load.
        print(f"\nJupyter interrupt -> KeyboardInterrupt reply after {elapsed:.3f} s")
        # The kernel is alive and usable afterwards. Wait until it says it is idle after the
        # interrupted cell; a request that still lands in ipykernel's abort window after an
        # error comes back "aborted" (not a failure of ours), so that one is sent again.
        while True:
            msg = kc.get_iopub_msg(timeout=30)
            if (
                msg["parent_header"].get("msg_id") == msg_id
                and msg["msg_type"] == "status"
                and msg["content"]["execution_state"] == "idle"
            ):
                break
        for _ in range(5):
            ok = kc.execute_interactive("1 + 1", timeout=30)
            if ok["content"]["status"] != "aborted":
                break
        assert ok["content"]["status"] == "ok", ok["content"]
        kc.stop_channels()
    finally:
        km.shutdown_kernel(now=True)
