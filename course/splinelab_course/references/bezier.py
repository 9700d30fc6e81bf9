"""Reference solutions of lesson 03, *Bézier curves*."""

import math

import numpy as np


def de_casteljau_step(points, t):
    return (1 - t) * points[:-1] + t * points[1:]


def de_casteljau_point(points, t):
    while len(points) > 1:
        points = de_casteljau_step(points, t)
    return points[0]


def bernstein_value(n, i, t):
    return math.comb(n, i) * (1 - t) ** (n - i) * t**i


def bezier_end_tangents(points):
    n = len(points) - 1
    return np.array([n * (points[1] - points[0]), n * (points[-1] - points[-2])])


def split_bezier(points, t):
    levels = [points]
    while len(levels[-1]) > 1:
        level = levels[-1]
        levels.append((1 - t) * level[:-1] + t * level[1:])
    left = np.array([level[0] for level in levels])  # P_0 … c(t)
    right = np.array([level[-1] for level in reversed(levels)])  # c(t) … P_N
    return left, right


def second_derivative_points(points):
    n = len(points) - 1
    hodograph = n * np.diff(points, axis=0)  # degree n - 1
    return (n - 1) * np.diff(hodograph, axis=0)  # degree n - 2
