"""What Sphinx, MyST-NB and sphinx-book-theme do not do for the book (see :mod:`pendulum.course.book.conf`).

* :func:`read_notebook`, the notebook reader (``nb_custom_formats``): makes
  the stored outputs display without a network, collapses the solutions and
  leaves out what is said to Jupyter's users only (:func:`for_the_book`).
  The file itself is left as it is, so "download" gives the notebook.
* MathJax 2 is copied into ``_static/mathjax`` from ``jupyter-server-mathjax``
  (Sphinx only links ``mathjax_path``), and loaded on every page: the sidebar
  shows notebook titles with math on pages that have none of their own.
* The browser title (``<title>``) gets plain text for the math in a heading
  (Sphinx would show its TeX source, ``\\(n\\)``).
"""
from __future__ import annotations

import html
import re
import shutil
import unicodedata
from pathlib import Path

import nbformat

__all__ = ["WIDGET_NOTE", "offline_outputs", "for_the_book", "read_notebook", "tex_to_text", "setup"]

WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
WIDGET_NOTE = (
    '<div class="pendulum-widget-note">Interactive sliders: they need a running Python kernel. The static '
    "figure above this cell shows the explorer at its start values; open this notebook in Jupyter, or "
    "launch it on Binder (the rocket button at the top of the page), to move them.</div>")

# matplotlib's to_jshtml links Font Awesome from a CDN for its buttons' icons;
# static/pendulum.css draws them with text symbols instead.
_FONT_AWESOME_LINK = re.compile(r"<link\b[^>]*font-awesome[^>]*>", re.I)


def offline_outputs(nb):
    """Make ``nb``'s outputs display without a network (in place); returns ``nb``.

    A widget's output becomes :data:`WIDGET_NOTE` (a widget cannot work
    without a kernel, and its renderer would come from a CDN), the saved widget
    state is dropped, and the animations' icon-font link is removed. Cells
    holding a solution (an instructor copy's answer cells) are tagged
    ``hide-input``, which MyST-NB renders collapsed.
    """
    from pendulum.course.lint import BEGIN_SOLUTION

    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        tags = cell.get("metadata", {}).get("tags", [])
        if BEGIN_SOLUTION in cell.source and "hide-input" not in tags:
            cell.metadata["tags"] = [*tags, "hide-input"]
        for output in cell.get("outputs", []):
            data = output.get("data")
            if not data:
                continue
            if WIDGET_MIME in data:
                output["data"] = {"text/html": WIDGET_NOTE, "text/plain": "interactive widget"}
            elif "text/html" in data:
                text = data["text/html"]
                data["text/html"] = _FONT_AWESOME_LINK.sub("", "".join(text) if isinstance(text, list) else text)
    return nb


# A notebook's note to readers in Jupyter, one italic paragraph ("*Run the cells (or trust the notebook) to see the
# figures.*", "*Figures appear once the cells have run (Run All), or in a trusted notebook.*"): on the book's
# pages every output is there already.
_JUPYTER_NOTE = re.compile(r"\A\*(?!\*)(?=[^*]*\b(?:run all|run the cells|trust(?:ed)?)\b)[^*]*\*\Z", re.I)
# "NN · Title" is the series' heading; a dash in place of the dot is the same heading.
_NUMBER_SEPARATOR = re.compile(r"^(#\s+\d\d)\s+[\u2014\u2013-]\s+", re.M)


def for_the_book(nb):
    """Make ``nb``'s Markdown read as a page of the book (in place); returns ``nb``.

    The paragraphs that speak to a reader in Jupyter (an italic paragraph about
    running the cells or trusting the notebook) are left out, and a heading
    ``NN — Title`` is written ``NN · Title``, as every notebook of the series is named.
    """
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        paragraphs = re.split(r"(\n[ \t]*\n)", cell.source)
        kept = [p for p in paragraphs[::2] if not _JUPYTER_NOTE.match(p.strip())]
        if len(kept) < len(paragraphs[::2]):
            cell.source = "\n\n".join(p.strip("\n") for p in kept)
        cell.source = _NUMBER_SEPARATOR.sub("\\1 \u00b7 ", cell.source)
    return nb


def read_notebook(text):
    """MyST-NB's reader for ``.ipynb`` files: :func:`nbformat.reads`, then :func:`offline_outputs`
    and :func:`for_the_book`."""
    return for_the_book(offline_outputs(nbformat.reads(text, as_version=4)))


_MATH_SPAN = re.compile(r'<span class="math[^"]*">\\\((.*?)\\\)</span>', re.S)


def tex_to_text(tex):
    r"""Inline TeX as plain text for a browser title: ``\gamma_2`` -> ``γ2``, ``n`` -> ``n``.

    Greek letters become their Unicode characters; other commands, braces and
    sub/superscript marks are dropped (a title is a label, not a formula).
    """
    def greek(match):
        name = match.group(1)
        try:
            return unicodedata.lookup(f"GREEK {'CAPITAL' if name[0].isupper() else 'SMALL'} LETTER {name.upper()}")
        except KeyError:
            return ""

    text = re.sub(r"\\([A-Za-z]+)", greek, tex)
    return " ".join(re.sub(r"[{}_^\\]", "", text).split())


def _plain_title(app, pagename, templatename, context, doctree):
    title = context.get("title")
    if title and "math" in title:
        context["title"] = _MATH_SPAN.sub(lambda m: html.escape(tex_to_text(html.unescape(m.group(1)))), title)


def _copy_mathjax(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    import jupyter_server_mathjax

    static = Path(jupyter_server_mathjax.__file__).parent / "static"
    target = Path(app.outdir) / "_static" / "mathjax"
    if not (target / "MathJax.js").exists():  # 12 MB: copied once into an output folder
        shutil.copytree(static, target, dirs_exist_ok=True)


def setup(app):
    app.set_html_assets_policy("always")
    app.connect("html-page-context", _plain_title)
    app.connect("build-finished", _copy_mathjax)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
