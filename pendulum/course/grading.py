"""nbgrader's view of the exercises: the cell metadata that makes each exercise a graded test.

The student copy carries it (``python -m pendulum.course grading-metadata``
writes it into the notebooks), the instructor copy too. With the repository's
``nbgrader_config.py``, ``nbgrader generate_assignment`` on the instructor copy
then releases the student copy, and ``nbgrader autograde`` scores each check:

* the answer cell (``answer_NN_K = None``) is nbgrader's *solution* cell: in the
  instructor copy the exercise's solution follows the stub inside it, between
  ``### BEGIN SOLUTION`` and ``### END SOLUTION``, which nbgrader's
  ``ClearSolutions`` removes (the configured code stub is empty);
* the check cell is an *autograded test* worth :func:`points` (the exercise's effort, :data:`EFFORT`),
  locked: nbgrader
  runs it with ``NBGRADER_EXECUTION`` set, where
  :func:`pendulum.course.exercises.check` raises unless the answer is correct
  (outside nbgrader it only prints its verdict, so Run All never stops).

The series is graded as one nbgrader assignment per session of the instructor's guide
(:data:`SESSIONS`: ``session1`` ... ``session4``, notebook 09 as ``project`` and 10 as ``lab``), written by
``python -m pendulum.course assignments`` (:mod:`pendulum.course.assignments`).
"""
from __future__ import annotations

__all__ = ["POINTS", "EFFORT", "EFFORT_LEVELS", "SESSIONS", "points", "assignment_of", "SCHEMA_VERSION",
           "answer_metadata", "check_metadata", "GRADED_KEYS"]

#: Points of an exercise the table :data:`EFFORT` does not name yet (a new one: add it there).
POINTS = 1

#: What each number of points stands for: the effort of a student who has read the notebook up to the question.
EFFORT_LEVELS = {
    1: "a prediction or a one-line calculation (about 5 minutes)",
    2: "a calculation of a few steps, or a prediction with a reason (10-15 minutes)",
    3: "a derivation by hand or a design to iterate (20-30 minutes)",
    5: "a derivation of a new mechanism from scratch (about an hour, homework)",
}

#: Points per exercise, by effort (:data:`EFFORT_LEVELS`); the instructor's guide prints the same table.
EFFORT = {
    "00.1": 1, "00.2": 1,
    "01.1": 2, "01.2": 1, "01.3": 2,
    "02.1": 3, "02.2": 3, "02.3": 5, "02.4": 2,
    "03.1": 1, "03.2": 2, "03.3": 3, "03.4": 3,
    "04.1": 2, "04.2": 2, "04.3": 2, "04.4": 3,
    "05.1": 1, "05.2": 2, "05.3": 1, "05.4": 2, "05.5": 3, "05.6": 3,
    "06.1": 1, "06.2": 1, "06.3": 2, "06.4": 3,
    "07.1": 2, "07.2": 1, "07.3": 2, "07.4": 2, "07.5": 2, "07.6": 3,
    "08.1": 2, "08.2": 3, "08.3": 1, "08.4": 1,
    "09.1": 2, "09.2": 3, "09.3": 2, "09.4": 2, "09.5": 3,
    "10.1": 1, "10.2": 1, "10.3": 1, "10.4": 3, "10.5": 3,
}

#: The nbgrader assignments: one per session of the instructor's guide (notebooks/INSTRUCTORS.md), its
#: notebooks in class or as that session's homework (07 is the homework between sessions 3 and 4), and 09 as a
#: project. A notebook named in none is an assignment of its own, ``notebookNN``.
SESSIONS = {
    "session1": ("00", "01"),
    "session2": ("02", "03"),
    "session3": ("04", "05", "07"),
    "session4": ("06", "08"),
    "project": ("09",),
    "lab": ("10",),
}


def points(id):
    """The points of exercise ``id``: its effort in :data:`EFFORT`, else :data:`POINTS`."""
    return EFFORT.get(id, POINTS)


def assignment_of(notebook):
    """The nbgrader assignment of a notebook, by its two-digit number (``"06"`` or ``"06-lqr.ipynb"``).

    Raises
    ------
    ValueError
        If ``notebook`` does not start with two digits.
    """
    number = str(notebook)[:2]
    if not number.isdigit():
        raise ValueError(f"notebook must start with its two-digit number ('06' or '06-lqr.ipynb'), got {notebook!r}")
    return next((name for name, members in SESSIONS.items() if number in members), f"notebook{number}")

#: nbgrader's cell metadata schema (nbgrader 0.6 to 0.9).
SCHEMA_VERSION = 3

#: The keys of a cell's ``nbgrader`` metadata that the course sets; nbgrader adds others in its
#: release and submissions (``checksum``, ``cell_type``), which say nothing about the exercise.
GRADED_KEYS = ("grade", "grade_id", "locked", "points", "schema_version", "solution", "task")


def _suffix(id):
    return id.replace(".", "_")


def answer_metadata(id):
    """nbgrader's metadata of exercise ``id``'s answer cell: a solution cell, not graded itself."""
    return {"grade": False, "grade_id": f"answer_{_suffix(id)}", "locked": False,
            "schema_version": SCHEMA_VERSION, "solution": True, "task": False}


def check_metadata(id, worth=None):
    """nbgrader's metadata of exercise ``id``'s check cell: an autograded test worth ``worth`` points (default:
    the exercise's, :func:`points`), locked."""
    worth = points(id) if worth is None else worth
    return {"grade": True, "grade_id": f"check_{_suffix(id)}", "locked": True, "points": worth,
            "schema_version": SCHEMA_VERSION, "solution": False, "task": False}
