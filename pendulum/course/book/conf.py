"""Sphinx configuration of the book (``sphinx-build -c pendulum/course/book SRC OUT``; ``pendulum.course.book`` stages SRC).

Standard Sphinx + MyST-NB + sphinx-book-theme settings; what these cannot do
is in :mod:`pendulum.course.book.extension`.
"""
from pendulum.course.book import BINDER_URL, BRANCH, REPOSITORY_URL

project = "pendulum"
author = "the pendulum authors"
copyright = "the pendulum authors (MIT); the paper's text and figures are its authors'"
html_title = "The double pendulum on a cart"

extensions = ["myst_nb", "pendulum.course.book.extension"]
exclude_patterns = ["**.ipynb_checkpoints"]
myst_enable_extensions = ["dollarmath", "amsmath"]
# Anchors for headings down to ###, so that links such as GLOSSARY.md#mechanics resolve.
myst_heading_anchors = 3
# MyST would mark each page "no MathJax here" and re-enable it by class in a MathJax 3/4 configuration, which
# the MathJax 2 used here (below) does not read. MathJax 2 looks only for \( \) and \[ \], outside code.
myst_update_mathjax = False
# Notebook headings skip levels (an H1, then H3 subsections) on purpose; that is not a fault of a page.
suppress_warnings = ["myst.header"]

# The notebooks are committed executed: render their stored outputs, never run them here.
nb_execution_mode = "off"
# Tables and formulas in the outputs (pendulum.viz.tables prints Markdown with $...$ math) are parsed as
# the pages are: MyST with dollarmath, not CommonMark, which has neither tables nor math.
nb_render_markdown_format = "myst"
# Read each notebook through the extension's offline pass (widget outputs to notes, no CDN links).
nb_custom_formats = {".ipynb": "pendulum.course.book.extension.read_notebook"}
# No ipywidgets manager from a CDN: a widget needs a kernel; its output is a note (see the extension).
nb_ipywidgets_js = {}
# Only solution cells are collapsed (the extension tags them hide-input).
nb_code_prompt_show = "Show the solution"
nb_code_prompt_hide = "Hide the solution"

html_theme = "sphinx_book_theme"
html_static_path = ["static"]
html_css_files = ["pendulum.css"]
# The download button then offers the notebook itself (NAME.ipynb, not NAME.ipynb.txt).
html_sourcelink_suffix = ""
html_theme_options = {
    "repository_url": REPOSITORY_URL,
    "repository_branch": BRANCH,
    "path_to_docs": "notebooks",
    "use_repository_button": True,
    "use_download_button": True,
    "launch_buttons": {"binderhub_url": BINDER_URL, "notebook_interface": "jupyterlab"},
    "home_page_in_toc": True,
}

# The theme's colour mode; pydata-sphinx-theme logs a console error when none is given. Light also prints well.
html_context = {"default_mode": "light"}

# MathJax 2.7 from the jupyter-server-mathjax package (its combined configuration, HTML-CSS output), copied
# into _static/mathjax by the extension so that the pages typeset offline. That package ships only the
# STIX-Web fonts; MathJax's default TeX fonts would fail on some glyphs or be requested and 404, so say so.
# (static/pendulum.css keeps MathJax's hidden MathML copy from asking for the TeX fonts too.)
mathjax_path = "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"
mathjax2_config = {
    "tex2jax": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]], "processEscapes": True},
    "HTML-CSS": {"availableFonts": [], "preferredFont": None, "webFont": "STIX-Web", "imageFont": None,
                 # MathJax's placeholder font is url('about:blank'), which Chromium refuses from a file://
                 # page with a console error; a local() name fails the same way without any request.
                 "styles": {"@font-face": {"font-family": "MathJax_Blank", "src": "local('MathJax_Blank')"}}},
    "messageStyle": "none",
}
