"""The glTF document record and its accessors: ``GltfDocument`` (the JSON plus the bytes of
every buffer), the component and type tables, ``element_size``, ``read_accessor`` (numpy,
sparse applied, normalised integers as float32 on request) and the writers that append new
data as buffer views — ``make_accessor``, ``add_accessor`` and ``set_accessor`` (in its slot).
Loading, validation and the other edits are surfmaps.gltf.document, which re-exports all of
these.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from surfmaps.errors import MeshError, UsageError
from surfmaps.files import resources

COMPONENT_DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16,
                    5125: np.uint32, 5126: np.float32}
COMPONENT_NAMES = {5120: "BYTE", 5121: "UNSIGNED_BYTE", 5122: "SHORT", 5123: "UNSIGNED_SHORT",
                   5125: "UNSIGNED_INT", 5126: "FLOAT"}
TYPE_SHAPES = {"SCALAR": (1, 1), "VEC2": (2, 1), "VEC3": (3, 1), "VEC4": (4, 1),
               "MAT2": (2, 2), "MAT3": (3, 3), "MAT4": (4, 4)}  # (rows, columns)
INDEX_COMPONENTS = (5121, 5123, 5125)
FLOAT, UNSIGNED_INT = 5126, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


@dataclass
class GltfDocument:
    """One glTF asset in memory. json: the document dict (edit it in place); buffers: the bytes
    of each buffer (exactly byteLength long); appended: bytes of buffer views added by
    ``add_accessor``, stored after the input buffers on save; image_files: the resolved
    external file behind each image with a file URI; path: the named input; policy: the
    resource policy its references were checked with."""

    path: str
    json: dict
    buffers: list[bytes]
    policy: resources.ResourcePolicy
    image_files: dict[int, Path] = field(default_factory=dict)
    appended: bytearray = field(default_factory=bytearray)
    _appended_views: set = field(default_factory=set)

    def items(self, key: str) -> list:
        """A top-level array of the document (``[]`` when absent)."""
        value = self.json.get(key)
        return value if isinstance(value, list) else []

    def fail(self, message: str) -> MeshError:
        return MeshError(message, path=self.path)


def element_size(accessor: dict) -> int:
    """Bytes of one element, with the column padding glTF requires for 1- and 2-byte matrices."""
    rows, columns = TYPE_SHAPES[accessor["type"]]
    size = np.dtype(COMPONENT_DTYPES[accessor["componentType"]]).itemsize
    column = rows * size
    if columns > 1:
        column += -column % 4
    return column * columns


def _view_bytes(doc: GltfDocument, index: int) -> bytes | bytearray:
    view = doc.items("bufferViews")[index]
    if index in doc._appended_views:
        start = view.get("byteOffset", 0) - sum(map(len, doc.buffers))
        return doc.appended[start:start + view["byteLength"]]
    data = doc.buffers[view["buffer"]]
    start = view.get("byteOffset", 0)
    return data[start:start + view["byteLength"]]


def read_accessor(doc: GltfDocument, index: int, *, normalize: bool = True) -> np.ndarray:
    """Accessor ``index`` as a (count, components) array (matrices flattened column by column).

    Sparse substitutions are applied. normalize=True: normalised integers become float32 in
    [0, 1] / [-1, 1] (glTF's ``max(c / (2^(b−1) − 1), −1)`` rule for signed ones) and FLOAT is
    float32; normalize=False: the stored component type (for copying data unchanged).
    An accessor without a bufferView reads as zeros, as the spec says.
    """
    accessor = doc.items("accessors")[index]
    dtype = np.dtype(COMPONENT_DTYPES[accessor["componentType"]]).newbyteorder("<")
    rows, columns = TYPE_SHAPES[accessor["type"]]
    count, size = accessor["count"], element_size(accessor)
    if "bufferView" in accessor:
        view = doc.items("bufferViews")[accessor["bufferView"]]
        data = _view_bytes(doc, accessor["bufferView"])
        stride = view.get("byteStride") or size
        column_stride = size // columns
        array = np.ndarray((count, columns, rows), dtype=dtype, buffer=bytes(data),
                           offset=accessor.get("byteOffset", 0),
                           strides=(stride, column_stride, dtype.itemsize)).reshape(count, -1).copy()
    else:
        array = np.zeros((count, rows * columns), dtype)
    sparse = accessor.get("sparse")
    if sparse is not None:
        n = sparse["count"]
        idx_type = np.dtype(COMPONENT_DTYPES[sparse["indices"]["componentType"]]).newbyteorder("<")
        idx = np.frombuffer(bytes(_view_bytes(doc, sparse["indices"]["bufferView"])), idx_type, n,
                            sparse["indices"].get("byteOffset", 0)).astype(np.int64)
        values = np.frombuffer(bytes(_view_bytes(doc, sparse["values"]["bufferView"])), dtype,
                               n * rows * columns, sparse["values"].get("byteOffset", 0))
        if idx.max() >= count or np.any(np.diff(idx) <= 0):
            raise doc.fail(f"accessors[{index}].sparse.indices must increase strictly and stay "
                           f"below count {count}")
        array[idx] = values.reshape(n, -1)
    if not normalize:
        return array
    if accessor.get("normalized"):
        limit = float(np.iinfo(dtype).max)
        return np.maximum(array.astype(np.float32) / np.float32(limit), np.float32(-1.0))
    return array.astype(np.float32) if dtype.kind == "f" else array


def _append_view(doc: GltfDocument, data: bytes, target: int | None) -> int:
    doc.appended.extend(b"\0" * (-len(doc.appended) % 4))
    view = {"buffer": 0, "byteOffset": sum(map(len, doc.buffers)) + len(doc.appended),
            "byteLength": len(data)}
    if target is not None:
        view["target"] = target
    doc.appended.extend(data)
    doc.json.setdefault("bufferViews", []).append(view)
    doc._appended_views.add(len(doc.json["bufferViews"]) - 1)
    return len(doc.json["bufferViews"]) - 1


def make_accessor(doc: GltfDocument, array: np.ndarray, kind: str, component_type: int = FLOAT, *,
                  normalized: bool = False, target: int | None = ARRAY_BUFFER,
                  bounds: bool = False) -> dict:
    """A new tightly packed accessor (dict) over ``array`` (count, components), its data
    appended as a new buffer view. bounds=True adds min/max (required for POSITION)."""
    dtype = np.dtype(COMPONENT_DTYPES[component_type]).newbyteorder("<")
    values = np.ascontiguousarray(np.asarray(array).reshape(len(array), -1), dtype=dtype)
    if TYPE_SHAPES[kind][1] > 1 and dtype.itemsize < 4:
        raise UsageError("padded matrix accessors are not written")
    accessor = {"bufferView": _append_view(doc, values.tobytes(), target),
                "componentType": component_type, "count": int(len(values)), "type": kind}
    if normalized:
        accessor["normalized"] = True
    if bounds:
        cast = float if dtype.kind == "f" else int
        accessor["min"] = [cast(v) for v in values.min(axis=0)]
        accessor["max"] = [cast(v) for v in values.max(axis=0)]
    return accessor


def add_accessor(doc: GltfDocument, array: np.ndarray, kind: str, component_type: int = FLOAT,
                 **options) -> int:
    """Append a new accessor over ``array``; returns its index (see ``make_accessor``)."""
    doc.json.setdefault("accessors", []).append(make_accessor(doc, array, kind, component_type, **options))
    return len(doc.json["accessors"]) - 1


def set_accessor(doc: GltfDocument, index: int, array: np.ndarray, kind: str,
                 component_type: int = FLOAT, **options) -> int:
    """Replace accessor ``index`` in its slot by new data (its name and extras kept), so every
    reference to it stays valid. The old data stays in the buffer, unreferenced by it."""
    old = doc.items("accessors")[index]
    new = make_accessor(doc, array, kind, component_type, **options)
    for key in ("name", "extras"):
        if key in old:
            new[key] = old[key]
    doc.json["accessors"][index] = new
    return index
