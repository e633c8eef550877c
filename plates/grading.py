"""``monge grade``: submitted answers against a worksheet set's ``answers.csv`` (see
:mod:`plates.worksheet`): per student and per quantity, within tolerance or off by how much."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path

from drafting.core.errors import UserError
from drafting.core.record import record

MAX_CSV_BYTES = 16 << 20


@record
class Mark:
    student: str
    quantity: str
    submitted: float
    value: float
    tolerance: float
    unit: str

    @property
    def ok(self) -> bool:
        return abs(self.submitted - self.value) <= self.tolerance

    @property
    def off(self) -> float:
        return self.submitted - self.value


def _read_csv(path: str | Path, what: str, need: Sequence[str]) -> list[dict[str, str]]:
    p = Path(path)
    if not p.is_file():
        raise UserError(f"{what} {path}: no such file")
    if p.stat().st_size > MAX_CSV_BYTES:
        raise UserError(f"{what} {path}: larger than 16 MiB")
    try:
        text = p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise UserError(f"{what} {path}: not UTF-8 text") from None
    reader = csv.DictReader(io.StringIO(text))
    fields = [f.strip() for f in reader.fieldnames or []]
    missing = [n for n in need if n not in fields]
    if missing:
        raise UserError(f"{what} {path}: the header lacks {', '.join(missing)} (needs {','.join(need)})")
    return [{k.strip(): (v or "").strip() for k, v in row.items() if k is not None} for row in reader]


def grade(answers_path: str | Path, submissions_path: str | Path) -> list[Mark]:
    """Each submitted value against the key: within tolerance, or off by how much."""
    key_rows = _read_csv(answers_path, "answers", ("student", "quantity", "value", "tolerance", "unit"))
    key: dict[tuple[str, str], dict[str, str]] = {}
    for r in key_rows:
        key[(r["student"], r["quantity"])] = r
        key.setdefault((r["student"], f"{r['construction']}:{r['quantity']}"), r)
    students = {r["student"] for r in key_rows}
    marks = []
    subs = _read_csv(submissions_path, "submissions", ("student", "quantity", "value"))
    for line, r in enumerate(subs, 2):
        sid, q = r["student"], r["quantity"]
        if sid not in students:
            raise UserError(
                f"submissions {submissions_path}: line {line}: unknown student {sid!r} (not in {answers_path})"
            )
        if (sid, q) not in key:
            known = sorted({k[1] for k in key if k[0] == sid and ":" not in k[1]})
            raise UserError(
                f"submissions {submissions_path}: line {line}: student {sid} has no quantity {q!r}; "
                f"theirs are: {', '.join(known)}"
            )
        try:
            submitted = float(r["value"])
        except ValueError:
            raise UserError(
                f"submissions {submissions_path}: line {line}: value {r['value']!r} is not a number"
            ) from None
        if not math.isfinite(submitted):
            raise UserError(
                f"submissions {submissions_path}: line {line}: value {r['value']!r} is not finite"
            )
        k = key[(sid, q)]
        marks.append(Mark(sid, q, submitted, float(k["value"]), float(k["tolerance"]), k["unit"]))
    return marks


def grade_table(marks: Sequence[Mark]) -> str:
    lines = [f"{'student':<12}{'quantity':<14}{'submitted':>12}{'key':>12}{'±':>9}  result"]
    for mk in marks:
        result = "within tolerance" if mk.ok else f"off by {mk.off:+.3f}"
        lines.append(
            f"{mk.student:<12}{mk.quantity:<14}{mk.submitted:>12.3f}{mk.value:>12.3f}{mk.tolerance:>9.3f}  {result}"
        )
    lines.append("")
    lines.append(f"{'quantity':<14}{'within':>8}{'of':>5}")
    per: dict[str, list[bool]] = {}
    for mk in marks:
        per.setdefault(mk.quantity, []).append(mk.ok)
    for q, oks in per.items():
        lines.append(f"{q:<14}{sum(oks):>8}{len(oks):>5}")
    by_student: dict[str, list[bool]] = {}
    for mk in marks:
        by_student.setdefault(mk.student, []).append(mk.ok)
    lines.append("")
    lines.append(f"{'student':<12}{'within':>8}{'of':>5}")
    for s, oks in by_student.items():
        lines.append(f"{s:<12}{sum(oks):>8}{len(oks):>5}")
    return "\n".join(lines)


def grade_csv(marks: Sequence[Mark]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "quantity", "submitted", "value", "tolerance", "within", "off_by"])
    for mk in marks:
        w.writerow(
            [
                mk.student,
                mk.quantity,
                f"{mk.submitted:g}",
                f"{mk.value:.6f}",
                f"{mk.tolerance:.6f}",
                "yes" if mk.ok else "no",
                f"{mk.off:.6f}",
            ]
        )
    return buf.getvalue()
