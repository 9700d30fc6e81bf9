"""Reference solutions of the lessons' exercises, one module per lesson.

Each function is named exactly as the student's function and written as the lesson would
write it. Where this package is installed and the course is not graded (self-study, a
lecturer's own machine), ``ex.solution("lerp")`` shows one; the lessons never import or
run them, and a graded course never installs them for students.

They are solutions, not what grades: a check's expected values come from the core (or,
where the exercise prescribes a rule the core does not compute, from the one helper its
check module names). A module here is found by the name of its check module
(``splinelab.exercises.bezier`` → ``references/bezier.py``); nothing lists them.
"""
