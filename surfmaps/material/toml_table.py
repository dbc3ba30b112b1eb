"""Reading a TOML file into typed values: ``parse_toml`` (the one TOML parse of every reader:
one-line errors, also for binary files and deep nesting), ``_read_toml`` (bounded read, then
``parse_toml``) and ``_Table``, a table being read whose getters name the file and key path on
error (a MaterialError "FILE: KEY.PATH: problem"). ``_read_toml`` and ``_Table`` are private to
``surfmaps.material.records``, whose loaders use them.
"""

from __future__ import annotations

import difflib
import os
import tomllib

from surfmaps.errors import MaterialError, ReferenceNotFoundError
from surfmaps.files import formats, resources
from surfmaps.material.parameters import RANGES


class _Table:
    """A TOML table being read: typed getters that name the file and key path on error."""

    def __init__(self, data: dict, path: str, key_path: str, known: tuple[str, ...],
                 policy: resources.ResourcePolicy | None = None):
        self.data, self.path, self.key_path = data, path, key_path
        self.policy = policy or resources.policy_for(path)
        for key in data:
            if key not in known:
                close = difflib.get_close_matches(key, known, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else \
                    f" (known keys: {', '.join(known)})"
                raise self.error(key, f"unknown key{hint}")

    def key(self, key: str) -> str:
        return f"{self.key_path}.{key}" if self.key_path else key

    def error(self, key: str | None, problem: str) -> MaterialError:
        where = self.key(key) if key else (self.key_path or "(top level)")
        return MaterialError(f"{where}: {problem}", path=self.path)

    def has(self, key: str) -> bool:
        return key in self.data

    def string(self, key: str, default=None, choices: tuple[str, ...] | None = None):
        if key not in self.data:
            return default
        value = self.data[key]
        if not isinstance(value, str):
            raise self.error(key, f"must be a string, not {_type_name(value)}")
        if choices is not None and value not in choices:
            raise self.error(key, f"must be one of {', '.join(choices)}, not {value!r}")
        return value

    def boolean(self, key: str, default: bool) -> bool:
        value = self.data.get(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f"must be true or false, not {_type_name(value)}")
        return value

    def integer(self, key: str, default: int, low: int, high: int) -> int:
        value = self.data.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f"must be an integer, not {_type_name(value)}")
        if not low <= value <= high:
            raise self.error(key, f"must be in {low}..{high}, not {value}")
        return value

    def ranged(self, key: str, default, range_key: str | None = None):
        """The value of ``key`` (``default`` when absent) checked against its type and range in
        the one table, ``surfmaps.material.parameters.RANGES[range_key or key]``: an int, a
        float or a tuple of 3 floats; else "KEY: must be <range>, not <value>"."""
        if key not in self.data:
            return default
        try:
            return RANGES[range_key or key].check(self.data[key])
        except ValueError as error:
            raise self.error(key, str(error)) from None

    def numbers(self, key: str, counts: tuple[int, ...], each):
        """A list of numbers of one of the lengths ``counts``, each in the Range ``each`` (of
        surfmaps.material.parameters.RANGES), or None when absent."""
        if key not in self.data:
            return None
        value = self.data[key]
        if not isinstance(value, list) or len(value) not in counts:
            raise self.error(key, f"must be a list of {' or '.join(map(str, counts))} numbers, "
                                  f"not {_describe(value)}")
        try:
            return [each.check(v) for v in value]
        except ValueError as error:
            raise self.error(key, f"each of its numbers {error}") from None

    def file(self, key: str) -> str | None:
        """The regular file a path value names, through the resource policy (surfmaps.files.resources:
        inside the root after ``..`` and symlinks; refusals name the key, one line, and do not
        tell whether an outside target exists). A missing file inside the root is
        "no such file"."""
        value = self.string(key)
        if value is None:
            return None
        try:
            return os.fspath(resources.resolve(self.policy, self.path, value,
                                               what=self.key(key), is_uri=False))
        except ReferenceNotFoundError:
            resolved = os.path.normpath(os.path.join(os.path.dirname(self.path), value))
            raise self.error(key, f"no such file: {value} (looked for {resolved})") from None

    def table(self, key: str, known, *, required=False) -> _Table | None:
        if key not in self.data:
            if required:
                raise self.error(key, "is missing")
            return None
        value = self.data[key]
        if not isinstance(value, dict):
            raise self.error(key, f"must be a table, not {_type_name(value)}")
        return _Table(value, self.path, self.key(key), known, self.policy)

    def table_list(self, key: str, known) -> list[_Table] | None:
        if key not in self.data:
            return None
        value = self.data[key]
        if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
            raise self.error(key, f"must be an array of tables ([[{key}]]), not "
                                  f"{_type_name(value)}")
        return [_Table(v, self.path, f"{self.key(key)}[{i}]", known, self.policy)
                for i, v in enumerate(value)]


def _as_number(value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)


def _type_name(value) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
            list: "an array", dict: "a table"}.get(type(value), type(value).__name__)


def _describe(value) -> str:
    if isinstance(value, list):
        return f"an array of {len(value)}"
    return _type_name(value)


#: The first bytes of a binary glTF, the one kind of file people name by mistake where a TOML
#: file belongs that is not in the texture-format table.
_GLB_MAGIC = b"glTF"


def _binary_kind(data: bytes) -> str | None:
    """What binary ``data`` looks like ("a PNG image", by surfmaps.files.formats' signatures),
    or None when it is not binary."""
    texture_format = formats.of_bytes(data)
    if texture_format is not None:
        return texture_format.description
    if data.startswith(_GLB_MAGIC):
        return "a binary glTF (.glb) model"
    return "binary data" if b"\x00" in data else None


def parse_toml(data: bytes, path: str) -> dict:
    """The TOML document in ``data`` (the bytes of the file at ``path``), or MaterialError
    "path: problem", one line: binary data (naming what it looks like, e.g. "a PNG image"),
    text that is not UTF-8, invalid TOML with its position, or arrays/inline tables nested too
    deeply for the parser (tomllib recurses per level: 50,000 levels raise RecursionError)."""
    kind = _binary_kind(data)
    if kind is not None:
        raise MaterialError(f"not a TOML file: it is {kind}, not text", path=path)
    try:
        return tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as error:
        raise MaterialError(f"not a TOML file: not UTF-8 text (byte {error.start})",
                            path=path) from None
    except tomllib.TOMLDecodeError as error:
        raise MaterialError(f"invalid TOML: {error}", path=path) from None
    except RecursionError:
        raise MaterialError("invalid TOML: arrays or inline tables nested too deeply",
                            path=path) from None


def _read_toml(path: str | os.PathLike) -> tuple[dict, str]:
    path = os.fspath(path)
    if not os.path.exists(path):
        raise MaterialError("no such file", path=path)
    if os.path.isdir(path):
        raise MaterialError("is a folder, not a TOML file", path=path)
    try:  # bounded, never blocks on a FIFO (surfmaps.files.resources.read_bytes)
        data = resources.read_bytes(path, name=path)
    except OSError as error:
        raise MaterialError(f"cannot read: {error}", path=path) from None
    return parse_toml(data, path), path
