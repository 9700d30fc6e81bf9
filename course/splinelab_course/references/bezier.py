"""Reference solutions of lesson 03, *Bézier curves*."""

import numpy as np


def de_casteljau_step(points, t):
    return (1 - t) * points[:-1] + t * points[1:]


def de_casteljau_point(points, t):
    while len(points) > 1:
        points = de_casteljau_step(points, t)
    return points[0]


def constant_velocity_points(start, velocity, n):
    # the hodograph n (P_{i+1} - P_i) must be the constant velocity: equal steps velocity / n
    i = np.arange(n + 1)[:, None]
    return start + i / n * velocity


def bernstein_of_square(n, t):
    # hodograph values n((i+1)² - i²)/n² = (2i + 1)/n, summed by linear precision at degree
    # n - 1: c'(t) = 2t (n - 1)/n + 1/n; integrated from c(0) = 0
    return t**2 + t * (1 - t) / n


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
