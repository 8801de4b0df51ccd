"""The series as a book: Sphinx with MyST-NB and ``sphinx-book-theme``.

Used by ``python -m pendulum.course site``. The Sphinx configuration is
:mod:`pendulum.course.book.conf` (a plain ``conf.py``); what the tooling cannot do
itself is in :mod:`pendulum.course.book.extension`. This module only stages a source
folder and runs Sphinx on it:

* the series' notebooks, copied as they are (so that a page's "download"
  button gives the notebook itself), or executed first with ``execute=True``;
  Sphinx never executes them (``nb_execution_mode = "off"``);
* ``index.md``: the title, and per notebook its heading and a summary taken
  from its first paragraph (:func:`summary`);
* ``errata.md``: the table of :data:`pendulum.symbolic.paper.ERRATA`;
* the instructor's guide and the glossary, ``INSTRUCTORS.md`` and
  ``GLOSSARY.md``, where they exist (in the source folder, else in
  ``notebooks/``).

The repository's address is set once, :data:`REPOSITORY`; the book's
"launch on Binder" and repository buttons and the README's Binder badge use it
(a test holds the README to it).
"""
from __future__ import annotations

import dataclasses
import re
import shutil
import tempfile
import time
from pathlib import Path

from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, CourseError, execute_notebook, read_notebook, series

__all__ = ["REPOSITORY", "BRANCH", "REPOSITORY_URL", "BINDER_URL", "DEFAULT_SITE", "EXTRA_PAGES",
           "first_heading", "summary", "index_markdown", "errata_page", "build_site"]

#: ``owner/name`` on GitHub. ``OWNER`` is a placeholder until the series is published.
REPOSITORY = "OWNER/pendulum"
#: The branch that Binder and the repository button open.
BRANCH = "main"
REPOSITORY_URL = f"https://github.com/{REPOSITORY}"
BINDER_URL = "https://mybinder.org"

DEFAULT_SITE = Path("build/site")

#: Markdown pages of the course, picked up when present: file name -> page name in the book. The names are
#: kept, so that the notebooks' links (``[partial velocity](GLOSSARY.md#mechanics)``) work in the book too.
EXTRA_PAGES = {"INSTRUCTORS.md": "INSTRUCTORS", "GLOSSARY.md": "GLOSSARY"}

_CONF_DIR = Path(__file__).parent

_HEADING = re.compile(r"^\s{0,3}#{1,6}\s+(.+?)\s*#*\s*$", re.M)


def _heading_match(nb):
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            match = _HEADING.search(cell.source)
            if match:
                return cell, match
    return None, None


def first_heading(nb):
    """The text of the first markdown heading of ``nb`` as plain text (markup removed), or ``None``."""
    _, match = _heading_match(nb)
    if match is None:
        return None
    text = match.group(1)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>|\*\*|__|`", "", text)
    text = re.sub(r"(?<![\w$\\])[*_](?=\S)(.+?)(?<=\S)[*_](?![\w$])", r"\1", text)
    return " ".join(text.split())


def _sentences(paragraph):
    """Split Markdown prose into sentences, never inside ``$...$`` math, a code span or a quotation.

    A sentence ends at ``.``, ``!`` or ``?`` followed by a space and a capital
    letter, so abbreviations before a number or a lower-case word ("eq. 1",
    "e.g. the") do not end one.
    """
    text = " ".join(paragraph.split())
    out, start, math, code, quote = [], 0, False, False, False
    for i, ch in enumerate(text):
        if ch == "`" and not math:
            code = not code
        elif ch == "$" and not code and (i == 0 or text[i - 1] != "\\"):
            math = not math
        elif ch == '"' and not (math or code):
            quote = not quote
        elif (ch in ".!?" and not (math or code or quote)
              and re.match(r" [A-Z*_(]", text[i + 1:i + 3])):
            out.append(text[start:i + 1])
            start = i + 2
    out.append(text[start:])
    return [s for s in out if s.strip()]


def summary(nb, limit=320):
    """A notebook's summary for the index: the first sentences of its first prose paragraph, as Markdown.

    The paragraph is the first one after the first heading that is prose (not
    a list, table, code, display math or HTML). Only sentences that end (in
    ``.``, ``!`` or ``?``) are kept: one that ends in ``:`` or runs on into a
    display formula introduces something the summary leaves out. If none is
    left, the next prose paragraph is used. Whole sentences
    are taken while they fit in ``limit`` characters (at least one), so the
    summary is never cut inside a formula.

    Returns
    -------
    str
        Markdown (inline math as ``$...$``), or ``""``.
    """
    cell, match = _heading_match(nb)
    if cell is None:
        return ""
    for para in re.split(r"\n\s*\n", cell.source[match.end():]):
        para = para.strip()
        if not para or para.startswith(("#", "|", "```", "$$", "<", "*", "-", ">")) or re.match(r"\d+\.", para):
            continue
        kept = [s for s in _sentences(para) if re.search(r"[.!?][\"')\u201d]*$", s.rstrip())]
        if not kept:
            continue
        text = kept[0]
        for sentence in kept[1:]:
            if len(text) + 1 + len(sentence) > limit:
                break
            text += " " + sentence
        return text
    return ""


def _heading_markdown(nb, fallback):
    _, match = _heading_match(nb)
    return match.group(1) if match else fallback


def index_markdown(notebooks, extra_pages=()):
    """The book's front page (MyST Markdown): title, one entry per notebook, the tables of contents.

    Parameters
    ----------
    notebooks : sequence of (str, NotebookNode)
        Page name (the notebook's file stem) and notebook, in order.
    extra_pages : sequence of str
        Page names of the course pages (instructor's guide, glossary, errata).

    Returns
    -------
    str
    """
    entries = []
    for name, nb in notebooks:
        text = summary(nb)
        entries.append(f"- **[{_heading_markdown(nb, name)}]({name}.ipynb)**" + (f"\\\n  {text}" if text else ""))
    # Two toctrees: the sidebar shows the notebooks and the course pages under their captions.
    toc_notebooks = "\n".join(name for name, _ in notebooks)
    toc_course = "\n".join(extra_pages)
    return f"""# The double pendulum on a cart: Gibbs-Appell equations and LQR

A numbered series of notebooks following Ekman, Martins, Hess and Spinola, *Modeling of a double
pendulum on a cart using the Gibbs-Appell method and implementing LQR control*. Each page is one
notebook with its stored outputs (figures, animations, checks); each names the paper's section it covers.
The buttons at the top of a page download the notebook or launch it on Binder, where the sliders work.

{chr(10).join(entries)}

These pages need no network: figures and animations are embedded and MathJax is a local copy. Sliders
need a running kernel; on these pages the static figure above each slider shows it at its start values.

```{{toctree}}
:hidden:
:caption: The notebooks

{toc_notebooks}
```

```{{toctree}}
:hidden:
:caption: The course

{toc_course}
```
"""


def errata_page(pages=()):
    """The errata page (MyST Markdown): the table of :data:`pendulum.symbolic.paper.ERRATA`.

    Parameters
    ----------
    pages : collection of str
        Page names of the book's notebooks; a row's notebook is linked where it is one.
    """
    from pendulum.symbolic.paper import ERRATA
    from pendulum.viz.tables import errata_markdown

    def linked(text):
        return re.sub(r"\b\d\d-[\w-]+", lambda m: f"[{m[0]}]({m[0]}.ipynb)" if m[0] in pages else m[0], text)

    rows = [dataclasses.replace(row, shown_in=linked(row.shown_in)) for row in ERRATA]
    return ("# Errata\n\nWhere the paper's printed equations disagree with the model derived in the notebooks. "
            "Each row is demonstrated in the notebook named, by a cell that fails if the erratum were not real; "
            "the table is `pendulum.symbolic.paper.ERRATA`.\n\n"
            # In a container so that static/pendulum.css can fit its five wide columns to the page.
            "```{container} pendulum-errata\n" + errata_markdown(rows) + "\n```\n")


def _extra_page_sources(source):
    """``{page name: path}`` of the course pages present, in :data:`EXTRA_PAGES` order; a page is looked
    for in ``source`` first, then in ``notebooks/`` (an executed copy of the series holds only notebooks)."""
    found = {}
    for filename, page in EXTRA_PAGES.items():
        for folder in (Path(source), DEFAULT_SOURCE):
            if (folder / filename).is_file():
                found[page] = folder / filename
                break
    return found


def build_site(source=DEFAULT_SOURCE, out=DEFAULT_SITE, *, execute=False, timeout=600, kernel_name=None,
               log=print):
    """Build the book: ``out/index.html`` and one page per notebook, the course pages, search.

    Parameters
    ----------
    source : path-like
        Folder of the series. Its notebooks are rendered with their stored
        outputs (they are committed executed) unless ``execute``.
    out : path-like
        Folder to write (created if needed; pages there are replaced).
    execute : bool
        Execute each notebook (in memory, in ``source``) before rendering.
    timeout : float
        Seconds one cell may take when executing.
    kernel_name : str, optional
    log : callable or None
        Receives progress lines and Sphinx's warnings.

    Returns
    -------
    Path
        ``out/index.html``.

    Raises
    ------
    ValueError
        If ``source`` holds no notebook of the series.
    CourseError
        If a notebook fails to execute, or Sphinx fails.
    """
    import nbformat
    from sphinx.cmd.build import build_main

    from pendulum.course.book.extension import for_the_book

    paths = series(source)
    if not paths:
        raise ValueError(f"no {SERIES_GLOB} notebooks in {str(source)!r}")
    out = Path(out).resolve()
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="pendulum-book-") as tmp:
        src = Path(tmp) / "src"
        src.mkdir()
        notebooks = []
        for path in paths:
            nb = read_notebook(path)
            if execute:
                execute_notebook(nb, path.parent, timeout=timeout, kernel_name=kernel_name)
                nbformat.write(nb, str(src / path.name))
            else:
                shutil.copy2(path, src / path.name)
            # The index names each notebook as its page does.
            notebooks.append((path.stem, for_the_book(nb)))
        extra = _extra_page_sources(source)
        for page, path in extra.items():
            shutil.copy2(path, src / f"{page}.md")
        (src / "errata.md").write_text(errata_page([name for name, _ in notebooks]), encoding="utf-8")
        (src / "index.md").write_text(index_markdown(notebooks, [*extra, "errata"]), encoding="utf-8")
        warnings = Path(tmp) / "warnings.txt"
        argv = ["-b", "html", "-q", "-E", "-c", str(_CONF_DIR), "-d", str(Path(tmp) / "doctrees"),
                "-w", str(warnings), str(src), str(out)]
        status = build_main(argv)
        text = warnings.read_text(encoding="utf-8").strip() if warnings.exists() else ""
        if log and text:
            log(text)
        if status != 0:
            raise CourseError(f"sphinx-build failed (status {status}):\n{text}")
    index = out / "index.html"
    if log:
        log(f"{index}: {len(paths)} notebook(s), {len(extra) + 2} other page(s), "
            f"{time.perf_counter() - start:.1f} s")
    return index
