"""Checks for the exercises of lesson 04, *Cardinal splines and Catmull-Rom*.

The expected values come from the core: :class:`splinelab.CardinalSpline` (a segment's
value, its ``tangents`` with reflected ends, a segment's monomial ``coefficients``, and
its second derivative at the ends) and :meth:`splinelab.CubicHermite.to_bezier`. The
cardinal matrix is the coefficients of the segment through the unit points
``e_0 … e_3``: column l is what the curve does with the l-th point. The lecturer's
``splinelab_course.references.cardinal`` holds the student-style solutions that
``ex.solution`` shows; they do not grade. ``_cases_points_k`` only builds test inputs.
"""

from __future__ import annotations

import numpy as np

from ..cardinal import CardinalSpline
from ..hermite import HERMITE_MATRIX, CubicHermite
from ._checking import Case, Mistake, run_check

#: The lesson notebook (stem) whose exercises this module checks.
LESSON = "04_cardinal"

__all__ = [
    "check_segment_midpoint",
    "check_hermite_to_bezier",
    "check_reflected_end_tangents",
    "check_cardinal_matrix",
    "check_second_derivative_jump",
]


def _cases_points_k(seed: int, count: int = 5):
    rng = np.random.default_rng(seed)
    return [
        (rng.normal(size=(int(rng.integers(4, 9)), 2)), float(rng.uniform(-0.5, 1.5)))
        for _ in range(count)
    ]


def check_segment_midpoint(student):
    """Check ``segment_midpoint(points, i, k)``: ``c(1/2)`` of the segment from P_i to P_{i+1}.

    With ``H_0(1/2) = H_1(1/2) = 1/2``, ``H_2(1/2) = 1/8`` and ``H_3(1/2) = -1/8``::

        c(1/2) = (P_i + P_{i+1}) / 2 + (m_i - m_{i+1}) / 8,  m_j = k (P_{j+1} - P_{j-1})

    (for Catmull-Rom ``(-P_{i-1} + 9 P_i + 9 P_{i+1} - P_{i+2}) / 16``). Expected from
    :class:`splinelab.CardinalSpline`, closed so that ``segment(i)`` runs from P_i.
    """
    rng = np.random.default_rng(40)
    four = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0], [4.0, 0.0]])
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]])

    def middle(p, i, k):
        return CardinalSpline(p, k, closed=True).segment(i)(0.5)

    cases = [
        Case((four, 1, 0.5), middle(four, 1, 0.5), "four points, Catmull-Rom"),
        Case((four, 1, 0.0), middle(four, 1, 0.0), "k = 0"),
        Case((line, 2, 0.5), middle(line, 2, 0.5), "evenly spaced on a line"),
    ]
    for points, k in _cases_points_k(43, 6):
        i = int(rng.integers(1, len(points) - 2))
        cases.append(Case((points, i, k), middle(points, i, k)))

    def with_weights(h2, h3, shift=0, scale=1.0):
        def wrong(p, i, k):
            p = np.asarray(p, float)
            i = i + shift
            m0, m1 = (scale * k * (p[j + 1] - p[j - 1]) for j in (i, i + 1))
            return (p[i] + p[i + 1]) / 2 + h2 * m0 + h3 * m1

        return wrong

    mistakes = [
        Mistake(
            with_weights(1 / 8, 1 / 8),
            "the two tangents do not enter with the same sign: at u = 1/2, H_3 = u³ − u² is "
            "negative, while H_2 is positive.",
        ),
        Mistake(
            with_weights(0.0, 0.0),
            "that is the midpoint of the chord P_i P_{i+1}; the tangents bend the segment "
            "away from it.",
        ),
        Mistake(
            with_weights(1 / 4, -1 / 4),
            "evaluate H_2 = u³ − 2u² + u and H_3 = u³ − u² at u = 1/2 once more.",
        ),
        Mistake(
            with_weights(1 / 8, -1 / 8, scale=1 / 3),
            "k/3 belongs to the Bézier handles; the Hermite tangents are the whole "
            "k (P_{j+1} − P_{j−1}).",
        ),
        Mistake(
            with_weights(1 / 8, -1 / 8, shift=-1),
            "segment i runs from P_i to P_{i+1}; check your indices.",
        ),
    ]
    return run_check(
        "segment_midpoint",
        student,
        cases,
        mistakes,
        signature="segment_midpoint(points, i, k)",
        idea="c(u) = H_0 p_i + H_1 p_{i+1} + H_2 m_i + H_3 m_{i+1}: evaluate the four "
        "Hermite functions at u = 1/2 and put in the cardinal tangents.",
        formula="H_0(½) = H_1(½) = ½, H_2(½) = ⅛, H_3(½) = −⅛: c(½) = (P_i + P_{i+1})/2 + "
        "(m_i − m_{i+1})/8 with m_j = k (P_{j+1} − P_{j−1}).",
    )


def check_hermite_to_bezier(student):
    """Check ``hermite_to_bezier(p0, p1, m0, m1)``: the Bézier points ``q_0 … q_3``.

    A cubic Bézier curve has ``c'(0) = 3 (q_1 - q_0)`` and ``c'(1) = 3 (q_3 - q_2)``; matching
    the Hermite conditions gives ``q_0 = p0``, ``q_1 = p0 + m0/3``, ``q_2 = p1 - m1/3``,
    ``q_3 = p1``. Expected from :meth:`splinelab.CubicHermite.to_bezier`.
    """
    rng = np.random.default_rng(41)
    fixed = [
        ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.0, -1.0), "an arch"),
        ((0.0, 0.0), (3.0, 0.0), (3.0, 0.0), (3.0, 0.0), "a line at constant speed"),
        ((1.0, 2.0), (4.0, -1.0), (0.0, 0.0), (0.0, 0.0), "zero tangents"),
    ]
    cases = []
    for *vectors, note in fixed:
        args = tuple(np.array(v) for v in vectors)
        cases.append(Case(args, CubicHermite(*args).to_bezier(), note))
    for _ in range(5):
        args = tuple(rng.normal(size=2) for _ in range(4))
        cases.append(Case(args, CubicHermite(*args).to_bezier()))

    def handles(first, second, order=(0, 1, 2, 3)):
        def wrong(p0, p1, m0, m1):
            p0, p1, m0, m1 = (np.asarray(v, float) for v in (p0, p1, m0, m1))
            return np.array([p0, first(p0, m0, m1), second(p1, m0, m1), p1])[list(order)]

        return wrong

    mistakes = [
        Mistake(
            handles(lambda p, m0, m1: p + m0, lambda p, m0, m1: p - m1),
            "your handles are three times too long: differentiate the cubic Bernstein form "
            "at u = 0 and see what factor comes down.",
        ),
        Mistake(
            handles(lambda p, m0, m1: p + m0 / 3, lambda p, m0, m1: p + m1 / 3),
            "the curve arrives at p1 along m1, so q_2 lies behind p1, not beyond it.",
        ),
        Mistake(
            handles(lambda p, m0, m1: p + m0 / 4, lambda p, m0, m1: p - m1 / 4),
            "the factor is the degree 3 of the cubic, not its number of control points.",
        ),
        Mistake(
            handles(lambda p, m0, m1: p + m0 / 3, lambda p, m0, m1: p - m0 / 3),
            "each handle follows the tangent at its own end: q_2 is set by m1.",
        ),
        Mistake(
            handles(lambda p, m0, m1: p + m0 / 3, lambda p, m0, m1: p - m1 / 3, (0, 3, 1, 2)),
            "a Bézier polygon runs in the order of the curve: q_0 = p0 … q_3 = p1, the "
            "handles in between.",
        ),
    ]
    return run_check(
        "hermite_to_bezier",
        student,
        cases,
        mistakes,
        signature="hermite_to_bezier(p0, p1, m0, m1)",
        idea="both cubics have the same ends, so q_0 and q_3 are p0 and p1; then match the "
        "Bézier end tangents of lesson 03 with the Hermite tangents m0 and m1.",
        formula="3 (q_1 − q_0) = m0 and 3 (q_3 − q_2) = m1: [p0, p0 + m0/3, p1 − m1/3, p1].",
    )


def check_reflected_end_tangents(student):
    """Check ``reflected_end_tangents(points, k)``: ``[m_0, m_{N-1}]`` with ``ends="reflect"``.

    The phantom points ``P_{-1} = 2 P_0 - P_1`` and ``P_N = 2 P_{N-1} - P_{N-2}`` give
    ``m_0 = 2k (P_1 - P_0)`` and ``m_{N-1} = 2k (P_{N-1} - P_{N-2})``. Expected from
    :class:`splinelab.CardinalSpline`'s ``tangents``.
    """
    zigzag = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0], [4.0, 0.0]])

    def ends(p, k):
        return CardinalSpline(p, k, ends="reflect").tangents[[0, -1]]

    cases = [
        Case((zigzag, 0.5), ends(zigzag, 0.5), "a zigzag, Catmull-Rom"),
        Case((zigzag[:3], 1.0), ends(zigzag[:3], 1.0), "three points"),
        Case((zigzag[1:4], 0.0), ends(zigzag[1:4], 0.0), "k = 0"),
    ]
    cases += [Case((p, k), ends(p, k)) for p, k in _cases_points_k(42)]

    def chords(p, k, factor=1.0, last_sign=1.0):
        p = np.asarray(p, float)
        return factor * np.array([p[1] - p[0], last_sign * (p[-1] - p[-2])])

    mistakes = [
        Mistake(
            lambda p, k: chords(p, k, k),
            "that is the tangent of ends='duplicate', where the phantom is the end point "
            "itself; the reflected phantom lies one step further out.",
        ),
        Mistake(
            lambda p, k: chords(p, k, -k),
            "mirror the neighbour through the end point: the phantom lies beyond P_0, on "
            "the side away from P_1.",
        ),
        Mistake(
            lambda p, k: chords(p, k, 2 * k, -1.0),
            "the tangent at the last point still points forwards, from P_{N-2} towards the "
            "phantom beyond P_{N-1}.",
        ),
        Mistake(
            lambda p, k: chords(p, k, 2.0),
            "use the strain k you are given: every tangent is k times a chord.",
        ),
        Mistake(
            None,
            "return the two end tangents only, m_0 and m_{N-1}: shape (2, 2).",
            when=lambda answer, p, k: answer.shape == np.shape(p) and len(p) != 2,
        ),
    ]
    return run_check(
        "reflected_end_tangents",
        student,
        cases,
        mistakes,
        signature="reflected_end_tangents(points, k)",
        idea="an end tangent is k times the chord of the end point's two neighbours, one "
        "of which is the phantom point P_{-1} = 2 P_0 − P_1 (at the other end likewise).",
        formula="m_0 = k (P_1 − P_{−1}) = 2k (P_1 − P_0) and m_{N−1} = k (P_N − P_{N−2}) = "
        "2k (P_{N−1} − P_{N−2}): return np.array([m_0, m_{N−1}]).",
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
