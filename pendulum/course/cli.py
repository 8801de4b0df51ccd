"""The notebook series as a course: the student and instructor copies, the exercise lint, the command line.

The book (the static site) is built by :mod:`pendulum.course.book`; this module's command line runs it too.

Commands (``python -m pendulum.course --help``)::

    python -m pendulum.course student      # notebooks/ -> build/student/: the student copy (``handout`` too)
    python -m pendulum.course instructor   # notebooks/ -> build/instructor/: with a solution cell per exercise
    python -m pendulum.course site         # notebooks/ -> build/site/index.html: the book (Sphinx)
    python -m pendulum.course lint         # the exercise cells follow CONTRIBUTING.md's convention

The series is every ``NN-name.ipynb`` in the source folder, in the order of
the names. The committed notebooks *are* the student copy: each exercise is a
question, an ``answer`` cell (``answer_NN_K = None``) and, right after it, the
check cell, whose stored output says "no answer yet". No solution is in them.

*Student copy.* The committed notebooks, copied (``--execute`` runs them again
in a fresh kernel).

*Instructor copy.* The same notebooks with, between each answer cell and its
check, a cell tagged ``solution`` holding the exercise's solution from
:mod:`pendulum.course.bank` inside nbgrader's ``### BEGIN SOLUTION`` /
``### END SOLUTION`` markers (and nbgrader's cell metadata), so a lecturer's
nbgrader can strip it again. It is built from the stored outputs: the solution
cells print nothing and have no outputs, and each check cell's stored output is
the "correct" verdict; strict nbval on that copy (``tests/test_instructor_series.py``)
proves in one pass that every solution passes its check and changes nothing else.
``--execute`` runs the copy instead, so that its outputs are the kernel's own.

*Lint.* :func:`lint` checks the exercise cells against the convention.
"""
from __future__ import annotations

import argparse
import copy
import re
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from pendulum.course.series import (SERIES_GLOB, DEFAULT_SOURCE, CourseError, execute_notebook, series,
                     cell_tags as _tags, read_notebook as _read)
from pendulum.course.book import DEFAULT_SITE, build_site, first_heading

from pendulum.course.exercises import check, solution  # noqa: F401  (pendulum.course.solution("03.2") works too)

__all__ = ["SERIES_GLOB", "CourseError", "series", "strip_solutions", "insert_solutions", "solution_cell",
           "execute_notebook", "make_student", "make_instructor", "make_handout", "first_heading", "build_site",
           "ExerciseCells", "LintReport", "exercise_cells", "lint", "new_exercise", "referenced_ids",
           "check", "solution", "main"]

DEFAULT_STUDENT = Path("build/student")
DEFAULT_INSTRUCTOR = Path("build/instructor")
DEFAULT_HANDOUT = DEFAULT_STUDENT  # the student copy's old name

#: The nbgrader markers around a solution (nbgrader's ``ClearSolutions`` removes what is between them).
BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"


def strip_solutions(nb):
    """A copy of ``nb`` without its cells tagged ``solution``.

    Returns
    -------
    (NotebookNode, int)
        The copy and how many cells were removed.
    """
    out = copy.deepcopy(nb)
    kept = [cell for cell in out.cells if "solution" not in _tags(cell)]
    removed = len(out.cells) - len(kept)
    out.cells = kept
    return out, removed


def solution_cell(id):
    """The instructor copy's solution cell of exercise ``id``: its code from the registry
    between nbgrader's markers, tagged ``solution``, with nbgrader's cell metadata and no outputs.

    Raises
    ------
    ValueError
        If ``id`` is not registered or has no solution.
    """
    import nbformat

    from pendulum.course import exercises as ex_mod

    item = ex_mod._get(id)
    if not item.solution:
        raise ValueError(f"exercise {id} has no solution= in pendulum/course/bank/nb{item.notebook}.py")
    grade_id = "solution_" + id.replace(".", "_")
    metadata = {"tags": ["solution"],
                "nbgrader": {"grade": False, "grade_id": grade_id, "locked": False, "schema_version": 3,
                             "solution": True, "task": False}}
    return nbformat.v4.new_code_cell(f"{BEGIN_SOLUTION}\n{item.solution}\n{END_SOLUTION}", metadata=metadata)


def _verdict_output(id, status):
    import nbformat

    from pendulum.course.exercises import verdict_text

    return nbformat.v4.new_output("stream", name="stdout", text=verdict_text(id, status) + "\n")


def insert_solutions(nb, name):
    """The instructor copy of one student notebook: a solution cell after each answer cell,
    each check cell's stored output the "correct" verdict.

    Parameters
    ----------
    nb : NotebookNode
        A student notebook that passes the lint (its stored outputs are kept).
    name : str
        Its file name (for the lint and the messages).

    Returns
    -------
    (NotebookNode, int)
        The copy and how many solution cells were inserted.

    Raises
    ------
    CourseError
        If ``nb`` does not follow the student convention.
    """
    report = exercise_cells(nb, name, require_outputs=False)
    if report.problems:
        raise CourseError(f"{name}: not a student notebook of the convention:\n" + "\n".join(report.problems))
    out = copy.deepcopy(nb)
    for found in sorted(report.exercises, key=lambda e: e.answer, reverse=True):
        out.cells[found.check].outputs = [_verdict_output(found.id, "correct")]
        out.cells.insert(found.answer + 1, solution_cell(found.id))
    return out, len(report.exercises)


def _copy_support_files(source, out):
    """Copy what the notebooks may read next to themselves (data, images,
    sanitize.cfg), leaving out notebooks and hidden or cache folders."""
    for item in Path(source).iterdir():
        if item.name.startswith(".") or item.name == "__pycache__" or item.suffix == ".ipynb":
            continue
        target = Path(out) / item.name
        if item.is_dir():
            shutil.copytree(item, target, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns(".*", "__pycache__"))
        else:
            shutil.copy2(item, target)


def _build_copy(source, out, transform, *, what, change, execute, timeout, kernel_name, log):
    """Write ``transform(notebook, name) -> (notebook, count)`` of every notebook of the series
    to ``out``, then (``execute``) run each there in a fresh kernel; ``count`` solution cells
    were ``change`` (for the log)."""
    import nbformat

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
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
            log(f"{target}: {what} copy, {count} solution cell(s) {change}"
                + (f", executed in {time.perf_counter() - start:.1f} s" if execute else ""))
    return [target for target, _, _ in copies]


def make_student(source=DEFAULT_SOURCE, out=DEFAULT_STUDENT, *, execute=False, timeout=600, kernel_name=None,
                 log=print):
    """Write the student copy of the series: the committed notebooks (any ``solution`` cell removed).

    Parameters
    ----------
    source : path-like
        Folder of the series.
    out : path-like
        Folder to write; created if needed. Files of the same name are replaced.
    execute : bool
        Execute each notebook (in ``out``) in a fresh kernel; otherwise the stored outputs are kept.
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
    return _build_copy(source, out, lambda nb, name: strip_solutions(nb), what="student", change="removed",
                       execute=execute, timeout=timeout, kernel_name=kernel_name, log=log)


def make_instructor(source=DEFAULT_SOURCE, out=DEFAULT_INSTRUCTOR, *, execute=False, timeout=600,
                    kernel_name=None, log=print):
    """Write the instructor copy of the series (:func:`insert_solutions` on every notebook).

    Parameters and returns as :func:`make_student`; without ``execute`` the copy keeps the
    student notebooks' stored outputs, with the check cells' set to "correct".

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a notebook does not follow the convention or fails to execute.
    """
    return _build_copy(source, out, insert_solutions, what="instructor", change="inserted", execute=execute,
                       timeout=timeout,
                       kernel_name=kernel_name, log=log)


def make_handout(source=DEFAULT_SOURCE, out=DEFAULT_HANDOUT, **options):
    """The student copy under its old name (:func:`make_student`)."""
    return make_student(source, out, **options)


# --------------------------------------------------------------------------- exercise lint

_CHECK_CALL = re.compile(r"""\bcheck\(\s*(['"])(?P<id>\d\d\.\d+)\1\s*,\s*(?P<var>[A-Za-z_]\w*)\s*\)""")
_ASSIGN = re.compile(r"^\s*(answer_\d\d_\d+)\s*(?:=(?!=)|\+=|-=|\*=|/=)", re.M)
_STUB = re.compile(r"^(answer_\d\d_\d+)\s*=\s*(None|\.\.\.)\s*(#.*)?$", re.M)
_NBVAL_MARKS = ("NBVAL_IGNORE_OUTPUT", "NBVAL_SKIP", "NBVAL_RAISES_EXCEPTION", "NBVAL_CHECK_OUTPUT")


@dataclass
class ExerciseCells:
    """Where one exercise's cells are in a notebook (cell indices)."""

    id: str
    notebook: str
    check: int
    answer: int | None = None
    solution: int | None = None
    output: str = ""


@dataclass
class LintReport:
    """What :func:`lint` found: the exercises and the problems (empty if all is well)."""

    exercises: list = field(default_factory=list)
    problems: list = field(default_factory=list)

    @property
    def ids(self):
        return [ex.id for ex in self.exercises]


def _stream_text(cell):
    parts = []
    for output in cell.get("outputs", []):
        if output.get("output_type") == "stream":
            parts.append(output.get("text", ""))
        elif "data" in output:
            parts.append(output["data"].get("text/plain", ""))
    return "".join(parts)


def _check_cell_problems(cell, id_, var, where, ex_mod, prefix, name):
    problems = []
    if id_ not in ex_mod.REGISTRY:
        problems.append(f"{where}: exercise {id_} is not registered in pendulum/course/bank/")
    elif not ex_mod.REGISTRY[id_].solution:
        problems.append(f"{where}: exercise {id_} has no solution= in pendulum/course/bank/nb{prefix}.py")
    if id_[:2] != prefix:
        problems.append(f"{where}: exercise {id_} belongs in notebook {id_[:2]}, not {name}")
    if var != ex_mod.answer_variable(id_):
        problems.append(f"{where}: check({id_!r}, ...) must be given {ex_mod.answer_variable(id_)}, not {var}")
    first = cell.source.lstrip().splitlines()[0] if cell.source.strip() else ""
    if any(mark in first for mark in _NBVAL_MARKS):
        problems.append(f"{where}: a check cell is a check: no {first.strip()}")
    if cell.source.rstrip().endswith(";"):
        problems.append(f"{where}: no ';' after check(...): nbval runs cells with "
                        "store_history=False and shows the value anyway")
    return problems


def exercise_cells(nb, name, *, require_outputs=True, instructor=False, complete=False):
    """The exercises of one notebook and the ways they break the cell convention.

    Student copy (the committed notebooks): the markdown question (``**Exercise NN.K.**``),
    immediately followed by the ``answer`` cell (``answer_NN_K = None``), immediately
    followed by the check cell; no ``solution`` cell; no other cell assigns the answer.
    Instructor copy: the same with the exercise's solution cell between answer and check.

    Parameters
    ----------
    nb : NotebookNode
    name : str
        The notebook's file name (its ``NN`` prefix must match the exercise ids).
    require_outputs : bool
        Also require every check cell's stored output to be the verdict
        ``[NN.K] no answer yet`` (``[NN.K] correct`` for the instructor copy).
    instructor : bool
        ``nb`` is an instructor copy.
    complete : bool
        Also require every registered exercise ``NN.K`` of the notebook's ``NN`` to be in it.

    Returns
    -------
    LintReport
    """
    from pendulum.course import exercises as ex_mod

    report = LintReport()
    problems = report.problems
    where = lambda i: f"{name} cell {i}"  # noqa: E731
    prefix = name[:2]
    assigns = {}  # answer variable -> indices of the code cells assigning it
    tagged = {}
    for i, cell in enumerate(nb.cells):
        names = set(_ASSIGN.findall(cell.source)) if cell.cell_type == "code" else set()
        for var in names:
            assigns.setdefault(var, []).append(i)
        for tag in ("answer", "solution"):
            if tag in _tags(cell):
                if not names:
                    problems.append(f"{where(i)}: tagged {tag!r} but assigns no answer_NN_K variable")
                for var in names:
                    if (var, tag) in tagged:
                        problems.append(f"{where(i)}: a second {tag!r} cell for {var}")
                    tagged[(var, tag)] = i
                if tag == "solution" and not instructor:
                    problems.append(f"{where(i)}: a student notebook holds a solution cell; solutions live in "
                                    "pendulum/course/bank/ (the instructor copy inserts them)")
    checked = set()
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        for match in _CHECK_CALL.finditer(cell.source):
            id_, var = match.group("id"), match.group("var")
            found = ExerciseCells(id=id_, notebook=name, check=i, output=_stream_text(cell))
            report.exercises.append(found)
            if id_ in checked:
                problems.append(f"{where(i)}: exercise {id_} is checked twice")
            checked.add(id_)
            problems += _check_cell_problems(cell, id_, var, where(i), ex_mod, prefix, name)
            found.answer = a = tagged.get((var, "answer"))
            found.solution = s = tagged.get((var, "solution"))
            if a is None:
                problems.append(f"{where(i)}: no cell tagged 'answer' assigns {var} (e.g. '{var} = None')")
                continue
            if not any(m.group(1) == var for m in _STUB.finditer(nb.cells[a].source)):
                problems.append(f"{where(a)}: the answer cell must set {var} = None (or ...)")
            question = nb.cells[a - 1] if a > 0 else None
            if question is None or question.cell_type != "markdown" or f"Exercise {id_}" not in question.source:
                problems.append(f"{where(a)}: the answer cell of {id_} must follow its markdown question "
                                f"('**Exercise {id_}.** ...')")
            between = a + 2 if instructor else a + 1
            if i != between:
                problems.append(f"{where(a)}: the answer cell of {id_} must be followed "
                                + ("by its solution cell and then " if instructor else "immediately ")
                                + f"by its check cell (cell {i})")
            if instructor:
                code = ex_mod.REGISTRY[id_].solution if id_ in ex_mod.REGISTRY else None
                if s is None or s != a + 1:
                    problems.append(f"{where(a)}: the instructor copy needs the solution of {id_} right after "
                                    "its answer cell")
                elif not (code and code in nb.cells[s].source and BEGIN_SOLUTION in nb.cells[s].source
                          and END_SOLUTION in nb.cells[s].source):
                    problems.append(f"{where(s)}: the solution cell of {id_} is not the registry's solution "
                                    f"between {BEGIN_SOLUTION!r} and {END_SOLUTION!r}")
            others = [j for j in assigns.get(var, []) if j not in (a, s if instructor else a)]
            for j in others:
                problems.append(f"{where(j)}: only the answer cell may assign {var}" +
                                (" (and the solution cell, in the instructor copy)" if instructor else ""))
            shown = [o.get("output_type") for o in cell.get("outputs", []) if o.get("output_type") != "stream"]
            if require_outputs and shown:
                problems.append(f"{where(i)}: the check of {id_} shows {', '.join(shown)} besides its verdict: "
                                "the verdict appears once, printed")
            status = "correct" if instructor else "no answer yet"
            want = ex_mod.verdict_text(id_, status) if status == "correct" else f"[{id_}] no answer yet"
            if require_outputs and (not found.output.startswith(want) or found.output.count("\n") > 1):
                shown = " ".join(found.output.split())[:160] or "no output"
                problems.append(f"{where(i)}: the stored output of check({id_!r}) must be its verdict "
                                f"'{want}' alone ({shown})")
    for (var, tag), i in tagged.items():
        id_ = var[len("answer_"):].replace("_", ".", 1)
        if id_ not in checked:
            problems.append(f"{where(i)}: {tag} cell for {var} but no check({id_!r}, {var}) cell")
    if complete:
        for id_ in ex_mod.ids():
            if id_[:2] == prefix and id_ not in checked:
                problems.append(f"{name}: the registered exercise {id_} is not in its notebook")
    return report


def lint(paths, *, require_outputs=True, instructor=False, complete=True):
    """:func:`exercise_cells` over several notebooks; also no id twice in the series.

    Parameters
    ----------
    paths : iterable of path-like
    require_outputs, instructor, complete : bool
        As for :func:`exercise_cells`.

    Returns
    -------
    LintReport
    """
    total = LintReport()
    seen = {}
    for path in paths:
        path = Path(path)
        report = exercise_cells(_read(path), path.name, require_outputs=require_outputs, instructor=instructor,
                                complete=complete)
        for ex in report.exercises:
            if ex.id in seen and seen[ex.id] != path.name:
                total.problems.append(f"{path.name}: exercise {ex.id} is also checked in {seen[ex.id]}")
            seen.setdefault(ex.id, path.name)
        total.exercises += report.exercises
        total.problems += report.problems
    return total


def new_exercise(id, question, *, stub_comment="your answer"):
    """The three cells of an exercise in a student notebook (for notebook builder scripts).

    Parameters
    ----------
    id : str
        A registered id ``"NN.K"``.
    question : str
        Markdown of the question cell; it must say ``Exercise NN.K``.
    stub_comment : str
        Comment after ``answer_NN_K = None`` in the answer cell.

    Returns
    -------
    list of NotebookNode
        Question (markdown), answer cell (tagged ``answer``) and check cell.

    Raises
    ------
    ValueError
        If ``id`` is not registered or the question does not name it.
    """
    import nbformat

    from pendulum.course import exercises as ex_mod

    if id not in ex_mod.REGISTRY:
        raise ValueError(f"id must be a registered exercise id ({', '.join(ex_mod.ids())}), got {id!r}")
    if f"Exercise {id}" not in question:
        raise ValueError(f"the question must name the exercise ('**Exercise {id}.** ...')")
    var = ex_mod.answer_variable(id)
    v4 = nbformat.v4
    return [
        v4.new_markdown_cell(question),
        v4.new_code_cell(f"{var} = None  # {stub_comment}", metadata={"tags": ["answer"]}),
        v4.new_code_cell(f'import pendulum.course.exercises\n\npendulum.course.exercises.check("{id}", {var})'),
    ]


def referenced_ids(nb):
    """Every exercise id a notebook's cells mention, found by plain text search
    (``check("NN.K"`` or ``answer_NN_K``): a cruder scan than :func:`exercise_cells`,
    so that an exercise the lint misses still shows up in the tests."""
    found = set()
    for cell in nb.cells:
        found.update(m.group(2) for m in re.finditer(r"""check\(\s*(['"])(\d\d\.\d+)\1""", cell.source))
        found.update(f"{a}.{b}" for a, b in re.findall(r"\banswer_(\d\d)_(\d+)\b", cell.source))
    return found


# --------------------------------------------------------------------------- command line

def main(argv=None):
    """``python -m pendulum.course {student,handout,instructor,site,lint}``; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m pendulum.course",
                                     description="Build the course from the notebook series.")
    sub = parser.add_subparsers(dest="command", required=True)
    for command, out, text in (
            ("student", DEFAULT_STUDENT, "the student copy: the committed notebooks, no solutions"),
            ("handout", DEFAULT_HANDOUT, "the same as 'student' (its old name)"),
            ("instructor", DEFAULT_INSTRUCTOR, "the instructor copy: a solution cell (nbgrader markers) "
                                               "between each answer and its check")):
        p = sub.add_parser(command, help=text)
        p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
        p.add_argument("--out", default=str(out), help="output folder (default: %(default)s)")
        p.add_argument("--execute", action="store_true",
                       help="run each notebook of the copy in a fresh kernel (default: keep the stored outputs)")
        p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("site", help="build the book (Sphinx, MyST-NB) from the executed series")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_SITE), help="output folder (default: %(default)s)")
    p.add_argument("--execute", action="store_true", help="execute the notebooks before rendering")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("lint", help="check the exercise cells against CONTRIBUTING.md's convention")
    p.add_argument("notebooks", nargs="*", help=f"notebooks (default: {DEFAULT_SOURCE}/{SERIES_GLOB})")
    p.add_argument("--instructor", action="store_true",
                   help="the notebooks are an instructor copy: solution cells, checks say 'correct'")
    p.add_argument("--no-outputs", action="store_true", help="do not look at the stored check outputs")
    args = parser.parse_args(argv)
    try:
        if args.command in ("student", "handout", "instructor"):
            make = make_instructor if args.command == "instructor" else make_student
            make(args.source, args.out, execute=args.execute, timeout=args.timeout)
        elif args.command == "site":
            index = build_site(args.source, args.out, execute=args.execute, timeout=args.timeout)
            print(f"open {index.resolve().as_uri()}")
        else:
            paths = args.notebooks or series(DEFAULT_SOURCE)
            # Every registered exercise must be in its notebook when the whole series is linted.
            report = lint(paths, require_outputs=not args.no_outputs, instructor=args.instructor,
                          complete=not args.notebooks)
            for problem in report.problems:
                print(problem)
            print(f"{len(report.exercises)} exercise(s) in {len(paths)} notebook(s), "
                  f"{len(report.problems)} problem(s)")
            return 1 if report.problems else 0
    except (ValueError, CourseError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

