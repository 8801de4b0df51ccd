"""The instructor's guide (notebooks/INSTRUCTORS.md): four 2-hour sessions with slack, the points it prints
are the ones nbgrader gets, and each exercise planned in class comes before its reveal."""
import re
from pathlib import Path

from pendulum.course import exercises, grading

GUIDE = Path(__file__).resolve().parents[2] / "notebooks" / "INSTRUCTORS.md"
SLACK = 10  # minutes a session keeps free at least (issue 28)


def _sessions():
    text = GUIDE.read_text()
    return {m[1]: m[2] for m in re.finditer(r"^## Session (\d+)[^\n]*\n(.*?)(?=^## |\Z)", text, re.M | re.S)}


def test_four_sessions_of_two_hours_with_slack():
    sessions = _sessions()
    assert sorted(sessions) == ["1", "2", "3", "4"]
    for number, body in sessions.items():
        minutes = [int(m) for m in re.findall(r"^\| (\d+) \|", body, re.M)]
        (slack,) = [int(m) for m in re.findall(r"^\*Slack:\* (\d+) min", body, re.M)]
        # A session is 120 minutes of class, of which the plan uses at most 110.
        assert sum(minutes) + slack == 120 and slack >= SLACK, (number, minutes, slack)
        assert "*When late:*" in body, number


def test_every_in_class_notebook_is_planned_and_every_exercise_named_exists():
    sessions = _sessions()
    planned = {nb for body in sessions.values() for nb in re.findall(r"^\| \d+ \| (\d\d) \|", body, re.M)}
    assert planned == {"00", "01", "02", "03", "04", "05", "06", "08"}   # 07 is homework
    text = GUIDE.read_text()
    named = set(re.findall(r"\b(\d\d\.\d)\b", text))
    assert named and named <= set(exercises.ids()), named - set(exercises.ids())


def test_the_level_and_the_prerequisites_are_stated():
    text = GUIDE.read_text()
    assert "**third-year**" in text
    prerequisites = text.split("## Prerequisites")[1].split("\n## ")[0]
    for idea in ("Boundary value problems", "Transfer-function zeros", "Lie brackets", "Chow's theorem"):
        assert f"**{idea}**" in prerequisites, idea


def test_the_points_table_is_the_one_nbgrader_gets():
    grading_section = GUIDE.read_text().split("## Grading")[1].split("\n## ")[0]
    printed = {m[1]: int(m[2]) for m in re.finditer(r"\| (\d\d\.\d) \| (\d+) ", grading_section)}
    assert printed == grading.EFFORT
    assert len(set(printed.values())) >= 3  # weighted by effort, not one point each
    # Every exercise of the bank has its points stated (a new exercise: add it to grading.EFFORT and the guide).
    assert set(exercises.ids()) <= set(grading.EFFORT), set(exercises.ids()) - set(grading.EFFORT)
    for name in grading.SESSIONS:
        assert f"`{name}`" in grading_section, name


def test_06_2_is_asked_in_class_before_the_eigenvalues_are_shown():
    session4 = _sessions()["4"]
    rows = re.findall(r"^\| \d+ \| 06 \| ([^|]*)\| ([^|]*)\|", session4, re.M)
    first = next(k for k, (_, asked) in enumerate(rows) if "06.2" in asked)
    shown = next(k for k, (section, _) in enumerate(rows) if "spectrum" in section or "linearisation" in section)
    assert first < shown, rows
