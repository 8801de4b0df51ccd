"""One nbgrader assignment per session of the guide, written by the course CLI (issue 28, item 4); the round
trip through nbgrader itself is tests/course/test_nbgrader.py's."""
from pathlib import Path

import pytest

from pendulum.course import exercises, grading
from pendulum.course.assignments import make_assignments, plan
from pendulum.course.lint import lint
from pendulum.course.series import read_notebook, series

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def test_every_notebook_of_the_series_is_in_one_assignment():
    assignments = plan(NOTEBOOKS)
    assert list(assignments)[:5] == ["session1", "session2", "session3", "session4", "project"]
    names = [name for members in assignments.values() for name in members]
    assert sorted(names) == [p.name for p in series(NOTEBOOKS)]
    assert assignments["project"] == ["09-two-wheeled-robot.ipynb"]
    assert [n[:2] for n in assignments["session4"]] == ["06", "08"]


def test_a_notebook_outside_the_plan_is_an_assignment_of_its_own():
    assert grading.assignment_of("11-furuta.ipynb") == "notebook11"
    assert grading.assignment_of("10-lab-rig.ipynb") == "lab"
    assert grading.assignment_of("07") == "session3"
    with pytest.raises(ValueError, match="two-digit number"):
        grading.assignment_of("lab.ipynb")


def test_points_by_effort():
    # At least three distinct weights, 02.3 (an hour) the heaviest, a prediction the lightest.
    assert len(set(grading.EFFORT.values())) >= 3 and set(grading.EFFORT.values()) <= set(grading.EFFORT_LEVELS)
    assert grading.points("02.3") == max(grading.EFFORT.values()) > grading.points("00.1") == 1
    assert grading.points("99.9") == grading.POINTS  # not in the table yet: one point
    assert grading.check_metadata("02.3")["points"] == 5 and grading.check_metadata("02.3", 2)["points"] == 2


def test_the_assignments_are_instructor_copies_worth_their_points(tmp_path):
    written = make_assignments(NOTEBOOKS, tmp_path, log=None)
    assert sorted(written) == sorted(plan(NOTEBOOKS))
    for name, paths in written.items():
        folder = tmp_path / name
        assert sorted(p.name for p in folder.glob("*.ipynb")) == plan(NOTEBOOKS)[name]
        assert (folder / "sanitize.cfg").exists()  # what the notebooks read beside them
        report = lint(paths, instructor=True)
        assert report.problems == [] and report.exercises
        for found in report.exercises:
            nb = read_notebook(folder / found.notebook)
            assert nb.cells[found.check].metadata.nbgrader["points"] == grading.points(found.id)
    total = sum(grading.points(i) for i in exercises.ids())
    assert sum(grading.points(e) for ps in written.values() for e in lint(ps, instructor=True).ids) == total


def test_only_names_assignments(tmp_path):
    assert list(make_assignments(NOTEBOOKS, tmp_path, only=["session1"], log=None)) == ["session1"]
    assert [p.name for p in tmp_path.iterdir()] == ["session1"]
    with pytest.raises(ValueError, match="only must name assignments of the series"):
        make_assignments(NOTEBOOKS, tmp_path, only=["session9"], log=None)
