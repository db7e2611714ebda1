"""The FLL text of a Fis, loaded by fuzzylite (an independent implementation), gives the same
outputs. Runs in the separate environment .venv-fll (pyfuzzylite needs numpy<2); skipped where
fuzzylite is not importable, unless RGFACL_REQUIRE_FUZZYLITE=1."""

from __future__ import annotations

import os

import numpy as np
import pytest

import rgfacl

if os.environ.get("RGFACL_REQUIRE_FUZZYLITE") == "1":
    import fuzzylite as fl
else:
    fl = pytest.importorskip("fuzzylite", reason="pyfuzzylite is not installed (see scripts/python_tests.sh)")


def fuzzylite_outputs(text: str, names: list[str], output: str, xs: np.ndarray) -> np.ndarray:
    engine = fl.FllImporter().from_string(text)
    out = np.empty(len(xs))
    for r, x in enumerate(xs):
        for name, value in zip(names, x):
            engine.input_variable(name).value = float(value)
        engine.process()
        out[r] = np.asarray(engine.output_variable(output).value).item()
    return out


@pytest.mark.parametrize("n,h", [(1, 3), (2, 3), (3, 2)])
def test_fuzzylite_evaluates_the_fll_text_like_rgfacl(n: int, h: int) -> None:
    rng = np.random.default_rng(7 + n * h)
    fis = rgfacl.Fis(rng.uniform(-2, 2, (n, h)), rng.uniform(0.5, 2.0, (n, h)), rng.uniform(-1, 1, h**n))
    names = [f"in{i}" for i in range(n)]
    text = fis.to_fll(name="check", input_names=names, output_name="out")
    xs = rng.uniform(-2.5, 2.5, (200, n))
    ours = fis.evaluate(xs)
    theirs = fuzzylite_outputs(text, names, "out", xs)
    # fuzzylite computes exp(-(x-m)^2 / (2 s^2)) with s = sigma/sqrt(2): equal up to rounding.
    np.testing.assert_allclose(theirs, ours, rtol=1e-12, atol=1e-13)


def test_fuzzylite_reads_back_every_parameter_exactly() -> None:
    rng = np.random.default_rng(1)
    fis = rgfacl.Fis(rng.uniform(-2, 2, (2, 3)), rng.uniform(0.5, 2.0, (2, 3)), rng.uniform(-1, 1, 9))
    engine = fl.FllImporter().from_string(fis.to_fll())
    for i in range(2):
        terms = engine.input_variable(f"s{i + 1}").terms
        assert [t.name for t in terms] == ["mf0", "mf1", "mf2"]
        assert [t.mean for t in terms] == list(fis.means[i])
        assert [t.standard_deviation for t in terms] == list(fis.sigmas[i] / np.sqrt(2.0))
    assert [t.value for t in engine.output_variable("z").terms] == list(fis.consequents)
    assert len(engine.rule_blocks[0].rules) == 9
