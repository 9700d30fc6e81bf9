# nbgrader's settings for every student on The Littlest JupyterHub: the course and its
# exchange, a folder of this machine (classroom/tljh/setup makes it). TLJH's users are
# accounts of their own (jupyter-<name>), so the exchange's per-user permissions keep
# each submission from the other students. Installed as
# /opt/tljh/user/etc/jupyter/nbgrader_config.py, where the students' Python reads it.
c = get_config()  # noqa: F821 (nbgrader provides it)
c.CourseDirectory.course_id = "splinelab"
c.Exchange.root = "/srv/nbgrader/exchange"
