"""Reference solutions of lesson 02, *Polynomial interpolation*."""

import numpy as np


def vandermonde_matrix(nodes):
    return np.vander(nodes, increasing=True)


def cubic_coefficients(points):
    A = vandermonde_matrix(np.arange(4) / 3)
    return np.linalg.solve(A, points)


def derivative_row(t, degree):
    return np.array([j * t ** (j - 1) if j > 0 else 0.0 for j in range(degree + 1)])


def three_plus_one(points, velocity, s):
    t = np.array([0.0, 0.5, 1.0])
    point_rows = t[:, None] ** np.arange(4)  # [1, t, t², t³] at each point
    slope_row = np.array([0.0, 1.0, 2 * s, 3 * s**2])  # d/dt of the same row, at t = s
    A = np.vstack([point_rows, slope_row])
    return np.linalg.solve(A, np.vstack([points, velocity]))


def least_squares_cubic(points):
    t = np.linspace(0, 1, len(points))
    A = t[:, None] ** np.arange(4)  # one row per point, one column per power: n × 4
    X, *_ = np.linalg.lstsq(A, points, rcond=None)
    return X
