"""Tables for the notebooks as Markdown text (no pandas): rows of strings, LaTeX allowed in cells."""
from __future__ import annotations

import re

__all__ = ["markdown_table", "vector_latex", "aligned_latex", "errata_markdown", "equations_markdown"]


_MATH = re.compile(r"(\$\$.+?\$\$|(?<!\\)\$.+?(?<!\\)\$)")


def _macro(name, following):
    """``name`` set before ``following``: a space only where a letter would run into the macro's name."""
    return name + (" " if following[:1].isalpha() else "")


def _math_bars(math):
    """``|`` inside LaTeX as ``\\lvert``/``\\rvert`` pairs and ``\\|`` as ``\\Vert``: no pipe left to end the
    cell, and none escaped as ``\\|``, which MathJax draws as a double bar (a norm) in JupyterLab."""
    pieces = math.split(r"\|")
    math = pieces[0] + "".join(_macro(r"\Vert", p) + p for p in pieces[1:])
    pieces = math.split("|")
    paired = len(pieces) % 2 == 1  # an even number of bars
    out = pieces[0]
    for n, piece in enumerate(pieces[1:]):
        name = (r"\lvert" if n % 2 == 0 else r"\rvert") if paired else r"\vert"
        out += _macro(name, piece) + piece
    return out


def _cell(value):
    text = str(value).replace("\n", " ")
    # A bare "|" would end the cell: outside math escape it, inside math spell it in LaTeX.
    parts = _MATH.split(text)
    return "".join(_math_bars(p) if n % 2 else p.replace("|", r"\|") for n, p in enumerate(parts))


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
    if not parts:
        return "0"
    text = parts[0]
    for part in parts[1:]:
        text += " - " + part[1:].lstrip() if part.startswith("-") else " + " + part
    return text


def aligned_latex(lhs, expr, per_line=4):
    """LaTeX for ``lhs = expr`` with the sum broken after every ``per_line`` terms.

    For expressions too wide for one line of a notebook (the forcing of the
    equations of motion): an ``aligned`` block, the terms in SymPy's printing order.

    Parameters
    ----------
    lhs : str
        LaTeX of the left-hand side.
    expr : Expr
    per_line : int, optional

    Returns
    -------
    str
        Without surrounding ``$``.
    """
    import sympy as sm
    import sympy.physics.mechanics as me

    if per_line < 1:
        raise ValueError(f"per_line must be at least 1, got {per_line}")
    terms = sm.sympify(expr).as_ordered_terms()
    pieces = []
    for n, term in enumerate(terms):
        if n and term.could_extract_minus_sign():
            pieces.append("- " + me.vlatex(-term))
        else:
            pieces.append(("+ " if n else "") + me.vlatex(term))
    lines = [" ".join(pieces[i:i + per_line]) for i in range(0, len(pieces), per_line)]
    return rf"\begin{{aligned}} {lhs} = {{}}& " + r" \\ &".join(lines) + r" \end{aligned}"


def errata_markdown(errata):
    """The errata as a Markdown table (equation, as printed, as derived, consequence, shown in).

    The mathematics is the rows' LaTeX (``printed_tex``, ``derived_tex``,
    ``consequence_tex``), falling back to the plain text where a row has none.

    Parameters
    ----------
    errata : sequence of pendulum.symbolic.paper.Erratum

    Returns
    -------
    str
    """
    return markdown_table(
        ["eq.", "as printed", "as derived", "consequence", "shown in"],
        [[r.equation, r.printed_tex or r.printed, r.derived_tex or r.derived, r.consequence_tex or r.consequence,
          r.shown_in] for r in errata])


def _latex(value, frame, simplify=True):
    import sympy as sm
    import sympy.physics.mechanics as me

    # expand is enough for these polynomials in sin and cos (trigsimp costs seconds here)
    how = sm.expand if simplify else (lambda e: e)
    if isinstance(value, me.Vector):
        return vector_latex(value, frame, simplify=how)
    return me.vlatex(how(value))


def equations_markdown(equations, derived, frame, agrees):
    """Printed against derived, one row per equation: eq. | quantity | as printed | as derived | agree?

    Parameters
    ----------
    equations : sequence of pendulum.symbolic.paper.Equation
    derived : callable
        ``derived(quantity)`` -> the package's value (:func:`pendulum.symbolic.paper.derived`).
    frame : ReferenceFrame
        Frame whose unit vectors are printed as i, j, k.
    agrees : callable
        ``agrees(printed, derived_value)`` -> bool (:func:`pendulum.symbolic.paper.agrees`).

    Returns
    -------
    str
        Markdown; the last column says "yes" or "no" and names the errata rows.
    """
    rows = []
    for eq in equations:
        value = derived(eq.quantity)
        ok = agrees(eq.printed, value)
        verdict = "yes" if ok else "**no**: " + ", ".join(f"`{k}`" for k in eq.errata)
        # The print is shown as typed; only the derivation is tidied up.
        rows.append([eq.label, f"${eq.latex}$", f"${_latex(eq.printed, frame, simplify=False)}$",
                     f"${_latex(value, frame)}$", verdict])
    return markdown_table(["eq.", "quantity", "as printed", "as derived", "agree?"], rows)
