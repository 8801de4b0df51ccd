"""pendulum.course on a tiny series made here: the student and instructor copies, nbgrader's metadata,
and the lint finds broken exercise cells (the book: test_book.py; nbgrader itself: test_nbgrader.py)."""
import re

import nbformat
import pytest

from pendulum.course.cli import main
from pendulum.course.copies import insert_solutions, make_instructor, make_student, strip_solutions
from pendulum.course.lint import exercise_cells, lint, new_exercise
from pendulum.course.series import CourseError
from pendulum.course import exercises, grading

v4 = nbformat.v4

NO_ANSWER = "[00.1] no answer yet: set answer_00_1 to ...\n"


def _notebook(cells):
    nb = v4.new_notebook()
    nb.cells = cells
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def _exercise_notebook(check_output=None):
    """Notebook 00 with exercise 00.1 (a real registered id) in the student convention."""
    cells = [v4.new_markdown_cell("# The system: Table 1 and Figure 1\n\nThree bodies, three coordinates."),
             v4.new_code_cell("import numpy as np\n\nimport pendulum as pd")]
    cells += new_exercise("00.1", "**Exercise 00.1.** Which way does the cart start to move?")
    if check_output is not None:
        cells[-1].outputs = [v4.new_output("stream", name="stdout", text=check_output)]
        cells[-1].execution_count = 1
    return _notebook(cells)


# --------------------------------------------------------------------------- student and instructor copies

def test_insert_and_strip_solutions():
    nb = _exercise_notebook(NO_ANSWER)
    for cell in nb.cells[3:5]:
        del cell.metadata["nbgrader"]  # the copy writes nbgrader's metadata itself where it is missing
    copy, inserted = insert_solutions(nb, "00-the-system.ipynb")
    assert inserted == 1 and len(copy.cells) == len(nb.cells) == 5, "no cell added"
    assert "nbgrader" not in nb.cells[3].metadata, "the original is left alone"
    answer, check = copy.cells[3:5]
    assert answer.metadata.tags == ["answer"]
    # The student's line, then the registry's solution between nbgrader's markers; no stored output.
    lines = answer.source.splitlines()
    assert lines[0] == nb.cells[3].source and lines[1] == "### BEGIN SOLUTION" and lines[-1] == "### END SOLUTION"
    assert "\n".join(lines[2:-1]) == exercises.REGISTRY["00.1"].solution
    assert answer.outputs == []
    # nbgrader's metadata: the answer is its solution cell, the check an autograded test worth points.
    assert answer.metadata.nbgrader == grading.answer_metadata("00.1")
    assert answer.metadata.nbgrader["solution"] is True and answer.metadata.nbgrader["grade"] is False
    assert check.metadata.nbgrader == grading.check_metadata("00.1")
    assert check.metadata.nbgrader["grade"] is True and check.metadata.nbgrader["points"] > 0
    assert [o.text for o in check.outputs] == ["[00.1] correct.\n"]
    stripped, removed = strip_solutions(copy)
    assert removed == 1 and [c.source for c in stripped.cells] == [c.source for c in nb.cells]
    # A notebook outside the convention is refused, with the lint's reasons.
    broken = _exercise_notebook(NO_ANSWER)
    del broken.cells[3]  # the answer cell
    with pytest.raises(CourseError, match="no cell tagged 'answer'"):
        insert_solutions(broken, "00-the-system.ipynb")


def test_grading_metadata_is_written_once_and_keeps_everything_else(tmp_path, capsys):
    nb = _exercise_notebook(NO_ANSWER)
    for cell in nb.cells[3:5]:
        del cell.metadata["nbgrader"]  # a notebook from before the grading metadata
    path = tmp_path / "00-the-system.ipynb"
    nbformat.write(nb, str(path))
    assert "has no nbgrader metadata; run python -m pendulum.course grading-metadata" in _problems(nb)
    assert main(["grading-metadata", str(tmp_path)]) == 0
    assert "nbgrader metadata on 2 cell(s)" in capsys.readouterr().out
    fixed = nbformat.read(str(path), as_version=4)
    assert exercise_cells(fixed, path.name).problems == []
    for before, after in zip(nb.cells, fixed.cells):
        assert before.source == after.source and before.get("outputs") == after.get("outputs")
        assert {k: v for k, v in after.metadata.items() if k != "nbgrader"} == dict(before.metadata)
    # The check is worth the exercise's points by effort (grading.EFFORT), and a second run changes nothing.
    assert fixed.cells[4].metadata.nbgrader["points"] == grading.points("00.1") == grading.EFFORT["00.1"]
    text = path.read_bytes()
    assert main(["grading-metadata", str(path)]) == 0 and path.read_bytes() == text
    assert "up to date" in capsys.readouterr().out
    # Points set by hand in a notebook of the series are the course's again after the command (a lecturer
    # weighs in nbgrader's source, build/nbgrader/source/, after `python -m pendulum.course assignments`).
    fixed.cells[4].metadata.nbgrader["points"] = 7
    nbformat.write(fixed, str(path))
    assert main(["grading-metadata", str(path)]) == 0
    assert nbformat.read(str(path), as_version=4).cells[4].metadata.nbgrader["points"] == grading.points("00.1")


def test_the_lint_finds_wrong_grading_metadata():
    nb = _exercise_notebook(NO_ANSWER)
    nb.cells[4].metadata.nbgrader["grade"] = False
    assert "the check cell (nbgrader's autograded test) of 00.1 has the nbgrader metadata" in _problems(nb)
    nb = _exercise_notebook(NO_ANSWER)
    nb.cells[4].metadata.nbgrader["points"] = 0
    assert "must be worth points > 0" in _problems(nb)
    nb = _exercise_notebook(NO_ANSWER)
    nb.cells[1].metadata["nbgrader"] = grading.check_metadata("00.9")
    assert "nbgrader grades only the answer and check cells" in _problems(nb)
    nb = _exercise_notebook(NO_ANSWER)
    nb.cells[4].metadata.nbgrader["checksum"] = "abc"  # nbgrader's own key, in its release: no problem
    assert _problems(nb) == ""


def test_check_raises_under_nbgrader_unless_correct(monkeypatch, capsys):
    right = exercises.expected("00.1")
    monkeypatch.delenv(exercises.GRADING_ENV, raising=False)
    exercises.check("00.1", None)  # a student's Run All: the verdict, no exception
    assert capsys.readouterr().out.startswith("[00.1] no answer yet")
    for mode in ("autograde", "validate"):  # nbgrader's values
        monkeypatch.setenv(exercises.GRADING_ENV, mode)
        for answer, status in ((None, "no answer yet"), ("stays" if right != "stays" else "+x", "not yet")):
            with pytest.raises(exercises.NotCorrect, match=re.escape(f"[00.1] {status}")):
                exercises.check("00.1", answer)
        exercises.check("00.1", right)
        assert capsys.readouterr().out == "[00.1] correct.\n", "a right answer prints its verdict, once"


def test_student_and_instructor_copies_execute(tmp_path, capfd):
    src = tmp_path / "notebooks"
    src.mkdir()
    nbformat.write(_exercise_notebook(), str(src / "00-the-system.ipynb"))
    (src / "sanitize.cfg").write_text("[x]\nregex: a\nreplace: b\n")
    student = make_student(src, tmp_path / "student", execute=True, timeout=120, log=None)
    instructor = make_instructor(src, tmp_path / "instructor", execute=True, timeout=120, log=None)
    # The kernels' log goes to this process's stderr: ipykernel 7 warns there of a kernel on plain TCP;
    # the course's kernels get CurveZMQ keys (pendulum.course.series.kernel_config) and say nothing.
    assert "without encryption" not in capfd.readouterr().err
    assert student == [tmp_path / "student" / "00-the-system.ipynb"]
    assert (tmp_path / "instructor" / "sanitize.cfg").exists(), "support files travel with the notebooks"
    for path, instructor_copy, start in ((student[0], False, "[00.1] no answer yet"),
                                          (instructor[0], True, "[00.1] correct.")):
        nb = nbformat.read(str(path), as_version=4)
        text = "".join(o.get("text", "") for o in nb.cells[-1].outputs)
        assert text.startswith(start) and text.count("\n") == 1, text  # the verdict, once
        assert [o.output_type for o in nb.cells[-1].outputs] == ["stream"], "no Out[...]"
        report = lint([path], instructor=instructor_copy, complete=False)
        assert report.ids == ["00.1"] and report.problems == []
    # The old command name writes the student copy.
    assert main(["handout", "--source", str(src), "--out", str(tmp_path / "handout")]) == 0
    assert (tmp_path / "handout" / "00-the-system.ipynb").exists()


def test_a_copy_that_does_not_run_is_reported(tmp_path):
    src = tmp_path / "notebooks"
    src.mkdir()
    nb = _exercise_notebook()
    nb.cells.append(v4.new_code_cell("assert answer_00_1 is not None"))  # breaks the convention
    nbformat.write(nb, str(src / "00-the-system.ipynb"))
    with pytest.raises(CourseError, match="the student copy does not run"):
        make_student(src, tmp_path / "out", execute=True, timeout=120, log=None)


def test_command_line(tmp_path, capsys):
    (tmp_path / "notebooks").mkdir()
    instructor, _ = insert_solutions(_exercise_notebook(NO_ANSWER), "00-the-system.ipynb")
    nbformat.write(instructor, str(tmp_path / "notebooks" / "00-the-system.ipynb"))
    # The book itself is tested in test_book.py; here only that the command builds it.
    status = main(["site", "--source", str(tmp_path / "notebooks"), "--out", str(tmp_path / "s")])
    assert status == 0 and (tmp_path / "s" / "index.html").exists()
    assert main(["handout", "--source", str(tmp_path / "missing")]) == 1
    assert "error: source must be a folder" in capsys.readouterr().err
    assert main(["lint", "--instructor", str(tmp_path / "notebooks" / "00-the-system.ipynb")]) == 0
    assert "1 exercise(s) in 1 notebook(s), 0 problem(s)" in capsys.readouterr().out


# --------------------------------------------------------------------------- lint

def test_lint_accepts_the_convention():
    report = exercise_cells(_exercise_notebook(NO_ANSWER), "00-the-system.ipynb")
    assert report.ids == ["00.1"] and report.problems == []


def _problems(nb, name="00-the-system.ipynb", **kw):
    return " | ".join(exercise_cells(nb, name, **kw).problems)


def test_lint_finds_broken_exercises():
    nb = _exercise_notebook(NO_ANSWER)
    assert "must be its verdict '[00.1] no answer yet'" in _problems(_exercise_notebook("[00.1] correct.\n"))
    assert "must be its verdict" in _problems(_exercise_notebook())
    assert "belongs in notebook 00" in _problems(nb, "03-free.ipynb")
    assert "registered exercise 00.2 is not in its notebook" in _problems(nb, complete=True)

    shown = _exercise_notebook(NO_ANSWER)
    shown.cells[-1].outputs.append(v4.new_output("execute_result", data={"text/plain": "False"}, execution_count=1))
    assert "shows execute_result besides its verdict" in _problems(shown)

    solved = _exercise_notebook(NO_ANSWER)
    solved.cells.insert(4, v4.new_code_cell('answer_00_1 = "+x"', metadata={"tags": ["solution"]}))
    text = _problems(solved)
    assert "a cell tagged 'solution'" in text and "followed immediately by its check" in text
    solved = _exercise_notebook(NO_ANSWER)
    solved.cells[3].source += '\n### BEGIN SOLUTION\nanswer_00_1 = "+x"\n### END SOLUTION'
    assert "a student notebook holds a solution" in _problems(solved)

    overwritten = _exercise_notebook(NO_ANSWER)
    overwritten.cells.insert(1, v4.new_code_cell('answer_00_1 = "+x"'))  # before the question, untagged
    assert "only the answer cell may assign answer_00_1" in _problems(overwritten)

    unregistered = _exercise_notebook("[00.9] no answer yet\n")
    unregistered.cells[-1].source = unregistered.cells[-1].source.replace('"00.1"', '"00.9"')
    text = _problems(unregistered)
    assert "00.9 is not registered" in text and "must be given answer_00_9" in text
    assert "but no check('00.1', answer_00_1) cell" in text

    ignored = _exercise_notebook(NO_ANSWER)
    ignored.cells[-1].source = "# NBVAL_IGNORE_OUTPUT\n" + ignored.cells[-1].source
    assert "a check cell is a check" in _problems(ignored)

    semicolon = _exercise_notebook(NO_ANSWER)
    semicolon.cells[-1].source += ";"
    assert "no ';' after check" in _problems(semicolon)

    order = _exercise_notebook(NO_ANSWER)
    order.cells[2], order.cells[3] = order.cells[3], order.cells[2]
    assert "must follow its markdown question" in _problems(order)

    # The instructor copy: the solution must be the registry's, between answer and check.
    instructor, _ = insert_solutions(nb, "00-the-system.ipynb")
    assert _problems(instructor, instructor=True, require_outputs=False) == ""
    instructor.cells[3].source = 'answer_00_1 = None\n### BEGIN SOLUTION\nanswer_00_1 = "+x"\n### END SOLUTION'
    assert "must end in the registry's solution" in _problems(instructor, instructor=True, require_outputs=False)
    instructor.cells[3].source = "answer_00_1 = None"
    assert "needs the solution of 00.1" in _problems(instructor, instructor=True, require_outputs=False)


def test_lint_wants_the_exercises_numbered_in_reading_order():
    # Two real exercises of notebook 00, in the order 00.2, 00.1: a student meets "00.2" first.
    cells = [v4.new_markdown_cell("# The system")]
    cells += new_exercise("00.2", "**Exercise 00.2.** The moment of inertia about the joint?")
    cells += new_exercise("00.1", "**Exercise 00.1.** Which way does the cart start to move?")
    swapped = _notebook(list(cells))
    assert "numbered 00.1, 00.2, ... in reading order" in _problems(swapped, require_outputs=False, grading=False)
    swapped.cells[1:4], swapped.cells[4:7] = swapped.cells[4:7], swapped.cells[1:4]
    assert "reading order" not in _problems(swapped, require_outputs=False, grading=False)
    gap = _notebook(cells[:1] + cells[1:4])  # 00.2 alone: 00.1 is missing before it
    assert "with no gap" in _problems(gap, require_outputs=False, grading=False)


def test_lint_finds_an_id_checked_in_two_notebooks(tmp_path):
    for name in ("00-a.ipynb", "00-b.ipynb"):
        nbformat.write(_exercise_notebook(NO_ANSWER), str(tmp_path / name))
    report = lint(sorted(tmp_path.glob("*.ipynb")), complete=False)
    assert any("also checked in 00-a.ipynb" in p for p in report.problems)


def test_new_exercise_validates():
    with pytest.raises(ValueError, match="registered"):
        new_exercise("42.1", "**Exercise 42.1.** ?")
    with pytest.raises(ValueError, match="must name the exercise"):
        new_exercise("00.1", "What?")

