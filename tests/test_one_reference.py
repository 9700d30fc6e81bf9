"""One place for each piece of maths: a check's expected values come from the core.

A check module may keep a private helper only for one of the reasons below, listed here
with its reason; a new private helper (a second ``_lerp``, say) fails
:func:`test_every_private_helper_of_a_check_module_is_listed` until it is either replaced
by the core function that computes the same thing or listed with why the core cannot.
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import splinelab as sl
from splinelab.exercises import _catalogue, applications, c2, introduction

INPUTS = "builds test inputs"
WRONG = "builds wrong answers for the diagnoses"
DIAGNOSIS = "tells a wrong answer from a right one"
ADAPTER = "calls the core, only adapting arguments"
OWN_RULE = "the exercise's own rule, which the core does not compute"

HELPERS = {
    "introduction": {
        "_rng": INPUTS,
        "_classify_join": OWN_RULE,  # an absolute 1e-9; sl.continuity is relative
        "_moved_pieces": ADAPTER,  # the core's spline before and after one point moved
    },
    "linear": {
        "_exact_lerp": OWN_RULE,  # the exactly rounded value (fractions): floats only near it
        "_polygon": OWN_RULE,  # numpy.interp at given nodes; sl.PiecewiseLinear spreads them
    },
    "polynomial": {},
    "bezier": {"_control_polygons": INPUTS},
    "cardinal": {"_cases_points_k": INPUTS},
    "applications": {
        "_exact_degree": OWN_RULE,  # numpy's leggauss tried on the powers; the core has no rule
        "_length_to": OWN_RULE,  # 10-point Gauss-Legendre on [0, t]; sl.arc_length is adaptive
        "_tame_segments": INPUTS,
        "_parameter": OWN_RULE,  # Newton on the 10-point length, as the lesson does it
        "_newton_steps": WRONG,
        "_chord_parameter": WRONG,
        "_left_the_interval": DIAGNOSIS,
        "_not_converged": DIAGNOSIS,
        "_join_ratio": ADAPTER,  # the speeds of sl.catmull_rom's segments at the join
        "_join_points": INPUTS,
    },
    "c2": {
        "_thomas": WRONG,
        "_tridiagonal_cases": INPUTS,
        "_not_a_knot": ADAPTER,
        "_not_a_knot_rows": WRONG,
        "_chord_rows": WRONG,
        "_chord_natural": OWN_RULE,  # the lesson's chord-length rows; the core's are uniform
        "_chord_length": WRONG,
        "_interpolating": ADAPTER,  # from the natural spline's Bézier points
        "_one_four_one": WRONG,
        "_arc_points": WRONG,  # and the points of the bisection
        "_cubic_arc": OWN_RULE,  # bisection for |c(½)| = 1 on sl.BezierCurve
    },
}


def _private_functions(module):
    return {
        name
        for name, value in vars(module).items()
        if name.startswith("_")
        and inspect.isfunction(value)
        and value.__module__ == module.__name__
    }


@pytest.mark.parametrize("module", _catalogue.check_modules(), ids=lambda m: m.__name__)
def test_every_private_helper_of_a_check_module_is_listed(module):
    short = module.__name__.rsplit(".", 1)[-1]
    assert short in HELPERS, f"list the private helpers of the new check module {short}"
    found, listed = _private_functions(module), set(HELPERS[short])
    assert not found - listed, (
        f"{short} defines {sorted(found - listed)}: compute the expected values with the "
        "core function that does the same maths, or list the helper here with its reason"
    )
    assert not listed - found, f"{short} no longer defines {sorted(listed - found)}"


@pytest.mark.parametrize("module", _catalogue.check_modules(), ids=lambda m: m.__name__)
def test_the_module_docstring_says_which_helper_grades(module):
    """An adapter or an exercise's own rule is named where the module says what grades."""
    short = module.__name__.rsplit(".", 1)[-1]
    for name, reason in HELPERS[short].items():
        if reason in (OWN_RULE, ADAPTER):
            assert f"``{name}``" in module.__doc__, f"{short}'s docstring should name {name}"
    assert "splinelab_course.references" in module.__doc__


@pytest.mark.parametrize("module", _catalogue.check_modules(), ids=lambda m: m.__name__)
def test_an_adapter_calls_the_core(module):
    short = module.__name__.rsplit(".", 1)[-1]
    core = set(sl.__all__)
    for name, reason in HELPERS[short].items():
        if reason == ADAPTER:
            called = set(getattr(module, name).__code__.co_names)
            assert called & core, f"{short}.{name} should call the core"


# -- where a kept rule and the core both apply, they agree ------------------------------------


def test_the_exercises_chord_rows_agree_with_the_core_on_equal_chords():
    """Equal chords of length h: t = h u, so dc/dt is the core's uniform tangent over h."""
    rng = np.random.default_rng(2201)
    for _ in range(10):
        angles = rng.uniform(0, 2 * np.pi, int(rng.integers(2, 9)))
        h = float(rng.uniform(0.5, 3.0))
        steps = h * np.column_stack([np.cos(angles), np.sin(angles)])
        points = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
        np.testing.assert_allclose(
            h * c2._chord_natural(points), sl.CubicSpline(points).tangents, atol=1e-12
        )


def test_the_exercises_lengths_converge_to_the_cores():
    for segment in applications._tame_segments(2202, 4)[0]:
        exact = sl.arc_length(segment)
        assert applications._length_to(segment, 1.0, 64) == pytest.approx(exact, rel=1e-12)
        assert applications._parameter(segment, 0.4 * exact) == pytest.approx(
            sl.parameter_at_length(segment, 0.4 * exact), abs=1e-6
        )


def test_the_exercises_join_rule_agrees_with_the_core_on_unit_sized_joins():
    rng = np.random.default_rng(2203)
    for _ in range(20):
        start, end = rng.normal(size=(2, 2))
        velocity = rng.normal(size=2)
        scale = float(rng.choice([1.0, 2.0]))
        left = sl.BezierCurve([start, end - velocity / 3, end])
        right = sl.BezierCurve([end, end + scale * velocity / 3, end + rng.normal(size=2)])
        joined = sl.continuity(left, right)
        ours = introduction._classify_join(left.derivative(1.0), right.derivative(0.0))
        assert ours == ("C1" if joined.parametric >= 1 else "G1" if joined.geometric >= 1 else "C0")
        assert ours == ("C1" if scale == 1.0 else "G1")


def test_the_exercises_join_ratio_is_the_cores_for_any_end_points():
    """The speed ratio at P_1 from the core's spline, whatever controls lie beyond P_0, P_2."""
    rng = np.random.default_rng(2204)
    for alpha in (0.0, 0.5, 1.0):
        three = applications._join_points(rng, 2)
        for ends in ("control", "reflect"):  # "duplicate" has a zero knot interval
            before, after = rng.normal(size=(2, 2)) * 2
            points = np.vstack([three[0] + before, three, three[2] + after])
            spline = sl.catmull_rom(points, alpha=alpha, ends=ends)
            first = 1 if ends == "control" else 2  # the segment that ends at P_1
            ratio = np.linalg.norm(spline.segment(first).derivative(0.0)) / np.linalg.norm(
                spline.segment(first - 1).derivative(1.0)
            )
            assert applications._join_ratio(three, alpha) == pytest.approx(ratio, rel=1e-9)
