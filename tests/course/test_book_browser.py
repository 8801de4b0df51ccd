"""The book of the real series in headless Chromium, offline: every page renders its math, with no
console error; the outputs' Markdown tables and formulas are rendered, not shown as pipes and dollars; the
notes meant for Jupyter are not on the pages; the animations' frames load; no request leaves the machine
(issues 14, 23).

Needs Debian's ``chromium`` and ``chromium-driver`` (``/usr/bin/chromedriver``) and selenium (test
extra); skipped, saying which is missing, where they are absent. Set ``PENDULUM_SCREENSHOTS`` to a
folder to keep one screenshot per page there (else they go to a temporary folder).
"""
import os
from pathlib import Path

import pytest

from pendulum.course import book
from pendulum.course.book import extension
from pendulum.course.series import read_notebook, series
from offline_chromium import MISSING, offline_driver  # tests/course/ is on sys.path (rootdir-relative import)
from test_book import raw_markdown

pytestmark = pytest.mark.slow  # Chromium renders every page of the book: about 25 s

ROOT = Path(__file__).resolve().parents[2]
webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (pip install -e '.[test]')")
if MISSING:
    pytest.skip(MISSING, allow_module_level=True)

# MathJax 2 has finished once its queue runs this callback; "done" also when a page loads no MathJax.
_WAIT_FOR_MATHJAX = """
const done = arguments[arguments.length - 1];
if (!window.MathJax || !MathJax.Hub) { done("no MathJax"); return; }
MathJax.Hub.Queue(() => done("typeset"));
"""

_PAGE_FACTS = """
const text = document.body.innerText;
const frames = [...document.querySelectorAll('img[id^="_anim_img"]')];
return {
  title: document.title,
  errors: (text.match(/Math Processing Error/g) || []).length + document.querySelectorAll('.MathJax_Error, merror, .noError').length,
  typeset: document.querySelectorAll('script[type^="math/tex"]').length,
  raw_tex: text.includes('\\\\(') || text.includes('\\\\['),
  frames: frames.map(img => img.naturalWidth),
  widget_notes: document.querySelectorAll('.pendulum-widget-note').length,
  // What a reader sees of the cell outputs outside code blocks: rendered Markdown has no pipes or dollars left.
  outputs: [...document.querySelectorAll('.cell_output')].map(out => {
    const copy = out.cloneNode(true);
    copy.querySelectorAll('pre, script, style').forEach(e => e.remove());
    return copy.innerText;
  }).join('\\n'),
  tables: document.querySelectorAll('.cell_output table').length,
  jupyter_note: /Run the cells|trust the notebook|trusted notebook/i.test(text),
};
"""


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("book") / "site"
    lines = []
    book.build_site(ROOT / "notebooks", out, log=lines.append)
    assert len(lines) == 1, f"Sphinx warned: {lines[:-1]}"
    return out


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    driver = offline_driver(tmp_path_factory.mktemp("chromium-profile"))
    yield driver
    driver.quit()


def _pages(site):
    names = [p.stem for p in series(ROOT / "notebooks")]
    return ["index", "errata", *names, "search"]


def test_every_page_renders_offline_with_math_and_no_console_error(site, browser, tmp_path):
    shots = Path(os.environ.get("PENDULUM_SCREENSHOTS") or tmp_path)
    shots.mkdir(parents=True, exist_ok=True)
    notebooks = {p.stem for p in series(ROOT / "notebooks")}
    for page in _pages(site):
        path = site / f"{page}.html"
        assert path.exists(), page
        browser.get(path.as_uri())
        assert browser.execute_async_script(_WAIT_FOR_MATHJAX) == "typeset", f"{page}: MathJax did not load"
        facts = browser.execute_script(_PAGE_FACTS)
        browser.save_screenshot(str(shots / f"{page}.png"))
        errors = [entry["message"] for entry in browser.get_log("browser") if entry["level"] == "SEVERE"]
        assert errors == [], f"{page}: console errors {errors}"
        assert facts["errors"] == 0, f"{page}: {facts['errors']} math error(s)"
        assert "\\(" not in facts["title"] and "$" not in facts["title"], facts["title"]
        if page in notebooks or page == "index":
            assert facts["typeset"] > 0, f"{page}: no formula was typeset"
        assert not facts["raw_tex"], f"{page}: TeX delimiters left in the visible text (math not typeset)"
        assert raw_markdown(facts["outputs"]) == [], f"{page}: Markdown shown raw in an output"
        assert not facts["jupyter_note"], f"{page}: a note for Jupyter's readers ('Run the cells ...')"
        assert all(width > 0 for width in facts["frames"]), f"{page}: an animation frame did not load"
        if page in notebooks:
            stored = extension.offline_outputs(read_notebook(ROOT / "notebooks" / f"{page}.ipynb"))
            widgets = sum(extension.WIDGET_NOTE in o.get("data", {}).get("text/html", "")
                          for c in stored.cells for o in c.get("outputs", []))
            assert facts["widget_notes"] == widgets, page
            # Every Markdown table a notebook prints is a table on its page.
            printed = sum(o.get("data", {}).get("text/markdown", "").lstrip().startswith("|")
                          for c in stored.cells for o in c.get("outputs", []))
            assert facts["tables"] >= printed, (page, facts["tables"], printed)
    assert len(list(shots.glob("*.png"))) == len(_pages(site))


def test_an_animation_plays_offline(site, browser):
    # 03 has the first animation; its frames are data URIs swapped by matplotlib's inline player.
    browser.get((site / "03-free-and-damped-motion.html").as_uri())
    img = browser.find_element("css selector", 'img[id^="_anim_img"]')
    first = img.get_attribute("src")
    anim = img.get_attribute("id").replace("_anim_img", "anim")
    browser.execute_script(f"{anim}.next_frame();")
    assert img.get_attribute("src") != first and img.get_attribute("src").startswith("data:image/")
    assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []
