"""nbgrader's view of the exercises: the cell metadata that makes each exercise a graded test.

The student copy carries it (``python -m pendulum.course grading-metadata``
writes it into the notebooks), the instructor copy too. With the repository's
``nbgrader_config.py``, ``nbgrader generate_assignment`` on the instructor copy
then releases the student copy, and ``nbgrader autograde`` scores each check:

* the answer cell (``answer_NN_K = None``) is nbgrader's *solution* cell: in the
  instructor copy the exercise's solution follows the stub inside it, between
  ``### BEGIN SOLUTION`` and ``### END SOLUTION``, which nbgrader's
  ``ClearSolutions`` removes (the configured code stub is empty);
* the check cell is an *autograded test* worth :data:`POINTS`, locked: nbgrader
  runs it with ``NBGRADER_EXECUTION`` set, where
  :func:`pendulum.course.exercises.check` raises unless the answer is correct
  (outside nbgrader it only prints its verdict, so Run All never stops).
"""
from __future__ import annotations

__all__ = ["POINTS", "SCHEMA_VERSION", "answer_metadata", "check_metadata", "GRADED_KEYS"]

#: Points of one exercise.
POINTS = 1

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


def check_metadata(id, points=POINTS):
    """nbgrader's metadata of exercise ``id``'s check cell: an autograded test, locked."""
    return {"grade": True, "grade_id": f"check_{_suffix(id)}", "locked": True, "points": points,
            "schema_version": SCHEMA_VERSION, "solution": False, "task": False}
