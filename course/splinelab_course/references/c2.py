"""Reference solutions of lesson 06, *C² curves*."""

import numpy as np


def thomas(lower, diagonal, upper, rhs):
    n = len(diagonal)
    b = np.array(diagonal, float)  # the diagonal as elimination changes it
    d = np.array(rhs, float)
    for i in range(1, n):  # remove lower[i] with the row above
        w = lower[i] / b[i - 1]
        b[i] = b[i] - w * upper[i - 1]
        d[i] = d[i] - w * d[i - 1]
    x = np.empty_like(d)
    x[-1] = d[-1] / b[-1]
    for i in range(n - 2, -1, -1):  # back up: each row has one new unknown
        x[i] = (d[i] - upper[i] * x[i + 1]) / b[i]
    return x


def not_a_knot_tangents(points):
    P = np.asarray(points, float)
    n = len(P)
    lower, diagonal, upper = np.ones(n), np.full(n, 4.0), np.ones(n)
    rhs = np.zeros_like(P)
    rhs[1:-1] = 3 * (P[2:] - P[:-2])  # the join rows
    # c_0''' = c_1''':  m_0 - m_2 = -2 (P_0 - 2 P_1 + P_2); the row of P_1 removes m_2
    lower[0], diagonal[0], upper[0] = 0, 1, 2
    rhs[0] = (-5 * P[0] + 4 * P[1] + P[2]) / 2
    # c_{n-3}''' = c_{n-2}''':  m_{n-1} - m_{n-3} = 2 (P_{n-3} - 2 P_{n-2} + P_{n-1})
    lower[-1], diagonal[-1], upper[-1] = 2, 1, 0
    rhs[-1] = (5 * P[-1] - 4 * P[-2] - P[-3]) / 2
    return thomas(lower, diagonal, upper, rhs)


def chord_natural_tangents(points):
    P = np.asarray(points, float)
    chords = np.diff(P, axis=0)
    h = np.linalg.norm(chords, axis=1)  # the segments' lengths in t
    n = len(P)
    lower, diagonal, upper = np.zeros(n), np.zeros(n), np.zeros(n)
    rhs = np.zeros_like(P)
    # c'' continuous at P_i, each side's d²c/du² divided by its h²
    lower[1:-1], upper[1:-1] = 1 / h[:-1], 1 / h[1:]
    diagonal[1:-1] = 2 * (1 / h[:-1] + 1 / h[1:])
    rhs[1:-1] = 3 * (chords[:-1] / h[:-1, None] ** 2 + chords[1:] / h[1:, None] ** 2)
    # natural ends: 2 m_0 + m_1 = 3 (P_1 - P_0) / h_0, and likewise at the end
    diagonal[0], upper[0], rhs[0] = 2, 1, 3 * chords[0] / h[0]
    lower[-1], diagonal[-1], rhs[-1] = 1, 2, 3 * chords[-1] / h[-1]
    return thomas(lower, diagonal, upper, rhs)


def interpolating_control_points(points):
    P = np.asarray(points, float)
    n = len(P)
    D = P.copy()  # natural ends give D_0 = P_0 and D_{n-1} = P_{n-1}
    if n > 2:
        k = n - 2  # D_{i-1} + 4 D_i + D_{i+1} = 6 P_i for i = 1 … n-2
        rhs = 6 * P[1:-1]
        rhs[0] -= P[0]
        rhs[-1] -= P[-1]
        lower, upper = np.ones(k), np.ones(k)
        lower[0] = upper[-1] = 0
        D[1:-1] = thomas(lower, np.full(k, 4.0), upper, rhs)
    # c'' = 0 at the ends: D_{-1} - 2 D_0 + D_1 = 0, D_{n-2} - 2 D_{n-1} + D_n = 0
    return np.vstack([2 * D[0] - D[1], D, 2 * D[-1] - D[-2]])


def cubic_arc(theta):
    # c(½) = (P_0 + 3 P_1 + 3 P_2 + P_3)/8 on the bisector at distance 1:
    # cos(θ/2) + ¾ h sin(θ/2) = 1
    h = 4 / 3 * np.tan(theta / 4)
    P0, P3 = np.array([1.0, 0.0]), np.array([np.cos(theta), np.sin(theta)])
    P1 = P0 + h * np.array([0.0, 1.0])  # along the tangent at P_0
    P2 = P3 - h * np.array([-np.sin(theta), np.cos(theta)])  # back along the tangent at P_3
    return np.array([P0, P1, P2, P3])
