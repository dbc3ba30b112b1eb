"""Headless preview render: a mesh + material + point lights + camera -> float32 RGBA image.

The program comes from ``surfmaps.material.plan.needs(material, len(lights))`` and the bundled GLSL
(``surfmaps.render.shader_sources``), so the preview runs exactly what a baked asset embeds. The image
is read back from an RGBA32F target with row 0 = top (as image files store it). Frame time is
the wall clock around draw + ``ctx.finish()`` (GL timer queries are unreliable on llvmpipe,
docs/peers.md), median over ``frames`` timed frames after one warm-up frame.

``study=True`` compiles the same program with STUDY_MODE: each covered pixel holds
(u', v', ray depth, texture fetches) instead of a colour; background pixels hold
(0, 0, 0, -1). Two more RGBA32F attachments then hold each fragment's ray inputs as the GPU
computed them in float32 (``RenderResult.study_entry_uv``, ``study_view``), so the CPU
reference can trace from exactly the same inputs (surfmaps.study.glsl).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.errors import UsageError
from surfmaps.files import srgb
from surfmaps.maps import pyramid
from surfmaps.material import parameters
from surfmaps.material import plan as plan_module
from surfmaps.material.records import MAX_LIGHTS, PRIMITIVES, Camera, Material, PointLight
from surfmaps.material.surface import (
    base_color_codes,
    base_color_for_material,
    surface_map_for_material,
)
from surfmaps.mesh import meshes, silhouette, tangents
from surfmaps.mesh.meshes import Mesh
from surfmaps.mesh.primitives import BUILDERS, flat_quad
from surfmaps.render import camera as camera_module
from surfmaps.render import shader_sources
from surfmaps.render.context import get_context, renderer_name

#: Clear colour of colour renders (alpha 0 = not covered) and of study renders (fetches -1).
BACKGROUND = (0.0, 0.0, 0.0, 0.0)
STUDY_BACKGROUND = (0.0, 0.0, 0.0, -1.0)
#: Size (width, height) of a picture for people to look at: ``surfmaps preview``'s default and
#: the bake's ``previews/`` (its validation compares smaller views, validate.DEFAULT_SIZE).
PICTURE_SIZE = (512, 512)


@dataclass
class RenderResult:
    """One rendered frame.

    image: (H, W, 4) float32, row 0 = top. Colour renders: linear RGB (not clamped) and alpha
    1 where the mesh covers the pixel, 0 elsewhere. Study renders: (u', v', depth, fetches),
    fetches = -1 where nothing was drawn. frame_ms: median wall-clock ms of draw + finish.
    renderer: GL_RENDERER. defines: the program's #defines. uniforms / attributes: active names
    in the linked program. compile_ms: time to get the program (0 when cached).
    """

    image: np.ndarray
    frame_ms: float
    renderer: str
    defines: dict
    uniforms: list[str] = field(default_factory=list)
    attributes: list[str] = field(default_factory=list)
    compile_ms: float = 0.0
    frame_times_ms: list[float] = field(default_factory=list)
    #: Study renders only: (H, W, 2) entry uv (v_uv) and (H, W, 3) tangent-space unit view
    #: toward the eye, per pixel as the fragment shader had them (float32); None otherwise.
    study_entry_uv: np.ndarray | None = None
    study_view: np.ndarray | None = None
    #: Study renders only: (H, W) float32 per pixel, maxmip's flag: 1 the exact first hit, 0
    #: the walk ran out of its budget (a safe, too-shallow depth), −1 a method that claims no
    #: exactness (docs/maxmip.md, "What is guaranteed"); None otherwise.
    study_converged: np.ndarray | None = None

    @property
    def coverage(self) -> np.ndarray:
        """(H, W) bool: pixels the mesh was drawn to."""
        return self.image[..., 3] > (-0.5 if shader_sources.STUDY_MODE in self.defines else 0.5)

    def as_dict(self) -> dict:
        return {"frame_ms": self.frame_ms, "renderer": self.renderer, "defines": self.defines,
                "compile_ms": self.compile_ms, "shape": list(self.image.shape)}


def material_uniforms(material: Material, lights, camera: Camera, mesh: Mesh,
                      bounds=None, aspect: float = 1.0, *, model=None) -> dict:
    """Every uniform value a program may read, by name (the program sets those it declares).

    Counts (iterations, steps) are ints (plan.GLSL_TYPES); the shader clamps them in float to
    [0, MAX_STEPS_BOUND] (docs/conventions.md).
    """
    model = np.eye(4) if model is None else np.asarray(model, dtype=np.float64)
    values = {
        "u_model": model, "u_normal_matrix": np.linalg.inv(model[:3, :3]).T,
        "u_view": camera_module.view_matrix(camera),
        "u_projection": camera_module.projection_matrix(camera.fov_deg, aspect),
        "u_camera_position": tuple(camera.position),
        **parameters.uniform_values(material),  # the material -> uniform table
        **parameters.light_uniform_values(lights),
        "u_uv_bounds": tuple(bounds if bounds is not None
                             else silhouette.uv_bounds(mesh).as_vec4()),
        **plan_module.TEXTURE_UNITS,
    }
    return values


def _set_uniform(member, value) -> None:
    if isinstance(value, np.ndarray) and value.ndim == 2:
        member.write(np.ascontiguousarray(value.T, dtype=np.float32).tobytes())
    elif isinstance(value, list):
        member.write(np.asarray(value, dtype=np.float32).tobytes())
    else:
        member.value = value


#: Texel formats of ``texture_bits``: bits -> (moderngl dtype, numpy code type). 8 and 16 are
#: normalised integers (GL_RGBA8 / GL_RGBA16: value = code / (2^bits − 1)), None 32-bit float.
_TEXEL_FORMATS = {8: ("f1", np.uint8), 16: ("nu2", np.uint16)}


def _texture(ctx, image: np.ndarray, mipmaps: bool = False, repeat: bool = True,
             bits: int | None = None):
    image = np.asarray(image, dtype=np.float32)
    if image.ndim == 2:
        image = image[..., None]
    h, w, c = image.shape
    # Row 0 of the image is the top (v = 1): GL's first row is t = 0, so flip.
    data = np.ascontiguousarray(image[::-1])
    if bits is None:
        texture = ctx.texture((w, h), c, data.tobytes(), dtype="f4")
    else:
        if bits not in _TEXEL_FORMATS:
            raise UsageError(f"texture bits must be 8, 16 or None (float), not {bits!r}")
        dtype, code_type = _TEXEL_FORMATS[bits]
        top = float(2 ** bits - 1)
        codes = np.rint(np.clip(data, 0.0, 1.0) * top).astype(code_type)
        texture = ctx.texture((w, h), c, codes.tobytes(), dtype=dtype)
    _set_sampling(texture, mipmaps, repeat)
    return texture


def _set_sampling(texture, mipmaps: bool, repeat: bool) -> None:
    # GL_REPEAT for tiling maps, GL_CLAMP_TO_EDGE for decals (material.edges)
    texture.repeat_x = texture.repeat_y = bool(repeat)
    import moderngl  # third-party, needs a driver: imported only where GL objects are made

    if mipmaps:
        texture.build_mipmaps()
        texture.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    else:
        texture.filter = (moderngl.LINEAR, moderngl.LINEAR)


def _srgb_texture(ctx, codes: np.ndarray, mipmaps: bool = False, repeat: bool = True):
    """An 8-bit sRGB colour texture (GL_SRGB8_ALPHA8) of (H, W, 3) uint8 codes, row 0 = top.

    The GPU decodes each texel to linear (IEC 61966-2-1) before filtering and before the
    shader sees it, as glTF viewers sample ``baseColorTexture``; the shader's
    ``textureGrad`` then returns linear colour with no GLSL change (docs/colour.md). Mipmaps
    (pictures only: validation renders without) come from the driver's glGenerateMipmap.
    """
    h, w, c = codes.shape
    data = np.ascontiguousarray(codes[::-1], dtype=np.uint8)  # GL's first row is t = 0
    texture = ctx.texture((w, h), c, data.tobytes(), dtype="f1",
                          internal_format=srgb.GL_SRGB8_ALPHA8)
    _set_sampling(texture, mipmaps, repeat)
    return texture


@dataclass
class _Drawable:
    """One mesh ready to draw: program, vertex array, textures by unit, uniform values."""

    program: object
    vao: object
    textures: list
    values: dict
    plan: object
    attributes: list
    compile_ms: float


#: Texture unit of a glTF model's emissiveTexture (preview only: the plan's units are 0–2).
EMISSIVE_UNIT = 3


def _prepare(ctx, mesh: Mesh, material: Material, lights, camera: Camera, *, surface_map,
             base_color_map, bounds, aspect, study, lighting, normal_convention, mipmaps,
             resources: list, model=None, surface_bits: int | None = None,
             emissive=None) -> _Drawable:
    """Compile (cached) and upload what drawing ``mesh`` with ``material`` needs; every GL
    object made is appended to ``resources`` (the caller releases them). emissive: None, or
    (factor (3,) linear RGB, texels (H, W, C) sRGB-encoded in [0, 1] or None): light the
    surface gives off, added unlit (glTF's emissiveFactor × emissiveTexture)."""
    the_plan = plan_module.needs(material, len(lights), lighting=lighting)
    defines = the_plan.defines
    if emissive is not None:
        defines = {**defines, "USE_EMISSIVE": None}
        if emissive[1] is not None:
            defines["USE_EMISSIVE_MAP"] = None
    started = time.perf_counter()
    program = shader_sources.compile_program(ctx, defines, study=study)
    compile_ms = (time.perf_counter() - started) * 1000.0
    textures = []
    if "u_surface_map" in the_plan.textures:
        if surface_map is None:
            raise UsageError(f"{material.name}: method {material.method} needs a surface map")
        surface = np.asarray(surface_map, dtype=np.float32)
        if surface.ndim != 3 or surface.shape[2] not in (3, 4):
            raise UsageError(f"surface_map must be (H, W, 3|4), got {surface.shape}")
        if the_plan.needs_height and surface.shape[2] != 4:
            raise UsageError(f"{material.name}: method {material.method} needs the height "
                             f"channel (RGBA surface map)")
        if normal_convention == "directx":
            surface = surface.copy()
            surface[..., 1] = 1.0 - surface[..., 1]
        elif normal_convention != "opengl":
            raise UsageError(f"normal_convention must be opengl or directx, "
                             f"not {normal_convention!r}")
        texture = _texture(ctx, surface, mipmaps, _repeats(material), bits=surface_bits)
        resources.append(texture)
        textures.append((texture, 0))
        if "u_height_pyramid" in the_plan.textures:
            # the atlas of the max pyramid of the heights as uploaded (the same texel format:
            # exact bounds); read with texelFetch, so the filter does not matter; rows flipped
            # back to top-down
            atlas = pyramid.atlas(pyramid.build(surface[..., 3]))[::-1]
            chain = _texture(ctx, atlas, False, True, bits=surface_bits)
            resources.append(chain)
            textures.append((chain, plan_module.TEXTURE_UNITS["u_height_pyramid"]))
    if "u_base_color_map" in the_plan.textures:
        if base_color_map is None:
            base_color_map = base_color_for_material(material)
        base = _srgb_texture(ctx, base_color_codes(base_color_map), mipmaps, _repeats(material))
        resources.append(base)
        textures.append((base, 1))
    if the_plan.needs_tangents and mesh.tangents is None:
        raise UsageError(f"{mesh.name or 'mesh'}: method {material.method} needs tangents")

    values = material_uniforms(material, lights, camera, mesh, bounds, aspect, model=model)
    if emissive is not None:
        values["u_emissive"] = tuple(float(x) for x in np.clip(
            np.nan_to_num(np.asarray(emissive[0], np.float64), nan=0.0), 0.0, 1.0))
        if emissive[1] is not None:
            glow = _srgb_texture(ctx, base_color_codes(emissive[1]), mipmaps, _repeats(material))
            resources.append(glow)
            textures.append((glow, EMISSIVE_UNIT))
            values["u_emissive_map"] = EMISSIVE_UNIT
    arrays = {"a_position": mesh.positions, "a_normal": mesh.normals, "a_uv": mesh.uvs,
              "a_tangent": mesh.tangents}
    if mesh.tangents is not None:
        arrays["a_binormal"] = meshes.binormals(mesh.normals, mesh.tangents)
    formats = {"a_position": "3f", "a_normal": "3f", "a_uv": "2f", "a_tangent": "4f",
               "a_binormal": "3f"}
    active = [name for name in program if name in arrays]
    content = []
    for name in active:
        buffer = ctx.buffer(np.ascontiguousarray(arrays[name], dtype=np.float32).tobytes())
        resources.append(buffer)
        content.append((buffer, formats[name], name))
    index = ctx.buffer(np.ascontiguousarray(mesh.faces, dtype=np.int32).tobytes())
    resources.append(index)
    vao = ctx.vertex_array(program, content, index_buffer=index, index_element_size=4)
    resources.append(vao)
    return _Drawable(program=program, vao=vao, textures=textures, values=values, plan=the_plan,
                     attributes=active, compile_ms=compile_ms)


def _repeats(material: Material) -> bool:
    """Texture wrap of a material: repeat unless its edges are "clamp" (decals)."""
    return getattr(material, "edges", "wrap") != "clamp"


def _draw(drawable: _Drawable) -> None:
    import moderngl  # third-party, needs a driver (see _texture)

    program = drawable.program
    for name in program:
        if name in drawable.values and hasattr(program[name], "value"):
            _set_uniform(program[name], drawable.values[name])
    for texture, unit in drawable.textures:
        texture.use(unit)
    drawable.vao.render(moderngl.TRIANGLES)


def _frames(ctx, drawables, size, study: bool, frames: int, resources: list):
    """Draw ``drawables`` into a fresh RGBA32F + depth target, 1 warm-up + ``frames`` timed
    frames; returns ((H, W, 4) float32 image with row 0 = top, [ms per timed frame], the
    study attachments [(H, W, 4), (H, W, 4)]: ray entry and view; [] without study)."""
    import moderngl  # third-party, needs a driver (see _texture)

    width, height = size
    attachments = [ctx.texture((width, height), 4, dtype="f4")
                   for _ in range(3 if study else 1)]
    depth = ctx.depth_renderbuffer((width, height))
    fbo = ctx.framebuffer(color_attachments=attachments, depth_attachment=depth)
    resources.extend([fbo, *attachments, depth])
    fbo.use()
    ctx.viewport = (0, 0, width, height)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
    clear = STUDY_BACKGROUND if study else BACKGROUND
    times = []
    for frame in range(max(1, int(frames)) + 1):
        ctx.finish()
        start = time.perf_counter()
        fbo.clear(*clear, depth=1.0)
        for drawable in drawables:
            _draw(drawable)
        ctx.finish()
        if frame > 0:
            times.append((time.perf_counter() - start) * 1000.0)
    def read(attachment: int) -> np.ndarray:
        data = np.frombuffer(fbo.read(components=4, dtype="f4", attachment=attachment),
                             dtype=np.float32)
        return data.reshape(height, width, 4)[::-1].copy()

    return read(0), times, [read(k) for k in range(1, len(attachments))]


def _size(size) -> tuple[int, int]:
    width, height = (int(size[0]), int(size[1]))
    if width < 1 or height < 1:
        raise UsageError(f"size must be positive, not {size}")
    return width, height


def render(mesh: Mesh, material: Material, lights=None, camera: Camera | None = None, *,
           surface_map: np.ndarray | None = None, base_color_map: np.ndarray | None = None,
           bounds=None, size=(256, 256), study: bool = False, lighting: str | None = None,
           normal_convention: str = "opengl", frames: int = 1, mipmaps: bool = False,
           surface_bits: int | None = None, ctx=None) -> RenderResult:
    """Render ``mesh`` with ``material`` headlessly (OpenGL 3.3 core through EGL).

    mesh: Mesh with tangents (V, 4) when the method normal-maps. lights: up to 8 PointLight
    (default one at (0, 0, 3)). camera: Camera (default ``camera_for_view(90)``).
    surface_map: (H, W, 3|4) float in [0, 1], row 0 = top: RGB encoded normal, A height (see
    ``surface_map_from_height``); required by every normal-mapped method, 4 channels for the
    parallax ones. normal_convention: "opengl" or "directx" (green is negated on upload: the
    shaders use OpenGL's +Y = +v). base_color_map: (H, W, C) sRGB-encoded texels (default: read
    from ``material.base_color_map``), uploaded as GL_SRGB8_ALPHA8 (docs/colour.md).
    bounds: silhouette UV bounds (default: the mesh's).
    size: (width, height) in pixels. study: STUDY_MODE output (see module doc).
    frames: timed frames after the warm-up one (frame_ms is their median).
    mipmaps: trilinear filtering of the maps (less aliasing in pictures; the CPU reference
    samples level 0 only, so validation renders without). surface_bits: texel format of the
    surface map (and the max pyramid): None 32-bit float (R32F-exact heights), 16 or 8 a
    normalised integer texture as a baked PNG is sampled (values rounded to code/(2^bits−1)).
    Raises RenderUnavailableError (no context), ShaderCompileError, UsageError.
    """
    lights = list(lights) if lights else [PointLight()]
    camera = camera or camera_module.camera_for_view(90.0)
    width, height = _size(size)
    ctx = ctx or get_context()
    resources = []
    try:
        drawable = _prepare(ctx, mesh, material, lights, camera, surface_map=surface_map,
                            base_color_map=base_color_map, bounds=bounds,
                            aspect=width / height, study=study, lighting=lighting,
                            normal_convention=normal_convention, mipmaps=mipmaps,
                            resources=resources, surface_bits=surface_bits)
        image, times, rays = _frames(ctx, [drawable], (width, height), study, frames,
                                     resources)
        program = drawable.program
        return RenderResult(image=image, frame_ms=float(np.median(times)),
                            renderer=renderer_name(ctx),
                            defines=program_defines(drawable.plan, study),
                            uniforms=[n for n in program if not n.startswith("a_")],
                            attributes=drawable.attributes, compile_ms=drawable.compile_ms,
                            frame_times_ms=times,
                            study_entry_uv=rays[0][..., :2] if rays else None,
                            study_view=rays[1][..., :3] if rays else None,
                            study_converged=rays[0][..., 2] if rays else None)
    finally:
        for resource in reversed(resources):
            resource.release()


def render_scene(scene, camera: Camera | None = None, *, lights=None, size=PICTURE_SIZE,
                 frames: int = 1, mipmaps: bool = True, surface_maps: dict | None = None,
                 ctx=None) -> RenderResult:
    """Render every mesh of a ``surfmaps.material.records.Scene`` with its material in one picture.

    Meshes are primitives ("quad", "cube", "cylinder", "sphere") or files (every primitive of
    the file, placed by the file's node hierarchy), placed by the entry's translation, rotation
    and scale; tangents are computed (surfmaps.mesh.tangents) where a
    material normal-maps and the file has none; silhouette bounds are per mesh. camera:
    default the scene's; lights: default the scene's. surface_maps: material name -> map
    (default built from the material's files). ``defines`` of the result is the first mesh's;
    ``frame_ms`` covers all meshes.
    """
    lights = list(lights) if lights else list(scene.lights)
    camera = camera or scene.camera
    width, height = _size(size)
    ctx = ctx or get_context()
    maps = dict(surface_maps or {})
    resources = []
    try:
        drawables = []
        for entry in scene.meshes:
            material = scene.materials[entry.material]
            if material.name not in maps:
                maps[material.name] = surface_map_for_material(material)
            placement = entry.matrix()
            for mesh, matrix in _scene_meshes(entry.source,
                                              plan_module.needs(material, len(lights))):
                drawables.append(_prepare(
                    ctx, mesh, material, lights, camera, surface_map=maps[material.name],
                    base_color_map=None, bounds=None, aspect=width / height, study=False,
                    lighting=None, normal_convention="opengl", mipmaps=mipmaps,
                    resources=resources, model=placement @ matrix))
        image, times, _rays = _frames(ctx, drawables, (width, height), False, frames, resources)
        first = drawables[0]
        return RenderResult(image=image, frame_ms=float(np.median(times)),
                            renderer=renderer_name(ctx), defines=program_defines(first.plan),
                            uniforms=[n for n in first.program if not n.startswith("a_")],
                            attributes=first.attributes,
                            compile_ms=sum(d.compile_ms for d in drawables),
                            frame_times_ms=times)
    finally:
        for resource in reversed(resources):
            resource.release()


def render_parts(parts, camera: Camera, lights, *, size=PICTURE_SIZE, frames: int = 1,
                 mipmaps: bool = True, study: bool = False, ctx=None) -> RenderResult:
    """Render several meshes in one picture, each with its own material, model matrix and maps.

    parts: iterable of (Mesh, Material, model (4, 4) float64 or None, surface map (H, W, 3|4)
    or None, base colour map (H, W, C) or None[, emissive]); maps as in ``render``; emissive
    (optional): None or (factor (3,) linear, sRGB texels or None), see ``_prepare``. lights:
    up to 8 PointLight. study: STUDY_MODE output with the ray inputs, as ``render``. ``defines`` of the
    result is the first part's; ``frame_ms`` covers all parts.
    """
    lights = list(lights) if lights else [PointLight()]
    width, height = _size(size)
    ctx = ctx or get_context()
    resources = []
    try:
        drawables = [_prepare(ctx, mesh, material, lights, camera, surface_map=surface,
                              base_color_map=base, bounds=None, aspect=width / height,
                              study=study, lighting=None, normal_convention="opengl",
                              mipmaps=mipmaps, resources=resources, model=model,
                              emissive=extra[0] if extra else None)
                     for mesh, material, model, surface, base, *extra in parts]
        if not drawables:
            raise UsageError("nothing to draw")
        image, times, rays = _frames(ctx, drawables, (width, height), study, frames, resources)
        first = drawables[0]
        return RenderResult(image=image, frame_ms=float(np.median(times)),
                            renderer=renderer_name(ctx),
                            defines=program_defines(first.plan, study),
                            uniforms=[n for n in first.program if not n.startswith("a_")],
                            attributes=first.attributes,
                            compile_ms=sum(d.compile_ms for d in drawables),
                            frame_times_ms=times,
                            study_entry_uv=rays[0][..., :2] if rays else None,
                            study_view=rays[1][..., :3] if rays else None)
    finally:
        for resource in reversed(resources):
            resource.release()


def _scene_meshes(source: str, the_plan) -> list[tuple[Mesh, np.ndarray]]:
    """(mesh, world matrix from the file's nodes) of a scene entry's source."""
    if source in PRIMITIVES:
        return [(mesh_for(source), np.eye(4))]
    loaded = [(p.mesh, p.matrix) for p in meshes.load_placed(source)]
    if the_plan.needs_tangents:
        loaded = [(mesh if mesh.tangents is not None else tangents.with_tangents(mesh)[0], m)
                  for mesh, m in loaded]
    return loaded


def program_defines(the_plan, study: bool = False) -> dict:
    """The #defines the renderer compiles for a plan (the plan's, plus STUDY_MODE)."""
    defines = dict(the_plan.defines)
    if study:
        defines[shader_sources.STUDY_MODE] = None
    return defines


def contact_sheet(mesh: Mesh, material: Material, methods, lights=None, camera=None, *,
                  surface_map=None, size=(256, 256), gap: int = 4, **options):
    """Render ``material`` once per method, side by side (like the thesis' figures 2.12-2.29),
    each cell labelled with its method's name in a strip above it.

    Returns ((H + label strip, n*W + (n-1)*gap, 4) float32 image, [RenderResult per method]).
    """
    import cv2  # third-party, heavy: only for the labels of a contact sheet

    methods = list(methods)
    results = [render(mesh, replace(material, method=method), lights, camera,
                      surface_map=surface_map, size=size, **options) for method in methods]
    w, h = int(size[0]), int(size[1])
    label = max(14, h // 12)
    sheet = np.zeros((h + label, len(results) * (w + gap) - gap, 4), dtype=np.float32)
    sheet[..., 3] = 1.0
    for i, (method, result) in enumerate(zip(methods, results)):
        left = i * (w + gap)
        sheet[label:, left:left + w] = result.image
        strip = np.zeros((label, w, 3), np.uint8)  # OpenCV draws text on 8-bit images only
        cv2.putText(strip, method, (3, label - 4), cv2.FONT_HERSHEY_SIMPLEX,
                    0.4 * label / 14, (255, 255, 255), 1, cv2.LINE_AA)
        sheet[:label, left:left + w, :3] = strip / np.float32(255)
    return sheet, results


def ring_lights(count: int, *, elevation_deg: float = 40.0, distance: float = 3.0,
                first_azimuth_deg: float = 180.0) -> list[PointLight]:
    """``count`` (1..8) white point lights evenly around the quad at ``elevation_deg``; the
    first from ``first_azimuth_deg`` (180 = from -x, the left of the default views). Diffuse,
    specular and ambient are divided by ``count`` so the total light stays the same."""
    if not 1 <= count <= MAX_LIGHTS:
        raise UsageError(f"light count must be 1..{MAX_LIGHTS}, not {count}")
    e = math.radians(elevation_deg)
    lights = []
    for i in range(count):
        a = math.radians(first_azimuth_deg + 360.0 * i / count)
        position = (distance * math.cos(e) * math.cos(a), distance * math.cos(e) * math.sin(a),
                    distance * math.sin(e))
        share = 1.0 / count
        lights.append(PointLight(position=position, ambient=(0.1 * share,) * 3,
                                 diffuse=(share,) * 3, specular=(share,) * 3))
    return lights


def mesh_for(name: str | None) -> Mesh:
    """The preview mesh: None or "quad" -> ``flat_quad()`` (the validation geometry); "cube",
    "cylinder", "sphere" -> surfmaps.mesh.primitives with tangents (surfmaps.mesh.tangents)."""
    if name in (None, "quad"):
        return flat_quad()
    if name not in BUILDERS:
        raise UsageError(f"mesh must be one of {', '.join(PRIMITIVES)}, not {name!r}")
    mesh, _report = tangents.with_tangents(BUILDERS[name]())
    return mesh


def to_display(image: np.ndarray, linear: bool = False) -> np.ndarray:
    """(H, W, 4) colour render -> (H, W, 3) float32 in [0, 1] for an 8-bit picture, background
    black. The shaders write linear light (what the validation compares); a display shows
    sRGB-encoded values (IEC 61966-2-1, ``srgb.from_linear``, as glTF viewers encode their
    framebuffers), so that is the default; ``linear``: the linear values clamped, for analysis.
    A picture written from it should say which (``images.write_image(..., srgb=not linear)``)."""
    rgb = np.where(image[..., 3:4] > 0.5, image[..., :3], 0.0)
    rgb = np.clip(np.nan_to_num(rgb, nan=0.0), 0.0, 1.0)
    return (rgb if linear else srgb.from_linear(rgb)).astype(np.float32)
