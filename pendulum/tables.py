"""Tables for the notebooks as Markdown text (no pandas): rows of strings, LaTeX allowed in cells."""
from __future__ import annotations

__all__ = ["markdown_table", "vector_latex", "errata_markdown"]


def _cell(value):
    text = str(value).replace("\n", " ")
    # A bare "|" would end the cell; inside $...$ MathJax reads \vert the same way.
    return text.replace("|", r"\|")


def markdown_table(header, rows):
    """A Markdown table.

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequence
        One sequence per row, as many entries as ``header``; entries are
        turned into text with ``str``.

    Returns
    -------
    str
        Ready for ``IPython.display.Markdown``.

    Raises
    ------
    ValueError
        If a row does not have ``len(header)`` entries.
    """
    header = list(header)
    if not header:
        raise ValueError("header must name at least one column")
    lines = ["| " + " | ".join(_cell(h) for h in header) + " |",
             "|" + "|".join(" --- " for _ in header) + "|"]
    for n, row in enumerate(rows):
        row = list(row)
        if len(row) != len(header):
            raise ValueError(f"rows[{n}] has {len(row)} entries, the header has {len(header)}")
        lines.append("| " + " | ".join(_cell(c) for c in row) + " |")
    return "\n".join(lines)


def vector_latex(vector, frame, names=(r"\,\mathbf{i}", r"\,\mathbf{j}", r"\,\mathbf{k}"), simplify=None):
    """LaTeX for a ``sympy.physics.mechanics`` vector by its components in ``frame``.

    Parameters
    ----------
    vector : Vector
    frame : ReferenceFrame
    names : tuple of 3 str, optional
        LaTeX for the unit vectors (default the paper's i, j, k).
    simplify : callable, optional
        Applied to each component before printing (default ``sympy.trigsimp``).

    Returns
    -------
    str
        Without surrounding ``$``; ``"0"`` for the zero vector.
    """
    import sympy as sm
    import sympy.physics.mechanics as me

    simplify = sm.trigsimp if simplify is None else simplify
    parts = []
    for unit, name in zip((frame.x, frame.y, frame.z), names):
        c = simplify(vector.dot(unit))
        if c == 0:
            continue
        text = me.vlatex(c)
        if c == 1:
            text = ""
        elif isinstance(c, sm.Add):
            text = rf"\left({text}\right)"
        parts.append(text + name)
    return " + ".join(parts) if parts else "0"


def errata_markdown(errata):
    """The errata as a Markdown table (equation, as printed, as derived, consequence, shown in).

    Parameters
    ----------
    errata : sequence of pendulum.errata.Erratum

    Returns
    -------
    str
    """
    return markdown_table(
        ["eq.", "as printed", "as derived", "consequence", "shown in"],
        [[r.equation, r.printed, r.derived, r.consequence, r.shown_in] for r in errata])
