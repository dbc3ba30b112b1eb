"""TANGENT attributes written into a glTF document, primitive by primitive (issue 13.2).

For each primitive of a ``gltf_document.GltfDocument``:

- only triangle modes (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) get tangents; points and lines
  are skipped and listed;
- the UV set is the one the material's ``normalTexture`` samples: its ``texCoord`` (default 0),
  or the ``texCoord`` of its ``KHR_texture_transform``, which overrides it. A primitive without
  that ``TEXCOORD_n`` is skipped and listed, never computed from another set;
- a primitive whose material has no normal texture gets no TANGENT (nothing reads it) unless
  ``all_primitives`` is set, and then from TEXCOORD_0; a primitive without NORMAL is skipped
  (glTF renderers then use flat normals and ignore TANGENT);
- under ``KHR_texture_transform`` the tangents are computed from the UVs the normal map is
  actually sampled with: ``uv' = T·R·S·uv`` in glTF's v-down UV space, with
  ``R = [[cos r, sin r], [−sin r, cos r]]`` and ``S = diag(scale)`` (docs/tangents.md gives the
  rule and why this sign); the offset T does not change a tangent. MikkTSpace then runs on
  those v-down values with w negated, as glTF tools run it (``tangents.compute(..., v_down=True)``):
  no ``v → 1 − v`` first, whose float32 rounding would move which triangles have exactly zero
  UV area, and with them the handedness of their corners;
- an authored TANGENT is kept unless ``overwrite``; either way the report gives, per corner, the
  angle between the authored and the recomputed tangent (p50/p95/max) and the share of corners
  whose handedness w agrees.

The tangents are ``surfmaps.mesh.tangents.compute`` (MikkTSpace) per primitive, made per-vertex with
``surfmaps.mesh.tangents.weld``. Where weld splits a vertex (a UV mirror line or tangent seam inside
one glTF vertex), every attribute of the primitive (all TEXCOORD_n, COLOR_n, JOINTS_n,
WEIGHTS_n, custom ones) and of its morph targets is copied to the new vertices, the indices are
rewritten (strips and fans become indexed TRIANGLES) and the report says so; otherwise only the
TANGENT accessor is added or replaced.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from surfmaps.errors import MeshError
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gd
from surfmaps.mesh import tangents
from surfmaps.mesh.meshes import Mesh

TRIANGLE_MODES = (4, 5, 6)


def labelled(labels: list[str], shown: int = 3) -> str:
    """Primitive labels as one short phrase: the label itself for one, else ``N primitives
    (a, b, c and K more)`` (one line per group, not per primitive)."""
    if len(labels) == 1:
        return labels[0]
    more = f" and {len(labels) - shown} more" if len(labels) > shown else ""
    return f"{len(labels)} primitives ({', '.join(labels[:shown])}{more})"


def skipped_by_reason(results, *, ignore: tuple[str, ...] = ()) -> list[tuple[str, str]]:
    """(``labelled`` primitives, reason) per distinct reason a primitive of ``results``
    (PrimitiveTangents) was skipped for, in first-seen order; reasons in ``ignore`` left out.
    A model of 34 primitives without UVs is one line, not 34."""
    groups: dict[str, list[str]] = {}
    for result in results:
        if result.status == "skipped" and result.reason not in ignore:
            groups.setdefault(result.reason, []).append(result.label)
    return [(labelled(labels), reason) for reason, labels in groups.items()]


@dataclass
class PrimitiveTangents:
    """What happened to one primitive. status: "computed" (TANGENT added), "replaced" (authored
    TANGENT overwritten), "kept" (authored TANGENT left as it was) or "skipped" (``reason``).
    texcoord: the UV set used; transformed: KHR_texture_transform applied; report: the
    TangentReport (computed/replaced/kept); authored: the authored-vs-recomputed comparison
    (see ``compare_tangents``) or None; split_vertices: vertices added at tangent seams."""

    label: str
    status: str
    reason: str = ""
    texcoord: int | None = None
    transformed: bool = False
    report: tangents.TangentReport | None = None
    authored: dict | None = None
    split_vertices: int = 0
    notes: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        result = {"primitive": self.label, "status": self.status}
        if self.reason:
            result["reason"] = self.reason
        if self.report is not None:
            result.update(self.report.as_dict())
            result.update(texcoord=self.texcoord, texture_transform=self.transformed,
                          split_vertices=self.split_vertices, authored_tangents=self.authored)
        result["mesh_notes"] = list(self.notes)
        return result

    def summary(self) -> str:
        """One human line."""
        if self.status == "skipped":
            return f"{self.label}: skipped ({self.reason})"
        uv = f"TEXCOORD_{self.texcoord}" + (" + KHR_texture_transform" if self.transformed else "")
        line = f"{self.label}: {self.status} from {uv}; {self.report.summary()}"
        if self.authored is not None:
            a = self.authored
            if a["corners"]:
                line += (f"; authored vs recomputed: p50 {a['angle_deg']['p50']:.3g}°, p95 "
                         f"{a['angle_deg']['p95']:.3g}°, max {a['angle_deg']['max']:.3g}°, "
                         f"handedness {100 * a['handedness_agreement']:.2f} % agree")
            else:
                line += "; authored TANGENT has no usable (non-zero) vectors"
        return line


def texture_transform_matrix(transform: dict | None) -> np.ndarray | None:
    """The linear part ``R·S`` (2,2) float64 of a KHR_texture_transform, in glTF's v-down UV
    space (R = [[cos r, sin r], [−sin r, cos r]], S = diag(scale)); None for no transform."""
    if not transform:
        return None
    rotation = float(transform.get("rotation", 0.0))
    sx, sy = (float(v) for v in transform.get("scale", (1.0, 1.0)))
    c, s = np.cos(rotation), np.sin(rotation)
    return np.array([[c, s], [-s, c]]) @ np.diag([sx, sy])


def tangent_uvs(uv_gltf: np.ndarray, linear: np.ndarray | None) -> np.ndarray:
    """The glTF (v-down) UVs that the normal map is sampled with: ``linear @ uv`` (offset
    omitted: it moves no tangent), or the stored values unchanged when there is no transform,
    so that MikkTSpace sees the file's own float32 values. (V,2) float32."""
    if linear is None:
        return np.asarray(uv_gltf, np.float32)
    return (np.asarray(uv_gltf, np.float64) @ linear.T).astype(np.float32)


def compare_tangents(authored: np.ndarray, corners: np.ndarray, faces: np.ndarray) -> dict:
    """Authored per-vertex tangents (V,4) against recomputed per-corner ones (F,3,4), per corner.

    Angle between the xyz parts by atan2(|a×b|, a·b) in float64 (exact near 0°, where acos of
    float32 dots has a 0.02° floor); handedness agreement: share of corners with sign(w) equal.
    Corners whose authored xyz is zero or not finite are counted in ``unusable`` only.
    """
    a = np.asarray(authored, np.float64)[np.asarray(faces, np.int64)].reshape(-1, 4)
    b = np.asarray(corners, np.float64).reshape(-1, 4)
    usable = np.all(np.isfinite(a), axis=1) & (np.linalg.norm(a[:, :3], axis=1) > 0)
    a, b = a[usable], b[usable]
    angle = np.degrees(np.arctan2(np.linalg.norm(np.cross(a[:, :3], b[:, :3]), axis=1),
                                  np.sum(a[:, :3] * b[:, :3], axis=1)))
    result = {"corners": int(len(a)), "unusable": int((~usable).sum()),
              "angle_deg": {"p50": 0.0, "p95": 0.0, "max": 0.0}, "handedness_agreement": 1.0}
    if len(a):
        result["angle_deg"] = {"p50": float(np.percentile(angle, 50)),
                               "p95": float(np.percentile(angle, 95)), "max": float(angle.max())}
        result["handedness_agreement"] = float(np.mean(np.sign(a[:, 3]) == np.sign(b[:, 3])))
    return result


def normal_uv_set(doc: accessors.GltfDocument, prim: dict) -> tuple[int | None, dict | None]:
    """(texCoord, KHR_texture_transform dict or None) of the primitive's normal texture;
    (None, None) when its material has none."""
    material = prim.get("material")
    info = (doc.items("materials")[material] or {}).get("normalTexture") if material is not None else None
    if not isinstance(info, dict):
        return None, None
    transform = (info.get("extensions") or {}).get("KHR_texture_transform")
    texcoord = info.get("texCoord", 0)
    if isinstance(transform, dict) and "texCoord" in transform:
        texcoord = transform["texCoord"]
    return texcoord, transform if isinstance(transform, dict) else None


def add_tangents(doc: accessors.GltfDocument, options: tangents.TangentOptions = tangents.TangentOptions(),
                 *, all_primitives: bool = False, overwrite: bool = False,
                 materials=None) -> list[PrimitiveTangents]:
    """Add (or, with ``overwrite``, replace) TANGENT on every primitive that needs it, editing
    ``doc`` in place; one PrimitiveTangents per primitive, in document order (see module).
    materials: material indices; when given, primitives of other materials are skipped."""
    references = gd.accessor_references(doc)
    results = []
    for _, _, label, prim in gd.primitives(doc):
        if materials is not None and prim.get("material") not in materials:
            results.append(PrimitiveTangents(label, "skipped", "not a material asked for"))
            continue
        try:
            results.append(_primitive(doc, label, prim, options, all_primitives, overwrite, references))
        except (TypeError, ValueError, KeyError, AttributeError, IndexError) as error:
            # e.g. a KHR_texture_transform rotation that is not a number
            raise MeshError(f"{label}: malformed ({type(error).__name__} while reading it)",
                            path=doc.path) from None
    return results


def _attribute(doc, prim, name, kind, label):
    index = prim["attributes"][name]
    accessor = doc.items("accessors")[index]
    if accessor["type"] != kind:
        raise MeshError(f"{label}: {name} is {accessor['type']}, glTF requires {kind}", path=doc.path)
    values = accessors.read_accessor(doc, index).astype(np.float32)
    if name != "TANGENT" and not np.all(np.isfinite(values)):
        raise MeshError(f"{label}: {name} holds NaN or Inf", path=doc.path)
    return values


def _primitive(doc, label, prim, options, all_primitives, overwrite, references) -> PrimitiveTangents:
    mode = prim.get("mode", 4)
    if mode not in TRIANGLE_MODES:
        return PrimitiveTangents(label, "skipped", f"mode {gd.MODE_NAMES[mode]}: no surface")
    texcoord, transform = normal_uv_set(doc, prim)
    if texcoord is None:
        if not all_primitives:
            return PrimitiveTangents(label, "skipped", "its material has no normal texture, so "
                                     "nothing reads TANGENT")
        texcoord = 0
    attributes = prim["attributes"]
    uv_name = f"TEXCOORD_{texcoord}"
    if uv_name not in attributes:
        return PrimitiveTangents(label, "skipped", f"no {uv_name}, the UV set its normal texture uses")
    if "POSITION" not in attributes:
        return PrimitiveTangents(label, "skipped", "no POSITION")
    if "NORMAL" not in attributes:
        return PrimitiveTangents(label, "skipped", "no NORMAL (renderers then use flat normals and "
                                 "ignore TANGENT)")
    faces = gd.primitive_faces(doc, prim, label)
    if len(faces) == 0:
        return PrimitiveTangents(label, "skipped", "no triangles")
    linear = texture_transform_matrix(transform)
    mesh = Mesh(positions=_attribute(doc, prim, "POSITION", "VEC3", label),
                normals=_attribute(doc, prim, "NORMAL", "VEC3", label),
                uvs=tangent_uvs(_attribute(doc, prim, uv_name, "VEC2", label), linear),
                faces=faces.astype(np.int32), name=f"{os.path.basename(doc.path)}:{label}")
    result = tangents.compute(mesh, options, v_down=True)
    outcome = PrimitiveTangents(label, "computed", texcoord=texcoord, transformed=linear is not None,
                                report=result.report, notes=list(result.report.notes))
    if "TANGENT" in attributes:
        authored = _attribute(doc, prim, "TANGENT", "VEC4", label)
        outcome.authored = compare_tangents(authored, result.corner_tangents, faces)
        if not overwrite:
            outcome.status = "kept"
            return outcome
        outcome.status = "replaced"
    fixed = mesh.normals.copy()
    fixed[result.report.zero_normals] = result.normals[result.report.zero_normals]
    welded = tangents.weld(Mesh(mesh.positions, fixed, mesh.uvs, mesh.faces, name=mesh.name),
                           result.corner_tangents)
    vertex_count = len(mesh.positions)
    old = attributes.get("TANGENT")
    if len(welded.tangents) > vertex_count:
        _split(doc, prim, faces, welded.faces, vertex_count, references)
        outcome.split_vertices = len(welded.tangents) - vertex_count
        outcome.notes.extend(n for n in welded.notes if n.startswith("tangents:"))
        if mode != 4:
            outcome.notes.append(f"{gd.MODE_NAMES[mode]} rewritten as indexed TRIANGLES to split "
                                 "vertices")
    if old is not None and references.get(old, 0) == 1:  # replaced in its slot
        attributes["TANGENT"] = accessors.set_accessor(doc, old, welded.tangents, "VEC4")
    else:
        attributes["TANGENT"] = accessors.add_accessor(doc, welded.tangents, "VEC4")
    return outcome


def _split(doc, prim, faces, new_faces, vertex_count, references) -> None:
    """Give every attribute (and morph target) the vertices weld appended; rewrite indices."""
    source = np.arange(int(new_faces.max()) + 1)
    flat_old, flat_new = faces.ravel(), np.asarray(new_faces, np.int64).ravel()
    added = flat_new >= vertex_count
    source[flat_new[added]] = flat_old[added]

    def copied(index: int) -> int:
        accessor = doc.items("accessors")[index]
        values = accessors.read_accessor(doc, index, normalize=False)[source]
        new = accessors.make_accessor(doc, values, accessor["type"], accessor["componentType"],
                               normalized=bool(accessor.get("normalized")))
        for key in ("min", "max", "name", "extras"):  # a gather keeps the set of values: same bounds
            if key in accessor:
                new[key] = accessor[key]
        if references.get(index, 0) == 1:
            doc.json["accessors"][index] = new
            return index
        doc.json["accessors"].append(new)
        return len(doc.json["accessors"]) - 1

    attributes = prim["attributes"]
    for name in [n for n in attributes if n != "TANGENT"]:
        attributes[name] = copied(attributes[name])
    if "TANGENT" in attributes:
        attributes.pop("TANGENT")  # replaced by the caller with per-vertex tangents of the split
    for target in prim.get("targets") or []:
        for name in list(target):
            target[name] = copied(target[name])
    count = len(source)
    component = 5121 if count <= 255 else 5123 if count <= 65535 else accessors.UNSIGNED_INT
    old = prim.get("indices")
    if old is not None and doc.items("accessors")[old]["componentType"] > component:
        component = doc.items("accessors")[old]["componentType"]
    indices = accessors.make_accessor(doc, flat_new, "SCALAR", component, target=accessors.ELEMENT_ARRAY_BUFFER)
    if old is not None and references.get(old, 0) == 1:
        doc.json["accessors"][old] = indices
    else:
        doc.json["accessors"].append(indices)
        prim["indices"] = len(doc.json["accessors"]) - 1
    if prim.get("mode", 4) != 4:
        prim["mode"] = 4
