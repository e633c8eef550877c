"""Monge from Python: the one way in, under the command line, the worksheets and a notebook.

:func:`make` builds one plate in memory (a catalogue name, or a construction file
``./mine.py``), with the plate's parameters as keywords; :class:`Plate` shows itself in Jupyter,
gives its readings (:attr:`Plate.results`), checks them against the analytic solution
(:meth:`Plate.check`) and saves itself in the format its file name says (:meth:`Plate.save`).
:func:`build` writes the files of several plates at once, as ``monge build`` does. Bad values
raise :class:`~drafting.core.errors.UserError`, a :class:`ValueError`, with the one-line message
the command line prints.

Example (the paper's own data, then a teacher's):

>>> from plates import api
>>> hs = api.make("hashish-shebl")
>>> round(hs.results["c"], 3)
24.976
>>> round(api.make("hashish-shebl", nu=55, phi=50).results["theta_deg"], 3)
0.197
>>> try:
...     api.make("hashish-shebl", nu=20)
... except ValueError as error:  # the command line's one line
...     print(str(error).split(":")[0])
parameter phi=40
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from drafting.core.errors import UserError
from drafting.core.record import replace
from plates.build import BuildSpec, Common, build_files, common_options, plate_def, prepare

if TYPE_CHECKING:
    from drafting.sheet.plate import Plate as SheetPlate
    from plates.catalogue import PlateDef
    from plates.options import Options

__all__ = ["Plate", "build", "catalogue", "make", "run"]


def catalogue() -> list[str]:
    """The names of the catalogue's plates, in its order (``monge list``)."""
    from plates.catalogue import PLATES

    return list(PLATES)


def _spec(
    *,
    sheet: str | None,
    orientation: str | None,
    scale: str,
    width: str | float | None,
    zones: bool,
    title: str | None,
    author: str | None,
    institution: str | None,
    date: str | None,
    params_file: str | os.PathLike[str] | None,
    params: Mapping[str, Any],
    **more: Any,
) -> BuildSpec:
    """The :class:`BuildSpec` of the API's keywords, spelled as the command line's options."""
    return BuildSpec(
        values=tuple(params.items()),
        params_file=None if params_file is None else os.fspath(params_file),
        sheet=sheet.upper() if sheet else None,
        orientation=orientation.lower() if orientation else None,
        zones=zones,
        scale=scale,
        width=f"{width}mm" if isinstance(width, (int, float)) else width,
        title=title,
        author=author,
        institution=institution,
        date=date,
        **more,
    )


def _details(text: str) -> str:
    """``details``: ``"auto"`` (ISO detail views where labels crowd) or ``"none"``."""
    if text.lower() not in ("auto", "none"):
        raise UserError(f"details {text!r}: allowed are auto (detail views where labels crowd) or none")
    return text.lower()


class Plate:
    """One plate built in memory: its definition, the parameter values, the sheet's plate.

    Nothing is written until :meth:`save`. ``results`` are the readings on the sheet (the
    graphical results); :meth:`check` compares them with the analytic solution and, with a
    ``pencil``, re-draws the construction by hand ``samples`` times.
    """

    def __init__(
        self,
        definition: PlateDef,
        values: dict[str, Any],
        options: Options,
        plate: SheetPlate,
        note: str = "",
    ) -> None:
        self.definition = definition
        self.values = values
        self.options = options
        self.plate = plate
        #: with ``sheet="auto"``: which sheet was chosen and what was tried before it
        self.note = note
        self._cache: dict[str, Any] = {}

    @property
    def name(self) -> str:
        return self.definition.name

    def __repr__(self) -> str:
        sheet = self.plate.sheet
        on = f"{sheet.size} {sheet.orientation}" if self.plate.figure is None else "a figure"
        return f"<Plate {self.name}: {on} at {self.plate.scale.text}, {len(self.plate.steps)} steps>"

    @property
    def results(self) -> dict[str, float]:
        """The results read on the sheet (``"c"``, ``"P1.X"`` …): the graphical path, drawn
        exactly on the plate's frame; ``{}`` for a plate whose construction is not drawn."""
        if "results" not in self._cache:
            from constructions.protocol import flat

            c = self.definition.construction
            if c is None or c.draft is None:
                self._cache["results"] = {}
            else:
                frame = c.frame(self.values, self.options.scale)
                self._cache["results"] = flat(c.run(self.values, frame)[1])
        got: dict[str, float] = dict(self._cache["results"])
        return got

    def check(self, pencil: float | None = None, samples: int = 1000, seed: int = 0) -> Any:
        """The check of ``monge check``: graphical against analytic (``.table()``, ``.as_json()``);
        with ``pencil`` σ (sheet mm) > 0 also the Monte Carlo of ``samples`` hand drawings."""
        from constructions.checking import check

        c = self.definition.construction
        if c is None or c.draft is None:
            raise UserError(f"plate {self.name} draws no construction to check")
        if pencil is not None and not (pencil >= 0 and pencil != float("inf")):
            raise UserError(
                f"pencil {pencil}: the pencil's σ must be a finite number ≥ 0 (sheet mm, e.g. 0.2)"
            )
        from plates.cli_args import MAX_SAMPLES

        if not 1 <= samples <= MAX_SAMPLES:
            raise UserError(f"samples {samples}: allowed are 1 to {MAX_SAMPLES} noisy drawings")
        scale = self.options.scale.text if self.options.scale is not None else None
        from plates.values import drawing

        with drawing({}, scale=scale or ""):
            return check(c, self.values, pencil=pencil, samples=samples, seed=seed, scale=scale)

    def protocol(self) -> str:
        """The construction protocol in words, as ``monge protocol`` prints it."""
        from plates.files import protocol_text

        return protocol_text(self.plate.steps)

    def render(self, fmt: str, *, dpi: int = 150, steps: bool = False) -> dict[str, bytes | str]:
        """The plate's files in format ``fmt`` as file name → content (``steps``: the step series)."""
        from drafting.render import build_outputs
        from plates.build import parse_formats

        (fmt,) = parse_formats(fmt)
        return build_outputs(self.plate, self.name, (fmt,), dpi=dpi, series=steps)

    def svg(self) -> str:
        """The plate as an SVG document."""
        data = self.render("svg")[f"{self.name}.svg"]
        return data if isinstance(data, str) else data.decode("utf-8")

    def _repr_svg_(self) -> str:  # Jupyter shows the plate
        return self.svg()

    def save(self, path: str | os.PathLike[str], *, dpi: int = 150) -> Path:
        """Write the plate to ``path`` in the format its suffix names (``.svg``, ``.pdf``,
        ``.png``, ``.html``, ``.dxf`` or an installed backend's), atomically; returns the path."""
        from drafting.render import all_backends
        from plates.output import write_all

        target = Path(path)
        by_suffix: dict[str, str] = {}
        for name, b in all_backends().items():
            by_suffix.setdefault(b.suffix, name)  # .tex is the document, not the slides
        fmt = by_suffix.get(target.suffix.lower())
        if fmt is None:
            raise UserError(
                f"{target}: the suffix {target.suffix or '(none)'} names no format; "
                f"use one of {', '.join(sorted(by_suffix))}"
            )
        files = self.render(fmt, dpi=dpi)
        data = files.get(f"{self.name}{target.suffix.lower()}")
        if data is None or len(files) != 1:
            raise UserError(f"{target}: format {fmt} writes {len(files)} files; use build() for it")
        write_all({target: data})
        return target


def make(
    name: str,
    *,
    sheet: str | None = None,
    orientation: str | None = None,
    scale: str = "auto",
    width: str | float | None = None,
    zones: bool = False,
    details: str = "auto",
    title: str | None = None,
    author: str | None = None,
    institution: str | None = None,
    date: str | None = None,
    params_file: str | os.PathLike[str] | None = None,
    **params: Any,
) -> Plate:
    """The plate ``name`` (a catalogue name, or a construction file ``./mine.py``) built in
    memory with the parameters ``params`` (``nu=35``, ``P=(40, 30, 42.5)``) over those of
    ``params_file`` (TOML). ``sheet``: ``"A4"`` … ``"A0"`` or ``"auto"``; ``scale``: ``"auto"``,
    ``"1:2"``; ``width``: a figure's width in mm; ``details``: ``"auto"`` or ``"none"`` (ISO
    detail views where labels crowd); the title block's fields as keywords."""
    spec = _spec(
        sheet=sheet,
        orientation=orientation,
        scale=scale,
        width=width,
        zones=zones,
        title=title,
        author=author,
        institution=institution,
        date=date,
        params_file=params_file,
        params=params,
        details=_details(details),
    )
    pdef = plate_def(name)
    common: Common = common_options(spec, out=False)
    made = prepare(pdef, spec, common)
    opts = made.options if made.choice is None else replace(made.options, sheet=made.choice.sheet)
    return Plate(pdef, made.values, opts, made.plate, made.choice.note() if made.choice else "")


def build(
    names: str | Iterable[str],
    out: str | os.PathLike[str] = "plates/out",
    *,
    formats: str | Sequence[str] = ("svg", "pdf", "png"),
    jobs: int = 1,
    steps: bool = False,
    dpi: int = 150,
    report: bool = False,
    tile: str | None = None,
    sheet: str | None = None,
    orientation: str | None = None,
    scale: str = "auto",
    width: str | float | None = None,
    zones: bool = False,
    details: str = "auto",
    title: str | None = None,
    author: str | None = None,
    institution: str | None = None,
    date: str | None = None,
    params_file: str | os.PathLike[str] | None = None,
    **params: Any,
) -> list[Path]:
    """Build the plates ``names`` into the folder ``out`` as ``monge build`` does (all files
    written or none); returns the paths written, sorted. With several plates each takes the
    options that apply to it, and ``jobs`` processes build them side by side. ``tile``:
    ``"A4"`` or ``"A3"`` adds ``PLATE-tiles.pdf``, the drawing at full scale over such pages."""
    listed = [names] if isinstance(names, str) else list(names)
    if not listed:
        raise UserError("build: name at least one plate (plates.api.catalogue() lists them)")
    spec = _spec(
        sheet=sheet,
        orientation=orientation,
        scale=scale,
        width=width,
        zones=zones,
        title=title,
        author=author,
        institution=institution,
        date=date,
        params_file=params_file,
        params=params,
        formats=(formats,) if isinstance(formats, str) else tuple(formats),
        dpi=dpi,
        out=os.fspath(out),
        steps=steps,
        report=report,
        every=len(listed) > 1,
        jobs=jobs,
        details=_details(details),
        tile=tile.upper() if tile else None,
    )
    return run(listed, spec)


def run(names: Sequence[str], spec: BuildSpec) -> list[Path]:
    """Build the plates ``names`` as ``spec`` says and write their files atomically (all or
    none): ``monge build``. The paths written, sorted."""
    from plates.files import write

    files: Mapping[Path, bytes | str] = build_files(names, spec)
    write(files)
    return sorted(files)
