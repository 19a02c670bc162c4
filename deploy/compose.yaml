# inkmesh scaled out on one host: two replicas sharing a Redis mesh store, nginx in front.
#
#   docker compose -f deploy/compose.yaml up --build      (or: podman-compose ...)
#   curl -s localhost:8080/readyz
#
# An upload to one replica renders on the other: the meshes live in Redis, bounded by its
# maxmemory with LRU eviction (and a 7-day sliding TTL per mesh). See README.md, "Deploying".
name: inkmesh

services:
  redis:
    image: docker.io/library/redis:7.2-bookworm
    # A cache, not a database: no persistence; past 1 GiB the least recently used meshes go.
    command: ["redis-server", "--maxmemory", "1gb", "--maxmemory-policy", "allkeys-lru",
              "--save", "", "--appendonly", "no"]
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  inkmesh:
    build:
      context: ..
      dockerfile: Dockerfile
    image: localhost/inkmesh:latest
    deploy:
      replicas: 2
      resources:
        limits:
          cpus: "2"
          memory: 3g
    environment:
      INKMESH_MESH_STORE: redis://redis:6379/0
      INKMESH_MESH_STORE_TTL_S: "604800"
      INKMESH_WORKERS: "2"
      INKMESH_LLVMPIPE_THREADS: "1"
      INKMESH_WORKER_MEMORY_MB: "1024"
      INKMESH_MAX_UPLOAD_BYTES: "67108864"
      INKMESH_RENDER_TIMEOUT_S: "30"
      INKMESH_SHUTDOWN_GRACE_S: "20"
    # More than INKMESH_SHUTDOWN_GRACE_S: in-flight renders finish before the kill.
    stop_grace_period: 30s
    expose: ["8000"]
    depends_on:
      redis:
        condition: service_healthy
    restart: unless-stopped

  nginx:
    image: docker.io/library/nginx:1.27-bookworm
    ports: ["8080:8080"]
    volumes:
      - ./nginx.conf:/etc/nginx/conf.d/default.conf:ro
    depends_on:
      inkmesh:
        condition: service_healthy
    restart: unless-stopped
