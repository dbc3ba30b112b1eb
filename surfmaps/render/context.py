"""Headless OpenGL context (moderngl, EGL) shared by the preview, validation and study.

moderngl is imported here, lazily: ``import surfmaps`` works without an OpenGL driver, and a
render raises RenderUnavailableError (CLI exit code 3) with the driver's message when no
OpenGL 3.3 core context can be made (no libEGL, no Mesa/NVIDIA driver).
"""

from __future__ import annotations

import os

from surfmaps.errors import RenderUnavailableError

#: Oldest OpenGL the bundled GLSL 3.30 shaders need.
REQUIRED_GL_VERSION = 330

_CONTEXT = None


def get_context():
    """The process-wide standalone moderngl context (created on first use).

    Backend: EGL, unless ``SURFMAPS_GL_BACKEND`` names another moderngl backend.
    Raises RenderUnavailableError when moderngl or the driver is missing or too old.
    """
    global _CONTEXT
    if _CONTEXT is not None:
        return _CONTEXT
    try:
        import moderngl
    except ImportError as error:  # pragma: no cover - moderngl is a dependency
        raise RenderUnavailableError(f"moderngl is not installed: {error}") from error
    backend = os.environ.get("SURFMAPS_GL_BACKEND", "egl")
    try:
        ctx = moderngl.create_standalone_context(require=REQUIRED_GL_VERSION, backend=backend)
    except Exception as error:
        raise RenderUnavailableError(
            f"no OpenGL {REQUIRED_GL_VERSION // 100}.{REQUIRED_GL_VERSION % 100 // 10} context "
            f"through {backend}: {error}") from error
    _CONTEXT = ctx
    return ctx


def renderer_name(ctx=None) -> str:
    """GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"."""
    ctx = ctx or get_context()
    return str(ctx.info.get("GL_RENDERER", "unknown"))


def available() -> bool:
    """True when a context can be made (tests use this to skip with a reason)."""
    try:
        get_context()
    except RenderUnavailableError:
        return False
    return True
