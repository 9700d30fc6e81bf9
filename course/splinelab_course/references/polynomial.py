"""Reference solutions of lesson 02, *Polynomial interpolation*."""

import numpy as np


def cubic_weights(t):
    # c(t) = T(t) X = T(t) A^-1 P: the weights are the row T(t) A^-1, i.e. A^T w = T(t)
    nodes = np.arange(4) / 3
    A = nodes[:, None] ** np.arange(4)
    row = t ** np.arange(4)
    return np.linalg.solve(A.T, row)


def derivative_row(t, degree, order):
    # d^k/dt^k t^j = j (j - 1) ... (j - k + 1) t^(j - k), and 0 once the power runs out
    row = np.zeros(degree + 1)
    for j in range(order, degree + 1):
        falling = np.prod(np.arange(j - order + 1, j + 1))  # j (j - 1) ... (j - order + 1)
        row[j] = falling * t ** (j - order)
    return row


def three_plus_one(points, velocity, s):
    t = np.array([0.0, 0.5, 1.0])
    point_rows = t[:, None] ** np.arange(4)  # [1, t, t², t³] at each point
    slope_row = np.array([0.0, 1.0, 2 * s, 3 * s**2])  # d/dt of the same row, at t = s
    A = np.vstack([point_rows, slope_row])
    return np.linalg.solve(A, np.vstack([points, velocity]))


def least_squares_cubic(points):
    t = np.linspace(0, 1, len(points))
    A = t[:, None] ** np.arange(4)  # one row per point, one column per power: n × 4
    return np.linalg.solve(A.T @ A, A.T @ points)  # the normal equations: Aᵀ(A X − P) = 0
