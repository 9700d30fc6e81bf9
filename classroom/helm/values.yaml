# Zero to JupyterHub on Kubernetes (the jupyterhub Helm chart, pinned to 4.3.3): the values
# a department starts from for a splinelab course. See classroom/README.md ("Past one
# machine") for every step in order. tests/test_classroom_helm.py validates this file
# against the chart's own values schema at 4.3.3 and checks the memory below against what
# the load test measured (classroom/load-test.json).
#
#   helm upgrade --install splinelab jupyterhub/jupyterhub --version 4.3.3 \
#       --namespace splinelab --create-namespace --values classroom/helm/values.yaml
#
# Before the first install: the Secret with the admins' passwords (the hub does not start
# without it), one key per name in hub.config.Authenticator.admin_users:
#
#   kubectl create secret generic splinelab-admins --namespace splinelab \
#       --from-literal=lecturer="$(openssl rand -base64 18)"
#
# After it: ngshare, nbgrader's exchange, from classroom/helm/ngshare-values.yaml.

hub:
  config:
    JupyterHub:
      # NativeAuthenticator (in the chart's hub image): students sign up with a name and a
      # password and log in once an admin has approved them at /hub/authorize. The admins'
      # own accounts come from the Secret splinelab-admins, never from the sign-up form
      # (hub.extraConfig below replaces this class with one that makes sure of it).
      authenticator_class: native
    Authenticator:
      admin_users: [lecturer]  # each needs a key in the Secret splinelab-admins
      # who may log in is NativeAuthenticator's approval, not a list of names
      allow_all: true
    NativeAuthenticator:
      open_signup: false  # every account waits for an admin's approval
      minimum_password_length: 10
      check_common_password: true
      allowed_failed_logins: 5  # then the name is blocked for ten minutes
      seconds_before_next_try: 600
  extraVolumes:
    - name: splinelab-admins
      secret:
        secretName: splinelab-admins
        defaultMode: 288  # 0440: the hub's group (fsGroup 1000) reads it, nobody else
  extraVolumeMounts:
    - name: splinelab-admins
      mountPath: /etc/splinelab/admins
      readOnly: true
  extraConfig:
    # the same code as classroom/tljh/jupyterhub_config.d/10-splinelab-admins.py
    10-splinelab-admins.py: |
      """The admins' accounts of a splinelab hub with NativeAuthenticator (sign-up and approval).

      NativeAuthenticator approves at sign-up anyone who signs up under a name listed in
      ``Authenticator.admin_users``: whoever types the lecturer's name first is an admin. Here
      an admin's account is never made by the sign-up form. It exists before anyone can sign
      up, approved, with the password in ``/etc/splinelab/admins/<name>`` (a file readable by
      the hub only: on Kubernetes the Secret ``splinelab-admins``, on The Littlest JupyterHub
      a file root made). The hub does not start while an admin has no such file or a weak
      password, and each start sets the password from the file (a changed file is the new
      password). Everyone else signs up and waits for an admin's approval at /hub/authorize.

      The same code is ``hub.extraConfig`` of classroom/helm/values.yaml and this file of
      classroom/tljh/ (tests/test_classroom_helm.py checks that they are the same).
      """

      from pathlib import Path

      import bcrypt
      from nativeauthenticator import NativeAuthenticator
      from nativeauthenticator.orm import UserInfo

      ADMIN_PASSWORDS = Path("/etc/splinelab/admins")


      class SplinelabAuthenticator(NativeAuthenticator):
          """NativeAuthenticator whose admins' accounts come from the files, never from sign-up."""

          admin_passwords = ADMIN_PASSWORDS

          def __init__(self, **kwargs):
              super().__init__(**kwargs)
              for name in sorted(self.admin_users):
                  file = Path(self.admin_passwords, name)
                  try:
                      password = file.read_text().strip()
                  except OSError as error:
                      raise SystemExit(
                          f"admin {name!r} has no password file {file} ({error.strerror}): "
                          "see classroom/README.md"
                      ) from None
                  if not self.is_password_strong(password):
                      raise SystemExit(
                          f"the password in {file} is too weak: at least "
                          f"{self.minimum_password_length} characters, not a common password"
                      )
                  hashed = bcrypt.hashpw(password.encode(), bcrypt.gensalt())
                  account = self.get_user(name)
                  if account is None:
                      self.db.add(UserInfo(username=name, password=hashed, is_authorized=True))
                  else:  # also takes back a name someone signed up under before this hub
                      account.password = hashed
                      account.is_authorized = True
                      account.has_2fa = False
                  self.db.commit()

          def create_user(self, username, password, **kwargs):
              if self.normalize_username(username) in self.admin_users:
                  return None  # refused (the form finds the account first: "taken")
              return super().create_user(username, password, **kwargs)


      # c, the hub's configuration, is defined where both run this code; get_config is not the
      # same function in both (in Zero to JupyterHub's extraConfig it reads the chart's values)
      c.JupyterHub.authenticator_class = SplinelabAuthenticator  # noqa: F821
  services:
    # ngshare, nbgrader's exchange on Kubernetes (its own chart, classroom/README.md): the
    # chart generates the service's token and keeps it in the Secret "hub", under the key
    # hub.services.ngshare.apiToken, where ngshare's install reads it
    ngshare:
      url: http://ngshare:8080
      oauth_no_confirm: true
  # a lecture: the whole class may arrive in the same minute
  concurrentSpawnLimit: 200
  activeServerLimit: 600

singleuser:
  # built from binder/ by repo2docker (classroom/README.md) at this release of splinelab,
  # with nbgitpuller, nbgrader and ngshare's exchange; the tag is the project's version
  image:
    name: registry.example.edu/splinelab/singleuser
    tag: "0.1.0"
  # the home is the student's own volume, which hides the lessons in the image: at every
  # start nbgitpuller puts this release's lessons into ~/splinelab (the first time a
  # clone, later a merge that keeps the student's edits); a branch, not the tag, since
  # nbgitpuller updates from origin/<branch>. A failed pull (GitHub unreachable) still
  # starts the server with what the student had.
  lifecycleHooks:
    postStart:
      exec:
        command:
          - sh
          - -c
          - >-
            gitpuller https://github.com/splinelab/splinelab release/0.1.0 "$HOME/splinelab"
            || echo "nbgitpuller: the lessons were not updated" >&2
  defaultUrl: /lab
  startTimeout: 300
  # nbgrader in every pod talks to ngshare, as the course splinelab
  extraFiles:
    nbgrader-config:
      mountPath: /etc/jupyter/nbgrader_config.py
      stringData: |
        from ngshare_exchange import configureExchange

        c = get_config()
        configureExchange(c, "http://ngshare:8080/services/ngshare")
        c.CourseDirectory.course_id = "splinelab"
  # measured: a student who has run a whole lesson (server + kernel, 9 live figures)
  # uses 244 MB (median of 21), 273 MB at most while the lesson runs
  memory:
    guarantee: 512M  # what the scheduler reserves: the lesson and room to experiment
    limit: 1G  # past this the student's kernel is restarted, nobody else is touched
  cpu:
    guarantee: 0.1
    limit: 1
  # one thread of numpy's linear algebra per kernel, as on the single server: a pod sees
  # every core of its node, and a thread per core under a limit of one CPU only waits
  extraEnv:
    OPENBLAS_NUM_THREADS: "1"
    OMP_NUM_THREADS: "1"
    MKL_NUM_THREADS: "1"
  storage:
    type: dynamic
    capacity: 2Gi
  networkPolicy:
    enabled: true
    # the students' pods may reach ngshare (and, as always, the hub and the internet),
    # not the rest of the cluster's private addresses
    egress:
      - to:
          - podSelector:
              matchLabels:
                app.kubernetes.io/name: ngshare
        ports:
          - port: 8080
            protocol: TCP

# stop servers nobody used for an hour (as classroom/jupyterhub_config.py does)
cull:
  enabled: true
  timeout: 3600
  every: 600

scheduling:
  # pack students onto as few nodes as possible, so that idle nodes can be removed
  userScheduler:
    enabled: true
  podPriority:
    enabled: true
  # before a lecture set replicas to the class size: placeholder pods make the cluster
  # autoscaler add the nodes in advance; real students evict them and start at once
  userPlaceholder:
    enabled: true
    replicas: 0
  corePods:
    nodeAffinity:
      matchNodePurpose: prefer
  userPods:
    nodeAffinity:
      matchNodePurpose: prefer

# the single-user image on every node before anyone needs it
prePuller:
  hook:
    enabled: true
  continuous:
    enabled: true
