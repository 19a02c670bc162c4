# The shared mesh store: one Redis used as a bounded cache (no persistence). Past maxmemory
# it evicts the least recently used meshes; a render of an evicted id is a 404 and the
# client uploads again. For durability or HA use a managed Redis and point
# INKMESH_MESH_STORE at it instead.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: inkmesh-redis
  labels:
    app.kubernetes.io/name: inkmesh
    app.kubernetes.io/component: mesh-store
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: inkmesh
      app.kubernetes.io/component: mesh-store
  template:
    metadata:
      labels:
        app.kubernetes.io/name: inkmesh
        app.kubernetes.io/component: mesh-store
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: redis
          image: docker.io/library/redis:7.2-bookworm
          args: ["redis-server", "--maxmemory", "1gb", "--maxmemory-policy", "allkeys-lru",
                 "--save", "", "--appendonly", "no", "--protected-mode", "no"]
          ports:
            - name: redis
              containerPort: 6379
              protocol: TCP
          readinessProbe:
            exec:
              command: ["redis-cli", "ping"]
            periodSeconds: 5
            timeoutSeconds: 2
          livenessProbe:
            tcpSocket:
              port: redis
            periodSeconds: 10
            timeoutSeconds: 2
          resources:
            requests:
              cpu: 100m
              memory: 1200Mi
            limits:
              # maxmemory (1 GiB) plus Redis's own overhead and fragmentation.
              memory: 1536Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          emptyDir: {}
---
apiVersion: v1
kind: Service
metadata:
  name: inkmesh-redis
  labels:
    app.kubernetes.io/name: inkmesh
    app.kubernetes.io/component: mesh-store
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: inkmesh
    app.kubernetes.io/component: mesh-store
  ports:
    - name: redis
      port: 6379
      targetPort: redis
      protocol: TCP
