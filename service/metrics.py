"""Prometheus metrics, on a registry owned by one app (no global collectors)."""

from __future__ import annotations

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest

CONTENT_TYPE = "text/plain; version=0.0.4; charset=utf-8"
_LATENCY_BUCKETS = (0.01, 0.025, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.5, 5.0, 10.0, 30.0, 60.0)


class Metrics:
    """Every metric the service exports; ``render()`` is the /metrics body."""

    def __init__(self) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        r = self.registry
        self.requests = Counter("inkmesh_http_requests", "HTTP requests answered, by route template, method and status.",
                                ["route", "method", "status"], registry=r)
        self.render_seconds = Histogram("inkmesh_render_seconds", "Time a worker spent on a job (parse if needed, render, encode), by job kind.",
                                        ["kind"], buckets=_LATENCY_BUCKETS, registry=r)
        self.queue_wait_seconds = Histogram("inkmesh_queue_wait_seconds", "Time a job waited for a free worker.",
                                            buckets=_LATENCY_BUCKETS, registry=r)
        self.queue_depth = Gauge("inkmesh_queue_depth", "Jobs waiting for a free worker.", registry=r)
        self.workers_busy = Gauge("inkmesh_workers_busy", "Workers handling a job now.", registry=r)
        self.workers_ready = Gauge("inkmesh_workers_ready", "Workers started and warm.", registry=r)
        self.worker_restarts = Counter("inkmesh_worker_restarts", "Worker processes replaced, by reason (crash, timeout, start_failed).",
                                       ["reason"], registry=r)
        self.rejected = Counter("inkmesh_rejected", "Jobs refused, by reason (queue_full, queue_timeout, shutting_down; "
                                "quarantined: a job that crashed two workers, asked again within INKMESH_POISON_TTL_S).",
                                ["reason"], registry=r)
        self.job_retries = Counter("inkmesh_job_retries", "Jobs requeued once after their worker died from outside their deadline.",
                                   registry=r)
        self.quarantined = Counter("inkmesh_jobs_quarantined", "Jobs that crashed a second worker, their fingerprint quarantined.",
                                   registry=r)
        self.auth_failures = Counter("inkmesh_auth_failures", "Requests refused 401, by reason (missing, invalid).",
                                     ["reason"], registry=r)
        self.rate_limited = Counter("inkmesh_rate_limited", "Requests refused 429, by limit (requests: the budget; renders: the cap).",
                                    ["limit"], registry=r)
        self.mesh_parses = Counter("inkmesh_mesh_parses", "Meshes parsed and prepared by a worker (a cache miss).", registry=r)
        self.mesh_cache_hits = Counter("inkmesh_mesh_cache_hits", "Jobs whose worker already held the prepared mesh.", registry=r)
        self.store_bytes = Gauge("inkmesh_mesh_store_bytes", "Bytes held by the mesh store.", registry=r)
        self.store_meshes_uploaded = Counter("inkmesh_mesh_uploads", "POST /v1/meshes, by outcome (new, existing).",
                                             ["outcome"], registry=r)

        for kind in ("render", "stats"):  # export every series from the start, at zero
            self.render_seconds.labels(kind)
        for reason in ("crash", "timeout", "start_failed"):
            self.worker_restarts.labels(reason)
        for reason in ("queue_full", "queue_timeout", "shutting_down", "quarantined"):
            self.rejected.labels(reason)
        for reason in ("missing", "invalid"):
            self.auth_failures.labels(reason)
        for limit in ("requests", "renders"):
            self.rate_limited.labels(limit)
        for outcome in ("new", "existing"):
            self.store_meshes_uploaded.labels(outcome)

    def render(self) -> bytes:
        return generate_latest(self.registry)
