"""Headless GLSL preview: the bundled shader library and the renderer (docs/shaders.md).

  shaders  GLSL sources specialised with a Plan's #defines (``sources_for_plan``), compile cache
  context  the moderngl EGL context (RenderUnavailableError, exit code 3, when none)
  preview  render a mesh + material + lights + camera (or a whole Scene) to a float32 image,
           study mode (final uv, ray depth, fetch count per pixel)
  camera   view/projection matrices and the standard validation views

Importing this package (or any module but ``context`` when a context is made) does not import
moderngl.
"""
