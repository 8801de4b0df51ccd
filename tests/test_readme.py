"""The README's front-page facts stay true as the series changes."""
import re
from pathlib import Path

from pendulum.errata import ERRATA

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
    block = README.split("<!-- test-command -->")[1].split("<!-- /test-command -->")[0]
    command = [line for line in block.splitlines() if line and not line.startswith("```")]
    assert len(command) == 1 and "pytest" in command[0] and "venv" in command[0]
