"""A fresh clone has only the repository: every test that reads the peer data beside it
(../shared/peer-data) skips, saying why, instead of failing."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

from conftest import REPO

PEER_DATA_NAMES = re.compile(r"\b(KHRONOS|PEER_DATA)\b")


@pytest.mark.slow
def test_peer_data_tests_skip_with_a_reason_when_the_folder_is_absent(tmp_path):
    # test_readme.py runs every README command (minutes) and only copies the Bevy cube's
    # maps when they are there (its lines then skip by the file check): left out here
    files = sorted(str(p) for p in (REPO / "tests").glob("test_*.py")
                   if p.name not in ("test_fresh_clone.py", "test_readme.py")
                   and PEER_DATA_NAMES.search(p.read_text(encoding="utf-8")))
    assert len(files) >= 10  # the search found the files that read the peer data
    env = dict(os.environ, SURFMAPS_PEER_DATA=str(tmp_path / "missing"))
    run = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider",
         "-m", "not gl and not peers", *files],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-2000:]
    skipped = [line for line in run.stdout.splitlines() if line.startswith("SKIPPED")]
    assert any(str(tmp_path / "missing") in line for line in skipped), run.stdout[-4000:]
    assert not [line for line in skipped if "empty parameter set" in line], skipped
