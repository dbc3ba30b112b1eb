"""`surfmaps batch` end to end, in subprocesses: bad files, --json, dry runs, farm commands,
progress only on a terminal, and interruption by SIGINT and SIGKILL."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from surfmaps import batch
from surfmaps.files import images

from test_batch_tree import height_field, make_tree

SURFMAPS = [sys.executable, "-m", "surfmaps.cli.main"]
# Root reads any file whatever its mode; without these capabilities it is refused like anyone.
SETPRIV = ["setpriv", "--inh-caps=-dac_override,-dac_read_search",
           "--bounding-set=-dac_override,-dac_read_search"]


def surfmaps(*args, drop_root_read=False, **kwargs) -> subprocess.CompletedProcess:
    command = SURFMAPS + [str(arg) for arg in args]
    if drop_root_read:
        command = SETPRIV + command
    return subprocess.run(command, capture_output=True, text=True, timeout=120, **kwargs)


def json_lines(text: str) -> list[dict]:
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def visible_files(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*")
            if p.is_file() and not any(part.startswith(".") for part in p.relative_to(folder).parts)}


def can_deny_reads() -> bool:
    if os.geteuid() != 0:
        return True
    return shutil.which("setpriv") is not None and subprocess.run(
        SETPRIV + ["true"], capture_output=True).returncode == 0


def test_library_with_bad_files_converts_the_good_ones_and_lists_the_bad(tmp_path):
    locked = can_deny_reads()  # else (root without setpriv) the mode-000 case cannot be made
    tree = make_tree(tmp_path / "lib", locked=locked)
    run = surfmaps("batch", tree.root, "-o", tmp_path / "out", "-j", "2", "--json",
                   drop_root_read=locked and os.geteuid() == 0)
    assert run.returncode == 1, run.stderr
    lines = json_lines(run.stdout)
    jobs = {line["key"]: line for line in lines if line["type"] == "job"}
    (summary,) = [line for line in lines if line["type"] == "summary"]
    assert lines[-1] is summary or lines[-1] == summary
    assert {key for key, line in jobs.items() if line["status"] == "done"} == set(tree.good)
    for key, word in tree.bad.items():
        assert jobs[key]["status"] == "failed" and word in jobs[key]["reason"], jobs[key]
    assert summary["failed"] == len(tree.bad) and summary["done"] == len(tree.good)
    assert {f["input"] for f in summary["failures"]} == {str(tree.root / k) for k in tree.bad}
    assert summary["exit_code"] == 1 and summary["bytes"] > 0
    # Exactly the good ones on disk, each complete; nothing partial, no temporary files.
    out = tmp_path / "out"
    assert visible_files(out) == {os.path.splitext(k)[0] + "_normal.png" for k in tree.good}
    for key in visible_files(out):
        assert images.read_image(out / key).channels == 3
    assert not [p for p in out.rglob("*.tmp*")]
    assert run.stderr == ""  # --json: no progress, no logs
    if not locked:
        pytest.skip("running as root without setpriv: the mode-000 file case was left out")


def test_human_output_one_line_per_bad_file_and_a_summary(tmp_path):
    tree = make_tree(tmp_path / "lib", locked=False)
    run = surfmaps("batch", tree.root, "-o", tmp_path / "out", "--include", "broken/*",
                   "--include", "r0*")
    assert run.returncode == 1
    errors = [line for line in run.stderr.splitlines() if line.startswith("surfmaps: ")]
    assert len(errors) == len(tree.bad)
    assert all(line.startswith(f"surfmaps: {tree.root}/broken/") for line in errors)
    assert "\r" not in run.stderr  # no progress bar when stderr is not a terminal
    assert run.stderr.splitlines()[-1].startswith("10 converted, 0 up to date, 5 failed")
    assert run.stdout == ""
    quiet = surfmaps("batch", tree.root, "-o", tmp_path / "out2", "-q", "--include", "r0*")
    assert (quiet.returncode, quiet.stdout, quiet.stderr) == (0, "", "")


def test_progress_bar_only_on_a_terminal(tmp_path):
    (tmp_path / "lib").mkdir()
    for i in range(3):
        images.write_image(tmp_path / f"lib/p{i}_height.png", height_field(i, 32, 32))
    leader, follower = pty.openpty()
    process = subprocess.Popen(SURFMAPS + ["batch", str(tmp_path / "lib"), "-o",
                                           str(tmp_path / "out"), "-j", "1"],
                               stdout=subprocess.PIPE, stderr=follower)
    os.close(follower)
    process.wait(timeout=120)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    shown = b"".join(chunks).decode()
    assert process.returncode == 0
    assert "\r[" in shown and "3/3" in shown and "3 converted" in shown


def test_dry_run_prints_the_plan_and_writes_nothing(tmp_path):
    tree = make_tree(tmp_path / "lib", locked=False)
    run = surfmaps("batch", tree.root, "-o", tmp_path / "out", "-n", "--json")
    assert run.returncode == 0, run.stderr
    lines = json_lines(run.stdout)
    planned = [line for line in lines if line["type"] == "plan"]
    assert {line["key"] for line in planned} == set(tree.good) | set(tree.bad)
    assert lines[-1]["type"] == "summary" and lines[-1]["dry_run"] is True
    assert not (tmp_path / "out").exists()
    human = surfmaps("batch", tree.root, "-o", tmp_path / "out", "-n")
    assert "café crème_height.png → " in human.stdout and not (tmp_path / "out").exists()


def test_emitted_commands_are_self_contained_and_byte_identical(tmp_path):
    (tmp_path / "lib/deep er").mkdir(parents=True)
    for i, key in enumerate(["a_height.png", "deep er/b {x}_disp.tif", "deep er/ç_bump.exr"]):
        images.write_image(tmp_path / "lib" / key, height_field(i, 32, 40),
                       bits="half" if key.endswith(".exr") else 16)
    common = ["--scale", "0.1", "--filter", "sobel5", "--bits", "16",
              "--packed-template", "{name}_packed.png"]
    reference = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "ref", *common)
    assert reference.returncode == 0, reference.stderr
    emitted = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "farm", "--emit-commands",
                       *common)
    assert emitted.returncode == 0 and not (tmp_path / "farm").exists()
    lines = emitted.stdout.splitlines()
    assert len(lines) == 3 and all(line.startswith("surfmaps batch ") for line in lines)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    for line in reversed(lines):  # any order, from anywhere
        done = subprocess.run(["bash", "-c", line], cwd="/", env=env, capture_output=True,
                              text=True, timeout=120)
        assert done.returncode == 0, (line, done.stderr)
    ref, farm = visible_files(tmp_path / "ref"), visible_files(tmp_path / "farm")
    assert ref == farm and len(ref) == 6
    for key in ref:
        assert (tmp_path / "ref" / key).read_bytes() == (tmp_path / "farm" / key).read_bytes()
    # The farm's runs landed in the manifest: a -u batch over the whole tree has nothing to do.
    update = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "farm", "-u", "--json", *common)
    assert json_lines(update.stdout)[-1]["up_to_date"] == 3


def test_usage_errors_exit_2(tmp_path):
    (tmp_path / "lib").mkdir()
    run = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "out", "--template", "{x}.png")
    assert run.returncode == 2 and "bad field" in run.stderr
    run = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "out", "--executor", "ftp://x")
    assert run.returncode == 2 and "dask://" in run.stderr


# --- interruption ---------------------------------------------------------------------------

def _slow_library(root: Path, count: int = 40, size: int = 384) -> None:
    root.mkdir()
    for i in range(count):
        images.write_image(root / f"s{i:02d}_height.png", height_field(i, size, size), bits=16)


#: The pipe the batch's --json lines go through: one page, the smallest a pipe can be.
_PIPE_BYTES = 4096


def start_gated(lib: Path, out: Path, minimum: int):
    """Start a batch of ``lib`` and read its first ``minimum`` job lines (each a finished job).

    The gate: its stdout (--json, one flushed line per finished job) is a pipe of one page that
    the test stops reading after those lines, so the batch blocks once a page of further lines
    is unread. However loaded the machine, the batch cannot finish more than about
    ``_PIPE_BYTES / line length`` jobs beyond what the test has read until the test reads
    again: a signal sent now arrives mid-way, with jobs left to run. Returns the process and
    the reader (the test reads the rest after signalling)."""
    read_end, write_end = os.pipe()
    fcntl.fcntl(write_end, fcntl.F_SETPIPE_SZ, _PIPE_BYTES)
    process = subprocess.Popen(SURFMAPS + ["batch", str(lib), "-o", str(out), "-j", "2",
                                           "--bits", "16", "--json"],
                               stdout=write_end, stderr=subprocess.PIPE, text=True,
                               start_new_session=True)
    os.close(write_end)
    reader = os.fdopen(read_end, "r", encoding="utf-8")
    watchdog = threading.Timer(120, process.kill)  # a hung batch fails the test, not the suite
    watchdog.start()
    try:
        for _ in range(minimum):
            line = reader.readline()
            if not line:
                pytest.fail(f"batch ended before it could be interrupted: "
                            f"{process.stderr.read()}")
            # A job line is over 300 bytes, so a page holds at most 13 unread ones: with at most
            # 2 × 2 jobs in flight and 2 × 2 more that drain lets finish, a stop now ends with
            # at most minimum + 14 + 8 done (25 of this file's 40, 24 of test_batch_hostile's 30).
            assert json.loads(line)["type"] == "job" and len(line) > 300, line
    finally:
        watchdog.cancel()
    return process, reader


def _check_complete_then_update(lib: Path, out: Path, total: int) -> None:
    present = {p.name for p in out.glob("*_normal.png")}
    assert 0 < len(present) < total, "not interrupted mid-way"
    for name in present:  # every file present decodes: nothing truncated
        image = images.read_image(out / name)
        assert image.pixels.shape == (384, 384, 3)
    plan = batch.plan(lib, out, batch.BatchOptions(bits=16))
    manifest = batch.Manifest.load(out)
    expected = {job.key for job in plan.jobs if manifest.check(job)[0] not in ("current", "verify")}
    missing = {job.key for job in plan.jobs if not os.path.exists(job.normal_path)}
    assert missing <= expected
    run = surfmaps("batch", lib, "-o", out, "-u", "-j", "2", "--bits", "16", "--json")
    assert run.returncode == 0, run.stderr
    done = {line["key"] for line in json_lines(run.stdout)
            if line["type"] == "job" and line["status"] == "done"}
    assert done == expected
    assert len(expected - missing) <= 2  # only outputs finished in the instant of the kill
    assert len(list(out.glob("*_normal.png"))) == total
    assert not list(out.glob(".*.tmp*"))


def test_sigint_stops_cleanly_and_update_finishes_exactly_the_rest(tmp_path):
    lib, out = tmp_path / "lib", tmp_path / "out"
    _slow_library(lib)
    process, reader = start_gated(lib, out, minimum=3)
    os.killpg(process.pid, signal.SIGINT)  # what Ctrl-C does: the whole foreground group
    stdout = reader.read()  # opens the gate; to the end
    reader.close()
    process.communicate(timeout=60)
    assert process.returncode == 130
    summary = json_lines(stdout)[-1]
    assert summary["interrupted"] is True and summary["cancelled"] > 0
    # A clean stop records everything it finished: nothing is redone.
    manifest = batch.Manifest.load(out)
    assert len(manifest.entries) == len(list(out.glob("*_normal.png"))) == summary["done"]
    _check_complete_then_update(lib, out, total=40)


def test_sigkill_leaves_no_truncated_output_and_update_finishes_the_rest(tmp_path):
    lib, out = tmp_path / "lib", tmp_path / "out"
    _slow_library(lib)
    process, reader = start_gated(lib, out, minimum=3)
    os.killpg(process.pid, signal.SIGKILL)  # parent and workers, mid-write
    reader.close()
    process.communicate(timeout=60)
    assert process.returncode == -signal.SIGKILL
    _check_complete_then_update(lib, out, total=40)


def test_dry_run_and_emit_commands_with_update_show_only_what_is_left(tmp_path):
    (tmp_path / "lib").mkdir()
    for i in range(3):
        images.write_image(tmp_path / f"lib/u{i}_height.png", height_field(i, 32, 32))
    past = time.time() - 60
    for path in (tmp_path / "lib").iterdir():
        os.utime(path, (past, past))
    assert surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "out", "-q").returncode == 0
    images.write_image(tmp_path / "lib/u1_height.png", height_field(9, 32, 32))  # new content
    (tmp_path / "out/u2_height_normal.png").unlink()
    plan = json_lines(surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "out", "-n", "-u",
                               "--json").stdout)
    states = {line["key"]: line["state"] for line in plan if line["type"] == "plan"}
    assert states.pop("u1_height.png") in ("input", "verify")  # "verify" if the size is equal
    assert states == {"u0_height.png": "current", "u2_height.png": "output"}
    assert plan[-1]["to_do"] == 2
    emitted = surfmaps("batch", tmp_path / "lib", "-o", tmp_path / "out", "--emit-commands", "-u")
    lines = emitted.stdout.splitlines()
    assert len(lines) == 2 and all(line.endswith(" -u -q") for line in lines)
    assert "u0_height.png" not in emitted.stdout
