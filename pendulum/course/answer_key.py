"""The lecturer's answer key: every exercise with its question, expected value and worked solution, as HTML.

``python -m pendulum.course answer-key --out DIR`` writes ``DIR/index.html``: per session of the guide
(:data:`pendulum.course.grading.SESSIONS`), each exercise's question (the notebook's own markdown cell), its
points, the expected value (computed by the bank when the key is built, as the check computes it), the worked
solution in words and equations (:data:`pendulum.course.worked.WORKED`), the slips the check recognises and the
code solution. Equations are typeset by MathJax 2, a local copy (``DIR/mathjax/``, from
``jupyter-server-mathjax`` as the book's), so the page needs no network; its print style starts each notebook on
a new page and keeps an exercise on one.
"""
from __future__ import annotations

import html
import shutil
from pathlib import Path

from pendulum.course.grading import assignment_of, points
from pendulum.course.lint import exercise_cells
from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, read_notebook, series

__all__ = ["DEFAULT_ANSWER_KEY", "format_expected", "markdown_html", "answer_key_html", "build_answer_key"]

DEFAULT_ANSWER_KEY = Path("build/answer-key")

_STYLE = """
body { font-family: "DejaVu Serif", Georgia, serif; max-width: 50em; margin: 2em auto; padding: 0 1em;
       line-height: 1.45; color: #111; }
h1, h2, h3 { font-family: "DejaVu Sans", Helvetica, sans-serif; }
h2 { border-bottom: 2px solid #333; margin-top: 2.5em; }
section.exercise { border: 1px solid #bbb; border-radius: 4px; padding: 0.6em 1em; margin: 1.2em 0; }
.meta { color: #444; font-size: 0.9em; }
.expected { background: #eef5ee; padding: 0.3em 0.6em; }
pre { background: #f4f4f4; padding: 0.6em; overflow-x: auto; font-size: 0.85em; white-space: pre-wrap; }
/* MathJax's hidden MathML copy asks for TeX web fonts the local copy lacks (see the book's pendulum.css). */
.MJX_Assistive_MathML, .MJX_Assistive_MathML * { font-family: serif !important; }
table { border-collapse: collapse; } td, th { border: 1px solid #bbb; padding: 0.2em 0.5em; }
@media print {
  body { max-width: none; margin: 0; font-size: 10.5pt; }
  h2 { page-break-before: always; }
  section.exercise { page-break-inside: avoid; border-color: #888; }
  pre { white-space: pre-wrap; }
}
"""

_MATHJAX = ('<script type="text/x-mathjax-config">MathJax.Hub.Config({tex2jax: {inlineMath: [["\\\\(", "\\\\)"]], '
            'displayMath: [["\\\\[", "\\\\]"]], processEscapes: true}, "HTML-CSS": {availableFonts: [], '
            'preferredFont: null, webFont: "STIX-Web", imageFont: null, styles: {"@font-face": {"font-family": '
            '"MathJax_Blank", "src": "local(\'MathJax_Blank\')"}}}, messageStyle: "none"});</script>\n'
            '<script src="mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"></script>')


def _markdown():
    from markdown_it import MarkdownIt
    from mdit_py_plugins.dollarmath import dollarmath_plugin

    def math(content, options):
        tex = html.escape(content)
        return f"\\[{tex}\\]" if options.get("display_mode") else f"\\({tex}\\)"

    return MarkdownIt("commonmark").enable("table").use(dollarmath_plugin, renderer=math, double_inline=True)


def markdown_html(text):
    """Markdown with ``$...$`` / ``$$...$$`` math to HTML (math left for MathJax, as ``\\(...\\)`` / ``\\[...\\]``)."""
    return _markdown().render(text)


def format_expected(exercise, value):
    """The expected value of ``exercise`` as an HTML fragment: a number to 4 significant digits with its unit,
    an array, a choice, a SymPy expression (typeset) or a design's specification."""
    unit = f" {html.escape(exercise.unit)}" if exercise.unit and exercise.kind in ("number", "array") else ""
    if exercise.kind == "design":
        return html.escape(value.describe())
    if exercise.kind == "expression":
        import sympy as sm

        return f"\\({html.escape(sm.latex(value))}\\)"
    if exercise.kind in ("choice", "bool"):
        return f"<code>{html.escape(repr(value))}</code>"
    if exercise.kind == "integer":
        return f"{int(value)}"
    if exercise.kind == "array":
        import numpy as np

        entries = ", ".join(f"{v:.4g}" for v in np.asarray(value).ravel())
        return f"[{entries}]{unit}" + (" (in any order)" if exercise.unordered else "")
    return f"{float(value):.4g}{unit}"


def _exercise_html(ex, question, worked):
    from pendulum.course import exercises

    try:
        expected = format_expected(ex, ex.solve())
    except Exception as exc:  # the key still prints; the exercise's own tests catch the bug
        expected = f"<em>could not be computed ({html.escape(type(exc).__name__)}: {html.escape(str(exc))})</em>"
    parts = [f'<section class="exercise" id="ex-{ex.id}">',
             f'<p class="meta">{points(ex.id)} point(s) &middot; assignment <code>{assignment_of(ex.notebook)}</code>'
             f" &middot; answer: {html.escape(ex.describe())}</p>",
             markdown_html(question),
             f'<p class="expected"><strong>Expected:</strong> {expected}</p>',
             "<h4>Worked solution</h4>", markdown_html(worked or ex.explanation or "(none written)")]
    if ex.explanation and worked:
        parts.append(f"<p><em>In short:</em> {html.escape(ex.explanation)}</p>")
    slips = [message for _, message in ex.mistakes]
    if slips:
        parts.append("<h4>Slips the check names</h4><ul>" + "".join(f"<li>{html.escape(m)}</li>" for m in slips)
                     + "</ul>")
    if ex.hint:
        parts.append(f"<p><strong>Hint the check gives:</strong> {html.escape(ex.hint)}</p>")
    parts.append("<h4>Code solution (the instructor copy's)</h4>"
                 f"<pre><code>{html.escape(ex.solution or '(none)')}</code></pre>")
    parts.append(f"<p class=\"meta\">In a notebook: <code>pendulum.course.exercises.solution({ex.id!r})</code>; "
                 f"the check: <code>{html.escape(exercises.answer_variable(ex.id))}</code>.</p></section>")
    return "\n".join(parts)


def answer_key_html(source=DEFAULT_SOURCE):
    """The answer key of the series in ``source`` as one HTML page (a str).

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    """
    from pendulum.course import exercises
    from pendulum.course.book import first_heading
    from pendulum.course.worked import WORKED

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    body, contents, session = [], [], None
    for path in paths:
        nb = read_notebook(path)
        found = exercise_cells(nb, path.name, require_outputs=False, grading=False).exercises
        if not found:
            continue
        if assignment_of(path.name) != session:
            session = assignment_of(path.name)
            body.append(f'<h2 id="{session}">Assignment <code>{session}</code></h2>')
            contents.append(f'<li><a href="#{session}">{session}</a></li>')
        body.append(f"<h3>{html.escape(first_heading(nb) or path.stem)}</h3>")
        for cell in found:
            question = nb.cells[cell.answer - 1].source if cell.answer else ""
            body.append(_exercise_html(exercises.REGISTRY[cell.id], question, WORKED.get(cell.id, "")))
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<title>Answer key: the double pendulum on a cart</title>"
            f"<style>{_STYLE}</style>\n{_MATHJAX}</head><body>\n"
            "<h1>Answer key</h1>\n<p>For the lecturer: every exercise of the series with its question, its points "
            "(by effort), the expected value as the check computes it, and a worked solution. Not for students: "
            "the notebooks ask each question before they answer it.</p>\n"
            f"<ul>{''.join(contents)}</ul>\n" + "\n".join(body) + "\n</body></html>\n")


def build_answer_key(source=DEFAULT_SOURCE, out=DEFAULT_ANSWER_KEY):
    """Write the answer key, ``out/index.html``, and MathJax beside it; returns the page's path.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    """
    import jupyter_server_mathjax

    page = answer_key_html(source)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    target = out / "mathjax"
    if not (target / "MathJax.js").exists():  # 12 MB, copied once
        shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", target, dirs_exist_ok=True)
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    return index
