"""Shared fixtures: analytic height fields (and their exact gradients) built in code."""

from __future__ import annotations

import importlib.util
import os
import textwrap
from pathlib import Path

import numpy as np
import pytest

from surfmaps.errors import EncoderUnavailableError
from surfmaps.files import ktx2

REPO = Path(__file__).resolve().parents[1]
SAMPLES = REPO / "sample_textures"
# The reference models (PROVENANCE.md there) live beside the repository, never in it; a
# checkout elsewhere names them with SURFMAPS_PEER_DATA. Tests that read them skip without them.
PEER_DATA = Path(os.environ.get("SURFMAPS_PEER_DATA") or REPO.parent / "shared" / "peer-data")
KHRONOS = PEER_DATA / "khronos"


def _have_basisu() -> bool:
    try:
        ktx2.find_basisu()
    except EncoderUnavailableError:
        return False
    return True


# --- KTX2: the basisu encoder and the opengl-basisu transcoder (.ci/install.d/50-ktx2.sh) ---
HAVE_BASISU = _have_basisu()
HAVE_TRANSCODER = importlib.util.find_spec("opengl_basisu") is not None
needs_basisu = pytest.mark.skipif(not HAVE_BASISU, reason="no basisu encoder "
                                  "(.ci/install.d/50-ktx2.sh installs npm basisu)")
# (No "OpenGL" in the reason: that word marks a test gl, below.)
needs_transcoder = pytest.mark.skipif(not HAVE_TRANSCODER, reason="no Basis Universal "
                                      "transcoder (.ci/install.d/50-ktx2.sh pip-installs it)")


def needs_peer_data(*paths):
    """A skipif marker for a test that reads these files or folders of the peer data."""
    missing = [Path(p) for p in paths if not Path(p).exists()]
    return pytest.mark.skipif(bool(missing), reason=(
        f"peer data {missing[0]} absent (../shared/peer-data beside the repository, or "
        "SURFMAPS_PEER_DATA)" if missing else "peer data present"))


def khronos_models():
    """The Khronos models (.glb/.gltf) as pytest params named by stem; without the peer data, one
    param that skips with the reason (an empty parameter set would not say why)."""
    found = sorted(p for p in KHRONOS.glob("*/*") if p.suffix in (".glb", ".gltf"))
    if found:
        return [pytest.param(p, id=p.stem) for p in found]
    return [pytest.param(KHRONOS, id="khronos", marks=needs_peer_data(KHRONOS))]


def texel_grid(rows: int, cols: int):
    """Column and row coordinates of texel centres, in texels (float64)."""
    row, col = np.mgrid[0:rows, 0:cols].astype(np.float64)
    return col, row


def sine_field(rows: int, cols: int, period_cols: float, period_rows: float, amplitude=0.5):
    """h = 0.5 + a sin(2πx/Px) sin(2πy/Py) and its exact slopes per texel (dh/dcol, dh/drow)."""
    x, y = texel_grid(rows, cols)
    wx, wy = 2 * np.pi / period_cols, 2 * np.pi / period_rows
    height = 0.5 + amplitude * np.sin(wx * x) * np.sin(wy * y)
    dh_dcol = amplitude * wx * np.cos(wx * x) * np.sin(wy * y)
    dh_drow = amplitude * wy * np.sin(wx * x) * np.cos(wy * y)
    return height, dh_dcol, dh_drow


def gaussian_field(size: int, sigma: float):
    """A Gaussian bump centred in the map, with exact slopes and third derivatives per texel."""
    x, y = texel_grid(size, size)
    dx, dy = x - size / 2, y - size / 2
    g = np.exp(-(dx**2 + dy**2) / (2 * sigma**2))
    s2 = sigma**2
    slopes = (-dx / s2 * g, -dy / s2 * g)
    # d3/dx3 of the Gaussian, and the mixed d3/dxdy2, per axis (used for truncation bounds).
    third = {
        "xxx": (3 * dx / s2**2 - dx**3 / s2**3) * g,
        "yyy": (3 * dy / s2**2 - dy**3 / s2**3) * g,
        "xyy": (-dx / s2) * (dy**2 / s2**2 - 1 / s2) * g,
        "yxx": (-dy / s2) * (dx**2 / s2**2 - 1 / s2) * g,
    }
    return g, slopes, third


def analytic_normals(dh_dcol, dh_drow, scale, rows, cols):
    """The docs/conventions.md normal: normalize(-s W dh/dcol, +s H dh/drow, 1), float64."""
    n = np.stack([-scale * cols * dh_dcol, scale * rows * dh_drow, np.ones_like(dh_dcol)], -1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def write(folder, name, text):
    """Write dedented ``text`` to folder/name; return the path (material and scene TOMLs)."""
    path = os.path.join(folder, name)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(textwrap.dedent(text))
    return path


@pytest.fixture
def folder(tmp_path):
    """A folder holding a placeholder h.png that TOML files can name as their height map."""
    (tmp_path / "h.png").write_bytes(b"not read by the loader")
    return str(tmp_path)


def error_of(function, *args) -> str:
    """The message of the MaterialError that function(*args) raises."""
    from surfmaps.errors import MaterialError

    with pytest.raises(MaterialError) as info:
        function(*args)
    return str(info.value)


@pytest.fixture
def sample_heights():
    return sorted(SAMPLES.glob("*_height.png"))


# --- Markers: gl, peers, browser, slow (pyproject.toml; CONTRIBUTING.md, "Test lanes") ---
# A test needs OpenGL, a peer tool or headless Chromium when one of its skipif markers (its own
# or its module's) skips for want of one, or when it carries the marker explicitly (tests that
# skip from inside their body). Chromium is an external tool too: a browser test is also a
# peers test, so `pytest -m "not gl and not peers"` is still the fast lane.

#: Words of a skip reason that name an OpenGL context / an external tool.
GL_REASON_WORDS = ("opengl",)
PEER_REASON_WORDS = ("gltf-validator", "osgconv", "osgautocapture", "xvfb", "glslang",
                     "mikktspace", "nvcompress", "node", "basisu")
BROWSER_REASON_WORDS = ("chromium",)
#: Fixtures that create an OpenGL context.
GL_FIXTURES = ("ctx", "walls_gate_rows")
#: What SURFMAPS_GL_BACKEND is set to when a run deselects the gl tests: a moderngl backend
#: that does not exist, so no test of the fast lane can make a context, even by accident
#: (surfmaps.render.context then raises RenderUnavailableError, exit code 3).
NO_GL_BACKEND = "none-fast-lane"


def _skip_reasons(item):
    for mark in item.iter_markers("skipif"):
        reason = mark.kwargs.get("reason", "")
        yield str(reason).lower()


@pytest.hookimpl(tryfirst=True)  # before -m deselects by marker
def pytest_collection_modifyitems(config, items):
    for item in items:
        reasons = list(_skip_reasons(item))
        fixtures = getattr(item, "fixturenames", ())
        if any(w in r for r in reasons for w in GL_REASON_WORDS) or \
                any(f in fixtures for f in GL_FIXTURES):
            item.add_marker(pytest.mark.gl)
        if any(w in r for r in reasons for w in PEER_REASON_WORDS):
            item.add_marker(pytest.mark.peers)
        if any(w in r for r in reasons for w in BROWSER_REASON_WORDS):
            item.add_marker(pytest.mark.browser)
            item.add_marker(pytest.mark.peers)


def pytest_configure(config):
    """In a run that deselects ``gl`` (``-m "not gl ..."``), make OpenGL unavailable."""
    expression = config.getoption("markexpr", "")
    if not expression:
        return
    try:
        from _pytest.mark.expression import Expression

        keeps_gl = Expression.compile(expression).evaluate(lambda name, **_: name == "gl")
    except Exception:  # pytest reports a bad -m expression itself
        return
    if not keeps_gl:
        os.environ["SURFMAPS_GL_BACKEND"] = NO_GL_BACKEND
