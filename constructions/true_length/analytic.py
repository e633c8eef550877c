"""The exact true length of AB and its angles with H and V (numpy), for ``monge solve`` and
``monge check``. Never imported by :mod:`.construction`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """|AB| (``length_revolution`` and ``length_aux`` are both the true length), the angle α of
    AB with the horizontal plane H and β with the vertical plane V, in degrees (0°–90°), and the
    lengths of the plan and the elevation."""
    a = np.asarray(values["A"], dtype=float)
    b = np.asarray(values["B"], dtype=float)
    ab = b - a
    length = float(np.linalg.norm(ab))
    plan = float(np.hypot(ab[0], ab[1]))
    elevation = float(np.hypot(ab[1], ab[2]))
    return {
        "length_revolution": length,
        "length_aux": length,
        "alpha_deg": math.degrees(math.atan2(abs(float(ab[2])), plan)),
        "beta_deg": math.degrees(math.atan2(abs(float(ab[0])), elevation)),
        "plan_length": plan,
        "elevation_length": elevation,
        "A": [float(v) for v in a],
        "B": [float(v) for v in b],
    }
