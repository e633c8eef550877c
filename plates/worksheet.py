"""``monge worksheet`` and ``monge grade``: a variant per student, the answer key, a Moodle quiz,
and the grading of submitted answers.

A student's variant of a construction is drawn by the construction's sampler from a random
generator seeded with ``sha256(seed, construction, student id)``: adding or removing a student
changes nobody else's variant, and the same seed and list give the same files, byte for byte.
A drawn configuration is kept when

- it fits the chosen sheet at 1:1 (the construction's own layout, results table beside it),
- its tolerances grade: the tolerance of a quantity is the 95 % half-width of the pencil Monte
  Carlo at the careful draughtsman's σ (:data:`TOLERANCE_SAMPLES` noisy drawings), rounded to two
  significant digits (what the key prints is what grading compares); it is *useful* at ≤ 5 % of
  the value or ≤ 2 mm for lengths and coordinates, ≤ 5 % for areas, ≤ 3° for angles
  (:func:`useful`). The variant is drawn at the smallest ISO 5455 scale of :data:`SCALES` (1:1,
  2:1, 5:1) that fits the sheet and makes every tolerance useful, or else at the largest that
  fits, where a quantity still too loose is left out and the key says so; fewer than
  :data:`MIN_GRADED` of the quantities graded and the variant is drawn again,
- and no earlier student (in the order of the list) has the same values;

otherwise the student's generator draws again (the rejections are counted and reported).

The task on the sheet is the drawing's own step texts (the same drawing the key shows), the
quantities to read with their codes and units; the sheet shows only the given data of step 1
(and given points of later steps), nothing a step asks for.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
import random
import sys
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any
from xml.sax.saxutils import escape

from constructions.protocol import Construction, flat
from drafting.errors import GeometryError, UserError
from drafting.record import record, replace
from drafting.render import model as m

TOLERANCE_SAMPLES = 120  #: noisy drawings per variant for its tolerances
ATTEMPTS = 50  #: configurations drawn per student before giving up
MAX_STUDENTS = 2000
MAX_CSV_BYTES = 1 << 20
DEFAULT_SIGMA_MM = 0.2  #: the careful draughtsman's pencil when the kernel names none


@record
class Student:
    id: str
    name: str = ""

    @property
    def who(self) -> str:
        return f"{self.name} ({self.id})" if self.name else self.id


@record
class Answer:
    quantity: str
    label: str
    value: float
    tolerance: float
    unit: str  #: "" model units, "deg" degrees


@record
class Variant:
    student: Student
    construction: str
    code: str
    values: dict[str, Any]
    answers: tuple[Answer, ...]
    rejected: int
    scale: str = "1:1"  #: the ISO 5455 scale the sheet and the key are drawn at
    #: quantities not graded: code, label, tolerance (too loose) at the variant's scale
    left_out: tuple[tuple[str, str, str], ...] = ()


def careful_sigma() -> float:
    """The σ (sheet mm) of the careful draughtsman, as the check module defines it."""
    from constructions import checking

    return float(getattr(checking, "CAREFUL_SIGMA_MM", DEFAULT_SIGMA_MM))


def read_students(path: str | Path) -> list[Student]:
    """A CSV with a header that names at least ``id`` (and optionally ``name``)."""
    p = Path(path)
    if not p.is_file():
        raise UserError(f"--students {path}: no such file; give a CSV with a header 'id,name'")
    if p.stat().st_size > MAX_CSV_BYTES:
        raise UserError(f"--students {path}: larger than {MAX_CSV_BYTES // 1024} KiB; is it the class list?")
    try:
        text = p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise UserError(f"--students {path}: not UTF-8 text") from None
    rows = list(csv.DictReader(io.StringIO(text)))
    fields = [f.strip().lower() for f in (csv.DictReader(io.StringIO(text)).fieldnames or [])]
    if "id" not in fields:
        raise UserError(
            f"--students {path}: the header must name an 'id' column (found: {', '.join(fields) or 'none'})"
        )
    students: list[Student] = []
    seen: set[str] = set()
    for line, row in enumerate(rows, 2):
        norm = {k.strip().lower(): (v or "").strip() for k, v in row.items() if k is not None}
        sid = norm.get("id", "")
        if not sid:
            raise UserError(f"--students {path}: line {line} has an empty id")
        if sid in seen:
            raise UserError(f"--students {path}: id {sid!r} appears twice (line {line}); ids must be unique")
        seen.add(sid)
        students.append(Student(sid, norm.get("name", "")))
    if not students:
        raise UserError(f"--students {path}: no student listed below the header")
    if len(students) > MAX_STUDENTS:
        raise UserError(f"--students {path}: {len(students)} students, more than {MAX_STUDENTS}")
    return students


def numbered(n: int) -> list[Student]:
    if not 1 <= n <= MAX_STUDENTS:
        raise UserError(f"--variants {n}: allowed are 1 to {MAX_STUDENTS}")
    return [Student(str(k)) for k in range(1, n + 1)]


def variant_seed(seed: int, construction: str, student_id: str) -> int:
    digest = hashlib.sha256(f"{seed}\x1f{construction}\x1f{student_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big")


#: the enlargements (ISO 5455) a variant may be drawn at, so that its tolerances discriminate
SCALES = ("1:1", "2:1", "5:1")
USEFUL_SHARE = 0.05  #: a length's tolerance is useful at ≤ 5 % of the value …
USEFUL_MM = 2.0  #: … or at ≤ 2 mm
USEFUL_DEG = 3.0  #: an angle's at ≤ 3°
MIN_GRADED = 0.5  #: a variant is kept when at least this share of its quantities is graded


def unit_of(r: Any) -> str:
    """The unit a quantity is graded in: ``deg``, ``mm²`` (areas) or ``mm`` (lengths, coordinates)."""
    if r.unit == "deg":
        return "deg"
    return "mm²" if "area" in r.key.lower() else (r.unit or "mm")


def useful(value: float, tolerance: float, unit: str) -> bool:
    """Whether a tolerance discriminates: ≤ 3° for an angle, ≤ 5 % of the value (or ≤ 2 mm for a
    length or coordinate) otherwise."""
    if unit == "deg":
        return tolerance <= USEFUL_DEG
    if unit == "mm":
        return tolerance <= max(USEFUL_SHARE * abs(value), USEFUL_MM)
    return tolerance <= USEFUL_SHARE * abs(value)


def rounded(tolerance: float) -> float:
    """A tolerance to two significant digits: what the key prints is what grading compares."""
    return float(f"{tolerance:.2g}")


def _spread(
    c: Construction, values: Mapping[str, Any], frame: Any, keys: Sequence[str], sigma: float
) -> dict[str, float] | None:
    """The pencil Monte Carlo's 95 % half-width per key at ``frame``'s scale (``None``: too many
    spoilt drawings)."""
    from constructions.checking import monte_carlo

    def draw(pencil: Any) -> dict[str, float]:
        got = flat(c.run(values, frame, pencil)[1])
        return {k: got[k] for k in keys if k in got}

    try:
        spread = monte_carlo(draw, sigma, TOLERANCE_SAMPLES, 0)
    except UserError:
        return None
    if spread.failed > 0.05 * TOLERANCE_SAMPLES:
        return None
    out = {}
    for k in keys:
        xs = sorted(spread.runs.get(k, ()))
        if len(xs) < 0.9 * TOLERANCE_SAMPLES:
            return None
        lo, hi = xs[int(0.025 * (len(xs) - 1))], xs[math.ceil(0.975 * (len(xs) - 1))]
        out[k] = (hi - lo) / 2
    return out


def graded_keys(c: Construction, values: Mapping[str, Any], frame: Any) -> list[Any]:
    """The construction's results that this variant has: read by the drawing and solved (a cone
    cut in an ellipse has axes, not a parabola's parameter)."""
    assert c.solve is not None
    an = flat(c.solve(values))
    got = flat(c.run(values, frame)[1])
    return [r for r in c.results if r.key in an and r.key in got and math.isfinite(an[r.key])]


def _answers(
    c: Construction, values: Mapping[str, Any], sheet: Any, sigma: float
) -> tuple[str, tuple[Answer, ...], tuple[tuple[str, str, str], ...]] | None:
    """The scale, the answers with their tolerances and the quantities left out (each with why),
    or ``None`` when the variant does not fit the sheet at 1:1 or too few of its quantities are
    graded at any scale of :data:`SCALES` that fits.

    The scale is the smallest of :data:`SCALES` at which every quantity's tolerance is
    :func:`useful`; where no scale that fits reaches that, the largest that fits, and the
    quantities still too loose there are left out."""
    from drafting.sheet import parse_scale

    assert c.solve is not None and c.draft is not None
    placed: dict[str, Any] = {}
    for text in SCALES:
        try:
            placed[text] = c.place(values, sheet, parse_scale(text))
        except (UserError, GeometryError):
            break
    if "1:1" not in placed:
        return None
    an = flat(c.solve(values))
    results = graded_keys(c, values, placed["1:1"].frame)
    if not results:
        return None
    keys = [r.key for r in results]
    units = {r.key: unit_of(r) for r in results}
    chosen, half = "1:1", _spread(c, values, placed["1:1"].frame, keys, sigma)
    if half is None:
        return None
    for text in list(placed)[1:]:
        if all(useful(an[k], rounded(half[k]), units[k]) for k in keys):
            break
        better = _spread(c, values, placed[text].frame, keys, sigma)
        if better is None:
            break
        chosen, half = text, better
    out, left = [], []
    for r in results:
        tol = rounded(half[r.key])
        if useful(an[r.key], tol, units[r.key]) and tol > 0:
            out.append(Answer(r.key, r.label or r.key, an[r.key], tol, units[r.key]))
        else:
            left.append((r.key, r.label or r.key, _fmt(tol, units[r.key])))
    if len(out) < MIN_GRADED * len(results):
        return None
    return chosen, tuple(out), tuple(left)


def _code(c: Construction, student: Student, seed: int) -> str:
    initials = "".join(w[0] for w in c.name.split("-")).upper()
    return f"{initials}-{variant_seed(seed, c.name, student.id) % 36**4:04X}"[:10]


def make_variant(
    c: Construction,
    student: Student,
    seed: int,
    sheet: Any,
    sigma: float,
    taken: Callable[[dict[str, Any]], bool] = lambda v: False,
) -> Variant:
    """The student's variant (see the module docstring)."""
    if c.sample is None or c.solve is None or not c.results:
        raise UserError(f"{c.name} has no sampler, analytic solution and results: no worksheets for it")
    rng = random.Random(variant_seed(seed, c.name, student.id))
    for rejected in range(ATTEMPTS):
        values = c.sample(rng)
        got = None if taken(values) else _answers(c, values, sheet, sigma)
        if got is not None:
            scale, answers, left = got
            code = _code(c, student, seed)
            return Variant(student, c.name, code, dict(values), answers, rejected, scale, left)
    raise UserError(
        f"{c.name}: no variant for student {student.id} fits a {sheet.size} sheet at 1:1 with "
        f"tolerances that grade in {ATTEMPTS} draws; try the A3 sheet"
    )


def _frozen(values: Mapping[str, Any]) -> tuple[Any, ...]:
    return tuple(sorted((k, tuple(v) if isinstance(v, (list, tuple)) else v) for k, v in values.items()))


@record
class Pages:
    """A variant with its two pages drawn (render-model documents): the sheet and the key."""

    variant: Variant
    sheet: m.Doc
    key: m.Doc


Task = tuple[str, Student, int, str, str, float, "str | None"]


def _pages(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Pages:
    from drafting.render.scene import scene

    return Pages(
        v,
        scene(worksheet_plate(c, v, seed, sheet, title)),
        scene(key_plate(c, v, seed, sheet, title), merge_strokes=True),
    )


def _job(task: Task) -> Pages:
    """One student's variant of one construction and its two pages (a worker of ``--jobs``)."""
    from constructions.registry import get
    from drafting.sheet import Sheet

    name, student, seed, size, orientation, sigma, title = task
    c = get(name)
    sheet = Sheet(size, orientation)  # type: ignore[arg-type]
    return _pages(c, make_variant(c, student, seed, sheet, sigma), seed, sheet, title)


def _repeats(seen: set[tuple[Any, ...]]) -> Callable[[dict[str, Any]], bool]:
    return lambda values: _frozen(values) in seen


def variants(
    constructions: Sequence[Construction],
    students: Sequence[Student],
    seed: int,
    sheet: Any,
    sigma: float,
    jobs: int = 1,
    progress: Callable[[int, int], None] | None = None,
    title: str | None = None,
) -> list[Pages]:
    """Every student's variant of every construction with its pages, in list order (students
    within constructions); distinct per construction."""
    tasks: list[Task] = [
        (c.name, s, seed, sheet.size, sheet.orientation, sigma, title)
        for c in constructions
        for s in students
    ]
    out: list[Pages] = []
    if jobs > 1 and len(tasks) > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for i, pages in enumerate(pool.map(_job, tasks, chunksize=2), 1):
                out.append(pages)
                if progress:
                    progress(i, len(tasks))
    else:
        for i, t in enumerate(tasks, 1):
            out.append(_job(t))
            if progress:
                progress(i, len(tasks))
    # distinct: a later student whose values repeat an earlier one's draws again, on its own
    by_c: dict[str, set[tuple[Any, ...]]] = {}
    cs = {c.name: c for c in constructions}
    for i, pages in enumerate(out):
        v = pages.variant
        seen = by_c.setdefault(v.construction, set())
        if _frozen(v.values) in seen:
            c = cs[v.construction]
            again = make_variant(c, v.student, seed, sheet, sigma, _repeats(seen))
            out[i] = _pages(c, again, seed, sheet, title)
        seen.add(_frozen(out[i].variant.values))
    return out


# --- the sheets ------------------------------------------------------------------------------


def _fmt(v: float, unit: str, d: int = 2) -> str:
    return (f"{v:.{d}f}°" if unit == "deg" else f"{v:.{d}f}").replace("-", "−")


def shown_unit(unit: str) -> str:
    """A unit as the sheet prints it (``°`` for degrees)."""
    return "°" if unit == "deg" else unit


def _given_rows(c: Construction, values: Mapping[str, Any]) -> tuple[tuple[str, ...], ...]:
    def g(v: Any) -> str:
        if isinstance(v, (list, tuple)):
            return ", ".join(g(x) for x in v)
        return f"{v:g}".replace("-", "−") if isinstance(v, float) else str(v)

    def unit(s: Any) -> str:  # model lengths are mm on a worksheet; counts have no unit
        if s.unit:
            return shown_unit(s.unit)
        return "mm" if s.kind in ("vector", "float", "floats") else "–"

    return (("given", "value", "unit"), *((s.key, g(values[s.key]), unit(s)) for s in c.specs))


def _title(c: Construction, v: Variant, seed: int, title: str | None, key: bool) -> Any:
    from drafting.sheet import TitleBlock

    what = "Answer key" if key else "Worksheet"
    return TitleBlock(
        title=title or f"{what}: {c.title or c.description}",
        construction=c.name,
        source=f"variant {v.code}, seed {seed}",
        drawing_number=v.code,
        author=v.student.who,
        institution="",
    )


def given_elements(steps: Sequence[Any], keys: Sequence[str] = ()) -> list[Any]:
    """What the student's sheet shows of a drawing: step 1's given data, ground line and axes,
    and a given point of a later step only in plan or elevation (its label a parameter's name
    with primes: Hashish & Shebl's P′, P″) — nothing a step constructs, no auxiliary view (S₁)."""
    from drafting.steps import LineClass

    def placed_given(e: Any) -> bool:
        label = (e.label or "").rstrip("′″")
        return e.cls is LineClass.GIVEN and type(e.shape).__name__ == "Point" and label in keys

    keep = []
    for s in steps:
        for e in s.elements:
            if (s.number == 1 and e.cls in (LineClass.GIVEN, LineClass.REFERENCE, LineClass.AXIS)) or (
                placed_given(e) and e.label != (e.label or "").rstrip("′″")
            ):
                keep.append(e)
    return keep


def worksheet_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The student's sheet at the variant's scale: the given data placed in the views
    (:func:`given_elements`), a data box, the task in words and the answer boxes (code, quantity,
    unit)."""
    from drafting.layout import monge_views, tall_drawing_area
    from drafting.plate import Plate, Table
    from drafting.sheet import default_scale_bar, parse_scale
    from drafting.steps import Step

    placed = c.place(v.values, sheet, parse_scale(v.scale))
    keys = [sp.key for sp in c.specs]
    given = Step(1, "Given data", tuple(replace(e, step=1) for e in given_elements(placed.steps, keys)))
    tall = c.layout.tall and not c.layout.free  # the free layout (HS) draws in that column
    at = tall_drawing_area(sheet, c.layout.table_w)[1] if tall else "auto"
    data = Table("Given", _given_rows(c, v.values), at=at, height=2.5, id="given")  # type: ignore[arg-type]
    answers = Table(
        "Your answers (read on the sheet)",
        (
            ("code", "quantity", "unit", "answer"),
            *((literal(a.quantity), a.label, shown_unit(a.unit), " " * 20) for a in v.answers),
        ),
        at="auto",
        height=2.5,
        id="answers",
    )
    plate = Plate(
        sheet=sheet,
        title_block=_title(c, v, seed, title, key=False),
        scale=placed.scale,
        steps=(given,),
        views=monge_views(placed.frame),
        tables=(data,),
        scale_bar=default_scale_bar(sheet, placed.scale),
        name=f"{c.name}-worksheet",
    )
    room = placed.extent.inset(-4.0)  # where the student draws: the key's line work
    if not tall:  # the tables in a column right of the drawing, if there is one
        from drafting.render.scene import table_size
        from drafting.sheet import drawing_area

        area, x = drawing_area(sheet), room.right + 4.0
        fits = x + table_size(data)[0] <= area.right
        spot = (x, area.y) if fits else beside_tables(replace(plate, tables=()), data, room)
        plate = replace(plate, tables=(replace(data, at=spot),))
    plate = replace(plate, tables=(*plate.tables, replace(answers, at=beside_tables(plate, answers, room))))
    return replace(plate, tables=(*plate.tables, task_table(plate, task_words(placed.steps, v), room)))


def task_table(plate: Any, words: Sequence[str], room: Any) -> Any:
    """The task, wrapped to the widest free strip beside the drawing's ``room`` (right of it
    first, then left), below the tables already in that strip; else 90 mm wide, placed like
    the other tables."""
    from drafting.lettering import wrap
    from drafting.plate import Table
    from drafting.render.scene import layout_plate, table_size
    from drafting.sheet import Rect, drawing_area

    def make(width: float) -> Any:
        lines = wrap(list(words), width - 6.0, 2.5, indent="   ")
        return Table("Task", tuple((ln,) for ln in lines), at="auto", height=2.5, header=False, id="task")

    area = drawing_area(plate.sheet)
    placement = layout_plate(plate)
    keep = (*placement.keep_out, *placement.tables, room)
    g = 4.0
    for x0, x1 in ((max(room.right + g, area.x), area.right), (area.x, min(room.x - g, area.right))):
        inside = [r for r in placement.tables if r.x >= x0 - 1e-9 and r.right <= x1 + 1e-9]
        if inside:
            x0 = min(r.x for r in inside)
        width = min(170.0, x1 - x0)
        if width < 60.0:
            continue
        t = make(width)
        w, h, _ = table_size(t)
        for y in sorted({area.y, *(r.bottom + g for r in inside)}):
            r = Rect(x0, y, w, h)
            if area.contains(r) and not any(r.intersects(k) for k in keep):
                return replace(t, at=(x0, y))
        for r in sorted(inside, key=lambda r: -r.right):  # beside a tall table, in what is left
            if x1 - (r.right + g) >= 60.0:
                t = make(x1 - (r.right + g))
                w, h, _ = table_size(t)
                q = Rect(r.right + g, r.y, w, h)
                if area.contains(q) and not any(q.intersects(k) for k in keep):
                    return replace(t, at=(q.x, q.y))
    t = make(90.0)
    return replace(t, at=beside_tables(plate, t, room))


def task_words(steps: Sequence[Any], v: Variant) -> list[str]:
    """The task: the drawing's own steps after the given one, in its words, then what to read."""
    words = [f"Drawn at {v.scale}: construct, step by step:"]
    words += [f"{s.number - 1}. {s.text}" for s in steps if s.number > 1]
    reads = ", ".join(f"{a.label} [{shown_unit(a.unit)}]" for a in v.answers)
    words.append(f"Read {reads} on the sheet (lengths in model mm: the scale bar's).")
    return words


def key_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The solved plate at the variant's scale with the answer table: code, analytic value and
    tolerance at the precision grading compares, and the quantities left out."""
    from drafting.plate import Table
    from drafting.sheet import parse_scale
    from plates.catalogue import PLATES, generic_def
    from plates.grading import decimals

    pdef = next(
        (p for p in PLATES.values() if p.construction is c and p.sheet and p.series), None
    ) or generic_def(c)
    scale = parse_scale(v.scale)
    plate = pdef.load()(v.values, sheet, scale, _title(c, v, seed, title, key=True))
    merged = _key_in_results(plate, v)
    if merged is not None:
        plate = merged
    else:  # no results table names every quantity: the key as a table of its own
        rows: list[tuple[str, ...]] = [("code", "quantity", "value", "±", "unit")]
        for a in v.answers:
            d = decimals(a.tolerance)
            value, tol = _fmt(a.value, a.unit, d), _fmt(a.tolerance, a.unit, d)
            rows.append((literal(a.quantity), a.label, value, tol, shown_unit(a.unit)))
        for code, label, tol in v.left_out:
            rows.append((literal(code), label, "not graded", tol, ""))
        table = Table(KEY_TITLE, tuple(rows), at="auto", height=2.5, id="key")
        plate = replace(plate, tables=(*plate.tables, replace(table, at=beside_tables(plate, table))))
    if v.left_out:
        note = Table(
            "Not graded",
            (("± the 95 % pencil spread at the largest scale that fits: too loose to grade",),),
            at="auto",
            height=2.5,
            header=False,
            id="key-note",
        )
        plate = replace(plate, tables=(*plate.tables, replace(note, at=beside_tables(plate, note))))
    return replace(plate, name=f"{c.name}-key")


def literal(code: str) -> str:
    """A quantity's code as the lettering prints it verbatim (``theta_deg``, not θ subscript
    deg): ``_`` escaped."""
    return code.replace("_", "\\_")


KEY_TITLE = "Answer key (± what a careful draughtsman meets)"


def _key_in_results(plate: Any, v: Variant) -> Any:
    """``plate`` with its results table turned into the key: a ± column (the tolerance, or "not
    graded") and the code, on the row of each quantity; ``None`` when the table does not name
    every quantity by its label."""
    from drafting.render.scene import table_size
    from drafting.sheet import drawing_area
    from plates.grading import decimals

    at = next((i for i, t in enumerate(plate.tables) if t.id == "results"), None)
    if at is None:
        return None
    t = plate.tables[at]
    by_label = {a.label: a for a in v.answers}
    left = {label: (code, tol) for code, label, tol in v.left_out}
    labels = [r[0] for r in t.rows[1:]]
    if not all(lab in labels for lab in [*by_label, *left]):
        return None
    rows = [(*t.rows[0], "±", "code")]
    for r in t.rows[1:]:
        if r[0] in by_label:
            a = by_label[r[0]]
            rows.append((*r, _fmt(a.tolerance, a.unit, decimals(a.tolerance)), literal(a.quantity)))
        elif r[0] in left:
            rows.append((*r, "not graded", literal(left[r[0]][0])))
        else:
            rows.append((*r, "", ""))
    key = replace(t, title=KEY_TITLE, rows=tuple(rows), id="key", row_steps=())
    if isinstance(key.at, tuple):  # keep it on the sheet: widened to the left where need be
        right = drawing_area(plate.sheet).right
        w = table_size(key)[0]
        key = replace(key, at=(min(key.at[0], right - w), key.at[1]))
    return replace(plate, tables=(*plate.tables[:at], key, *plate.tables[at + 1 :]))


def beside_tables(plate: Any, table: Any, avoid: Any = None) -> tuple[float, float] | str:
    """Where ``table`` goes on ``plate``: below or beside one of its tables, or in a corner of the
    drawing area, wholly inside the area, on no table, title block or scale bar, and on the least
    line work; ``"auto"`` when no such place is free."""
    from drafting.labels import Obstacles, shape_coords
    from drafting.render.scene import layout_plate, table_size
    from drafting.sheet import drawing_area

    placement = layout_plate(plate)
    area = drawing_area(plate.sheet)  # the whole sheet's, not the construction's fitted part
    w, h, _ = table_size(table)
    g = 4.0
    cands = []
    for r in placement.tables:
        cands += [(r.right - w, r.bottom + g), (r.x, r.bottom + g), (r.x - g - w, r.y), (r.x, r.y - g - h)]
    cands += [
        (area.right - w, area.y),
        (area.x, area.y),
        (area.x, area.bottom - h),
        (area.right - w, area.bottom - h),
    ]
    from drafting.sheet import Rect

    rects = [Rect(x, y, w, h) for x, y in cands]
    keep = (*placement.keep_out, *placement.tables)
    ok = [r for r in rects if area.contains(r) and not any(r.intersects(k) for k in keep)]
    if avoid is not None:  # the room the construction is drawn in, when another place is free
        ok = [r for r in ok if not r.intersects(avoid)] or ok
    if not ok:
        return "auto"
    lines = [pts for st in plate.steps for e in st.elements for pts in shape_coords(e.shape, plate.area)]
    hits = Obstacles(lines, ()).hits([(r.x - 1, r.y - 1, r.right + 1, r.bottom + 1) for r in ok])
    best = ok[min(range(len(ok)), key=lambda i: (hits[i], i))]
    return (best.x, best.y)


# --- the files -------------------------------------------------------------------------------

ANSWERS_HEADER = (
    "student", "name", "variant", "construction", "scale", "quantity", "label", "value", "tolerance", "unit"
)  # fmt: skip


def answers_csv(vs: Sequence[Variant]) -> str:
    """The key as a CSV (what ``monge grade`` reads): a row per student and graded quantity."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(ANSWERS_HEADER)
    for v in vs:
        for a in v.answers:
            w.writerow(
                [
                    v.student.id,
                    v.student.name,
                    v.code,
                    v.construction,
                    v.scale,
                    a.quantity,
                    a.label,
                    f"{a.value:.6f}",
                    f"{a.tolerance:g}",
                    a.unit,
                ]
            )
    return buf.getvalue()


def quiz_xml(vs: Sequence[Variant], seed: int) -> str:
    """A Moodle XML question bank: one numerical question per student and quantity. Moodle shows
    a unit next to the answer box only as a separate unit field: ``showunits`` 1 (its one unit as a
    choice on the right of the box, ``unitsleft`` 0), without penalty (``unitpenalty`` 0); the
    question text names the unit too."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<quiz>"]
    out.append(
        f'  <question type="category"><category><text>$course$/Monge/seed {seed}</text></category></question>'
    )
    for v in vs:
        for a in v.answers:
            name = escape(f"{v.student.id} {v.code} {a.quantity}")
            unit = "°" if a.unit == "deg" else a.unit
            text = escape(
                f"<p>{v.student.who}, variant {v.code} ({v.construction}, drawn at {v.scale}): "
                f"read {a.label} (code {a.quantity}) on your sheet, in {unit}.</p>"
            )
            out += [
                '  <question type="numerical">',
                f"    <name><text>{name}</text></name>",
                f'    <questiontext format="html"><text>{text}</text></questiontext>',
                "    <defaultgrade>1</defaultgrade>",
                "    <penalty>0</penalty>",
                f'    <answer fraction="100"><text>{a.value:.6f}</text>'
                f"<tolerance>{a.tolerance:g}</tolerance><feedback><text></text></feedback></answer>",
                f"    <units><unit><multiplier>1</multiplier><unit_name>{escape(unit)}</unit_name></unit></units>",
                "    <unitgradingtype>0</unitgradingtype>",
                "    <unitpenalty>0</unitpenalty>",
                "    <showunits>1</showunits>",
                "    <unitsleft>0</unitsleft>",
                "  </question>",
            ]
    out.append("</quiz>")
    return "\n".join(out) + "\n"


def distinct_names(names: Sequence[str]) -> list[str]:
    """The constructions named, each once; a name given twice is refused (one student, one
    variant of each construction, one key row per quantity)."""
    seen: list[str] = []
    for n in names:
        if n in seen:
            raise UserError(
                f"worksheet: {n} is named twice; name each construction once (a student gets one "
                f"variant of each, e.g. {','.join(dict.fromkeys(names))})"
            )
        seen.append(n)
    return seen


def build_worksheets(
    names: Sequence[str],
    students: Sequence[Student],
    seed: int,
    sheet: Any,
    sigma: float | None = None,
    jobs: int = 1,
    title: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[dict[str, bytes | str], list[Variant]]:
    """The four files (``worksheets.pdf``, ``key.pdf``, ``answers.csv``, ``quiz.xml``) in memory."""
    from constructions.registry import get
    from drafting.render.pdf import docs_to_pdf

    cs = [get(n) for n in distinct_names(names)]
    if len({c.name for c in cs}) < len(cs):
        distinct_names([c.name for c in cs])
    for c in cs:
        if c.sample is None or c.solve is None or not c.results:
            raise UserError(f"{c.name} has no sampler, analytic solution and results: no worksheets for it")
    done = variants(
        cs, students, seed, sheet, careful_sigma() if sigma is None else sigma, jobs, progress, title
    )
    vs = [p.variant for p in done]
    sheets = [p.sheet for p in done]
    keys = [p.key for p in done]
    files: dict[str, bytes | str] = {
        "worksheets.pdf": docs_to_pdf(sheets, title=title or "Worksheets", subject=f"seed {seed}"),
        "key.pdf": docs_to_pdf(keys, title=(title or "Worksheets") + ": answer key", subject=f"seed {seed}"),
        "answers.csv": answers_csv(vs),
        "quiz.xml": quiz_xml(vs, seed),
    }
    return files, vs


def progress_printer(label: str) -> Callable[[int, int], None]:
    tty = sys.stderr.isatty()

    def show(i: int, n: int) -> None:
        if tty:
            sys.stderr.write(f"\r{label}: {i}/{n}" + ("\n" if i == n else ""))
        elif i == n or i % 25 == 0:
            sys.stderr.write(f"{label}: {i}/{n}\n")
        sys.stderr.flush()

    return show
