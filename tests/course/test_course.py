"""pendulum.course on a tiny series made here: the student and instructor copies, and the
lint finds broken exercise cells (the book: test_book.py)."""

import nbformat
import pytest

from pendulum.course.cli import main
from pendulum.course.copies import insert_solutions, make_instructor, make_student, strip_solutions
from pendulum.course.lint import exercise_cells, lint, new_exercise
from pendulum.course.series import CourseError
from pendulum.course import exercises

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
    copy, inserted = insert_solutions(nb, "00-the-system.ipynb")
    assert inserted == 1 and len(copy.cells) == len(nb.cells) + 1 and len(nb.cells) == 5, "the original is left alone"
    answer, solution, check = copy.cells[3:6]
    assert "answer" in answer.metadata.tags and solution.metadata.tags == ["solution"]
    # nbgrader's markers and cell metadata, around the registry's solution; no stored output.
    lines = solution.source.splitlines()
    assert lines[0] == "### BEGIN SOLUTION" and lines[-1] == "### END SOLUTION"
    assert "\n".join(lines[1:-1]) == exercises.REGISTRY["00.1"].solution
    assert solution.metadata.nbgrader["solution"] is True and solution.metadata.nbgrader["grade"] is False
    assert solution.outputs == []
    assert [o.text for o in check.outputs] == ["[00.1] correct.\n"]
    stripped, removed = strip_solutions(copy)
    assert removed == 1 and [c.source for c in stripped.cells] == [c.source for c in nb.cells]
    # A notebook outside the convention is refused, with the lint's reasons.
    broken = _exercise_notebook(NO_ANSWER)
    del broken.cells[3]  # the answer cell
    with pytest.raises(CourseError, match="no cell tagged 'answer'"):
        insert_solutions(broken, "00-the-system.ipynb")


def test_student_and_instructor_copies_execute(tmp_path):
    src = tmp_path / "notebooks"
    src.mkdir()
    nbformat.write(_exercise_notebook(), str(src / "00-the-system.ipynb"))
    (src / "sanitize.cfg").write_text("[x]\nregex: a\nreplace: b\n")
    student = make_student(src, tmp_path / "student", execute=True, timeout=120, log=None)
    instructor = make_instructor(src, tmp_path / "instructor", execute=True, timeout=120, log=None)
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
    assert "holds a solution cell" in text and "followed immediately by its check" in text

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
    instructor.cells[4].source = 'answer_00_1 = "+x"'
    assert "is not the registry's solution" in _problems(instructor, instructor=True, require_outputs=False)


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

