"""Cubic Hermite segments: a cubic fixed by two end points and two end tangents.

With ``c(0) = p0``, ``c(1) = p1``, ``c'(0) = m0``, ``c'(1) = m1``::

    c(t) = H_0(t) p0 + H_1(t) p1 + H_2(t) m0 + H_3(t) m1

    H_0 = 2t³ - 3t² + 1     H_1 = -2t³ + 3t²
    H_2 = t³ - 2t² + t      H_3 = t³ - t²

which is the solution of the 4x4 system with rows ``[1, 0, 0, 0]``, ``[1, 1, 1, 1]``,
``[0, 1, 0, 0]`` and ``[0, 1, 2, 3]`` (two point rows, two derivative rows).
"""

from __future__ import annotations

import numpy as np

from ._validation import as_int, as_parameter, as_vector
from .polynomial import PolynomialCurve, vandermonde

__all__ = ["HERMITE_MATRIX", "hermite_basis", "CubicHermite"]

#: Monomial coefficients of the Hermite functions: column j holds H_j = Σ_p M[p, j] t^p,
#: so that the coefficients of a segment are ``HERMITE_MATRIX @ [p0, p1, m0, m1]``.
HERMITE_MATRIX = np.array(
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [-3.0, 3.0, -2.0, -1.0],
        [2.0, -2.0, 1.0, 1.0],
    ]
)
HERMITE_MATRIX.setflags(write=False)


def hermite_basis(t, derivative: int = 0, *, extrapolate: bool = False) -> np.ndarray:
    """The four cubic Hermite functions ``[H_0, H_1, H_2, H_3]`` (weights of p0, p1, m0, m1).

    Shape ``(m, 4)`` for ``m`` values of ``t`` (``(4,)`` for a scalar). ``derivative = k``
    gives their ``k``-th derivatives instead.
    """
    derivative = as_int(derivative, "derivative", minimum=0)
    t, scalar = as_parameter(t, extrapolate=extrapolate)
    basis = vandermonde(t, 3, derivative=derivative) @ HERMITE_MATRIX
    return basis[0] if scalar else basis


class CubicHermite(PolynomialCurve):
    """One cubic segment from ``p0`` to ``p1`` with tangents ``m0`` at ``t = 0`` and ``m1`` at 1.

    A :class:`PolynomialCurve` whose ``coefficients`` ``a_0 … a_3`` are::

        a_0 = p0,  a_1 = m0,  a_2 = -3 p0 + 3 p1 - 2 m0 - m1,  a_3 = 2 p0 - 2 p1 + m0 + m1
    """

    def __init__(self, p0, p1, m0, m1, *, extrapolate: bool = False):
        self.p0 = as_vector(p0, "p0")
        dimension = self.p0.shape[0]
        self.p1 = as_vector(p1, "p1", dimension)
        self.m0 = as_vector(m0, "m0", dimension)
        self.m1 = as_vector(m1, "m1", dimension)
        geometry = np.stack([self.p0, self.p1, self.m0, self.m1])
        super().__init__(HERMITE_MATRIX @ geometry, extrapolate=extrapolate)

    def to_bezier(self) -> np.ndarray:
        """The equivalent cubic Bézier control points ``[p0, p0 + m0/3, p1 - m1/3, p1]``."""
        return np.stack([self.p0, self.p0 + self.m0 / 3.0, self.p1 - self.m1 / 3.0, self.p1])

    def __repr__(self) -> str:
        return f"CubicHermite(dimension={self.dimension})"
