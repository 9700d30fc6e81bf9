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
