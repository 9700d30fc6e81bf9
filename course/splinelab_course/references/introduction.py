"""Reference solutions of lesson 00, *What is a spline?*"""

import numpy as np


def polyline_length(points):
    return np.linalg.norm(np.diff(points, axis=0), axis=1).sum()


def classify_join(left, right):
    if np.allclose(left, right):
        return "C1"
    a, b = np.linalg.norm(left), np.linalg.norm(right)
    if a > 0 and b > 0 and np.allclose(left / a, right / b):
        return "G1"
    return "C0"


def moved_fraction(before, after):
    return np.mean(np.linalg.norm(after - before, axis=1) > 1e-9)
