"""Grading with nbgrader, for real, on one session's assignment of the series (issues 23 and 28).

The lecturer's round trip of the guide (*Grading*), with the repository's own ``nbgrader_config.py``:
``python -m pendulum.course assignments`` writes nbgrader's source (one assignment per session; here
``session1``, notebooks 00 and 01), ``nbgrader generate_assignment`` releases it, and the release is the student
copy; ``nbgrader autograde`` then scores three submissions: the instructor copy (every solution in place: full
marks), the untouched release (0), and a release with one right and one wrong answer typed in (the right one's
points only). The expected scores come from nbgrader's rule and the course's table of points by effort
(``grading.EFFORT``), not from an earlier run: a test cell that raises scores 0, one that runs through scores
its points.

Needs nbgrader (the ``grading`` extra, part of ``test``); skipped without it.
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader", reason="nbgrader is not installed (pip install -e '.[grading]')")

from pendulum.course import exercises  # noqa: E402
from pendulum.course.cli import main  # noqa: E402
from pendulum.course.copies import make_student, write_grading_metadata  # noqa: E402
from pendulum.course.grading import GRADED_KEYS, SESSIONS, points  # noqa: E402
from pendulum.course.lint import exercise_cells, lint  # noqa: E402
from pendulum.course.series import execute_notebook, read_notebook  # noqa: E402

pytestmark = pytest.mark.slow  # nbgrader executes the two notebooks four times: about 2 minutes

ROOT = Path(__file__).resolve().parents[2]
# Session 1: notebooks 00 and 01, four exercises of two kinds (a choice, numbers) worth 1 and 2 points; they run
# in seconds.
ASSIGNMENT = "session1"
NOTEBOOKS = sorted(p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb") if p.name[:2] in SESSIONS[ASSIGNMENT])


def _nbgrader(root, *args):
    """Run ``nbgrader`` in ``root`` (where nbgrader_config.py is) as a lecturer would; its log on failure."""
    env = dict(os.environ)
    # nbgrader runs alembic, a script of its environment, for its database.
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    result = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=root, env=env, capture_output=True,
                            text=True, timeout=900)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return result.stdout + result.stderr


def _literal(value):
    """What a student types for a value of a choice or number exercise (notebook 00 has both)."""
    return repr(value) if isinstance(value, str) else repr(float(value))


def _graded(cell):
    meta = cell.get("metadata", {}).get("nbgrader", {})
    return {key: meta[key] for key in GRADED_KEYS if key in meta}


def _cells(nb):
    return [(c.cell_type, c.source, c.get("metadata", {}).get("tags", []), _graded(c)) for c in nb.cells]


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    """Session 1's notebooks, with nbgrader's metadata written as the coordinator's command does (the points by
    effort); the shipped nbgrader_config.py; the course CLI's assignment as nbgrader's source; the release."""
    root = tmp_path_factory.mktemp("repo")
    notebooks = root / "notebooks"
    notebooks.mkdir()
    for name in NOTEBOOKS:
        shutil.copy2(ROOT / "notebooks" / name, notebooks)
    shutil.copy2(ROOT / "notebooks" / "sanitize.cfg", notebooks)
    write_grading_metadata([notebooks], log=None)
    shutil.copy2(ROOT / "nbgrader_config.py", root)
    course_dir = root / "build" / "nbgrader"  # where the shipped configuration puts it
    assert main(["assignments", "--source", str(notebooks), "--out", str(course_dir / "source"),
                 "--only", ASSIGNMENT]) == 0
    assert sorted(p.name for p in (course_dir / "source").iterdir()) == [ASSIGNMENT]
    _nbgrader(root, "generate_assignment", ASSIGNMENT)
    return root, course_dir


def test_session_one_is_notebooks_00_and_01():
    assert NOTEBOOKS == ["00-the-system.ipynb", "01-kinematics.ipynb"]


def test_the_release_is_the_student_copy(course, tmp_path):
    root, course_dir = course
    release_dir = course_dir / "release" / ASSIGNMENT
    assert sorted(p.name for p in release_dir.glob("*.ipynb")) == NOTEBOOKS
    student_dir = tmp_path / "student"
    make_student(root / "notebooks", student_dir, log=None)
    for name in NOTEBOOKS:
        student = read_notebook(student_dir / name)
        release = read_notebook(release_dir / name)
        assert lint([release_dir / name], require_outputs=False).problems == []
        # The same cells, sources, tags and nbgrader metadata, no outputs in either; where nbgrader removed a
        # solution region (the end of an answer cell) it leaves the configured stub, empty: one line end.
        answers = {found.answer for found in exercise_cells(student, name).exercises}
        expected = [(kind, source + "\n" if k in answers else source, tags, meta)
                    for k, (kind, source, tags, meta) in enumerate(_cells(student))]
        assert _cells(release) == expected
        assert all(not c.get("outputs") for c in release.cells)
        assert all(not c.get("outputs") for c in student.cells)
        # The points by effort are in the release, one cell per exercise.
        checks = [c for c in release.cells if _graded(c).get("grade")]
        assert [c.metadata.nbgrader["points"] for c in checks] == \
            [points(found.id) for found in exercise_cells(student, name).exercises]
        # Run All never stops in the release: each check prints "no answer yet" (NBGRADER_EXECUTION is unset).
        execute_notebook(release, release_dir, timeout=600)
        assert len(checks) == len(answers) >= 2
        assert all(o.output_type == "stream" and "] no answer yet:" in o.text for c in checks for o in c.outputs)


def _found(release):
    return [(name, e) for name in NOTEBOOKS for e in exercise_cells(read_notebook(release / name), name).exercises]


def test_autograde_scores_full_marks_nothing_and_each_right_answer(course):
    root, course_dir = course
    release = course_dir / "release" / ASSIGNMENT
    submitted = course_dir / "submitted"
    shutil.copytree(course_dir / "source" / ASSIGNMENT, submitted / "instructor" / ASSIGNMENT)
    shutil.copytree(release, submitted / "untouched" / ASSIGNMENT)
    # One right answer typed in (the expected value itself) to an exercise worth 2 points, one wrong (twice it,
    # or another choice) to one worth 1; the other exercises are left untouched.
    found = _found(release)
    right = next((name, e) for name, e in found if points(e.id) == 2)
    wrong = next((name, e) for name, e in found if points(e.id) == 1)
    shutil.copytree(release, submitted / "mixed" / ASSIGNMENT)
    r, w = right[1], wrong[1]
    value = exercises.expected(w.id)
    choices = exercises.REGISTRY[w.id].choices
    typed = next(c for c in choices if c != value) if choices else 2 * value + 1
    assert exercises.verdict(r.id, exercises.expected(r.id)).correct
    assert not exercises.verdict(w.id, typed).correct
    for (name, e), literal in ((right, _literal(exercises.expected(r.id))), (wrong, _literal(typed))):
        path = submitted / "mixed" / ASSIGNMENT / name
        nb = read_notebook(path)
        nb.cells[e.answer].source = f"{exercises.answer_variable(e.id)} = {literal}"
        nbformat.write(nb, str(path))

    log = _nbgrader(root, "autograde", ASSIGNMENT)
    assert "without encryption" not in log, "nbgrader's kernels run with CurveZMQ (nbgrader_config.py)"

    from nbgrader.api import Gradebook

    scores = {}
    with Gradebook(f"sqlite:///{course_dir / 'gradebook.db'}") as gb:
        for student in ("instructor", "untouched", "mixed"):
            submission = gb.find_submission(ASSIGNMENT, student)
            grades = {g.name: g.auto_score for nb_ in submission.notebooks for g in nb_.grades}
            scores[student] = (submission.score, submission.max_score, grades)
    total = sum(points(e.id) for _, e in found)
    assert total > len(found)  # weighted: not one point each
    assert scores["instructor"][:2] == (total, total), scores
    assert scores["untouched"][:2] == (0, total), scores
    check_id = {e.id: f"check_{e.id.replace('.', '_')}" for _, e in found}
    assert scores["mixed"][2] == {check_id[e.id]: (points(e.id) if e.id == r.id else 0) for _, e in found}, scores
    assert scores["mixed"][0] == 2
    # What the lecturer reads in the autograded notebook: the verdict, as the error of each failed check.
    graded = json.loads((course_dir / "autograded" / "mixed" / ASSIGNMENT / wrong[0]).read_text())
    errors = {o["evalue"].split("]")[0] + "]": o for c in graded["cells"] for o in c.get("outputs", [])
              if o["output_type"] == "error"}
    assert all(o["ename"] == "NotCorrect" for o in errors.values())
    assert errors[f"[{w.id}]"]["evalue"].startswith(f"[{w.id}] not yet")
