"""Batches over folders users uploaded (issue 16): symbolic links out of the input folder,
FIFOs and devices, a non-UTF-8 material TOML, file names with control characters in farm
commands, two batches into one output folder, -j far above the file count, and process hygiene
when the batch is killed (SIGKILL) or terminated (SIGTERM). Hostile files are made in tmp_path."""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import json
import os
import select
import signal
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from surfmaps import batch
from surfmaps.errors import BatchLockedError, Terminated
from surfmaps.files import images

from test_batch import write_heights
from test_batch_cli import start_gated
from test_batch_tree import height_field

SURFMAPS = [sys.executable, "-m", "surfmaps.cli.main"]


def surfmaps(*args, **kwargs) -> subprocess.CompletedProcess:
    # A timeout: a batch that hangs on a FIFO fails the test instead of hanging the suite.
    return subprocess.run(SURFMAPS + [str(arg) for arg in args], capture_output=True, text=True,
                          timeout=120, **kwargs)


def error_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("surfmaps: ")]


def visible(folder: Path) -> set[str]:
    keys = (p.relative_to(folder) for p in folder.rglob("*") if p.is_file())
    return {key.as_posix() for key in keys if not any(part.startswith(".") for part in key.parts)}


# --- symbolic links out of the input folder --------------------------------------------------

def test_symlinks_out_of_the_input_folder_are_refused_one_line_each(tmp_path):
    lib, outside = tmp_path / "lib", tmp_path / "outside"
    write_heights(lib, 2)
    write_heights(outside, 1, prefix="secret")
    (lib / "sub").mkdir()
    os.symlink(outside / "secret00_height.png", lib / "abs_height.png")  # absolute, out
    os.symlink("../../outside/secret00_height.png", lib / "sub/rel_height.png")  # relative, out
    os.symlink("../m00_height.png", lib / "sub/inside_height.png")  # stays inside: a job
    os.symlink(outside, lib / "linked_dir")  # a folder link: not walked (os.walk default)
    (lib / "mat.toml").write_text('height_map = "../outside/secret00_height.png"\nscale = 0.1\n')
    os.symlink(outside / "evil.toml", lib / "evil.toml")
    (outside / "evil.toml").write_text('height_map = "secret00_height.png"\n')

    plan = batch.plan(lib, tmp_path / "out")
    assert {job.key for job in plan.jobs} == {"m00_height.png", "m01_height.png",
                                              "sub/inside_height.png"}
    refused = {Path(p.path).name: p.reason for p in plan.problems}
    assert set(refused) == {"abs_height.png", "rel_height.png", "mat.toml", "evil.toml"}
    assert all("outside the input folder" in reason for reason in refused.values()), refused

    run = surfmaps("batch", lib, "-o", tmp_path / "out")
    assert run.returncode == 1
    errors = error_lines(run.stderr)
    assert len(errors) == 4 and all("outside the input folder" in line for line in errors)
    assert {line.split(": ")[1] for line in errors} == {
        str(lib / "abs_height.png"), str(lib / "sub/rel_height.png"), str(lib / "mat.toml"),
        str(lib / "evil.toml")}
    assert visible(tmp_path / "out") == {"m00_height_normal.png", "m01_height_normal.png",
                                         "sub/inside_height_normal.png"}
    assert run.stderr.splitlines()[-1].startswith("3 converted, 0 up to date, 4 failed")


def test_a_link_swapped_in_after_planning_is_refused_by_the_worker(tmp_path):
    lib = tmp_path / "lib"
    (good,) = write_heights(lib, 1)
    write_heights(tmp_path / "outside", 1, prefix="secret")
    (job,) = batch.plan(lib, tmp_path / "out").jobs
    good.unlink()
    os.symlink(tmp_path / "outside/secret00_height.png", good)
    result = batch.execute(job, output_root=str(tmp_path / "out"))
    assert result.status == batch.FAILED and "outside the input folder" in result.reason
    assert result.reason.startswith(str(good)) and not (tmp_path / "out").exists()


# --- links out of the output folder (issue 21.2) ----------------------------------------

def test_a_mirrored_sub_folder_that_is_a_link_out_of_the_output_folder_is_refused(tmp_path):
    """``batch lib -o lib/baked`` where lib/baked/sub is a link elsewhere: sub's jobs fail in
    one line each, nothing lands (or is cleaned up) in the folder the link leads to, and the
    other jobs are converted."""
    lib, elsewhere = tmp_path / "lib", tmp_path / "elsewhere"
    write_heights(lib, 1)
    write_heights(lib / "sub", 2, prefix="s")
    elsewhere.mkdir()
    stale = elsewhere / ".s00_height_normal.abcdefgh.tmp.png"  # a run's leftover, by its name
    stale.write_bytes(b"not ours")
    (lib / "baked").mkdir()
    os.symlink(elsewhere, lib / "baked" / "sub")
    run = surfmaps("batch", lib, "-o", lib / "baked")
    assert run.returncode == 1
    errors = error_lines(run.stderr)
    assert len(errors) == 2 and all(
        line.endswith(f"{lib / 'baked'}: sub is a link that leads out of the output folder; "
                      f"nothing is written through it") for line in errors), errors
    assert sorted(p.name for p in elsewhere.iterdir()) == [stale.name]
    assert visible(lib / "baked") == {"m00_height_normal.png"}
    assert run.stderr.splitlines()[-1].startswith("1 converted, 0 up to date, 2 failed")


@pytest.mark.parametrize("planted", [batch.MANIFEST_NAME, ".surfmaps-batch.lock",
                                     f"{batch.JOURNAL_NAME}/x.jsonl"])
def test_fifos_planted_as_the_manifest_lock_or_journal_neither_hang_nor_are_replaced(tmp_path,
                                                                                    planted):
    """``batch lib -o lib/baked`` where the input folder holds FIFOs under the names the batch
    keeps in its output folder: nothing blocks on them (read without blocking, locks opened
    O_NONBLOCK), and a FIFO manifest is refused before any work instead of replaced."""
    lib = tmp_path / "lib"
    write_heights(lib, 1)
    fifo = lib / "baked" / planted
    fifo.parent.mkdir(parents=True)
    os.mkfifo(fifo)
    run = surfmaps("batch", lib, "-o", lib / "baked")  # (a timeout if anything opens it)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    if planted == batch.MANIFEST_NAME:
        assert run.returncode == 1 and error_lines(run.stderr) == [
            f"surfmaps: {fifo}: exists and is not a regular file (a device, FIFO or socket is "
            f"never replaced)"]
        assert not visible(lib / "baked")
    else:
        assert run.returncode == 0, run.stderr
        assert visible(lib / "baked") == {"m00_height_normal.png"}


def test_a_link_inside_the_output_folder_is_followed(tmp_path):
    """A mirrored folder that is a link to another folder inside the output folder is fine."""
    lib = tmp_path / "lib"
    write_heights(lib / "sub", 1, prefix="s")
    (tmp_path / "out/real").mkdir(parents=True)
    os.symlink("real", tmp_path / "out" / "sub")
    run = surfmaps("batch", lib, "-o", tmp_path / "out")
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "out/real/s00_height_normal.png").is_file()


# --- FIFOs and devices --------------------------------------------------------------------

def test_fifos_are_refused_without_opening_them(tmp_path):
    lib = tmp_path / "lib"
    write_heights(lib, 2)
    os.mkfifo(lib / "pipe_height.png")
    os.mkfifo(lib / "pipe.toml")
    run = surfmaps("batch", lib, "-o", tmp_path / "out")  # hung forever before (timeout: 120 s)
    assert run.returncode == 1
    errors = error_lines(run.stderr)
    assert sorted(errors) == [f"surfmaps: {lib / name}: not a regular file (a FIFO): refused"
                              for name in ("pipe.toml", "pipe_height.png")]
    assert visible(tmp_path / "out") == {"m00_height_normal.png", "m01_height_normal.png"}


def test_a_fifo_swapped_in_after_planning_fails_its_job_at_once(tmp_path):
    lib = tmp_path / "lib"
    (good,) = write_heights(lib, 1)
    (job,) = batch.plan(lib, tmp_path / "out").jobs
    good.unlink()
    os.mkfifo(good)
    results = []
    worker = threading.Thread(target=lambda: results.append(
        batch.execute(job, output_root=str(tmp_path / "out"))), daemon=True)
    worker.start()
    worker.join(30)
    if worker.is_alive():  # it opened the FIFO and blocks: unblock it, then fail
        with open(good, "wb"):
            pass
        worker.join(30)
        pytest.fail("execute opened the FIFO and blocked")
    (result,) = results
    assert result.status == batch.FAILED and "not a regular file (a FIFO)" in result.reason


def test_devices_are_refused(tmp_path):
    lib = tmp_path / "lib"
    write_heights(lib, 1)
    try:  # /dev/null's numbers; needs CAP_MKNOD
        os.mknod(lib / "dev_height.png", stat.S_IFCHR | 0o600, os.makedev(1, 3))
    except (PermissionError, OSError) as error:
        pytest.skip(f"cannot make a device node here: {error}")
    plan = batch.plan(lib, tmp_path / "out")
    (problem,) = plan.problems
    assert problem.path.endswith("dev_height.png")
    assert problem.reason == "not a regular file (a character device): refused"
    assert [job.key for job in plan.jobs] == ["m00_height.png"]


# --- a bad material TOML is one failed entry ---------------------------------------------

def test_a_non_utf8_material_toml_fails_alone(tmp_path):
    lib = tmp_path / "lib"
    write_heights(lib, 3)
    (lib / "latin1.toml").write_bytes('height_map = "m00_height.png"\nname = "pierre à"\n'
                                      .encode("latin-1"))
    plan = batch.plan(lib, tmp_path / "out")  # raised UnicodeDecodeError before
    (problem,) = plan.problems
    assert problem.path == str(lib / "latin1.toml")
    assert problem.reason.startswith("not a TOML file: not UTF-8") and "\n" not in problem.reason
    run = surfmaps("batch", lib, "-o", tmp_path / "out")
    assert run.returncode == 1
    (line,) = error_lines(run.stderr)
    assert line.startswith(f"surfmaps: {lib / 'latin1.toml'}: not a TOML file")
    assert run.stderr.splitlines()[-1].startswith("3 converted, 0 up to date, 1 failed")


# --- farm commands with control characters in names ---------------------------------------

NAMES = ["new\nline_height.png", "tab\there_height.png", "it's a \\ back_height.png",
         "esc\x1b[0m_height.png", "cr\rnext_height.png", "dollar $HOME `id`_height.png"]


def test_emitted_commands_stay_one_line_and_bash_reads_the_exact_names(tmp_path):
    lib = tmp_path / "lib"
    lib.mkdir()
    for i, name in enumerate(NAMES):
        images.write_image(lib / name, height_field(i, 16, 16))
    emitted = surfmaps("batch", lib, "-o", tmp_path / "out", "--emit-commands")
    assert emitted.returncode == 0, emitted.stderr
    lines = emitted.stdout.splitlines()  # Python's splitlines also breaks at \r, \x1c, U+2028
    assert len(lines) == len(NAMES) and all(line.startswith("surfmaps batch ") for line in lines)
    seen = {}
    for line in lines:
        # A shell function named surfmaps prints the words bash made of the line, NUL-separated.
        probe = subprocess.run(["bash", "-c", "surfmaps() { printf '%s\\0' \"$@\"; }\n" + line],
                               capture_output=True, timeout=30)
        assert probe.returncode == 0, probe.stderr
        words = probe.stdout.split(b"\0")[:-1]
        assert words[:2] == [b"batch", os.fsencode(lib)]
        key = os.fsdecode(words[words.index(b"--only") + 1])
        template = os.fsdecode(words[words.index(b"--template") + 1])
        assert template == key[:-4] + "_normal.png"
        seen[key] = line
    assert set(seen) == set(NAMES)
    # And for real: the line of the name with a newline converts exactly that file.
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    done = subprocess.run(["bash", "-c", seen[NAMES[0]]], env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert visible(tmp_path / "out") == {"new\nline_height_normal.png"}


def test_shell_quote_round_trips_through_bash():
    words = ["plain", "a b", "x\ny", "it's", "\\", "\t\x01\x7f\x85", "ç日本", "ls\u2028ep",
             os.fsdecode(b"lat\xe9"), "$(id) `id` ${x}", ""]
    for word in words:
        quoted = batch.farm.shell_quote(word)
        assert "\n" not in quoted and len(quoted.splitlines()) == 1
        out = subprocess.run(["bash", "-c", f"printf '%s' {quoted}"], capture_output=True,
                             timeout=30).stdout
        assert out == os.fsencode(word), (word, quoted)


# --- -j is capped -------------------------------------------------------------------------

def test_jobs_are_capped_at_the_cores_and_the_files(tmp_path, monkeypatch):
    cores = len(os.sched_getaffinity(0))
    assert batch.default_workers(1000) == cores
    assert batch.default_workers(1000, pending=3) == min(3, cores)
    assert batch.default_workers(0, pending=1) == 1
    assert batch.default_workers(0, pending=0) == 1
    made = []

    class Recording(cf.ProcessPoolExecutor):
        def __init__(self, max_workers=None, **kwargs):
            made.append(max_workers)
            super().__init__(max_workers=max_workers, **kwargs)

    monkeypatch.setattr(cf, "ProcessPoolExecutor", Recording)
    write_heights(tmp_path / "lib", 3)
    summary = batch.run(batch.plan(tmp_path / "lib", tmp_path / "out"), jobs=1000)
    assert summary.done == 3 and made == [min(3, cores)]
    help_text = surfmaps("batch", "--help").stdout
    assert "Never more than the cores" in " ".join(help_text.split())


# --- two batches into one output folder ---------------------------------------------------

def test_a_second_batch_into_the_same_folder_is_refused_at_once(tmp_path):
    write_heights(tmp_path / "lib", 2)
    out = tmp_path / "out"
    plan = batch.plan(tmp_path / "lib", out)
    other = batch.plan(tmp_path / "lib", out, batch.BatchOptions(template="{name}_n.png"))
    seen = {}

    def during_the_first(result):
        if seen:
            return
        before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
        started = time.monotonic()
        seen["cli"] = surfmaps("batch", tmp_path / "lib", "-o", out)
        seen["seconds"] = time.monotonic() - started
        for lock in ("exclusive", "shared"):
            with pytest.raises(BatchLockedError, match="another batch") as error:
                batch.run(other, jobs=1, lock=lock)
            seen[lock] = error.value.exit_code
        seen["untouched"] = before == {p.name: p.stat().st_mtime_ns for p in out.iterdir()}

    summary = batch.run(plan, jobs=1, max_in_flight=1, on_result=during_the_first)
    assert summary.done == 2
    cli = seen["cli"]
    assert cli.returncode == 1 and cli.stdout == ""
    assert cli.stderr == (f"surfmaps: {out}: another batch is running into this output folder "
                          f"(it holds {batch.RUN_LOCK_NAME}); wait for it to end\n")
    assert seen["exclusive"] == seen["shared"] == 1 and seen["untouched"]
    assert seen["seconds"] < 60  # refused, not waiting for the first batch
    assert batch.run(other, jobs=1).done == 2  # the lock went with the first batch


def test_farm_tasks_share_the_folder(tmp_path):
    write_heights(tmp_path / "lib", 2)
    out = tmp_path / "out"
    first, second = (batch.plan(tmp_path / "lib", out, only=(f"m0{i}_height.png",))
                     for i in range(2))
    inner = []

    def start_the_other(result):
        if not inner:
            inner.append(batch.run(second, jobs=1, compact=False, lock="shared"))
            with pytest.raises(BatchLockedError):  # a whole batch waits for the tasks
                batch.run(batch.plan(tmp_path / "lib", out), jobs=1)

    summary = batch.run(first, jobs=1, compact=False, lock="shared", on_result=start_the_other)
    assert summary.done == 1 and inner[0].done == 1
    assert visible(out) == {"m00_height_normal.png", "m01_height_normal.png"}


# --- killed or terminated parents ---------------------------------------------------------

def _slow_library(root: Path, count: int = 30, size: int = 384) -> None:
    root.mkdir()
    for i in range(count):
        images.write_image(root / f"s{i:02d}_height.png", height_field(i, size, size), bits=16)


def _group(pgid: int) -> set[int]:
    """Live (not zombie) processes of a process group, from /proc."""
    members = set()
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        with contextlib.suppress(OSError):
            text = Path(f"/proc/{entry}/stat").read_text()
            fields = text[text.rindex(")") + 2:].split()  # after "pid (comm) "
            if int(fields[2]) == pgid and fields[0] != "Z":
                members.add(int(entry))
    return members


def _read_to_eof(streams, deadline: float) -> bool:
    """Read the pipes until every one is at EOF (True) or the deadline passes (False)."""
    open_streams = {stream.fileno(): stream for stream in streams}
    while open_streams:
        left = deadline - time.monotonic()
        if left <= 0:
            return False
        ready, _, _ = select.select(list(open_streams), [], [], left)
        for fd in ready:
            if not os.read(fd, 65536):
                del open_streams[fd]
    return True


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_die_with_a_killed_parent_and_let_go_of_its_pipes(tmp_path):
    lib, out = tmp_path / "lib", tmp_path / "out"
    _slow_library(lib)
    process, stdout = start_gated(lib, out, minimum=2)  # held mid-way: workers alive
    try:
        workers = _group(process.pid) - {process.pid}
        assert workers, "no pool workers found"
        os.kill(process.pid, signal.SIGKILL)  # the parent only, as the OOM killer does
        process.wait(timeout=10)
        deadline = time.monotonic() + 5
        assert _read_to_eof([stdout, process.stderr], deadline), \
            "stdout/stderr still open 5 s after the parent was killed"
        while _group(process.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _group(process.pid), f"workers outlived their parent: {_group(process.pid)}"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        stdout.close()
        process.stderr.close()


@pytest.mark.parametrize("to_group", [True, False], ids=["group", "parent"])
def test_sigterm_stops_like_ctrl_c_leaves_no_temporary_and_exits_143(tmp_path, to_group):
    lib, out = tmp_path / "lib", tmp_path / "out"
    _slow_library(lib)
    process, reader = start_gated(lib, out, minimum=2)  # held mid-way, whatever the load
    try:
        if to_group:  # a CI timeout: the whole group, workers mid-write included
            os.killpg(process.pid, signal.SIGTERM)
        else:  # Kubernetes: the container's main process
            os.kill(process.pid, signal.SIGTERM)
        stdout = reader.read()  # opens the gate; to the end
        reader.close()
        process.communicate(timeout=60)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == 143
    summary = [json.loads(line) for line in stdout.splitlines()][-1]
    assert summary["interrupted"] is True and summary["signal"] == "SIGTERM"
    assert summary["exit_code"] == 143
    assert not [p.name for p in out.iterdir() if ".tmp" in p.name]
    present = list(out.glob("*_normal.png"))
    assert 0 < len(present) < 30 and summary["done"] == len(present)
    for path in present:  # complete files only
        assert images.read_image(path).pixels.shape == (384, 384, 3)
    assert not _group(process.pid)  # the workers went with it
    again = surfmaps("batch", lib, "-o", out, "-u", "--bits", "16", "--json")
    assert again.returncode == 0
    assert json.loads(again.stdout.splitlines()[-1])["done"] == 30 - len(present)


class _SignalsInFinaliser:
    """Sends SIGINT to this process from ``__del__``: where a raising handler's
    KeyboardInterrupt is swallowed ("Exception ignored in ..."), losing the Ctrl-C."""

    def __del__(self):
        signal.raise_signal(signal.SIGINT)


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")  # on purpose
def test_a_ctrl_c_is_raised_held_or_recorded_and_never_lost():
    """Interruptions raises a first SIGINT/SIGTERM where the program is, holds it to the end of
    a ``held()`` block, keeps a record when Python swallows the raise (in a finaliser), raises a
    second one at once, and puts the previous handlers back."""
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with batch.scheduler.Interruptions() as interruptions:
        with pytest.raises(Terminated):
            signal.raise_signal(signal.SIGTERM)
    assert interruptions.signal == "SIGTERM"
    with batch.scheduler.Interruptions() as interruptions:
        _SignalsInFinaliser()  # made and dropped at once: __del__ runs here, the raise is lost
        assert interruptions.signal == "SIGINT"
        with pytest.raises(Terminated):  # a second one gets out, even from a held block
            with interruptions.held():
                signal.raise_signal(signal.SIGTERM)
        assert interruptions.signal == "SIGINT"  # the first one decides
    steps = []
    with batch.scheduler.Interruptions() as interruptions:
        with pytest.raises(KeyboardInterrupt):
            with interruptions.held():
                signal.raise_signal(signal.SIGINT)
                steps.append("the rest of the block ran")
        assert steps == ["the rest of the block ran"]
    with batch.scheduler.Interruptions() as interruptions:
        with interruptions.held(then_raise=False):
            signal.raise_signal(signal.SIGINT)
        assert interruptions.signal == "SIGINT"  # left to the caller
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before
    with pytest.raises(KeyboardInterrupt):  # outside: Python's own Ctrl-C again
        signal.raise_signal(signal.SIGINT)


def test_a_ctrl_c_during_a_run_counts_every_finished_job(tmp_path):
    """A Ctrl-C while a result is recorded (here: from the callback of the first, with the
    pool's threads alive, where blocking the signal did not hold it): the run stops, and its
    summary counts exactly the jobs the journal holds."""
    write_heights(tmp_path / "lib", 12)
    plan = batch.plan(tmp_path / "lib", tmp_path / "out")
    seen = []

    def interrupt_at_the_first(result):
        seen.append(result)
        if len(seen) == 1:
            signal.raise_signal(signal.SIGINT)

    summary = batch.run(plan, jobs=2, on_result=interrupt_at_the_first, compact=False)
    assert summary.interrupted and summary.signal == "SIGINT" and summary.exit_code == 130
    assert summary.cancelled > 0 and summary.done + summary.cancelled == 12
    journaled = sum(len(path.read_text().splitlines())
                    for path in (tmp_path / "out" / batch.JOURNAL_NAME).iterdir())
    assert summary.done == journaled == len([r for r in seen if r.status == batch.DONE])


def test_an_interrupted_manifest_compaction_leaves_no_temporary(tmp_path, monkeypatch):
    write_heights(tmp_path / "lib", 1)
    out = tmp_path / "out"
    (job,) = batch.plan(tmp_path / "lib", out).jobs
    batch.execute(job, output_root=str(out))  # journaled, not compacted yet

    def interrupted(*args, **kwargs):
        raise Terminated()  # SIGTERM in the middle of writing the manifest

    monkeypatch.setattr(batch.manifest.json, "dump", interrupted)
    with pytest.raises(Terminated):
        batch.Manifest.load(out).compact()
    assert sorted(p.name for p in out.iterdir()) == [".surfmaps-batch.journal",
                                                     ".surfmaps-batch.lock",
                                                     "m00_height_normal.png"]
    monkeypatch.undo()
    batch.Manifest.load(out).compact()  # the journal was kept: nothing is lost
    assert "m00_height_normal.png" in batch.Manifest.load(out).entries


# --- the study's workers are batch's (issue 21.4) -----------------------------------------

def _state(pid: int) -> str | None:
    """The /proc state letter of a process (None once it is gone or a zombie)."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    state = text[text.rindex(")") + 2:].split()[0]
    return None if state in ("Z", "X") else state


def _start_study_with_workers_held(out: Path) -> tuple[subprocess.Popen, set[int]]:
    """Start the full study on 2 workers and stop both workers (SIGSTOP) once they are there:
    while they are stopped no task can finish, so the study is certainly still running when the
    test signals it."""
    process = subprocess.Popen(SURFMAPS + ["study", "-o", str(out), "-j", "2", "--no-plots"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    deadline = time.monotonic() + 120
    workers: set[int] = set()
    while len(workers) < 2:
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            pytest.fail(f"the study's workers did not appear: {process.stderr.read()}")
        time.sleep(0.02)
        workers = _group(process.pid) - {process.pid}
    for pid in workers:
        os.kill(pid, signal.SIGSTOP)
    while any(_state(pid) not in ("T", "t") for pid in workers):  # until stopped (or a bug)
        assert all(_state(pid) is not None for pid in workers), "a worker ended early"
        time.sleep(0.01)
    return process, workers


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_study_workers_die_with_a_killed_parent_and_let_go_of_its_pipes(tmp_path):
    process, workers = _start_study_with_workers_held(tmp_path / "study")
    try:
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=10)
        for pid in workers:  # let the watchdog run too; PR_SET_PDEATHSIG has SIGKILLed them
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGCONT)
        deadline = time.monotonic() + 10
        assert _read_to_eof([process.stdout, process.stderr], deadline), \
            "a worker still holds the study's stdout/stderr"
        while any(_state(pid) for pid in workers) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [pid for pid in workers if _state(pid)], "workers outlived the study"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.stdout.close()
        process.stderr.close()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("how, code", [("SIGTERM", 143), ("SIGINT", 130)])
def test_study_stops_on_sigterm_as_on_ctrl_c_ends_its_workers_and_writes_nothing(tmp_path, how,
                                                                                  code):
    """SIGTERM to the study (a CI timeout) is Ctrl-C (to the whole group): one line, exit
    143 / 130, the workers ended, nothing in the output folder."""
    out = tmp_path / "study"
    process, workers = _start_study_with_workers_held(out)
    try:
        if how == "SIGTERM":
            os.kill(process.pid, signal.SIGTERM)
        else:
            os.killpg(process.pid, signal.SIGINT)
        stdout, stderr = process.communicate(timeout=60)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == code
    lines = stderr.decode().splitlines()
    assert lines[-1] == f"surfmaps: {out}: study interrupted ({how}); no report written", lines
    assert "Traceback" not in stderr.decode() and stdout == b""
    assert not [pid for pid in workers if _state(pid)], "workers outlived the study"
    assert not out.exists() or not list(out.iterdir())
