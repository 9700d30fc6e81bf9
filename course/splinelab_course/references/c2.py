"""Reference solutions of lesson 06, *C² curves*."""

import numpy as np


def natural_tangents(points):
    n = len(points)
    A = np.zeros((n, n))
    rhs = np.zeros((n, points.shape[1]))
    # natural start, c_0''(0) = 0:  2 m_0 + m_1 = 3 (P_1 - P_0)
    A[0, :2] = [2, 1]
    rhs[0] = 3 * (points[1] - points[0])
    # C² at every inner point:  m_{i-1} + 4 m_i + m_{i+1} = 3 (P_{i+1} - P_{i-1})
    for i in range(1, n - 1):
        A[i, i - 1 : i + 2] = [1, 4, 1]
        rhs[i] = 3 * (points[i + 1] - points[i - 1])
    # natural end, c_{n-2}''(1) = 6 (P_{n-2} - P_{n-1}) + 2 m_{n-2} + 4 m_{n-1} = 0
    A[-1, -2:] = [1, 2]
    rhs[-1] = 3 * (points[-1] - points[-2])
    return np.linalg.solve(A, rhs)


def basis_value(knots, i, p, u):
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    value = 0.0
    if knots[i + p] > knots[i]:  # a zero denominator: the term is 0
        rise = (u - knots[i]) / (knots[i + p] - knots[i])
        value += rise * basis_value(knots, i, p - 1, u)
    if knots[i + p + 1] > knots[i + 1]:
        fall = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
        value += fall * basis_value(knots, i + 1, p - 1, u)
    return value


def de_boor_point(control_points, knots, degree, u):
    p, n = degree, len(control_points)
    # the span j with u_j <= u < u_{j+1}, within the domain [u_p, u_n]
    j = p
    while j < n - 1 and knots[j + 1] <= u:
        j += 1
    level = control_points[j - p : j + 1]  # P_{j-p} ... P_j
    for r in range(1, p + 1):
        i = np.arange(j - p + r, j + 1)
        alpha = (u - knots[i]) / (knots[i + p + 1 - r] - knots[i])
        level = (1 - alpha[:, None]) * level[:-1] + alpha[:, None] * level[1:]
    return level[0]


def kb_tangents(points, tension, continuity, bias):
    T, C, B = tension, continuity, bias
    before, after = points[1] - points[0], points[2] - points[1]
    incoming = (1 - T) * ((1 + B) * (1 - C) * before + (1 - B) * (1 + C) * after) / 2
    outgoing = (1 - T) * ((1 + B) * (1 + C) * before + (1 - B) * (1 - C) * after) / 2
    return np.array([incoming, outgoing])


def uniform_segment_bezier(points):
    P0, P1, P2, P3 = points
    q1 = (2 * P1 + P2) / 3  # the thirds of the middle leg
    q2 = (P1 + 2 * P2) / 3
    q0 = ((P0 + 2 * P1) / 3 + q1) / 2  # halfway between the thirds next to P_1
    q3 = (q2 + (2 * P2 + P3) / 3) / 2
    return np.array([q0, q1, q2, q3])
