"""pendulum.viz.tables: a "|" must neither end a table cell nor turn into a norm inside math."""
import re

import pytest

from pendulum.viz.tables import markdown_table


def _cells(table):
    """The cells of each line, split at the pipes Markdown reads as separators (not at an escaped \\|)."""
    return [re.split(r"(?<!\\)\|", line)[1:-1] for line in table.splitlines()]


def test_absolute_value_in_math_is_a_pair_of_single_bars():
    text = markdown_table([r"peak $|F_k|$ [N]"], [[r"max $|E - E(0)|$"]])
    # MathJax draws "\|" as a double bar (a norm); \lvert ... \rvert is an absolute value in any renderer.
    assert r"\|" not in text
    assert r"$\lvert F_k\rvert$" in text and r"$\lvert E - E(0)\rvert$" in text
    # Every line still has exactly one cell: no bar inside math is left to split it.
    assert all(len(cells) == 1 for cells in _cells(text))


def test_bars_outside_math_are_escaped_and_norms_stay_norms():
    text = markdown_table(["a", "b"], [["x|y", r"$\|v\| + |w|$"], [r"\$5 | $|a|$", "$|a$"]])
    rows = _cells(text)
    assert rows[2] == [r" x\|y ", r" $\Vert v\Vert + \lvert w\rvert$ "]
    # An escaped dollar is not math; an unpaired bar is a plain \vert.
    assert rows[3] == [r" \$5 \| $\lvert a\rvert$ ", r" $\vert a$ "]


@pytest.mark.parametrize("cell", [r"$|x|$", r"$$|x|$$", r"$\frac{|a|}{|b|}$"])
def test_no_space_before_the_closing_dollar(cell):
    # Markdown's math needs the closing $ right after a non-space character.
    out = _cells(markdown_table(["c"], [[cell]]))[2][0].strip()
    assert not re.search(r"\s\$", out) and "|" not in out
