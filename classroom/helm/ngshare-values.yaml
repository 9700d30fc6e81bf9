# ngshare, nbgrader's exchange on Kubernetes (https://ngshare.readthedocs.io, the chart of
# github.com/LibreTexts/ngshare, helmchart/ngshare at v0.6.0): installed beside the hub,
# in the same namespace, after it. classroom/README.md ("Past one machine") has the steps;
# tests/test_classroom_helm.py checks these keys against that chart's values.yaml.
#
#   helm repo add ngshare https://libretexts.github.io/ngshare-helm-repo/
#   helm upgrade --install ngshare ngshare/ngshare --namespace splinelab \
#       --values classroom/helm/ngshare-values.yaml \
#       --set ngshare.hub_api_token="$(kubectl get secret hub --namespace splinelab \
#           -o jsonpath='{.data.hub\.services\.ngshare\.apiToken}' | base64 --decode)"
#
# The token is the one the jupyterhub chart generated for hub.services.ngshare: never
# written here, and the same on every upgrade.

ngshare:
  # who may create the course and name its instructors: the hub's admins (their accounts
  # come from the Secret splinelab-admins, nobody can sign up under these names)
  admins: [lecturer]
  # the hub of the jupyterhub chart in the same namespace (the chart's default)
  hub_api_url: http://hub:8081/hub/api

deployment:
  port: 8080  # the hub's service URL and the students' network policy use this port
  resources:
    requests:
      cpu: 100m
      memory: 128Mi
    limits:
      memory: 512Mi
  # one pod holds the volume: the old one stops before the new one starts
  strategy:
    type: Recreate

pvc:
  # the released assignments and every submission of a class of a few hundred
  storage: 5Gi
  # one ngshare pod: a volume any storage class provides
  accessModes: [ReadWriteOnce]
