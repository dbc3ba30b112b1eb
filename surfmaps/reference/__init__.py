"""CPU (numpy, float64) reference of the preview's shading and every parallax method.

Written from the formulas of docs/methods.md (thesis 2.1-2.5, 3.1) independently of the GLSL,
for the flat preview quad with a known view (every pixel's ray in closed form), so the two
implementations check each other. ``quad.render_reference`` mirrors
``surfmaps.render.preview.render(flat_quad(), ...)``; the study reuses the per-method
functions, registered by name in ``surfmaps.reference.methods``.
"""
