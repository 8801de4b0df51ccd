"""The student and instructor copies of the notebook series.

*Student copy.* The committed notebooks with every code cell's outputs cleared
(issue 28, *predict, then see*): each exercise is a question, an ``answer`` cell
(``answer_NN_K = None``) and, right after it, the check cell; no printed number
or figure below a question answers it before the student has run the cells, as
students do in class. No solution is in them. ``--execute`` instead runs the copy in
fresh kernels and keeps what they print: an executed series to read (the book's
source, the README's run command), not one to hand out.

*Instructor copy.* The same notebooks with each answer cell ending in the
exercise's solution from :mod:`pendulum.course.bank`, inside nbgrader's
``### BEGIN SOLUTION`` / ``### END SOLUTION`` markers, after the student's
``answer_NN_K = None`` line. nbgrader's
``generate_assignment`` (with the repository's ``nbgrader_config.py``: an empty
code stub) removes the region and so releases the student copy. It is built
from the stored outputs: the solutions print nothing, and each check cell's
stored output is the "correct" verdict; strict nbval on that copy
(``tests/course/test_instructor_series.py``) proves in one pass that every
solution passes its check and changes nothing else. ``--execute`` runs the copy
instead, so that its outputs are the kernel's own.

Both copies carry nbgrader's metadata on the exercise cells
(:func:`add_grading_metadata`; :mod:`pendulum.course.grading`).
"""
from __future__ import annotations

import copy
import shutil
import time
from pathlib import Path

from pendulum.course.grading import answer_metadata, check_metadata
from pendulum.course.lint import BEGIN_SOLUTION, END_SOLUTION, exercise_cells, without_solution
from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, CourseError, execute_notebook, series
from pendulum.course.series import cell_tags as _tags
from pendulum.course.series import read_notebook as _read

__all__ = ["strip_solutions", "clear_outputs", "student_notebook", "insert_solutions", "with_solution", "add_grading_metadata", "write_grading_metadata",
           "make_student", "make_instructor", "make_handout", "DEFAULT_STUDENT", "DEFAULT_INSTRUCTOR",
           "BEGIN_SOLUTION", "END_SOLUTION"]

DEFAULT_STUDENT = Path("build/student")
DEFAULT_INSTRUCTOR = Path("build/instructor")
DEFAULT_HANDOUT = DEFAULT_STUDENT  # the student copy's old name



def strip_solutions(nb):
    """A copy of ``nb`` without solutions: each cell loses its solution region (nbgrader's markers
    and what is between them); a cell tagged ``solution`` is removed.

    Returns
    -------
    (NotebookNode, int)
        The copy and how many solutions were removed.
    """
    out = copy.deepcopy(nb)
    kept, removed = [], 0
    for cell in out.cells:
        if "solution" in _tags(cell):
            removed += 1
            continue
        if BEGIN_SOLUTION in cell.source:
            cell.source = without_solution(cell.source)
            removed += 1
        kept.append(cell)
    out.cells = kept
    return out, removed


def clear_outputs(nb):
    """A copy of ``nb`` whose code cells have no outputs and no execution counts (what a
    student opens before running anything).

    Returns
    -------
    (NotebookNode, int)
        The copy and how many code cells had outputs.
    """
    out = copy.deepcopy(nb)
    cleared = 0
    for cell in out.cells:
        if cell.cell_type == "code":
            cleared += bool(cell.get("outputs"))
            cell.outputs = []
            cell.execution_count = None
    return out, cleared


def student_notebook(nb, *, keep_outputs=False):
    """The student copy of one notebook: solutions removed (:func:`strip_solutions`) and, unless
    ``keep_outputs``, the code cells' outputs cleared (:func:`clear_outputs`).

    Returns
    -------
    (NotebookNode, int)
        The copy and how many solutions were removed.
    """
    out, removed = strip_solutions(nb)
    if not keep_outputs:
        out, _ = clear_outputs(out)
    return out, removed


def with_solution(cell, id):
    """Exercise ``id``'s answer cell with the registry's solution appended between nbgrader's
    markers (in place); returns ``cell``.

    Raises
    ------
    ValueError
        If ``id`` is not registered or has no solution.
    """
    from pendulum.course import exercises as ex_mod

    item = ex_mod.lookup(id)
    if not item.solution:
        raise ValueError(f"exercise {id} has no solution= in pendulum/course/bank/nb{item.notebook}.py")
    cell.source = f"{cell.source.rstrip()}\n{BEGIN_SOLUTION}\n{item.solution}\n{END_SOLUTION}"
    return cell


def add_grading_metadata(nb, name):
    """nbgrader's metadata on every exercise's answer and check cells (in place), as
    :mod:`pendulum.course.grading` defines it; other metadata, sources and outputs are kept.

    Parameters
    ----------
    nb : NotebookNode
        A notebook of the series (student or instructor copy).
    name : str
        Its file name (for the lint and the messages).

    Returns
    -------
    int
        How many cells changed (0 when the metadata is there already).

    Raises
    ------
    CourseError
        If ``nb``'s exercise cells do not follow the convention (the lint's reasons).
    """
    instructor = any(BEGIN_SOLUTION in cell.source for cell in nb.cells)
    report = exercise_cells(nb, name, require_outputs=False, instructor=instructor, grading=False)
    if report.problems:
        raise CourseError(f"{name}: the exercise cells do not follow the convention:\n" + "\n".join(report.problems))
    changed = 0
    for found in report.exercises:
        for k, want in ((found.answer, answer_metadata(found.id)), (found.check, check_metadata(found.id))):
            have = nb.cells[k].metadata.get("nbgrader", {})
            # The points too are the course's (grading.EFFORT); a lecturer weighs differently in the copy nbgrader
            # reads (build/nbgrader/source/...), after writing it.
            merged = {**have, **want}
            if merged != have:
                nb.cells[k].metadata["nbgrader"] = merged
                changed += 1
    return changed


def write_grading_metadata(paths, log=print):
    """:func:`add_grading_metadata` on notebook files, rewritten in place where something changed.

    Parameters
    ----------
    paths : iterable of path-like
        Notebooks, or folders whose ``NN-name.ipynb`` notebooks are meant.
    log : callable or None
        Receives one line per notebook.

    Returns
    -------
    int
        How many cells changed in all.
    """
    import nbformat

    files = []
    for path in map(Path, paths):
        files += series(path) if path.is_dir() else [path]
    total = 0
    for path in files:
        nb = _read(path)
        changed = add_grading_metadata(nb, path.name)
        if changed:
            nbformat.write(nb, str(path))
        total += changed
        if log:
            log(f"{path}: nbgrader metadata on {changed} cell(s)" if changed else f"{path}: up to date")
    return total


def _verdict_output(id, status):
    import nbformat

    from pendulum.course.exercises import verdict_text

    return nbformat.v4.new_output("stream", name="stdout", text=verdict_text(id, status) + "\n")


def insert_solutions(nb, name):
    """The instructor copy of one student notebook: each answer cell ends in its solution,
    each check cell's stored output is the "correct" verdict, nbgrader's metadata on both.

    Parameters
    ----------
    nb : NotebookNode
        A student notebook that passes the lint (its stored outputs are kept).
    name : str
        Its file name (for the lint and the messages).

    Returns
    -------
    (NotebookNode, int)
        The copy and how many solutions were inserted.

    Raises
    ------
    CourseError
        If ``nb`` does not follow the student convention.
    """
    report = exercise_cells(nb, name, require_outputs=False, grading=False)
    if report.problems:
        raise CourseError(f"{name}: not a student notebook of the convention:\n" + "\n".join(report.problems))
    out = copy.deepcopy(nb)
    add_grading_metadata(out, name)
    for found in report.exercises:
        out.cells[found.check].outputs = [_verdict_output(found.id, "correct")]
        with_solution(out.cells[found.answer], found.id)
    return out, len(report.exercises)


def _copy_support_files(source, out):
    """Copy what the notebooks may read next to themselves (data, images,
    sanitize.cfg), leaving out notebooks and hidden or cache folders."""
    if Path(source).resolve() == Path(out).resolve():
        return  # written in place (Binder's postBuild): they are there already
    for item in Path(source).iterdir():
        if item.name.startswith(".") or item.name == "__pycache__" or item.suffix == ".ipynb":
            continue
        target = Path(out) / item.name
        if item.is_dir():
            shutil.copytree(item, target, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns(".*", "__pycache__"))
        else:
            shutil.copy2(item, target)


def _build_copy(source, out, transform, *, what, change, execute, timeout, kernel_name, log, select=None):
    """Write ``transform(notebook, name) -> (notebook, count)`` of every notebook of the series
    (or of those whose names ``select(name)`` accepts) to ``out``, then (``execute``) run each there in a
    fresh kernel; ``count`` solutions were ``change`` (for the log)."""
    import nbformat

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    if select is not None:
        paths = [path for path in paths if select(path.name)]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _copy_support_files(source, out)
    # Write every notebook before executing any: a notebook may look at its
    # siblings (02 checks that the notebooks its errata rows name exist).
    copies = []
    for path in paths:
        nb, count = transform(_read(path), path.name)
        target = out / path.name
        nbformat.write(nb, str(target))
        copies.append((target, nb, count))
    for target, nb, count in copies:
        start = time.perf_counter()
        if execute:
            try:
                execute_notebook(nb, out, timeout=timeout, kernel_name=kernel_name)
            except CourseError as exc:
                raise CourseError(f"{target.name}: the {what} copy does not run:\n{exc}") from None
            nbformat.write(nb, str(target))
        if log:
            log(f"{target}: {what} copy, {count} solution(s) {change}"
                + (f", executed in {time.perf_counter() - start:.1f} s" if execute else ""))
    return [target for target, _, _ in copies]


def make_student(source=DEFAULT_SOURCE, out=DEFAULT_STUDENT, *, execute=False, timeout=600, kernel_name=None,
                 log=print):
    """Write the student copy of the series: the committed notebooks, any ``solution`` cell removed and
    every code cell's outputs cleared (:func:`student_notebook`), so that nothing printed below a
    question answers it before the student runs the cells. ``out`` may be ``source`` itself
    (Binder's ``postBuild`` clears the notebooks in place).

    Parameters
    ----------
    source : path-like
        Folder of the series.
    out : path-like
        Folder to write; created if needed. Files of the same name are replaced.
    execute : bool
        Execute each notebook (in ``out``) in a fresh kernel and keep its outputs: an executed
        series for reading (the book), not for handing out.
    timeout : float
        Seconds one cell may take.
    kernel_name : str, optional
    log : callable
        Receives one progress line per notebook (``None`` for silence).

    Returns
    -------
    list of Path
        The notebooks written.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a notebook fails to execute.
    """
    return _build_copy(source, out, lambda nb, name: student_notebook(nb, keep_outputs=execute), what="student",
                       change="removed",
                       execute=execute, timeout=timeout, kernel_name=kernel_name, log=log)


def make_instructor(source=DEFAULT_SOURCE, out=DEFAULT_INSTRUCTOR, *, execute=False, timeout=600,
                    kernel_name=None, log=print, select=None):
    """Write the instructor copy of the series (:func:`insert_solutions` on every notebook).

    Parameters and returns as :func:`make_student`, and ``select(name) -> bool``, which notebooks of the series
    to write (default: all); without ``execute`` the copy keeps the
    student notebooks' stored outputs, with the check cells' set to "correct". Its folder is
    what nbgrader's ``source/<assignment>/`` holds (README, *Grading with nbgrader*).

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a notebook does not follow the convention or fails to execute.
    """
    return _build_copy(source, out, insert_solutions, what="instructor", change="inserted", execute=execute,
                       timeout=timeout, kernel_name=kernel_name, log=log, select=select)


def make_handout(source=DEFAULT_SOURCE, out=DEFAULT_HANDOUT, **options):
    """The student copy under its old name (:func:`make_student`)."""
    return make_student(source, out, **options)
