"""Measuring and choosing: the core that the error-versus-cost study (surfmaps.study) and
``method = "auto"`` share.

``ground_truth`` (exact ray / height-field intersections), ``metrics`` (error and cost of one
view), ``measure`` (method configurations, views, ``measure_view``, ``worst_over_azimuths``)
and ``budget`` (the cheapest configuration that meets an error budget, and the resolution of
``method = "auto"`` materials that the baker, ``surfmaps preview`` and ``validate`` run).
"""
