"""Reference solutions of lesson 01, *Linear interpolation*."""

import numpy as np


def lerp(a, b, t):
    # each form adds or subtracts exactly 0 at the end it starts from: use it near that end
    if t < 0.5:
        return a + t * (b - a)
    return b - (1 - t) * (b - a)


def piecewise_linear(points, nodes, t):
    n = len(nodes)
    i = min(int(np.searchsorted(nodes, t, side="right")) - 1, n - 2)  # t = t_{N-1}: the last
    u = (t - nodes[i]) / (nodes[i + 1] - nodes[i])  # 0 at t_i, 1 at t_{i+1}
    return lerp(points[i], points[i + 1], u)


def velocity_jump(points, i):
    n = len(points)
    after = (n - 1) * (points[i + 1] - points[i])  # the segment that starts at P_i
    before = (n - 1) * (points[i] - points[i - 1])  # the segment that ends there
    return after - before
