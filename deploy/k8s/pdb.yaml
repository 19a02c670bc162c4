# Keep one replica serving through node drains.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: inkmesh
  labels:
    app.kubernetes.io/name: inkmesh
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: inkmesh
      app.kubernetes.io/component: api
