"""Error against cost of every parallax method, measured against an exact ground truth.

- ``fields``: the study's height fields (smooth, walls, steps, white, grooves, constants,
  16-bit ramp, 8-bit smooth, sample materials).
- ``runner``: the grid (methods × parameters × fields × views × scales) on the CPU reference;
  ``glsl``: the same on the shaders' study mode; ``filters``: normal-map filter accuracy.
- ``stiff``: the named stiff/extreme-case suite; ``report``: report.json / report.md / Pareto
  PNGs.

The measuring core — the exact ground truth, the metrics, ``measure_view`` and the
error-budget rule of ``method = "auto"`` — is ``surfmaps.select``, which the baker uses too
(``select.ground_truth``, ``select.metrics``, ``select.measure``, ``select.budget``).

Nothing here is imported by ``import surfmaps``; ``surfmaps study`` is the CLI.
"""
