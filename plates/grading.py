"""``monge grade``: submitted answers against a worksheet set's ``answers.csv`` (see
:mod:`plates.worksheet`).

Every student of the key is graded, out of the quantities of their own variants: a quantity is
*within* tolerance, *off* by how much, *not answered* (no line, or a blank value), or *refused*
(submitted twice: both line numbers are reported and neither value counts). A quantity the key
leaves out (its tolerance too loose to grade, an empty row of ``answers.csv``) is not counted,
and a submitted value for it is read without complaint. A bad line of the
submissions (an unknown student or quantity, a value that is not a finite number) is reported
with its line number, all of them at once, and the good lines are graded all the same.

A submission names its quantity by the code printed next to it on the sheet (``c``, ``P1.X``),
by the label the student sees (``θ``, ``X_P1``), or, when a student's variants share a code, as
``construction:code``; an optional ``variant`` column (the sheet's variant code) does the same.
A ``;``- or tab-separated file (a spreadsheet's export in many countries) is read with its own
separator, and then a decimal comma (``28,5``) is a decimal point; stderr says so.
"""

from __future__ import annotations

import csv
import io
import math
import unicodedata
from collections.abc import Sequence
from pathlib import Path

from drafting.core.errors import UserError
from drafting.core.record import record, replace

MAX_CSV_BYTES = 16 << 20
KEY_FIELDS = ("student", "quantity", "value", "tolerance", "unit")
SUBMISSION_FIELDS = ("student", "quantity", "value")
WITHIN, OFF, NOT_ANSWERED, REFUSED = "within", "off", "not answered", "refused"
NOT_GRADED = "not graded"  #: a quantity the key leaves out (too loose): not in the score


@record
class Mark:
    """One quantity of one student's variant, graded."""

    student: str
    name: str
    variant: str
    construction: str
    quantity: str
    label: str
    value: float
    tolerance: float
    unit: str
    submitted: float | None = None  #: None: not answered (or refused)
    status: str = NOT_ANSWERED
    note: str = ""  #: e.g. the two lines of a duplicate

    @property
    def ok(self) -> bool:
        return self.status == WITHIN

    @property
    def off(self) -> float | None:
        return None if self.submitted is None else self.submitted - self.value


@record
class Problem:
    """A line of the submissions that could not be graded, and why."""

    line: int
    message: str


@record
class Grades:
    marks: tuple[Mark, ...]  #: every quantity of every student of the key, student by student
    problems: tuple[Problem, ...]  #: the lines refused, in line order
    submissions: str  #: the file's name, for messages
    notes: tuple[str, ...] = ()  #: e.g. the separator a file was read with

    def students(self) -> list[tuple[str, str, list[Mark]]]:
        """(id, name, marks) per student, in the key's order."""
        out: dict[str, tuple[str, str, list[Mark]]] = {}
        for mk in self.marks:
            out.setdefault(mk.student, (mk.student, mk.name, []))[2].append(mk)
        return list(out.values())

    def absent(self) -> list[str]:
        """Students of the key with no line in the submissions at all."""
        return [sid for sid, _, ms in self.students() if all(m.note == "absent" for m in ms)]


def _sniff(text: str) -> str:
    """The separator of the header line: ``,`` unless the header has none and ``;`` or a tab."""
    head = text.split("\n", 1)[0]
    if "," in head:
        return ","
    for sep in (";", "\t"):
        if sep in head:
            return sep
    return ","


def _read(path: str | Path, what: str, need: Sequence[str]) -> tuple[list[tuple[int, dict[str, str]]], str]:
    """The rows (with their line numbers) of a CSV whose header names ``need``, and its separator."""
    p = Path(path)
    if not p.is_file():
        raise UserError(f"{what} {path}: no such file")
    if p.stat().st_size > MAX_CSV_BYTES:
        raise UserError(f"{what} {path}: larger than {MAX_CSV_BYTES >> 20} MiB")
    try:
        text = p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise UserError(f"{what} {path}: not UTF-8 text; save it as 'CSV UTF-8'") from None
    sep = _sniff(text)
    reader = csv.reader(io.StringIO(text), delimiter=sep)
    header = [h.strip().lower() for h in next(reader, [])]
    missing = [n for n in need if n not in header]
    if missing:
        raise UserError(
            f"{what} {path}: the header ({sep.join(header) or 'empty'}) lacks {', '.join(missing)}; "
            f"the first line must be {','.join(need)}"
        )
    rows = []
    for fields in reader:
        line = reader.line_num
        if not any(f.strip() for f in fields):
            continue
        rows.append((line, {h: (fields[i].strip() if i < len(fields) else "") for i, h in enumerate(header)}))
    return rows, sep


def _as_number(text: str, sep: str) -> float:
    t = text.replace("\u2212", "-").replace(" ", "").replace("\u00a0", "")
    if sep != "," and "," in t and "." not in t:
        t = t.replace(",", ".")  # a decimal comma, in a file that does not separate by commas
    return float(t)


def _norm(text: str) -> str:
    return unicodedata.normalize("NFC", text.strip())


def grade(answers_path: str | Path, submissions_path: str | Path) -> Grades:
    """Every student's every quantity against the key (see the module docstring)."""
    key_rows, _ = _read(answers_path, "answers", KEY_FIELDS)
    marks: dict[tuple[str, str, str], Mark] = {}  # (student, construction, quantity)
    order: list[tuple[str, str, str]] = []
    ungraded: set[tuple[str, str, str]] = set()
    for line, r in key_rows:
        if not r["tolerance"] and not r["value"]:  # too loose to grade (the key says so)
            ungraded.add((r["student"], r.get("construction", ""), r["quantity"]))
            k = (r["student"], r.get("construction", ""), r["quantity"])
            marks[k] = Mark(r["student"], r.get("name", ""), r.get("variant", ""), k[1], k[2],
                            r.get("label", "") or k[2], math.nan, math.nan, "", status=NOT_GRADED)  # fmt: skip
            order.append(k)
            continue
        try:
            value, tol = float(r["value"]), float(r["tolerance"])
        except ValueError:
            raise UserError(
                f"answers {answers_path}: line {line}: value or tolerance is not a number"
            ) from None
        k = (r["student"], r.get("construction", ""), r["quantity"])
        marks[k] = Mark(
            r["student"],
            r.get("name", ""),
            r.get("variant", ""),
            r.get("construction", ""),
            r["quantity"],
            r.get("label", "") or r["quantity"],
            value,
            tol,
            r["unit"],
            note="absent",
        )
        order.append(k)
    if not marks:
        raise UserError(
            f"answers {answers_path}: no answers below the header; is it monge worksheet's answers.csv?"
        )
    by_student: dict[str, list[tuple[str, str, str]]] = {}
    for k in order:
        by_student.setdefault(k[0], []).append(k)

    subs, sep = _read(submissions_path, "submissions", SUBMISSION_FIELDS)
    notes = []
    if sep != ",":
        name = "semicolons" if sep == ";" else "tabs"
        notes.append(f"submissions {submissions_path}: read as separated by {name} (decimal commas accepted)")
    problems: list[Problem] = []
    seen: dict[tuple[str, str, str], int] = {}
    submitted: set[str] = set()

    def find(sid: str, q: str, variant: str) -> tuple[tuple[str, str, str] | None, str]:
        mine = by_student[sid]
        if variant:
            mine = [k for k in mine if marks[k].variant == variant]
            if not mine:
                codes = sorted({marks[k].variant for k in by_student[sid]})
                return None, f"student {sid} has no variant {variant!r}; theirs: {', '.join(codes)}"
        c, colon, bare = q.rpartition(":")
        for test in (
            lambda k: k[2] == q,
            lambda k: bool(colon) and k[1] == c and k[2] == bare,
            lambda k: bool(colon) and marks[k].variant == c and k[2] == bare,
            lambda k: _norm(marks[k].label) == _norm(q),
        ):
            hits = [k for k in mine if test(k)]
            if len(hits) == 1:
                return hits[0], ""
            if len(hits) > 1:
                which = ", ".join(f"{k[1]}:{k[2]}" for k in hits)
                return None, f"quantity {q!r} is ambiguous for student {sid} (write one of {which})"
        theirs = ", ".join(dict.fromkeys(k[2] for k in mine))
        return None, f"student {sid} has no quantity {q!r}; theirs are: {theirs}"

    for line, r in subs:
        sid, q, text = r["student"], r["quantity"], r["value"]
        if sid not in by_student:
            problems.append(Problem(line, f"unknown student {sid!r} (not in {answers_path})"))
            continue
        submitted.add(sid)
        found, why = find(sid, q, r.get("variant", ""))
        if found is None:
            problems.append(Problem(line, why))
            continue
        k = found
        mk = marks[k]
        if k in ungraded:  # a quantity the key does not grade: read, and left out
            continue
        if k in seen:
            first = seen[k]
            problems.append(
                Problem(
                    line, f"student {sid}, {q}: submitted twice (lines {first} and {line}); neither counts"
                )
            )
            marks[k] = replace(mk, status=REFUSED, submitted=None, note=f"twice: lines {first}, {line}")
            continue
        seen[k] = line
        if not text:
            marks[k] = replace(mk, status=NOT_ANSWERED, note="blank")
            continue
        try:
            x = _as_number(text, sep)
        except ValueError:
            problems.append(Problem(line, f"student {sid}, {q}: value {text!r} is not a number"))
            marks[k] = replace(mk, note="")
            continue
        if not math.isfinite(x):
            problems.append(Problem(line, f"student {sid}, {q}: value {text!r} is not a finite number"))
            marks[k] = replace(mk, note="")
            continue
        ok = abs(x - mk.value) <= mk.tolerance * (1 + 1e-12)
        marks[k] = replace(mk, submitted=x, status=WITHIN if ok else OFF, note="")
    rank = {sid: i for i, sid in reversed(list(enumerate(k[0] for k in order)))}
    order.sort(key=lambda k: rank[k[0]])  # stable: by student, then in the key's order
    order = [k for k in order if k not in ungraded]
    out = []
    for k in order:
        mk = marks[k]
        if mk.note == "absent" and mk.student in submitted:
            mk = replace(mk, note="")
        out.append(mk)
    return Grades(
        tuple(out), tuple(sorted(problems, key=lambda p: p.line)), str(submissions_path), tuple(notes)
    )


def decimals(tolerance: float) -> int:
    """Decimals that show a tolerance to two significant digits (what the key rounds it to)."""
    if not tolerance > 0 or not math.isfinite(tolerance):
        return 3
    return max(0, 1 - math.floor(math.log10(tolerance)))


def _unit(u: str) -> str:
    return "°" if u == "deg" else u


def _cells(mk: Mark) -> list[str]:
    d = decimals(mk.tolerance)
    sub = "–" if mk.submitted is None else f"{mk.submitted:.{d}f}"
    if mk.status == OFF:
        result = f"off by {mk.off:+.{d}f}"
    elif mk.status == REFUSED:
        result = f"refused ({mk.note})"
    elif mk.status == NOT_ANSWERED:
        result = "no submission" if mk.note == "absent" else "not answered"
    else:
        result = "within"
    return [
        mk.student,
        mk.variant,
        mk.quantity,
        _unit(mk.unit),
        sub,
        f"{mk.value:.{d}f}",
        f"{mk.tolerance:.{d}f}",
        result,
    ]


def _aligned(rows: Sequence[Sequence[str]], right: set[int]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return [
        "  ".join(
            c.rjust(w) if i in right else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths, strict=True))
        ).rstrip()
        for r in rows
    ]


def grade_table(g: Grades) -> str:
    """Per quantity, per student (score out of their own quantities), per quantity overall."""
    head = ["student", "variant", "quantity", "unit", "submitted", "key", "±", "result"]
    lines = _aligned([head, *(_cells(mk) for mk in g.marks)], {4, 5, 6})
    score = [["student", "name", "within", "of", "not answered", "refused"]]
    for sid, name, ms in g.students():
        score.append(
            [
                sid,
                name or "–",
                str(sum(m.status == WITHIN for m in ms)),
                str(len(ms)),
                str(sum(m.status == NOT_ANSWERED for m in ms)),
                str(sum(m.status == REFUSED for m in ms)),
            ]
        )
    per: dict[tuple[str, str], list[Mark]] = {}
    for mk in g.marks:
        per.setdefault((mk.construction, mk.quantity), []).append(mk)
    byq = [["construction", "quantity", "within", "of", "not answered"]]
    for (c, q), ms in per.items():
        byq.append(
            [
                c or "–",
                q,
                str(sum(m.ok for m in ms)),
                str(len(ms)),
                str(sum(m.status == NOT_ANSWERED for m in ms)),
            ]
        )
    absent = g.absent()
    tail = [f"no submission from {len(absent)} student(s): {', '.join(absent)}"] if absent else []
    if g.problems:
        tail.append(f"{len(g.problems)} line(s) of {g.submissions} refused (listed on stderr)")
    return "\n".join(
        [
            *lines,
            "",
            *_aligned(score, {2, 3, 4, 5}),
            "",
            *_aligned(byq, {2, 3, 4}),
            *(["", *tail] if tail else []),
        ]
    )


def grade_csv(g: Grades) -> str:
    """One row per student and quantity, for a spreadsheet (comma-separated, UTF-8, a header)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        ["student", "name", "variant", "construction", "quantity", "label", "unit", "submitted", "value",
         "tolerance", "result", "off_by"]
    )  # fmt: skip
    for mk in g.marks:
        d = decimals(mk.tolerance)
        w.writerow(
            [
                mk.student,
                mk.name,
                mk.variant,
                mk.construction,
                mk.quantity,
                mk.label,
                mk.unit,
                "" if mk.submitted is None else repr(mk.submitted),
                f"{mk.value:.6f}",
                f"{mk.tolerance:.{max(d, 1)}f}",
                "no submission" if mk.note == "absent" else mk.status,
                "" if mk.off is None else f"{mk.off:.6f}",
            ]
        )
    return buf.getvalue()
