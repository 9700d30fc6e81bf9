"""Reference solutions of lesson 01, *Linear interpolation*."""


def lerp(a, b, t):
    return (1 - t) * a + t * b


def piecewise_linear(points, t):
    n = len(points)
    i = min(int(t * (n - 1)), n - 2)  # the last segment also holds t = 1
    u = t * (n - 1) - i
    return lerp(points[i], points[i + 1], u)


def velocity_jump(points, i):
    n = len(points)
    after = (n - 1) * (points[i + 1] - points[i])  # the segment that starts at P_i
    before = (n - 1) * (points[i] - points[i - 1])  # the segment that ends there
    return after - before
