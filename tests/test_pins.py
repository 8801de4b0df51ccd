"""The tested set stays one set: requirements/lock.txt pins every dependency within pyproject.toml's
ranges, conda/Binder install from the same lock, and every nbval sanitizer says why it exists (issue 14)."""
import configparser
import re
import tomllib
from pathlib import Path

from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "requirements" / "lock.txt"


def _canonical(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def _pins():
    """``{package: set of pinned versions}`` over every line of the lock, whatever its marker."""
    pins = {}
    for line in LOCK.read_text().splitlines():
        if line and not line.startswith((" ", "#")):
            req = Requirement(line)
            pins.setdefault(_canonical(req.name), set()).add(str(req.specifier).removeprefix("=="))
    return pins


def test_the_lock_pins_every_dependency_within_its_range():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = [Requirement(r) for r in project["dependencies"]]
    wanted += [Requirement(r) for extra in project["optional-dependencies"].values() for r in extra]
    pins = _pins()
    for req in wanted:
        if _canonical(req.name) == project["name"]:
            continue  # an extra naming another extra of the project
        versions = pins.get(_canonical(req.name))
        assert versions, f"{req.name} is not in requirements/lock.txt (run bash requirements/update-lock)"
        for version in versions:
            assert req.specifier.contains(version, prereleases=True), f"lock has {req.name}=={version}, pyproject {req}"


def _resolved(python):
    """``{package: version}`` that pip installs from the lock on Linux with this Python (``"3.12"``)."""
    env = {"python_version": python, "python_full_version": f"{python}.0", "sys_platform": "linux",
           "platform_system": "Linux", "os_name": "posix", "implementation_name": "cpython",
           "platform_python_implementation": "CPython", "platform_machine": "x86_64"}
    out = {}
    for line in LOCK.read_text().splitlines():
        if line and not line.startswith((" ", "#")):
            req = Requirement(line)
            if req.marker is None or req.marker.evaluate(env):
                assert _canonical(req.name) not in out, f"two pins of {req.name} for Python {python}"
                out[_canonical(req.name)] = str(req.specifier)
    return out


def test_one_set_of_versions_for_every_tested_python():
    # A student on 3.13 sees the outputs stored from 3.11 only if both get the same packages.
    base = _resolved("3.11")
    assert {"numpy", "sympy", "matplotlib", "sphinx"} <= set(base)
    for python in ("3.12", "3.13"):
        other = _resolved(python)
        # A backport may be needed on older Pythons only (overrides, for 3.11); what both install is the same.
        assert {name: other[name] for name in base.keys() & other.keys()} == \
               {name: base[name] for name in base.keys() & other.keys()}, python
        assert len(base.keys() ^ other.keys()) <= 3, base.keys() ^ other.keys()


def test_conda_and_binder_install_the_lock():
    env = (ROOT / "environment.yml").read_text()
    assert "-r requirements/lock.txt" in env
    assert re.search(r"^\s*- python=3\.1[1-3]\s*$", env, re.M), "conda's Python is one of the tested"


def test_every_sanitizer_says_what_it_hides_and_why():
    lines = (ROOT / "notebooks" / "sanitize.cfg").read_text().splitlines()
    sections = [i for i, line in enumerate(lines) if line.startswith("[")]
    parser = configparser.ConfigParser()
    parser.read(ROOT / "notebooks" / "sanitize.cfg")
    assert len(sections) == len(parser.sections())
    for i in sections:
        comment = []
        for line in reversed(lines[:i]):
            if not line.startswith("#"):
                break
            comment.append(line)
        assert len(" ".join(comment)) > 80, f"{lines[i]}: no comment saying what it hides and why"
