"""``--sheet auto`` (:func:`choose_sheet`): the plate built on the ISO sheets of
:func:`auto_sheets`, smallest first, keeping the first on which it comes out at its full scale
(1:1) or larger with every labelled element on the drawing; with ``--scale``, the first that
holds the drawing at that scale. When no sheet up to A0 does, it is a user error that names the
best sheet and scale found and the options that draw it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from drafting.core.errors import UserError
from drafting.core.record import record, replace
from drafting.sheet import PREFERRED, Scale, Sheet, parse_scale
from drafting.sheet.plate import Plate
from drafting.tools.steps import Step
from plates.catalogue import PlateDef, hook
from plates.options import Options, make_plate

if TYPE_CHECKING:
    from drafting.dg.monge import MongeFrame

#: ``--sheet auto`` (the CLI upper-cases keywords)
AUTO = "AUTO"
#: the ISO 216 sizes ``--sheet auto`` tries, smallest first
AUTO_SIZES = ("A4", "A3", "A2", "A1", "A0")


def sheet_text(sheet: Sheet) -> str:
    """``A3 landscape``."""
    return f"{sheet.size} {sheet.orientation}"


def auto_sheets(first: str, only: str | None = None, zones: bool = False) -> tuple[Sheet, ...]:
    """The sheets ``--sheet auto`` tries, in order: A4, A3, A2, A1, A0, each in the plate's own
    orientation ``first`` and then in the other (``only``: ``--orientation``, that one alone).

    The plate's orientation comes first so that a plate keeps the arrangement it was designed
    for when both fit (the papers' plates are landscape but the image net, portrait)."""
    other = "portrait" if first == "landscape" else "landscape"
    orientations = (only,) if only else (first, other)
    return tuple(
        Sheet(size, o, zones=zones)  # type: ignore[arg-type]
        for size in AUTO_SIZES
        for o in orientations
    )


def full_scale(pdef: PlateDef, values: Mapping[str, Any]) -> Scale:
    """The scale ``--sheet auto`` wants a plate at, or larger: its catalogue entry's
    ``full_scale``, else 1:1, the scale of the model (the Abdel-Messih plates' image cm too)."""
    if pdef.full_scale:
        scale: Scale = hook(pdef.full_scale)(values)
        return scale
    return Scale(1.0, "1:1")


def _ratio(scale: Scale) -> float:
    """Model units per sheet mm as the scale's text states them (1:2 → 2): the Abdel-Messih
    plates' scales are in model cm per mm, their text in mm."""
    parsed = parse_scale(scale.text)
    return parsed.model_per_mm if parsed is not None else scale.model_per_mm


def at_least(scale: Scale, full: Scale) -> bool:
    """``scale`` is ``full`` or an enlargement of it."""
    return _ratio(scale) <= _ratio(full) * (1 + 1e-9)


@record
class Trial:
    """One sheet ``--sheet auto`` tried: the scale the plate came out at (``""``: it was not
    drawn, ``error`` says why) and the labelled elements it left outside the drawing."""

    sheet: Sheet
    scale: str
    outside: tuple[str, ...] = ()
    error: str = ""
    holds: bool = False

    def as_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"sheet": sheet_text(self.sheet), "scale": self.scale, "holds": self.holds}
        if self.outside:
            out["outside"] = list(self.outside)
        if self.error:
            out["error"] = self.error
        return out

    def short(self) -> str:
        """``A4 portrait 1:2``, ``A4 portrait 1:1 with h_ρ outside``, ``A4 portrait: does not fit``."""
        if not self.scale:
            return f"{sheet_text(self.sheet)}: does not fit"
        outside = f" with {', '.join(self.outside)} outside" if self.outside else ""
        return f"{sheet_text(self.sheet)} {self.scale}{outside}"


@record
class SheetChoice:
    """What ``--sheet auto`` chose: the sheet, the plate built on it, every sheet tried (the
    chosen one last) and the scale it wanted (``forced``: ``--scale``)."""

    sheet: Sheet
    plate: Plate
    tried: tuple[Trial, ...]
    wanted: str
    forced: bool

    def as_json(self) -> dict[str, Any]:
        return {
            "size": self.sheet.size,
            "orientation": self.sheet.orientation,
            "chosen_by": "--sheet auto",
            "wanted": ("" if self.forced else "at least ") + self.wanted,
            "tried": [t.as_json() for t in self.tried],
        }

    def note(self) -> str:
        """``A3 landscape at 1:1 (A4 landscape 1:2, A4 portrait 1:2)``."""
        before = self.tried[:-1]
        listed = ", ".join(t.short() for t in before)
        if len(before) > 2 and not any(t.scale for t in before):
            listed = f"it does not fit the {len(before)} sheets before"
        return f"{sheet_text(self.sheet)} at {self.plate.scale.text}" + (f" ({listed})" if listed else "")


#: what ``--sheet auto`` tries on a sheet before it builds the plate there: the layout alone,
#: its scale and the labelled lines it leaves wholly outside (``--scale``: at that scale)
Probe = Callable[[Sheet, Scale | None], tuple[Scale, tuple[str, ...]]]


def _drafted(pdef: PlateDef, values: Mapping[str, Any]) -> tuple[frozenset[str] | None, Probe | None]:
    """For a construction whose layout fits its points and cuts its lines at the drawing's
    edge (``fit_points``, :func:`drafting.sheet.layout.clip_steps`), drafted once on the trial frame:
    its labels (a labelled line wholly outside the drawing is dropped from the plate, so a label
    drafted here and absent from the plate is outside) and, for a plate whose catalogue entry
    names one (the Hashish & Shebl plate: its notes redraw the construction 30 times and its
    step numbers are placed like labels), the probe of its layout, from this one trial drawing.
    ``(None, None)`` for the other plates, whose every element stays on the plate."""
    c = pdef.construction
    if c is None or c.draft is None or not c.layout.fit_points:
        return None, None
    from drafting.sheet.layout import TRIAL_FRAME
    from drafting.tools.instruments import EXACT

    draft = c.draft

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return draft(dict(values), frame, EXACT)

    trial = run(TRIAL_FRAME)[0]
    labels = frozenset(e.label for s in trial for e in s.elements if e.label)
    return labels, (hook(pdef.probe)(run, trial) if pdef.probe else None)


@record
class _Unlabelled:
    """A layout without labels: the legibility report's ``outside`` reads the plate's elements
    only, so the sheets tried need not place their labels (the chosen one is laid out when it
    is rendered)."""

    labels: dict[str, Any]


def _outside(p: Plate, drafted: frozenset[str] | None) -> tuple[str, ...]:
    """The labelled elements the plate does not show on its drawing: dropped at the drawing's
    edge (see :func:`_drafted`) or, in the legibility report, wholly outside it."""
    shown = {e.label for s in p.steps for e in s.elements if e.label}
    dropped = sorted(drafted - shown) if drafted is not None else []
    if dropped:
        return tuple(dropped)
    from drafting.sheet.legibility import report

    return report(p, _Unlabelled({})).outside


def _try(
    pdef: PlateDef,
    values: dict[str, Any],
    opts: Options,
    full: Scale,
    drafted: frozenset[str] | None,
    probe: Probe | None = None,
) -> tuple[Plate | None, Trial]:
    """The plate built on ``opts.sheet`` and whether it holds: at ``opts.scale`` (forced) or at
    ``full`` or larger, every labelled element on the drawing. With a ``probe`` the plate is
    built only where its layout holds (and checked again, built)."""
    assert opts.sheet is not None
    try:
        if probe is not None:
            scale, outside = probe(opts.sheet, opts.scale)
            if opts.scale is None and not at_least(scale, full):
                return None, Trial(opts.sheet, scale.text)
            if outside:
                return None, Trial(opts.sheet, scale.text, outside)
        p = make_plate(pdef, values, opts)
    except UserError as exc:  # it does not fit this sheet (at the forced scale)
        return None, Trial(opts.sheet, "", error=" ".join(str(exc).split()))
    if opts.scale is None and not at_least(p.scale, full):
        return p, Trial(opts.sheet, p.scale.text)  # too small: no need to look for what is outside
    outside = _outside(p, drafted)
    return p, Trial(opts.sheet, p.scale.text, outside, holds=not outside)


def choose_sheet(pdef: PlateDef, values: dict[str, Any], opts: Options, only: str | None) -> SheetChoice:
    """``--sheet auto``: the first sheet of :func:`auto_sheets` on which the plate holds (see
    :func:`_try`). A sheet on which the plate comes out enlarged but with a labelled element
    outside is tried again at each smaller ISO 5455 scale down to the full one, before the next
    sheet: the scale is lowered before an element is declared outside.

    Each sheet is a build of the plate in memory (nothing is rendered), or for the Hashish &
    Shebl plate its layout alone from one trial drawing, the plate being built on the sheet
    chosen only (:func:`_drafted`). Raises :class:`UserError` when no sheet up to A0 holds it,
    naming the best sheet and scale found."""
    assert opts.sheet is not None
    full = opts.scale or full_scale(pdef, values)
    drafted, probe = _drafted(pdef, values)
    tried: list[Trial] = []
    for sheet in auto_sheets(opts.sheet.orientation, only, opts.sheet.zones):
        at = replace(opts, sheet=sheet)
        p, trial = _try(pdef, values, at, full, drafted, probe)
        tried.append(trial)
        came = parse_scale(trial.scale) if trial.scale else None
        if came is not None and trial.outside and opts.scale is None and _ratio(came) < _ratio(full):
            lower = [t for m, t in PREFERRED if _ratio(came) < m <= _ratio(full) * (1 + 1e-9)]
            for text in lower:
                p, trial = _try(pdef, values, replace(at, scale=parse_scale(text)), full, drafted, probe)
                tried.append(trial)
                if trial.holds:
                    break
        if p is not None and trial.holds:
            return SheetChoice(sheet, p, tuple(tried), full.text, opts.scale is not None)
    raise UserError(_none_holds(pdef, tried, full, opts.scale is not None, only))


def _none_holds(pdef: PlateDef, tried: list[Trial], full: Scale, forced: bool, only: str | None) -> str:
    """The one line when no sheet holds the plate: the best that was found, and what draws it."""
    sheets = f"no ISO sheet up to A0{f' in {only}' if only else ''}"
    if forced:
        last = tried[-1]
        why = last.error or (
            f"{', '.join(last.outside)} outside the drawing; give a smaller --scale or leave --scale out"
        )
        return (
            f"--sheet auto --scale {full.text}: {sheets} holds {pdef.name} at {full.text}; "
            f"on {sheet_text(last.sheet)}: {why}"
        )
    drawn = [t for t in tried if t.scale]
    if not drawn:
        return (
            f"--sheet auto: {sheets} holds {pdef.name}; on {sheet_text(tried[-1].sheet)}: {tried[-1].error}"
        )
    clean = [t for t in drawn if not t.outside]
    best = min(clean or drawn, key=lambda t: _ratio(parse_scale(t.scale) or full))
    # the first of the largest scale: the smallest sheet that draws it
    best = next(t for t in clean or drawn if t.scale == best.scale)
    cut = any(t.outside for t in drawn)
    on = " with every labelled element on the drawing" if cut else ""
    sheet = f"--sheet {best.sheet.size} --orientation {best.sheet.orientation}"
    fix = (
        f"give --sheet auto --scale {best.scale} (the smallest sheet at {best.scale}) or {sheet}"
        if not best.outside
        else f"give {sheet} (a note names what is outside)"
    )
    return (
        f"--sheet auto: {sheets} holds {pdef.name} at {full.text} or larger{on}; "
        f"the best is {best.short()}: {fix}"
    )
