"""The lecturer's side of splinelab, installed where assignments are built and graded only.

- :mod:`splinelab_course.references`: the reference solution of every exercise, one module
  per lesson check module, each function named as the student's;
- :mod:`splinelab_course.grading`: the hidden tests, whose expected values are computed
  here when the course is built and compared here when it is graded, never in the
  students' kernel.

The students' environment installs ``splinelab`` alone, so the answers are not there.
"""
