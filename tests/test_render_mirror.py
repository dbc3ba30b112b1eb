"""Khronos NormalTangentMirrorTest through the preview: every test cell — real geometry, normal
maps, and the mirrored normal-mapped columns (tangent w = −1) — lights from the light's side,
with the same strength as the geometric bumps. Ignoring the supplied handedness (w := +1) flips
the mirrored cells, which the same measurement detects (the control case)."""

from __future__ import annotations

import os
import tempfile

import numpy as np
import pytest

from surfmaps.material.records import Camera, Material, PointLight
from surfmaps.render import context, preview

from conftest import KHRONOS, needs_peer_data

MODEL = KHRONOS / "NormalTangentMirrorTest" / "NormalTangentMirrorTest.glb"

pytestmark = [
    pytest.mark.skipif(not context.available(), reason="no OpenGL 3.3 context (EGL)"),
    needs_peer_data(MODEL),
]

SIZE = (384, 384)
CAMERA = Camera(position=(0.0, -0.07, 5.5), target=(0.0, -0.07, 0.0), fov_deg=30.0)
MATERIAL = Material(name="mirror", method="normal", specular=(0.0, 0.0, 0.0),
                    ambient=(0.05, 0.05, 0.05))


@pytest.fixture(scope="module")
def model():
    import pygltflib

    from surfmaps.files import images
    from surfmaps.mesh import meshes

    gltf = pygltflib.GLTF2().load(str(MODEL))
    texture = gltf.textures[gltf.materials[0].normalTexture.index]
    view = gltf.bufferViews[gltf.images[texture.source].bufferView]
    data = gltf.binary_blob()[view.byteOffset:view.byteOffset + view.byteLength]
    handle, name = tempfile.mkstemp(suffix=".png")
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        normal_map = images.read_image(name).pixels[..., :3]
    finally:
        os.remove(name)
    mesh = meshes.load(str(MODEL))[0]
    assert mesh.tangents is not None and (mesh.tangents[:, 3] < 0).any()
    return mesh, normal_map


def _cell_contrast(mesh, normal_map, light, axis):
    """Per test cell (square connected regions of the picture): mean brightness of the half
    toward the light minus the other half (axis 1: left-right, axis 0: top-bottom)."""
    from scipy import ndimage

    out = preview.render(mesh, MATERIAL, [PointLight(position=light)], CAMERA,
                         surface_map=normal_map, size=SIZE)
    lum = out.image[..., :3].mean(axis=2)
    labels, count = ndimage.label(out.coverage)
    contrasts = []
    for index, box in enumerate(ndimage.find_objects(labels), start=1):
        rows, cols = box[0].stop - box[0].start, box[1].stop - box[1].start
        if min(rows, cols) < 20 or not 0.8 < rows / cols < 1.25:
            continue  # labels and the base plate, not test cells
        mask = labels == index
        position = np.indices(mask.shape)[axis]
        middle = np.median(position[mask])
        contrasts.append(lum[mask & (position < middle)].mean()
                         - lum[mask & (position > middle)].mean())
    return np.array(contrasts)


@pytest.mark.parametrize("light, axis", [((-20.0, 0.0, 6.0), 1), ((0.0, 20.0, 6.0), 0)],
                         ids=["lit from the left", "lit from the top"])
def test_every_cell_including_mirrored_ones_lights_like_the_geometry(model, light, axis):
    mesh, normal_map = model
    contrast = _cell_contrast(mesh, normal_map, light, axis)
    assert len(contrast) == 40  # 2 blocks x 4 columns x 5 rows
    assert (contrast > 0.05).all(), contrast
    # normal-mapped cells (mirrored or not) look like the geometric bumps: within 25 %
    assert contrast.max() / contrast.min() < 1.25, contrast


def test_ignoring_the_supplied_handedness_flips_the_mirrored_cells(model):
    mesh, normal_map = model
    from dataclasses import replace

    broken = replace(mesh, tangents=mesh.tangents.copy())
    broken.tangents[:, 3] = 1.0
    contrast = _cell_contrast(broken, normal_map, (-20.0, 0.0, 6.0), 1)
    assert (contrast < 0).sum() >= 8, contrast
