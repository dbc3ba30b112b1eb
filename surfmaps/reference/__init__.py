"""CPU (numpy, float64) reference of the preview's shading and every parallax method.

Written from the formulas of docs/methods.md (thesis 2.1-2.5, 3.1) independently of the GLSL,
for the flat preview quad with a known view (every pixel's ray in closed form), so the two
implementations check each other. ``render_reference`` mirrors
``surfmaps.render.preview.render(flat_quad(), ...)``; the study (issue 7) reuses the per-method
functions, registered by name in ``surfmaps.reference.methods``.
"""

from surfmaps.reference._common import MIN_VZ, ParallaxResult
from surfmaps.reference.methods import METHOD_FUNCTIONS, shadow_function
from surfmaps.reference.parallax import soft_shadow
from surfmaps.reference.quad import ReferenceResult, pixel_rays, quad_view, render_reference
from surfmaps.reference.sampling import SurfaceSampler, bilinear
from surfmaps.reference.shading import shade

__all__ = ["METHOD_FUNCTIONS", "MIN_VZ", "ParallaxResult", "ReferenceResult", "SurfaceSampler",
           "bilinear", "pixel_rays", "quad_view", "render_reference", "shade", "shadow_function",
           "soft_shadow"]
