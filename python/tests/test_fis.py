"""rgfacl.Fis: values and gradients against a numpy reference of Eqs. 12-17 and against central
finite differences; batch calls; argument checking; JSON, pickling and FLL text."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest
import reference

import rgfacl

RNG_SEED = 20170607


def random_fis(rng: np.random.Generator, n: int, h: int) -> rgfacl.Fis:
    means = rng.uniform(-2, 2, (n, h))
    sigmas = rng.uniform(0.4, 2.0, (n, h))
    k = rng.uniform(-1, 1, h**n)
    return rgfacl.Fis(means, sigmas, k)


SHAPES = [(1, 1), (1, 4), (2, 3), (3, 2), (2, 5)]


@pytest.mark.parametrize("n,h", SHAPES)
def test_values_and_gradients_match_the_numpy_reference(n: int, h: int) -> None:
    rng = np.random.default_rng(RNG_SEED + 10 * n + h)
    fis = random_fis(rng, n, h)
    for _ in range(20):
        x = rng.uniform(-3, 3, n)
        z_ref, dk_ref, dm_ref, ds_ref = reference.gradient(fis.means, fis.sigmas, fis.consequents, x)
        assert fis.evaluate(x) == pytest.approx(z_ref, rel=1e-12, abs=1e-14)
        z, dk, dm, ds = fis.gradient(x)
        assert isinstance(z, float)
        # eval and eval_grad round differently (sum(w k)/sum(w) against sum((w/sum(w)) k))
        assert z == pytest.approx(fis.evaluate(x), rel=1e-14, abs=1e-15)
        assert dk.shape == (h**n,) and dm.shape == (n, h) and ds.shape == (n, h)
        np.testing.assert_allclose(dk, dk_ref, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(dm, dm_ref, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(ds, ds_ref, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(fis.normalized_firing(x), dk_ref, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("n,h", SHAPES)
def test_gradients_match_central_finite_differences(n: int, h: int) -> None:
    rng = np.random.default_rng(RNG_SEED + 100 + 10 * n + h)
    fis = random_fis(rng, n, h)
    params = fis.params
    eps = 1e-6
    for _ in range(5):
        x = rng.uniform(-3, 3, n)
        _, dk, dm, ds = fis.gradient(x)
        analytic = np.concatenate([dm.ravel(), ds.ravel(), dk])
        numeric = np.empty_like(params)
        probe = rgfacl.Fis.from_json(fis.to_json())
        for p in range(params.size):
            up, down = params.copy(), params.copy()
            up[p] += eps
            down[p] -= eps
            probe.set_params(up)
            z_up = probe.evaluate(x)
            probe.set_params(down)
            z_down = probe.evaluate(x)
            numeric[p] = (z_up - z_down) / (2 * eps)
        np.testing.assert_allclose(analytic, numeric, rtol=1e-6, atol=1e-8)


def test_paper_shape_rule_order_first_input_slowest() -> None:
    # Eq. 92: with 2 inputs and 3 MFs, rule l uses MF l // 3 of input 1 and MF l % 3 of input 2.
    fis = rgfacl.Fis.grid([(-1.0, 1.0), (-2.0, 2.0)], 3)
    xi = fis.incidence()
    assert xi.shape == (6, 9)
    for rule in range(9):
        assert xi[rule // 3, rule] == 1.0 and xi[3 + rule % 3, rule] == 1.0
    assert xi.sum() == 18.0


def test_batch_calls_equal_row_by_row_calls_bit_for_bit() -> None:
    rng = np.random.default_rng(RNG_SEED)
    fis = random_fis(rng, 2, 3)
    xs = rng.uniform(-3, 3, (50, 2))
    z = fis.evaluate(xs)
    assert z.shape == (50,) and z.dtype == np.float64
    zg, dk, dm, ds = fis.gradient(xs)
    assert zg.shape == (50,) and dk.shape == (50, 9) and dm.shape == (50, 2, 3) and ds.shape == (50, 2, 3)
    phi = fis.normalized_firing(xs)
    assert phi.shape == (50, 9)
    for r, x in enumerate(xs):
        z1, dk1, dm1, ds1 = fis.gradient(x)
        assert z[r] == fis.evaluate(x) and zg[r] == z1
        assert np.array_equal(dk[r], dk1) and np.array_equal(dm[r], dm1) and np.array_equal(ds[r], ds1)
        assert np.array_equal(phi[r], fis.normalized_firing(x))


def test_inputs_are_array_likes_in_any_layout() -> None:
    rng = np.random.default_rng(RNG_SEED)
    fis = random_fis(rng, 2, 3)
    xs = np.asfortranarray(rng.uniform(-3, 3, (7, 2)))
    assert np.array_equal(fis.evaluate(xs), fis.evaluate(np.ascontiguousarray(xs)))
    assert np.array_equal(fis.evaluate(xs[::2]), fis.evaluate(np.ascontiguousarray(xs[::2])))
    assert fis.evaluate([0.5, -1]) == fis.evaluate(np.array([0.5, -1.0]))
    ints = rgfacl.Fis([[0, 1]], [[1, 1]], [0, 2])
    assert ints == rgfacl.Fis([[0.0, 1.0]], [[1.0, 1.0]], [0.0, 2.0])


def test_outputs_are_fresh_arrays() -> None:
    fis = rgfacl.Fis.grid([(-1.0, 1.0)], 3)
    a, b = fis.means, fis.means
    assert not np.shares_memory(a, b)
    a[0, 0] = 99.0
    assert fis.means[0, 0] == -1.0


def test_grid_matches_the_rust_rule() -> None:
    fis = rgfacl.Fis.grid([(-math.pi, math.pi), (-2.0, 4.0)], 3, consequent=0.25)
    np.testing.assert_array_equal(fis.means, [[-math.pi, 0.0, math.pi], [-2.0, 1.0, 4.0]])
    width = 2 * math.sqrt(math.log(2))
    np.testing.assert_allclose(fis.sigmas, [[math.pi / width] * 3, [3.0 / width] * 3], rtol=1e-15)
    np.testing.assert_array_equal(fis.consequents, np.full(9, 0.25))
    # neighbours cross at one half
    x = np.array([-math.pi / 2, 2.5])
    mu = np.exp(-(((x[:, None] - fis.means) / fis.sigmas) ** 2))
    np.testing.assert_allclose(mu[0, :2], [0.5, 0.5], rtol=1e-12)
    assert (fis.n_inputs, fis.n_mfs, fis.n_rules, fis.n_params) == (2, 3, 9, 21)


def test_setters_and_apply_step() -> None:
    fis = rgfacl.Fis.grid([(-1.0, 1.0), (-1.0, 1.0)], 3)
    fis.consequents = np.arange(9.0)
    assert np.array_equal(fis.consequents, np.arange(9.0))
    before = fis.params
    g = np.ones(fis.n_params)
    fis.apply_step(0.5, g, tuned="consequents")
    after = fis.params
    assert np.array_equal(after[:12], before[:12]) and np.array_equal(after[12:], before[12:] + 0.5)
    fis.apply_step(-10.0, g)  # widths clamp at the floor
    assert np.all(fis.sigmas == fis.sigma_floor)
    fis.sigma_floor = 0.01
    assert fis.sigma_floor == 0.01


def test_json_and_pickle_round_trips_are_exact() -> None:
    rng = np.random.default_rng(RNG_SEED)
    fis = random_fis(rng, 2, 3)
    fis.sigma_floor = 0.0123
    back = rgfacl.Fis.from_json(fis.to_json())
    assert back == fis and back is not fis
    assert np.array_equal(back.params, fis.params)
    assert back.sigma_floor == 0.0123
    for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
        again = pickle.loads(pickle.dumps(fis, protocol=protocol))
        assert again == fis
        assert again.params.tobytes() == fis.params.tobytes()
    assert copy.deepcopy(fis) == fis
    assert copy.copy(fis) == fis
    assert repr(fis) == "Fis(n_inputs=2, n_mfs=3, n_rules=9)"
    other = random_fis(rng, 2, 3)
    assert other != fis


GOOD = dict(means=[[-1.0, 0.0, 1.0]] * 2, sigmas=[[1.0] * 3] * 2, consequents=[0.0] * 9)


@pytest.mark.parametrize(
    "change,message",
    [
        (dict(means=[-1.0, 0.0, 1.0]), "means must have shape (n, h)"),
        (dict(sigmas=[[1.0] * 2] * 2), "sigmas must have the shape of means"),
        (dict(consequents=[0.0] * 8), "consequents has length 8, expected 9"),
        (dict(consequents=[[0.0] * 9]), "consequents must have shape (h**n,)"),
        (dict(sigmas=[[1.0, 0.0, 1.0]] * 2), "every width sigma must be > 0"),
        (dict(sigmas=[[1.0, -2.0, 1.0]] * 2), "every width sigma must be > 0"),
        (dict(means=[[-1.0, float("nan"), 1.0]] * 2), "is not finite"),
        (dict(consequents=[0.0] * 8 + [float("inf")]), "is not finite"),
        (dict(means=np.zeros((0, 3)), sigmas=np.zeros((0, 3))), "at least one input"),
        (dict(means=np.zeros((2, 0)), sigmas=np.zeros((2, 0))), "at least one membership function"),
        (dict(means="abc"), "could not convert"),
    ],
)
def test_bad_constructor_arguments_raise_value_error(change: dict, message: str) -> None:
    with pytest.raises(ValueError) as info:
        rgfacl.Fis(**{**GOOD, **change})
    assert message in str(info.value)


def test_bad_call_arguments_raise_value_error() -> None:
    fis = rgfacl.Fis(**GOOD)
    cases = [
        (lambda: fis.evaluate([0.0]), "x must have shape (n,) or (N, n) with n = 2"),
        (lambda: fis.evaluate(np.zeros((4, 3))), "got shape (4, 3)"),
        (lambda: fis.evaluate(1.0), "got shape ()"),
        (lambda: fis.evaluate([0.0, float("nan")]), "x[1] = NaN is not finite"),
        (lambda: fis.evaluate([[0.0, 0.0], [float("inf"), 0.0]]), "x[1]: input x[0] = inf is not finite"),
        (lambda: fis.gradient([1e200, 0.0]), "overflows"),
        (lambda: fis.normalized_firing([0.0, 0.0, 0.0]), "n = 2"),
        (lambda: fis.set_params(np.zeros(5)), "params has length 5, expected 21"),
        (lambda: setattr(fis, "consequents", np.zeros(3)), "consequents has length 3"),
        (lambda: setattr(fis, "sigma_floor", -1.0), "sigma_floor = -1 must be finite and > 0"),
        (lambda: fis.apply_step(1.0, np.zeros(21), tuned="some"), 'tuned must be "all" or "consequents"'),
        (lambda: fis.apply_step(float("nan"), np.zeros(21)), "learning step rejected"),
        (lambda: fis.apply_step(1e308, np.full(21, 1e308)), "learning step rejected"),
        (lambda: rgfacl.Fis.grid([(1.0, -1.0)], 3), "range (1, -1) must be finite with lo < hi"),
        (lambda: rgfacl.Fis.grid([(-1.0, 1.0)], 0), "at least one membership function"),
        (lambda: rgfacl.Fis.grid([(-1.0, 1.0)], -3), "n_mfs must be >= 1"),
        (lambda: rgfacl.Fis.grid([(-1.0, 1.0)] * 30, 3), "rules is more than the"),
        (lambda: rgfacl.Fis.grid([-1.0, 1.0], 3), "ranges must have shape (n, 2)"),
        (lambda: rgfacl.Fis.grid([(-1.0, 0.0, 1.0)], 3), "ranges must have shape (n, 2)"),
        (lambda: rgfacl.Fis.from_json("{}"), "invalid FIS JSON"),
        (lambda: rgfacl.Fis.from_json('{"n_inputs": 1, "n_mfs": 1, "means": [0], "sigmas": [-1], "consequents": [0]}'), "sigma must be > 0"),
        (lambda: fis.to_fll(input_names=["a"]), "input_names has 1 names"),
        (lambda: fis.to_fll(input_names=["a", "1b"]), "not a valid FLL name"),
        (lambda: fis.to_fll(input_names=["a", "if"]), "word of the FLL rule grammar"),
        (lambda: fis.to_fll(input_names=["a", "a"]), "used twice"),
        (lambda: fis.to_fll(input_names=["a", "z"]), "used twice"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as info:
            call()
        assert message in str(info.value), (message, str(info.value))
    # the failed calls changed nothing
    assert fis == rgfacl.Fis(**GOOD)


def test_wrong_types_raise_type_error() -> None:
    fis = rgfacl.Fis(**GOOD)
    with pytest.raises(TypeError):
        rgfacl.Fis.grid([(-1.0, 1.0)], "three")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        fis.to_fll(input_names="ab")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        rgfacl.Fis(GOOD["means"], GOOD["sigmas"])  # type: ignore[call-arg]


def test_fll_text_is_exact_and_complete() -> None:
    rng = np.random.default_rng(RNG_SEED)
    fis = random_fis(rng, 2, 3)
    text = fis.to_fll(name="critic", input_names=["delta", "delta_dot"], output_name="V")
    lines = text.splitlines()
    assert lines[0] == "Engine: critic"
    gauss = [line.split() for line in lines if " Gaussian " in line]
    assert len(gauss) == 6
    m = np.array([float(g[3]) for g in gauss]).reshape(2, 3)
    s = np.array([float(g[4]) for g in gauss]).reshape(2, 3)
    assert np.array_equal(m, fis.means)
    assert np.array_equal(s, fis.sigmas / np.sqrt(2.0))
    consts = [float(line.split()[3]) for line in lines if " Constant " in line]
    assert np.array_equal(consts, fis.consequents)
    rules = [line.strip() for line in lines if line.strip().startswith("rule:")]
    assert rules[0] == "rule: if delta is mf0 and delta_dot is mf0 then V is k0"
    assert rules[5] == "rule: if delta is mf1 and delta_dot is mf2 then V is k5"
    assert "  conjunction: AlgebraicProduct" in lines
    assert "  defuzzifier: WeightedAverage TakagiSugeno" in lines
    assert rgfacl.Fis.grid([(-1.0, 1.0)], 2).to_fll().splitlines()[1] == "InputVariable: s1"


GARBAGE = [None, "x", [], [[]], np.zeros((2, 2, 2)), float("nan"), -1, 10**30, 1e308, object(), {"a": 1}]


def test_garbage_arguments_raise_python_errors_never_panic_exception() -> None:
    """Every entry point, every argument slot, many wrong values: only ordinary exceptions
    (ValueError, TypeError; OverflowError for a huge int where a float is wanted), each with a
    message. A PanicException derives from BaseException and would fail this test."""
    fis = rgfacl.Fis(**GOOD)
    game = rgfacl.Game()
    calls = {
        "Fis.means": lambda g: rgfacl.Fis(g, GOOD["sigmas"], GOOD["consequents"]),
        "Fis.sigmas": lambda g: rgfacl.Fis(GOOD["means"], g, GOOD["consequents"]),
        "Fis.consequents": lambda g: rgfacl.Fis(GOOD["means"], GOOD["sigmas"], g),
        "Fis.grid.ranges": lambda g: rgfacl.Fis.grid(g, 3),
        "Fis.grid.n_mfs": lambda g: rgfacl.Fis.grid([(0.0, 1.0)], g),
        "evaluate": lambda g: fis.evaluate(g),
        "gradient": lambda g: fis.gradient(g),
        "normalized_firing": lambda g: fis.normalized_firing(g),
        "set_params": lambda g: fis.set_params(g),
        "apply_step": lambda g: fis.apply_step(1.0, g),
        "from_json": lambda g: rgfacl.Fis.from_json(g),
        "to_fll": lambda g: fis.to_fll(input_names=g),
        "Game.config": lambda g: rgfacl.Game(g),
        "Game.start": lambda g: rgfacl.Game(None, g),
        "Game.step": lambda g: game.step(g, 0.0),
        "Game.observe": lambda g: game.observe(g),
        "Game.reset": lambda g: game.reset(g),
        "Strategy": lambda g: rgfacl.Strategy(g),
        "PaperGame": lambda g: rgfacl.PaperGame(g),
        "play.game": lambda g: rgfacl.play(g),
        "play.steps": lambda g: rgfacl.play(1, steps=g),
        "play.config": lambda g: rgfacl.play(1, config=g),
        "play.start": lambda g: rgfacl.play(1, evader_start=g),
        "play.evader": lambda g: rgfacl.play(1, evader=g),
    }
    for name, call in calls.items():
        for g in GARBAGE:
            try:
                call(g)
            except (ValueError, TypeError, OverflowError) as e:
                assert str(e), (name, g)
            except BaseException as e:  # a PanicException lands here
                raise AssertionError(f"{name}({g!r}) raised {type(e).__name__}: {e}") from e
    assert fis == rgfacl.Fis(**GOOD)


def test_huge_integers_are_value_errors() -> None:
    with pytest.raises(ValueError, match="n_mfs = 1000000000000000000000000000000 is out of range"):
        rgfacl.Fis.grid([(0.0, 1.0)], 10**30)
    with pytest.raises(ValueError, match="game = .* is out of range"):
        rgfacl.PaperGame(10**30)
    with pytest.raises(ValueError, match="steps = .* is out of range"):
        rgfacl.play(1, steps=10**30)
