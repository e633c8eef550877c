"""The construction protocol: one object per construction, the single extension point of Monge.

A construction is a :class:`Construction`: its name and one line about it, its parameters
(:class:`constructions.params.Spec`: kind, default, range, unit, help), a cross-parameter
``validate``, the graphical path ``draft(values, frame, pencil) -> (steps, results)``, an
optional analytic ``solve(values) -> dict``, and the :class:`Layout` it is drawn on, so that the
plate and ``monge check`` draft on one frame at one scale.

A package in :mod:`constructions` exports its constructions as ``CONSTRUCTIONS`` (a tuple) in its
``__init__``; an installed distribution exports them through the entry-point group
``monge.constructions``; a file passed as ``./my_construction.py`` defines them at top level
(see :mod:`constructions.registry`). Heavy modules are referenced with :func:`lazy`, so that
listing the constructions imports none of their drafting or analytic code.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from constructions.lazy import lazy as lazy
from constructions.params import Spec
from drafting.core.record import field, record

if TYPE_CHECKING:  # the kernel's drafting modules are imported when a construction is drawn
    from drafting.dg.monge import MongeFrame
    from drafting.sheet import Rect, Scale, Sheet
    from drafting.sheet.layout import Placed
    from drafting.tools.instruments import Pencil
    from drafting.tools.steps import Step

Values = Mapping[str, Any]
#: the graphical path: the steps drawn on ``frame`` and the results read on the sheet
Draft = Callable[[Values, "MongeFrame", "Pencil"], tuple[tuple["Step", ...], Mapping[str, Any]]]
Solve = Callable[[Values], dict[str, Any]]


def no_check(values: Values) -> None:
    """The default ``validate``: the parameter specs' own ranges suffice."""


@record
class Result:
    """A quantity read on the sheet and compared with the analytic solution.

    ``key`` is a flat key of the draft's and the solve's results (``"c"``, ``"P1.X"``: component
    X of the vector ``P1``); ``unit`` is ``""`` for model units or ``"deg"``.

    The value is a reading: :meth:`Construction.run` takes it from the reading ``reading``
    (default: the key, or ``X_P`` for ``P.X``), or computes the declared ``formula`` of readings
    (the tiny language of :mod:`constructions.expr`: ``"0.5*c*h_c"``, ``"abs(alpha)"``), whatever
    number the draft returned for it.
    """

    key: str
    unit: str = ""
    label: str = ""  #: as printed on the plate (``"x₁"``); empty: the key
    reading: str = ""  #: the name of the reading it is; empty: :meth:`reading_name`
    formula: str = ""  #: a formula of readings it is computed by, instead of one reading

    def reading_name(self) -> str:
        """The reading this result is (``P.X`` → ``X_P``), unless it has a formula."""
        if self.reading:
            return self.reading
        name, dot, axis = self.key.rpartition(".")
        return f"{axis}_{name}" if dot and axis in ("X", "Y", "Z") else self.key


def point_results(*names: str) -> tuple[Result, ...]:
    """The coordinates of points read as results: ``P.X``, ``P.Y``, ``P.Z`` labelled X_P, Y_P, Z_P."""
    return tuple(Result(f"{n}.{a}", label=f"{a}_{n}") for n in names for a in "XYZ")


def rejection_sample(
    rng: random.Random,
    draw: Callable[[random.Random], dict[str, Any] | None],
    keep: Callable[[dict[str, Any]], bool],
) -> dict[str, Any]:
    """Values drawn by ``draw(rng)`` (``None``: ill-conditioned) until ``keep(values)`` holds: the
    loop of a sampler that rejects and draws again."""
    while True:
        values = draw(rng)
        if values is not None and keep(values):
            return values


def sample_points(
    rng: random.Random,
    names: str,
    point: Callable[[random.Random], tuple[float, float, float]],
    conditioned: Callable[..., bool],
    keep: Callable[[dict[str, Any]], bool],
) -> dict[str, Any]:
    """Given points named by the letters of ``names``, each drawn by ``point(rng)``, until
    ``conditioned(*points as numpy vectors)`` and ``keep(values)`` hold."""
    import numpy as np

    def draw(rng: random.Random) -> dict[str, Any] | None:
        pts = [point(rng) for _ in names]
        return dict(zip(names, pts, strict=True)) if conditioned(*(np.array(p) for p in pts)) else None

    return rejection_sample(rng, draw, keep)


@record
class Layout:
    """How a construction is drawn on a sheet: the default sheet, the room kept beside the
    drawing for the results table, which views move with the plan, and whether only the points
    are fitted (long lines cut at the drawing's edge). ``scratch``: the frame's origin (x0,
    y_elev, y_plan) at a forced scale, where no fitting is needed (``monge check --scale``)."""

    sheet: str = "A3"
    orientation: str = "landscape"
    table_w: float = 112.0
    plan_views: tuple[str, ...] = ("plan",)
    fit_points: bool = False
    tall: bool = True  #: the table as a column of the full height beside the drawing
    #: the drawing fitted into the frame less the title block and a ``table_w`` × ``table_h``
    #: table in a corner (:func:`drafting.sheet.free_layout.place_free`, the Hashish & Shebl plate's layout)
    free: bool = False
    table_h: float = 0.0
    scratch: tuple[float, float, float] = (200.0, 150.0, 150.0)

    def sheet_of(self, sheet: Sheet | None = None) -> Sheet:
        from drafting.sheet import Sheet

        return sheet if sheet is not None else Sheet(self.sheet, self.orientation)  # type: ignore[arg-type]


@record
class Construction:
    """One construction; see the module docstring.

    ``draft`` is ``None`` for a construction that has only an analytic solution (it can be
    solved, not built or checked). ``solve`` is ``None`` for one without an analytic solution:
    it still builds, and ``monge check`` checks its readings for consistency (the same drawing
    at two scales reads the same). ``given`` turns the values into the given data the plate
    lists (name → value), ``sample(rng)`` returns valid, well-conditioned values (worksheets and
    property tests use it). ``check`` and ``protocol_text`` override the generic ones
    (:mod:`constructions.checking`) where a construction reports more.
    """

    name: str
    description: str
    specs: tuple[Spec, ...]
    draft: Draft | None = None
    solve: Solve | None = None
    validate: Callable[[Values], None] = no_check
    table: Callable[[Mapping[str, Any]], str] | None = None  #: the text table of ``solve``'s result
    layout: Layout = field(default_factory=Layout)
    results: tuple[Result, ...] = ()
    sample: Callable[[random.Random], dict[str, Any]] | None = None
    check: Callable[..., Any] | None = None
    title: str = ""  #: the plate's title; empty: the description
    source: str = ""  #: the title block's source: paper, section, figure
    steps_text: Sequence[str] = ()  #: the task in words, one line each (worksheets)

    @property
    def defaults(self) -> dict[str, Any]:
        return {s.key: s.default for s in self.specs}

    def place(self, values: Values, sheet: Sheet | None = None, scale: Scale | None = None) -> Placed:
        """Draft on the frame the plate uses: fitted to ``sheet`` (default: the layout's) beside
        the results table, at ``scale`` (``None``: the largest ISO 5455 scale that fits)."""
        from drafting.sheet.layout import place_monge
        from drafting.tools.instruments import EXACT

        if self.draft is None:
            raise TypeError(f"construction {self.name} has no graphical path")

        def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
            return self.run(values, frame, EXACT)

        if self.layout.free:
            from drafting.sheet.free_layout import place_free

            lay = self.layout
            return place_free(
                run, lay.sheet_of(sheet), lay.table_w, lay.table_h, scale, lay.plan_views
            ).placed
        area = self.drawing_room(self.layout.sheet_of(sheet))
        return place_monge(run, area, scale, self.layout.plan_views, fit_points=self.layout.fit_points)

    def drawing_room(self, sheet: Sheet) -> Rect:
        """The part of the sheet's drawing area the construction is fitted into."""
        from drafting.sheet import Rect, drawing_area
        from drafting.sheet.free_layout import FIT_INSET
        from drafting.sheet.layout import tall_drawing_area

        if self.layout.free:  # fitted into the frame less the title block and a table's corner
            return sheet.frame.inset(FIT_INSET)
        if self.layout.tall:
            return tall_drawing_area(sheet, self.layout.table_w)[0]
        a = drawing_area(sheet)
        return Rect(a.x, a.y, a.w - self.layout.table_w, a.h)

    def fits(self, values: Values, scale: str = "1:1", sheet: Sheet | None = None) -> bool:
        """Whether the whole construction (its auxiliary views too) draws on ``sheet`` (default:
        the layout's) at ``scale``: what a sampler asks of the values it draws."""
        from drafting.core.errors import GeometryError, UserError
        from drafting.sheet import parse_scale

        try:
            self.place(values, sheet, parse_scale(scale))
        except (UserError, GeometryError):
            return False
        return True

    def frame(self, values: Values, scale: Scale | None = None) -> MongeFrame:
        """The frame of ``monge check`` and ``monge protocol``: the plate's at ``None`` (auto), a
        scratch frame at a forced scale."""
        from drafting.dg.monge import MongeFrame

        if scale is None:
            return self.place(values).frame
        x0, ye, yp = self.layout.scratch
        return MongeFrame(x0, ye, yp, scale.model_per_mm)

    @classmethod
    def from_package(cls, package: Any, **fields: Any) -> Construction:
        """The construction of a package whose modules follow the convention of
        :mod:`constructions.package` (``params``, ``construction:draft``, ``analytic:solve``,
        ``validate:validate``, ``sampler:sample``); keywords add the other fields."""
        from constructions.package import from_package

        made: Construction = from_package(cls, package, **fields)
        return made

    def run(
        self, values: Values, frame: MongeFrame, pencil: Pencil | None = None
    ) -> tuple[tuple[Step, ...], Mapping[str, Any]]:
        """Draft on ``frame`` (exactly, unless a ``pencil`` is given); the results are the
        readings (:class:`Result`), not the numbers the draft returned."""
        from drafting.tools.instruments import EXACT

        if self.draft is None:
            raise TypeError(f"construction {self.name} has no graphical path")
        from constructions.guard import drawing

        with drawing(self.name):
            steps, out = self.draft(values, frame, pencil or EXACT)
        return steps, read_results(self.results, steps, out)


def read_results(results: Sequence[Result], steps: Sequence[Step], out: Mapping[str, Any]) -> dict[str, Any]:
    """The draft's results ``out`` with every declared result replaced by its reading (or its
    formula of readings); a declared result without its reading is left out (the drawing did
    not read it: another kind of section, fewer auxiliary planes)."""
    from constructions.expr import evaluate, names

    read = {r.name: r.value for s in steps for r in s.readings}
    done = {k: (list(v) if isinstance(v, (list, tuple)) else v) for k, v in out.items()}
    for res in results:
        if res.formula:  # left out when a reading it needs was not taken; else it must evaluate
            needed = [n for n in names(res.formula) if n != "abs"]
            value: float | None = evaluate(res.formula, read) if all(n in read for n in needed) else None
        else:
            value = read.get(res.reading_name())
        name, dot, axis = res.key.rpartition(".")
        if dot and axis in "XYZ" and isinstance(done.get(name), list):
            vec = done[name]
            k = "XYZ".index(axis)
            if k < len(vec):
                vec[k] = value
            continue
        if value is None:
            done.pop(res.key, None)
        else:
            done[res.key] = value
    return done


def flat(d: Mapping[str, Any], keys: Sequence[str] | None = None) -> dict[str, float]:
    """``{"c": 1, "P1": [X, Y, Z]}`` → ``{"c": 1, "P1.X": X, "P1.Y": Y, "P1.Z": Z}``; numbers only
    (``None`` and strings are left out); ``keys``: only these top-level keys, in that order."""
    out: dict[str, float] = {}
    for k in keys if keys is not None else list(d):
        v = d.get(k)
        if isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v):
            names = "XYZ" if len(v) <= 3 else [str(i) for i in range(len(v))]
            for axis, x in zip(names, v, strict=False):
                out[f"{k}.{axis}"] = float(x)
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[k] = float(v)
    return out
