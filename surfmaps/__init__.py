"""surfmaps: height maps to normal maps, packed textures, tangent frames and shader-ready assets.

The library is pure functions on numpy arrays and small dataclasses. Importing it pulls in
neither click (the CLI) nor moderngl (the preview renderer).
"""

__version__ = "0.1.0"
