# Rendering is CPU-bound (llvmpipe): scale on CPU use of the 2-CPU request.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: inkmesh
  labels:
    app.kubernetes.io/name: inkmesh
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: inkmesh
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Pods
          value: 2
          periodSeconds: 30
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 60
