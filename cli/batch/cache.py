"""The cache of finished analyses: entries that cannot decide a verdict.

A cache folder may be writable by others than the user reading it (a shared
``--cache-dir``, the README's Dask set-up, a CI cache restored from an artifact), and
its keys are hashes of public data: anyone could write the entry a spec will be read
from.  So each entry is authenticated: its first line holds an HMAC-SHA256 of its key
and its text under a secret of this user's, kept outside every cache folder
(``$XDG_CONFIG_HOME/mmode/cache-key``, else ``~/.config/mmode/cache-key``, mode 0600).
Someone who can write the cache but not read that file cannot make an entry this user
accepts; checking the entries' owner and mode instead would refuse every entry of a
cache shared on purpose, and trust any file this user was made to copy in.

An entry is read only if it is a regular file (no FIFO to block on, no link to
/dev/zero), of at most MAX_ENTRY_BYTES, authenticated, JSON of a bounded depth, and an
mmode report of the current schema that is complete.  Anything else is a miss: the spec
is recomputed and the entry overwritten; the caller says one warning line.
"""

from __future__ import annotations

import functools
import hashlib
import hmac
import json
import os
import re
import secrets
import stat
from pathlib import Path

MAX_ENTRY_BYTES = 64 << 20  # as `mmode report` reads: no report mmode writes is larger
MAX_DEPTH = 64  # a report nests about 8 deep
HEADER = "mmode-cache-entry 1 "
SECRET_BYTES = 32


class CacheUnusable(Exception):
    """No secret can be had (an unwritable home, a key file of unsafe mode): the cache
    is neither read nor written."""


class EntryIgnored(Exception):
    """An entry that exists but is not taken (its message says why)."""


def secret_path() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or os.path.join(os.path.expanduser("~"), ".config")
    return Path(base) / "mmode" / "cache-key"


def user_secret() -> bytes:
    """This user's cache secret, made on first use; CacheUnusable if it cannot be."""
    return _secret(str(secret_path()))


@functools.lru_cache(maxsize=None)
def _secret(path: str) -> bytes:
    try:
        return _read_secret(path)
    except FileNotFoundError:
        pass
    try:
        os.makedirs(os.path.dirname(path), mode=0o700, exist_ok=True)
        tmp = f"{path}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o600)
        try:
            os.write(fd, secrets.token_hex(SECRET_BYTES).encode() + b"\n")
            os.fsync(fd)
        finally:
            os.close(fd)
        try:  # link, not rename: of two batches making it at once, the first one's wins
            os.link(tmp, path)
        except FileExistsError:
            pass
        finally:
            os.unlink(tmp)
        return _read_secret(path)
    except OSError as e:
        raise CacheUnusable(f"cannot make the cache key {path}: {e.strerror or e}") from None


def _read_secret(path: str) -> bytes:
    fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode) or info.st_uid != os.geteuid() \
                or info.st_mode & 0o077:
            raise CacheUnusable(f"the cache key {path} is not a file of this user's that "
                                "only they can read (mode 0600): not used")
        text = os.read(fd, 4 * SECRET_BYTES).decode("ascii", errors="replace").strip()
    finally:
        os.close(fd)
    if len(text) != 2 * SECRET_BYTES or any(c not in "0123456789abcdef" for c in text):
        raise CacheUnusable(f"the cache key {path} is not one mmode made: not used")
    return bytes.fromhex(text)


def _mac(secret: bytes, key: str, body: bytes) -> str:
    # The key is signed too: an entry moved to another spec's name is not that spec's.
    return hmac.new(secret, key.encode() + b"\n" + body, hashlib.sha256).hexdigest()


def entry_text(secret: bytes, key: str, report: dict) -> str:
    body = json.dumps(report, sort_keys=True)
    return HEADER + _mac(secret, key, body.encode()) + "\n" + body


def read_entry(path: Path, key: str, secret: bytes) -> dict | None:
    """The report cached at ``path`` under ``key``: None if there is none, EntryIgnored
    if there is one that is not taken."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        return None
    except OSError as e:
        raise EntryIgnored(f"cannot read it: {e.strerror or e}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise EntryIgnored("not a regular file")
        if info.st_size > MAX_ENTRY_BYTES:
            raise EntryIgnored(f"larger than {MAX_ENTRY_BYTES >> 20} MiB")
        raw = read_at_most(fd, MAX_ENTRY_BYTES + 1)
    except OSError as e:
        raise EntryIgnored(f"cannot read it: {e.strerror or e}") from None
    finally:
        os.close(fd)
    if len(raw) > MAX_ENTRY_BYTES:
        raise EntryIgnored(f"larger than {MAX_ENTRY_BYTES >> 20} MiB")
    header, _, body = raw.partition(b"\n")
    mac = header[len(HEADER):].decode("ascii", errors="replace")
    if not header.startswith(HEADER.encode()) or \
            not hmac.compare_digest(mac, _mac(secret, key, body)):
        raise EntryIgnored("not written by this user's mmode (its authentication fails)")
    return parse_report(body)


def read_at_most(fd: int, size: int) -> bytes:
    """At most ``size`` bytes from ``fd`` (a file mmode reads back is untrusted)."""
    chunks, left = [], size
    while left > 0:
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            break
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def complete(report: dict | None) -> bool:
    """Whether a report holds everything an unbounded run would (only those are
    cached): status ok, nothing under not_computed, no failed extra, no modular
    value left unconfirmed by its bounded exact run."""
    if not report or report.get("status") != "ok" or report.get("message") \
            or report.get("not_computed"):
        return False
    return not any(i.get("modular_primes") and i.get("confirmed") is None
                   for p in report.get("singular_points", [])
                   for i in p.get("intersection_multiplicities") or [])


def parse_report(body: bytes) -> dict:
    """A complete report of this schema from an entry's JSON, else EntryIgnored."""
    from mmode.errors import BadOption
    from mmode.report.document import from_json
    if json_depth(body) > MAX_DEPTH:
        raise EntryIgnored(f"nested deeper than {MAX_DEPTH}")
    try:
        data = json.loads(body.decode("utf-8"), parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError, RecursionError) as e:
        raise EntryIgnored(f"not JSON ({e})") from None
    try:
        from_json(data, "the entry")
    except BadOption as e:
        raise EntryIgnored(str(e)) from None
    except (KeyError, TypeError, ValueError, AttributeError, IndexError,
            RecursionError) as e:  # a shape from_json's checks let by (modes: 3)
        raise EntryIgnored(f"not a complete mmode analysis report ({type(e).__name__}: "
                           f"{e})") from None
    if not complete(data):
        raise EntryIgnored("not a complete report")
    return data


_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"', re.DOTALL)
_NOT_BRACKETS = bytes(b for b in range(256) if b not in b"[]{}")


def json_depth(text: bytes) -> int:
    """How deep the arrays and objects of JSON text nest (brackets inside strings not
    counted), without parsing it: the parser's recursion must not meet a deep one."""
    depth = deepest = 0
    for byte in _STRING.sub(b"", text).translate(None, _NOT_BRACKETS):
        depth += 1 if byte in (0x5B, 0x7B) else -1
        deepest = max(deepest, depth)
    return deepest


def _no_constant(name: str):
    raise ValueError(f"{name} is no number a report holds")
