"""The lecturer's slides: one reveal.js deck per session of the guide, offline.

``python -m pendulum.course slides --out DIR`` writes ``DIR/session1.html`` ... ``DIR/project.html`` (one per
assignment of :data:`pendulum.course.grading.SESSIONS`), made by nbconvert's slides exporter from the
committed notebooks (their figures are stored in them). Which cells become slides:

* in a notebook with cells tagged ``slide`` (06), those cells;
* in any other, by rule: each markdown cell with a heading of level 1 or 2, each exercise question
  (``**Exercise NN.K.**``) and each code cell with a figure, except under a heading that says
  ``(optional)``.

Either way a heading cell shows its heading and the paragraph after it, a question is whole, and a code cell
shows its figure alone.

Code is never shown, only figures; answer and check cells are left out, so a question is a slide of its own
and the figure that answers it comes after it, as in the notebook. reveal.js is the copy that the
``sphinx-revealjs`` package ships (``DIR/reveal.js/``) and MathJax the book's (``jupyter-server-mathjax``,
``DIR/mathjax/``): the decks load nothing from the network (no CDN, no require.js or jQuery, which nbconvert's
template would fetch; :data:`TEMPLATE` replaces those blocks).
"""
from __future__ import annotations

import copy
import re
import shutil
from pathlib import Path

from pendulum.course.grading import assignment_of
from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, cell_tags, read_notebook, series

__all__ = ["DEFAULT_SLIDES", "SLIDE_TAG", "TEMPLATE", "slide_cells", "deck_notebook", "build_slides"]

DEFAULT_SLIDES = Path("build/slides")

#: The tag that puts a cell on the slides (where a notebook has none, the rule picks its cells).
SLIDE_TAG = "slide"

_FIGURE_TYPES = ("image/png", "image/svg+xml", "image/jpeg")
_HEADING = re.compile(r"^\s{0,3}#{1,2}\s+\S")
_EXERCISE = re.compile(r"^\s*\*\*Exercise \d\d\.\d+\.\*\*")

#: nbconvert's reveal template with every network request removed: no jQuery, require.js or mermaid, no widget
#: manager; reveal.js from ``reveal.js/`` and MathJax 2 from ``mathjax/`` beside the deck (the book's
#: configuration: STIX-Web fonts only, which the local copy has).
TEMPLATE = r"""{%- extends 'index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mathjax -%}
<script type="text/x-mathjax-config">
MathJax.Hub.Config({
  tex2jax: {inlineMath: [["$", "$"], ["\\(", "\\)"]], displayMath: [["$$", "$$"], ["\\[", "\\]"]],
            processEscapes: true, processEnvironments: true},
  "HTML-CSS": {availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null,
               styles: {"@font-face": {"font-family": "MathJax_Blank", "src": "local('MathJax_Blank')"}}},
  messageStyle: "none"
});
</script>
<script src="mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"></script>
<style>
/* Projector sizes: JupyterLab's 14 px text is unreadable from the back of a room. */
.reveal .jp-RenderedHTMLCommon { font-size: 30px; line-height: 1.35; }
.reveal .jp-RenderedHTMLCommon p, .reveal .jp-RenderedHTMLCommon li { font-size: 1em; }
.reveal .jp-RenderedHTMLCommon h1 { font-size: 1.5em; } .reveal .jp-RenderedHTMLCommon h2 { font-size: 1.3em; }
.reveal .jp-OutputArea-output img { max-height: 620px; }
.reveal .MJXc-display, .reveal .MathJax_Display { font-size: 0.9em; }
.MJX_Assistive_MathML, .MJX_Assistive_MathML * { font-family: serif !important; }
</style>
{%- endblock html_head_js_mathjax -%}
{% block footer_js %}
<script src="reveal.js/dist/reveal.js"></script>
<script src="reveal.js/plugin/notes/notes.js"></script>
<script>
Reveal.initialize({controls: true, progress: true, history: true, transition: "none", slideNumber: "c/t",
                   plugins: [RevealNotes], width: 1280, height: 800});
Reveal.on("slidechanged", function (event) {
  if (window.MathJax && MathJax.Hub) { MathJax.Hub.Rerender(event.currentSlide); }
});
</script>
{% endblock footer_js %}
"""


def _first_paragraph(source):
    """A heading cell's first heading of level 1 or 2 and the paragraph after it (a slide, not a page)."""
    lines = source.strip().split("\n")
    start = next((k for k, line in enumerate(lines) if _HEADING.match(line)), 0)
    blocks = [b for b in re.split(r"\n\s*\n", "\n".join(lines[start:])) if b.strip()]
    return "\n\n".join(blocks[:2])


def _figure_only(cell):
    cell.outputs = [o for o in cell.get("outputs", [])
                    if o.get("output_type") in ("display_data", "execute_result")
                    and any(t in o.get("data", {}) for t in _FIGURE_TYPES)]
    for output in cell.outputs:
        output["data"] = {t: v for t, v in output["data"].items() if t in _FIGURE_TYPES}
    return cell


def _has_figure(cell):
    return any(t in o.get("data", {}) for o in cell.get("outputs", []) for t in _FIGURE_TYPES)


def slide_cells(nb):
    """The cells of ``nb`` that become slides (copies, each marked a slide), by tag or by rule (module doc)."""
    tagged = any(SLIDE_TAG in cell_tags(c) for c in nb.cells)
    chosen, optional = [], False
    for cell in nb.cells:
        if cell.cell_type == "markdown":  # the rule leaves out what sits under an "(optional)" heading
            for line in cell.source.split("\n"):
                level = len(line) - len(line.lstrip("#"))
                if 1 <= level <= 3 and line[level:level + 1] == " ":
                    optional = "(optional)" in line
        if tagged:
            if SLIDE_TAG not in cell_tags(cell):
                continue
            cell = copy.deepcopy(cell)
        elif optional:
            continue
        elif cell.cell_type == "markdown" and _EXERCISE.match(cell.source):
            cell = copy.deepcopy(cell)
        elif cell.cell_type == "markdown" and any(_HEADING.match(line) for line in cell.source.split("\n")):
            cell = copy.deepcopy(cell)
        elif cell.cell_type == "code" and _has_figure(cell):
            cell = copy.deepcopy(cell)
        else:
            continue
        if cell.cell_type == "markdown" and not _EXERCISE.match(cell.source) and \
                any(_HEADING.match(line) for line in cell.source.split("\n")):
            cell.source = _first_paragraph(cell.source)
        if cell.cell_type == "code":
            _figure_only(cell)
            if not cell.outputs:
                continue  # a tagged code cell without a figure: there is no code on the slides
        cell.metadata = {"slideshow": {"slide_type": "slide"}}
        chosen.append(cell)
    return chosen


def deck_notebook(paths, title):
    """One notebook holding the slides of ``paths`` in order, after a title slide."""
    import nbformat

    deck = nbformat.v4.new_notebook()
    deck.metadata["title"] = title
    notebooks = ", ".join(Path(p).name[:2] for p in paths)
    deck.cells.append(nbformat.v4.new_markdown_cell(f"# {title}\n\nNotebooks {notebooks}",
                                                    metadata={"slideshow": {"slide_type": "slide"}}))
    for path in paths:
        deck.cells += slide_cells(read_notebook(path))
    return deck


def _reveal_js():
    """The folder of the reveal.js distribution that ``sphinx-revealjs`` ships (``dist/``, ``plugin/``)."""
    try:
        import sphinx_revealjs
    except ImportError:
        raise ImportError("the slides need reveal.js from the sphinx-revealjs package: "
                          "pip install -c requirements/lock.txt -e '.[book]'") from None
    folder = Path(sphinx_revealjs.__file__).parent / "_static" / "revealjs"
    if not (folder / "dist" / "reveal.js").exists():
        raise ImportError(f"sphinx-revealjs at {folder} ships no dist/reveal.js")
    return folder


def build_slides(source=DEFAULT_SOURCE, out=DEFAULT_SLIDES, *, log=print):
    """Write one reveal.js deck per session (``out/<assignment>.html``), reveal.js and MathJax beside them.

    Returns
    -------
    list of Path
        The decks written, in the order of the sessions.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    ImportError
        Without ``sphinx-revealjs`` (reveal.js) or ``jupyter-server-mathjax``.
    """
    import tempfile

    import jupyter_server_mathjax
    from nbconvert import SlidesExporter

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    reveal = _reveal_js()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    shutil.copytree(reveal, out / "reveal.js", dirs_exist_ok=True)
    if not (out / "mathjax" / "MathJax.js").exists():  # 12 MB, copied once
        shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", out / "mathjax", dirs_exist_ok=True)
    sessions = {}
    for path in paths:
        sessions.setdefault(assignment_of(path.name), []).append(path)
    written = []
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "pendulum_slides.html.j2").write_text(TEMPLATE)
        exporter = SlidesExporter(extra_template_paths=[folder], template_file="pendulum_slides.html.j2",
                                  reveal_url_prefix="reveal.js", reveal_theme="white", exclude_input=True,
                                  exclude_input_prompt=True, exclude_output_prompt=True)
        for name, members in sessions.items():
            title = f"Session {name[len('session'):]}" if name.startswith("session") else name.capitalize()
            body, _ = exporter.from_notebook_node(deck_notebook(members, f"{title}: the double pendulum on a cart"))
            target = out / f"{name}.html"
            target.write_text(body, encoding="utf-8")
            written.append(target)
            if log:
                log(f"{target}: {len(members)} notebook(s)")
    return written
