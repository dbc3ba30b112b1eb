"""The registry of the CPU reference: every method's tracer and shadow, by method name.

``METHOD_FUNCTIONS[method](uv, view, sampler, material) -> ParallaxResult`` for every
normal-mapped method of ``surfmaps.material.records.METHODS`` (the thesis' methods from
``surfmaps.reference.parallax``, maxmip from ``surfmaps.reference.maxmip``), and
``shadow_function(method)`` the shadow that method's shader computes. A new tracer is one
module under surfmaps/reference/ (sharing surfmaps.reference._common) and one line here;
tests/test_layers.py checks that the names are exactly the materials' normal-mapped methods.
"""

from __future__ import annotations

from surfmaps.reference import maxmip, parallax

#: The tracer of every normal-mapped method, by name (the names are materials' NORMAL_MAPPED_METHODS).
METHOD_FUNCTIONS = {
    "normal": parallax.no_parallax, "parallax": parallax.parallax,
    "offset_limited": parallax.offset_limited, "iterative": parallax.iterative,
    "steep": parallax.steep, "pom": parallax.pom, "relief": parallax.relief,
    "maxmip": maxmip.maxmip,
}

#: The shadow each method's shader computes, where it is not the thesis' stepped
#: ``parallax.soft_shadow``: maxmip traces a disc light's rays through its max pyramid
#: (MAXMIP_SHADOWS).
SHADOW_FUNCTIONS = {"maxmip": maxmip.soft_shadow}


def shadow_function(method: str):
    """The shadow function (``soft_shadow``'s signature: uv, h0, light, sampler, material,
    fetches, index) the shader of ``method`` uses."""
    return SHADOW_FUNCTIONS.get(method, parallax.soft_shadow)
