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
from drafting.core.errors import GeometryError, UserError
from drafting.core.record import record
from drafting.render import model as m
from plates.worksheet_pages import (  # re-exported: the pages are part of this module's API
    KEY_TITLE as KEY_TITLE,
)
from plates.worksheet_pages import beside_tables as beside_tables
from plates.worksheet_pages import fmt_value, key_plate, worksheet_plate
from plates.worksheet_pages import given_elements as given_elements
from plates.worksheet_pages import literal as literal
from plates.worksheet_pages import shown_unit as shown_unit
from plates.worksheet_pages import task_table as task_table
from plates.worksheet_pages import task_words as task_words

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
        _check_name(path, line, students[-1].who)
    if not students:
        raise UserError(f"--students {path}: no student listed below the header")
    if len(students) > MAX_STUDENTS:
        raise UserError(f"--students {path}: {len(students)} students, more than {MAX_STUDENTS}")
    return students


def numbered(n: int) -> list[Student]:
    if not 1 <= n <= MAX_STUDENTS:
        raise UserError(f"--variants {n}: allowed are 1 to {MAX_STUDENTS}")
    return [Student(str(k)) for k in range(1, n + 1)]


def _check_name(path: str | Path, line: int, who: str) -> None:
    """Refuse, before anything is drawn, a name the title block cannot letter (see :mod:`drafting.sheet.freetext`)."""
    from drafting.core.errors import FreeTextError
    from drafting.sheet import freetext

    if freetext.needs_outlines(who):
        try:
            freetext.check(who)
        except FreeTextError as exc:
            raise UserError(f"--students {path}: line {line}: {exc}") from None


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

    def place(text: str) -> Any:
        """The drawing placed on the sheet at ``text``, or ``None`` where it does not fit (a
        larger scale is placed only when the smaller one's tolerances are too loose)."""
        try:
            return c.place(values, sheet, parse_scale(text))
        except (UserError, GeometryError):
            return None

    first = place(SCALES[0])
    if first is None:
        return None
    an = flat(c.solve(values))
    results = graded_keys(c, values, first.frame)
    if not results:
        return None
    keys = [r.key for r in results]
    units = {r.key: unit_of(r) for r in results}
    chosen, half = SCALES[0], _spread(c, values, first.frame, keys, sigma)
    if half is None:
        return None
    for text in SCALES[1:]:
        if all(useful(an[k], rounded(half[k]), units[k]) for k in keys):
            break
        placed = place(text)
        if placed is None:
            break
        better = _spread(c, values, placed.frame, keys, sigma)
        if better is None:
            break
        chosen, half = text, better
    out, left = [], []
    for r in results:
        tol = rounded(half[r.key])
        if useful(an[r.key], tol, units[r.key]) and tol > 0:
            out.append(Answer(r.key, r.label or r.key, an[r.key], tol, units[r.key]))
        else:
            left.append((r.key, r.label or r.key, fmt_value(tol, units[r.key])))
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


# --- the files -------------------------------------------------------------------------------

ANSWERS_HEADER = (
    "student", "name", "variant", "construction", "scale", "quantity", "label", "value", "tolerance", "unit"
)  # fmt: skip


def answers_csv(vs: Sequence[Variant]) -> str:
    """The key as a CSV (what ``monge grade`` reads): a row per student and graded quantity, and
    one with an empty value and tolerance per quantity too loose to grade."""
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
        for code, label, _ in v.left_out:  # on the sheet's key as not graded: grade skips them
            w.writerow(
                [v.student.id, v.student.name, v.code, v.construction, v.scale, code, label, "", "", ""]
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
