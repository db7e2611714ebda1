"""Accuracy of ``rgfacl_math`` (through ``rgfacl._core.math``) against a high-precision
reference: at most 1 ulp over 10^6 inputs per function, across the ranges the game and the FIS
reach and the wide range, plus IEEE special values.

The reference for the 10^6 inputs is numpy's 80-bit ``longdouble`` (64-bit significand, good to
about 2^-11 of a double's ulp); every input whose error it puts within 2^-8 ulp of a rounding
midpoint (where 80 bits cannot tell whether the result is correctly rounded) or beyond 0.9 ulp
is recomputed with mpmath at 160 bits, and so is a random sample of 2,000 inputs per function,
which also checks the longdouble reference itself. Where ``longdouble`` is plain double
(some platforms), mpmath alone checks 20,000 inputs per function.

Run as a script for the table (largest error, share correctly rounded) the docs quote:
    .venv/bin/python python/tests/test_math.py
"""

from __future__ import annotations

import math
import sys
import zlib

import numpy as np
import pytest

from rgfacl import _core

mpmath = pytest.importorskip("mpmath") if __name__ != "__main__" else __import__("mpmath")

N = 1_000_000
LD = np.finfo(np.longdouble).nmant >= 63
PI = math.pi

# name: (ranges the inputs are drawn from, longdouble reference, mpmath reference)
UNARY = {
    "exp": ([(-60.0, 0.0), (-8.0, 0.0), (-745.0, 709.7)], np.exp, lambda x: mpmath.exp(x)),
    "log": ([(1e-300, 1.0), (1.0, 1e6), (0.5, 2.0)], np.log, lambda x: mpmath.log(x)),
    "log1p": ([(-0.999, 1.0), (-1e-6, 1e-6), (1.0, 1e6)], np.log1p, lambda x: mpmath.log1p(x)),
    "sin": ([(-PI, PI), (-2 * PI, 2 * PI), (-1e6, 1e6)], np.sin, lambda x: mpmath.sin(x)),
    "cos": ([(-PI, PI), (-2 * PI, 2 * PI), (-1e6, 1e6)], np.cos, lambda x: mpmath.cos(x)),
    "tan": ([(-1.0, 1.0), (-1.57, 1.57), (-1e3, 1e3)], np.tan, lambda x: mpmath.tan(x)),
    "atan": ([(-20.0, 20.0), (-1.0, 1.0), (-1e8, 1e8)], np.arctan, lambda x: mpmath.atan(x)),
}
BINARY = {
    "atan2": ([(-15.0, 15.0)], np.arctan2, lambda y, x: mpmath.atan2(y, x)),
    "hypot": ([(-15.0, 15.0), (-1e-3, 1e-3)], np.hypot, lambda y, x: mpmath.hypot(y, x)),
}
SPECIAL = [0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 1e300, -1e300,
           1.7976931348623157e308, 1e22, math.inf, -math.inf, math.nan, 1.0, -1.0, 0.5, 2.0]


def draw(ranges: list[tuple[float, float]], n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    sizes = [n // len(ranges)] * len(ranges)
    sizes[-1] += n - sum(sizes)
    parts = [rng.uniform(lo, hi, k) for (lo, hi), k in zip(ranges, sizes)]
    return np.concatenate(parts)


def ulp(y: np.ndarray) -> np.ndarray:
    """The spacing of doubles at |y| (the smallest subnormal at 0)."""
    a = np.abs(y).astype(np.float64)
    with np.errstate(over="ignore"):
        s = np.spacing(a)
    return np.where(np.isinf(s) & np.isfinite(a), 2.0**971, s)


def errors_mp(ours: np.ndarray, args: tuple[np.ndarray, ...], f_mp) -> np.ndarray:
    """Signed errors in ulps of the double nearest the 160-bit value."""
    out = np.empty(len(ours))
    with mpmath.workprec(160):
        for i in range(len(ours)):
            exact = f_mp(*(mpmath.mpf(float(a[i])) for a in args))
            near = float(exact)
            out[i] = float((mpmath.mpf(float(ours[i])) - exact) / mpmath.mpf(float(ulp(np.array(near)))))
    return out


def accuracy(name: str, n: int = N) -> dict[str, float]:
    """Largest |error| (ulps) and the share of correctly rounded results over n inputs."""
    if name in UNARY:
        ranges, f_ld, f_mp = UNARY[name]
        args: tuple[np.ndarray, ...] = (draw(ranges, n, zlib.crc32(name.encode())),)
        ours = np.asarray(_core.math(name, args[0]))
    else:
        ranges, f_ld, f_mp = BINARY[name]
        args = (draw(ranges, n, 1), draw(ranges, n, 2))
        ours = np.asarray(_core.math(name, args[0], args[1]))
    if LD:
        ref = f_ld(*(a.astype(np.longdouble) for a in args))
        err = ((ours.astype(np.longdouble) - ref) / ulp(ref.astype(np.float64))).astype(np.float64)
        # Recompute the ambiguous and the large ones, plus a random check of the reference.
        doubt = np.flatnonzero((np.abs(np.abs(err) - 0.5) < 2.0**-8) | (np.abs(err) > 0.9))
        sample = np.random.default_rng(5).choice(len(ours), 2000, replace=False)
        for idx in (doubt, sample):
            exact = errors_mp(ours[idx], tuple(a[idx] for a in args), f_mp)
            if idx is sample:
                # The 80-bit reference agrees with mpmath to well below the ulp scale.
                assert np.max(np.abs(exact - err[idx])) < 2.0**-8, name
            err[idx] = exact
    else:
        k = min(n, 20_000)
        ours, args = ours[:k], tuple(a[:k] for a in args)
        err = errors_mp(ours, args, f_mp)
    a = np.abs(err)
    return {"inputs": float(len(a)), "max_ulp": float(a.max()), "correctly_rounded": float(np.mean(a <= 0.5))}


@pytest.mark.parametrize("name", sorted(UNARY) + sorted(BINARY))
def test_every_function_is_within_one_ulp(name: str) -> None:
    r = accuracy(name)
    print(f"{name}: max {r['max_ulp']:.3f} ulp, {100 * r['correctly_rounded']:.4f} % correctly rounded")
    assert r["max_ulp"] <= 1.0, r


def test_special_values() -> None:
    """Non-finite inputs and zero, infinite or NaN results as IEEE (numpy's float64 functions)
    has them, signs of zero included; every other result within 1 ulp of mpmath's."""
    x = np.array(SPECIAL)
    cases = [(n, (x,), f) for n, (_, f, _) in UNARY.items()]
    cases += [(n, (x, np.full_like(x, v)), f) for n, (_, f, _) in BINARY.items() for v in (1.0, -0.0, math.inf)]
    for name, args, f_np in cases:
        ours = np.asarray(_core.math(name, *args))
        with np.errstate(all="ignore"):
            want = f_np(*args)
        mp = (UNARY.get(name) or BINARY[name])[2]
        for i, (yi, wi) in enumerate(zip(ours, want)):
            a = tuple(float(v[i]) for v in args)
            if not all(map(math.isfinite, a)) or 0.0 in a or not math.isfinite(wi) or wi == 0.0:
                same = (math.isnan(yi) and math.isnan(wi)) or (yi == wi and math.copysign(1, yi) == math.copysign(1, wi))
                assert same, (name, a, yi, wi)
            else:
                e = errors_mp(np.array([yi]), tuple(np.array([v]) for v in a), mp)[0]
                assert abs(e) <= 1.0, (name, a, yi, e)


def test_the_lanes_are_the_scalar_function() -> None:
    x = np.concatenate([draw([(-60.0, 0.0), (-800.0, 720.0)], 200_000, 9), np.array(SPECIAL)])
    a = np.asarray(_core.math("exp", x)).view(np.uint64)
    b = np.asarray(_core.math("exp_lanes", x)).view(np.uint64)
    nan = np.isnan(x)
    assert np.array_equal(a[~nan], b[~nan])


def test_bad_input_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="unknown function"):
        _core.math("erf", [1.0])
    with pytest.raises(ValueError, match="two arrays"):
        _core.math("atan2", [1.0])
    with pytest.raises(ValueError, match="one shape"):
        _core.math("atan2", [1.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="one array"):
        _core.math("exp", [1.0], [1.0])


if __name__ == "__main__":
    print(f"reference: {'80-bit longdouble, mpmath 160-bit where in doubt' if LD else 'mpmath 160-bit'}")
    print("| function | inputs | largest error (ulp) | correctly rounded |")
    print("|---|---|---|---|")
    for name in list(UNARY) + list(BINARY):
        r = accuracy(name)
        print(f"| {name} | {int(r['inputs']):,} | {r['max_ulp']:.3f} | {100 * r['correctly_rounded']:.4f} % |")
    sys.exit(0)
