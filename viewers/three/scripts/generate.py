"""Write viewers/three/src/generated.js from surfmaps' shader files and tables.

Run from anywhere: python3 viewers/three/scripts/generate.py (npm run generate does it). The
text comes from surfmaps.render.three_glsl.module_text; tests/test_viewer_three.py fails when
the committed file differs from it.
"""

from __future__ import annotations

from pathlib import Path

from surfmaps.files.atomic import atomic_path
from surfmaps.render.three_glsl import module_text

TARGET = Path(__file__).resolve().parents[1] / "src" / "generated.js"

if __name__ == "__main__":
    with atomic_path(TARGET) as temporary:
        Path(temporary).write_text(module_text(), encoding="utf-8")
    print(TARGET)
