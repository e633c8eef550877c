"""Worksheets: a variant per student, the answer key, the Moodle quiz, grading."""

from __future__ import annotations

import csv
import io
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from drafting.core.errors import UserError
from drafting.sheet import Sheet
from plates import grading
from plates import worksheet as ws

A3 = Sheet("A3", "landscape")


@pytest.fixture(scope="module")
def four() -> tuple[dict[str, bytes | str], list[ws.Variant]]:
    students = [
        ws.Student("s1", "Ada"),
        ws.Student("s2", "Blaise"),
        ws.Student("s3"),
        ws.Student("s4", "Émilie"),
    ]
    return ws.build_worksheets(["hashish-shebl"], students, 7, A3)


def test_the_four_files_and_their_pages(four: tuple[dict[str, bytes | str], list[ws.Variant]]) -> None:
    import pypdf

    files, vs = four
    assert set(files) == {"worksheets.pdf", "key.pdf", "answers.csv", "quiz.xml"}
    for name in ("worksheets.pdf", "key.pdf"):
        reader = pypdf.PdfReader(io.BytesIO(files[name]))  # type: ignore[arg-type]
        assert len(reader.pages) == 4
        text = reader.pages[1].extract_text()
        assert "Blaise (s2)" in text and vs[1].code in text and "seed 7" in text
    sheet_text = pypdf.PdfReader(io.BytesIO(files["worksheets.pdf"])).pages[0].extract_text()  # type: ignore[arg-type]
    assert "Your answers" in sheet_text and "Task" in sheet_text  # no step drawn: test_worksheet_rules
    assert len({ws._frozen(v.values) for v in vs}) == 4  # distinct


def test_answers_csv_and_quiz_agree(four: tuple[dict[str, bytes | str], list[ws.Variant]]) -> None:
    files, vs = four
    every = list(csv.DictReader(io.StringIO(str(files["answers.csv"]))))
    rows = [r for r in every if r["tolerance"]]  # graded; the others: left out, value empty
    assert len(every) - len(rows) == sum(len(v.left_out) for v in vs)
    assert tuple(rows[0]) == ws.ANSWERS_HEADER
    assert len(rows) == sum(len(v.answers) for v in vs)
    assert {r["unit"] for r in rows} <= {"mm", "deg"}
    quiz = ET.fromstring(str(files["quiz.xml"]).encode())
    assert quiz.tag == "quiz"
    questions = [q for q in quiz.findall("question") if q.get("type") == "numerical"]
    assert len(questions) == len(rows)
    for q, row in zip(questions, rows, strict=True):
        ans = q.find("answer")
        assert ans is not None and ans.get("fraction") == "100"
        assert float(ans.findtext("text") or "nan") == pytest.approx(float(row["value"]))
        assert float(ans.findtext("tolerance") or "nan") == pytest.approx(float(row["tolerance"]))
        assert row["student"] in (q.findtext("name/text") or "")
        assert q.findtext("units/unit/unit_name") == ("°" if row["unit"] == "deg" else "mm")
        assert q.findtext("showunits") == "1"  # a unit field Moodle shows beside the answer box
    for v in vs:  # the key's values are the analytic solution of the student's variant
        from constructions.hashish_shebl import HASHISH_SHEBL
        from constructions.protocol import flat

        an = flat(HASHISH_SHEBL.solve(v.values))  # type: ignore[misc]
        assert all(a.value == pytest.approx(an[a.quantity]) and a.tolerance > 0 for a in v.answers)


def test_same_seed_same_bytes_and_students_independent(
    four: tuple[dict[str, bytes | str], list[ws.Variant]],
) -> None:
    _, vs = four
    files_b, vs_b = ws.build_worksheets(["hashish-shebl"], [ws.Student("s3"), ws.Student("s1", "Ada")], 7, A3)
    by_id = {v.student.id: v for v in vs}
    assert [v.values for v in vs_b] == [by_id["s3"].values, by_id["s1"].values]
    again, _ = ws.build_worksheets(["hashish-shebl"], [ws.Student("s3"), ws.Student("s1", "Ada")], 7, A3)
    assert again == files_b
    other, _ = ws.build_worksheets(["hashish-shebl"], [ws.Student("s3")], 8, A3)
    assert other["answers.csv"] != ws.answers_csv([by_id["s3"]])


def test_grading_a_submission(tmp_path: Path, four: tuple[dict[str, bytes | str], list[ws.Variant]]) -> None:
    files, vs = four
    answers = tmp_path / "answers.csv"
    answers.write_text(str(files["answers.csv"]), encoding="utf-8")
    a, b = vs[0].answers[0], vs[1].answers[-1]
    sub = tmp_path / "sub.csv"
    sub.write_text(
        "student,quantity,value\n"
        f"s1,{a.quantity},{a.value + 0.5 * a.tolerance}\n"
        f"s2,{b.quantity},{b.value + 2 * b.tolerance + 1}\n",
        encoding="utf-8",
    )
    g = grading.grade(answers, sub)
    got = {(m.student, m.quantity): m for m in g.marks}
    assert got[("s1", a.quantity)].ok and not got[("s2", b.quantity)].ok
    assert got[("s2", b.quantity)].off == pytest.approx(2 * b.tolerance + 1)
    assert len(g.marks) == sum(len(v.answers) for v in vs)  # every quantity of every student
    table = grading.grade_table(g)
    assert "within" in table and "off by +" in table and "no submission" in table


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("name\nAda\n", "must name an 'id' column"),
        ("id,name\n1,A\n1,B\n", "appears twice"),
        ("id\n\n", "no student"),
    ],
)
def test_student_lists_refused(tmp_path: Path, text: str, match: str) -> None:
    p = tmp_path / "class.csv"
    p.write_text(text, encoding="utf-8")
    with pytest.raises(UserError, match=match):
        ws.read_students(p)


def test_construction_without_sampler_is_refused() -> None:
    with pytest.raises(UserError, match="no sampler"):
        ws.build_worksheets(["demo"], [ws.Student("1")], 1, A3)
