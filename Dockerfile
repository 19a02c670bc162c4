# inkmesh: the HTTP service over headless OpenGL (EGL). Mesa's llvmpipe renders on the CPU;
# on an NVIDIA host with the NVIDIA Container Toolkit the same image renders on the GPU
# (glvnd picks the NVIDIA EGL vendor the toolkit mounts). See README.md, "Deploying".
#
#   docker build -t inkmesh .
#   docker run --rm -p 8000:8000 inkmesh
#
# BASE is any Debian bookworm image; the test suite builds from a locally imported one.
ARG BASE=debian:bookworm-slim

# ---- deps: a virtualenv with the dependencies, rebuilt only when pyproject.toml changes --
FROM ${BASE} AS deps
ENV DEBIAN_FRONTEND=noninteractive \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PYTHONDONTWRITEBYTECODE=1
SHELL ["/bin/bash", "-o", "pipefail", "-c"]
# DL3008 (unpinned apt packages), here and below: bookworm's point releases replace old
# versions in the archive, so a pinned version stops installing; the suite is the pin.
# hadolint ignore=DL3008
RUN apt-get update \
    && apt-get install -y --no-install-recommends ca-certificates python3 python3-venv \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY pyproject.toml ./
RUN python3 -m venv /opt/inkmesh \
    && python3 -c 'import tomllib; print("\n".join(tomllib.load(open("pyproject.toml", "rb"))["project"]["dependencies"]))' \
       > /tmp/requirements.txt \
    && /opt/inkmesh/bin/pip install -r /tmp/requirements.txt "setuptools>=68" \
    && rm /tmp/requirements.txt \
    && find /opt/inkmesh/lib -depth -type d -name tests -path "*/site-packages/*" -exec rm -rf {} +
# The package itself goes to /opt/inkmesh-app (its own, small layer in the final image),
# on the virtualenv's path through a .pth file.
RUN /opt/inkmesh/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' \
    | xargs -I{} sh -c 'echo /opt/inkmesh-app > {}/inkmesh-app.pth'

# ---- venv: the same virtualenv without pip and setuptools (an unchanged layer when the
# dependencies are unchanged, so the final image reuses it) -------------------------------
FROM deps AS venv
RUN /opt/inkmesh/bin/python -m pip uninstall -y -q setuptools pip

# ---- build: the package, from the source --------------------------------------------------
FROM deps AS build
COPY README.md ./
COPY api_schemas ./api_schemas
COPY renderer ./renderer
COPY service ./service
COPY shaders ./shaders
RUN /opt/inkmesh/bin/pip install -q --no-deps --no-build-isolation --target /opt/inkmesh-app . \
    && /opt/inkmesh/bin/python -c 'import importlib.metadata as m, renderer, service.app, shaders; print(m.version("inkmesh"))'

# ---- runtime: Python, the GL/EGL libraries, the virtualenv; no compiler, no pip ----------
FROM ${BASE}
ENV DEBIAN_FRONTEND=noninteractive
# libegl1, libgl1, libopengl0: glvnd's dispatch libraries (EGL, GL for moderngl, OpenGL for
# the raw stencil calls); libegl-mesa0 + libgl1-mesa-dri: Mesa's EGL vendor and llvmpipe.
# tini: PID 1 that forwards SIGTERM to uvicorn and reaps orphans.
# DL3008: the suite is the pin (as above).
# hadolint ignore=DL3008
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
       ca-certificates python3 tini libegl1 libgl1 libopengl0 libegl-mesa0 libgl1-mesa-dri \
    && rm -rf /var/lib/apt/lists/* /usr/share/man/* /usr/share/locale/* \
    && find /usr/share/doc -type f ! -name copyright -delete \
    && groupadd --system --gid 10001 inkmesh \
    && useradd --system --uid 10001 --gid 10001 --home-dir /var/lib/inkmesh --create-home \
       --shell /usr/sbin/nologin inkmesh
COPY --from=venv /opt/inkmesh /opt/inkmesh
COPY --from=build /opt/inkmesh-app /opt/inkmesh-app
# The web front end at / (web/dist is built and committed; see README.md, "The web front end").
COPY web/dist /opt/inkmesh-app/web/dist
ENV PATH=/opt/inkmesh-app/bin:/opt/inkmesh/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    PYTHONDONTWRITEBYTECODE=1 \
    NVIDIA_DRIVER_CAPABILITIES=graphics,compute,utility \
    INKMESH_HOST=0.0.0.0 \
    INKMESH_PORT=8000 \
    INKMESH_STORE_DIR=/var/lib/inkmesh/meshes \
    INKMESH_WEB_DIR=/opt/inkmesh-app/web/dist
USER 10001:10001
WORKDIR /var/lib/inkmesh
EXPOSE 8000
# uvicorn stops gracefully on SIGTERM: no new connections, in-flight renders get
# INKMESH_SHUTDOWN_GRACE_S; give the container at least that long to stop.
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=5s --start-period=120s --retries=3 \
    CMD ["python3", "-c", "import os, urllib.request; urllib.request.urlopen('http://127.0.0.1:' + os.environ.get('INKMESH_PORT', '8000') + '/healthz', timeout=4)"]
ENTRYPOINT ["/usr/bin/tini", "--", "inkmesh"]
CMD ["serve"]
