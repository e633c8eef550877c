"""``monge worksheet`` and ``monge grade``: a variant per student, the answer key, a Moodle quiz,
and the grading of submitted answers.

A student's variant of a construction is drawn by the construction's sampler from a random
generator seeded with ``sha256(seed, construction, student id)``: adding or removing a student
changes nobody else's variant, and the same seed and list give the same files, byte for byte.
A drawn configuration is kept when

- it fits the chosen sheet at 1:1 (the construction's own layout, results table beside it),
- it is well-conditioned: at the careful draughtsman's σ the pencil Monte Carlo's 95 % half-width
  of every quantity is at most :data:`SHARE` of the quantity's size (its magnitude, but at least
  :data:`FLOOR_MM` sheet mm for lengths and coordinates, :data:`FLOOR_DEG` for angles),
- and no earlier student (in the order of the list) has the same values;

otherwise the student's generator draws again (the rejections are counted and reported).

The tolerance a careful draughtsman meets, printed in the key, the CSV and the quiz, is that
half-width, from :data:`TOLERANCE_SAMPLES` noisy drawings at the sheet's scale.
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

SHARE = 0.5  #: the largest pencil half-width a well-conditioned variant allows, as a share
FLOOR_MM = 5.0  #: … of at least this many sheet mm for lengths and coordinates
FLOOR_DEG = 30.0  #: … and of at least this many degrees for angles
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


def _floor(unit: str, model_per_mm: float) -> float:
    return FLOOR_DEG if unit == "deg" else FLOOR_MM * model_per_mm


def _answers(
    c: Construction, values: Mapping[str, Any], sheet: Any, sigma: float
) -> tuple[Answer, ...] | None:
    """The analytic answers with their tolerances, or ``None`` when the variant does not fit
    the sheet at 1:1 or is ill-conditioned."""
    from constructions.checking import monte_carlo
    from drafting.sheet import Scale

    assert c.solve is not None and c.draft is not None
    try:
        placed = c.place(values, sheet, Scale(1.0, "1:1"))
    except (UserError, GeometryError):
        return None
    an = flat(c.solve(values))
    # the results this variant has (a penetration line's points vary in number)
    keys = [r.key for r in c.results if r.key in an]
    frame = placed.frame

    def draw(pencil: Any) -> dict[str, float]:
        got = flat(c.run(values, frame, pencil)[1])
        return {k: got[k] for k in keys}

    try:
        spread = monte_carlo(draw, sigma, TOLERANCE_SAMPLES, 0)
    except UserError:
        return None
    if spread.failed > 0.05 * TOLERANCE_SAMPLES:
        return None
    out = []
    for r in (r for r in c.results if r.key in an):
        xs = sorted(spread.runs[r.key])
        lo, hi = xs[int(0.025 * (len(xs) - 1))], xs[math.ceil(0.975 * (len(xs) - 1))]
        half = (hi - lo) / 2
        if half > SHARE * max(abs(an[r.key]), _floor(r.unit, frame.scale)):
            return None
        out.append(Answer(r.key, r.label or r.key, an[r.key], half, r.unit))
    return tuple(out)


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
        answers = None if taken(values) else _answers(c, values, sheet, sigma)
        if answers is not None:
            return Variant(student, c.name, _code(c, student, seed), dict(values), answers, rejected)
    raise UserError(
        f"{c.name}: no variant for student {student.id} fits a {sheet.size} sheet at 1:1 and is "
        f"well-conditioned in {ATTEMPTS} draws; try a larger sheet"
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


def _fmt(v: float, unit: str) -> str:
    return (f"{v:.2f}°" if unit == "deg" else f"{v:.2f}").replace("-", "−")


def _given_rows(c: Construction, values: Mapping[str, Any]) -> tuple[tuple[str, ...], ...]:
    def g(v: Any) -> str:
        if isinstance(v, (list, tuple)):
            return ", ".join(g(x) for x in v)
        return f"{v:g}".replace("-", "−") if isinstance(v, float) else str(v)

    return (("given", "value", "unit"), *((s.key, g(values[s.key]), s.unit or "–") for s in c.specs))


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


def worksheet_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The student's sheet: the given data placed in the views (points and the ground line
    only), a data box, the task in words and empty answer boxes."""
    from drafting.layout import monge_views, tall_drawing_area
    from drafting.plate import Plate, Table
    from drafting.sheet import Scale, default_scale_bar
    from drafting.steps import LineClass, Step

    placed = c.place(v.values, sheet, Scale(1.0, "1:1"))
    keep = [
        e
        for s in placed.steps
        for e in s.elements
        if e.cls is LineClass.REFERENCE or (e.cls is LineClass.GIVEN and type(e.shape).__name__ == "Point")
    ]
    given = Step(1, "Given data", tuple(replace(e, step=1) for e in keep))
    at = tall_drawing_area(sheet, c.layout.table_w)[1] if c.layout.tall else "auto"
    task = Table(
        "Task",
        tuple((line,) for line in _task(c, v.answers)),
        at="auto",
        height=2.5,
        header=False,
        id="task",
    )
    data = Table("Given", _given_rows(c, v.values), at=at, height=2.5, id="given")  # type: ignore[arg-type]
    answers = Table(
        "Your answers (read on the sheet)",
        (
            ("quantity", "unit", "answer"),
            *((a.label, "°" if a.unit == "deg" else "–", " " * 24) for a in v.answers),
        ),
        at="auto",
        height=2.5,
        id="answers",
    )
    return Plate(
        sheet=sheet,
        title_block=_title(c, v, seed, title, key=False),
        scale=placed.scale,
        steps=(given,),
        views=monge_views(placed.frame),
        tables=(data, answers, task),
        scale_bar=default_scale_bar(sheet, placed.scale),
        name=f"{c.name}-worksheet",
    )


def _task(c: Construction, answers: Sequence[Any] | None = None) -> list[str]:
    from drafting.lettering import wrap

    words = [*(c.steps_text or [c.description + "."])]
    # the quantities this variant asks for (a penetration line's points vary in number)
    asked = [a.label for a in answers] if answers else [r.label or r.key for r in c.results]
    words.append("Read " + ", ".join(asked) + " on the sheet.")
    return wrap(words, 90.0, 2.5, indent="")  # 90 mm of 2.5 mm lettering


def key_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The solved plate at 1:1 with the answer table: analytic value and tolerance."""
    from drafting.plate import Table
    from drafting.sheet import Scale
    from plates.catalogue import PLATES, generic_def

    pdef = next(
        (p for p in PLATES.values() if p.construction is c and p.sheet and p.series), None
    ) or generic_def(c)
    plate = pdef.load()(v.values, sheet, Scale(1.0, "1:1"), _title(c, v, seed, title, key=True))
    table = Table(
        "Answer key (± what a careful draughtsman meets)",
        (
            ("quantity", "value", "±"),
            *((a.label, _fmt(a.value, a.unit), _fmt(a.tolerance, a.unit)) for a in v.answers),
        ),
        at="auto",
        height=2.5,
        id="key",
    )
    return replace(plate, tables=(*plate.tables, table), name=f"{c.name}-key")


# --- the files -------------------------------------------------------------------------------


def answers_csv(vs: Sequence[Variant]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "variant", "construction", "quantity", "value", "tolerance", "unit"])
    for v in vs:
        for a in v.answers:
            w.writerow(
                [
                    v.student.id,
                    v.code,
                    v.construction,
                    a.quantity,
                    f"{a.value:.6f}",
                    f"{a.tolerance:.6f}",
                    a.unit,
                ]
            )
    return buf.getvalue()


def quiz_xml(vs: Sequence[Variant], seed: int) -> str:
    """A Moodle XML question bank: one numerical question per student and quantity."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<quiz>"]
    out.append(
        f'  <question type="category"><category><text>$course$/Monge/seed {seed}</text></category></question>'
    )
    for v in vs:
        for a in v.answers:
            name = escape(f"{v.student.id} {v.code} {a.quantity}")
            text = escape(
                f"<p>{v.student.who}, variant {v.code} ({v.construction}): "
                f"read {a.label} on your sheet{' in degrees' if a.unit == 'deg' else ''}.</p>"
            )
            unit = "deg" if a.unit == "deg" else "mm"
            out += [
                '  <question type="numerical">',
                f"    <name><text>{name}</text></name>",
                f'    <questiontext format="html"><text>{text}</text></questiontext>',
                "    <defaultgrade>1</defaultgrade>",
                "    <penalty>0</penalty>",
                f'    <answer fraction="100"><text>{a.value:.6f}</text>'
                f"<tolerance>{a.tolerance:.6f}</tolerance><feedback><text></text></feedback></answer>",
                f"    <units><unit><multiplier>1</multiplier><unit_name>{unit}</unit_name></unit></units>",
                "    <unitgradingtype>0</unitgradingtype>",
                "    <unitpenalty>0</unitpenalty>",
                "    <showunits>3</showunits>",
                "    <unitsleft>0</unitsleft>",
                "  </question>",
            ]
    out.append("</quiz>")
    return "\n".join(out) + "\n"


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

    cs = [get(n) for n in names]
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
