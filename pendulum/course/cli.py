"""The course's command line: ``python -m pendulum.course COMMAND`` (student, instructor, assignments, answer-key,
slides, site, lint, grading-metadata).

The book (the static site) is built by :mod:`pendulum.course.book`; this module's command line runs it too.

Commands (``python -m pendulum.course --help``)::

    python -m pendulum.course student      # notebooks/ -> build/student/: the student copy, outputs cleared
                                           # (``handout`` too; ``--execute``: run it, keep the outputs)
    python -m pendulum.course instructor   # notebooks/ -> build/instructor/: each answer cell ends in its solution
    python -m pendulum.course assignments  # notebooks/ -> build/nbgrader/source/session1 ...: nbgrader's assignments
    python -m pendulum.course answer-key   # notebooks/ -> build/answer-key/index.html: the lecturer's answer key
    python -m pendulum.course slides       # notebooks/ -> build/slides/session1.html ...: reveal.js decks, offline
    python -m pendulum.course site         # notebooks/ -> build/site/index.html: the book (Sphinx)
    python -m pendulum.course lint         # the exercise cells follow CONTRIBUTING.md's convention
    python -m pendulum.course grading-metadata notebooks   # nbgrader's metadata into the exercise cells
    python -m pendulum.course portability  # the series under floating-point variants (pendulum.course.portability)

The series is every ``NN-name.ipynb`` in the source folder, in the order of
the names. The copies are made by :mod:`pendulum.course.copies`, the lint by
:mod:`pendulum.course.lint`.
"""
from __future__ import annotations

import argparse
import sys

from pendulum.course import portability
from pendulum.course.answer_key import DEFAULT_ANSWER_KEY, build_answer_key
from pendulum.course.assignments import DEFAULT_ASSIGNMENTS, make_assignments
from pendulum.course.book import DEFAULT_SITE, build_site
from pendulum.course.copies import (DEFAULT_HANDOUT, DEFAULT_INSTRUCTOR, DEFAULT_STUDENT, make_instructor,
                                    make_student, write_grading_metadata)
from pendulum.course.lint import lint
from pendulum.course.series import DEFAULT_SOURCE, SERIES_GLOB, CourseError, series
from pendulum.course.slides import DEFAULT_SLIDES, build_slides

__all__ = ["main"]


def main(argv=None):
    """``python -m pendulum.course {student,handout,instructor,assignments,site,lint,grading-metadata}``; returns the exit
    status."""
    parser = argparse.ArgumentParser(prog="python -m pendulum.course",
                                     description="Build the course from the notebook series.")
    sub = parser.add_subparsers(dest="command", required=True)
    for command, out, text in (
            ("student", DEFAULT_STUDENT, "the student copy: the committed notebooks, no solutions, the code "
                                         "cells' outputs cleared (with --execute: run, outputs kept, to read)"),
            ("handout", DEFAULT_HANDOUT, "the same as 'student' (its old name)"),
            ("instructor", DEFAULT_INSTRUCTOR, "the instructor copy: each answer cell ends in its solution "
                                               "(between nbgrader's markers)")):
        p = sub.add_parser(command, help=text)
        p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
        p.add_argument("--out", default=str(out), help="output folder (default: %(default)s)")
        p.add_argument("--execute", action="store_true",
                       help="run each notebook of the copy in a fresh kernel and keep its outputs (default: the "
                            "student copy's outputs cleared, the instructor copy's stored ones kept)")
        p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("assignments", help="one nbgrader assignment per session of the guide (session1 ... "
                                           "session4, project): the instructor copy of its notebooks")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_ASSIGNMENTS), help="nbgrader's source folder (default: %(default)s)")
    p.add_argument("--only", nargs="+", metavar="NAME", help="write only these assignments (e.g. session1)")
    p = sub.add_parser("answer-key", help="the lecturer's answer key: every exercise's question, expected value "
                                          "and worked solution, one HTML page that prints well")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_ANSWER_KEY), help="output folder (default: %(default)s)")
    p = sub.add_parser("slides", help="one reveal.js deck per session (offline: reveal.js and MathJax copied beside)")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_SLIDES), help="output folder (default: %(default)s)")
    p = sub.add_parser("site", help="build the book (Sphinx, MyST-NB) from the executed series")
    p.add_argument("--source", default=str(DEFAULT_SOURCE), help="folder of the series (default: %(default)s)")
    p.add_argument("--out", default=str(DEFAULT_SITE), help="output folder (default: %(default)s)")
    p.add_argument("--execute", action="store_true", help="execute the notebooks before rendering")
    p.add_argument("--timeout", type=float, default=600, help="seconds per cell (default: %(default)s)")
    p = sub.add_parser("lint", help="check the exercise cells against CONTRIBUTING.md's convention")
    p.add_argument("notebooks", nargs="*", help=f"notebooks (default: {DEFAULT_SOURCE}/{SERIES_GLOB})")
    p.add_argument("--instructor", action="store_true",
                   help="the notebooks are an instructor copy: solutions in the answer cells, checks say 'correct'")
    p.add_argument("--no-outputs", action="store_true", help="do not look at the stored check outputs")
    p = sub.add_parser("grading-metadata",
                       help="write nbgrader's metadata into the exercise cells (answer: solution cell, check: "
                            "autograded test), in place; nothing else changes")
    p.add_argument("notebooks", nargs="+", help=f"notebooks, or folders of {SERIES_GLOB} notebooks")
    p = sub.add_parser("portability", help="strict nbval (and the tests marked portable) under floating-point "
                                           "variants that stand in for other computers, one at a time")
    p.add_argument("paths", nargs="*", help=f"notebooks or folders (default: {DEFAULT_SOURCE}/{SERIES_GLOB} and tests/)")
    p.add_argument("--variant", action="append", choices=[*portability.VARIANTS, *portability.GROUPS],
                   help="a variant or group (repeatable; default: every variant in turn)")
    args = parser.parse_args(argv)
    try:
        if args.command in ("student", "handout", "instructor"):
            make = make_instructor if args.command == "instructor" else make_student
            make(args.source, args.out, execute=args.execute, timeout=args.timeout)
        elif args.command == "answer-key":
            print(f"open {build_answer_key(args.source, args.out).resolve().as_uri()}")
        elif args.command == "slides":
            for deck in build_slides(args.source, args.out):
                print(f"open {deck.resolve().as_uri()}")
        elif args.command == "assignments":
            make_assignments(args.source, args.out, only=args.only)
        elif args.command == "grading-metadata":
            write_grading_metadata(args.notebooks)
        elif args.command == "portability":
            return portability.main(args.paths, args.variant)
        elif args.command == "site":
            index = build_site(args.source, args.out, execute=args.execute, timeout=args.timeout)
            print(f"open {index.resolve().as_uri()}")
        else:
            paths = args.notebooks or series(DEFAULT_SOURCE)
            # Every registered exercise must be in its notebook when the whole series is linted.
            report = lint(paths, require_outputs=not args.no_outputs, instructor=args.instructor,
                          complete=not args.notebooks)
            for problem in report.problems:
                print(problem)
            print(f"{len(report.exercises)} exercise(s) in {len(paths)} notebook(s), "
                  f"{len(report.problems)} problem(s)")
            return 1 if report.problems else 0
    except (ValueError, ImportError, CourseError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

