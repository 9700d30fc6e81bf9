"""Questions that check understanding, not code: a choice or a number, answered on the spot.

``quiz(key)`` shows one question of the lessons' bank (``questions.py``). It needs no kernel
once the cell has run, and nothing from the network:

- a **choice** is a list of folded options; opening one tells you whether it is right and
  why. It is plain HTML (``<details>``), so it works in the stored notebook, in the
  slideshow, in the offline HTML edition and on GitHub, with or without JavaScript;
- a **number** gets an input box and a *Check* button built by a few lines of inline
  JavaScript (run where the output is trusted: after the cell has run in JupyterLab, in the
  slideshow and in the offline HTML edition). A wrong number that is a known mistake gets
  its hint. Where no script runs, a folded "Answer" is there instead.

The answers are in the package on purpose (a student who reads the source has still read
about the question); they are not in the lesson's cell, which shows only the key.
"""

from __future__ import annotations

from ._kinds import Choice, Number
from .questions import QUESTIONS

__all__ = ["Choice", "Number", "quiz"]


def quiz(key: str):
    """The question ``key`` of the lessons' bank, displayed as a quiz (see the module doc)."""
    if not isinstance(key, str):
        raise TypeError(f"key must be a question's name (a string), got {type(key).__name__}")
    try:
        return QUESTIONS[key]
    except KeyError:
        lesson = key.split(".", 1)[0]
        known = ", ".join(k for k in QUESTIONS if k.startswith(lesson + ".")) or "none"
        raise ValueError(
            f"no question named {key!r}; questions of lesson {lesson}: {known}"
        ) from None
