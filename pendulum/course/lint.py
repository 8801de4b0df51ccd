"""The exercise lint: the exercise cells of a notebook follow CONTRIBUTING.md's convention.

Each exercise is a question, an answer cell (``answer_NN_K = None``) and the
check cell right after it, both with nbgrader's metadata
(:mod:`pendulum.course.grading`); ``python -m pendulum.course lint`` runs
:func:`lint` over the series.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from pendulum.course.grading import GRADED_KEYS, answer_metadata, check_metadata
from pendulum.course.series import cell_tags as _tags
from pendulum.course.series import read_notebook as _read

__all__ = ["ExerciseCells", "LintReport", "exercise_cells", "lint", "new_exercise", "referenced_ids",
           "graded_metadata", "without_solution", "BEGIN_SOLUTION", "END_SOLUTION", "GRADING_FIX"]

#: The nbgrader markers around a solution (nbgrader's ``ClearSolutions`` removes what is between them).
BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"

_CHECK_CALL = re.compile(r"""\bcheck\(\s*(['"])(?P<id>\d\d\.\d+)\1\s*,\s*(?P<var>[A-Za-z_]\w*)\s*\)""")
_ASSIGN = re.compile(r"^\s*(answer_\d\d_\d+)\s*(?:=(?!=)|\+=|-=|\*=|/=)", re.M)
_STUB = re.compile(r"^(answer_\d\d_\d+)\s*=\s*(None|\.\.\.)\s*(#.*)?$", re.M)
_NBVAL_MARKS = ("NBVAL_IGNORE_OUTPUT", "NBVAL_SKIP", "NBVAL_RAISES_EXCEPTION", "NBVAL_CHECK_OUTPUT")

#: The command that writes nbgrader's metadata into the exercise cells (named by the lint's messages).
GRADING_FIX = "python -m pendulum.course grading-metadata"


def graded_metadata(cell):
    """The part of a cell's ``nbgrader`` metadata that the course sets (:data:`GRADED_KEYS`), or ``None``."""
    meta = cell.get("metadata", {}).get("nbgrader")
    if not isinstance(meta, dict):
        return None
    return {key: meta[key] for key in GRADED_KEYS if key in meta}


def without_solution(source):
    """``source`` without its solution region (the lines from ``### BEGIN SOLUTION`` to ``### END SOLUTION``)."""
    kept, inside = [], False
    for line in source.split("\n"):
        if BEGIN_SOLUTION in line:
            inside = True
        elif END_SOLUTION in line:
            inside = False
        elif not inside:
            kept.append(line)
    return "\n".join(kept)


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


def exercise_cells(nb, name, *, require_outputs=True, instructor=False, complete=False, grading=True):
    """The exercises of one notebook and the ways they break the cell convention.

    Student copy (the committed notebooks): the markdown question (``**Exercise NN.K.**``),
    immediately followed by the ``answer`` cell (``answer_NN_K = None``), immediately
    followed by the check cell; no solution anywhere; no other cell assigns the answer.
    Instructor copy: the same, with the exercise's solution at the end of its answer cell
    (between nbgrader's markers). Both: nbgrader's metadata on the answer and check
    cells (:mod:`pendulum.course.grading`), on no other cell; no cell tagged ``solution``.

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
    grading : bool
        Also require nbgrader's metadata on the exercise cells (:data:`GRADING_FIX` writes it).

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
        if "answer" in _tags(cell):
            if not names:
                problems.append(f"{where(i)}: tagged 'answer' but assigns no answer_NN_K variable")
            for var in names:
                if (var, "answer") in tagged:
                    problems.append(f"{where(i)}: a second 'answer' cell for {var}")
                tagged[(var, "answer")] = i
        if "solution" in _tags(cell):
            problems.append(f"{where(i)}: a cell tagged 'solution': a solution belongs at the end of its answer "
                            f"cell, between {BEGIN_SOLUTION!r} and {END_SOLUTION!r} (the instructor copy puts it "
                            "there)")
        if BEGIN_SOLUTION in cell.source:
            if not instructor:
                problems.append(f"{where(i)}: a student notebook holds a solution; solutions live in "
                                "pendulum/course/bank/ (the instructor copy inserts them)")
            elif "answer" not in _tags(cell):
                problems.append(f"{where(i)}: a solution outside an answer cell")
            for var in names:
                tagged[(var, "solution")] = i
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
            if i != a + 1:
                problems.append(f"{where(a)}: the answer cell of {id_} must be followed immediately "
                                f"by its check cell (cell {i})")
            if instructor:
                code = ex_mod.REGISTRY[id_].solution if id_ in ex_mod.REGISTRY else None
                source = nb.cells[a].source
                if s != a:
                    problems.append(f"{where(a)}: the instructor copy needs the solution of {id_} at the end of "
                                    "its answer cell")
                elif not (code and source.rstrip().endswith(f"{BEGIN_SOLUTION}\n{code}\n{END_SOLUTION}")):
                    problems.append(f"{where(a)}: the answer cell of {id_} must end in the registry's solution "
                                    f"between {BEGIN_SOLUTION!r} and {END_SOLUTION!r}")
            if grading:
                problems += _grading_problems(nb, a, i, id_, where)
            for j in assigns.get(var, []):
                if j != a:
                    problems.append(f"{where(j)}: only the answer cell may assign {var}")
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
    exercise_cells_at = {k for found in report.exercises for k in (found.answer, found.check)}
    for i, cell in enumerate(nb.cells):
        meta = graded_metadata(cell)
        if i not in exercise_cells_at and meta and (meta.get("grade") or meta.get("solution")):
            problems.append(f"{where(i)}: nbgrader grades only the answer and check cells of an exercise; "
                            "this cell is marked as nbgrader's " + ("test" if meta.get("grade") else "solution"))
    # A student meets the exercises in cell order, and the guide, the key and the hints name them by number:
    # "07.3" must come after "07.2" in the notebook, or "the swing of 07.3" points backwards in the wrong place.
    numbers = [int(found.id[3:]) for found in report.exercises if found.id[:2] == prefix]
    if numbers != sorted(numbers) or numbers != list(range(1, len(numbers) + 1)):
        problems.append(f"{name}: the exercises must be numbered {prefix}.1, {prefix}.2, ... in reading order, "
                        f"with no gap; in cell order they are {', '.join(f.id for f in report.exercises)}")
    if complete:
        for id_ in ex_mod.ids():
            if id_[:2] == prefix and id_ not in checked:
                problems.append(f"{name}: the registered exercise {id_} is not in its notebook")
    return report


def _grading_problems(nb, answer, check, id_, where):
    """What is wrong with nbgrader's metadata on exercise ``id_``'s answer and check cells."""
    problems = []
    for k, want, role in ((answer, answer_metadata(id_), "answer cell (nbgrader's solution cell)"),
                          (check, check_metadata(id_), "check cell (nbgrader's autograded test)")):
        have = graded_metadata(nb.cells[k])
        if have is None:
            problems.append(f"{where(k)}: the {role} of {id_} has no nbgrader metadata; run {GRADING_FIX}")
        elif {key: value for key, value in have.items() if key != "points"} != \
                {key: value for key, value in want.items() if key != "points"}:
            problems.append(f"{where(k)}: the {role} of {id_} has the nbgrader metadata {have}, not {want}; "
                            f"run {GRADING_FIX}")
        elif want["grade"] and not (isinstance(have.get("points"), (int, float)) and have["points"] > 0):
            problems.append(f"{where(k)}: the check cell of {id_} must be worth points > 0 "
                            f"(nbgrader metadata 'points', got {have.get('points')!r})")
    return problems


def lint(paths, *, require_outputs=True, instructor=False, complete=True, grading=True):
    """:func:`exercise_cells` over several notebooks; also no id twice in the series.

    Parameters
    ----------
    paths : iterable of path-like
    require_outputs, instructor, complete, grading : bool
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
                                complete=complete, grading=grading)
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
        Question (markdown), answer cell (tagged ``answer``) and check cell, with nbgrader's metadata.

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
        v4.new_code_cell(f"{var} = None  # {stub_comment}",
                         metadata={"tags": ["answer"], "nbgrader": answer_metadata(id)}),
        v4.new_code_cell(f'import pendulum.course.exercises\n\npendulum.course.exercises.check("{id}", {var})',
                         metadata={"nbgrader": check_metadata(id)}),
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

