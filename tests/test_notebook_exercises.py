"""The exercises in the real notebooks (whatever exists at test time) follow the
convention, are registered, and their stored checks say "correct"."""
from pathlib import Path

import nbformat
import pytest

from pendulum import course, exercises

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def _series(folder):
    return course.series(folder) if Path(folder).is_dir() else []


def check_series_exercises(folder):
    """Assert that the exercises of the series in ``folder`` are sound (solutions copy)."""
    paths = _series(folder)
    report = course.lint(paths)
    assert report.problems == [], "\n".join(report.problems)
    # A plain-text scan, independent of the lint's cell parsing: every id a
    # notebook mentions (check("NN.K"...) or answer_NN_K) must be an exercise
    # the lint found, checked exactly once. With no exercises yet both are
    # empty; once there are, an exercise the lint misses makes them differ.
    mentioned = set()
    for path in paths:
        mentioned |= course.referenced_ids(nbformat.read(str(path), as_version=4))
    assert sorted(report.ids) == sorted(mentioned)
    assert set(report.ids) <= set(exercises.REGISTRY)
    for found in report.exercises:
        assert f"[{found.id}] correct" in found.output, (found.notebook, found.id, found.output)
    return report


def test_notebook_exercises_follow_the_convention():
    check_series_exercises(NOTEBOOKS)


def test_handout_copy_keeps_every_exercise_unanswered():
    # The handout is the series minus its solution cells: what is left of each
    # exercise is the question, the stub (answer = None) and the check.
    for path in _series(NOTEBOOKS):
        nb = nbformat.read(str(path), as_version=4)
        stripped, removed = course.strip_solutions(nb)
        report = course.exercise_cells(stripped, path.name, require_outputs=False, handout=True)
        assert report.problems == [], "\n".join(report.problems)
        assert removed >= len(report.exercises), "each exercise loses its solution cell"


def _write(folder, cells):
    folder.mkdir(exist_ok=True)
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# 03 test")] + cells
    nbformat.write(nb, str(folder / "03-test.ipynb"))


def test_the_series_check_can_fail(tmp_path):
    # -m2 g l2 / 2 with Table 1 (exercise 03.1); the stored output below stands in for running it.
    good = course.new_exercise("03.1", "Energy?", "answer_03_1 = -9.98")
    good[-1].outputs = [nbformat.v4.new_output("stream", name="stdout", text="[03.1] correct.\n")]
    _write(tmp_path / "ok", good)
    assert check_series_exercises(tmp_path / "ok").ids == ["03.1"]

    # An exercise written outside the convention (no check() call the lint
    # recognises) is still mentioned, so the two id sets differ.
    loose = [nbformat.v4.new_markdown_cell("Q"), nbformat.v4.new_code_cell("answer_03_2 = None"),
             nbformat.v4.new_code_cell("from pendulum.exercises import check as c\nc('03.2', answer_03_2)")]
    _write(tmp_path / "loose", loose)
    with pytest.raises(AssertionError):
        check_series_exercises(tmp_path / "loose")

    wrong = course.new_exercise("03.1", "Energy?", "answer_03_1 = 0.0")
    wrong[-1].outputs = [nbformat.v4.new_output("stream", name="stdout", text="[03.1] not yet: ...\n")]
    _write(tmp_path / "wrong", wrong)
    with pytest.raises(AssertionError, match="does not say"):
        check_series_exercises(tmp_path / "wrong")
