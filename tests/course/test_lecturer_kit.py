"""The lecturer's kit (issue 28, item 5): the answer key and the slides, built from the real series; both opened
offline in headless Chromium where Debian's chromium and chromium-driver are installed (skipped otherwise, like
tests/course/test_book_browser.py): no failed request, no console error, the math typeset."""
import html
import json
import re
from pathlib import Path

import pytest

from pendulum.course import exercises, grading
from pendulum.course.answer_key import build_answer_key, format_expected
from pendulum.course.cli import main
from pendulum.course.series import read_notebook, series
from pendulum.course.slides import SLIDE_TAG, build_slides, slide_cells
from pendulum.course.worked import WORKED
from offline_chromium import MISSING, offline_driver  # tests/course/ is on sys.path

pytestmark = pytest.mark.slow  # every exercise's expected value, seven decks, Chromium: about a minute

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"


@pytest.fixture(scope="module")
def kit(tmp_path_factory):
    out = tmp_path_factory.mktemp("kit")
    assert main(["answer-key", "--out", str(out / "answer-key")]) == 0
    assert main(["slides", "--out", str(out / "slides")]) == 0
    return out


# --------------------------------------------------------------------------- the answer key


def test_every_exercise_has_a_worked_solution_in_words_and_equations():
    assert set(WORKED) == set(exercises.ids())
    for id_, text in WORKED.items():
        assert "$" in text and len(text.split()) >= 30, id_
    # The derivations by hand: the Gibbs function, its derivative and the generalized force, written out.
    for id_ in ("02.3", "09.2"):
        assert "By hand" in WORKED[id_] and r"\partial S" in WORKED[id_] and "Q_" in WORKED[id_], id_


def test_the_answer_key_holds_every_question_value_and_solution(kit):
    page = (kit / "answer-key" / "index.html").read_text()
    for id_ in exercises.ids():
        item = exercises.REGISTRY[id_]
        section = page.split(f'id="ex-{id_}"')[1].split("</section>")[0]
        assert f"Exercise {id_}." in section, id_                      # the notebook's own question
        assert f"{grading.points(id_)} point(s)" in section, id_
        assert format_expected(item, exercises.expected(id_)) in section, id_
        assert html.escape(item.solution) in section, id_
        assert "could not be computed" not in section, id_
    # A few expected values against the hand values of the worked solutions (Table 1).
    for id_, shown in (("00.2", "0.6667 kg m^2"), ("03.3", "0.8 m"), ("08.4", "79.84 J"), ("09.3", "8.702 1/s")):
        assert shown in page.split(f'id="ex-{id_}"')[1].split("</section>")[0], id_
    assert "@media print" in page and "page-break-inside: avoid" in page
    assert (kit / "answer-key" / "mathjax" / "MathJax.js").exists()
    assert not re.findall(r'(?:src|href)="(?:https?:)?//', page)


# --------------------------------------------------------------------------- the slides


def test_one_deck_per_session_and_no_network_in_them(kit):
    decks = sorted(p.stem for p in (kit / "slides").glob("*.html"))
    assert decks == sorted(grading.SESSIONS)
    assert (kit / "slides" / "reveal.js" / "dist" / "reveal.js").exists()
    for deck in (kit / "slides").glob("*.html"):
        text = deck.read_text()
        assert not re.findall(r'(?:src|href)="(?:https?:)?//', text), deck.name
        assert "require(" not in text and "unpkg.com" not in text and "cdnjs" not in text, deck.name
        assert not re.search(r'class="[^"]*(jp-CodeMirrorEditor|jp-InputPrompt)', text), deck.name  # no code


def test_tagged_cells_make_06s_slides_and_a_rule_makes_the_others():
    nb06 = read_notebook(NOTEBOOKS / "06-lqr.ipynb")
    tagged = [c for c in nb06.cells if SLIDE_TAG in c.metadata.get("tags", [])]
    chosen = slide_cells(nb06)
    assert len(chosen) == len(tagged) >= 10
    assert any("Exercise 06.2" in c.source for c in chosen)
    assert any(o.get("data", {}).get("image/png") for c in chosen for o in c.get("outputs", []))
    # 00 has no tags: its headings, its questions and its figures.
    nb00 = read_notebook(NOTEBOOKS / "00-the-system.ipynb")
    assert not any(SLIDE_TAG in c.metadata.get("tags", []) for c in nb00.cells)
    chosen = slide_cells(nb00)
    assert sum("**Exercise 00." in c.source for c in chosen) == 2
    assert any(c.source.lstrip().startswith("## Summary") for c in chosen)
    figures = sum(any("image/png" in o.get("data", {}) for o in c.get("outputs", [])) for c in nb00.cells
                  if c.cell_type == "code")
    assert sum(c.cell_type == "code" for c in chosen) == figures >= 1


# --------------------------------------------------------------------------- both, in Chromium, offline

_WAIT_FOR_MATHJAX = """
const done = arguments[arguments.length - 1];
if (!window.MathJax || !MathJax.Hub) { done("no MathJax"); return; }
MathJax.Hub.Queue(() => done("typeset"));
"""


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    pytest.importorskip("selenium.webdriver", reason="selenium is not installed (pip install -e '.[test]')")
    if MISSING:
        pytest.skip(MISSING)
    driver = offline_driver(tmp_path_factory.mktemp("chromium-profile"), window="1280,800", performance=True)
    yield driver
    driver.quit()


def _open(browser, path):
    """Open ``path``; its failed requests, its requests that are not files, and the console errors. A request
    is the page's when the page's document sent it (Chromium's own background requests are not)."""
    browser.get_log("performance")
    browser.get_log("browser")
    browser.get(path.as_uri())
    assert browser.execute_async_script(_WAIT_FOR_MATHJAX) == "typeset", f"{path.name}: MathJax did not load"
    events = [json.loads(e["message"])["message"] for e in browser.get_log("performance")]
    sent = {e["params"]["requestId"]: e["params"] for e in events if e["method"] == "Network.requestWillBeSent"
            and e["params"].get("documentURL") == path.as_uri()}
    urls = [r["request"]["url"] for r in sent.values()]
    failed = [(sent[e["params"]["requestId"]]["request"]["url"], e["params"].get("errorText"))
              for e in events if e["method"] == "Network.loadingFailed" and e["params"]["requestId"] in sent]
    remote = [u for u in urls if not u.startswith(("file:", "data:", "blob:", "about:"))]
    errors = [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert any(u == path.as_uri() for u in urls), "the page's own request is seen"
    return failed, remote, errors, urls


def test_the_slides_run_offline(kit, browser):
    for deck in sorted((kit / "slides").glob("*.html")):
        failed, remote, errors, urls = _open(browser, deck)
        assert failed == [] and remote == [] and errors == [], (deck.name, failed, remote, errors)
        assert any(u.endswith("reveal.js/dist/reveal.js") for u in urls), deck.name
        facts = browser.execute_script(
            "return {ready: Reveal.isReady(), slides: Reveal.getTotalSlides(),"
            " math: document.querySelectorAll('script[type^=\"math/tex\"]').length,"
            " mathErrors: document.querySelectorAll('.MathJax_Error, merror').length};")
        assert facts["ready"] and facts["slides"] >= 5 and facts["mathErrors"] == 0, (deck.name, facts)
        members = [p for p in series(NOTEBOOKS) if grading.assignment_of(p.name) == deck.stem]
        assert facts["slides"] == 1 + sum(len(slide_cells(read_notebook(p))) for p in members), deck.name
        if deck.stem != "project":
            assert facts["math"] > 0, deck.name
        browser.execute_script("Reveal.slide(3);")  # moving on re-typesets without error
        assert browser.execute_async_script(_WAIT_FOR_MATHJAX) == "typeset"
        assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []


def test_the_answer_key_renders_offline(kit, browser):
    failed, remote, errors, _ = _open(browser, kit / "answer-key" / "index.html")
    assert failed == [] and remote == [] and errors == [], (failed, remote, errors)
    facts = browser.execute_script(
        "return {math: document.querySelectorAll('script[type^=\"math/tex\"]').length,"
        " errors: document.querySelectorAll('.MathJax_Error, merror').length,"
        " raw: document.body.innerText.includes('\\\\(') || document.body.innerText.includes('$$')};")
    assert facts["math"] > 100 and facts["errors"] == 0 and not facts["raw"], facts
