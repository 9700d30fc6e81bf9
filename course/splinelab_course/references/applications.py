"""Reference solutions of lesson 05, *Applications*."""

import numpy as np


def exact_degree(n):
    # 2n free numbers (n nodes, n weights) match the 2n powers 1, x, ..., x^(2n-1)
    return 2 * n - 1


def partial_length(segment, t):
    x, w = np.polynomial.legendre.leggauss(10)
    tau = t * (x + 1) / 2  # [-1, 1] onto [0, t]
    speed = np.linalg.norm(segment.derivative(tau), axis=1)
    return np.sum(t * w / 2 * speed)  # dτ = (t/2) dx


def parameter_at_length(segment, s):
    t = s / partial_length(segment, 1.0)  # right if the speed were constant
    for _ in range(20):
        # f(t) = s(t) - s has f'(t) = |c'(t)|: Newton's step is f / f'
        step = (partial_length(segment, t) - s) / np.linalg.norm(segment.derivative(t))
        t = t - step
        if abs(step) < 1e-12:
            break
    return t


def join_speed_ratio(points, alpha):
    before, after = np.linalg.norm(np.diff(points, axis=0), axis=1)
    # c(u) = C(t_i + u (t_{i+1} - t_i)): each speed is |C'| times its knot interval
    return (after / before) ** alpha
