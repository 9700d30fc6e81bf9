"""Reference solutions of the lessons' exercises, one module per lesson.

Each function is named exactly as the student's function and written as the lesson would
write it. Where this package is installed and the course is not graded (self-study, a
lecturer's own machine), ``ex.solution("lerp")`` shows one; the lessons never import or
run them, and a graded course never installs them for students.
"""

from . import applications, bezier, c2, cardinal, introduction, linear, polynomial

__all__ = ["introduction", "linear", "polynomial", "bezier", "cardinal", "applications", "c2"]
