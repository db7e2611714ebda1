"""The README's Python blocks, run in order as one session (issue #27), so that an example that
stops working fails the tests. The blocks are run as written except for the budget: the
substitutions below shrink the training runs (episodes, trials, steps) and send the output
folder to a temporary one, and each must still match the README (else the test fails, and the
list is brought up to date with the README)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# (as the README writes it, as the test runs it): smaller runs, the same calls.
SHRINK = [
    ("episodes=200, trials=4, seed=1)", "episodes=2, trials=2, seed=1)"),
    ("rgfacl.reproduce(table=3, seed=7)",
     "rgfacl.reproduce(table=3, seed=7, trials=1, _episodes=1, _steps=20)"),
    ('rgfacl.reproduce(all=True, out="runs/paper")',
     'rgfacl.reproduce(all=True, out="runs/paper", trials=1, _episodes=1, _steps=20)'),
    ("num_envs=1024", "num_envs=8"),
    ('"configs/sweeps/game2-gamma.toml"', repr(str(ROOT / "tests" / "fixtures" / "sweep-2x2.toml"))),
    ("total_episodes=1200, seed=0, eval_every=100", "total_episodes=2, seed=0, eval_every=1"),
    ("eval_episodes=10", "eval_episodes=1"),
    ("pursuer=actor)", "pursuer=actor, steps=20)"),
]


def readme_session() -> str:
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert len(blocks) >= 2, "the README's Python blocks are gone"
    code = "\n".join(blocks)
    for old, new in SHRINK:
        assert old in code, f"the README no longer holds {old!r}: update SHRINK"
        code = code.replace(old, new)
    return code


def test_readme_python_blocks_run_as_one_session(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pytest.importorskip("matplotlib")
    pytest.importorskip("moviepy")  # gymnasium's RecordVideo, in the README's second block
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RGFACL_CACHE_DIR", str(tmp_path / "cache"))
    code = readme_session()
    session: dict[str, object] = {"__name__": "readme"}
    exec(compile(code, "README.md (Python blocks)", "exec"), session)
    # What the blocks say they give.
    assert isinstance(session["game"], dict)
    assert (tmp_path / "runs" / "paper" / "REPORT.md").is_file()
    assert (tmp_path / "game.gif").is_file()
    assert session["action"] is not None
