"""The plate catalogue: one entry per plate, each naming its construction object and its builder.

Builders are imported lazily (``module:function``) so that ``monge list`` stays fast; the
construction objects are light (their drafting and analytic modules load on first use).
"""

from __future__ import annotations

import functools
import importlib
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from constructions.abdel_messih import ABDEL_MESSIH
from constructions.hashish_shebl import HASHISH_SHEBL, TRANSFORM
from constructions.monge_demo import DEMO
from constructions.protocol import Construction
from drafting.core.errors import UserError
from drafting.core.record import record


@record
class PlateDef:
    """One plate: its name, a line about it, the construction whose parameters it takes, the
    builder (``module:function``), the default sheet and whether it has a step series."""

    name: str
    description: str
    construction: Construction | None  #: None: a plate without parameters
    builder: str
    title: str = ""  #: the title block's title
    source: str = ""  #: the title block's source: paper, section, figure
    sheet: str = "A3"
    orientation: str = "landscape"
    series: bool = True
    #: ``module:function`` ``(values) -> Scale``: the scale ``--sheet auto`` wants the plate at,
    #: or larger ("": 1:1)
    full_scale: str = ""
    #: ``module:function`` ``(run, trial) -> probe``: the plate's layout tried on a sheet without
    #: building the plate, for ``--sheet auto`` (see :data:`plates.build.Probe`; "": none)
    probe: str = ""
    #: parameters the plate takes (its construction's) but does not draw: given, they are
    #: refused with ``not_drawn_why``
    not_drawn: tuple[str, ...] = ()
    not_drawn_why: str = ""
    #: a pictorial figure of a paper's equations (no drawing, no readings): built from the
    #: analytic module. Every other plate is built with the analytic solution out of reach
    #: (:func:`plates.options.make_plate`)
    from_equations: bool = False

    def specs(self) -> Any:
        """The parameters the plate takes: its builder module's ``SPECS`` where it has more keys
        than its construction (a net's overlay), else ``None`` (the construction's)."""
        module = importlib.import_module(self.builder.partition(":")[0])
        return getattr(module, "SPECS", None)

    def load(self) -> Callable[..., Any]:
        """The builder ``(values, sheet, scale, title_block) -> Plate``."""
        builder = hook(self.builder)
        if self.builder == GENERIC:
            return functools.partial(builder, self.construction)
        return builder


def hook(spec: str) -> Callable[..., Any]:
    """The function a ``module:function`` names, its module imported now."""
    module, _, func = spec.partition(":")
    f: Callable[..., Any] = getattr(importlib.import_module(module), func)
    return f


#: the plate of any construction that has no plate of its own (:mod:`plates.generic`)
GENERIC = "plates.generic:build"


def generic_def(c: Construction) -> PlateDef:
    """The generic plate of construction ``c``: the drawing, the results table, the title block."""
    return PlateDef(
        c.name,
        c.description,
        c,
        GENERIC,
        title=c.title or c.description,
        source=c.source,
        sheet=c.layout.sheet,
        orientation=c.layout.orientation,
    )


#: the image net is the photograph's own net, which distortion does not change (it corrects the
#: map: §IV)
_NOT_IN_IMAGE_NET = ("distortion", "exaggerate")
_NOT_IN_IMAGE_NET_WHY = (
    "distortion and exaggerate correct the map (abdel-messih-map-net), not the image net; leave them out"
)

_PAPERS: dict[str, PlateDef] = {
    p.name: p
    for p in (
        PlateDef(
            "hashish-shebl",
            "Hashish & Shebl Fig. 5: c, P1, (x1, y1) and θ in nine steps (A3)",
            HASHISH_SHEBL,
            "plates.hashish_shebl:build",
            title="Orientation of a tilted photograph",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §3.2, Fig. 5",
            probe="plates.hashish_shebl:layout_probe",
        ),
        PlateDef(
            "demo",
            "Kernel demo: true length of a line, line ∩ plane, rabatment of a plane about its trace",
            DEMO,
            "plates.demo:build",
            title="True length, piercing point, rabatment",
            source="Monge, Géométrie descriptive (1799)",
        ),
        PlateDef(
            "abdel-messih-axes",
            "Abdel-Messih §III: the axes of the map ellipse of a circle k′, steps i)–v), and a ray (A2)",
            ABDEL_MESSIH,
            "plates.abdel_messih:build_axes",
            title="Axes of the map ellipse of an image circle",
            source="Abdel-Messih, Projective nets, §III, Fig. 2",
            sheet="A2",
        ),
        PlateDef(
            "abdel-messih-image-net",
            "Abdel-Messih: the image net at 1:1, rays through H′ and circles, 23 × 23 cm frame (A3)",
            ABDEL_MESSIH,
            "plates.abdel_messih:build_image_net",
            title="Projective net of the image",
            source="Abdel-Messih, Projective nets, §III, Fig. 3",
            orientation="portrait",
            series=False,
            not_drawn=_NOT_IN_IMAGE_NET,
            not_drawn_why=_NOT_IN_IMAGE_NET_WHY,
        ),
        PlateDef(
            "abdel-messih-image-net-overlay",
            "Abdel-Messih: the image net at 1:1 on a transparent background, to print on film (A3)",
            ABDEL_MESSIH,
            "plates.abdel_messih:build_image_net_overlay",
            title="Projective net of the image",
            source="Abdel-Messih, Projective nets, §III, Fig. 3",
            orientation="portrait",
            series=False,
            not_drawn=_NOT_IN_IMAGE_NET,
            not_drawn_why=_NOT_IN_IMAGE_NET_WHY,
        ),
        PlateDef(
            "abdel-messih-map-net",
            "Abdel-Messih: the map net at 1 : h/(n c), rays through H and ellipses, distortion (A1)",
            ABDEL_MESSIH,
            "plates.abdel_messih:build_map_net",
            title="Projective net of the map",
            source="Abdel-Messih, Projective nets, §III–IV, Fig. 3",
            sheet="A1",
            series=False,
            full_scale="plates.abdel_messih.map_net:full_scale",
        ),
        # pictorial figures (plates.figures): sheet "" = a figure without a sheet unless --sheet
        PlateDef(
            "hashish-shebl-fig1",
            "Figure: Hashish & Shebl Fig. 1, the frame: O, Z, camera axis, π with N_a, π1 with L, ρ with A, B",
            TRANSFORM,
            "plates.figures:build_hs_fig1",
            title="The frame of reference",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §2.1, Fig. 1",
            sheet="",
            series=False,
            from_equations=True,
        ),
        PlateDef(
            "hashish-shebl-fig2",
            "Figure: Hashish & Shebl Fig. 2, the trace triangle MVT of π, γ and N_a",
            TRANSFORM,
            "plates.figures:build_hs_fig2",
            title="The trace triangle of the terrain plane",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §2.3, Fig. 2",
            sheet="",
            series=False,
            from_equations=True,
        ),
        PlateDef(
            "hashish-shebl-fig3",
            "Figure: Hashish & Shebl Fig. 3, the image plane ρ with x, y and x1, y1, A, B, P1, θ",
            HASHISH_SHEBL,
            "plates.figures:build_hs_fig3",
            title="The image coordinate systems",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §2.2, §2.4, Fig. 3",
            sheet="",
            series=False,
            from_equations=True,
        ),
        PlateDef(
            "hashish-shebl-fig4",
            "Figure: Hashish & Shebl Fig. 4, the cylinder about OA, the line OP, P1, A, c, r",
            HASHISH_SHEBL,
            "plates.figures:build_hs_fig4",
            title="The analytical solution: cylinder and line",
            source="Hashish & Shebl (1989), Alexandria Eng. J., §3.1, Fig. 4",
            sheet="",
            series=False,
            from_equations=True,
        ),
        PlateDef(
            "abdel-messih-fig1",
            "Figure: Abdel-Messih Fig. 1, oblique image over a horizontal terrain: O, N, H, H′, P, P′",
            ABDEL_MESSIH,
            "plates.figures:build_am_fig1",
            title="Oblique image over a horizontal terrain",
            source="Abdel-Messih, Projective nets, §II, Fig. 1",
            sheet="",
            series=False,
            from_equations=True,
        ),
        PlateDef(
            "abdel-messih-fig2",
            "Figure: Abdel-Messih Fig. 2, the circle k′ and the ellipse k: A1, A2, M, B and their images",
            ABDEL_MESSIH,
            "plates.figures:build_am_fig2",
            title="The circle k′ and its map, the ellipse k",
            source="Abdel-Messih, Projective nets, §III, Fig. 2",
            sheet="",
            series=False,
            from_equations=True,
        ),
    )
}


def _generic_plates() -> dict[str, PlateDef]:
    """A generic plate for every construction that can be drawn and has none of its own (the
    classic problems, and those of installed distributions): named like the construction, after
    the papers' plates."""
    from constructions.registry import all_constructions

    named = {p.construction.name for p in _PAPERS.values() if p.construction is not None}
    return {
        c.name: generic_def(c)
        for c in all_constructions().values()
        if c.draft is not None and c.name not in named and c.name not in _PAPERS
    }


class Catalogue(Mapping[str, PlateDef]):
    """The plates by name: the papers' plates, then a generic plate for every built-in
    construction without one. The generic ones are made on first need (iterating, or a name not
    among the papers'), so that building a paper's plate imports no classic construction."""

    def __init__(self, papers: dict[str, PlateDef], generic: dict[str, PlateDef] | None = None) -> None:
        """``generic``: the plates after the papers' (default: one per built-in construction)."""
        self._papers = papers
        self._all: dict[str, PlateDef] | None = None if generic is None else {**papers, **generic}

    def _full(self) -> dict[str, PlateDef]:
        if self._all is None:
            self._all = {**self._papers, **_generic_plates()}
        return self._all

    def __getitem__(self, name: str) -> PlateDef:
        got = self._papers.get(name)
        return got if got is not None else self._full()[name]

    def __contains__(self, name: object) -> bool:
        return name in self._papers or name in self._full()

    def __iter__(self) -> Iterator[str]:
        return iter(self._full())

    def __len__(self) -> int:
        return len(self._full())

    def number(self, name: str) -> int:
        """The plate's place in the catalogue, from 1 (its drawing number)."""
        order = self._papers if name in self._papers else self._full()
        return list(order).index(name) + 1


PLATES = Catalogue(_PAPERS)


def plate(name: str) -> PlateDef:
    if name not in PLATES:
        from plates.odd_input import did_you_mean

        raise UserError(
            f"unknown plate {name!r}{did_you_mean(name, PLATES)} choose one of: {', '.join(PLATES)} "
            "(see 'monge list')"
        )
    return PLATES[name]
