# Settings of every inkmesh pod (INKMESH_*; README.md, "Settings", lists them all).
apiVersion: v1
kind: ConfigMap
metadata:
  name: inkmesh
  labels:
    app.kubernetes.io/name: inkmesh
data:
  # Uploads land in the shared Redis, so any replica renders any uploaded mesh.
  INKMESH_MESH_STORE: redis://inkmesh-redis:6379/0
  INKMESH_MESH_STORE_TTL_S: "604800"
  # Two render workers per pod on two CPUs, one llvmpipe thread each: the most throughput
  # per core under load (bench/http_bench.py). Scale with replicas, not workers.
  INKMESH_WORKERS: "2"
  INKMESH_LLVMPIPE_THREADS: "1"
  INKMESH_WORKER_MEMORY_MB: "1024"
  INKMESH_QUEUE_DEPTH: "32"
  INKMESH_RENDER_TIMEOUT_S: "30"
  INKMESH_MAX_UPLOAD_BYTES: "67108864"
  # terminationGracePeriodSeconds in deployment.yaml = preStop sleep (5) + this + 5.
  INKMESH_SHUTDOWN_GRACE_S: "20"
  INKMESH_LOG_LEVEL: info
