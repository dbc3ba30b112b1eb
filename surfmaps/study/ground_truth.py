"""Moved to surfmaps.select.ground_truth (the measuring core that the study and ``method = "auto"``
share). This name stays an alias of that module while branches that import it here merge;
new code imports surfmaps.select.ground_truth."""

import sys

from surfmaps.select import ground_truth

sys.modules[__name__] = ground_truth
