"""pendulum.course on a tiny series made here: the handout strips solutions and
executes, the lint finds broken exercise cells (the book: test_book.py)."""

import nbformat
import pytest

from pendulum import course

v4 = nbformat.v4

SOLUTION = "answer_00_1 = 5.0  # ma + m1 + m2"


def _notebook(cells):
    nb = v4.new_notebook()
    nb.cells = cells
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def _exercise_notebook(check_output=None):
    """Notebook 00 with exercise 00.1 (a real registered id) in the cell convention."""
    cells = [v4.new_markdown_cell("# The system: Table 1 and Figure 1\n\nThree bodies, three coordinates.")]
    cells += course.new_exercise("00.1", "**Exercise 00.1.** What is the total mass [kg]?", SOLUTION)
    if check_output is not None:
        cells[-1].outputs = [v4.new_output("stream", name="stdout", text=check_output)]
        cells[-1].execution_count = 1
    return _notebook(cells)


# --------------------------------------------------------------------------- handout

def test_strip_solutions_removes_only_solution_cells():
    nb = _exercise_notebook()
    stripped, removed = course.strip_solutions(nb)
    assert removed == 1
    assert len(stripped.cells) == len(nb.cells) - 1
    assert all("solution" not in c.metadata.get("tags", []) for c in stripped.cells)
    assert any("answer" in c.metadata.get("tags", []) for c in stripped.cells)
    assert len(nb.cells) == 5, "the original is left alone"


def test_handout_strips_and_executes(tmp_path):
    src, out = tmp_path / "notebooks", tmp_path / "handout"
    src.mkdir()
    nbformat.write(_exercise_notebook(), str(src / "00-the-system.ipynb"))
    (src / "sanitize.cfg").write_text("[x]\nregex: a\nreplace: b\n")
    written = course.make_handout(src, out, timeout=120, log=None)
    assert written == [out / "00-the-system.ipynb"]
    assert (out / "sanitize.cfg").exists(), "support files travel with the notebooks"
    nb = nbformat.read(str(written[0]), as_version=4)
    assert SOLUTION not in "".join(c.source for c in nb.cells)
    check_cell = nb.cells[-1]
    text = "".join(o.get("text", "") for o in check_cell.outputs)
    assert text.startswith("[00.1] no answer yet"), text
    report = course.lint(written, handout=True)
    assert report.ids == ["00.1"] and report.problems == []


def test_handout_reports_a_notebook_that_needs_its_solution(tmp_path):
    src = tmp_path / "notebooks"
    src.mkdir()
    nb = _exercise_notebook()
    nb.cells.append(v4.new_code_cell("assert answer_00_1 is not None"))  # breaks the convention
    nbformat.write(nb, str(src / "00-the-system.ipynb"))
    with pytest.raises(course.CourseError, match="does not run without its solutions"):
        course.make_handout(src, tmp_path / "out", timeout=120, log=None)


def test_command_line(tmp_path, capsys):
    (tmp_path / "notebooks").mkdir()
    nbformat.write(_exercise_notebook("[00.1] correct.\n"), str(tmp_path / "notebooks" / "00-the-system.ipynb"))
    # The book itself is tested in test_book.py; here only that the command builds it.
    status = course.main(["site", "--source", str(tmp_path / "notebooks"), "--out", str(tmp_path / "s")])
    assert status == 0 and (tmp_path / "s" / "index.html").exists()
    assert course.main(["handout", "--source", str(tmp_path / "missing")]) == 1
    assert "error: source must be a folder" in capsys.readouterr().err
    assert course.main(["lint", str(tmp_path / "notebooks" / "00-the-system.ipynb")]) == 0
    assert "1 exercise(s) in 1 notebook(s), 0 problem(s)" in capsys.readouterr().out


# --------------------------------------------------------------------------- lint

def test_lint_accepts_the_convention():
    report = course.exercise_cells(_exercise_notebook("[00.1] correct.\n"), "00-the-system.ipynb")
    assert report.ids == ["00.1"] and report.problems == []


def _problems(nb, name="00-the-system.ipynb", **kw):
    return " | ".join(course.exercise_cells(nb, name, **kw).problems)


def test_lint_finds_broken_exercises():
    nb = _exercise_notebook("[00.1] correct.\n")
    assert "does not say '[00.1] correct'" in _problems(_exercise_notebook("[00.1] not yet: ...\n"))
    assert "does not say" in _problems(_exercise_notebook())
    assert "belongs in notebook 00" in _problems(nb, "03-free.ipynb")

    hidden = _exercise_notebook("[00.1] correct.\n")
    hidden.cells[3].metadata.pop("jupyter")
    assert "source_hidden" in _problems(hidden)

    no_solution = _exercise_notebook("[00.1] correct.\n")
    del no_solution.cells[3]
    assert "no cell tagged 'solution'" in _problems(no_solution)
    assert _problems(no_solution, require_outputs=False, handout=True) == ""

    unregistered = _exercise_notebook("[00.9] correct.\n")
    unregistered.cells[-1].source = unregistered.cells[-1].source.replace('"00.1"', '"00.9"')
    text = _problems(unregistered)
    assert "00.9 is not registered" in text and "must be given answer_00_9" in text
    assert "but no check('00.1', answer_00_1) cell" in text

    ignored = _exercise_notebook("[00.1] correct.\n")
    ignored.cells[-1].source = "# NBVAL_IGNORE_OUTPUT\n" + ignored.cells[-1].source
    assert "a check cell is a check" in _problems(ignored)

    semicolon = _exercise_notebook("[00.1] correct.\n")
    semicolon.cells[-1].source += ";"
    assert "no ';' after check" in _problems(semicolon)

    order = _exercise_notebook("[00.1] correct.\n")
    order.cells[2], order.cells[3] = order.cells[3], order.cells[2]
    assert "must follow its markdown question" in _problems(order)


def test_lint_finds_an_id_checked_in_two_notebooks(tmp_path):
    for name in ("00-a.ipynb", "00-b.ipynb"):
        nbformat.write(_exercise_notebook("[00.1] correct.\n"), str(tmp_path / name))
    report = course.lint(sorted(tmp_path.glob("*.ipynb")))
    assert any("also checked in 00-a.ipynb" in p for p in report.problems)


def test_new_exercise_validates():
    with pytest.raises(ValueError, match="registered"):
        course.new_exercise("42.1", "?", "answer_42_1 = 1")
    with pytest.raises(ValueError, match="must assign answer_00_1"):
        course.new_exercise("00.1", "?", "x = 5")
