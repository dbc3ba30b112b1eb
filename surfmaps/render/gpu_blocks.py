"""Decode GPU block formats with the OpenGL driver's own decoder: what a GPU will sample.

``decode`` uploads a level's blocks (as a transcoder writes them) with glCompressedTexImage2D
and reads the texture back with glGetTexImage(GL_RGBA, GL_UNSIGNED_BYTE): the texels are the
driver's decode of the blocks (on Mesa llvmpipe its software decoders; on a GPU driver what the
GPU's sampler returns, or the driver's own decode where it unpacks a format on upload).
moderngl cannot upload compressed data (its ``texture()`` checks an uncompressed size), so the
GL entry points are called through ctypes (``eglGetProcAddress``) on the context
``surfmaps.render.context.get_context`` makes current.

The formats (``FORMATS``) carry the Khronos gl.xml enums; ``tests/test_ktx2_gpu.py`` checks
them against opengl-basisu's own table (``Target(name).info``), the transcoder that writes the
blocks. Every piece of GL state touched (the active unit's 2D texture binding, the pixel pack
and unpack buffer bindings, the pack alignment, row length and skips) is restored and the
texture deleted, so moderngl's view of the context is unchanged.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import RenderUnavailableError
from surfmaps.render.context import get_context


@dataclass(frozen=True)
class BlockFormat:
    """One GPU block format: 4 × 4 texel blocks of ``block_bytes`` bytes, its GL internal
    format, the channels it stores, and what provides it (an extension, or a core GL version
    as ``major * 100 + minor * 10``, moderngl's ``version_code``)."""

    name: str
    gl_internal_format: int
    block_bytes: int
    channels: str
    extensions: tuple[str, ...]
    core_version: int | None


FORMATS = {f.name: f for f in (
    BlockFormat("bc5", 0x8DBD, 16, "rg",  # GL_COMPRESSED_RG_RGTC2
                ("GL_ARB_texture_compression_rgtc", "GL_EXT_texture_compression_rgtc"), 300),
    BlockFormat("bc7", 0x8E8C, 16, "rgba",  # GL_COMPRESSED_RGBA_BPTC_UNORM
                ("GL_ARB_texture_compression_bptc", "GL_EXT_texture_compression_bptc"), 420),
    BlockFormat("astc_4x4", 0x93B0, 16, "rgba",  # GL_COMPRESSED_RGBA_ASTC_4x4_KHR
                ("GL_KHR_texture_compression_astc_ldr",), None),
    BlockFormat("etc2", 0x9278, 16, "rgba",  # GL_COMPRESSED_RGBA8_ETC2_EAC
                ("GL_ARB_ES3_compatibility",), 430),
    BlockFormat("eac_rg11", 0x9272, 16, "rg",  # GL_COMPRESSED_RG11_EAC
                ("GL_ARB_ES3_compatibility",), 430),
)}
"""The block formats ``decode`` takes, by the names ``surfmaps.files.ktx2.transcode`` uses."""

_GL_TEXTURE_2D = 0x0DE1
_GL_TEXTURE_BINDING_2D = 0x8069
_GL_RGBA = 0x1908
_GL_UNSIGNED_BYTE = 0x1401
_GL_TEXTURE_MIN_FILTER, _GL_TEXTURE_MAX_LEVEL, _GL_NEAREST = 0x2801, 0x813D, 0x2600
_GL_PIXEL_PACK_BUFFER, _GL_PIXEL_UNPACK_BUFFER = 0x88EB, 0x88EC
_GL_PIXEL_PACK_BUFFER_BINDING, _GL_PIXEL_UNPACK_BUFFER_BINDING = 0x88ED, 0x88EF
_PACK_STATE = {0x0D05: 4, 0x0D02: 0, 0x0D03: 0, 0x0D04: 0}
"""GL_PACK_ALIGNMENT, _ROW_LENGTH, _SKIP_ROWS, _SKIP_PIXELS and the values a tight RGBA8
readback needs."""

_SIGNATURES = {
    "glGetError": (ctypes.c_uint, ()),
    "glGetIntegerv": (None, (ctypes.c_uint, ctypes.POINTER(ctypes.c_int))),
    "glGenTextures": (None, (ctypes.c_int, ctypes.POINTER(ctypes.c_uint))),
    "glDeleteTextures": (None, (ctypes.c_int, ctypes.POINTER(ctypes.c_uint))),
    "glBindTexture": (None, (ctypes.c_uint, ctypes.c_uint)),
    "glBindBuffer": (None, (ctypes.c_uint, ctypes.c_uint)),
    "glPixelStorei": (None, (ctypes.c_uint, ctypes.c_int)),
    "glTexParameteri": (None, (ctypes.c_uint, ctypes.c_uint, ctypes.c_int)),
    "glCompressedTexImage2D": (None, (ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_int,
                                      ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_void_p)),
    "glGetTexImage": (None, (ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                             ctypes.c_void_p)),
}

_GL = None


def _functions():
    """The GL entry points above, through eglGetProcAddress (Mesa and glvnd answer core
    functions too: EGL_KHR_get_all_proc_addresses)."""
    global _GL
    if _GL is not None:
        return _GL
    name = ctypes.util.find_library("EGL") or "libEGL.so.1"
    try:
        egl = ctypes.CDLL(name)
    except OSError as error:
        raise RenderUnavailableError(f"no libEGL to find GL entry points: {error}") from None
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = (ctypes.c_char_p,)
    table = {}
    for function, (result, arguments) in _SIGNATURES.items():
        address = egl.eglGetProcAddress(function.encode())
        if not address:
            raise RenderUnavailableError(f"the OpenGL driver has no {function}")
        table[function] = ctypes.CFUNCTYPE(result, *arguments)(address)
    _GL = table
    return table


def supported(name: str, ctx=None) -> bool:
    """Whether the current driver decodes block format ``name`` (a key of FORMATS): one of
    its extensions is reported, or the context's version reaches the core version."""
    block = FORMATS[name]
    ctx = ctx or get_context()
    if block.core_version is not None and ctx.version_code >= block.core_version:
        return True
    return any(extension in ctx.extensions for extension in block.extensions)


def _integer(gl, parameter: int) -> int:
    value = ctypes.c_int(0)
    gl["glGetIntegerv"](parameter, ctypes.byref(value))
    return value.value


def decode(blocks: bytes, width: int, height: int, name: str) -> np.ndarray:
    """The driver's decode of one image of 4 × 4 blocks, as (height, width, 4) uint8 RGBA.

    blocks: ``ceil(width / 4) · ceil(height / 4)`` blocks of FORMATS[name].block_bytes bytes,
    row by row (the transcoder's layout; a level smaller than 4 × 4 is one block). Two-channel
    formats read back as (r, g, 0, 255), as a shader sampling them sees. Raises
    RenderUnavailableError when there is no context or the driver lacks the format, ValueError
    when ``blocks`` is not that many bytes, and RenderUnavailableError naming the GL error when
    the driver refuses the upload.
    """
    block = FORMATS[name]
    expected = -(-width // 4) * -(-height // 4) * block.block_bytes
    if width < 1 or height < 1 or len(blocks) != expected:
        raise ValueError(f"{name} {width}x{height} needs {expected} bytes of blocks, "
                         f"got {len(blocks)}")
    ctx = get_context()
    if not supported(name, ctx):
        raise RenderUnavailableError(
            f"the OpenGL driver ({ctx.info.get('GL_RENDERER', '?')}, GL "
            f"{ctx.version_code / 100:.1f}) does not decode {name} (needs "
            f"{' or '.join(block.extensions)})")
    gl = _functions()
    ctx.finish()  # moderngl's pending work done before its state is borrowed
    while gl["glGetError"]():  # errors left by others are not ours
        pass
    saved_texture = _integer(gl, _GL_TEXTURE_BINDING_2D)
    saved_pack = _integer(gl, _GL_PIXEL_PACK_BUFFER_BINDING)
    saved_unpack = _integer(gl, _GL_PIXEL_UNPACK_BUFFER_BINDING)
    saved_store = {p: _integer(gl, p) for p in _PACK_STATE}
    texture = ctypes.c_uint(0)
    out = np.zeros((height, width, 4), np.uint8)
    source = ctypes.create_string_buffer(bytes(blocks), len(blocks))
    try:
        gl["glGenTextures"](1, ctypes.byref(texture))
        gl["glBindTexture"](_GL_TEXTURE_2D, texture.value)
        gl["glBindBuffer"](_GL_PIXEL_PACK_BUFFER, 0)
        gl["glBindBuffer"](_GL_PIXEL_UNPACK_BUFFER, 0)
        for parameter, value in _PACK_STATE.items():
            gl["glPixelStorei"](parameter, value)
        gl["glTexParameteri"](_GL_TEXTURE_2D, _GL_TEXTURE_MAX_LEVEL, 0)
        gl["glTexParameteri"](_GL_TEXTURE_2D, _GL_TEXTURE_MIN_FILTER, _GL_NEAREST)
        gl["glCompressedTexImage2D"](_GL_TEXTURE_2D, 0, block.gl_internal_format, width, height,
                                     0, len(blocks), source)
        error = gl["glGetError"]()
        if error:
            raise RenderUnavailableError(
                f"the OpenGL driver refused {width}x{height} {name} blocks (GL error "
                f"0x{error:04X})")
        gl["glGetTexImage"](_GL_TEXTURE_2D, 0, _GL_RGBA, _GL_UNSIGNED_BYTE,
                            out.ctypes.data_as(ctypes.c_void_p))
        error = gl["glGetError"]()
        if error:
            raise RenderUnavailableError(
                f"the OpenGL driver could not read back {name} (GL error 0x{error:04X})")
    finally:
        for parameter, value in saved_store.items():
            gl["glPixelStorei"](parameter, value)
        gl["glBindBuffer"](_GL_PIXEL_PACK_BUFFER, saved_pack)
        gl["glBindBuffer"](_GL_PIXEL_UNPACK_BUFFER, saved_unpack)
        gl["glBindTexture"](_GL_TEXTURE_2D, saved_texture)
        if texture.value:
            gl["glDeleteTextures"](1, ctypes.byref(texture))
    return out
