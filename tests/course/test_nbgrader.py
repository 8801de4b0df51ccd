"""Grading with nbgrader, for real, on one notebook of the series (issue 23).

The lecturer's round trip of the README (*Grading with nbgrader*), with the repository's own
``nbgrader_config.py``: the instructor copy is nbgrader's source, ``nbgrader generate_assignment``
releases it, and the release is the student copy; ``nbgrader autograde`` then scores three
submissions: the instructor copy (every solution in place: full marks), the untouched release (0),
and a release with one right and one wrong answer typed in (the right one's points only). The
expected scores come from nbgrader's rule, not from an earlier run: a test cell that raises scores 0,
one that runs through scores its points.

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
from pendulum.course.copies import make_instructor, write_grading_metadata  # noqa: E402
from pendulum.course.grading import GRADED_KEYS, POINTS  # noqa: E402
from pendulum.course.lint import exercise_cells, lint  # noqa: E402
from pendulum.course.series import execute_notebook, read_notebook  # noqa: E402

pytestmark = pytest.mark.slow  # nbgrader executes the notebook four times: about 2 minutes

ROOT = Path(__file__).resolve().parents[2]
# Notebook 00: two exercises of two kinds (a choice, a number), and it runs in a few seconds.
NOTEBOOK = "00-the-system.ipynb"
ASSIGNMENT = "ps1"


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
    """The committed notebook, with nbgrader's metadata written as the coordinator's command does (a no-op
    once the notebooks carry it); the shipped nbgrader_config.py; the instructor copy as nbgrader's source;
    the release."""
    root = tmp_path_factory.mktemp("repo")
    notebooks = root / "notebooks"
    notebooks.mkdir()
    shutil.copy2(ROOT / "notebooks" / NOTEBOOK, notebooks)
    shutil.copy2(ROOT / "notebooks" / "sanitize.cfg", notebooks)
    write_grading_metadata([notebooks], log=None)
    shutil.copy2(ROOT / "nbgrader_config.py", root)
    course_dir = root / "build" / "nbgrader"  # where the shipped configuration puts it
    make_instructor(notebooks, course_dir / "source" / ASSIGNMENT, log=None)
    _nbgrader(root, "generate_assignment", ASSIGNMENT)
    return root, course_dir


def test_the_release_is_the_student_copy(course):
    root, course_dir = course
    student = read_notebook(root / "notebooks" / NOTEBOOK)
    release = read_notebook(course_dir / "release" / ASSIGNMENT / NOTEBOOK)
    assert lint([course_dir / "release" / ASSIGNMENT / NOTEBOOK], require_outputs=False).problems == []
    # The same cells, sources, tags and nbgrader metadata; nbgrader clears the outputs, and where it removed a
    # solution region (the end of an answer cell) it leaves the configured stub, empty: one line end.
    answers = {found.answer for found in exercise_cells(student, NOTEBOOK).exercises}
    expected = [(kind, source + "\n" if k in answers else source, tags, meta)
                for k, (kind, source, tags, meta) in enumerate(_cells(student))]
    assert _cells(release) == expected
    assert all(not c.get("outputs") for c in release.cells)
    # Run All never stops in the release: each check prints "no answer yet" (NBGRADER_EXECUTION is unset).
    execute_notebook(release, course_dir / "release" / ASSIGNMENT, timeout=600)
    checks = [c for c in release.cells if _graded(c).get("grade")]
    assert len(checks) == len(answers) >= 2
    assert all(o.output_type == "stream" and "] no answer yet:" in o.text for c in checks for o in c.outputs)


def test_autograde_scores_full_marks_nothing_and_each_right_answer(course):
    root, course_dir = course
    release = course_dir / "release" / ASSIGNMENT
    submitted = course_dir / "submitted"
    shutil.copytree(course_dir / "source" / ASSIGNMENT, submitted / "instructor" / ASSIGNMENT)
    shutil.copytree(release, submitted / "untouched" / ASSIGNMENT)
    # One right answer typed in (the expected value itself), one wrong (twice it, or another choice).
    nb = read_notebook(release / NOTEBOOK)
    found = exercise_cells(nb, NOTEBOOK).exercises
    right, wrong = found[0], found[1]
    nb.cells[right.answer].source = f"{exercises.answer_variable(right.id)} = {_literal(exercises.expected(right.id))}"
    value = exercises.expected(wrong.id)
    choices = exercises.REGISTRY[wrong.id].choices
    typed = next(c for c in choices if c != value) if choices else 2 * value + 1
    nb.cells[wrong.answer].source = f"{exercises.answer_variable(wrong.id)} = {_literal(typed)}"
    assert exercises.verdict(right.id, exercises.expected(right.id)).correct
    assert not exercises.verdict(wrong.id, typed).correct
    (submitted / "mixed" / ASSIGNMENT).mkdir(parents=True)
    shutil.copy2(release / "sanitize.cfg", submitted / "mixed" / ASSIGNMENT)
    nbformat.write(nb, str(submitted / "mixed" / ASSIGNMENT / NOTEBOOK))

    log = _nbgrader(root, "autograde", ASSIGNMENT)
    assert "without encryption" not in log, "nbgrader's kernels run with CurveZMQ (nbgrader_config.py)"

    from nbgrader.api import Gradebook

    scores = {}
    with Gradebook(f"sqlite:///{course_dir / 'gradebook.db'}") as gb:
        for student in ("instructor", "untouched", "mixed"):
            submission = gb.find_submission(ASSIGNMENT, student)
            grades = {g.name: g.auto_score for nb_ in submission.notebooks for g in nb_.grades}
            scores[student] = (submission.score, submission.max_score, grades)
    n = len(found)
    assert scores["instructor"][:2] == (n * POINTS, n * POINTS), scores
    assert scores["untouched"][:2] == (0, n * POINTS), scores
    check_id = {e.id: f"check_{e.id.replace('.', '_')}" for e in found}
    assert scores["mixed"][2] == {check_id[e.id]: (POINTS if e is right else 0) for e in found}, scores
    # What the lecturer reads in the autograded notebook: the verdict, as the error of the failed check.
    graded = json.loads((course_dir / "autograded" / "mixed" / ASSIGNMENT / NOTEBOOK).read_text())
    errors = [o for c in graded["cells"] for o in c.get("outputs", []) if o["output_type"] == "error"]
    assert [e["ename"] for e in errors] == ["NotCorrect"] and errors[0]["evalue"].startswith(f"[{wrong.id}] not yet")
