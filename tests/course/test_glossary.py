"""notebooks/GLOSSARY.md is a reference: every term a heading of its own, and every ``GLOSSARY.md#...`` link in
the notebooks lands on a term heading (``###``), not on a section (``## Control``) where the reader must search."""
import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
GLOSSARY = NOTEBOOKS / "GLOSSARY.md"
LINK = re.compile(r"\[([^\]]*)\]\((?:GLOSSARY\.md)?#([^)\s]+)\)")



def slug(heading):
    """The anchor GitHub and MyST (``myst_heading_anchors``) give a heading: lower case, punctuation but
    ``-`` and ``_`` dropped, spaces to ``-``."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def _headings(level):
    marks = "#" * level + " "
    return [line[len(marks):] for line in GLOSSARY.read_text(encoding="utf-8").splitlines() if line.startswith(marks)]


TERMS = {slug(h): h for h in _headings(3)}
SECTIONS = {slug(h): h for h in _headings(2)}


def _links(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] == "markdown":
            for text, anchor in re.findall(r"\[([^\]]*)\]\(GLOSSARY\.md#([^)\s]+)\)", "".join(cell["source"])):
                yield i, text, anchor


def test_slug_is_the_books():
    # The book (MyST, myst_heading_anchors) makes the anchors; they must be the ones the links use.
    slugs = pytest.importorskip("myst_parser.slugs")
    for heading in _headings(2) + _headings(3):
        assert slug(heading) == slugs.github_slugify(heading), heading


def test_slug_is_githubs():
    # GitHub's rule, by hand: "Bryson's rule" -> "brysons-rule", "Hermite-Simpson" -> "hermite-simpson".
    assert slug("Bryson's rule") == "brysons-rule" and slug("Hermite-Simpson") == "hermite-simpson"
    assert slug("Relative and absolute tolerance") == "relative-and-absolute-tolerance"


def test_every_term_is_a_heading():
    text = GLOSSARY.read_text(encoding="utf-8")
    # a paragraph that opens with a bold term, "**Term** (09). ...", is a term without an anchor
    bold_terms = re.findall(r"^\*\*[^*]+\*\*\s*\(", text, re.M)
    assert not bold_terms, bold_terms
    assert len(TERMS) == len(_headings(3)), "two terms with one anchor"
    assert not set(TERMS) & set(SECTIONS)


@pytest.mark.parametrize("heading", ["Hermite-Simpson", "Catch rate", "Shooting", "Continuation",
                                     "Legendre polynomials", "Collocation", "Boundary value problem", "LQR",
                                     "Time-varying LQR", "Chow's theorem", "Transfer-function zero",
                                     "Appell's function for a rigid body", "Integrability test"])
def test_the_entries_other_notebooks_link_to_exist(heading):
    assert heading in _headings(3)


def test_links_inside_the_glossary_land_on_terms():
    for text, anchor in LINK.findall(GLOSSARY.read_text(encoding="utf-8")):
        assert anchor in TERMS, (text, anchor)


@pytest.mark.parametrize("path", sorted(NOTEBOOKS.glob("[0-9][0-9]-*.ipynb")), ids=lambda p: p.name[:2])
def test_notebook_links_land_on_terms(path):
    wrong = [(i, text, anchor) for i, text, anchor in _links(path) if anchor not in TERMS]
    assert not wrong, f"{path.name}: (cell, link text, anchor) not on a term heading: {wrong}"
