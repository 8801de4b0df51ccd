"""The portability check (issue 27): stored outputs and asserts hold on other students' computers.

Every notebook in notebooks/ (whatever is there when the suite runs) passes strict nbval under
variant group B of :mod:`pendulum.course.portability` (NumPy without AVX-512, OpenBLAS's Sandybridge
kernel, two BLAS threads); tests/course/test_instructor_series.py re-executes the whole series under
group A (NumPy at its X86_V2 baseline, OpenBLAS's Prescott kernel, one thread), so together with the
suite's own native nbval run each stored output is checked on three floating-point paths. The tests
marked ``portable`` run under both groups. A generated notebook that prints a chaotic drift to four
digits shows that the check fails where an output depends on the last bit.

Every group sets every variable it touches, so the check means the same when the suite itself runs
under a variant (``OPENBLAS_CORETYPE=Prescott pytest``).
"""
import sys
from pathlib import Path

import nbformat
import pytest

from pendulum.course import portability
from pendulum.course.series import series

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"
SANITIZE = NOTEBOOKS / "sanitize.cfg"


def _report(outcomes):
    return "\n\n".join(f"{o.summary()}\n" + "\n".join(o.failures) + "\n" + o.output[-2000:]
                       for o in outcomes if not o.passed)


@pytest.mark.slow  # the whole series once more, in two concurrent halves: 60-120 s
def test_every_notebook_passes_strict_nbval_under_variant_group_b():
    notebooks = series(NOTEBOOKS)
    assert len(notebooks) >= 10
    env = portability.environment("B")
    jobs = [(env, portability.pytest_command(part, SANITIZE)) for part in portability.split(notebooks, 2)]
    outcomes = portability.run_all(jobs, cwd=ROOT)
    assert all(o.passed for o in outcomes), _report(outcomes)
    assert all(" passed" in o.output and "failed" not in o.output for o in outcomes)


@pytest.mark.slow  # the portable tests twice, side by side
def test_the_portable_tests_pass_under_both_variant_groups():
    jobs = [(portability.environment(group), portability.pytest_command(["tests"], marker=portability.PORTABLE_MARKER))
            for group in portability.GROUPS]
    outcomes = portability.run_all(jobs, cwd=ROOT)
    assert all(o.passed for o in outcomes), _report(outcomes)
    # At least this module's neighbours' portable tests ran (energy's 20 s drift, tracking's departure).
    assert all(" passed" in o.output for o in outcomes)


def _notebook(path, source):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(source)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, str(path))


_EXECUTE = ("import sys, nbformat\n"
            "from pendulum.course.series import execute_notebook\n"
            "for p in sys.argv[1:]:\n"
            "    nb = nbformat.read(p, as_version=4)\n"
            "    nbformat.write(execute_notebook(nb, '.'), p)\n")


@pytest.mark.slow  # four kernels: about 20 s
def test_the_check_fails_on_a_fragile_output_and_passes_a_robust_one(tmp_path):
    # Notebook 03's free motion at ode45-like tolerances. Over 20 s its drift depends on the last bit
    # (13 % to 23 % on the variants, measured for issue 27): printed to four digits, it must fail the
    # check. Over 5 s every variant gives the same drift (2.4e-02): printed to two digits, it must pass.
    drift = ("from pendulum.analysis import energy\n"
             "(run,) = energy.work_precision(t_span=(0.0, {t}), settings=[energy.Setting('RK45', 1e-3, 1e-6)])\n"
             "print(f'drift: {{run.drift:{fmt}}}')\n")
    fragile, robust = tmp_path / "fragile.ipynb", tmp_path / "robust.ipynb"
    _notebook(fragile, drift.format(t=20.0, fmt=".3e"))
    _notebook(robust, drift.format(t=5.0, fmt=".1e"))
    # Stored outputs written under group A (not natively: the suite may itself run under a variant).
    (written,) = portability.run_all([(portability.environment("A"), [sys.executable, "-c", _EXECUTE,
                                                                      str(fragile), str(robust)])], cwd=tmp_path)
    assert written.passed, written.output
    assert nbformat.read(str(robust), as_version=4).cells[0].outputs[0].text.startswith("drift: 2.4e-02")
    outcome = portability.run([fragile, robust], portability.environment("B"), cwd=tmp_path)
    assert not outcome.passed
    assert [line.split("::")[0].split()[-1] for line in outcome.failures] == ["fragile.ipynb"], outcome.output[-3000:]
    assert "1 failed, 1 passed" in outcome.output


def test_every_variant_is_in_exactly_one_group():
    grouped = [name for names in portability.GROUPS.values() for name in names]
    assert sorted(grouped) == sorted(portability.VARIANTS)
    # The variants: NumPy's groups above its baseline off one at a time, two OpenBLAS kernels,
    # one and two BLAS threads.
    values = {(k, v) for env in portability.VARIANTS.values() for k, v in env.items()}
    assert {("NPY_DISABLE_CPU_FEATURES", "X86_V4"), ("NPY_DISABLE_CPU_FEATURES", "X86_V3"),
            ("OPENBLAS_CORETYPE", "Prescott"), ("OPENBLAS_CORETYPE", "Sandybridge"),
            ("OPENBLAS_NUM_THREADS", "1"), ("OPENBLAS_NUM_THREADS", "2")} == values
    # Each group sets every variable: the suite's own environment cannot leak into a group.
    keys = {k for env in portability.VARIANTS.values() for k in env}
    assert all(set(portability.environment(group)) == keys for group in portability.GROUPS)


def test_environment_and_split_check_their_arguments():
    assert portability.environment("openblas-prescott") == {"OPENBLAS_CORETYPE": "Prescott"}
    with pytest.raises(ValueError, match="names must be variants"):
        portability.environment("avx9000")
    with pytest.raises(ValueError, match="OPENBLAS_CORETYPE twice"):
        portability.environment("openblas-prescott", "openblas-sandybridge")
    assert portability.split(["b", "a", "c"], 2) == [["a", "c"], ["b"]]
    with pytest.raises(ValueError, match="parts must be a positive int"):
        portability.split(["a"], 0)
    with pytest.raises(ValueError, match="timeout must be positive"):
        portability.run_all([], timeout=0)


def test_the_command_line_names_a_bad_path(capsys):
    from pendulum.course.cli import main

    assert main(["portability", "no-such-notebook"]) == 1
    assert "paths must be notebooks or folders of notebooks" in capsys.readouterr().err
