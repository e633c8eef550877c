"""A construction from its package's modules, found by convention (:meth:`Construction.from_package`).

A package ``constructions/my_problem/`` (or any importable package) holds:

- ``params.py``: ``NAME``, ``DESCRIPTION``, ``SPECS`` (required), and optionally ``TITLE``,
  ``SOURCE``, ``STEPS_TEXT``, ``RESULTS`` and ``LAYOUT``: light data, read when the package is
  imported;
- ``construction.py`` with ``draft`` (the graphical path), ``analytic.py`` with ``solve``,
  ``validate.py`` with ``validate`` and ``sampler.py`` with ``sample``: each optional, found
  without importing it and imported on first call (:func:`~constructions.protocol.lazy`), so
  that listing the constructions loads no drafting or analytic code.

Keywords override or add any other field of :class:`~constructions.protocol.Construction`.
"""

from __future__ import annotations

import importlib
import os
import sys
from types import ModuleType
from typing import Any

from constructions.lazy import lazy
from drafting.core.errors import UserError

#: field → (module of the package, function in it)
CONVENTION = {
    "draft": ("construction", "draft"),
    "solve": ("analytic", "solve"),
    "validate": ("validate", "validate"),
    "sample": ("sampler", "sample"),
}
#: optional data of ``params.py`` → field
PARAMS_DATA = {
    "TITLE": "title",
    "SOURCE": "source",
    "STEPS_TEXT": "steps_text",
    "RESULTS": "results",
    "LAYOUT": "layout",
}


def _has_module(folders: list[str], module: str) -> bool:
    """Whether the package folders hold ``module`` (a file, or a package), looked up on disk: the
    import system is not asked, so that naming an analytic module loads nothing (and a guard that
    refuses analytic imports while drawing is not tripped)."""
    return any(
        os.path.isfile(os.path.join(f, f"{module}.py"))
        or os.path.isfile(os.path.join(f, module, "__init__.py"))
        for f in folders
    )


def from_package(cls: Any, package: str | ModuleType, **fields: Any) -> Any:
    """The construction (of the class ``cls``: :class:`~constructions.protocol.Construction`) of
    ``package`` (its name or the module), see the module docstring."""
    name = package if isinstance(package, str) else package.__name__
    try:
        params = importlib.import_module(f"{name}.params")
    except ModuleNotFoundError as exc:
        raise UserError(f"package {name}: no params.py with NAME, DESCRIPTION and SPECS ({exc})") from None
    missing = [k for k in ("NAME", "DESCRIPTION", "SPECS") if not hasattr(params, k)]
    if missing:
        raise UserError(f"{name}.params defines no {', '.join(missing)}; a construction needs all three")
    found: dict[str, Any] = {
        field: getattr(params, const) for const, field in PARAMS_DATA.items() if hasattr(params, const)
    }
    folders = list(getattr(sys.modules.get(name) or importlib.import_module(name), "__path__", ()))
    for field, (module, function) in CONVENTION.items():
        if _has_module(folders, module):
            found[field] = lazy(f"{name}.{module}:{function}")
    found.update(fields)
    return cls(name=params.NAME, description=params.DESCRIPTION, specs=tuple(params.SPECS), **found)
