"""The instructor's guide (notebooks/INSTRUCTORS.md): four 2-hour sessions whose minutes add up."""
import re
from pathlib import Path

from pendulum.course import exercises

GUIDE = Path(__file__).resolve().parents[2] / "notebooks" / "INSTRUCTORS.md"


def _sessions():
    text = GUIDE.read_text()
    return {m[1]: m[2] for m in re.finditer(r"^## Session (\d+)[^\n]*\n(.*?)(?=^## |\Z)", text, re.M | re.S)}


def test_four_sessions_of_exactly_two_hours():
    sessions = _sessions()
    assert sorted(sessions) == ["1", "2", "3", "4"]
    for number, body in sessions.items():
        minutes = [int(m) for m in re.findall(r"^\| (\d+) \|", body, re.M)]
        # A session is 120 minutes of class: the plan promises no slack it does not have.
        assert sum(minutes) == 120, (number, minutes)
        assert "*When late:*" in body, number


def test_every_in_class_notebook_is_planned_and_every_exercise_named_exists():
    sessions = _sessions()
    planned = {nb for body in sessions.values() for nb in re.findall(r"^\| \d+ \| (\d\d) \|", body, re.M)}
    assert planned == {"00", "01", "02", "03", "04", "05", "06", "08"}   # 07 is homework
    text = GUIDE.read_text()
    named = set(re.findall(r"\b(\d\d\.\d)\b", text))
    assert named and named <= set(exercises.ids()), named - set(exercises.ids())
