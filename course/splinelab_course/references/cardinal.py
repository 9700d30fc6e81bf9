"""Reference solutions of lesson 04, *Cardinal splines and Catmull-Rom*."""

import numpy as np


def segment_midpoint(points, i, k):
    p = points
    m0, m1 = k * (p[i + 1] - p[i - 1]), k * (p[i + 2] - p[i])
    # H_0(1/2) = H_1(1/2) = 1/2, H_2(1/2) = 1/8, H_3(1/2) = -1/8
    return (p[i] + p[i + 1]) / 2 + (m0 - m1) / 8


def hermite_to_bezier(p0, p1, m0, m1):
    # same ends; the end tangents 3 (q_1 - q_0) = m0 and 3 (q_3 - q_2) = m1
    return np.array([p0, p0 + m0 / 3, p1 - m1 / 3, p1])


def reflected_end_tangents(points, k):
    p = points
    before, after = 2 * p[0] - p[1], 2 * p[-1] - p[-2]  # the phantom points
    return np.array([k * (p[1] - before), k * (after - p[-2])])


# c(u) = [1 u u² u³] M_H [p_i p_{i+1} m_i m_{i+1}]ᵀ, derived in section 2 of the lesson
M_H = np.linalg.inv(np.array([[1, 0, 0, 0], [1, 1, 1, 1], [0, 1, 0, 0], [0, 1, 2, 3]], float))


def cardinal_matrix(k):
    # the Hermite matrix: the inverse of the constraints' matrix (c(0), c(1), c'(0), c'(1))
    M_H = np.linalg.inv(np.array([[1, 0, 0, 0], [1, 1, 1, 1], [0, 1, 0, 0], [0, 1, 2, 3]], float))
    # [p_i, p_{i+1}, m_i, m_{i+1}] from [P_{i-1}, P_i, P_{i+1}, P_{i+2}]
    to_hermite = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [-k, 0, k, 0], [0, -k, 0, k]])
    return M_H @ to_hermite


def second_derivative_jump(points, k):
    def second_derivative(p0, p1, m0, m1, u):
        # H_0'' = 12u - 6, H_1'' = 6 - 12u, H_2'' = 6u - 4, H_3'' = 6u - 2
        return (12 * u - 6) * p0 + (6 - 12 * u) * p1 + (6 * u - 4) * m0 + (6 * u - 2) * m1

    P = points
    m1, m2, m3 = (k * (P[i + 1] - P[i - 1]) for i in (1, 2, 3))
    arriving = second_derivative(P[1], P[2], m1, m2, u=1)
    leaving = second_derivative(P[2], P[3], m2, m3, u=0)
    return leaving - arriving
