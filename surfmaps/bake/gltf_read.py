"""Moved to surfmaps.material.gltf_read (reading a baked asset is an input, below the bake). This name
stays an alias of that module while branches that import it here merge; new code imports
surfmaps.material.gltf_read."""

import sys

from surfmaps.material import gltf_read

sys.modules[__name__] = gltf_read
