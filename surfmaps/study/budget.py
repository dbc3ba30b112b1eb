"""Moved to surfmaps.select.budget (the measuring core that the study and ``method = "auto"``
share). This name stays an alias of that module while branches that import it here merge;
new code imports surfmaps.select.budget."""

import sys

from surfmaps.select import budget

sys.modules[__name__] = budget
