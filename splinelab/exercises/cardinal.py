"""Checks for the exercises of lesson 04, *Cardinal splines and Catmull-Rom*.

The expected values come from the core: :func:`splinelab.cardinal_tangents`,
:func:`splinelab.hermite_basis`, and :class:`splinelab.CardinalSpline` (a segment's
``to_bezier``, its monomial ``coefficients``, and its second derivative at the ends). The
cardinal matrix is the coefficients of the segment through the unit points
``e_0 … e_3``: column l is what the curve does with the l-th point. The lecturer's
``splinelab_course.references.cardinal`` holds the student-style solutions that
``ex.solution`` shows; they do not grade. ``_cases_points_k`` only builds test inputs.
"""

from __future__ import annotations

import numpy as np

from ..cardinal import CardinalSpline, cardinal_tangents
from ..hermite import HERMITE_MATRIX, hermite_basis
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "04_cardinal"

__all__ = [
    "check_cardinal_tangents",
    "check_hermite_weights",
    "check_segment_bezier",
    "check_cardinal_matrix",
    "check_second_derivative_jump",
]


def _cases_points_k(seed: int, count: int = 5):
    rng = np.random.default_rng(seed)
    return [
        (rng.normal(size=(int(rng.integers(4, 9)), 2)), float(rng.uniform(-0.5, 1.5)))
        for _ in range(count)
    ]


def check_cardinal_tangents(student):
    """Check ``cardinal_tangents(points, k)``: ``k (P_{i+1} - P_{i-1})`` for every inner point.

    The result has one row per inner point ``P_1 … P_{n-2}``: shape ``(n - 2, 2)``.
    """
    zigzag = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [
        Case((zigzag, 0.5), cardinal_tangents(zigzag, 0.5), "Catmull-Rom, k = 1/2"),
        Case((zigzag, 0.0), cardinal_tangents(zigzag, 0.0), "k = 0"),
        Case((zigzag[:3], 1.0), cardinal_tangents(zigzag[:3], 1.0), "three points, one tangent"),
    ]
    cases += [Case((p, k), cardinal_tangents(p, k)) for p, k in _cases_points_k(40)]
    mistakes = [
        Mistake(
            lambda p, k: k * (np.asarray(p)[2:] - np.asarray(p)[1:-1]),
            "the tangent at P_i uses both neighbours: P_{i+1} - P_{i-1}, not P_{i+1} - P_i.",
        ),
        Mistake(
            lambda p, k: 0.5 * (np.asarray(p)[2:] - np.asarray(p)[:-2]),
            "use the strain k you are given; 1/2 is only the Catmull-Rom case.",
        ),
        Mistake(
            lambda p, k: k * np.gradient(np.asarray(p, float), axis=0) * 2,
            "only the inner points P_1 … P_{n-2} have two neighbours: return n - 2 rows.",
        ),
        Mistake(
            lambda p, k: k * (np.asarray(p)[:-2] - np.asarray(p)[2:]),
            "the tangent points forwards, from P_{i-1} towards P_{i+1}.",
        ),
        Mistake(
            lambda p, k: k / 2 * (np.asarray(p)[2:] - np.asarray(p)[:-2]),
            "no extra 1/2: the tangent is k times the chord P_{i+1} - P_{i-1} (Catmull-Rom's "
            "1/2 is k itself).",
        ),
        Mistake(
            None,
            "only the inner points P_1 … P_{n-2} have two neighbours: return n - 2 rows, "
            "not one per point.",
            when=lambda answer, p, k: answer.shape == np.shape(p),
        ),
    ]
    return run_check(
        "cardinal_tangents",
        student,
        cases,
        mistakes,
        signature="cardinal_tangents(points, k)",
        idea="the tangent at P_i is parallel to the chord of its neighbours, from P_{i-1} "
        "to P_{i+1}, and k scales it.",
        formula="k * (points[2:] - points[:-2]) gives every inner tangent at once.",
    )


def check_hermite_weights(student):
    """Check ``hermite_weights(t)``: the weights ``[H_0, H_1, H_2, H_3]`` of ``p0, p1, m0, m1``."""
    rng = np.random.default_rng(41)
    cases = [
        Case((0.0,), hermite_basis(0.0), "t = 0: only p0 counts"),
        Case((1.0,), hermite_basis(1.0), "t = 1: only p1 counts"),
        Case((0.5,), hermite_basis(0.5), "the middle"),
    ]
    cases += [Case((float(t),), hermite_basis(float(t))) for t in rng.random(5)]
    mistakes = [
        Mistake(
            lambda t: hermite_basis(t)[[0, 2, 1, 3]],
            "the order here is p0, p1, m0, m1 (points first, then tangents); yours is "
            "p0, m0, p1, m1.",
        ),
        Mistake(
            lambda t: hermite_basis(t) * np.array([1, 1, 1, -1]),
            "H_3 = t³ - t² is negative inside (0, 1): the curve arrives along m1.",
        ),
        Mistake(
            lambda t: np.array([1 - t, t, 0.0, 0.0]),
            "those are lerp's weights; the cubic Hermite weights also make the tangents count.",
        ),
        Mistake(
            lambda t: hermite_basis(t)[[0, 1, 3, 2]],
            "the tangent weights are swapped: H_2 belongs to m0 (slope 1 at t = 0), H_3 to "
            "m1 (slope 1 at t = 1).",
        ),
        Mistake(
            lambda t: np.array([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t**2 * (1 - t), t**3]),
            "those are the cubic Bernstein weights, which weigh four points; the Hermite "
            "weights weigh two points and two tangents.",
        ),
    ]
    return run_check(
        "hermite_weights",
        student,
        cases,
        mistakes,
        signature="hermite_weights(t)",
        idea="each weight is a cubic fixed by four conditions, its value and slope at t = 0 "
        "and t = 1 (H_0: value 1 at 0, 0 at 1, slope 0 at both).",
        formula="H_0 = 2t³ - 3t² + 1, H_1 = -2t³ + 3t², H_2 = t³ - 2t² + t, H_3 = t³ - t².",
    )


def check_segment_bezier(student):
    """Check ``segment_bezier(points, i, k)``: the Bézier points ``q_0 … q_3`` of segment i.

    The segment runs from ``P_i`` to ``P_{i+1}`` (``1 <= i <= n - 3``)::

        q_0 = P_i,  q_1 = P_i + (k/3)(P_{i+1} - P_{i-1}),
        q_2 = P_{i+1} - (k/3)(P_{i+2} - P_i),  q_3 = P_{i+1}
    """
    rng = np.random.default_rng(42)
    four = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [
        Case(
            (four, 1, 0.5),
            CardinalSpline(four, 0.5, closed=True).segment(1).to_bezier(),
            "four points, Catmull-Rom",
        )
    ]
    for points, k in _cases_points_k(43, 6):
        i = int(rng.integers(1, len(points) - 2))
        cases.append(
            Case((points, i, k), CardinalSpline(points, k, closed=True).segment(i).to_bezier())
        )

    def q2_plus(p, i, k):  # q_2 in front of P_{i+1} instead of behind it
        q = CardinalSpline(p, k, closed=True).segment(i).to_bezier()
        q[2] = 2 * np.asarray(p, float)[i + 1] - q[2]
        return q

    mistakes = [
        Mistake(
            lambda p, i, k: CardinalSpline(p, 3 * k, closed=True).segment(i).to_bezier(),
            "the inner Bézier points sit a third of the tangent away: k/3, since a cubic's "
            "end tangent is 3 (q_1 - q_0).",
        ),
        Mistake(
            q2_plus,
            "q_2 lies behind P_{i+1}: subtract (k/3)(P_{i+2} - P_i).",
        ),
        Mistake(
            lambda p, i, k: (
                CardinalSpline(p, k, closed=True).segment(i - 1).to_bezier()
            ),  # i = 1: P_{-1}
            "segment i runs from P_i to P_{i+1}; check your indices.",
        ),
        Mistake(
            lambda p, i, k: CardinalSpline(p, k, closed=True).segment(i).to_bezier()[1:3],
            "return all four points q_0 … q_3 (q_3 = P_{i+1} is the last one).",
        ),
    ]
    return run_check(
        "segment_bezier",
        student,
        cases,
        mistakes,
        signature="segment_bezier(points, i, k)",
        idea="q_0 and q_3 are the segment's end points; q_1 and q_2 lie along the tangents "
        "there, placed so that the Bézier end tangents 3(q_1 - q_0) and 3(q_3 - q_2) are "
        "the cardinal ones.",
        formula="q_0 = P_i, q_1 = P_i + (k/3)(P_{i+1} - P_{i-1}), "
        "q_2 = P_{i+1} - (k/3)(P_{i+2} - P_i), q_3 = P_{i+1}.",
    )


# -- exercises 4 and 5: the cardinal basis matrix, and the jump of c″ at a join -------------


def check_cardinal_matrix(student):
    """Check ``cardinal_matrix(k)``: ``c(u) = [1 u u² u³] M [P_{i-1} P_i P_{i+1} P_{i+2}]ᵀ``.

    ``M`` is 4 × 4: row j belongs to ``u^j``, column l to the l-th of the four points.
    """
    rng = np.random.default_rng(44)
    cases = [
        Case((0.5,), CardinalSpline(np.eye(4), 0.5).segment(0).coefficients, "Catmull-Rom"),
        Case((0.0,), CardinalSpline(np.eye(4), 0.0).segment(0).coefficients, "k = 0"),
        Case((1.0,), CardinalSpline(np.eye(4), 1.0).segment(0).coefficients),
    ]
    cases += [
        Case((k,), CardinalSpline(np.eye(4), k).segment(0).coefficients)
        for k in rng.uniform(-0.5, 1.5, 3).tolist()
    ]
    mistakes = [
        Mistake(
            lambda k: HERMITE_MATRIX,
            "that is the Hermite matrix: its columns weigh p_i, p_{i+1}, m_i, m_{i+1}. Here "
            "the columns weigh the four points, so the tangents must be written in them.",
        ),
        Mistake(
            lambda k: CardinalSpline(np.eye(4), k).segment(0).coefficients.T,
            "rows belong to the powers of u, columns to the points: yours is transposed.",
        ),
        Mistake(
            lambda k: CardinalSpline(np.eye(4), k).segment(0).coefficients[::-1],
            "your rows run from u³ down to 1; the row vector is [1 u u² u³].",
        ),
        Mistake(
            lambda k: CardinalSpline(np.eye(4), k / 3).segment(0).coefficients,
            "k/3 belongs to the Bézier handles q_1, q_2; the Hermite tangent is the whole "
            "k (P_{i+1} − P_{i-1}).",
        ),
        Mistake(
            lambda k: CardinalSpline(np.eye(4), 0.5).segment(0).coefficients,
            "your matrix is Catmull-Rom's whatever k is: the tangents carry the factor k.",
        ),
        Mistake(
            lambda k: (
                HERMITE_MATRIX
                @ np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, -k, k, 0], [0, 0, -k, k]], float)
            ),
            "the tangent at P_i is parallel to the chord of its neighbours, P_{i+1} − P_{i-1}, "
            "not to the next edge.",
        ),
    ]
    return run_check(
        "cardinal_matrix",
        student,
        cases,
        mistakes,
        signature="cardinal_matrix(k)",
        idea="write p_i, p_{i+1}, m_i, m_{i+1} in terms of the four points (a 4 × 4 matrix), "
        "then multiply by the Hermite matrix of the lesson.",
        formula="M_H @ [[0, 1, 0, 0], [0, 0, 1, 0], [−k, 0, k, 0], [0, −k, 0, k]]: the rows give "
        "p_i, p_{i+1}, m_i = k (P_{i+1} − P_{i−1}), m_{i+1} = k (P_{i+2} − P_i).",
    )


def check_second_derivative_jump(student):
    """Check ``second_derivative_jump(points, k)``: ``c″`` after minus before the join at ``P_2``.

    ``points`` are ``P_0 … P_4``; the segment from ``P_1`` to ``P_2`` arrives at the join
    (``u = 1``), the one from ``P_2`` to ``P_3`` leaves it (``u = 0``), each in its own ``u``.
    """
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]])
    zigzag = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [
        Case((line, 0.5), None, "evenly spaced on a line"),
        Case((zigzag, 0.5), None, "a zigzag, Catmull-Rom"),
        Case((zigzag, 0.0), None, "k = 0"),
    ]
    cases += [Case((p, k), None) for p, k in _cases_points_k(46, 8) if len(p) >= 5][:4]
    cases = [Case((np.asarray(c.args[0])[:5], c.args[1]), None, c.note) for c in cases]

    def jump(p, k, arriving_at=1.0):  # c″ of the segment leaving P_2 minus the arriving one's
        spline = CardinalSpline(p, k)  # from P_1 to P_3: segment 0 arrives, segment 1 leaves
        return spline.segment(1).derivative(0.0, 2) - spline.segment(0).derivative(arriving_at, 2)

    cases = [Case(c.args, jump(*c.args), c.note) for c in cases]
    mistakes = [
        Mistake(
            lambda p, k: -jump(p, k),
            "the jump is the value after the join minus the value before it.",
        ),
        Mistake(
            lambda p, k: jump(p, k, arriving_at=0.0),
            "the arriving segment reaches P_2 at the end of its own parameter, u = 1.",
        ),
        Mistake(
            lambda p, k: jump(p, k / 3),
            "k/3 belongs to the Bézier handles; the Hermite tangents are k (P_{i+1} − P_{i-1}).",
        ),
        Mistake(
            lambda p, k: np.zeros(2),
            "that is the jump of c′, zero by construction (the spline is C¹); c″ is not "
            "matched at the joins.",
        ),
        Mistake(
            lambda p, k: CardinalSpline(p, k).segment(1).derivative(0.0, 2),
            "that is c″ on one side only; subtract the other side's value.",
        ),
    ]
    return run_check(
        "second_derivative_jump",
        student,
        cases,
        mistakes,
        signature="second_derivative_jump(points, k)",
        idea="differentiate the Hermite functions twice, evaluate each segment's c″ where it "
        "touches P_2 (u = 1 for the one arriving, u = 0 for the one leaving) and subtract.",
        formula="c″(u) = (12u − 6) p_0 + (6 − 12u) p_1 + (6u − 4) m_0 + (6u − 2) m_1 with "
        "m_j = k (P_{j+1} − P_{j−1}); the jump is c″ of P_2 → P_3 at u = 0 minus c″ of "
        "P_1 → P_2 at u = 1.",
    )
