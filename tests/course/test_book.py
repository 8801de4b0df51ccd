"""pendulum.course.book on a tiny series made here (the pages, titles, buttons, offline assets, the Markdown
outputs rendered) and the index summaries of the real series (issue 14). The browser check is
tests/course/test_book_browser.py."""
import re
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest

from pendulum.course import book
from pendulum.course.copies import insert_solutions
from pendulum.course.lint import new_exercise
from pendulum.course.series import series
from pendulum.course.book import extension
from pendulum.symbolic.paper import ERRATA

v4 = nbformat.v4
ROOT = Path(__file__).resolve().parents[2]
NAMES = ["00-the-system", "01-kinematics", "07-n-bars"]


def _notebook(cells):
    nb = v4.new_notebook()
    nb.cells = cells
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def _animation_html():
    """A real two-frame ``to_jshtml`` animation (what pendulum.viz.animation.animation_html returns)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    (line,) = ax.plot([0, 1], [0, 0])
    anim = FuncAnimation(fig, lambda i: line.set_data([0, 1], [0, i]), frames=2)
    text = anim.to_jshtml()
    plt.close(fig)
    return text


# What pendulum.viz.tables prints: a pipe table with inline math (display(Markdown(...)) stores it as text/markdown).
MARKDOWN_TABLE = ("| mode $\\lambda$ of $A$ | $\\sigma_{\\min}$ |\n| --- | --- |\n| +8.751 | 0.0975 |\n"
                  "| $\\gamma_1 = \\pi$ | 0.1092 |\n")
# The series words its note for Jupyter's readers in two ways.
JUPYTER_NOTE = "*Run the cells (or trust the notebook: File → Trust) to see the figures.*"
JUPYTER_NOTE_2 = "*Figures and the animation appear once the cells have run (Run All), or in a trusted notebook.*"


def raw_markdown(text):
    """The lines of rendered text that are Markdown left unrendered: a pipe-table row, or ``$`` math."""
    return [line for line in text.splitlines()
            if re.fullmatch(r"\s*\|.*\|\s*", line) or re.search(r"(?<!\\)\$", line)]


class _OutputText(HTMLParser):
    """The text a reader sees in a page's cell outputs, outside code blocks (``<pre>``) and scripts."""

    def __init__(self, html):
        super().__init__()
        self.text, self._stack = [], []
        self.feed(html)

    def handle_starttag(self, tag, attrs):
        classes = (dict(attrs).get("class") or "").split()
        inside = bool(self._stack) and self._stack[-1][1]
        skip = bool(self._stack) and self._stack[-1][2]
        if tag in ("br", "img", "input", "meta", "link", "hr"):
            return
        self._stack.append((tag, inside or "cell_output" in classes, skip or tag in ("pre", "script", "style")))

    def handle_endtag(self, tag):
        while self._stack:
            if self._stack.pop()[0] == tag:
                break

    def handle_data(self, data):
        if self._stack and self._stack[-1][1] and not self._stack[-1][2]:
            self.text.append(data)


def _series(folder):
    """Three notebooks with stored outputs: an exercise, an animation and a slider, math in a heading,
    a Markdown table with math, the note for Jupyter's readers, a heading numbered with a dash."""
    folder.mkdir(parents=True)
    cells = [v4.new_markdown_cell(f"# The system: Table 1 and Figure 1\n\n{JUPYTER_NOTE}\n\n"
                                  "Three bodies, three coordinates.")]
    cells += new_exercise("00.1", "**Exercise 00.1.** Which way does the cart start to move?")
    cells[-1].outputs = [v4.new_output("stream", name="stdout", text="[00.1] no answer yet: ...\n")]
    # An instructor copy: the book must fold its solution cell.
    nb0, _ = insert_solutions(_notebook(cells), "00-the-system.ipynb")
    widget = {"application/vnd.jupyter.widget-view+json": {"model_id": "0", "version_major": 2,
                                                           "version_minor": 0}, "text/plain": "VBox()"}
    nb1 = _notebook([
        v4.new_markdown_cell(f"# Kinematics: eqs. (2)-(13), Table 2\n\n{JUPYTER_NOTE_2}\n\nVelocities $v_{{CM1}}$ "
                             "follow:\n\n*Run All, an italic paragraph of the lesson that stays:* kept."),
        v4.new_code_cell("anim", execution_count=1, outputs=[
            v4.new_output("display_data", data={"text/html": _animation_html(), "text/plain": "HTML"})]),
        v4.new_code_cell("# NBVAL_IGNORE_OUTPUT\nexplorer", execution_count=2,
                         outputs=[v4.new_output("display_data", data=widget)]),
        v4.new_code_cell("display(Markdown(table))", execution_count=3, outputs=[
            v4.new_output("display_data", data={"text/markdown": MARKDOWN_TABLE, "text/plain": "<Markdown>"})]),
    ])
    nb1.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    nb7 = _notebook([v4.new_markdown_cell(r"# 07 — Beyond the paper: $n$ bars and $\gamma_2$"),
                     v4.new_code_cell("1 + 1", execution_count=1,
                                      outputs=[v4.new_output("execute_result", data={"text/plain": "2"},
                                                             execution_count=1)])])
    for name, nb in zip(NAMES, (nb0, nb1, nb7)):
        nbformat.write(nb, str(folder / f"{name}.ipynb"))
    (folder / "INSTRUCTORS.md").write_text("# Instructor's guide\n\nStart with [00](00-the-system.ipynb).\n")
    (folder / "GLOSSARY.md").write_text("# Glossary\n\n**partial velocity**: $\\partial v / \\partial u_k$.\n")


class _Page(HTMLParser):
    """The title, links and loaded resources of one HTML page."""

    def __init__(self, path):
        super().__init__()
        self.links, self.sources, self.title, self._in_title = [], [], "", False
        self.feed(Path(path).read_text(encoding="utf-8"))

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])
        if tag in ("script", "img", "iframe") and attrs.get("src"):
            self.sources.append(attrs["src"])
        if tag == "link" and attrs.get("href") and attrs.get("rel") in ("stylesheet", "preload", "icon"):
            self.sources.append(attrs["href"])
        self._in_title = tag == "title"

    def handle_endtag(self, tag):
        self._in_title = False

    def handle_data(self, data):
        if self._in_title:
            self.title += data


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    source = tmp_path_factory.mktemp("tiny") / "notebooks"
    _series(source)
    out = source.parent / "site"
    lines = []
    assert book.build_site(source, out, log=lines.append) == out / "index.html"
    # Sphinx's warnings are logged; a clean book logs only its summary line.
    assert len(lines) == 1 and lines[0].startswith(f"{out / 'index.html'}: 3 notebook(s)"), lines
    return source, out


def test_the_book_has_a_page_per_notebook_the_course_pages_and_search(site):
    source, out = site
    for page in [*NAMES, "index", "errata", "INSTRUCTORS", "GLOSSARY", "search"]:
        assert (out / f"{page}.html").exists(), page
    index = _Page(out / "index.html")
    order = [link for link in index.links if link.removesuffix(".html") in NAMES]
    assert list(dict.fromkeys(order)) == [f"{name}.html" for name in NAMES], "the series, in order"
    for page in ("INSTRUCTORS.html", "GLOSSARY.html", "errata.html"):
        assert page in index.links, f"the sidebar lists {page}"
    assert "searchindex.js" in index.sources and (out / "searchindex.js").exists()


def test_pages_load_nothing_from_the_network(site):
    _, out = site
    for path in out.glob("*.html"):
        page = _Page(path)
        remote = [s for s in page.sources if s.startswith(("http:", "https:", "//"))]
        assert remote == [], f"{path.name} loads {remote}"
        for src in page.sources:
            if not src.startswith("data:"):
                assert (out / src.split("?")[0]).exists(), f"{path.name} loads a missing {src}"
    text = (out / "01-kinematics.html").read_text(encoding="utf-8")
    assert "font-awesome" not in text and "new Animation(" in text and "data:image/png;base64" in text
    assert any("mathjax/MathJax.js" in s for s in _Page(out / "errata.html").sources), "MathJax on every page"


def test_browser_titles_are_plain_text(site):
    _, out = site
    title = _Page(out / "07-n-bars.html").title
    assert title.startswith("07 · Beyond the paper: n bars and γ2"), title
    assert _Page(out / "00-the-system.html").title.startswith("The system: Table 1 and Figure 1")


def test_solutions_are_collapsed_and_sliders_are_a_note(site):
    _, out = site
    page0 = (out / "00-the-system.html").read_text(encoding="utf-8")
    details = re.findall(r"<details.*?</details>", page0, re.S)
    assert len(details) == 1 and "Show the solution" in details[0] and "swings clockwise" in details[0]
    page1 = (out / "01-kinematics.html").read_text(encoding="utf-8")
    assert page1.count('class="pendulum-widget-note"') == 1 and "widget-state+json" not in page1
    assert "VBox()" not in page1 and "above this cell" in extension.WIDGET_NOTE


def test_markdown_outputs_render_as_tables_and_math(site):
    _, out = site
    page = (out / "01-kinematics.html").read_text(encoding="utf-8")
    shown = "".join(_OutputText(page).text)
    assert raw_markdown(shown) == [], "the output's Markdown must be rendered, not shown"
    # The table, with its formulas as MathJax's delimiters (MathJax 2 typesets \( \)).
    table = re.search(r"<table.*?</table>", page, re.S)
    assert table and table[0].count("<tr") == 3, "a header and two rows"
    for tex in (r"\(\lambda\)", r"\(\sigma_{\min}\)", r"\(\gamma_1 = \pi\)"):
        assert tex in table[0], tex
    # The check itself finds what CommonMark would leave: the rows and the dollars.
    assert len(raw_markdown(MARKDOWN_TABLE)) == 4
    assert raw_markdown("a cost of 3 $ and | one pipe") == ["a cost of 3 $ and | one pipe"]
    assert raw_markdown(r"\(x\) | y, and \$5") == []


def test_notes_for_jupyter_are_left_out_and_headings_read_alike(site):
    source, out = site
    page = (out / "00-the-system.html").read_text(encoding="utf-8")
    assert "Run the cells" not in page and "Three bodies, three coordinates." in page
    page = (out / "01-kinematics.html").read_text(encoding="utf-8")
    assert "trusted notebook" not in page and "Velocities" in page and "that stays:</em> kept." in page
    assert JUPYTER_NOTE in (source / "00-the-system.ipynb").read_text(encoding="utf-8"), "the notebook keeps it"
    index = (out / "index.html").read_text(encoding="utf-8")
    assert "07 · Beyond the paper" in index and "07 —" not in index
    assert "07 · Beyond the paper" in (out / "07-n-bars.html").read_text(encoding="utf-8")


def test_animation_html_is_self_contained():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    from pendulum.viz.animation import animation_html

    fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    (line,) = ax.plot([0, 1], [0, 0])
    text = animation_html(FuncAnimation(fig, lambda i: line.set_data([0, 1], [0, i]), frames=2))
    plt.close(fig)
    # Nothing from another site (matplotlib's player links Font Awesome from a CDN), no icon-font classes left.
    assert not re.search(r"https?:|//[a-z]|<link", text), "loads something from outside"
    assert 'class="fa' not in text and "new Animation(" in text and "data:image/png;base64" in text
    buttons = re.findall(r"<button\b[^>]*>\s*(.*?)</button>", text, re.S)
    assert len(buttons) == 9 and all(re.fullmatch(r'<span aria-hidden="true">[^<]+</span>', b) for b in buttons)


def test_launch_and_download_buttons(site):
    source, out = site
    for name in NAMES:
        links = _Page(out / f"{name}.html").links
        binder = f"{book.BINDER_URL}/v2/gh/{book.REPOSITORY}/{book.BRANCH}?urlpath=lab/tree/notebooks/{name}.ipynb"
        assert binder in links, name
        assert book.REPOSITORY_URL in links
        download = out / "_sources" / f"{name}.ipynb"
        assert f"_sources/{name}.ipynb" in links
        assert download.read_bytes() == (source / f"{name}.ipynb").read_bytes(), "the notebook itself"


def test_errata_page():
    text = book.errata_page(["06-lqr"])
    for row in ERRATA:
        assert row.equation.replace("|", r"\|") in text, row.key
    assert "[06-lqr](06-lqr.ipynb)" in text and "(05-inverse-dynamics.ipynb)" not in text


def test_course_pages_are_found_in_the_source_then_in_notebooks(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "executed").mkdir()
    (tmp_path / "notebooks" / "GLOSSARY.md").write_text("# Glossary\n")
    assert book._extra_page_sources("executed") == {"GLOSSARY": Path("notebooks") / "GLOSSARY.md"}
    (tmp_path / "executed" / "INSTRUCTORS.md").write_text("# Guide\n")
    assert list(book._extra_page_sources("executed")) == ["INSTRUCTORS", "GLOSSARY"]


def test_summary_keeps_whole_sentences_that_end():
    def nb(*paragraphs):
        return _notebook([v4.new_markdown_cell("# Title\n\n" + "\n\n".join(paragraphs))])

    assert book.summary(nb("It moves. It is $x = 1. B$ here. So:", "$$x$$")) == "It moves. It is $x = 1. B$ here."
    assert book.summary(nb("The equation is:", "$$x$$", "- a list", "Then prose. More")) == "Then prose."
    assert book.summary(nb('He said "Stop. Go." Then left.')) == 'He said "Stop. Go." Then left.'
    long = "A sentence of some length here. " * 20
    text = book.summary(nb(long), limit=100)
    assert text == " ".join(["A sentence of some length here."] * 3)
    assert book.summary(nb("A single sentence longer than the limit, kept whole."), limit=10).endswith("whole.")
    assert book.summary(_notebook([v4.new_markdown_cell("no heading")])) == ""


def test_summaries_of_the_series_are_whole_sentences_of_the_notebook():
    for path in series(ROOT / "notebooks"):
        nb = nbformat.read(str(path), as_version=4)
        text = book.summary(nb)
        assert text and re.search(r"[.!?][\"')\u201d]*$", text), (path.name, text)
        assert "$$" not in text and len(re.findall(r"(?<!\\)\$", text)) % 2 == 0, (path.name, text)
        prose = " ".join(" ".join(c.source.split()) for c in nb.cells if c.cell_type == "markdown")
        assert text in prose, path.name


def test_every_slider_has_its_static_figure_above_it():
    # The note on the book's pages says so.
    sliders = 0
    for path in series(ROOT / "notebooks"):
        nb = nbformat.read(str(path), as_version=4)
        for k, cell in enumerate(nb.cells):
            outputs = cell.get("outputs", [])
            if any(extension.WIDGET_MIME in o.get("data", {}) for o in outputs):
                code_before = [c for c in nb.cells[:k] if c.cell_type == "code"]
                assert code_before and any("image/png" in o.get("data", {}) for o in code_before[-1].outputs), \
                    f"{path.name} cell {k}: the cell above a slider must show its static figure"
                sliders += 1
    assert sliders > 0, "the series has sliders (README); none found"


def test_tex_to_text():
    assert extension.tex_to_text(r"\gamma_2") == "\N{GREEK SMALL LETTER GAMMA}2"
    assert extension.tex_to_text(r"\Omega^{k}") == "\N{GREEK CAPITAL LETTER OMEGA}k"
    assert extension.tex_to_text(r"\mathbf{n}") == "n"


def test_first_heading():
    nb = _notebook([v4.new_markdown_cell("no heading"),
                    v4.new_markdown_cell("text\n\n## 03 · **Free** and `damped` [motion](x.md) ##\n")])
    assert book.first_heading(nb) == "03 · Free and damped motion"
    assert book.first_heading(_notebook([v4.new_code_cell("# a comment")])) is None


def test_build_rejects_an_empty_source(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="no .* notebooks"):
        book.build_site(tmp_path / "empty", tmp_path / "site", log=None)
    with pytest.raises(ValueError, match="source must be a folder"):
        book.build_site(tmp_path / "missing", tmp_path / "site", log=None)
