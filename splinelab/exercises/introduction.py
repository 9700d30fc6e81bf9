"""Checks for the exercises of lesson 00, *What is a spline?*

The polygon's length comes from the core, :func:`splinelab.arc_length` of a
:class:`splinelab.PiecewiseLinear`. The other two exercises define their own rule, which
the core does not share: ``_classify_join`` compares two end velocities to an absolute
``1e-9`` (:func:`splinelab.continuity` is relative to the curves' size) and
``_moved_fraction`` counts samples moved by more than ``1e-9``. Those two helpers are
the one implementation that grades; the lecturer's
``splinelab_course.references.introduction`` holds the student-style solutions that
``ex.solution`` shows, not a second reference. ``_rng`` only seeds the test inputs.
"""

from __future__ import annotations

import numpy as np

from ..geometry import arc_length
from ..linear import PiecewiseLinear
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "00_introduction"

__all__ = ["check_polyline_length", "check_classify_join", "check_moved_fraction"]


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


# -- the length of a polygon (a global property) -------------------------------------------


def check_polyline_length(student):
    """Check ``polyline_length(points)``: the total length of the polygon through ``points``."""
    rng = _rng(0)
    fixed = [
        np.array([[0.0, 0.0], [3.0, 4.0]]),
        np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]),
        np.array([[1.0, 1.0], [1.0, 1.0], [4.0, 5.0]]),
    ]
    notes = ["one segment", "three sides of a square", "two coincident points"]
    randoms = [rng.normal(size=(int(rng.integers(2, 8)), 2)) * 3 for _ in range(5)]
    cases = [
        Case((p,), arc_length(PiecewiseLinear(p)), n) for p, n in zip(fixed, notes, strict=True)
    ]
    cases += [Case((p,), arc_length(PiecewiseLinear(p))) for p in randoms]
    points = lambda p: np.asarray(p, float)  # noqa: E731
    mistakes = [
        Mistake(
            lambda p: float((np.diff(points(p), axis=0) ** 2).sum()),
            "you added up squared distances: a segment's length is the square root of "
            "its dx² + dy², taken before adding.",
            "np.linalg.norm(np.diff(points, axis=0), axis=1) is the length of every segment.",
        ),
        Mistake(
            lambda p: float(np.abs(np.diff(points(p), axis=0)).sum()),
            "you added |dx| + |dy| (the length along a street grid); a segment's length is "
            "the straight one, the square root of dx² + dy².",
        ),
        Mistake(
            lambda p: (
                arc_length(PiecewiseLinear(p))
                - float(np.linalg.norm(points(p)[-1] - points(p)[-2]))
            ),
            "you left out the last segment: n points make n - 1 segments, all of them count.",
        ),
        Mistake(
            lambda p: float(np.linalg.norm(points(p), axis=1).sum()),
            "you added the distances of the points from the origin; the length adds the "
            "distances between consecutive points.",
        ),
        Mistake(
            lambda p: arc_length(PiecewiseLinear(np.vstack([points(p), points(p)[:1]]))),
            "you closed the polygon back to the first point; the curve is open.",
        ),
        Mistake(
            lambda p: np.linalg.norm(np.diff(points(p), axis=0), axis=1),
            "you returned the length of every segment; add them up into one number.",
        ),
        Mistake(
            lambda p: float(np.linalg.norm(points(p)[-1] - points(p)[0])),
            "that is the straight distance from the first to the last point, not the "
            "length along the polygon.",
        ),
    ]
    return run_check(
        "polyline_length",
        student,
        cases,
        mistakes,
        signature="polyline_length(points)",
        idea="walk from point to point and add up how far each step goes.",
        formula="the length is Σ |P_{i+1} - P_i| over consecutive points: "
        "np.linalg.norm(np.diff(points, axis=0), axis=1).sum().",
    )


# -- continuity of a join ------------------------------------------------------------------


def _classify_join(left, right, tol=1e-9):
    left, right = np.asarray(left, float), np.asarray(right, float)
    if np.allclose(left, right, rtol=0, atol=tol):
        return "C1"
    a, b = np.linalg.norm(left), np.linalg.norm(right)
    if a > tol and b > tol and np.allclose(left / a, right / b, rtol=0, atol=tol):
        return "G1"
    return "C0"


def check_classify_join(student):
    """Check ``classify_join(left, right)`` → ``"C1"``, ``"G1"`` or ``"C0"``.

    ``left`` and ``right`` are the derivative vectors of two pieces where they meet (the
    points already coincide, so the join is at least C^0).
    """
    rng = _rng(1)
    fixed = [
        ([1.0, 2.0], [1.0, 2.0], "equal tangents"),
        ([1.0, 2.0], [2.0, 4.0], "same direction, twice as fast"),
        ([1.0, 2.0], [-1.0, -2.0], "opposite directions: a cusp"),
        ([1.0, 0.0], [0.0, 1.0], "a corner"),
        ([0.0, 0.0], [0.0, 0.0], "both pieces stop at the join"),
    ]
    fixed += [
        (np.array([0.1, 0.2]) * 3, [0.3, 0.6], "equal up to rounding: 0.1·3 = 0.30000000000000004"),
        (np.array([0.1, 0.7]) * 3, [0.6, 4.2], "same direction up to rounding"),
    ]
    cases = [Case((np.array(a), np.array(b)), _classify_join(a, b), n) for a, b, n in fixed]
    for _ in range(6):
        a = rng.normal(size=2)
        b = [a, a * rng.uniform(0.2, 3.0), rng.normal(size=2)][int(rng.integers(3))]
        cases.append(Case((a, np.array(b)), _classify_join(a, b)))

    def parallel_either_way(a, b):
        a, b = np.asarray(a, float), np.asarray(b, float)
        if np.allclose(a, b):
            return "C1"
        cross = a[0] * b[1] - a[1] * b[0]
        return "G1" if abs(cross) < 1e-9 and np.linalg.norm(a) > 0 else "C0"

    def exact(a, b):  # == instead of a tolerance
        a, b = np.asarray(a, float), np.asarray(b, float)
        if np.array_equal(a, b):
            return "C1"
        na, nb = np.linalg.norm(a), np.linalg.norm(b)
        return "G1" if na > 0 and nb > 0 and np.array_equal(a / na, b / nb) else "C0"

    names = ("C1", "G1", "C0")
    mistakes = [
        Mistake(
            exact,
            "exact == fails on rounding noise (0.1·3 is 0.30000000000000004, not 0.3): "
            "compare floating-point vectors with a tolerance.",
            "np.allclose(left, right) for C1; np.allclose(left / |left|, right / |right|) for G1.",
        ),
        Mistake(
            parallel_either_way,
            "parallel is not enough for G1: the tangents must point the same way. Opposite "
            "directions make a cusp, where the curve turns back.",
        ),
        Mistake(
            lambda a, b: "C1" if np.allclose(a, b) else "C0",
            "G1 only asks for the same direction; the lengths may differ. Compare the unit "
            "vectors a / |a| and b / |b|.",
        ),
        Mistake(
            lambda a, b: "G1" if _classify_join(a, b) in ("C1", "G1") else "C0",
            "equal derivative vectors are C1 (which implies G1): return the stronger name.",
        ),
        Mistake(
            None,
            'return the names exactly as "C1", "G1" or "C0" (capital letter, no ^ or space).',
            when=lambda answer, a, b: isinstance(answer, str) and answer not in names,
        ),
    ]
    return run_check(
        "classify_join",
        student,
        cases,
        mistakes,
        signature="classify_join(left, right)",
        idea="first ask whether the two vectors are equal; if not, whether they at least "
        "point the same way.",
        formula='return "C1" if the vectors are equal, "G1" if only their directions agree, '
        'else "C0". A zero vector has no direction.',
    )


# -- local vs global control ---------------------------------------------------------------


def _moved_fraction(before, after, tol=1e-9):
    distance = np.linalg.norm(np.asarray(after, float) - np.asarray(before, float), axis=1)
    return float(np.mean(distance > tol))


def check_moved_fraction(student):
    """Check ``moved_fraction(before, after)``: the share of curve samples that moved.

    ``before`` and ``after`` are the same ``m`` samples of a curve, shape ``(m, 2)``, before
    and after one control point was dragged. Count a sample as moved when it is more than
    ``1e-9`` away from where it was (rounding noise is not a move).
    """
    rng = _rng(2)
    cases = []
    for moved, note in [(0, "nothing moved"), (25, "a quarter moved"), (100, "all moved")]:
        before = rng.normal(size=(100, 2))
        after = before.copy()
        after[:moved] += rng.normal(size=(moved, 2))
        cases.append(Case((before, after), _moved_fraction(before, after), note))
    before = rng.normal(size=(50, 2))
    after = before + 1e-13 * rng.normal(size=(50, 2))  # rounding noise only
    after[10:20] += 0.5
    cases.append(Case((before, after), _moved_fraction(before, after), "noise of 1e-13"))
    before = rng.normal(size=(40, 2))
    after = before.copy()
    after[:10, 0] += 1.0
    cases.append(Case((before, after), _moved_fraction(before, after), "moved along x only"))
    before = rng.normal(size=(40, 2))
    after = before.copy()
    after[5:17, 1] -= 0.5
    cases.append(Case((before, after), _moved_fraction(before, after), "moved along y only"))
    before = rng.normal(size=(48, 2))
    after = before + 1e-13 * rng.normal(size=(48, 2))
    angles = rng.uniform(0, 2 * np.pi, 16)
    steps = np.logspace(-8.5, -5, 16)[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
    after[::3] += steps
    cases.append(Case((before, after), _moved_fraction(before, after), "tiny moves, 3e-9 to 1e-5"))
    for _ in range(3):
        m = int(rng.integers(10, 60))
        before = rng.normal(size=(m, 2))
        after = before.copy()
        chosen = rng.random(m) < 0.4
        after[chosen] += rng.normal(size=(int(chosen.sum()), 2))
        cases.append(Case((before, after), _moved_fraction(before, after)))
    mistakes = [
        Mistake(
            lambda b, a: 1.0 - _moved_fraction(b, a),
            "you returned the share that stayed put; return the share that moved.",
        ),
        Mistake(
            lambda b, a: float(np.sum(np.linalg.norm(np.subtract(a, b), axis=1) > 1e-9)),
            "you returned how many samples moved; divide by the number of samples.",
        ),
        Mistake(
            lambda b, a: float(np.mean(np.any(np.asarray(a) != np.asarray(b), axis=1))),
            "exact comparison counts rounding noise as movement: compare the distance with "
            "a small tolerance such as 1e-9.",
        ),
        Mistake(
            lambda b, a: 100 * _moved_fraction(b, a),
            "you returned a percentage; return the fraction, between 0 and 1.",
        ),
        Mistake(
            lambda b, a: float(np.mean(np.linalg.norm(np.subtract(a, b), axis=1))),
            "you returned how far the samples moved on average; count the samples that "
            "moved at all instead.",
        ),
        Mistake(
            lambda b, a: float(np.mean(np.abs(np.subtract(a, b))[:, 0] > 1e-9)),
            "you looked at x only: a sample that moves along y has moved too. Measure the "
            "distance between the whole points.",
        ),
        Mistake(
            lambda b, a: float(np.mean(np.sum(np.subtract(a, b) ** 2, axis=1) > 1e-9)),
            "you compared the squared distance with 1e-9, which lets moves of up to 3e-5 "
            "pass as noise: compare the distance itself with 1e-9.",
        ),
        Mistake(
            None,
            "your tolerance is too large: a move of 1e-7 is still a move; only what is "
            "below 1e-9 is rounding noise.",
            when=lambda answer, b, a: (
                any(
                    np.isclose(answer, np.mean(np.linalg.norm(np.subtract(a, b), axis=1) > tol))
                    for tol in (1e-8, 1e-7, 1e-6, 1e-5)
                )
                and not np.isclose(answer, _moved_fraction(b, a))
            ),
        ),
        Mistake(
            lambda b, a: float(np.mean(np.abs(np.subtract(a, b)) > 1e-9)),
            "you counted coordinates, not samples: a sample moved when its distance "
            "|after_i - before_i| (both coordinates together) exceeds 1e-9.",
        ),
    ]
    return run_check(
        "moved_fraction",
        student,
        cases,
        mistakes,
        signature="moved_fraction(before, after)",
        idea="decide for every sample whether it moved (further than rounding noise), then "
        "ask what share of the samples did.",
        formula="measure each sample's distance |after_i - before_i| and return the fraction "
        "of samples where it exceeds 1e-9.",
    )
