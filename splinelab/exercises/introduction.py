"""Checks for the exercises of lesson 00, *What is a spline?*

The inscribed polygon's length comes from the core, :func:`splinelab.arc_length` of a
:class:`splinelab.PiecewiseLinear` through the corners. ``_moved_pieces`` calls the core
(:func:`splinelab.catmull_rom`, before and after one point moved) and only adapts its
answer: the pieces that moved. ``_classify_join`` is the exercise's own rule, which the
core does not share: it compares two end velocities to an absolute ``1e-9``
(:func:`splinelab.continuity` is relative to the curves' size); it is the one
implementation that grades. The lecturer's ``splinelab_course.references.introduction``
holds the student-style solutions that ``ex.solution`` shows, not a second reference.
``_rng`` only seeds the test inputs.
"""

from __future__ import annotations

import numpy as np

from ..cardinal import catmull_rom
from ..geometry import arc_length
from ..linear import PiecewiseLinear
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "00_introduction"

__all__ = ["check_inscribed_length", "check_moved_pieces", "check_classify_join"]


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


# -- the length of an inscribed polygon (a global property, derived) ------------------------


def check_inscribed_length(student):
    """Check ``inscribed_length(radius, m)``: the length of the closed regular m-gon in a circle.

    The ``m`` corners sit equally spaced on the circle of the given radius; the answer is
    the length of the closed polygon through them (``m`` sides), derived by the student.
    The expected value is :func:`splinelab.arc_length` of that polygon, built from the
    corners as a :class:`splinelab.PiecewiseLinear`.
    """

    def polygon(radius, m):
        angles = 2 * np.pi * np.arange(m + 1) / m  # the first corner again at the end
        corners = radius * np.column_stack([np.cos(angles), np.sin(angles)])
        return arc_length(PiecewiseLinear(corners))

    fixed = [
        (1.0, 4, "a square in the unit circle"),
        (2.0, 6, "a hexagon: each side is the radius"),
        (1.0, 3, "a triangle"),
        (0.5, 1000, "many sides: nearly the circle, but shorter"),
    ]
    rng = _rng(0)
    randoms = [(float(rng.uniform(0.2, 5.0)), int(rng.integers(3, 60))) for _ in range(5)]
    cases = [Case((r, m), polygon(r, m), note) for r, m, note in fixed]
    cases += [Case((r, m), polygon(r, m)) for r, m in randoms]
    mistakes = [
        Mistake(
            lambda r, m: 2 * np.pi * r,
            "that is the circle's own length; every side of the polygon is a chord that cuts "
            "a piece of arc short, so the polygon is shorter.",
        ),
        Mistake(
            lambda r, m: 2 * m * r * np.sin(2 * np.pi / m),
            "the sine belongs to half of a side: split the triangle from the centre to one "
            "side into two right triangles; the angle at the centre of each is half of 2π/m.",
            "each side is 2 r sin(π/m): half a side faces the angle π/m at the centre.",
        ),
        Mistake(
            lambda r, m: m * r * np.sin(np.pi / m),
            "r sin(π/m) is only half a side: the right triangle covers half of the chord.",
        ),
        Mistake(
            lambda r, m: 2 * (m - 1) * r * np.sin(np.pi / m),
            "the polygon is closed: m corners make m sides, the last one back to the first "
            "corner included.",
        ),
        Mistake(
            lambda r, m: 2 * m * r * np.sin(180 / m),
            "np.sin takes radians: the angle at the centre is π/m, not 180/m.",
        ),
        Mistake(
            lambda r, m: m * r * 2 * np.pi / m * np.cos(np.pi / m),
            "r·2π/m is the arc over one side, not the chord; the chord is what the polygon "
            "walks along.",
        ),
        Mistake(
            lambda r, m: 2 * m * r**2 * np.sin(np.pi / m),
            "a length grows with the radius, not with its square: double the circle, and "
            "every side doubles.",
        ),
    ]
    return run_check(
        "inscribed_length",
        student,
        cases,
        mistakes,
        signature="inscribed_length(radius, m)",
        idea="cut the polygon into m equal triangles with a corner at the centre of the "
        "circle: two sides of length radius with the angle 2π/m between them; the third "
        "side is one side of the polygon.",
        formula="half a side faces the angle π/m in a right triangle with hypotenuse r, so "
        "a side is 2 r sin(π/m) and the length is m times that.",
    )


# -- local vs global control: which pieces a point moves (predicted) -----------------------


def _moved_pieces(n, j):
    """The pieces of a Catmull-Rom spline (duplicated ends) through ``n`` points that move
    when ``P_j`` moves: the core's spline before and after, compared piece by piece."""
    points = np.column_stack([np.arange(n, dtype=float), np.sin(np.arange(n))])
    moved = points.copy()
    moved[j] += [0.3, 1.0]
    before = catmull_rom(points, ends="duplicate")
    after = catmull_rom(moved, ends="duplicate")
    u = np.linspace(0.05, 0.95, 7)  # inside each piece: a shared end alone is no move
    pieces = [
        i
        for i in range(before.n_segments)
        if np.abs(after.segment(i)(u) - before.segment(i)(u)).max() > 1e-9
    ]
    return np.array(pieces, dtype=float)


def check_moved_pieces(student):
    """Check ``moved_pieces(n, j)``: the pieces that move when ``P_j`` of ``n`` points moves.

    The curve is the Catmull-Rom spline through ``n`` points with its ends duplicated;
    piece ``i`` runs from ``P_i`` to ``P_{i+1}`` and is built from ``P_{i-1} … P_{i+2}``
    (``P_0`` standing in for ``P_{-1}``, ``P_{n-1}`` for ``P_n``). The answer lists the
    indices of the pieces that move, in increasing order; the expected answer is measured
    on the core's spline (``_moved_pieces``).
    """
    fixed = [
        (7, 1, "the second point of seven, as in the figure"),
        (7, 3, "the middle point of seven"),
        (7, 0, "the first point: its copy P_{-1} = P_0 builds piece 0 too"),
        (7, 6, "the last point"),
        (7, 5, "the last but one"),
        (2, 0, "two points, one piece"),
        (3, 1, "three points"),
        (4, 2, "four points"),
        (12, 8, "twelve points"),
    ]
    cases = [Case((n, j), _moved_pieces(n, j), note) for n, j, note in fixed]
    rng = _rng(2)
    for _ in range(4):
        n = int(rng.integers(5, 15))
        j = int(rng.integers(0, n))
        cases.append(Case((n, j), _moved_pieces(n, j)))

    def pieces(first, last, n):  # the pieces first … last, clipped to 0 … n - 2
        return np.arange(max(first, 0), min(last, n - 2) + 1, dtype=float)

    mistakes = [
        Mistake(
            lambda n, j: pieces(j - 1, j, n),
            "those are the two pieces that end or start at P_j, as for a polygon; a "
            "Catmull-Rom piece is built from four points, so P_j also steers pieces that do "
            "not touch it.",
            "piece i uses P_{i-1} … P_{i+2}: P_j is among them for i = j - 2 … j + 1.",
        ),
        Mistake(
            lambda n, j: pieces(j - 1, j + 2, n),
            "you listed the pieces i = j - 1 … j + 2, the four points piece j is built from; "
            "turn the question round: for which pieces i is j among i - 1 … i + 2?",
        ),
        Mistake(
            lambda n, j: np.arange(j - 2, j + 2, dtype=float),
            "near the ends some of the pieces j - 2 … j + 1 do not exist: keep only 0 … n - 2.",
        ),
        Mistake(
            lambda n, j: np.arange(max(j - 2, 0), min(j + 1, n - 1), dtype=float),
            "you left out the last of the pieces: P_j is also the first of the four points of "
            "piece j + 1, the one that starts at P_{j+1}.",
        ),
        Mistake(
            lambda n, j: np.arange(n - 1, dtype=float),
            "that is global control, every piece moving: a Catmull-Rom piece depends only on "
            "four points near it.",
        ),
        Mistake(
            None,
            "you returned how many pieces move; list their indices instead.",
            when=lambda answer, n, j: np.ndim(answer) == 0 and answer == len(_moved_pieces(n, j)),
        ),
        Mistake(
            None,
            "the right pieces, in another order: list them in increasing order.",
            when=lambda answer, n, j: (
                np.ndim(answer) == 1
                and len(answer) == len(_moved_pieces(n, j))
                and np.array_equal(np.sort(answer), _moved_pieces(n, j))
            ),
        ),
    ]
    return run_check(
        "moved_pieces",
        student,
        cases,
        mistakes,
        signature="moved_pieces(n, j)",
        idea="piece i is built from P_{i-1}, P_i, P_{i+1}, P_{i+2}; turn that round and ask "
        "which pieces have P_j among their four points, then mind the two ends.",
        formula="the pieces i = j - 2 … j + 1, keeping only those between 0 and n - 2: "
        "range(max(j - 2, 0), min(j + 1, n - 2) + 1).",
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
