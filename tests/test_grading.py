"""``monge grade``: every student out of their own quantities; blanks, absences, duplicates and bad
lines reported, all at once, the good lines graded all the same; a class of 30 in one run."""

from __future__ import annotations

import csv
import io
import random
from pathlib import Path

import pytest

from drafting.core.errors import UserError
from drafting.sheet import Sheet
from plates import grading
from plates import worksheet as ws
from plates.cli import main

KEY = """student,name,variant,construction,scale,quantity,label,value,tolerance,unit
1,Ada,SL-1,skew-lines,1:1,distance,|MN|,13.429371,0.61,mm
1,Ada,SL-1,skew-lines,1:1,M.X,X_M,37.991119,0.97,mm
1,Ada,TL-1,true-length,1:1,distance,|AB|,50.0,0.5,mm
1,Ada,TL-1,true-length,1:1,alpha,α,30.0,1.5,deg
2,Blaise,SL-2,skew-lines,2:1,distance,|MN|,18.836632,0.62,mm
3,,SL-3,skew-lines,1:1,distance,|MN|,37.2,0.68,mm
3,,SL-3,skew-lines,1:1,N.Z,Z_N,17.18,0.97,mm
"""


def _grade(tmp_path: Path, submissions: str, key: str = KEY) -> grading.Grades:
    (tmp_path / "answers.csv").write_text(key, encoding="utf-8")
    (tmp_path / "sub.csv").write_text(submissions, encoding="utf-8")
    return grading.grade(tmp_path / "answers.csv", tmp_path / "sub.csv")


def _by(g: grading.Grades) -> dict[tuple[str, str, str], grading.Mark]:
    return {(m.student, m.construction, m.quantity): m for m in g.marks}


def test_each_student_out_of_their_own_quantities(tmp_path: Path) -> None:
    g = _grade(tmp_path, "student,quantity,value\n2,distance,18.9\n3,distance,37.1\n")
    scores = {sid: (sum(m.ok for m in ms), len(ms)) for sid, _, ms in g.students()}
    assert scores == {"1": (0, 4), "2": (1, 1), "3": (1, 2)}
    assert g.absent() == ["1"]  # in the key, no line submitted: listed
    assert _by(g)[("3", "skew-lines", "N.Z")].status == grading.NOT_ANSWERED
    table = grading.grade_table(g)
    assert "no submission from 1 student(s): 1" in table


def test_a_quantity_the_key_leaves_out_is_not_counted(tmp_path: Path) -> None:
    key = KEY + "2,Blaise,SL-2,skew-lines,2:1,M.X,X_M,,,\n"
    g = _grade(tmp_path, "student,quantity,value\n2,M.X,40\n2,distance,18.8\n", key)
    assert not g.problems  # a value for it is read without complaint
    assert [(m.quantity, m.status) for m in g.marks if m.student == "2"] == [("distance", grading.WITHIN)]


def test_blank_is_not_answered_and_not_an_error(tmp_path: Path) -> None:
    g = _grade(tmp_path, "student,quantity,value\n3,distance,\n3,N.Z,17.5\n")
    assert not g.problems
    assert _by(g)[("3", "skew-lines", "distance")].status == grading.NOT_ANSWERED
    assert _by(g)[("3", "skew-lines", "N.Z")].ok


def test_every_bad_line_reported_at_once_and_good_lines_graded(tmp_path: Path) -> None:
    g = _grade(
        tmp_path,
        "student,quantity,value\n"
        "9,distance,1\n"  # 2 unknown student
        "2,zz,1\n"  # 3 unknown quantity
        "2,distance,abc\n"  # 4 not a number
        "3,distance,inf\n"  # 5 not finite
        "3,N.Z,17.2\n"  # 6 good
        "1,distance,50\n",  # 7 ambiguous: skew-lines or true-length
    )
    assert [p.line for p in g.problems] == [2, 3, 4, 5, 7]
    msgs = " | ".join(p.message for p in g.problems)
    for part in (
        "unknown student '9'",
        "no quantity 'zz'",
        "'abc' is not a number",
        "not a finite",
        "ambiguous",
    ):
        assert part in msgs
    assert _by(g)[("3", "skew-lines", "N.Z")].ok


def test_a_duplicate_is_refused_with_both_line_numbers(tmp_path: Path) -> None:
    g = _grade(tmp_path, "student,quantity,value\n2,distance,18.8\n3,N.Z,17\n2,distance,18.83\n")
    mk = _by(g)[("2", "skew-lines", "distance")]
    assert mk.status == grading.REFUSED and not mk.ok
    assert [(p.line, "lines 2 and 4" in p.message) for p in g.problems] == [(4, True)]


def test_codes_labels_and_qualified_names_are_accepted(tmp_path: Path) -> None:
    g = _grade(
        tmp_path,
        "student,quantity,value\n1,skew-lines:distance,13.4\n1,TL-1:distance,50.2\n1,α,31\n1,X_M,40\n",
    )
    assert not g.problems
    got = _by(g)
    assert got[("1", "skew-lines", "distance")].ok and got[("1", "true-length", "distance")].ok
    assert got[("1", "true-length", "alpha")].ok and got[("1", "skew-lines", "M.X")].status == grading.OFF


def test_a_variant_column_picks_the_construction(tmp_path: Path) -> None:
    g = _grade(tmp_path, "student,variant,quantity,value\n1,TL-1,distance,50.4\n1,XX,distance,1\n")
    assert _by(g)[("1", "true-length", "distance")].ok
    assert [p.line for p in g.problems] == [3] and "no variant 'XX'" in g.problems[0].message


@pytest.mark.parametrize("sep", [";", "\t"])
def test_semicolon_and_tab_files_are_read_with_decimal_commas(tmp_path: Path, sep: str) -> None:
    g = _grade(
        tmp_path,
        sep.join(["student", "quantity", "value"]) + "\n" + sep.join(["2", "distance", "18,84"]) + "\n",
    )
    assert _by(g)[("2", "skew-lines", "distance")].ok
    assert g.notes and ("semicolons" in g.notes[0] or "tabs" in g.notes[0])


def test_a_header_without_the_columns_says_what_it_needs(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="the first line must be student,quantity,value"):
        _grade(tmp_path, "id|q|v\n1|c|2\n")


def test_the_table_aligns_and_shows_the_compared_precision(tmp_path: Path) -> None:
    """Values and tolerances at the tolerance's two significant digits (what is compared), every
    column aligned under its heading."""
    for value, result in (("19.45", "within"), ("19.47", "off by +0.63")):
        g = _grade(tmp_path, f"student,quantity,value\n2,distance,{value}\n")
        lines = grading.grade_table(g).splitlines()
        head, body = lines[0], lines[1:8]
        col = head.index("±") + 1  # right-aligned columns end under their heading
        assert all(ln[col - 1] != " " for ln in body)
        row2 = next(ln for ln in body if ln.startswith("2 "))
        assert f" {value} " in row2 and " 18.84 " in row2 and " 0.62 " in row2 and row2.endswith(result)


def test_csv_output_is_one_row_per_student_and_quantity(tmp_path: Path) -> None:
    g = _grade(tmp_path, "student,quantity,value\n2,distance,18.9\n3,N.Z,\n")
    rows = list(csv.DictReader(io.StringIO(grading.grade_csv(g))))
    assert len(rows) == len(KEY.strip().splitlines()) - 1
    assert {r["result"] for r in rows} == {"within", "no submission", "not answered"}
    assert rows[4]["unit"] == "mm" and rows[4]["submitted"] == "18.9"


def test_cli_reports_bad_lines_on_stderr_and_exits_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "answers.csv").write_text(KEY, encoding="utf-8")
    (tmp_path / "sub.csv").write_text("student,quantity,value\n2,distance,18.9\n9,c,1\n", encoding="utf-8")
    assert main(["grade", str(tmp_path / "answers.csv"), str(tmp_path / "sub.csv"), "--format", "csv"]) == 1
    out, err = capsys.readouterr()
    assert "line 3: unknown student '9'" in err and "Traceback" not in err
    assert out.startswith("student,name,variant")


# --- a class of 30 ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def klass(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[ws.Variant]]:
    d = tmp_path_factory.mktemp("class")
    # names from every script the worksheets draw: Latin with every diacritic (ß, Ł, ø, ễ),
    # Greek, Cyrillic, Hebrew and Arabic (the last two set right to left)
    names = ["Émilie Dubois", "Jürgen Groß", "Łukasz Wójcik", "Søren Kierkegård", "Nguyễn Thị Hằng",
             "Ελένη Παπαδοπούλου", "Олена Шевченко", "נועה כהן", "محمد عبد المسيح", "Jiří Dvořák"]  # fmt: skip
    students = [ws.Student(f"s{k:02d}", f"{names[k % 10]} {k}") for k in range(30)]
    files, vs = ws.build_worksheets(["true-length", "line-traces"], students, 2026, Sheet("A3", "landscape"))
    (d / "answers.csv").write_text(str(files["answers.csv"]), encoding="utf-8")
    return d, vs


def test_a_class_of_30_graded_in_one_run(klass: tuple[Path, list[ws.Variant]]) -> None:
    d, vs = klass
    rng = random.Random(30)
    lines = ["student,quantity,value"]
    expect: dict[tuple[str, str, str], str] = {}
    bad: list[int] = []
    absent = {"s07", "s19", "s28"}
    for v in vs:
        sid = v.student.id
        for a in v.answers:
            k = (sid, v.construction, a.quantity)
            if sid in absent:
                expect[k] = "no submission"
                continue
            code = f"{v.construction}:{a.quantity}"
            roll = rng.random()
            if roll < 0.1:
                expect[k] = grading.NOT_ANSWERED  # no line
            elif roll < 0.2:
                lines.append(f"{sid},{code},")  # blank
                expect[k] = grading.NOT_ANSWERED
            elif roll < 0.25:
                lines += [f"{sid},{code},{a.value:.3f}", f"{sid},{code},{a.value + 1:.3f}"]
                bad.append(len(lines))  # the second line is refused, naming both
                expect[k] = grading.REFUSED
            elif roll < 0.3:
                lines.append(f"{sid},{code},twelve")
                bad.append(len(lines))
                expect[k] = grading.NOT_ANSWERED
            elif roll < 0.65:
                lines.append(f"{sid},{code},{a.value + 0.8 * a.tolerance * rng.choice((-1, 1)):.6f}")
                expect[k] = grading.WITHIN
            else:
                lines.append(
                    f"{sid},{code},{a.value + (1.5 + rng.random()) * a.tolerance * rng.choice((-1, 1)):.6f}"
                )
                expect[k] = grading.OFF
    lines.append("s99,true-length:alpha,3")  # a student not in the class
    bad.append(len(lines))
    (d / "sub.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    g = grading.grade(d / "answers.csv", d / "sub.csv")
    assert [p.line for p in g.problems] == bad
    got = {
        (m.student, m.construction, m.quantity): ("no submission" if m.note == "absent" else m.status)
        for m in g.marks
    }
    assert got == expect
    assert set(g.absent()) == absent
    per = {sid: (sum(m.ok for m in ms), len(ms)) for sid, _, ms in g.students()}
    assert len(per) == 30
    for v in vs:
        assert per[v.student.id][1] == sum(len(w.answers) for w in vs if w.student.id == v.student.id)
    table = grading.grade_table(g)
    assert "no submission from 3 student(s)" in table
    assert all(v.student.name in table for v in vs)  # the score table names every student
