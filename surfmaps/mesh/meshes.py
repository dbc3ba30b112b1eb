"""Meshes: the small ``Mesh`` record every module shares, and loading/saving mesh files.

UVs are stored in the library's v-up convention (docs/conventions.md): glTF's v is flipped on read and
on write, nowhere else. glTF/GLB is read attribute by attribute through ``surfmaps.gltf.document``
(spec checks, the resource policy for buffer URIs; trimesh flips v on glTF load and drops UVs in
some set-ups); OBJ and PLY go through trimesh with ``process=False``
(no merging or reordering; OBJ's ``maintain_order`` option loses the UVs of all but one material
group in trimesh 4.x, so it is not used). OBJ and PLY store v up already.

Every loaded mesh is checked: triangles present, UVs present, all values finite, indices in
range; otherwise ``MeshError`` names the file and the problem. A mesh without normals gets
area-weighted vertex normals, and its ``notes`` say so.
"""

from __future__ import annotations

import logging
import os
import re
import tempfile
from dataclasses import dataclass, field

import numpy as np

from surfmaps import __version__, errors
from surfmaps.errors import MeshError, SurfmapsError, UsageError
from surfmaps.files import outputs, resources
from surfmaps.files.atomic import atomic_path
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gltf_document
from surfmaps.gltf import save as gltf_save
from surfmaps.mesh import scene_graph


@dataclass
class Mesh:
    """One triangle mesh (one glTF primitive).

    positions (V, 3) float32; normals (V, 3) float32 unit; uvs (V, 2) float32, v up;
    faces (F, 3) int32 indices into the vertex arrays; name: source name (file, primitive);
    material: the source's material name, if any. tangents (V, 4) float32 (xyz unit ⟂ normal,
    w = ±1, bitangent = w·cross(N, T)) when computed or read.
    """

    positions: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray
    faces: np.ndarray
    name: str = ""
    material: str | None = None
    tangents: np.ndarray | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def vertex_count(self) -> int:
        return len(self.positions)

    @property
    def triangle_count(self) -> int:
        return len(self.faces)


#: File endings ``load`` reads and ``save`` writes.
LOAD_FORMATS = (".glb", ".gltf", ".obj", ".ply", ".npz")
SAVE_FORMATS = (".glb", ".gltf", ".obj", ".npz")


# ------------------------------------------------------------------------------------------
# loading


def load(path: str | os.PathLike, *, policy=None) -> list[Mesh]:
    """Every triangle mesh of a file: one Mesh per glTF primitive, per OBJ object/material group
    (in trimesh's order: sorted by name), per PLY file, per primitive of a surfmaps .npz.

    Returns positions/normals/uvs float32 (uvs v up), faces int32. glTF primitives are read in
    their own (mesh) space: node transforms are not applied. glTF TANGENT attributes are kept in
    ``Mesh.tangents`` (glTF's w and ours mean the same handedness). Raises MeshError (message
    starting with the file) for a missing, unreadable or unusable file: no triangles, no UVs,
    NaN/Inf values, indices out of range. policy: the ``surfmaps.files.resources.ResourcePolicy`` that
    every file the mesh file names must satisfy — a glTF's buffer URIs, an OBJ's ``mtllib`` and
    the textures of its MTL, a PLY's ``TextureFile`` (default: ``resources.policy_for(path)``).
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in LOAD_FORMATS:
        raise MeshError(f"unsupported mesh format '{ext or path}' (expected one of "
                        f"{', '.join(LOAD_FORMATS)})", path=path)
    if not os.path.isfile(path):
        raise MeshError("file not found" if not os.path.exists(path) else "not a regular file", path=path)
    try:
        if ext in (".glb", ".gltf"):
            raw = _load_gltf(path, policy)
        elif ext == ".npz":
            raw = _load_npz(path)
        else:
            raw = _load_trimesh(path, policy or resources.policy_for(path))
    except SurfmapsError:
        raise
    except Exception as error:  # a corrupt file: say which, in one line
        reason = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        raise MeshError(f"cannot read mesh: {reason}", path=path) from error
    if not raw:
        raise MeshError("no triangle meshes in the file", path=path)
    return [_checked(mesh, path) for mesh in raw]


def _checked(mesh: Mesh, path: str, require_uvs: bool = True) -> Mesh:
    """Validate one loaded mesh and fill in missing normals (area-weighted); without
    ``require_uvs`` a mesh without UVs gets zero UVs and a note saying so."""
    where = f"{mesh.name}: " if mesh.name else ""
    positions = np.asarray(mesh.positions, dtype=np.float32).reshape(-1, 3)
    faces = np.asarray(mesh.faces)
    if faces.size == 0:
        raise MeshError(f"{where}no triangles", path=path)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise MeshError(f"{where}faces must be triangles, got shape {faces.shape}", path=path)
    if faces.min() < 0 or faces.max() >= len(positions):
        raise MeshError(f"{where}triangle indices out of range (0..{len(positions) - 1} allowed, "
                        f"found {int(faces.min())}..{int(faces.max())})", path=path)
    if not np.all(np.isfinite(positions)):
        raise MeshError(f"{where}positions hold NaN or Inf", path=path)
    if (mesh.uvs is None or len(mesh.uvs) == 0) and not require_uvs:
        mesh.uvs = np.zeros((len(positions), 2), np.float32)
        mesh.notes = [*mesh.notes, "no texture coordinates (UVs): drawn without textures"]
    if mesh.uvs is None or len(mesh.uvs) == 0:
        raise MeshError(f"{where}no texture coordinates (UVs): tangents and UV bounds need them",
                        path=path)
    uvs = np.asarray(mesh.uvs, dtype=np.float32).reshape(-1, 2)
    if len(uvs) != len(positions):
        raise MeshError(f"{where}{len(uvs)} UVs for {len(positions)} vertices", path=path)
    if not np.all(np.isfinite(uvs)):
        raise MeshError(f"{where}texture coordinates hold NaN or Inf", path=path)
    notes = list(mesh.notes)
    if mesh.normals is None or len(mesh.normals) == 0:
        normals = area_weighted_normals(positions, faces)
        notes.append("no normals in the file: area-weighted vertex normals computed")
    else:
        normals = np.asarray(mesh.normals, dtype=np.float32).reshape(-1, 3)
        if len(normals) != len(positions):
            raise MeshError(f"{where}{len(normals)} normals for {len(positions)} vertices", path=path)
        if not np.all(np.isfinite(normals)):
            raise MeshError(f"{where}normals hold NaN or Inf", path=path)
    tangents = mesh.tangents
    if tangents is not None:
        tangents = np.asarray(tangents, dtype=np.float32).reshape(-1, 4)
        if len(tangents) != len(positions) or not np.all(np.isfinite(tangents)):
            notes.append("tangents in the file are unusable (count or NaN) and were dropped")
            tangents = None
    return Mesh(positions=np.ascontiguousarray(positions), normals=np.ascontiguousarray(normals),
                uvs=np.ascontiguousarray(uvs), faces=np.ascontiguousarray(faces, dtype=np.int32),
                name=mesh.name, material=mesh.material, tangents=tangents, notes=notes)


def binormals(normals: np.ndarray, tangents: np.ndarray, dtype=np.float32) -> np.ndarray:
    """Bitangents (binormals) for formats that store them: ``B = w·cross(N, T.xyz)``.

    normals (V,3), tangents (V,4) with w = ±1. Returns (V,3) of ``dtype`` (computed in it),
    unit where N and T are unit and orthogonal. B points along ∂P/∂v (v up), the direction the
    normal map's green channel encodes in the OpenGL convention. The one definition: the
    shaders rebuild the same B, the OSG writer and .npz export store it.
    """
    normals = np.asarray(normals, dtype=dtype)
    tangents = np.asarray(tangents, dtype=dtype)
    return (np.cross(normals, tangents[:, :3]) * tangents[:, 3:4]).astype(dtype)


def area_weighted_normals(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit vertex normals: the sum of the adjacent face normals weighted by face area.

    positions (V,3) float, faces (F,3) int. Returns (V,3) float32; a vertex with no face of
    non-zero area gets +Z (never a zero normal). The face normal follows the winding
    (counter-clockwise = front), its length being twice the face area, so the plain sum of
    cross products is the area-weighted sum.
    """
    p = np.asarray(positions, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    tri = p[faces]
    face_normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    index = faces.ravel()
    total = np.stack([np.bincount(index, np.repeat(face_normal[:, k], 3), minlength=len(p))
                      for k in range(3)], -1)
    length = np.linalg.norm(total, axis=1)
    ok = length > 0
    total[ok] /= length[ok, None]
    total[~ok] = (0.0, 0.0, 1.0)
    return total.astype(np.float32)


# glTF ---------------------------------------------------------------------------------------


def _load_gltf(path: str, policy=None) -> list[Mesh]:
    """One Mesh per triangle primitive, read through ``surfmaps.gltf.document`` (the resource
    policy for buffer URIs, the spec checks on accessors, indices and required extensions)."""
    doc = gltf_document.load(path, policy)
    return [mesh for prims in _gltf_primitive_meshes(doc, path).values()
            for _index, _material, mesh in prims]


def _gltf_primitive_meshes(doc, path: str) -> dict[int, list[tuple[int, int | None, Mesh]]]:
    """glTF mesh index -> [(primitive index, material index or None, unchecked Mesh)] for its
    triangle primitives, in file order."""
    stem = os.path.basename(path)
    materials = doc.items("materials")
    found = {}
    for mesh_index, gmesh in enumerate(doc.items("meshes")):
        mesh_name = gmesh.get("name") or f"mesh{mesh_index}"
        count = len(gmesh.get("primitives") or [])
        found[mesh_index] = prims = []
        for prim_index, prim in enumerate(gmesh.get("primitives") or []):
            if prim.get("mode", 4) not in (4, 5, 6):
                continue  # points and lines have no surface to put tangents on
            name = f"{stem}:{mesh_name}" if count == 1 else f"{stem}:{mesh_name}[{prim_index}]"
            attributes = prim["attributes"]
            if "POSITION" not in attributes:
                raise MeshError(f"{name}: primitive without POSITION", path=path)

            def read(key):
                return accessors.read_accessor(doc, attributes[key]) if key in attributes else None

            uvs = read("TEXCOORD_0")
            if uvs is not None:
                uvs = uvs.astype(np.float32)
                uvs[:, 1] = 1 - uvs[:, 1]  # glTF v down → library v up
            material = None
            if prim.get("material") is not None:
                material = materials[prim["material"]].get("name") or f"material{prim['material']}"
            prims.append((prim_index, prim.get("material"), Mesh(
                positions=read("POSITION"), normals=read("NORMAL"), uvs=uvs,
                faces=gltf_document.primitive_faces(doc, prim, name), name=name,
                material=material, tangents=read("TANGENT"))))
    return found


@dataclass
class PlacedMesh:
    """One drawn copy of a mesh: the Mesh in its own space, its world matrix (4, 4) float64
    (``surfmaps.mesh.scene_graph``), and for glTF the node, mesh, primitive and material indices and
    whether the node is skinned (placed in its bind pose: no joint matrices)."""

    mesh: Mesh
    matrix: np.ndarray
    node: int | None = None
    mesh_index: int | None = None
    primitive: int | None = None
    material_index: int | None = None
    skinned: bool = False


def load_placed(path: str | os.PathLike, *, policy=None, doc=None,
                require_uvs: bool = True) -> list[PlacedMesh]:
    """Every mesh of a file placed as its file places it: for glTF one PlacedMesh per
    (mesh node of the default scene, triangle primitive), with the node's world matrix from the
    node hierarchy (``scene_graph.mesh_instances``); a glTF whose nodes place no mesh, and every
    OBJ/PLY/.npz mesh, comes at the identity. Meshes are checked as ``load`` checks them (one
    check per primitive, shared by its instances). doc: an already loaded
    ``gltf_document.GltfDocument`` of ``path``. require_uvs: False lets a glTF mesh without
    TEXCOORD_0 through with zero UVs and a note (a preview draws it untextured). Raises
    MeshError like ``load``."""
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".glb", ".gltf"):
        return [PlacedMesh(mesh=mesh, matrix=np.eye(4)) for mesh in load(path, policy=policy)]
    if doc is None:
        if not os.path.isfile(path):
            raise MeshError("file not found" if not os.path.exists(path) else
                            "not a regular file", path=path)
        doc = gltf_document.load(path, policy)
    prims = {index: [(p, m, _checked(mesh, path, require_uvs)) for p, m, mesh in found]
             for index, found in _gltf_primitive_meshes(doc, path).items()}
    if not any(prims.values()):
        raise MeshError("no triangle meshes in the file", path=path)
    instances = scene_graph.mesh_instances(doc.json, path=path)
    placed = []
    for instance in instances:
        if instance.mesh not in prims:
            raise MeshError(f"nodes[{instance.node}].mesh {instance.mesh} does not exist",
                            path=path)
        for prim_index, material_index, mesh in prims[instance.mesh]:
            placed.append(PlacedMesh(mesh=mesh, matrix=instance.matrix, node=instance.node,
                                     mesh_index=instance.mesh, primitive=prim_index,
                                     material_index=material_index, skinned=instance.skinned))
    if not placed:  # meshes that no node of the scene places: at the origin
        placed = [PlacedMesh(mesh=mesh, matrix=np.eye(4), mesh_index=index, primitive=p,
                             material_index=m)
                  for index, found in prims.items() for p, m, mesh in found]
    return placed


# OBJ / PLY (trimesh) --------------------------------------------------------------------------


#: An OBJ face corner "v", "v/vt", "v//vn" or "v/vt/vn" (indices 1-based, negative = relative).
_OBJ_CORNER = re.compile(r"(-?\d+)(?:/(-?\d*))?(?:/(-?\d*))?")


def check_obj_indices(text: str, path: str) -> None:
    """Refuse an OBJ whose face indices are not valid references (MeshError naming the file):
    OBJ indices start at 1 (0 is no vertex), a positive index must not pass the number of
    ``v``/``vt``/``vn`` lines, a negative one must not reach before the first. Checked over
    the whole text with regular expressions and numpy (no per-face Python loop)."""
    counts = {kind: len(re.findall(rf"(?m)^{kind}[ \t]", text)) for kind in ("v", "vt", "vn")}
    corners = _OBJ_CORNER.findall(" ".join(re.findall(r"(?m)^f[ \t]+([^\r\n#]*)", text)))
    if not corners:
        return
    columns = np.array(corners)
    for column, kind in enumerate(("v", "vt", "vn")):
        present = (columns[:, column] != "") & (columns[:, column] != "-")
        if not present.any():
            continue
        indices = columns[present, column].astype(np.int64)
        if (indices == 0).any():
            raise MeshError(f"face index 0 in the {kind} column: OBJ indices start at 1",
                            path=path)
        bad = (indices > counts[kind]) | (indices < -counts[kind])
        if bad.any():
            raise MeshError(f"face index {int(indices[bad][0])} refers past the "
                            f"{counts[kind]} '{kind}' lines of the file", path=path)


class _PolicyResolver:
    """trimesh's resolver for the files an OBJ (``mtllib``, an MTL's ``map_Kd``) or a PLY
    (``TextureFile``) names: each through the resource policy and read bounded
    (``surfmaps.files.resources``), never trimesh's own path join. A missing file inside the
    root is left out, as trimesh does; a refusal is kept in ``refusal`` (trimesh swallows what a
    resolver raises) for the loader to raise once trimesh returns."""

    def __init__(self, policy: resources.ResourcePolicy, path: str):
        self.policy, self.path, self.file_name = policy, path, os.path.basename(path)
        self.refusal: SurfmapsError | None = None

    def get(self, name: str) -> bytes:
        """The bytes of the file ``name`` refers to (FileNotFoundError when it is missing)."""
        try:
            resolved = resources.resolve(self.policy, self.path, name.strip(),
                                         what="referenced file", is_uri=False)
            return resources.read_bytes(resolved, name=self.path)
        except errors.ReferenceNotFoundError:
            raise FileNotFoundError(name) from None
        except SurfmapsError as error:
            self.refusal = self.refusal or error
            raise

    __getitem__ = get


def _load_trimesh(path: str, policy: resources.ResourcePolicy) -> list[Mesh]:
    import trimesh  # lazily

    if path.lower().endswith(".obj"):
        with open(path, "rb") as handle:
            check_obj_indices(handle.read().decode("utf-8", "replace"), path)
    # split_objects: one mesh per OBJ object (trimesh merges objects otherwise); trimesh
    # returns groups sorted by name, not in file order.
    options = {"split_objects": True} if path.lower().endswith(".obj") else {}
    resolver = _PolicyResolver(policy, path)
    # trimesh logs a refused or missing texture with a traceback through logging's last-resort
    # handler (stderr); the one line about it is ours.
    trimesh_log = logging.getLogger("trimesh")
    if not trimesh_log.handlers:
        trimesh_log.addHandler(logging.NullHandler())
    loaded = trimesh.load(path, process=False, resolver=resolver, **options)
    if resolver.refusal is not None:
        raise resolver.refusal
    if isinstance(loaded, trimesh.Scene):
        items = list(loaded.geometry.items())
    else:
        items = [(os.path.basename(path), loaded)]
    stem = os.path.basename(path)
    meshes = []
    for key, geometry in items:
        if not isinstance(geometry, trimesh.Trimesh):
            continue
        name = stem if key == stem else f"{stem}:{key}"
        visual = getattr(geometry, "visual", None)
        uvs = getattr(visual, "uv", None)
        material = getattr(getattr(visual, "material", None), "name", None)
        if material is not None and re.fullmatch(r"material_\d+", material):
            material = None  # trimesh's placeholder name for "no material"
        # Normals only when the file had them: trimesh computes them lazily otherwise.
        cache = getattr(getattr(geometry, "_cache", None), "cache", {})
        normals = cache.get("vertex_normals")
        meshes.append(Mesh(positions=np.asarray(geometry.vertices, np.float32),
                           normals=None if normals is None else np.asarray(normals, np.float32),
                           uvs=None if uvs is None else np.asarray(uvs, np.float32),
                           faces=np.asarray(geometry.faces, np.int64), name=name,
                           material=material))
    return meshes


# surfmaps .npz ------------------------------------------------------------------------------


def _load_npz(path: str) -> list[Mesh]:
    """Our own .npz (``pK_uvs`` v up) or the Khronos reference layout (``pK_uvs_gltf``)."""
    with np.load(path, allow_pickle=False) as data:
        keys = set(data.files)
        prefixes = sorted({k.split("_", 1)[0] for k in keys if k.startswith("p") and "_" in k},
                          key=lambda p: int(p[1:]) if p[1:].isdigit() else 0)
        meshes = []
        for prefix in prefixes:
            def get(name):
                key = f"{prefix}_{name}"
                return data[key] if key in keys else None

            if get("positions") is None or get("faces") is None:
                continue
            uvs = get("uvs")
            if uvs is None and get("uvs_gltf") is not None:
                uvs = get("uvs_gltf").astype(np.float32).copy()
                uvs[:, 1] = 1 - uvs[:, 1]
            name = get("name")
            material = get("material")
            meshes.append(Mesh(positions=get("positions"), normals=get("normals"), uvs=uvs,
                               faces=get("faces"),
                               name=str(name) if name is not None else f"{os.path.basename(path)}:{prefix}",
                               material=str(material) if material is not None and str(material) else None,
                               tangents=get("tangents")))
    return meshes


# ------------------------------------------------------------------------------------------
# saving


def save(meshes: list[Mesh] | Mesh, path: str | os.PathLike) -> None:
    """Write meshes to .glb, .gltf (+ .bin), .obj or .npz, atomically (temporary file, then rename).

    .glb (.gltf the same, its buffer in ``<stem>.bin``): one glTF mesh and node per Mesh, POSITION (with min/max), NORMAL, TEXCOORD_0 (v flipped
    back to glTF's v down), TANGENT when present, uint32 indices, one material per distinct name.
    .obj: ``o``/``usemtl`` groups with v/vt/vn/f; OBJ has no tangent attribute, so tangents are
    written as ``#tangent x y z w`` comment lines that other readers ignore (the split vertices
    keep every tangent seam, so a MikkTSpace reader recomputes the same frames).
    .npz: per mesh K: pK_positions, pK_normals, pK_uvs (v up), pK_faces, pK_tangents and
    pK_binormals (w·cross(N, T)) when present, pK_name, pK_material.
    The output's folder is made when it does not exist (removed again if the write fails).
    Raises UsageError for another ending.
    """
    meshes = [meshes] if isinstance(meshes, Mesh) else list(meshes)
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    writers = {".glb": _save_glb, ".obj": _save_obj, ".npz": _save_npz}
    if ext not in writers and ext != ".gltf":
        raise UsageError(f"unsupported output format '{ext or path}' (expected one of "
                         f"{', '.join(SAVE_FORMATS)})", path=path)
    if ext == ".gltf":  # the .glb writer's document, written as .gltf + .bin (all or none)
        with tempfile.TemporaryDirectory() as folder:
            staged = os.path.join(folder, "mesh.glb")
            _save_glb(meshes, staged)
            document = gltf_document.load(staged, resources.policy_for(staged, root=folder))
        gltf_save.save(document, path)
        return
    with outputs.folder_for(path), atomic_path(path) as temp:
        writers[ext](meshes, temp)


def _save_npz(meshes: list[Mesh], path: str) -> None:
    arrays = {}
    for k, mesh in enumerate(meshes):
        arrays[f"p{k}_positions"] = np.asarray(mesh.positions, np.float32)
        arrays[f"p{k}_normals"] = np.asarray(mesh.normals, np.float32)
        arrays[f"p{k}_uvs"] = np.asarray(mesh.uvs, np.float32)
        arrays[f"p{k}_faces"] = np.asarray(mesh.faces, np.int32)
        arrays[f"p{k}_name"] = np.array(mesh.name)
        arrays[f"p{k}_material"] = np.array(mesh.material or "")
        if mesh.tangents is not None:
            tangents = np.asarray(mesh.tangents, np.float32)
            arrays[f"p{k}_tangents"] = tangents
            arrays[f"p{k}_binormals"] = binormals(mesh.normals, tangents)
    with open(path, "wb") as handle:
        np.savez(handle, **arrays)


def _rows(fmt: str, array: np.ndarray) -> str:
    """Format every row of a 2-D array with one printf pattern (no per-row Python loop)."""
    if len(array) == 0:
        return ""
    return ((fmt + "\n") * len(array)) % tuple(array.ravel().tolist())


def _short_name(name: str) -> str | None:
    """A mesh's name without the "file:" prefix ``load`` adds, so names survive round trips."""
    return (name.split(":", 1)[1] if ":" in name else name) or None


def _save_obj(meshes: list[Mesh], path: str) -> None:
    parts = ["# surfmaps OBJ: v up UVs; '#tangent x y z w' lines carry per-vertex tangents "
             "(bitangent = w·cross(N, T))\n"]
    base = 0
    for mesh in meshes:
        parts.append(f"o {(_short_name(mesh.name) or 'mesh').replace(' ', '_')}\n")
        if mesh.material:
            parts.append(f"usemtl {mesh.material.replace(' ', '_')}\n")
        parts.append(_rows("v %.9g %.9g %.9g", np.asarray(mesh.positions, np.float64)))
        parts.append(_rows("vt %.9g %.9g", np.asarray(mesh.uvs, np.float64)))
        parts.append(_rows("vn %.9g %.9g %.9g", np.asarray(mesh.normals, np.float64)))
        if mesh.tangents is not None:
            parts.append(_rows("#tangent %.9g %.9g %.9g %.9g", np.asarray(mesh.tangents, np.float64)))
        f = np.asarray(mesh.faces, np.int64) + base + 1
        parts.append(_rows("f %d/%d/%d %d/%d/%d %d/%d/%d", np.repeat(f, 3, axis=1)))
        base += len(mesh.positions)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("".join(parts))


def _save_glb(meshes: list[Mesh], path: str) -> None:
    import pygltflib as g  # lazily: only the .glb writer needs it

    blob = bytearray()
    doc = g.GLTF2(asset=g.Asset(version="2.0", generator=f"surfmaps {__version__}"),
                  scene=0, scenes=[g.Scene(nodes=[])], buffers=[], bufferViews=[], accessors=[],
                  meshes=[], nodes=[], materials=[])
    material_index: dict[str, int] = {}

    def add(array: np.ndarray, kind: str, component: int, target: int, bounds: bool = False) -> int:
        data = np.ascontiguousarray(array).tobytes()
        while len(blob) % 4:
            blob.append(0)
        doc.bufferViews.append(g.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(data),
                                            target=target))
        blob.extend(data)
        accessor = g.Accessor(bufferView=len(doc.bufferViews) - 1, componentType=component,
                              count=len(array), type=kind)
        if bounds:
            accessor.min = np.asarray(array).min(axis=0).astype(float).tolist()
            accessor.max = np.asarray(array).max(axis=0).astype(float).tolist()
        doc.accessors.append(accessor)
        return len(doc.accessors) - 1

    for mesh in meshes:
        positions = np.asarray(mesh.positions, np.float32)
        uv_gltf = np.asarray(mesh.uvs, np.float32).copy()
        uv_gltf[:, 1] = 1 - uv_gltf[:, 1]  # library v up → glTF v down
        attributes = g.Attributes(
            POSITION=add(positions, "VEC3", g.FLOAT, g.ARRAY_BUFFER, bounds=True),
            NORMAL=add(np.asarray(mesh.normals, np.float32), "VEC3", g.FLOAT, g.ARRAY_BUFFER),
            TEXCOORD_0=add(uv_gltf, "VEC2", g.FLOAT, g.ARRAY_BUFFER),
        )
        if mesh.tangents is not None:
            attributes.TANGENT = add(np.asarray(mesh.tangents, np.float32), "VEC4", g.FLOAT,
                                     g.ARRAY_BUFFER)
        indices = add(np.asarray(mesh.faces, np.uint32).ravel(), "SCALAR", g.UNSIGNED_INT,
                      g.ELEMENT_ARRAY_BUFFER)
        primitive = g.Primitive(attributes=attributes, indices=indices, mode=4)
        if mesh.material:
            if mesh.material not in material_index:
                material_index[mesh.material] = len(doc.materials)
                doc.materials.append(g.Material(name=mesh.material))
            primitive.material = material_index[mesh.material]
        short = _short_name(mesh.name)
        doc.meshes.append(g.Mesh(name=short, primitives=[primitive]))
        doc.nodes.append(g.Node(mesh=len(doc.meshes) - 1, name=short))
        doc.scenes[0].nodes.append(len(doc.nodes) - 1)
    if not doc.materials:
        doc.materials = None
    doc.buffers.append(g.Buffer(byteLength=len(blob)))
    doc.set_binary_blob(bytes(blob))
    doc.save_binary(path)
