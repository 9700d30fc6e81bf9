"""Reference solutions of lesson 05, *Applications*."""

import numpy as np


def segment_length(segment):
    x, w = np.polynomial.legendre.leggauss(5)
    t = (x + 1) / 2
    speed = np.linalg.norm(segment.derivative(t), axis=1)
    return np.sum(w / 2 * speed)


def constant_speed_parameters(lengths, s):
    t_table = np.linspace(0, 1, len(lengths))
    return np.interp(s, lengths, t_table)


def knot_values(points, alpha):
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1) ** alpha
    return np.concatenate([[0.0], np.cumsum(steps)])


def partial_length(segment, t):
    x, w = np.polynomial.legendre.leggauss(10)
    tau = t * (x + 1) / 2  # [-1, 1] onto [0, t]
    speed = np.linalg.norm(segment.derivative(tau), axis=1)
    return np.sum(t * w / 2 * speed)  # dτ = (t/2) dx


def parameter_at_length(segment, s):
    t = s / partial_length(segment, 1.0)  # right if the speed were constant
    for _ in range(20):
        step = (partial_length(segment, t) - s) / np.linalg.norm(segment.derivative(t))
        t = t - step
        if abs(step) < 1e-12:
            break
    return t
