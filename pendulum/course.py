"""The notebook series as a course: the handout copy, the static site, the exercise lint.

Three commands (``python -m pendulum.course --help``)::

    python -m pendulum.course handout   # notebooks/ -> build/handout/: solutions removed, executed
    python -m pendulum.course site      # notebooks/ -> build/site/index.html + one page per notebook
    python -m pendulum.course lint      # the exercise cells follow CONTRIBUTING.md's convention

The series is every ``NN-name.ipynb`` in the source folder, in the order of
the names.

*Handout.* Cells tagged ``solution`` are removed and the copy is executed
in a fresh kernel (so its check cells say "no answer yet"); it must run top to
bottom, like the solutions copy, and it passes nbval the same way.

*Site.* The notebooks are rendered with nbconvert's ``lab`` HTML template,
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

*Lint.* :func:`lint` checks the exercise cells of notebooks against the
convention (question, ``answer`` stub, hidden ``solution``, check cell) and,
for the solutions copy, that every stored check output says "correct".
"""
from __future__ import annotations

import argparse
import copy
import html
import re
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["SERIES_GLOB", "CourseError", "series", "strip_solutions", "execute_notebook", "make_handout",
           "first_heading", "build_site", "ExerciseCells", "LintReport", "exercise_cells", "lint",
           "new_exercise", "referenced_ids", "main"]

#: The notebooks of the series, in a source folder.
SERIES_GLOB = "[0-9][0-9]-*.ipynb"

#: Where the commands write by default (relative to the working directory).
DEFAULT_SOURCE = Path("notebooks")
DEFAULT_HANDOUT = Path("build/handout")
DEFAULT_SITE = Path("build/site")

_WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
_WIDGET_NOTE = (
    '<div class="pendulum-widget-note">Interactive widget: the sliders need a running Python kernel. '
    "Open this notebook in Jupyter (or on Binder) to use them; the static figure next to this cell "
    "shows the explorer at its default settings.</div>")


class CourseError(RuntimeError):
    """A notebook of the series could not be read, executed or rendered."""


def series(source=DEFAULT_SOURCE):
    """The notebooks of the series in ``source``, sorted by name.

    Parameters
    ----------
    source : path-like
        A folder holding ``NN-name.ipynb`` files.

    Returns
    -------
    list of Path

    Raises
    ------
    ValueError
        If ``source`` is not a folder.
    """
    source = Path(source)
    if not source.is_dir():
        raise ValueError(f"source must be a folder holding {SERIES_GLOB} notebooks, got {str(source)!r}")
    return sorted(source.glob(SERIES_GLOB))


def _tags(cell):
    return cell.get("metadata", {}).get("tags", []) or []


def _read(path):
    import nbformat

    try:
        return nbformat.read(str(path), as_version=4)
    except Exception as exc:
        raise CourseError(f"{path}: not a readable notebook ({exc})") from None


def strip_solutions(nb):
    """A copy of ``nb`` without its cells tagged ``solution``.

    Returns
    -------
    (NotebookNode, int)
        The copy and how many cells were removed.
    """
    out = copy.deepcopy(nb)
    kept = [cell for cell in out.cells if "solution" not in _tags(cell)]
    removed = len(out.cells) - len(kept)
    out.cells = kept
    return out, removed


def execute_notebook(nb, cwd, *, timeout=600, kernel_name=None):
    """Execute ``nb`` in place in a fresh kernel started in folder ``cwd``.

    Parameters
    ----------
    nb : NotebookNode
    cwd : path-like
        The kernel's working directory (the notebook's own folder, so that
        relative paths mean what they mean when the notebook is opened).
    timeout : float
        Seconds one cell may take.
    kernel_name : str, optional
        Default: the notebook's kernelspec, else ``python3``.

    Returns
    -------
    NotebookNode
        ``nb``, executed.

    Raises
    ------
    CourseError
        If a cell raises or times out (the message names the cell).
    """
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError

    name = kernel_name or nb.metadata.get("kernelspec", {}).get("name") or "python3"
    client = NotebookClient(nb, timeout=timeout, kernel_name=name,
                            resources={"metadata": {"path": str(cwd)}})
    try:
        client.execute()
    except (CellExecutionError, CellTimeoutError) as exc:
        raise CourseError(str(exc)) from None
    except Exception as exc:  # no such kernel, the kernel died, ...: say which, no traceback
        raise CourseError(f"the kernel {name!r} failed: {type(exc).__name__}: {exc}") from None
    return nb


def _copy_support_files(source, out):
    """Copy what the notebooks may read next to themselves (data, images,
    sanitize.cfg), leaving out notebooks and hidden or cache folders."""
    for item in Path(source).iterdir():
        if item.name.startswith(".") or item.name == "__pycache__" or item.suffix == ".ipynb":
            continue
        target = Path(out) / item.name
        if item.is_dir():
            shutil.copytree(item, target, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns(".*", "__pycache__"))
        else:
            shutil.copy2(item, target)


def make_handout(source=DEFAULT_SOURCE, out=DEFAULT_HANDOUT, *, execute=True, timeout=600,
                 kernel_name=None, log=print):
    """Write the solutions-off copy of the series.

    Parameters
    ----------
    source : path-like
        Folder of the series (the solutions copy).
    out : path-like
        Folder to write; created if needed. Files of the same name are replaced.
    execute : bool
        Execute each handout notebook (in ``out``) after removing its solutions.
    timeout : float
        Seconds one cell may take.
    kernel_name : str, optional
    log : callable
        Receives one progress line per notebook (``None`` for silence).

    Returns
    -------
    list of Path
        The handout notebooks written.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a handout notebook fails to execute.
    """
    import nbformat

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _copy_support_files(source, out)
    # Write every stripped notebook before executing any: a notebook may look at
    # its siblings (02 checks that the notebooks its errata rows name exist).
    handouts = []
    for path in paths:
        nb, removed = strip_solutions(_read(path))
        target = out / path.name
        nbformat.write(nb, str(target))
        handouts.append((path, target, nb, removed))
    written = []
    for path, target, nb, removed in handouts:
        start = time.perf_counter()
        if execute:
            try:
                execute_notebook(nb, out, timeout=timeout, kernel_name=kernel_name)
            except CourseError as exc:
                raise CourseError(f"{path.name}: the handout copy does not run without its solutions:\n{exc}") from None
            nbformat.write(nb, str(target))
        written.append(target)
        if log:
            log(f"{target}: {removed} solution cell(s) removed"
                + (f", executed in {time.perf_counter() - start:.1f} s" if execute else ""))
    return written


# --------------------------------------------------------------------------- site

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


# --------------------------------------------------------------------------- exercise lint

_CHECK_CALL = re.compile(r"""\bcheck\(\s*(['"])(?P<id>\d\d\.\d+)\1\s*,\s*(?P<var>[A-Za-z_]\w*)\s*\)""")
_ASSIGN = re.compile(r"^(answer_\d\d_\d+)\s*=", re.M)
_STUB = re.compile(r"^(answer_\d\d_\d+)\s*=\s*(None|\.\.\.)\s*(#.*)?$", re.M)
_NBVAL_MARKS = ("NBVAL_IGNORE_OUTPUT", "NBVAL_SKIP", "NBVAL_RAISES_EXCEPTION", "NBVAL_CHECK_OUTPUT")


@dataclass
class ExerciseCells:
    """Where one exercise's cells are in a notebook (cell indices)."""

    id: str
    notebook: str
    check: int
    answer: int | None = None
    solution: int | None = None
    output: str = ""


@dataclass
class LintReport:
    """What :func:`lint` found: the exercises and the problems (empty if all is well)."""

    exercises: list = field(default_factory=list)
    problems: list = field(default_factory=list)

    @property
    def ids(self):
        return [ex.id for ex in self.exercises]


def _stream_text(cell):
    parts = []
    for output in cell.get("outputs", []):
        if output.get("output_type") == "stream":
            parts.append(output.get("text", ""))
        elif "data" in output:
            parts.append(output["data"].get("text/plain", ""))
    return "".join(parts)


def exercise_cells(nb, name, *, require_outputs=True, handout=False):
    """The exercises of one notebook and the ways they break the cell convention.

    Parameters
    ----------
    nb : NotebookNode
    name : str
        The notebook's file name (its ``NN`` prefix must match the exercise ids).
    require_outputs : bool
        Also require every check cell's stored output to say ``[NN.K] correct``
        (``[NN.K] no answer yet`` for a handout).
    handout : bool
        ``nb`` is a handout copy: it must have no solution cells.

    Returns
    -------
    LintReport
    """
    from . import exercises as ex_mod

    report = LintReport()
    where = lambda i: f"{name} cell {i}"  # noqa: E731
    prefix = name[:2]
    tagged = {}
    for i, cell in enumerate(nb.cells):
        tags = _tags(cell)
        for tag in ("answer", "solution"):
            if tag in tags:
                names = _ASSIGN.findall(cell.source) if cell.cell_type == "code" else []
                if not names:
                    report.problems.append(f"{where(i)}: tagged {tag!r} but assigns no answer_NN_K variable")
                for var in names:
                    if (var, tag) in tagged:
                        report.problems.append(f"{where(i)}: a second {tag!r} cell for {var}")
                    tagged[(var, tag)] = i
    checked = set()
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        for match in _CHECK_CALL.finditer(cell.source):
            id_, var = match.group("id"), match.group("var")
            found = ExerciseCells(id=id_, notebook=name, check=i, output=_stream_text(cell))
            report.exercises.append(found)
            problems = report.problems
            if id_ in checked:
                problems.append(f"{where(i)}: exercise {id_} is checked twice")
            checked.add(id_)
            if id_ not in ex_mod.REGISTRY:
                problems.append(f"{where(i)}: exercise {id_} is not registered in pendulum/exercises.py")
            if id_[:2] != prefix:
                problems.append(f"{where(i)}: exercise {id_} belongs in notebook {id_[:2]}, not {name}")
            if var != ex_mod.answer_variable(id_):
                problems.append(f"{where(i)}: check({id_!r}, ...) must be given {ex_mod.answer_variable(id_)}, "
                                f"not {var}")
            first = cell.source.lstrip().splitlines()[0] if cell.source.strip() else ""
            if any(mark in first for mark in _NBVAL_MARKS):
                problems.append(f"{where(i)}: a check cell is a check: no {first.strip()}")
            if cell.source.rstrip().endswith(";"):
                problems.append(f"{where(i)}: no ';' after check(...): nbval runs cells with "
                                "store_history=False and shows the value anyway")
            found.answer = a = tagged.get((var, "answer"))
            found.solution = s = tagged.get((var, "solution"))
            if a is None:
                problems.append(f"{where(i)}: no cell tagged 'answer' assigns {var} (e.g. '{var} = None')")
            else:
                if not any(m.group(1) == var for m in _STUB.finditer(nb.cells[a].source)):
                    problems.append(f"{where(a)}: the answer stub must set {var} = None (or ...)")
                if a == 0 or nb.cells[a - 1].cell_type != "markdown":
                    problems.append(f"{where(a)}: the answer stub of {id_} must follow its markdown question")
                if a > i:
                    problems.append(f"{where(a)}: the answer stub of {id_} comes after its check cell")
            if handout:
                if s is not None:
                    problems.append(f"{where(s)}: a handout copy must not hold the solution of {id_}")
            elif s is None:
                problems.append(f"{where(i)}: no cell tagged 'solution' assigns {var}")
            else:
                hidden = nb.cells[s].get("metadata", {}).get("jupyter", {}).get("source_hidden")
                if hidden is not True:
                    problems.append(f"{where(s)}: the solution of {id_} needs metadata jupyter.source_hidden = true")
                if not ((a is None or a < s) and s < i):
                    problems.append(f"{where(s)}: the solution of {id_} must come between its answer stub "
                                    "and its check cell")
            want = f"[{id_}] no answer yet" if handout else f"[{id_}] correct"
            if require_outputs and want not in found.output:
                shown = " ".join(found.output.split())[:160] or "no output"
                problems.append(f"{where(i)}: the stored output of check({id_!r}) does not say "
                                f"'{want}' ({shown})")
    for (var, tag), i in tagged.items():
        id_ = var[len("answer_"):].replace("_", ".", 1)
        if id_ not in checked:
            report.problems.append(f"{where(i)}: {tag} cell for {var} but no check({id_!r}, {var}) cell")
    return report


def lint(paths, *, require_outputs=True, handout=False):
    """:func:`exercise_cells` over several notebooks; also no id twice in the series.

    Parameters
    ----------
    paths : iterable of path-like
    require_outputs, handout : bool
        As for :func:`exercise_cells`.

    Returns
    -------
    LintReport
    """
    total = LintReport()
    seen = {}
    for path in paths:
        path = Path(path)
        report = exercise_cells(_read(path), path.name, require_outputs=require_outputs, handout=handout)
        for ex in report.exercises:
            if ex.id in seen and seen[ex.id] != path.name:
                total.problems.append(f"{path.name}: exercise {ex.id} is also checked in {seen[ex.id]}")
            seen.setdefault(ex.id, path.name)
        total.exercises += report.exercises
        total.problems += report.problems
    return total


def new_exercise(id, question, solution, *, stub_comment="your answer"):
    """The four cells of an exercise, following the convention (for notebook builder scripts).

    Parameters
    ----------
    id : str
        A registered id ``"NN.K"``.
    question : str
        Markdown of the question cell.
    solution : str
        Code of the solution cell; it must assign ``answer_NN_K``.
    stub_comment : str
        Comment after ``answer_NN_K = None`` in the answer cell.

    Returns
    -------
    list of NotebookNode
        Question (markdown), answer stub (tagged ``answer``), solution (tagged
        ``solution``, source hidden) and check cell.

    Raises
    ------
    ValueError
        If ``id`` is not registered or ``solution`` does not assign the answer.
    """
    import nbformat

    from . import exercises as ex_mod

    if id not in ex_mod.REGISTRY:
        raise ValueError(f"id must be a registered exercise id ({', '.join(ex_mod.ids())}), got {id!r}")
    var = ex_mod.answer_variable(id)
    if var not in _ASSIGN.findall(solution):
        raise ValueError(f"solution must assign {var} (a line '{var} = ...')")
    v4 = nbformat.v4
    return [
        v4.new_markdown_cell(question),
        v4.new_code_cell(f"{var} = None  # {stub_comment}", metadata={"tags": ["answer"]}),
        v4.new_code_cell(solution, metadata={"tags": ["solution"], "jupyter": {"source_hidden": True}}),
        v4.new_code_cell(f'import pendulum.exercises\n\npendulum.exercises.check("{id}", {var})'),
    ]


def referenced_ids(nb):
    """Every exercise id a notebook's cells mention, found by plain text search
    (``check("NN.K"`` or ``answer_NN_K``): a cruder scan than :func:`exercise_cells`,
    so that an exercise the lint misses still shows up in the tests."""
    found = set()
    for cell in nb.cells:
        found.update(m.group(2) for m in re.finditer(r"""check\(\s*(['"])(\d\d\.\d+)\1""", cell.source))
        found.update(f"{a}.{b}" for a, b in re.findall(r"\banswer_(\d\d)_(\d+)\b", cell.source))
    return found


# --------------------------------------------------------------------------- command line

def main(argv=None):
    """``python -m pendulum.course {handout,site,lint}``; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m pendulum.course",
                                     description="Build the course from the notebook series.")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("handout", help="solutions-off copy: strip 'solution' cells, execute, write")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_HANDOUT), help="output folder (default: %(default)s)")
    p.add_argument("--no-execute", action="store_true", help="only strip the solutions")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("site", help="render the executed series to static HTML with an index page")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_SITE), help="output folder (default: %(default)s)")
    p.add_argument("--execute", action="store_true", help="execute the notebooks before rendering")
    p.add_argument("--mathjax", default="auto",
                   help="'auto' (default: local copy if jupyter-server-mathjax is installed, else cdn), "
                        "'local', 'cdn' (offline the formulas stay TeX), 'none', or a MathJax 2.7 URL")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("lint", help="check the exercise cells against CONTRIBUTING.md's convention")
    p.add_argument("notebooks", nargs="*", help=f"notebooks (default: {DEFAULT_SOURCE}/{SERIES_GLOB})")
    p.add_argument("--handout", action="store_true",
                   help="the notebooks are a handout copy: no solution cells, checks say 'no answer yet'")
    p.add_argument("--no-outputs", action="store_true", help="do not look at the stored check outputs")
    args = parser.parse_args(argv)
    try:
        if args.command == "handout":
            make_handout(args.source, args.out, execute=not args.no_execute, timeout=args.timeout)
        elif args.command == "site":
            index = build_site(args.source, args.out, execute=args.execute, mathjax=args.mathjax,
                               timeout=args.timeout)
            print(f"open {index.resolve().as_uri()}")
        else:
            paths = args.notebooks or series(DEFAULT_SOURCE)
            report = lint(paths, require_outputs=not args.no_outputs, handout=args.handout)
            for problem in report.problems:
                print(problem)
            print(f"{len(report.exercises)} exercise(s) in {len(paths)} notebook(s), "
                  f"{len(report.problems)} problem(s)")
            return 1 if report.problems else 0
    except (ValueError, CourseError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
