"""The instructor copy of the real series passes strict nbval (issue 16).

The copy is built from the committed, executed student notebooks without running
them: each answer cell ends in its solution (which prints nothing) and each check
cell gets the stored output "[NN.K] correct.". One strict nbval pass over the copy then
proves that every solution runs in its notebook, prints nothing, and passes its
check, and that no other output changes (a solution that overwrote a variable
the notebook uses later would change it). The student copy itself, whose checks
say "no answer yet", is checked by the suite's nbval run over notebooks/ (its outputs cleared, the copy a
student opens is tests/course/test_student_copy.py's).

The pass runs under the floating-point variant group A of :mod:`pendulum.course.portability`
(issue 27), in two concurrent halves: re-executing the series anyway, it checks every stored output
on another computer's floating-point path at no extra cost (tests/course/test_portability.py runs
group B).
"""
from pathlib import Path

import pytest

from pendulum.course import portability
from pendulum.course.copies import make_instructor
from pendulum.course.lint import lint
from pendulum.course.series import series

pytestmark = pytest.mark.slow  # strict nbval over the whole instructor copy, two halves at once: 60-120 s

ROOT = Path(__file__).resolve().parents[2]


def test_instructor_copy_of_the_series_passes_strict_nbval(tmp_path):
    out = tmp_path / "instructor"
    written = make_instructor(ROOT / "notebooks", out, log=None)
    assert [p.name for p in written] == [p.name for p in series(ROOT / "notebooks")]
    report = lint(written, instructor=True)
    assert report.problems == [] and len(report.exercises) >= 2 * len(written)
    # Strict: no --nbval-lax, the same sanitizers as the series; under variant group A.
    env = portability.environment("A")
    jobs = [(env, portability.pytest_command(part, out / "sanitize.cfg")) for part in portability.split(written, 2)]
    outcomes = portability.run_all(jobs, cwd=tmp_path)
    for result in outcomes:
        assert result.passed, result.summary() + "\n" + result.output[-3000:]
        assert " passed" in result.output and "failed" not in result.output

