"""The exercises in the real notebooks (whatever exists at test time) follow the
student convention, are registered, and nothing committed gives an answer away;
the instructor copy built from them follows its convention too."""
from pathlib import Path

import nbformat
import pytest

from pendulum.course.copies import insert_solutions, strip_solutions
from pendulum.course.lint import BEGIN_SOLUTION, exercise_cells, lint, new_exercise, referenced_ids
from pendulum.course.series import series
from pendulum.course import exercises

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def _series(folder):
    return series(folder) if Path(folder).is_dir() else []


def check_series_exercises(folder, complete=True):
    """Assert that the exercises of the student series in ``folder`` are sound
    (``complete``: every registered exercise of each notebook is in it)."""
    paths = _series(folder)
    report = lint(paths, complete=complete)
    assert report.problems == [], "\n".join(report.problems)
    # A plain-text scan, independent of the lint's cell parsing: every id a
    # notebook mentions (check("NN.K"...) or answer_NN_K) must be an exercise
    # the lint found, checked exactly once. With no exercises yet both are
    # empty; once there are, an exercise the lint misses makes them differ.
    mentioned = set()
    for path in paths:
        nb = nbformat.read(str(path), as_version=4)
        mentioned |= referenced_ids(nb)
        # Nothing committed holds or prints a solution.
        for cell in nb.cells:
            assert "solution" not in cell.metadata.get("tags", []), (path.name, cell.source[:80])
            assert BEGIN_SOLUTION not in cell.source, (path.name, cell.source[:80])
    assert sorted(report.ids) == sorted(mentioned)
    assert set(report.ids) <= set(exercises.REGISTRY)
    for found in report.exercises:
        assert found.output.startswith(f"[{found.id}] no answer yet:"), (found.notebook, found.id, found.output)
        assert found.check == found.answer + 1  # nothing between the answer and its check
    return report


def test_notebook_exercises_follow_the_convention():
    report = check_series_exercises(NOTEBOOKS)
    # Every registered exercise is in its notebook (the series is complete).
    present = {p.name[:2] for p in _series(NOTEBOOKS)}
    assert sorted(report.ids) == sorted(i for i in exercises.ids() if i[:2] in present)


def test_instructor_copy_of_the_series_follows_its_convention():
    # Built in memory from the committed notebooks, as `python -m pendulum.course instructor` does.
    for path in _series(NOTEBOOKS):
        nb = nbformat.read(str(path), as_version=4)
        copy, inserted = insert_solutions(nb, path.name)
        report = exercise_cells(copy, path.name, instructor=True, complete=True)
        assert report.problems == [], "\n".join(report.problems)
        assert inserted == len(report.exercises) and len(copy.cells) == len(nb.cells)
        for found in report.exercises:
            assert found.answer == found.solution == found.check - 1  # the solution ends the answer cell
            assert found.output == exercises.verdict_text(found.id, "correct") + "\n"
        stripped, removed = strip_solutions(copy)
        assert removed == inserted and [c.source for c in stripped.cells] == [c.source for c in nb.cells]


# Each question comes before anything that answers it: for the exercises whose answer the
# notebook shows, the first cell (by the start of its source) that gives it away.
GIVEAWAYS = {
    "04.1": ("04-all-parameters.ipynb", "## 1. The cart runs away"),
    "05.2": ("05-inverse-dynamics.ipynb", "ff = {g2: tr.FeedForward(traj[g2], P)"),    # plots Fk(t)
    "05.1": ("05-inverse-dynamics.ipynb", "### Which point runs on the circle?"),       # bar 2 above B
    "06.1": ("06-lqr.ipynb", "p = pd.PAPER\nXd = lqr.PAPER_XD"),                      # prints the eigenvalues
    "06.2": ("06-lqr.ipynb", "p = pd.PAPER\nXd = lqr.PAPER_XD"),                      # prints B
}


@pytest.mark.parametrize("id_", sorted(GIVEAWAYS))
def test_questions_come_before_what_answers_them(id_):
    name, start = GIVEAWAYS[id_]
    nb = nbformat.read(str(NOTEBOOKS / name), as_version=4)
    report = exercise_cells(nb, name)
    (found,) = [e for e in report.exercises if e.id == id_]
    giveaway = [i for i, c in enumerate(nb.cells) if c.source.startswith(start)]
    assert len(giveaway) == 1, (name, start)
    assert found.check < giveaway[0], f"exercise {id_} is asked after cell {giveaway[0]} answers it"


# --------------------------------------------------------------------------- the checks can fail

def _stored(cells, text):
    cells[-1].outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
    return cells


def _write(folder, cells):
    folder.mkdir(exist_ok=True)
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# 03 test")] + cells
    nbformat.write(nb, str(folder / "03-test.ipynb"))


def test_the_series_check_can_fail(tmp_path):
    empty = "[03.1] no answer yet: set answer_03_1 to a number [J] ...\n"
    _write(tmp_path / "ok", _stored(new_exercise("03.1", "**Exercise 03.1.** Energy?"), empty))
    assert check_series_exercises(tmp_path / "ok", complete=False).ids == ["03.1"]

    # An exercise written outside the convention (no check() call the lint
    # recognises) is still mentioned, so the two id sets differ.
    loose = [nbformat.v4.new_markdown_cell("Q"), nbformat.v4.new_code_cell("answer_03_2 = None"),
             nbformat.v4.new_code_cell("from pendulum.course.exercises import check as c\nc('03.2', answer_03_2)")]
    _write(tmp_path / "loose", loose)
    with pytest.raises(AssertionError):
        check_series_exercises(tmp_path / "loose", complete=False)

    # A stored "correct" in a student notebook gives the answer away.
    _write(tmp_path / "answered", _stored(new_exercise("03.1", "**Exercise 03.1.** Energy?"),
                                          "[03.1] correct.\n"))
    with pytest.raises(AssertionError, match="must be its verdict"):
        check_series_exercises(tmp_path / "answered", complete=False)

    # The old convention: a hidden solution cell between the answer and the check.
    cells = _stored(new_exercise("03.1", "**Exercise 03.1.** Energy?"), empty)
    cells.insert(2, nbformat.v4.new_code_cell("answer_03_1 = -9.98", metadata={"tags": ["solution"]}))
    _write(tmp_path / "solved", cells)
    with pytest.raises(AssertionError, match="a cell tagged .solution."):
        check_series_exercises(tmp_path / "solved", complete=False)

    # The tiny series lacks 03.2 and 03.3, which a complete series must have.
    with pytest.raises(AssertionError, match="registered exercise 03.2 is not in its notebook"):
        check_series_exercises(tmp_path / "ok")
