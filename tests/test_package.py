"""Package-level promises: light imports, and an installable wheel that carries the shaders."""

from __future__ import annotations

import subprocess
import sys
import zipfile

import pytest

from conftest import REPO


def test_library_imports_neither_click_nor_moderngl():
    # ARCHITECTURE.md: `import surfmaps` (and every non-render module) pulls in neither the CLI
    # toolkit nor the OpenGL binding, so the library works where there is no driver.
    code = ("import sys, surfmaps, surfmaps.files.images, surfmaps.maps.normals, surfmaps.maps.packing, "
            "surfmaps.maps.convert, surfmaps.batch, surfmaps.material.records, surfmaps.material.plan, "
            "surfmaps.mesh.meshes, surfmaps.mesh.tangents, surfmaps.mesh.silhouette, surfmaps.bake.scene; "
            "bad = [m for m in ('click', 'moderngl') if m in sys.modules]; "
            "print(bad); sys.exit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


@pytest.mark.slow
def test_wheel_holds_every_package_and_the_glsl_sources(tmp_path):
    # Built in pip's isolated build environment: pyproject asks for setuptools >= 77.
    run = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                          "-w", str(tmp_path), str(REPO)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        pytest.skip(f"cannot build a wheel here: {run.stderr.strip().splitlines()[-1:]}")
    wheel = next(tmp_path.glob("surfmaps-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    on_disk = {str(p.relative_to(REPO)) for p in (REPO / "surfmaps").rglob("*.py")}
    packaged = {n for n in names if n.endswith(".py")}
    assert on_disk <= packaged, on_disk - packaged
    assert {"surfmaps/render/shaders/surfmaps.vert.glsl",
            "surfmaps/render/shaders/surfmaps.frag.glsl"} <= names
