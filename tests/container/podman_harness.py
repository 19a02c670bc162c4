"""Rootful podman where no Docker engine runs: configuration, a local base image, builds.

What works on a plain Debian machine (the CI machine included):

- ``apt-get install podman buildah runc debootstrap``;
- a ``containers.conf`` (through ``CONTAINERS_CONF``) with host networking, runc and the
  cgroupfs manager, and explicit ulimits (the defaults ask for more than a nested
  environment grants);
- no registry: the base image is ``debootstrap --variant=minbase bookworm`` from the
  machine's own apt mirror, ``podman import``-ed under a tag keyed by a hash of its inputs,
  and kept: later runs reuse it, and podman's layer cache keeps the dependency layer;
- the machine's extra CA certificates (``/usr/local/share/ca-certificates``) copied into the
  base, so ``pip`` inside the build trusts a TLS-inspecting egress proxy.

This is test scaffolding; the Dockerfile knows nothing of it.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import httpx

REPO = Path(__file__).resolve().parents[2]
PACKAGES = ["podman", "buildah", "runc", "debootstrap", "debian-archive-keyring"]
SUITE = "bookworm"
DEFAULT_MIRROR = "http://deb.debian.org/debian"
CA_DIR = Path("/usr/local/share/ca-certificates")
RECIPE = "1"  # bump to rebuild every cached base image

CONTAINERS_CONF = """\
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]
netns = "host"

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
"""


class PodmanError(AssertionError):
    """A podman (or debootstrap) command failed; the message has its output."""


def cache_dir() -> Path:
    """``/var/cache/inkmesh`` as root, else ``~/.cache/inkmesh``."""
    root = Path("/var/cache/inkmesh") if os.geteuid() == 0 else Path.home() / ".cache" / "inkmesh"
    root.mkdir(parents=True, exist_ok=True)
    return root


def podman_env() -> dict[str, str]:
    conf = cache_dir() / "containers.conf"
    if not conf.exists() or conf.read_text() != CONTAINERS_CONF:
        conf.write_text(CONTAINERS_CONF)
    return {**os.environ, "CONTAINERS_CONF": str(conf)}


def run(cmd: list[str], *, timeout: float = 600, check: bool = True, **kwargs: object) -> subprocess.CompletedProcess[str]:
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,  # type: ignore[call-overload]
                          env=podman_env(), **kwargs)
    if check and done.returncode:
        raise PodmanError(f"`{' '.join(cmd)}` exited {done.returncode}\n--- stdout\n"
                          f"{done.stdout[-4000:]}\n--- stderr\n{done.stderr[-4000:]}")
    result: subprocess.CompletedProcess[str] = done
    return result


def podman(*args: str, timeout: float = 600, check: bool = True) -> subprocess.CompletedProcess[str]:
    return run(["podman", *args], timeout=timeout, check=check)


def apt_mirror() -> str:
    """The first Debian mirror of the machine's apt sources that serves ``SUITE``."""
    texts: list[str] = []
    for path in [Path("/etc/apt/sources.list"), *sorted(Path("/etc/apt/sources.list.d").glob("*"))]:
        if path.suffix in (".list", ".sources") and path.is_file():
            texts.append(path.read_text(errors="replace"))
    for text in texts:
        for stanza in re.split(r"\n\s*\n", text):  # deb822 .sources
            fields = dict(re.findall(r"^(\w[\w-]*):\s*(.*)$", stanza, re.M))
            if "deb" in fields.get("Types", "").split() and SUITE in fields.get("Suites", "").split():
                uri = fields.get("URIs", "").split()
                if uri and "security" not in uri[0]:
                    return uri[0].rstrip("/")
        for line in text.splitlines():  # one-line .list
            match = re.match(r"^deb\s+(?:\[[^]]*\]\s+)?(\S+)\s+(\S+)", line.strip())
            if match and match.group(2) == SUITE and "security" not in match.group(1):
                return match.group(1).rstrip("/")
    return DEFAULT_MIRROR


def extra_cas() -> list[Path]:
    return sorted(p for p in CA_DIR.glob("*") if p.is_file()) if CA_DIR.is_dir() else []


def base_tag() -> str:
    """``localhost/inkmesh-test-base:bookworm-<hash of mirror, CAs and recipe>``."""
    h = hashlib.sha256(f"{RECIPE}\0{SUITE}\0minbase\0{apt_mirror()}".encode())
    for ca in extra_cas():
        h.update(ca.name.encode() + b"\0" + ca.read_bytes())
    return f"localhost/inkmesh-test-base:{SUITE}-{h.hexdigest()[:12]}"


@contextmanager
def _locked(name: str) -> Iterator[None]:
    """One process at a time (parallel test runs of other checkouts share the cache)."""
    with open(cache_dir() / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def ensure_base_image() -> tuple[str, bool]:
    """The base image's tag, made if missing; and whether it was made now."""
    tag = base_tag()
    with _locked("base-image"):
        if podman("image", "exists", tag, check=False).returncode == 0:
            return tag, False
        work = Path(tempfile.mkdtemp(prefix="rootfs-", dir=cache_dir()))
        try:
            rootfs = work / "rootfs"
            run(["debootstrap", "--variant=minbase", SUITE, str(rootfs), apt_mirror()], timeout=1200)
            cas = extra_cas()
            if cas:
                (rootfs / CA_DIR.relative_to("/")).mkdir(parents=True, exist_ok=True)
                for ca in cas:
                    shutil.copy2(ca, rootfs / CA_DIR.relative_to("/") / ca.name)
            for debris in ("var/cache/apt/archives", "var/lib/apt/lists"):
                for path in (rootfs / debris).glob("*"):
                    if path.is_file():
                        path.unlink()
            tarball = work / "rootfs.tar"
            run(["tar", "-C", str(rootfs), "--numeric-owner", "-cf", str(tarball), "."], timeout=600)
            podman("import", "--change", "CMD [\"/bin/bash\"]", str(tarball), tag, timeout=600)
        finally:
            shutil.rmtree(work, ignore_errors=True)
    return tag, True


def build_image(context: Path, tag: str, base: str) -> None:
    """``podman build`` offline (the base is local), Docker format so HEALTHCHECK is kept."""
    podman("build", "--pull=never", "--format", "docker", "--layers", "--build-arg", f"BASE={base}",
           "-t", tag, "-f", str(context / "Dockerfile"), str(context), timeout=1800)


@dataclass(frozen=True)
class Image:
    tag: str
    base: str
    base_made: bool
    build_s: float


@dataclass(frozen=True)
class Container:
    name: str
    url: str

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=120)

    def logs(self) -> str:
        done = podman("logs", self.name, check=False)
        return done.stdout + done.stderr
