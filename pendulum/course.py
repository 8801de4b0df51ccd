"""The notebook series as a course: the handout copy and the exercise lint, and the command line.

The book (the static site) is built by :mod:`pendulum.book`; this module's command line runs it too.

Three commands (``python -m pendulum.course --help``)::

    python -m pendulum.course handout   # notebooks/ -> build/handout/: solutions removed, executed
    python -m pendulum.course site      # notebooks/ -> build/site/index.html: the book (Sphinx)
    python -m pendulum.course lint      # the exercise cells follow CONTRIBUTING.md's convention

The series is every ``NN-name.ipynb`` in the source folder, in the order of
the names.

*Handout.* Cells tagged ``solution`` are removed and the copy is executed
in a fresh kernel (so its check cells say "no answer yet"); it must run top to
bottom, like the solutions copy, and it passes nbval the same way.

*Lint.* :func:`lint` checks the exercise cells of notebooks against the
convention (question, ``answer`` stub, hidden ``solution``, check cell) and,
for the solutions copy, that every stored check output says "correct".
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

from .series import (SERIES_GLOB, DEFAULT_SOURCE, CourseError, execute_notebook, series,
                     cell_tags as _tags, read_notebook as _read)
from .book import DEFAULT_SITE, build_site, first_heading

__all__ = ["SERIES_GLOB", "CourseError", "series", "strip_solutions", "execute_notebook", "make_handout",
           "first_heading", "build_site", "ExerciseCells", "LintReport", "exercise_cells", "lint",
           "new_exercise", "referenced_ids", "main"]

DEFAULT_HANDOUT = Path("build/handout")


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


def make_handout(source=DEFAULT_SOURCE, out=DEFAULT_HANDOUT, *, execute=True, timeout=600,
                 kernel_name=None, log=print):
    """Write the solutions-off copy of the series.

    Parameters
    ----------
    source : path-like
        Folder of the series (the solutions copy).
    out : path-like
        Folder to write; created if needed. Files of the same name are replaced.
    execute : bool
        Execute each handout notebook (in ``out``) after removing its solutions.
    timeout : float
        Seconds one cell may take.
    kernel_name : str, optional
    log : callable
        Receives one progress line per notebook (``None`` for silence).

    Returns
    -------
    list of Path
        The handout notebooks written.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a handout notebook fails to execute.
    """
    import nbformat

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _copy_support_files(source, out)
    # Write every stripped notebook before executing any: a notebook may look at
    # its siblings (02 checks that the notebooks its errata rows name exist).
    handouts = []
    for path in paths:
        nb, removed = strip_solutions(_read(path))
        target = out / path.name
        nbformat.write(nb, str(target))
        handouts.append((path, target, nb, removed))
    written = []
    for path, target, nb, removed in handouts:
        start = time.perf_counter()
        if execute:
            try:
                execute_notebook(nb, out, timeout=timeout, kernel_name=kernel_name)
            except CourseError as exc:
                raise CourseError(f"{path.name}: the handout copy does not run without its solutions:\n{exc}") from None
            nbformat.write(nb, str(target))
        written.append(target)
        if log:
            log(f"{target}: {removed} solution cell(s) removed"
                + (f", executed in {time.perf_counter() - start:.1f} s" if execute else ""))
    return written


# --------------------------------------------------------------------------- exercise lint

_CHECK_CALL = re.compile(r"""\bcheck\(\s*(['"])(?P<id>\d\d\.\d+)\1\s*,\s*(?P<var>[A-Za-z_]\w*)\s*\)""")
_ASSIGN = re.compile(r"^(answer_\d\d_\d+)\s*=", re.M)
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


def exercise_cells(nb, name, *, require_outputs=True, handout=False):
    """The exercises of one notebook and the ways they break the cell convention.

    Parameters
    ----------
    nb : NotebookNode
    name : str
        The notebook's file name (its ``NN`` prefix must match the exercise ids).
    require_outputs : bool
        Also require every check cell's stored output to say ``[NN.K] correct``
        (``[NN.K] no answer yet`` for a handout).
    handout : bool
        ``nb`` is a handout copy: it must have no solution cells.

    Returns
    -------
    LintReport
    """
    from . import exercises as ex_mod

    report = LintReport()
    where = lambda i: f"{name} cell {i}"  # noqa: E731
    prefix = name[:2]
    tagged = {}
    for i, cell in enumerate(nb.cells):
        tags = _tags(cell)
        for tag in ("answer", "solution"):
            if tag in tags:
                names = _ASSIGN.findall(cell.source) if cell.cell_type == "code" else []
                if not names:
                    report.problems.append(f"{where(i)}: tagged {tag!r} but assigns no answer_NN_K variable")
                for var in names:
                    if (var, tag) in tagged:
                        report.problems.append(f"{where(i)}: a second {tag!r} cell for {var}")
                    tagged[(var, tag)] = i
    checked = set()
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        for match in _CHECK_CALL.finditer(cell.source):
            id_, var = match.group("id"), match.group("var")
            found = ExerciseCells(id=id_, notebook=name, check=i, output=_stream_text(cell))
            report.exercises.append(found)
            problems = report.problems
            if id_ in checked:
                problems.append(f"{where(i)}: exercise {id_} is checked twice")
            checked.add(id_)
            if id_ not in ex_mod.REGISTRY:
                problems.append(f"{where(i)}: exercise {id_} is not registered in pendulum/exercises.py")
            if id_[:2] != prefix:
                problems.append(f"{where(i)}: exercise {id_} belongs in notebook {id_[:2]}, not {name}")
            if var != ex_mod.answer_variable(id_):
                problems.append(f"{where(i)}: check({id_!r}, ...) must be given {ex_mod.answer_variable(id_)}, "
                                f"not {var}")
            first = cell.source.lstrip().splitlines()[0] if cell.source.strip() else ""
            if any(mark in first for mark in _NBVAL_MARKS):
                problems.append(f"{where(i)}: a check cell is a check: no {first.strip()}")
            if cell.source.rstrip().endswith(";"):
                problems.append(f"{where(i)}: no ';' after check(...): nbval runs cells with "
                                "store_history=False and shows the value anyway")
            found.answer = a = tagged.get((var, "answer"))
            found.solution = s = tagged.get((var, "solution"))
            if a is None:
                problems.append(f"{where(i)}: no cell tagged 'answer' assigns {var} (e.g. '{var} = None')")
            else:
                if not any(m.group(1) == var for m in _STUB.finditer(nb.cells[a].source)):
                    problems.append(f"{where(a)}: the answer stub must set {var} = None (or ...)")
                if a == 0 or nb.cells[a - 1].cell_type != "markdown":
                    problems.append(f"{where(a)}: the answer stub of {id_} must follow its markdown question")
                if a > i:
                    problems.append(f"{where(a)}: the answer stub of {id_} comes after its check cell")
            if handout:
                if s is not None:
                    problems.append(f"{where(s)}: a handout copy must not hold the solution of {id_}")
            elif s is None:
                problems.append(f"{where(i)}: no cell tagged 'solution' assigns {var}")
            else:
                hidden = nb.cells[s].get("metadata", {}).get("jupyter", {}).get("source_hidden")
                if hidden is not True:
                    problems.append(f"{where(s)}: the solution of {id_} needs metadata jupyter.source_hidden = true")
                if not ((a is None or a < s) and s < i):
                    problems.append(f"{where(s)}: the solution of {id_} must come between its answer stub "
                                    "and its check cell")
            want = f"[{id_}] no answer yet" if handout else f"[{id_}] correct"
            if require_outputs and want not in found.output:
                shown = " ".join(found.output.split())[:160] or "no output"
                problems.append(f"{where(i)}: the stored output of check({id_!r}) does not say "
                                f"'{want}' ({shown})")
    for (var, tag), i in tagged.items():
        id_ = var[len("answer_"):].replace("_", ".", 1)
        if id_ not in checked:
            report.problems.append(f"{where(i)}: {tag} cell for {var} but no check({id_!r}, {var}) cell")
    return report


def lint(paths, *, require_outputs=True, handout=False):
    """:func:`exercise_cells` over several notebooks; also no id twice in the series.

    Parameters
    ----------
    paths : iterable of path-like
    require_outputs, handout : bool
        As for :func:`exercise_cells`.

    Returns
    -------
    LintReport
    """
    total = LintReport()
    seen = {}
    for path in paths:
        path = Path(path)
        report = exercise_cells(_read(path), path.name, require_outputs=require_outputs, handout=handout)
        for ex in report.exercises:
            if ex.id in seen and seen[ex.id] != path.name:
                total.problems.append(f"{path.name}: exercise {ex.id} is also checked in {seen[ex.id]}")
            seen.setdefault(ex.id, path.name)
        total.exercises += report.exercises
        total.problems += report.problems
    return total


def new_exercise(id, question, solution, *, stub_comment="your answer"):
    """The four cells of an exercise, following the convention (for notebook builder scripts).

    Parameters
    ----------
    id : str
        A registered id ``"NN.K"``.
    question : str
        Markdown of the question cell.
    solution : str
        Code of the solution cell; it must assign ``answer_NN_K``.
    stub_comment : str
        Comment after ``answer_NN_K = None`` in the answer cell.

    Returns
    -------
    list of NotebookNode
        Question (markdown), answer stub (tagged ``answer``), solution (tagged
        ``solution``, source hidden) and check cell.

    Raises
    ------
    ValueError
        If ``id`` is not registered or ``solution`` does not assign the answer.
    """
    import nbformat

    from . import exercises as ex_mod

    if id not in ex_mod.REGISTRY:
        raise ValueError(f"id must be a registered exercise id ({', '.join(ex_mod.ids())}), got {id!r}")
    var = ex_mod.answer_variable(id)
    if var not in _ASSIGN.findall(solution):
        raise ValueError(f"solution must assign {var} (a line '{var} = ...')")
    v4 = nbformat.v4
    return [
        v4.new_markdown_cell(question),
        v4.new_code_cell(f"{var} = None  # {stub_comment}", metadata={"tags": ["answer"]}),
        v4.new_code_cell(solution, metadata={"tags": ["solution"], "jupyter": {"source_hidden": True}}),
        v4.new_code_cell(f'import pendulum.exercises\n\npendulum.exercises.check("{id}", {var})'),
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
    """``python -m pendulum.course {handout,site,lint}``; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m pendulum.course",
                                     description="Build the course from the notebook series.")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("handout", help="solutions-off copy: strip 'solution' cells, execute, write")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_HANDOUT), help="output folder (default: %(default)s)")
    p.add_argument("--no-execute", action="store_true", help="only strip the solutions")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("site", help="build the book (Sphinx, MyST-NB) from the executed series")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_SITE), help="output folder (default: %(default)s)")
    p.add_argument("--execute", action="store_true", help="execute the notebooks before rendering")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("lint", help="check the exercise cells against CONTRIBUTING.md's convention")
    p.add_argument("notebooks", nargs="*", help=f"notebooks (default: {DEFAULT_SOURCE}/{SERIES_GLOB})")
    p.add_argument("--handout", action="store_true",
                   help="the notebooks are a handout copy: no solution cells, checks say 'no answer yet'")
    p.add_argument("--no-outputs", action="store_true", help="do not look at the stored check outputs")
    args = parser.parse_args(argv)
    try:
        if args.command == "handout":
            make_handout(args.source, args.out, execute=not args.no_execute, timeout=args.timeout)
        elif args.command == "site":
            index = build_site(args.source, args.out, execute=args.execute, timeout=args.timeout)
            print(f"open {index.resolve().as_uri()}")
        else:
            paths = args.notebooks or series(DEFAULT_SOURCE)
            report = lint(paths, require_outputs=not args.no_outputs, handout=args.handout)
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

