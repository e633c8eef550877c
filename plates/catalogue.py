"""The plate catalogue: one entry per plate, each naming its construction and its builder.

Builders are imported lazily (``module:function``) so that ``monge list`` stays fast.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from drafting.errors import UserError


@dataclass(frozen=True, slots=True)
class PlateDef:
    """One plate: its name, a line about it, the construction whose parameters it takes, the
    builder (``module:function``), the default sheet and whether it has a step series."""

    name: str
    description: str
    construction: str
    builder: str
    title: str = ""  #: the title block's title
    source: str = ""  #: the title block's source: paper, section, figure
    sheet: str = "A3"
    orientation: str = "landscape"
    series: bool = True

    def load(self) -> Callable[..., Any]:
        module, _, func = self.builder.partition(":")
        return getattr(importlib.import_module(module), func)


PLATES: dict[str, PlateDef] = {
    p.name: p
    for p in (
        PlateDef(
            "hashish-shebl",
            "Hashish & Shebl Fig. 5: c, P1, (x1, y1) and θ in nine steps (A3)",
            "hashish-shebl",
            "plates.hashish_shebl:build",
            title="Orientation of a tilted photograph",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §3.2, Fig. 5",
        ),
        PlateDef(
            "demo",
            "Kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace",
            "",
            "plates.demo:build",
            title="True length, piercing point, rabatment",
            source="Monge, Géométrie descriptive (1799): classical constructions",
        ),
    )
}

#: ``monge check NAME`` and ``monge protocol NAME``: construction → ``module:function``
CHECKS = {"hashish-shebl": "constructions.hashish_shebl.check:check"}
PROTOCOLS = {"hashish-shebl": "constructions.hashish_shebl.check:protocol_text"}


def _hook(table: dict[str, str], name: str, what: str) -> Callable[..., Any]:
    if name not in table:
        raise UserError(f"no {what} for {name!r}; available: {', '.join(table)}")
    module, _, func = table[name].partition(":")
    return getattr(importlib.import_module(module), func)


def checker(name: str) -> Callable[..., Any]:
    return _hook(CHECKS, name, "graphical check")


def protocol(name: str) -> Callable[..., Any]:
    return _hook(PROTOCOLS, name, "construction protocol")


def plate(name: str) -> PlateDef:
    if name not in PLATES:
        raise UserError(f"unknown plate {name!r}; choose one of: {', '.join(PLATES)} (see 'monge list')")
    return PLATES[name]
