"""The series as nbgrader assignments: one per session of the instructor's guide, and 09 as a project.

``python -m pendulum.course assignments`` writes nbgrader's ``source/`` folder: for each assignment of
:data:`pendulum.course.grading.SESSIONS` (``session1`` ... ``session4``, ``project``) a folder holding the
instructor copy (:func:`pendulum.course.copies.make_instructor`) of that session's notebooks and the files they
read beside them. The check cells are worth the exercise's points by effort
(:data:`pendulum.course.grading.EFFORT`). Then, in the repository's root (``nbgrader_config.py``)::

    nbgrader generate_assignment session1    # release/session1/: the student copy, outputs cleared
    nbgrader autograde session1              # after collecting submitted/<student>/session1/
"""
from __future__ import annotations

from pathlib import Path

from pendulum.course.copies import make_instructor
from pendulum.course.grading import assignment_of
from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, series

__all__ = ["DEFAULT_ASSIGNMENTS", "plan", "make_assignments"]

#: nbgrader's source folder under the course directory of the repository's ``nbgrader_config.py``.
DEFAULT_ASSIGNMENTS = Path("build/nbgrader/source")


def plan(source=DEFAULT_SOURCE):
    """The assignments of the series in ``source``: name -> the notebook file names in it, in order.

    Raises
    ------
    ValueError
        If ``source`` is not a folder of the series or holds none of its notebooks.
    """
    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    out = {}
    for path in paths:
        out.setdefault(assignment_of(path.name), []).append(path.name)
    return out


def make_assignments(source=DEFAULT_SOURCE, out=DEFAULT_ASSIGNMENTS, *, only=None, execute=False, timeout=600,
                     kernel_name=None, log=print):
    """Write one nbgrader assignment per session: ``out/<name>/``, the instructor copy of its notebooks.

    Parameters
    ----------
    source : path-like
        Folder of the series.
    out : path-like
        nbgrader's ``source/`` folder; created if needed.
    only : iterable of str, optional
        The assignments to write (names of :func:`plan`); default all.
    execute, timeout, kernel_name, log
        As :func:`pendulum.course.copies.make_instructor`.

    Returns
    -------
    dict
        Assignment name -> list of the notebooks written.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series, or ``only`` names an assignment it does not have.
    """
    assignments = plan(source)
    names = list(assignments) if only is None else list(only)
    unknown = [name for name in names if name not in assignments]
    if unknown:
        raise ValueError(f"only must name assignments of the series, {', '.join(assignments)}; got {unknown}")
    written = {}
    for name in names:
        members = set(assignments[name])
        written[name] = make_instructor(source, Path(out) / name, execute=execute, timeout=timeout,
                                        kernel_name=kernel_name, log=log, select=members.__contains__)
    return written
