"""Reference solutions of lesson 00, *What is a spline?*"""

import numpy as np


def inscribed_length(radius, m):
    # m equal triangles from the centre; half of one side faces the angle pi/m
    side = 2 * radius * np.sin(np.pi / m)
    return m * side


def moved_pieces(n, j):
    # piece i is built from P_{i-1} ... P_{i+2}, so P_j steers pieces j - 2 ... j + 1
    first, last = max(j - 2, 0), min(j + 1, n - 2)
    return list(range(first, last + 1))


def classify_join(left, right):
    if np.allclose(left, right):
        return "C1"
    a, b = np.linalg.norm(left), np.linalg.norm(right)
    if a > 0 and b > 0 and np.allclose(left / a, right / b):
        return "G1"
    return "C0"
