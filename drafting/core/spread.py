"""The spread of a pencil Monte Carlo: mean, standard deviation and the central 95 % interval.

Plain Python (no numpy): ``monge check`` summarises a few thousand numbers, and importing numpy
would cost more than the arithmetic.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


def quantile(sorted_xs: list[float], q: float) -> float:
    """Linear-interpolated quantile of sorted data (numpy's default method)."""
    pos = q * (len(sorted_xs) - 1)
    i = math.floor(pos)
    j = min(i + 1, len(sorted_xs) - 1)
    return sorted_xs[i] + (sorted_xs[j] - sorted_xs[i]) * (pos - i)


def summary(values: Iterable[float]) -> dict[str, float | list[float]]:
    """``{"mean", "std" (n − 1), "ci95": [2.5 %, 97.5 %]}`` of the values (at least one)."""
    xs = sorted(values)
    n = len(xs)
    if n == 0:
        raise ValueError("no values to summarise")
    mean = sum(xs) / n
    std = math.sqrt(sum((x - mean) ** 2 for x in xs) / (n - 1)) if n > 1 else 0.0
    return {"mean": mean, "std": std, "ci95": [quantile(xs, 0.025), quantile(xs, 0.975)]}
