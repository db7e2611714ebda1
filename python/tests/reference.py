"""A plain numpy implementation of the paper's FIS (Eqs. 12-17) and of its gradients (Eqs. 39, 61,
77), written independently of the Rust code and straight from the formulas, as the tests'
reference."""

from __future__ import annotations

import csv
import itertools
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

F64 = NDArray[np.float64]


def rule_mfs(n: int, h: int) -> list[tuple[int, ...]]:
    """MF index of each input for every rule, first input slowest (the paper's rule order)."""
    return list(itertools.product(range(h), repeat=n))


def evaluate(means: F64, sigmas: F64, k: F64, x: F64) -> float:
    """Z(x) of Eq. 14 with Gaussian MFs (Eq. 12), product firing (Eq. 16), Eq. 15."""
    mu = np.exp(-(((x[:, None] - means) / sigmas) ** 2))  # Eq. 12, shape (n, h)
    n, h = means.shape
    w = np.array([np.prod([mu[i, a[i]] for i in range(n)]) for a in rule_mfs(n, h)])  # Eq. 16
    phi = w / w.sum()  # Eq. 15
    return float(phi @ k)  # Eq. 14


def gradient(means: F64, sigmas: F64, k: F64, x: F64) -> tuple[float, F64, F64, F64]:
    """(Z, dZ/dk, dZ/dm, dZ/dsigma) from Eqs. 39, 77 and 61."""
    n, h = means.shape
    mu = np.exp(-(((x[:, None] - means) / sigmas) ** 2))
    rules = rule_mfs(n, h)
    w = np.array([np.prod([mu[i, a[i]] for i in range(n)]) for a in rules])
    z = float((w / w.sum()) @ k)
    dk = w / w.sum()  # Eq. 39
    dm = np.zeros((n, h))
    ds = np.zeros((n, h))
    for i in range(n):
        for j in range(h):
            # sum over the rules that use MF j of input i (xi_{j,l} = 1, Eq. 60)
            acc = sum((k[l] - z) / w.sum() * w[l] for l, a in enumerate(rules) if a[i] == j)
            dx = x[i] - means[i, j]
            dm[i, j] = 2 * dx / sigmas[i, j] ** 2 * acc  # Eq. 77
            ds[i, j] = 2 * dx**2 / sigmas[i, j] ** 3 * acc  # Eq. 61
    return z, dk, dm, ds


def write_path(path: Path, game: dict[str, Any]) -> None:
    """Write a played game's path as the CSV that `rgfacl eval --path` and run folders hold."""
    cols = ["t", "x_p", "y_p", "theta_p", "x_e", "y_e", "theta_e", "d"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for row in zip(*(game["path"][c] for c in cols)):
            w.writerow([repr(float(v)) for v in row])
