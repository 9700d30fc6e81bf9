"""What a splinelab course adds to The Littlest JupyterHub (TLJH) beyond tljh-config.

TLJH loads this after its own configuration and the settings of ``tljh-config``
(classroom/tljh/setup). It changes no proxy setting: TLJH runs Traefik, started by
systemd, and configures it itself; the one-server hub (classroom/jupyterhub_config.py)
runs configurable-http-proxy instead and must not be dropped in here.
"""

c = get_config()  # noqa: F821 (JupyterHub provides it)

# One thread of numpy's linear algebra per kernel, as on the single server: a class
# shares the cores, and every OpenBLAS thread reserves its own buffer (about 40 MB)
# inside the student's memory limit.
threads = "1"
# update, not set: a setting of an earlier file stays (a dict, or traitlets' lazy value)
c.Spawner.environment.update(
    {"OPENBLAS_NUM_THREADS": threads, "OMP_NUM_THREADS": threads, "MKL_NUM_THREADS": threads}
)

# a lecture: many servers start at once on a busy machine
c.Spawner.start_timeout = 180
c.Spawner.http_timeout = 120
c.JupyterHub.concurrent_spawn_limit = 100
