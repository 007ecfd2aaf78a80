"""The Docker image, built and run with buildah as /work/shared/notes/containers.md measured.

No Docker engine and no registry here: the Dockerfile's base (debian:SUITE-slim) is made by
debootstrap from the mirror apt already uses, slimmed as the official -slim images are, and
kept between runs in BASE_CACHE (debootstrap is the slow part); `buildah bud --from` puts
it in place of the FROM image, so the real name is never shadowed. The host's CA bundle and
pip configuration reach the build as read-only volumes (a network that re-signs TLS), never
the image. Then the image runs `mmode analyze` and `mmode check` on mounted folders as
its own user, uid 10001.
"""

import configparser
import contextlib
import fcntl
import hashlib
import json
import os
import re
import shutil
import subprocess
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from conftest import HEAVY_SPECS, ROOT

# One pytest-xdist worker builds the image (module-scoped fixture) for all three.
pytestmark = [pytest.mark.slow, pytest.mark.singular, pytest.mark.xdist_group("docker")]

BASE_CACHE = Path(os.environ.get("MMODE_TEST_BASE_CACHE", "/var/cache/mmode-test-base"))
UID = 10001
PATH = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"
KEYRING = Path("/usr/share/keyrings/debian-archive-keyring.gpg")
CA_BUNDLE = Path("/etc/ssl/certs/ca-certificates.crt")
PIP_CONF = Path("/etc/pip.conf")
# The build sees a copy of both in one read-only folder where pip looks for its site-wide
# configuration: not over /etc/ssl/certs, which the ca-certificates package (pulled by
# python3-venv) rewrites, and all buildah leaves behind is the empty mount point. Only the
# site-wide pip file: the user and XDG ones here name this machine's wheel folders and
# constraint files, which do not exist inside the build.
PIP_INSIDE = "/etc/xdg/pip"
# What the official -slim images leave out (debuerreotype --slimify), so that sizes
# measured here are the ones a Docker user gets.
SLIM_DPKG_CFG = """\
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/info/*
path-exclude /usr/share/linda/*
path-exclude /usr/share/lintian/overrides/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
path-exclude /usr/share/man/*
"""
# What .dockerignore lets into /src; the build's own output must not stay there either.
SOURCES = {"pyproject.toml", "README.md", "cli", "templates", "mechanisms"}
LEFTOVERS = re.compile(r"^(\.git|build|dist|.*\.egg-info|\.pytest_cache|__pycache__|"
                       r"\.?venv.*|.*\.py[co])$")


def _run(argv, timeout=900, check=True, **kwargs):
    result = subprocess.run(argv, capture_output=True, text=True, timeout=timeout, **kwargs)
    if check and result.returncode != 0:
        pytest.fail(f"{' '.join(map(str, argv))} exited {result.returncode}:\n"
                    f"{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return result


def base_suite() -> str:
    """The Debian suite of the Dockerfile's FROM image (debian:SUITE-slim)."""
    text = (ROOT / "Dockerfile").read_text()
    match = re.search(r"^FROM debian:([a-z]+)-slim\s*$", text, re.MULTILINE)
    assert match, "the Dockerfile must start FROM debian:SUITE-slim"
    return match.group(1)


def _deb_sources():
    """(URI, suites) of every enabled `deb` entry in apt's sources, one-line and deb822."""
    folder = Path("/etc/apt/sources.list.d")
    lists = [Path("/etc/apt/sources.list"), *sorted(folder.glob("*.list"))]
    for path in filter(Path.is_file, lists):
        for line in path.read_text().splitlines():
            words = re.sub(r"\[[^]]*\]", " ", line.split("#")[0]).split()
            if len(words) >= 3 and words[0] == "deb":
                yield words[1], [words[2]]
    for path in sorted(folder.glob("*.sources")):
        for stanza in re.split(r"\n\s*\n", path.read_text()):
            fields = {}
            for line in stanza.splitlines():
                if line and not line[0].isspace() and not line.startswith("#") and ":" in line:
                    key, _, value = line.partition(":")
                    fields[key.strip().lower()] = value.split()
            if "deb" in fields.get("types", []) and fields.get("enabled", ["yes"]) != ["no"]:
                for uri in fields.get("uris", []):
                    yield uri, fields.get("suites", [])


def apt_mirror(suite: str):
    """The mirror apt uses for SUITE: the only one reachable on these machines."""
    if os.environ.get("MMODE_TEST_MIRROR"):
        return os.environ["MMODE_TEST_MIRROR"]
    for uri, suites in _deb_sources():
        if suite in suites and re.match(r"(https?|file):/", uri):
            return uri
    return None


def unavailable(reason: str):
    """Skip here; under CI, which installs buildah and debootstrap (.ci/run), fail instead,
    so that a green CI means the image was built and run."""
    if os.environ.get("CI"):
        pytest.fail(f"the Docker test cannot run in CI: {reason}")
    pytest.skip(reason)


def _why_not():
    if os.geteuid() != 0:
        return "buildah with --isolation chroot needs root here (no subuid set-up)"
    if not shutil.which("buildah"):
        return "buildah is not installed (apt-get install buildah debootstrap)"
    return None


@contextlib.contextmanager
def _locked(folder: Path):
    """One debootstrap at a time per cache, across concurrent test runs."""
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        yield


def _image_exists(name: str) -> bool:
    return _run(["buildah", "inspect", "--type", "image", name], check=False).returncode == 0


def _slim(rootfs: Path) -> None:
    """Remove what SLIM_DPKG_CFG keeps out of later packages. Links are removed, never
    followed: an absolute one would lead out of the rootfs, onto this machine's files."""
    (rootfs / "etc/dpkg/dpkg.cfg.d/docker-slim").write_text(SLIM_DPKG_CFG)
    keep = {"copyright", "locale.alias"}
    for folder in ("usr/share/doc", "usr/share/info", "usr/share/linda",
                   "usr/share/lintian/overrides", "usr/share/locale", "usr/share/man",
                   "var/lib/apt/lists", "var/cache/apt"):
        top = rootfs / folder
        if top.is_symlink() or not top.is_dir():
            continue
        for parent, _, files in os.walk(top):  # followlinks=False
            for name in set(files) - keep:
                os.unlink(os.path.join(parent, name))


def _debootstrap_tar(suite: str, mirror: str, tar: Path) -> None:
    rootfs = BASE_CACHE / f"{suite}-rootfs"
    keyring = [f"--keyring={KEYRING}"] if KEYRING.is_file() else []
    for attempt in (1, 2):  # one retry: a dropped download must not turn CI red
        shutil.rmtree(rootfs, ignore_errors=True)
        made = _run(["debootstrap", "--variant=minbase", *keyring, suite, rootfs, mirror],
                    timeout=1800, check=attempt == 2)
        if made.returncode == 0:
            break
    _slim(rootfs)
    partial = tar.with_suffix(".partial")
    _run(["tar", "-C", rootfs, "--numeric-owner", "-cf", partial, "."])
    partial.rename(tar)  # a killed run leaves no half tar behind to be trusted
    shutil.rmtree(rootfs)


def base_image(suite: str) -> str:
    """The stand-in for debian:SUITE-slim, made once and kept (tar in BASE_CACHE)."""
    name = f"localhost/mmode-test-base:{suite}"
    mirror = apt_mirror(suite)
    with _locked(BASE_CACHE):
        if _image_exists(name):
            return name
        if mirror is None:
            unavailable(f"no `deb` entry for {suite} in apt's sources to debootstrap from "
                        "(set MMODE_TEST_MIRROR)")
        tar = BASE_CACHE / f"{suite}-minbase-{hashlib.sha256(mirror.encode()).hexdigest()[:12]}.tar"
        if not tar.is_file():
            if not shutil.which("debootstrap"):
                unavailable("debootstrap is not installed (apt-get install debootstrap) "
                            f"and no base rootfs is cached in {BASE_CACHE}")
            _debootstrap_tar(suite, mirror, tar)
        box = _run(["buildah", "from", "scratch"]).stdout.strip()
        try:
            _run(["buildah", "add", box, tar, "/"])
            _run(["buildah", "config", "--env", f"PATH={PATH}", box])
            _run(["buildah", "commit", "--rm", box, name])
        except BaseException:
            _run(["buildah", "rm", box], check=False)
            raise
    return name


def _build_volumes(folder: Path):
    """Read-only volumes that let pip through a TLS-re-signing network; never in the image."""
    conf = configparser.ConfigParser(interpolation=None)
    if PIP_CONF.is_file():
        conf.read(PIP_CONF)
    if CA_BUNDLE.is_file():
        shutil.copyfile(CA_BUNDLE, folder / "host-ca.crt")
        if not conf.has_section("global"):
            conf.add_section("global")
        conf.set("global", "cert", f"{PIP_INSIDE}/host-ca.crt")
    if not conf.sections():
        return []
    with open(folder / "pip.conf", "w") as out:
        conf.write(out)
    return [f"--volume={folder}:{PIP_INSIDE}:ro"]


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    """The image built from this checkout; removed afterwards (the base stays)."""
    reason = _why_not()
    if reason:
        unavailable(reason)
    suite = base_suite()
    started = time.monotonic()
    base = base_image(suite)
    based = time.monotonic()
    name = f"localhost/mmode-test:{os.getpid()}"
    log = tmp_path_factory.mktemp("build") / "build.log"
    volumes = _build_volumes(tmp_path_factory.mktemp("pip"))
    with open(log, "w") as out:
        built = subprocess.run(
            ["buildah", "bud", "--isolation", "chroot", "--pull=never", f"--from={base}",
             *volumes, "-t", name, str(ROOT)],
            stdout=out, stderr=subprocess.STDOUT, timeout=1800)
    if built.returncode != 0:
        pytest.fail(f"buildah bud exited {built.returncode}:\n{log.read_text()[-4000:]}")
    print(f"\nbase image {base}: {based - started:.0f} s, "
          f"build: {time.monotonic() - based:.0f} s")
    yield name
    _run(["buildah", "rmi", name], check=False)


@contextlib.contextmanager
def container(image_name):
    box = _run(["buildah", "from", "--pull=never", image_name]).stdout.strip()
    try:
        yield box
    finally:
        _run(["buildah", "rm", box], check=False)


def run_in(box, *argv, volumes=(), timeout=900):
    """`buildah run` does not apply ENTRYPOINT: the command is given in full."""
    mounts = [f"--volume={host}:{inside}" for host, inside in volumes]
    return _run(["buildah", "run", "--isolation", "chroot", *mounts, box, "--", *argv],
                timeout=timeout, check=False)


def test_image_holds_the_sources_and_examples_and_nothing_else(image):
    with container(image) as box:
        top = Path(_run(["buildah", "mount", box]).stdout.strip())
        try:
            src = top / "src"
            assert {p.name for p in src.iterdir()} == SOURCES
            leftovers = [str(p.relative_to(top)) for p in src.rglob("*") if LEFTOVERS.match(p.name)]
            assert leftovers == []
            assert sorted(p.name for p in (top / "src/mechanisms").iterdir()) == \
                sorted(p.name for p in (ROOT / "mechanisms").iterdir())
            assert not (top / "root/.cache").exists()
            assert list((top / PIP_INSIDE.lstrip("/")).glob("*")) == []  # build volume only
            assert list((top / "var/lib/apt/lists").glob("*Packages*")) == []
            assert os.readlink(top / "usr/local/bin/mmode") == "/opt/mmode/bin/mmode"
        finally:
            _run(["buildah", "umount", box], check=False)
    config = json.loads(_run(["buildah", "inspect", "--type", "image", image]).stdout)
    oci = config["OCIv1"]["config"]
    assert (oci["User"], oci["Entrypoint"]) == ("mmode", ["mmode"])
    size = _run(["buildah", "images", "--format", "{{.Size}}", image]).stdout.strip()
    print(f"\nimage size: {size}")


def test_analyze_runs_as_the_image_user_on_a_mounted_spec(image):
    spec = ROOT / "mechanisms" / "slider-crank-two-circles.yaml"
    expected = yaml.safe_load(spec.read_text())["expected"]  # the paper's Sec. 3.1
    with container(image) as box:
        whoami = run_in(box, "id", "-u")
        assert whoami.stdout.strip() == str(UID), whoami.stderr
        result = run_in(box, "mmode", "analyze", "--format", "json", f"/data/{spec.name}",
                        volumes=[(spec.parent, "/data:ro")])
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert len(report["modes"]) == expected["modes"]
    assert [m["dimension"] for m in report["modes"]] == expected["mode_dimensions"]
    assert len(report["singular_points"]) == expected["singular_points"]


def test_check_passes_on_the_mounted_mechanisms_and_writes_junit(image, tmp_path):
    # The library but its three heavy mechanisms (about 2.5 min of the container's
    # time): .ci/run checks the whole library with the same Debian Singular after the
    # tests, and the golden tests check those three.
    data = tmp_path / "data"
    data.mkdir()
    data.chmod(0o755)  # the image's user reads it, whatever the umask
    specs = [p for p in sorted((ROOT / "mechanisms").glob("*.yaml")) if p.stem not in HEAVY_SPECS]
    for spec in specs:
        shutil.copy(spec, data / spec.name)
    out = tmp_path / "out"
    out.mkdir()
    os.chown(out, UID, UID)
    with container(image) as box:
        exists = run_in(box, "mmode", "check", "--help")
        assert exists.returncode == 0, exists.stderr
        result = run_in(box, "mmode", "check", "/data", "--junit", "/out/junit.xml",
                        volumes=[(data, "/data:ro"), (out, "/out")])
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    junit = out / "junit.xml"
    assert junit.stat().st_uid == UID  # written by the image's user, not root
    cases = list(ET.parse(junit).iter("testcase"))
    assert len(cases) == len(specs) == \
        len(list((ROOT / "mechanisms").glob("*.yaml"))) - len(HEAVY_SPECS)
    assert [c for c in cases if c.find("failure") is not None or c.find("error") is not None] == []
