"""The copy a student opens gives no answer away (issue 28, *predict, then see*).

``python -m pendulum.course student`` (and Binder's ``postBuild``, which runs it in place) writes the series with
every code cell's outputs cleared: the question, the answer cell and the check come before anything printed.
The test looks for every numeric exercise's expected value, at 3 and at 4 significant digits, in every output of
the student copy, and, to show that the search finds a leak where there is one, in the committed notebooks,
whose stored outputs (kept for nbval and the book) print several of them below their questions (issue 28 lists
09.3's 8.702 and 08.4's 79.84 J among others).
"""
import math
import re
from pathlib import Path

import numpy as np
import pytest

from pendulum.course import exercises
from pendulum.course.copies import make_student
from pendulum.course.lint import lint
from pendulum.course.series import read_notebook, series

pytestmark = pytest.mark.slow  # the expected value of every exercise: about a minute

ROOT = Path(__file__).resolve().parents[2]
POSTBUILD = ROOT / "postBuild"


def _numbers(value):
    """The finite non-zero numbers in an expected value (a number, or the entries of an array)."""
    try:
        array = np.asarray(value, dtype=complex).ravel()
    except (TypeError, ValueError):
        return []
    parts = np.concatenate([array.real, array.imag])
    return [float(x) for x in parts if np.isfinite(x) and x != 0]


def _spellings(x):
    """How a notebook would print ``x`` at 3 or 4 significant digits (``8.70``, ``8.702``), keeping only the
    spellings of three digits or more: a bare ``2`` or ``0.5`` is in every output and says nothing."""
    found = set()
    for digits in (3, 4):
        for text in (f"{abs(x):#.{digits}g}", f"{abs(x):.{digits}g}"):
            if "e" in text:
                continue  # 1.23e-05: the mantissa would match anywhere; such values are printed fixed, if at all
            if len(re.sub(r"\D", "", text.lstrip("0.")) or "") >= 3:
                found.add(text.rstrip(".") if text.endswith(".") else text)
    return found


def _patterns():
    """exercise id -> compiled pattern of its expected value's spellings."""
    out = {}
    for id_ in exercises.ids():
        ex = exercises.REGISTRY[id_]
        if ex.kind not in ("number", "array"):
            continue
        spellings = set().union(*(_spellings(x) for x in _numbers(exercises.expected(id_))))
        if spellings:
            out[id_] = re.compile("|".join(rf"(?<![\d.]){re.escape(s)}(?!\d)" for s in sorted(spellings)))
    return out


def _output_texts(nb):
    """Every text a notebook's code cells show (streams, results, errors), with the cell's index."""
    for k, cell in enumerate(nb.cells):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream":
                yield k, output.get("text", "")
            elif output.get("output_type") == "error":
                yield k, output.get("evalue", "")
            else:
                for mime, data in output.get("data", {}).items():
                    if mime.startswith("text/"):
                        yield k, data if isinstance(data, str) else "".join(data)


def _leaks(paths, patterns):
    """(notebook, cell, exercise id) of every expected value found in an output of the exercise's notebook."""
    leaks = []
    for path in paths:
        nb = read_notebook(path)
        mine = {id_: p for id_, p in patterns.items() if path.name.startswith(exercises.REGISTRY[id_].notebook)}
        for k, text in _output_texts(nb):
            leaks += [(path.name, k, id_) for id_, p in mine.items() if p.search(text)]
    return leaks


@pytest.fixture(scope="module")
def patterns():
    found = _patterns()
    assert len(found) >= 10  # most exercises ask for a number
    return found


def test_the_search_finds_the_answers_the_committed_outputs_show(patterns):
    # The committed notebooks keep their outputs (nbval, the book): below a question they print its answer.
    leaked = {id_ for _, _, id_ in _leaks(series(ROOT / "notebooks"), patterns)}
    assert {"09.3"} <= leaked, leaked  # issue 28: 09 cell 28 prints 8.702


def test_the_student_copy_shows_no_expected_value(tmp_path, patterns):
    written = make_student(ROOT / "notebooks", tmp_path / "student", log=None)
    assert [p.name for p in written] == [p.name for p in series(ROOT / "notebooks")]
    assert _leaks(written, patterns) == []
    for path in written:
        nb = read_notebook(path)
        code = [c for c in nb.cells if c.cell_type == "code"]
        assert code and all(c.outputs == [] and c.execution_count is None for c in code), path.name
    # Still the exercise convention (question, answer, check), just without stored outputs.
    report = lint(written, require_outputs=False)
    assert report.problems == [] and len(report.exercises) == len(exercises.ids())


def test_binder_opens_the_student_copy():
    # postBuild clears the notebooks Binder opens (the badge's and the book's launch buttons' notebooks/).
    text = POSTBUILD.read_text()
    assert re.search(r"pendulum\.course student --source notebooks --out notebooks\b", text), text
    assert "--execute" not in text


def test_math_sanity_of_spellings():
    # The spellings a printed value takes: 8.702 at 4 digits, 8.70 / 8.7 at 3 ("8.7" is only two digits).
    assert _spellings(8.70193) == {"8.70", "8.702"}
    assert _spellings(79.8412) == {"79.8", "79.84"}
    assert _spellings(2.0) == {"2.00", "2.000"}
    assert not _spellings(math.pi * 1e-6)
