"""The README's front-page facts stay true as the series changes."""
import re
from pathlib import Path

from pendulum.symbolic.paper import ERRATA

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_every_erratum_is_summarised():
    for row in ERRATA:
        assert f"`{row.key}`" in README or (row.key == "g" and "Table 1 (`g`)" in README), row.key


def test_every_notebook_is_listed_and_every_link_exists():
    notebooks = sorted(p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
    links = re.findall(r"\(notebooks/([0-9][0-9]-[^)]+\.ipynb)\)", README)
    assert sorted(set(links)) == notebooks


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text()
    assert "<!-- test-command -->" in README and "<!-- test-command -->" in ci
    command = _command("test-command")
    assert len(command) == 1 and "pytest" in command[0] and "venv" in command[0]


def _command(marker):
    block = README.split(f"<!-- {marker} -->")[1].split(f"<!-- /{marker} -->")[0]
    return [line for line in block.splitlines() if line and not line.startswith("```")]


def test_the_readme_commands_install_from_the_lock():
    for marker in ("run-command", "test-command"):
        (command,) = _command(marker)
        assert "-c requirements/lock.txt" in command and "python3 -m venv .venv" in command, marker
    assert "pendulum.course site" in _command("run-command")[0]


def test_the_binder_badge_and_the_book_name_one_repository():
    from pendulum.course import book

    badge = re.search(r"\]\(https://mybinder\.org/v2/gh/([^/]+/[^/]+)/([^?)]+)\?labpath=([^)]+)\)", README)
    assert badge, "no Binder badge"
    assert (badge.group(1), badge.group(2)) == (book.REPOSITORY, book.BRANCH)
    assert book.BINDER_URL == "https://mybinder.org"
    assert (ROOT / badge.group(3).replace("%2F", "/")).exists(), "the badge opens a notebook of the series"


def test_the_readme_names_the_tested_pythons():
    section = README.split("## Tested versions")[1].split("\n## ")[0]
    tested = re.findall(r"^\| (3\.\d+)\.\d+ \|", section, re.M)
    assert tested == ["3.11", "3.12", "3.13"]
    assert "Python 3.11, 3.12 or 3.13" in README
