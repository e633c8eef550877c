"""The constructions of the two seed papers, one package each.

Each ``solver`` module named here exports the same small interface, used by the CLI:

- ``NAME``, ``DESCRIPTION``: the construction's name for ``monge solve NAME`` and one line about it;
- ``SPECS``: a tuple of :class:`drafting.params.Spec`, defaults being the paper's example;
- ``validate(values) -> None``: cross-parameter checks, raising :class:`drafting.errors.ParamError`;
- ``solve(values) -> dict``: the analytic solution, JSON-ready (lists, floats, strings);
- ``table(result) -> str``: the same as a human-readable table.

Modules are imported lazily, so that ``monge solve`` loads only what it needs.
"""

from __future__ import annotations

import importlib
from types import ModuleType

SOLVERS: dict[str, tuple[str, str]] = {
    "hashish-shebl": (
        "constructions.hashish_shebl.solver",
        "Hashish & Shebl (1989): focal length c, image point P1, (x1, y1) and swing θ of a tilted photo",
    ),
    "hashish-shebl-transform": (
        "constructions.hashish_shebl.transform",
        "Hashish & Shebl (1989) §2.3–2.4: ground point on the terrain plane π ↔ image coordinates",
    ),
    "abdel-messih": (
        "constructions.abdel_messih.solver",
        "Abdel-Messih: projective nets (rays and ellipses) corrected for radial distortion",
    ),
}


def load(name: str) -> ModuleType:
    """Import the solver module of construction ``name`` (a key of :data:`SOLVERS`)."""
    return importlib.import_module(SOLVERS[name][0])
