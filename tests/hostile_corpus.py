"""A generator of hostile and broken inputs for the CLI (docs/hostile-input.md lists the classes).

Every case is laid out under ``base``: ``base/root`` is the working directory and the only folder
a command may read from; ``base/outside`` holds files no output may ever contain (each holds the
CANARY bytes). A case is a name, the command line (run with ``root`` as the working
directory), the exit codes it may end with, and, for refusals, that nothing was written.
"""

from __future__ import annotations

import base64
import json
import os
import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

CANARY = b"SURFMAPS-CANARY-7f3c9e1d-outside-the-root"


@dataclass
class Case:
    name: str
    argv: list[str]
    exit_codes: tuple[int, ...] = (1,)
    # Written files must hold finite unit normals (for value cases that may succeed).
    check_normals: str | None = None
    needs_fifo: bool = False
    # A batch reports one line per refused entry, then its summary line.
    batch: bool = False
    outputs: list[str] = field(default_factory=list)


def layout(base: Path) -> tuple[Path, Path]:
    """Create base/root and base/outside (with canary files); return both."""
    root, outside = base / "root", base / "outside"
    root.mkdir(parents=True)
    outside.mkdir(parents=True)
    # A valid buffer for triangle_gltf, followed by the canary: a loader that follows an escaping
    # uri succeeds with it (and copies the canary along with the buffer).
    (outside / "secret.bin").write_bytes(triangle_blob() + CANARY)
    png_with_canary(outside / "secret_height.png")
    return root, outside


def png_with_canary(path: Path) -> None:
    """A valid 8x8 grey PNG whose tEXt chunk carries the canary (so copying it leaks it)."""
    raw = b"".join(b"\x00" + bytes(range(i * 8, i * 8 + 8)) for i in range(8))
    path.write_bytes(_png_bytes(8, 8, raw, extra=_chunk(b"tEXt", b"secret\x00" + CANARY)))


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(
        ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def _png_bytes(width: int, height: int, raw: bytes, *, extra: bytes = b"") -> bytes:
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + extra
            + _chunk(b"IDAT", zlib.compress(raw)) + _chunk(b"IEND", b""))


def png_bomb(path: Path, side: int = 17000) -> None:
    """A small PNG that claims side² grey texels (all zero; 17000² is just over the default
    limit of 2^28): a decompression bomb."""
    row = b"\x00" * (side + 1)
    packer = zlib.compressobj(1)
    body = b"".join(packer.compress(row) for _ in range(side)) + packer.flush()
    header = struct.pack(">IIBBBBB", side, side, 8, 0, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", body)
                     + _chunk(b"IEND", b""))


def triangle_blob() -> bytes:
    """The binary buffer of triangle_gltf: positions, normals, uvs, indices (padded)."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    normals = np.array([[0, 0, 1]] * 3, np.float32)
    uvs = np.array([[0, 0], [1, 0], [0, 1]], np.float32)
    indices = np.array([0, 1, 2, 0], np.uint16)
    return positions.tobytes() + normals.tobytes() + uvs.tobytes() + indices.tobytes()


def triangle_gltf(path: Path, *, buffer_uri: str | None = None, byte_length: int | None = None,
                  mutate=None) -> None:
    """A one-triangle .gltf with POSITION, NORMAL, TEXCOORD_0 and indices in an embedded or
    referenced buffer; ``mutate(document)`` may break it."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    normals = np.array([[0, 0, 1]] * 3, np.float32)
    uvs = np.array([[0, 0], [1, 0], [0, 1]], np.float32)
    indices = np.array([0, 1, 2, 0], np.uint16)       # padded to 4-byte alignment
    blob = positions.tobytes() + normals.tobytes() + uvs.tobytes() + indices.tobytes()
    uri = buffer_uri or "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    document = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3}]}],
        "buffers": [{"byteLength": byte_length or len(blob), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 24},
            {"buffer": 0, "byteOffset": 96, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }
    if mutate:
        mutate(document)
    path.write_text(json.dumps(document))


def obj_with_mtllib(path: Path, mtllib: str) -> None:
    """A one-triangle OBJ with UVs and normals that names ``mtllib`` and uses its material."""
    path.write_text(f"mtllib {mtllib}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                    "vn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1\n")


def material_toml(path: Path, height_map: str) -> None:
    path.write_text(f'method = "normal"\nheight_map = "{height_map}"\nscale = 0.05\n')


def height_png(path: Path, size: int = 16) -> None:
    ramp = np.tile(np.arange(size, dtype=np.uint8) * (255 // max(size - 1, 1)), (size, 1))
    path.write_bytes(_png_bytes(size, size, b"".join(b"\x00" + r.tobytes() for r in ramp)))


def zero_packed_png(path: Path) -> None:
    """An 8x8 8-bit RGBA PNG of zeros: a 'packed map' whose RGB decodes to (−1, −1, −1)."""
    from surfmaps.files import images

    images.write_image(path, np.zeros((8, 8, 4), np.float32), bits=8)


def float_exr(path: Path, values: np.ndarray) -> None:
    from surfmaps.files import images

    images.write_image(path, values.astype(np.float32), bits="float")


def build_cases(base: Path) -> list[Case]:
    """Lay out every hostile input under ``base`` and return the cases that use them."""
    root, outside = layout(base)
    secret = outside / "secret.bin"
    out = root / "out"
    out.mkdir()
    cases: list[Case] = []

    # --- references that leave the root (glTF buffers, material paths) -----------------------
    escapes = {
        "absolute": str(secret),
        "dotdot": "../outside/secret.bin",
        "percent-dotdot": "%2E%2E/outside/secret.bin",
        "file-uri": "file://" + str(secret),
        "proc-environ": "/proc/self/environ",
    }
    (root / "link.bin").symlink_to(secret)
    escapes["symlink-out"] = "link.bin"
    for label, uri in escapes.items():
        name = f"evil_{label}.gltf"
        triangle_gltf(root / name, buffer_uri=uri,
                      byte_length=len(triangle_blob()) + len(CANARY))
        cases.append(Case(f"tangents/buffer-{label}", ["tangents", name, "-o", f"out/{label}.glb"],
                          outputs=[f"out/{label}.glb"]))
        cases.append(Case(f"bounds/buffer-{label}", ["bounds", name]))
    # An OBJ's mtllib, and the texture an MTL inside the root names (trimesh's own resolver
    # would join them to the OBJ's folder): refused like every reference.
    (outside / "secret.mtl").write_bytes(b"newmtl m\nKd 1 0 0\n# " + CANARY + b"\n")
    (root / "escaping.mtl").write_text("newmtl m\nKd 1 0 0\nmap_Kd ../outside/secret_height.png\n")
    for label, mtllib in {"mtllib-dotdot": "../outside/secret.mtl",
                          "mtllib-absolute": str(outside / "secret.mtl"),
                          "mtl-map-kd-dotdot": "escaping.mtl"}.items():
        obj_with_mtllib(root / f"evil_{label}.obj", mtllib)
        cases.append(Case(f"tangents/obj-{label}", ["tangents", f"evil_{label}.obj", "-o",
                                                    f"out/{label}.glb"],
                          outputs=[f"out/{label}.glb"]))
        cases.append(Case(f"bounds/obj-{label}", ["bounds", f"evil_{label}.obj"]))
    (root / "evil_texture.ply").write_text(
        "ply\nformat ascii 1.0\ncomment TextureFile ../outside/secret_height.png\n"
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float texture_u\nproperty float texture_v\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n")
    cases.append(Case("bounds/ply-texturefile-dotdot", ["bounds", "evil_texture.ply"]))
    for label, where in {"absolute": str(outside / "secret_height.png"),
                         "dotdot": "../outside/secret_height.png"}.items():
        material_toml(root / f"mat_{label}.toml", where)
        cases.append(Case(f"bake/height-{label}", ["bake", f"mat_{label}.toml", "-o",
                                                   f"out/bake_{label}", "--no-validate",
                                                   "--mesh", "quad"],
                          outputs=[f"out/bake_{label}"]))

    # --- bombs and limits --------------------------------------------------------------------
    png_bomb(root / "bomb_height.png")
    for command in ("normal", "pack"):
        cases.append(Case(f"{command}/png-bomb", [command, "bomb_height.png", "-o",
                                                  f"out/bomb_{command}.png"],
                          outputs=[f"out/bomb_{command}.png"]))
    cases.append(Case("info/png-bomb", ["info", "bomb_height.png"]))

    # --- FIFOs and other non-regular files ---------------------------------------------------
    os.mkfifo(root / "fifo_height.png")
    cases.append(Case("normal/fifo", ["normal", "fifo_height.png", "-o", "out/fifo.png"],
                      needs_fifo=True, outputs=["out/fifo.png"]))
    triangle_gltf(root / "fifo_buffer.gltf", buffer_uri="fifo_height.png")
    cases.append(Case("tangents/buffer-fifo", ["tangents", "fifo_buffer.gltf", "-o",
                                               "out/fifo.glb"], needs_fifo=True,
                      outputs=["out/fifo.glb"]))
    batch_in = root / "batch_in"
    batch_in.mkdir()
    os.mkfifo(batch_in / "pipe_height.png")
    height_png(batch_in / "good_height.png")
    cases.append(Case("batch/fifo-entry", ["batch", "batch_in", "-o", "out/batch"],
                      needs_fifo=True, batch=True))
    cases.append(Case("normal/directory", ["normal", "batch_in", "-o", "out/dir.png"],
                      outputs=["out/dir.png"]))

    # --- broken files --------------------------------------------------------------------------
    (root / "latin1.toml").write_bytes('method = "normal"\n# caf\xe9\n'.encode("latin-1"))
    cases.append(Case("bake/non-utf8-toml", ["bake", "latin1.toml", "-o", "out/latin1",
                                             "--no-validate"], outputs=["out/latin1"]))

    # TOML nested 50,000 levels deep (issue 21, item 6): tomllib recurses once per level.
    (root / "deep_array.toml").write_text('method = "normal"\nx = ' + "[" * 50000
                                          + "]" * 50000 + "\n")
    (root / "deep_table.toml").write_text('method = "normal"\nx = ' + "{a = " * 50000
                                          + "}" * 50000 + "\n")
    for label in ("array", "table"):
        cases.append(Case(f"bake/deep-{label}-toml", ["bake", f"deep_{label}.toml", "-o",
                                                      f"out/deep_{label}", "--no-validate"],
                          outputs=[f"out/deep_{label}"]))
    cases.append(Case("validate/deep-array-toml", ["validate", "deep_array.toml"]))
    cases.append(Case("preview/deep-array-toml", ["preview", "deep_array.toml", "-o",
                                                  "out/deep_preview.png"],
                      outputs=["out/deep_preview.png"]))
    deep_batch = root / "deep_batch"
    deep_batch.mkdir()
    height_png(deep_batch / "good_height.png")
    (deep_batch / "deep.toml").write_text('height_map = "good_height.png"\nx = ' + "[" * 50000
                                          + "]" * 50000 + "\n")
    cases.append(Case("batch/deep-toml-fails-alone", ["batch", "deep_batch", "-o",
                                                      "out/deep_batch"], batch=True))
    # A PNG where a material TOML belongs (item 23): says what it is, not a UTF-8 error.
    height_png(root / "image.toml", 8)
    cases.append(Case("bake/png-named-as-toml", ["bake", "image.toml", "-o", "out/image",
                                                 "--no-validate"], outputs=["out/image"]))

    # A numeric key without a bound (item 8): auto at 1e-300° traced rays of 10^302 texels.
    height_png(root / "auto_height.png")
    (root / "auto_tiny.toml").write_text('method = "auto"\nheight_map = "auto_height.png"\n'
                                         'error_budget = 1\nbudget_elevation_deg = 1e-300\n')
    cases.append(Case("bake/auto-elevation-1e-300", ["bake", "auto_tiny.toml", "--mesh", "quad",
                                                     "-o", "out/auto_tiny", "--no-validate"],
                      outputs=["out/auto_tiny"]))

    # The scene graph read outside the strict reader (item 7), click's three-line usage
    # errors (item 9), an all-zero packed map unpacked into normals of length √3 (item 11).
    triangle_gltf(root / "scene_string.gltf", mutate=lambda d: d.update(scene="0"))
    triangle_gltf(root / "zero_matrix.gltf",
                  mutate=lambda d: d["nodes"][0].update(matrix=[0] * 16))
    for label in ("scene_string", "zero_matrix"):
        cases.append(Case(f"preview/{label}", ["preview", f"{label}.gltf", "-o",
                                                f"out/{label}.png"], exit_codes=(1, 3),
                          outputs=[f"out/{label}.png"]))
    for option, value in (("--max-pixels", "0"), ("--png-level", "99")):
        cases.append(Case(f"normal/option{option}-{value}", ["normal", "ramp_height.png", "-o",
                                                            "out/option.png", option, value],
                          exit_codes=(2,), outputs=["out/option.png"]))
    # One texture the preview cannot decode (item 13): drawn without it, not exit 1.
    (root / "texture.ktx2").write_bytes(b"\xabKTX 20\xbb\r\n\x1a\n" + bytes(64))

    def ktx2_texture(document):
        document["materials"] = [{"name": "m", "normalTexture": {"index": 0}}]
        document["textures"] = [{"source": 0}]
        document["images"] = [{"uri": "texture.ktx2"}]
        document["meshes"][0]["primitives"][0]["material"] = 0

    triangle_gltf(root / "ktx2_texture.gltf", mutate=ktx2_texture)
    cases.append(Case("preview/ktx2-texture", ["preview", "ktx2_texture.gltf", "-o",
                                               "out/ktx2.png"], exit_codes=(0, 3)))
    zero_packed_png(root / "zero_packed.png")
    cases.append(Case("unpack/rgb-zero", ["unpack", "zero_packed.png", "-o", "out/unpacked"],
                      outputs=["out/unpacked"]))

    def short_stride(document):
        document["bufferViews"][0]["byteStride"] = 4

    def float_indices(document):
        document["accessors"][3]["componentType"] = 5126

    def unknown_required(document):
        document["extensionsUsed"] = ["EXT_from_the_future"]
        document["extensionsRequired"] = ["EXT_from_the_future"]

    def accessor_past_buffer(document):
        document["accessors"][0]["count"] = 3000

    for label, mutate in {"short-stride": short_stride, "float-indices": float_indices,
                          "unknown-required": unknown_required,
                          "accessor-past-buffer": accessor_past_buffer}.items():
        triangle_gltf(root / f"broken_{label}.gltf", mutate=mutate)
        cases.append(Case(f"tangents/{label}", ["tangents", f"broken_{label}.gltf", "-o",
                                                f"out/{label}.glb"], outputs=[f"out/{label}.glb"]))
    (root / "zero_index.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                         "vn 0 0 1\nf 0/0/0 1/1/1 2/2/1\n")
    cases.append(Case("tangents/obj-index-0", ["tangents", "zero_index.obj", "-o",
                                               "out/zero.glb"], outputs=["out/zero.glb"]))
    jpeg = _small_jpeg()
    (root / "truncated_height.jpg").write_bytes(jpeg[: len(jpeg) // 2])
    cases.append(Case("normal/truncated-jpeg", ["normal", "truncated_height.jpg", "-o",
                                                "out/truncated.png"], outputs=["out/truncated.png"]))
    (root / "empty_height.png").write_bytes(b"")
    cases.append(Case("normal/empty-file", ["normal", "empty_height.png", "-o", "out/empty.png"],
                      outputs=["out/empty.png"]))

    # --- extreme values: refuse, or write finite unit normals ---------------------------------
    height_png(root / "ramp_height.png", 64)
    cases.append(Case("normal/scale-1e38", ["normal", "ramp_height.png", "-o", "out/huge.exr",
                                            "--scale", "1e38", "--bits", "float"],
                      exit_codes=(0, 1, 2), check_normals="out/huge.exr"))
    cases.append(Case("normal/depth-1e60", ["normal", "ramp_height.png", "-o", "out/deep.exr",
                                            "--depth", "1e60", "--texture-size", "1",
                                            "--bits", "float"],
                      exit_codes=(0, 1, 2), check_normals="out/deep.exr"))
    spike = np.zeros((32, 32), np.float32)
    spike[5, 7] = 3e38
    float_exr(root / "spike_height.exr", spike)
    cases.append(Case("normal/texel-3e38", ["normal", "spike_height.exr", "-o", "out/spike.exr",
                                            "--bits", "float"],
                      exit_codes=(0, 1), check_normals="out/spike.exr"))
    float_exr(root / "huge_height.exr", np.full((16, 16), 1e30, np.float32)
              * np.linspace(0, 1, 16, dtype=np.float32))
    cases.append(Case("normal/heights-1e30", ["normal", "huge_height.exr", "-o",
                                              "out/huge30.png"],
                      exit_codes=(0, 1), check_normals="out/huge30.png"))
    return cases


def _small_jpeg() -> bytes:
    import cv2

    image = (np.random.default_rng(3).random((64, 64)) * 255).astype(np.uint8)
    ok, encoded = cv2.imencode(".jpg", image)
    assert ok
    return encoded.tobytes()
