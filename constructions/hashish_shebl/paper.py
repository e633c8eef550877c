"""The values Hashish & Shebl (1989) print for their worked example (§3.2, the table of §3.3).

Data, not a solution: the plate shows them beside the readings for the paper's own example, and
``monge solve`` adds them to its output; neither needs the analytic module for that.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.hashish_shebl.params import SPECS

# §3.3, the comparison table, exactly as printed.
PAPER: dict[str, dict[str, Any]] = {
    "analytical": {
        "c": 24.975,
        "P1": [-24.734, -18.55, 46.549],
        "x1": 13.226,
        "y1": -12.634,
        "theta_deg": 19 + 59 / 60 + 53 / 3600,
        "theta": "19°59′53″",
    },
    "graphical": {
        "c": 24.9,
        "P1": [-24.72, -18.52, 46.56],
        "x1": 13.25,
        "y1": -12.62,
        "theta_deg": 19.80,
        "theta": "19°48′",
    },
}


def is_example(values: Mapping[str, Any]) -> bool:
    """Whether ``values`` are the paper's worked example (every parameter at its default)."""
    return all(values[s.key] == s.default for s in SPECS)
