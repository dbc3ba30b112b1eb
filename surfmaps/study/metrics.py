"""Moved to surfmaps.select.metrics (the measuring core that the study and ``method = "auto"``
share). This name stays an alias of that module while branches that import it here merge;
new code imports surfmaps.select.metrics."""

import sys

from surfmaps.select import metrics

sys.modules[__name__] = metrics
