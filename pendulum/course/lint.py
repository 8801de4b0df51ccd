"""The exercise lint: the exercise cells of a notebook follow CONTRIBUTING.md's convention.

Each exercise is a question, an answer cell (``answer_NN_K = None``) and the
check cell right after it; ``python -m pendulum.course lint`` runs :func:`lint`
over the series.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from pendulum.course.series import cell_tags as _tags
from pendulum.course.series import read_notebook as _read

__all__ = ["ExerciseCells", "LintReport", "exercise_cells", "lint", "new_exercise", "referenced_ids",
           "BEGIN_SOLUTION", "END_SOLUTION"]

#: The nbgrader markers around a solution (nbgrader's ``ClearSolutions`` removes what is between them).
BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"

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

