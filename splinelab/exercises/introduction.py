"""Checks for the exercises of lesson 00, *What is a spline?*"""

from __future__ import annotations

import numpy as np

from ._checking import Case, Mistake, run_check

__all__ = ["check_polyline_length", "check_classify_join", "check_moved_fraction"]


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


# -- the length of a polygon (a global property) -------------------------------------------


def _polyline_length(points):
    return float(np.linalg.norm(np.diff(np.asarray(points, float), axis=0), axis=1).sum())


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
    cases = [Case((p,), _polyline_length(p), n) for p, n in zip(fixed, notes, strict=True)]
    cases += [Case((p,), _polyline_length(p)) for p in randoms]
    points = lambda p: np.asarray(p, float)  # noqa: E731
    mistakes = [
        Mistake(
            lambda p: float((np.diff(points(p), axis=0) ** 2).sum()),
            "you added up squared distances: take the square root of each segment's "
            "dx² + dy² before adding (np.linalg.norm(..., axis=1)).",
        ),
        Mistake(
            lambda p: _polyline_length(np.vstack([points(p), points(p)[:1]])),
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
        hint="the length is Σ |P_{i+1} - P_i| over consecutive points.",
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

    mistakes = [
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
            lambda a, b: _classify_join(a, b).replace("C", "C^").replace("G", "G^"),
            'return the names exactly as "C1", "G1" or "C0".',
        ),
    ]
    return run_check(
        "classify_join",
        student,
        cases,
        mistakes,
        signature="classify_join(left, right)",
        hint='return "C1" if the vectors are equal, "G1" if only their directions agree, '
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
    ]
    return run_check(
        "moved_fraction",
        student,
        cases,
        mistakes,
        signature="moved_fraction(before, after)",
        hint="measure each sample's distance |after_i - before_i| and return the fraction "
        "of samples where it exceeds 1e-9.",
    )
