"""The solutions-off copy of the real series runs and passes strict nbval (issue 8).

Slow (the series is executed, then checked: about 3 minutes), and the only test
that proves a handout a student receives works without the solutions.
"""
import subprocess
import sys
from pathlib import Path

from pendulum import course

ROOT = Path(__file__).resolve().parents[1]


def test_handout_of_the_series_passes_strict_nbval(tmp_path):
    out = tmp_path / "handout"
    written = course.make_handout(ROOT / "notebooks", out, log=None)
    assert [p.name for p in written] == [p.name for p in course.series(ROOT / "notebooks")]
    report = course.lint(written, handout=True)
    assert report.problems == [] and len(report.exercises) >= 2 * len(written)
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--nbval", "--nbval-current-env",
         "--nbval-sanitize-with", str(out / "sanitize.cfg"), str(out)],
        cwd=tmp_path, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[-3000:]
    assert " passed" in result.stdout and "failed" not in result.stdout
