"""The executed series rendered as a static HTML site with an index page.

Used by ``python -m pendulum.course site``.

The notebooks are rendered with nbconvert's ``lab`` HTML template,
which embeds the CSS, the figures (base64 PNG) and the ``to_jshtml``
animations (plain inline JavaScript) in each page. What that template would
load from the network is changed as follows, so that a page shows all of its
content without one:

* require.js (cdnjs): left out; no output of the series needs it;
* the Jupyter widgets manager (jsdelivr): left out; a widget needs a running
  kernel anyway, so its output is replaced by a note pointing to the static
  figure next to it (``pendulum.widgets``' convention) and to Jupyter/Binder;
* mermaid.js (cdnjs, loaded only for mermaid diagrams): left out, there are none;
* Font Awesome (maxcdn), which matplotlib's ``to_jshtml`` links for its
  buttons' icons: the link is removed and the icons are drawn with text
  symbols (the animations play offline);
* MathJax 2.7: by default (``--mathjax auto``) copied into the site from the
  ``jupyter-server-mathjax`` package (12 MB, installed with the project's
  ``notebooks`` and ``test`` extras), so formulas are typeset offline too;
  without that package, nbconvert's CDN copy is linked, and offline the formulas
  stay as their readable TeX source (``$\\gamma_1$``). ``--mathjax local``
  insists on the copy, ``--mathjax cdn`` on the CDN, ``--mathjax none`` leaves
  MathJax out, and ``--mathjax URL`` uses another MathJax 2.7.

Solution cells are rendered inside a collapsed ``<details>`` element, and
every page has links to the previous and next notebook and to the index. A
page names its paper section by the notebook's first markdown heading.
"""
from __future__ import annotations

import copy
import html
import re
import shutil
import time
from pathlib import Path

from .series import (SERIES_GLOB, DEFAULT_SOURCE, CourseError, execute_notebook, read_notebook as _read,
                     series)

__all__ = ["DEFAULT_SITE", "first_heading", "build_site"]

DEFAULT_SITE = Path("build/site")

_WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
_WIDGET_NOTE = (
    '<div class="pendulum-widget-note">Interactive widget: the sliders need a running Python kernel. '
    "Open this notebook in Jupyter (or on Binder) to use them; the static figure next to this cell "
    "shows the explorer at its default settings.</div>")

_HEADING = re.compile(r"^\s{0,3}#{1,6}\s+(.+?)\s*#*\s*$", re.M)


def _plain_markdown(text):
    """Inline markdown to plain text (links, emphasis, code marks, HTML tags removed)."""
    text = " ".join(text.split())
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>", "", text)
    text = re.sub(r"(\*\*|__|`)", "", text)
    text = re.sub(r"(?<![\w$\\])[*_](?=\S)(.+?)(?<=\S)[*_](?![\w$])", r"\1", text)
    return " ".join(text.split())


def first_heading(nb):
    """The text of the first markdown heading of ``nb`` (plain text), or ``None``."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            match = _HEADING.search(cell.source)
            if match:
                return _plain_markdown(match.group(1))
    return None


def _summary(nb, limit=280):
    """The first paragraph after the first heading, as plain text (for the index)."""
    for cell in nb.cells:
        if cell.cell_type != "markdown" or not _HEADING.search(cell.source):
            continue
        after = cell.source[_HEADING.search(cell.source).end():]
        for para in re.split(r"\n\s*\n", after):
            para = para.strip()
            if para and not para.startswith(("#", "|", "```", "$$", "<")):
                text = _plain_markdown(para)
                if len(text) > limit:
                    text = text[:limit].rsplit(" ", 1)[0] + " ..."
                return text
        return ""
    return ""


def _unexecuted(nb):
    return any(cell.cell_type == "code" and cell.source.strip() and cell.get("execution_count") is None
               for cell in nb.cells)


# matplotlib's to_jshtml links Font Awesome from a CDN for its button icons;
# the site draws them with the text symbols of _CSS instead.
_FONT_AWESOME_LINK = re.compile(r"<link\b[^>]*font-awesome[^>]*>", re.I)


def _offline_outputs(nb):
    """Make the outputs display without a network: widget outputs -> a note (a
    widget cannot work without a kernel), the saved widget state (whose renderer
    would come from a CDN) dropped, the animations' icon-font link removed."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            data = output.get("data")
            if not data:
                continue
            if _WIDGET_MIME in data:
                output["data"] = {"text/html": _WIDGET_NOTE, "text/plain": "interactive widget"}
            elif "text/html" in data:
                text = data["text/html"]
                text = "".join(text) if isinstance(text, list) else text
                text = _FONT_AWESOME_LINK.sub("", text)
                # to_jshtml's frame has no alt text (nbconvert warns about it).
                data["text/html"] = re.sub(r'<img(?![^>]*\balt=)(?=[^>]*\bid="_anim_img)', '<img alt="animation"', text)
    return nb


_CSS = r"""
.pendulum-nav { display: flex; justify-content: space-between; gap: 1em; flex-wrap: wrap;
  font-family: var(--jp-ui-font-family, sans-serif); font-size: 0.95em; padding: 0.6em 0;
  border-bottom: 1px solid #ccc; margin-bottom: 0.8em; }
.pendulum-nav.bottom { border-bottom: 0; border-top: 1px solid #ccc; margin-top: 1.2em; }
.pendulum-nav a { text-decoration: none; }
.pendulum-nav .section { flex-basis: 100%; color: #555; }
details.pendulum-solution { border: 1px dashed #999; padding: 0.3em 0.6em; margin: 0.4em 0; }
details.pendulum-solution > summary { cursor: pointer; color: #555; }
.pendulum-widget-note { font-style: italic; color: #555; border-left: 3px solid #aaa; padding-left: 0.6em; }
/* the animation buttons' icons, without the Font Awesome font */
.animation .fa { font-style: normal; display: inline-block; min-width: 1.2em; }
.animation .fa-flip-horizontal { transform: scaleX(-1); }
.animation .fa-minus::before { content: "\2212"; }
.animation .fa-plus::before { content: "+"; }
.animation .fa-play::before { content: "\25B6\FE0E"; }
.animation .fa-pause::before { content: "\275A\275A"; }
.animation .fa-step-forward::before { content: "\25B6\FE0E|"; }
.animation .fa-step-backward::before { content: "|\25C0\FE0E"; }
.animation .fa-fast-forward::before { content: "\25B6\FE0E\25B6\FE0E|"; }
.animation .fa-fast-backward::before { content: "|\25C0\FE0E\25C0\FE0E"; }
"""

_TEMPLATE = r"""
{%- extends 'index.html.j2' -%}
{% from 'mathjax.html.j2' import mathjax %}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
{%- if resources.pendulum.mathjax_url -%}{{ resources.pendulum.mathjax_fonts }}{{ mathjax(resources.pendulum.mathjax_url) }}{%- endif -%}
{%- endblock html_head_js_mathjax -%}
{%- block extra_css -%}<style type="text/css">{{ resources.pendulum.css }}</style>{%- endblock extra_css -%}
{%- block body_header -%}
{{ super() }}
{{ resources.pendulum.nav_top }}
{%- endblock body_header -%}
{%- block body_footer -%}
{{ resources.pendulum.nav_bottom }}
{{ super() }}
{%- endblock body_footer -%}
{%- block any_cell scoped -%}
{%- if 'solution' in cell.metadata.get('tags', []) -%}
<details class="pendulum-solution"><summary>Solution (click to show)</summary>
{{ super() }}
</details>
{%- else -%}
{{ super() }}
{%- endif -%}
{%- endblock any_cell -%}
"""

_TEMPLATE_NAME = "pendulum_site.html.j2"


_LOCAL_MATHJAX = "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"
# jupyter-server-mathjax ships only the STIX-Web fonts; MathJax's default (TeX web
# fonts) then fails on some glyphs (a prime: "[Math Processing Error]"), so say so.
_STIX_FONTS = ('<script type="text/x-mathjax-config">MathJax.Hub.Config({"HTML-CSS": '
               '{availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null}});</script>')


def _mathjax_fonts(url):
    return _STIX_FONTS if url == _LOCAL_MATHJAX else ""


def _local_mathjax_source():
    """The MathJax 2.7 files shipped by ``jupyter-server-mathjax``, or None."""
    try:
        import jupyter_server_mathjax
    except ImportError:
        return None
    static = Path(jupyter_server_mathjax.__file__).parent / "static"
    return static if (static / "MathJax.js").exists() else None


def _mathjax_url(choice, out=None, log=None):
    """The MathJax URL for the pages; for ``local``/``auto`` copies MathJax into ``out``."""
    if choice in (None, "", "none"):
        return ""
    if choice in ("local", "auto"):
        static = _local_mathjax_source()
        if static is None:
            if choice == "local":
                raise CourseError("--mathjax local needs the jupyter-server-mathjax package "
                                  "(pip install jupyter-server-mathjax)")
            if log:
                log("note: jupyter-server-mathjax is not installed, linking MathJax from its CDN "
                    "(offline, formulas show as TeX)")
            choice = "cdn"
        else:
            target = Path(out) / "mathjax"
            if not (target / "MathJax.js").exists():
                shutil.copytree(static, target, dirs_exist_ok=True)
            return _LOCAL_MATHJAX
    if choice == "cdn":
        from nbconvert import HTMLExporter

        return HTMLExporter().mathjax_url
    return choice


def _nav(pages, k, where):
    esc = html.escape
    prev_link = (f'<a rel="prev" href="{esc(pages[k - 1]["file"])}">&larr; {esc(pages[k - 1]["title"])}</a>'
                 if k > 0 else "<span></span>")
    next_link = (f'<a rel="next" href="{esc(pages[k + 1]["file"])}">{esc(pages[k + 1]["title"])} &rarr;</a>'
                 if k + 1 < len(pages) else "<span></span>")
    section = (f'<span class="section">Paper section: {esc(pages[k]["title"])}</span>'
               if where == "top" else "")
    return (f'<nav class="pendulum-nav {where}" aria-label="course navigation">{prev_link}'
            f'<a rel="index" href="index.html">Contents</a>{next_link}{section}</nav>')


def _index_html(pages, mathjax_url):
    esc = html.escape
    items = "\n".join(
        f'<li><a href="{esc(p["file"])}">{esc(p["title"])}</a>'
        + (f'<p>{esc(p["summary"])}</p>' if p["summary"] else "") + "</li>"
        for p in pages)
    script = (_mathjax_fonts(mathjax_url) + "<script type=\"text/x-mathjax-config\">MathJax.Hub.Config({tex2jax: "
              "{inlineMath: [['$','$'], ['\\\\(','\\\\)']], processEscapes: true}});</script>\n"
              f'<script src="{esc(mathjax_url)}"></script>') if mathjax_url else ""
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8" />
<meta name="viewport" content="width=device-width, initial-scale=1.0">
<title>pendulum: the course</title>
{script}
<style type="text/css">
body {{ font-family: sans-serif; max-width: 52em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }}
ul.series {{ list-style: none; padding-left: 0; }} li {{ margin-bottom: 0.9em; }} li p {{ margin: 0.2em 0 0 0; color: #444; }}
.note {{ color: #555; font-size: 0.9em; border-top: 1px solid #ccc; padding-top: 0.6em; }}
</style>
</head>
<body>
<h1>The double pendulum on a cart: Gibbs-Appell equations and LQR</h1>
<p>A numbered series of notebooks following Ekman, Martins, Hess and Spinola, <em>Modeling of a double
pendulum on a cart using the Gibbs-Appell method and implementing LQR control</em>. Each page below is
one notebook, executed, with its figures and animations; each names the paper's section it covers.</p>
<ul class="series">
{items}
</ul>
<p class="note">These pages need no network: figures and animations are embedded. Formulas are typeset
by MathJax when it can be loaded; without it they show as TeX source. Sliders need a running kernel:
open the notebooks in Jupyter or on Binder to use them.</p>
</body>
</html>
"""


def build_site(source=DEFAULT_SOURCE, out=DEFAULT_SITE, *, execute=False, mathjax="auto", timeout=600,
               kernel_name=None, log=print):
    """Render the executed series to a static site: ``out/index.html`` and one page per notebook.

    Parameters
    ----------
    source : path-like
        Folder of the series. Its notebooks are rendered with their stored
        outputs (they are committed executed) unless ``execute``.
    out : path-like
        Folder to write (created if needed); earlier pages there are replaced.
    execute : bool
        Execute each notebook (in memory, in ``source``) before rendering.
    mathjax : str
        ``"auto"`` (default: a local copy from ``jupyter-server-mathjax`` if
        installed, else the CDN), ``"local"``, ``"cdn"`` (nbconvert's MathJax 2.7
        URL; offline, formulas stay TeX), ``"none"`` (no MathJax), or the URL of
        a MathJax 2.7 copy.
    timeout : float
        Seconds one cell may take when executing.
    kernel_name : str, optional
    log : callable or None

    Returns
    -------
    Path
        ``out/index.html``.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a notebook fails to execute or render.
    """
    import jinja2
    from nbconvert import HTMLExporter

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    for stale in [*out.glob("[0-9][0-9]-*.html"), out / "index.html"]:
        stale.unlink(missing_ok=True)
    mathjax_url = _mathjax_url(mathjax, out, log)

    notebooks, pages = [], []
    for path in paths:
        nb = _read(path)
        if execute:
            execute_notebook(nb, path.parent, timeout=timeout, kernel_name=kernel_name)
        elif _unexecuted(nb) and log:
            log(f"warning: {path.name} has code cells that were never executed "
                "(run it first, or pass --execute)")
        title = first_heading(nb) or path.stem
        notebooks.append(nb)
        pages.append({"file": path.stem + ".html", "title": title, "summary": _summary(nb),
                      "source": path})

    exporter = HTMLExporter(template_name="lab", embed_images=True,
                            extra_loaders=[jinja2.DictLoader({_TEMPLATE_NAME: _TEMPLATE})])
    exporter.template_file = _TEMPLATE_NAME
    for k, (nb, page) in enumerate(zip(notebooks, pages)):
        start = time.perf_counter()
        nb = _offline_outputs(copy.deepcopy(nb))
        nb.metadata["title"] = page["title"]
        resources = {"metadata": {"path": str(page["source"].parent), "name": page["source"].stem},
                     "pendulum": {"mathjax_url": mathjax_url, "mathjax_fonts": _mathjax_fonts(mathjax_url),
                                  "css": _CSS,
                                  "nav_top": _nav(pages, k, "top"), "nav_bottom": _nav(pages, k, "bottom")}}
        try:
            body, _ = exporter.from_notebook_node(nb, resources=resources)
        except Exception as exc:
            raise CourseError(f"{page['source'].name}: could not render ({type(exc).__name__}: {exc})") from None
        (out / page["file"]).write_text(body, encoding="utf-8")
        if log:
            log(f"{out / page['file']}: {page['title']} ({time.perf_counter() - start:.1f} s)")
    index = out / "index.html"
    index.write_text(_index_html(pages, mathjax_url), encoding="utf-8")
    if log:
        log(f"{index}: {len(pages)} page(s)")
    return index
