# The inkmesh pods. Readiness (/readyz) is 200 only once every render worker is started
# and warm, so a new pod gets traffic only when it can render; liveness (/healthz) only
# says the process answers. Sizes: see README.md ("Sizing").
apiVersion: apps/v1
kind: Deployment
metadata:
  name: inkmesh
  labels:
    app.kubernetes.io/name: inkmesh
    app.kubernetes.io/component: api
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: inkmesh
      app.kubernetes.io/component: api
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: inkmesh
        app.kubernetes.io/component: api
    spec:
      # = preStop sleep (5 s) + INKMESH_SHUTDOWN_GRACE_S (20 s) + 5 s to exit.
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: inkmesh
          image: inkmesh:0.1.0  # your registry's copy; kustomization.yaml can rewrite it
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          envFrom:
            - configMapRef:
                name: inkmesh
          env:
            - name: INKMESH_HOST
              value: 0.0.0.0
            - name: INKMESH_PORT
              value: "8000"
          ports:
            - name: http
              containerPort: 8000
              protocol: TCP
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 10
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          lifecycle:
            preStop:
              # Let the endpoints controller take the pod out of the Service before SIGTERM.
              exec:
                command: ["sleep", "5"]
          resources:
            # Measured (README.md, "Sizing"): API process ~140 MiB, each warm worker 220-450
            # MiB; a bunny toon render at 1024² takes ~0.2 s of one core. CPU is not limited
            # (throttling only adds latency); the HPA scales on its use of the request.
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              # 2 workers x INKMESH_WORKER_MEMORY_MB (1024) + the API process.
              memory: 2560Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            - name: home
              mountPath: /var/lib/inkmesh
            # The API keys (README.md, "API keys"): set INKMESH_API_KEYS_FILE in configmap.yaml
            # to /etc/inkmesh/keys.json to turn them on, after creating the Secret with
            # `kubectl create secret generic inkmesh-api-keys --from-file=keys.json`.
            - name: api-keys
              mountPath: /etc/inkmesh
              readOnly: true
      volumes:
        # Writable scratch for a read-only root: Python's and Mesa's temporary and cache files.
        - name: tmp
          emptyDir:
            sizeLimit: 256Mi
        - name: home
          emptyDir:
            sizeLimit: 256Mi
        - name: api-keys
          secret:
            secretName: inkmesh-api-keys
            optional: true  # no Secret: an empty directory, and keys stay off unless set
            defaultMode: 0440
