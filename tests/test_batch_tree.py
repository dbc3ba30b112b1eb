"""A generated texture library for the batch tests (helpers, plus a check of the generator).

``make_tree(root)`` writes a nested folder of small height maps in mixed formats and bit depths
(8/16-bit PNG, 8/16-bit TIFF, half/float EXR, RGB-saved-gray PNG), names with spaces and
non-ASCII characters, files that are not height maps, and the bad inputs a real library holds:
a truncated PNG, a zero-byte file, a text file named ``x_height.png``, a NaN EXR, a file nobody
may read (mode 000) and a symlink loop. Maps are 32-64 texels so the tests stay fast.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from surfmaps.files import images

BAD_REASONS = {  # key -> a word the failure reason must contain
    "broken/trunc_height.png": "truncated",
    "broken/zero_height.png": "empty",
    "broken/x_height.png": "decode",
    "broken/nan_height.exr": "non-finite",
    "broken/loop_height.png": "symbolic links",
}
LOCKED = "broken/locked_height.png"


@dataclass
class Tree:
    root: Path
    good: list[str] = field(default_factory=list)  # keys of height maps that must convert
    bad: dict[str, str] = field(default_factory=dict)  # key -> expected word in the reason
    other: list[str] = field(default_factory=list)  # files that are not height maps


def height_field(seed: int, rows: int, cols: int) -> np.ndarray:
    """A smooth, seeded, tileable height field in [0, 1] (float32)."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:rows, 0:cols].astype(np.float32)
    h = np.zeros((rows, cols), np.float32)
    for _ in range(3):
        fx, fy = rng.integers(1, 4, size=2)
        phase = rng.random() * 6.28
        h += np.sin(2 * np.pi * (fx * x / cols + fy * y / rows) + phase).astype(np.float32)
    return ((h - h.min()) / max(float(np.ptp(h)), 1e-6)).astype(np.float32)


def make_tree(root: Path, *, locked: bool = True) -> Tree:
    """Write the library under ``root`` and say what is in it."""
    tree = Tree(root=Path(root))
    seed = 0

    def put(key: str, rows=32, cols=32, bits=8, rgb=False):
        nonlocal seed
        seed += 1
        path = tree.root / key
        path.parent.mkdir(parents=True, exist_ok=True)
        h = height_field(seed, rows, cols)
        images.write_image(path, np.dstack([h, h, h]) if rgb else h, bits=bits)
        tree.good.append(key)

    for i in range(16):
        put(f"r{i:02d}_height.png", bits=8)
    for i in range(10):
        put(f"stone/granite {i}_disp.png", rows=48, bits=16)
    for i in range(8):
        put(f"stone/deep/level2/b{i}_bump.exr", bits="half" if i % 2 else "float")
    for i in range(8):
        put(f"wood/w{i}_h.tif", cols=64, bits=16 if i % 2 else 8)
    for i in range(6):
        put(f"wood/Plank_{i}_Height_2K.png", bits=16)
    put("wood/painted_height.png", rgb=True)
    put("Ünïcode dossier/café crème_height.png")
    put("Ünïcode dossier/naïve mörtel_disp.exr", bits="half")
    put("Ünïcode dossier/日本_bump.png", bits=16)
    put("with space/a b c_height.tif")

    for key in ("r00_albedo.png", "stone/notes.txt", "wood/w0_normal.png", ".hidden/z_height.png"):
        path = tree.root / key
        path.parent.mkdir(parents=True, exist_ok=True)
        if key.endswith(".png"):
            images.write_image(path, height_field(99, 32, 32), bits=8)
        else:
            path.write_text("not an image")
        if not key.startswith("."):
            tree.other.append(key)

    broken = tree.root / "broken"
    broken.mkdir()
    good_png = tree.root / "r00_height.png"
    data = good_png.read_bytes()
    (broken / "trunc_height.png").write_bytes(data[: len(data) // 2])
    (broken / "zero_height.png").write_bytes(b"")
    (broken / "x_height.png").write_text("this is a text file, not a PNG\n")
    nan = height_field(7, 32, 32)
    nan[5, 9] = np.nan
    images.write_image(broken / "nan_height.exr", nan, bits="float", allow_nonfinite=True)
    os.symlink("loop_height.png", broken / "loop_height.png")
    tree.bad.update(BAD_REASONS)
    if locked:
        locked_path = tree.root / LOCKED
        images.write_image(locked_path, height_field(8, 32, 32), bits=8)
        locked_path.chmod(0)
        tree.bad[LOCKED] = "ermission denied"
    return tree


def test_tree_holds_fifty_good_maps_and_every_bad_kind(tmp_path):
    tree = make_tree(tmp_path / "lib")
    assert len(tree.good) >= 50
    assert len(set(tree.good)) == len(tree.good)
    assert any(not key.isascii() for key in tree.good) and any(" " in key for key in tree.good)
    assert (tmp_path / "lib/broken/zero_height.png").stat().st_size == 0
