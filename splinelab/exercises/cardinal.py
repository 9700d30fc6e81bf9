"""Checks for the exercises of lesson 04, *Cardinal splines and Catmull-Rom*."""

from __future__ import annotations

import numpy as np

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


def _tangents(points, k):
    points = np.asarray(points, float)
    return k * (points[2:] - points[:-2])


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
        Case((zigzag, 0.5), _tangents(zigzag, 0.5), "Catmull-Rom, k = 1/2"),
        Case((zigzag, 0.0), _tangents(zigzag, 0.0), "k = 0"),
        Case((zigzag[:3], 1.0), _tangents(zigzag[:3], 1.0), "three points, one tangent"),
    ]
    cases += [Case((p, k), _tangents(p, k)) for p, k in _cases_points_k(40)]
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


def _weights(t):
    return np.array(
        [2 * t**3 - 3 * t**2 + 1, -2 * t**3 + 3 * t**2, t**3 - 2 * t**2 + t, t**3 - t**2]
    )


def check_hermite_weights(student):
    """Check ``hermite_weights(t)``: the weights ``[H_0, H_1, H_2, H_3]`` of ``p0, p1, m0, m1``."""
    rng = np.random.default_rng(41)
    cases = [
        Case((0.0,), _weights(0.0), "t = 0: only p0 counts"),
        Case((1.0,), _weights(1.0), "t = 1: only p1 counts"),
        Case((0.5,), _weights(0.5), "the middle"),
    ]
    cases += [Case((float(t),), _weights(float(t))) for t in rng.random(5)]
    mistakes = [
        Mistake(
            lambda t: _weights(t)[[0, 2, 1, 3]],
            "the order here is p0, p1, m0, m1 (points first, then tangents); yours is "
            "p0, m0, p1, m1.",
        ),
        Mistake(
            lambda t: _weights(t) * np.array([1, 1, 1, -1]),
            "H_3 = t³ - t² is negative inside (0, 1): the curve arrives along m1.",
        ),
        Mistake(
            lambda t: np.array([1 - t, t, 0.0, 0.0]),
            "those are lerp's weights; the cubic Hermite weights also make the tangents count.",
        ),
        Mistake(
            lambda t: _weights(t)[[0, 1, 3, 2]],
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


def _segment(points, i, k):
    p = np.asarray(points, float)
    return np.array(
        [
            p[i],
            p[i] + k / 3 * (p[i + 1] - p[i - 1]),
            p[i + 1] - k / 3 * (p[i + 2] - p[i]),
            p[i + 1],
        ]
    )


def _q2_plus(points, i, k):
    q = _segment(points, i, k)
    p = np.asarray(points, float)
    q[2] = p[i + 1] + k / 3 * (p[i + 2] - p[i])
    return q


def check_segment_bezier(student):
    """Check ``segment_bezier(points, i, k)``: the Bézier points ``q_0 … q_3`` of segment i.

    The segment runs from ``P_i`` to ``P_{i+1}`` (``1 <= i <= n - 3``)::

        q_0 = P_i,  q_1 = P_i + (k/3)(P_{i+1} - P_{i-1}),
        q_2 = P_{i+1} - (k/3)(P_{i+2} - P_i),  q_3 = P_{i+1}
    """
    rng = np.random.default_rng(42)
    four = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [Case((four, 1, 0.5), _segment(four, 1, 0.5), "four points, Catmull-Rom")]
    for points, k in _cases_points_k(43, 6):
        i = int(rng.integers(1, len(points) - 2))
        cases.append(Case((points, i, k), _segment(points, i, k)))
    mistakes = [
        Mistake(
            lambda p, i, k: _segment(p, i, 3 * k),
            "the inner Bézier points sit a third of the tangent away: k/3, since a cubic's "
            "end tangent is 3 (q_1 - q_0).",
        ),
        Mistake(
            _q2_plus,
            "q_2 lies behind P_{i+1}: subtract (k/3)(P_{i+2} - P_i).",
        ),
        Mistake(
            lambda p, i, k: _segment(p, i - 1, k),  # (i = 1 wraps to P_{-1} = the last point)
            "segment i runs from P_i to P_{i+1}; check your indices.",
        ),
        Mistake(
            lambda p, i, k: _segment(p, i, k)[1:3],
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

#: c(u) = [1 u u² u³] M_H [p_i p_{i+1} m_i m_{i+1}]ᵀ: column j holds the coefficients of H_j
_HERMITE_MATRIX = np.array(
    [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [-3.0, 3.0, -2.0, -1.0], [2.0, -2.0, 1.0, 1.0]]
)


def _to_hermite(k):
    """[p_i, p_{i+1}, m_i, m_{i+1}] from [P_{i-1}, P_i, P_{i+1}, P_{i+2}]."""
    return np.array([[0, 1, 0, 0], [0, 0, 1, 0], [-k, 0, k, 0], [0, -k, 0, k]], float)


def _cardinal_matrix(k):
    return _HERMITE_MATRIX @ _to_hermite(k)


def check_cardinal_matrix(student):
    """Check ``cardinal_matrix(k)``: ``c(u) = [1 u u² u³] M [P_{i-1} P_i P_{i+1} P_{i+2}]ᵀ``.

    ``M`` is 4 × 4: row j belongs to ``u^j``, column l to the l-th of the four points.
    """
    rng = np.random.default_rng(44)
    cases = [
        Case((0.5,), _cardinal_matrix(0.5), "Catmull-Rom"),
        Case((0.0,), _cardinal_matrix(0.0), "k = 0"),
        Case((1.0,), _cardinal_matrix(1.0)),
    ]
    cases += [Case((k,), _cardinal_matrix(k)) for k in rng.uniform(-0.5, 1.5, 3).tolist()]
    mistakes = [
        Mistake(
            lambda k: _HERMITE_MATRIX,
            "that is the Hermite matrix: its columns weigh p_i, p_{i+1}, m_i, m_{i+1}. Here "
            "the columns weigh the four points, so the tangents must be written in them.",
        ),
        Mistake(
            lambda k: _cardinal_matrix(k).T,
            "rows belong to the powers of u, columns to the points: yours is transposed.",
        ),
        Mistake(
            lambda k: _cardinal_matrix(k)[::-1],
            "your rows run from u³ down to 1; the row vector is [1 u u² u³].",
        ),
        Mistake(
            lambda k: _cardinal_matrix(k / 3),
            "k/3 belongs to the Bézier handles q_1, q_2; the Hermite tangent is the whole "
            "k (P_{i+1} − P_{i-1}).",
        ),
        Mistake(
            lambda k: _cardinal_matrix(0.5),
            "your matrix is Catmull-Rom's whatever k is: the tangents carry the factor k.",
        ),
        Mistake(
            lambda k: (
                _HERMITE_MATRIX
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
        hint="write p_i, p_{i+1}, m_i, m_{i+1} in terms of the four points (a 4 × 4 matrix), "
        "then multiply by the Hermite matrix of the lesson.",
    )


def _second_derivatives(p0, p1, m0, m1):
    """c″(0) and c″(1) of the Hermite segment (from H_j″ at u = 0 and u = 1)."""
    start = -6 * p0 + 6 * p1 - 4 * m0 - 2 * m1
    end = 6 * p0 - 6 * p1 + 2 * m0 + 4 * m1
    return start, end


def _jump(points, k, tangent_factor=1.0, arriving_at=1):
    p = np.asarray(points, float)
    m = tangent_factor * k * (p[2:] - p[:-2])  # m_1, m_2, m_3
    leaving, _ = _second_derivatives(p[2], p[3], m[1], m[2])
    arriving = _second_derivatives(p[1], p[2], m[0], m[1])[arriving_at]
    return leaving - arriving


def check_second_derivative_jump(student):
    """Check ``second_derivative_jump(points, k)``: ``c″`` after minus before the join at ``P_2``.

    ``points`` are ``P_0 … P_4``; the segment from ``P_1`` to ``P_2`` arrives at the join
    (``u = 1``), the one from ``P_2`` to ``P_3`` leaves it (``u = 0``), each in its own ``u``.
    """
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]])
    zigzag = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0], [4.0, 0.0]])
    cases = [
        Case((line, 0.5), _jump(line, 0.5), "evenly spaced on a line"),
        Case((zigzag, 0.5), _jump(zigzag, 0.5), "a zigzag, Catmull-Rom"),
        Case((zigzag, 0.0), _jump(zigzag, 0.0), "k = 0"),
    ]
    cases += [Case((p, k), _jump(p, k)) for p, k in _cases_points_k(46, 8) if len(p) >= 5][:4]
    cases = [Case((np.asarray(c.args[0])[:5], c.args[1]), _jump(*c.args), c.note) for c in cases]
    mistakes = [
        Mistake(
            lambda p, k: -_jump(p, k),
            "the jump is the value after the join minus the value before it.",
        ),
        Mistake(
            lambda p, k: _jump(p, k, arriving_at=0),
            "the arriving segment reaches P_2 at the end of its own parameter, u = 1.",
        ),
        Mistake(
            lambda p, k: _jump(p, k, tangent_factor=1 / 3),
            "k/3 belongs to the Bézier handles; the Hermite tangents are k (P_{i+1} − P_{i-1}).",
        ),
        Mistake(
            lambda p, k: np.zeros(2),
            "that is the jump of c′, zero by construction (the spline is C¹); c″ is not "
            "matched at the joins.",
        ),
        Mistake(
            lambda p, k: _second_derivatives(*_leaving(p, k))[0],
            "that is c″ on one side only; subtract the other side's value.",
        ),
    ]
    return run_check(
        "second_derivative_jump",
        student,
        cases,
        mistakes,
        signature="second_derivative_jump(points, k)",
        hint="differentiate the Hermite functions twice, evaluate each segment's c″ where it "
        "touches P_2 (u = 1 for the one arriving, u = 0 for the one leaving) and subtract.",
    )


def _leaving(points, k):
    p = np.asarray(points, float)
    m = k * (p[2:] - p[:-2])
    return p[2], p[3], m[1], m[2]
