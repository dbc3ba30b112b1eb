"""Error against cost of every parallax method, measured against an exact ground truth.

- ``ground_truth``: exact first hit / first exit of rays with the GL_LINEAR + GL_REPEAT
  bilinear height field (DDA over cells, stable quadratic roots), hard-shadow visibility, the
  disc-light soft-shadow truth, a dense-sampling cross-check, per-cell maxima.
- ``fields``: the study's height fields (smooth, walls, steps, white, grooves, constants,
  16-bit ramp, 8-bit smooth, sample materials).
- ``metrics``: UV/depth error, wrong hits, tunnelling, silhouettes, shadows, fetch cost.
- ``runner``: the grid (methods × parameters × fields × views × scales) on the CPU reference;
  ``glsl``: the same on the shaders' study mode; ``filters``: normal-map filter accuracy.
- ``stiff``: the named stiff/extreme-case suite; ``budget``: cheapest method within an error
  budget (the ``method = "auto"`` rule); ``report``: report.json / report.md / Pareto PNGs.

Nothing here is imported by ``import surfmaps``; ``surfmaps study`` is the CLI.
"""
