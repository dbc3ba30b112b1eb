"""Running a plan: ``run(plan, executor=...)`` runs ``execute(job)`` once per job and returns a
``Summary``. The scheduling loop is a small state machine (``_Run``): submit, collect, recover
(a worker died), drain; see ``_Run``'s docstring.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import os
import signal
import threading
import time
from collections import deque
from dataclasses import dataclass, field

from surfmaps.batch.jobs import (
    CANCELLED,
    DONE,
    FAILED,
    UP_TO_DATE,
    Job,
    JobResult,
    one_line,
    relative,
)
from surfmaps.batch.manifest import MANIFEST_NAME, Manifest, run_lock
from surfmaps.batch.planning import BatchPlan
from surfmaps.batch.worker import execute, init_worker
from surfmaps.errors import OutputError, Terminated, UsageError
from surfmaps.files.atomic import check_replaceable
from surfmaps.files.outputs import check_within


@dataclass
class Summary:
    """The outcome of a batch: counts, failures with reasons, bytes, seconds.

    seconds: wall time of the run; stage_seconds: the jobs' summed hash/decode/compute/encode.
    interrupted: stopped by Ctrl-C or SIGTERM (signal: "SIGINT" or "SIGTERM"); stopped:
    "fail-fast" when --fail-fast stopped it.
    """

    planned: int = 0
    done: int = 0
    up_to_date: int = 0
    failed: int = 0
    cancelled: int = 0
    failures: list[dict] = field(default_factory=list)
    bytes: int = 0
    seconds: float = 0.0
    stage_seconds: dict = field(default_factory=dict)
    interrupted: bool = False
    stopped: str | None = None
    signal: str | None = None

    @property
    def exit_code(self) -> int:
        """0 all good, 1 any job failed, 130 interrupted by Ctrl-C, 143 by SIGTERM."""
        if self.interrupted:
            return EXIT_CODES[self.signal]
        return 1 if self.failed else 0

    def as_dict(self) -> dict:
        """JSON-ready form (the last line of ``--json`` output)."""
        return {"type": "summary", **self.__dict__, "exit_code": self.exit_code}


def default_workers(jobs: int = 0, pending: int | None = None) -> int:
    """Worker count for ``-j``: ``jobs`` (0 = every core this process may run on), but never
    more than those cores, nor than ``pending`` (the jobs to run), nor less than 1."""
    if jobs < 0:
        raise UsageError(f"jobs must be >= 0 (0 = all cores), not {jobs}")
    if hasattr(os, "sched_getaffinity"):  # the cores of this container / taskset, not the host's
        cores = len(os.sched_getaffinity(0)) or 1
    else:
        cores = os.cpu_count() or 1
    workers = min(jobs, cores) if jobs else cores
    if pending is not None:
        workers = min(workers, pending)
    return max(workers, 1)


def run(plan: BatchPlan, *, executor: cf.Executor | None = None, jobs: int = 0,
        update: bool = False, fail_fast: bool = False, on_result=None,
        max_in_flight: int | None = None, compact: bool = True,
        lock: str | None = "exclusive") -> Summary:
    """Run a plan; returns its Summary (plan problems count as failures).

    executor: any concurrent.futures.Executor whose workers can import surfmaps (it is not shut
    down here); None: a process pool of ``default_workers(jobs, jobs to run)`` processes (never
    more than the cores or the jobs), replaced if a worker dies (the jobs it held are retried
    one at a time; one that kills a worker again fails). The pool's workers die with this
    process and do not hold its stdout/stderr (``worker.init_worker``).
    update: skip jobs whose manifest entry says they are done (see ``Manifest.check``).
    fail_fast: stop submitting after the first failure. on_result: called in this process
    with each JobResult as it finishes (up-to-date skips included). Ctrl-C and SIGTERM (run on
    the main thread with Python's default handlers in place; see ``Interruptions``) stop the
    run where it is, but never while a finished job is being recorded, and are never lost
    (also one that arrives during the final clean-up): what has not started is cancelled,
    running jobs finish, temporaries are removed and the run returns with ``interrupted`` set;
    a second one gets out at once.
    compact: fold the journals into the manifest before and after (False for the many small
    ``--only`` runs of a render farm, which would otherwise each rewrite the whole manifest;
    their journal entries count all the same and the next full run folds them in).
    lock: "exclusive" (a whole batch), "shared" (a farm task: many may run at once) or None
    (the caller keeps other runs out); see ``manifest.run_lock``. A run that cannot take it
    raises BatchLockedError before doing anything.
    """
    if lock not in ("exclusive", "shared", None):
        raise UsageError(f"lock must be 'exclusive', 'shared' or None, not {lock!r}")
    # before any work: a manifest that is not a regular file is never replaced (the output
    # folder may lie inside an untrusted input folder)
    check_replaceable(os.path.join(plan.output_root, MANIFEST_NAME), OutputError)
    started = time.perf_counter()
    state = _Run(plan, executor=executor, jobs=jobs, update=update, fail_fast=fail_fast,
                 on_result=on_result, max_in_flight=max_in_flight, compact=compact)
    held = run_lock(plan.output_root, shared=lock == "shared") if lock else contextlib.nullcontext()
    with held, Interruptions() as interruptions:
        state.interruptions = interruptions
        state.run()
    summary = state.summary
    if interruptions.signal is not None:  # at any moment of the run, also after its last job
        summary.interrupted, summary.signal = True, interruptions.signal
    for result in sorted(state.results, key=lambda result: result.key):
        if result.status == DONE:
            summary.done += 1
        elif result.status == UP_TO_DATE:
            summary.up_to_date += 1
        elif result.status == CANCELLED:
            summary.cancelled += 1
        else:
            summary.failed += 1
            summary.failures.append({"input": result.input, "reason": result.reason})
        summary.bytes += result.bytes
        for stage, seconds in result.seconds.items():
            summary.stage_seconds[stage] = summary.stage_seconds.get(stage, 0.0) + seconds
    summary.seconds = time.perf_counter() - started
    return summary


# An item of the queue: (job, expected sha256 or None, manifest check state).
_Item = tuple[Job, "str | None", str]


class _Run:
    """One run of a plan, as named states. Each state method returns the next state (or None).

    - ``start``: plan problems become failures, the manifest is compacted and checked, stale
      temporaries are removed; jobs not already done go to ``queue``.
    - ``submit``: fill the window of jobs in flight from ``queue`` (or, after a worker died,
      run the next of ``suspects`` alone, so the job that kills a worker is found).
    - ``collect``: wait for the first finished job(s) and record them.
    - ``recover``: our own pool broke (a worker died): every job it still held becomes a
      suspect; a fresh pool is started.
    - ``drain`` (always, also after Ctrl-C): cancel what has not started, wait for running
      jobs, count the rest as cancelled, shut our pool down, compact the manifest.
    """

    def __init__(self, plan: BatchPlan, *, executor, jobs, update, fail_fast, on_result,
                 max_in_flight, compact):
        self.plan, self.update, self.fail_fast = plan, update, fail_fast
        self.on_result, self.compact = on_result, compact
        self.summary = Summary(planned=len(plan.jobs) + len(plan.problems))
        self.results: list[JobResult] = []
        self.queue: deque[_Item] = deque()
        self.suspects: deque[_Item] = deque()  # jobs that were in a pool when a worker died
        self.in_flight: dict[cf.Future, tuple[_Item, bool]] = {}  # -> (item, run alone)
        self.own_pool = executor is None
        self.jobs, self.max_in_flight = jobs, max_in_flight
        self.workers = default_workers(jobs) if self.own_pool else None  # capped in ``start``
        self.window = max_in_flight or 256
        self.executor = executor
        self.pool = None
        self.stop = False
        self.interruptions = Interruptions()  # run() sets the one it installed

    def run(self) -> None:
        """Go through the states until none is left; ``drain`` runs whatever happens."""
        try:
            state = self.start
            while state is not None:
                # A state is never cut in half (a job taken from the queue but not yet in
                # flight, a result taken from in_flight but not yet recorded, would be lost):
                # a first signal stops the run between two states, or while it waits (collect).
                with self.interruptions.held():
                    state = state()
        except KeyboardInterrupt as interruption:
            self.summary.interrupted = True
            self.summary.signal = "SIGTERM" if isinstance(interruption, Terminated) else "SIGINT"
        finally:  # a first signal now is recorded (the summary says so), not raised
            with self.interruptions.held(then_raise=False):
                self.drain()

    def finish(self, result: JobResult) -> None:
        """Record one result and hand it to ``on_result``."""
        self.results.append(result)
        if self.on_result is not None:
            self.on_result(result)

    def next_state(self):
        """``submit`` while there is work and nothing stopped the run (a failure under
        fail-fast, a recorded Ctrl-C or SIGTERM), else None."""
        if self.interruptions.signal is not None:
            self.summary.interrupted, self.summary.signal = True, self.interruptions.signal
            return None
        if (self.queue or self.suspects or self.in_flight) and not self.stop:
            return self.submit
        if self.stop and self.fail_fast and self.summary.stopped is None:
            self.summary.stopped = "fail-fast"
        return None

    # -- states ----------------------------------------------------------------------------

    def start(self):
        plan = self.plan
        for problem in plan.problems:
            self.finish(JobResult(input=problem.path, key=relative(problem.path, plan.root),
                                  status=FAILED, error="PlanError",
                                  reason=one_line(f"{problem.path}: {problem.reason}")))
        manifest = Manifest.load(plan.output_root)
        os.makedirs(plan.output_root, exist_ok=True)
        if self.compact and manifest.journals:
            manifest.compact()  # fold in what an interrupted run finished
        _remove_stale_temporaries(plan.jobs, plan.output_root)
        for job in plan.jobs:
            state, expected = manifest.check(job) if self.update else ("forced", None)
            if state == "current":
                self.finish(JobResult(input=job.input, key=job.key, status=UP_TO_DATE,
                                      outputs=list(job.outputs), check=state))
            else:
                self.queue.append((job, expected if state == "verify" else None, state))
        if self.own_pool:
            self.workers = default_workers(self.jobs, len(self.queue))
            self.window = self.max_in_flight or 2 * self.workers
        self.pool = worker_pool(self.workers) if self.own_pool and self.queue else self.executor
        self.stop = self.fail_fast and any(r.status == FAILED for r in self.results)
        return self.next_state()

    def submit(self):
        if self.suspects:
            if not self.in_flight:
                item = self.suspects.popleft()
                self.in_flight[self._submit(item)] = (item, True)
        else:
            while self.queue and len(self.in_flight) < self.window:
                item = self.queue.popleft()
                self.in_flight[self._submit(item)] = (item, False)
        return self.collect

    def collect(self):
        with self.interruptions.unheld():  # the wait is where a first signal may stop the run
            done, _ = cf.wait(self.in_flight, return_when=cf.FIRST_COMPLETED)
        broken = False
        for future in sorted(done, key=lambda f: self.in_flight[f][0][0].key):
            broken = self._collect_one(future) or broken
        if broken and self.own_pool:
            return self.recover
        if broken:
            self.stop = True
            self.summary.stopped = "executor broken"
        return self.next_state()

    def _collect_one(self, future) -> bool:
        """Record the result of one finished future; True when its executor broke."""
        (job, expected, state), isolated = self.in_flight.pop(future)
        broken = False
        try:
            result = future.result()
        except cf.BrokenExecutor:
            broken = True
            if self.own_pool and not isolated:
                self.suspects.append((job, expected, state))
                return True
            result = JobResult(input=job.input, key=job.key, status=FAILED,
                               error="WorkerDied", reason=f"{job.input}: the worker "
                               "process died (killed, or out of memory) converting it")
        except cf.CancelledError:
            result = JobResult(input=job.input, key=job.key, status=CANCELLED)
        except Exception as error:  # noqa: BLE001 - executor/transport failures
            result = JobResult(input=job.input, key=job.key, status=FAILED,
                               error=type(error).__name__,
                               reason=one_line(f"{job.input}: {type(error).__name__}: "
                                               f"{error}"))
        result.check = state
        self.finish(result)
        if result.status == FAILED and self.fail_fast:
            self.stop = True
        return broken

    def recover(self):
        # Every job still in the dead pool fails with it: collect them, start afresh.
        for future, (item, isolated) in list(self.in_flight.items()):
            with contextlib.suppress(Exception):
                self.finish(_checked(future.result(), item[2]))
                continue
            if isolated:
                continue
            self.suspects.append(item)
        self.in_flight.clear()
        self.pool.shutdown(wait=False, cancel_futures=True)
        self.pool = worker_pool(self.workers)
        return self.next_state()

    def drain(self) -> None:
        for future in self.in_flight:
            future.cancel()
        for future, (item, _) in self.in_flight.items():
            try:  # running jobs finish (workers ignore Ctrl-C); a second Ctrl-C gets out now
                self.finish(_checked(future.result(), item[2]))
            except (cf.CancelledError, Exception):
                self.finish(JobResult(input=item[0].input, key=item[0].key, status=CANCELLED))
        for job, _, _ in list(self.queue) + list(self.suspects):
            self.finish(JobResult(input=job.input, key=job.key, status=CANCELLED))
        if self.own_pool and self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=True)
        if self.summary.interrupted:  # what a worker killed along with us left (SIGTERM, ...)
            _remove_stale_temporaries(self.plan.jobs, self.plan.output_root)
        if self.compact:
            with contextlib.suppress(OSError):
                Manifest.load(self.plan.output_root).compact()

    def _submit(self, item: _Item) -> cf.Future:
        job, expected, _ = item
        return self.pool.submit(execute, job, output_root=self.plan.output_root,
                                expected_sha256=expected)


def _checked(result: JobResult, state: str) -> JobResult:
    result.check = state
    return result


def worker_pool(workers: int) -> cf.ProcessPoolExecutor:
    """A process pool of ``workers`` whose workers die with this process, ignore Ctrl-C and
    SIGTERM (this process decides) and do not hold its stdout/stderr (``worker.init_worker``).
    The batch's own pool, and the study's."""
    return cf.ProcessPoolExecutor(max_workers=workers, initializer=init_worker,
                                  initargs=(workers, os.getpid()))


def kill_workers(pool: cf.ProcessPoolExecutor) -> None:
    """End a ``worker_pool`` now, for work whose unfinished part is worth nothing (a study task
    writes no file): cancel what has not started, SIGKILL its workers (they ignore SIGINT and
    SIGTERM) and wait for them."""
    processes = list(pool._processes.values())  # no public handle before Python 3.14
    pool.shutdown(wait=False, cancel_futures=True)  # (which forgets the processes)
    for process in processes:
        with contextlib.suppress(OSError):
            process.kill()
    for process in processes:
        process.join()


#: Exit status after each signal: 128 + its number, as a shell reports it.
EXIT_CODES = {"SIGINT": 130, "SIGTERM": 143}


class Interruptions:
    """Ctrl-C (SIGINT) and SIGTERM while a ``with`` block lasts: raised as Ctrl-C is, never
    in the middle of what ``held()`` protects, and never lost.

    On entry (on the main thread only), a handler is installed for each of the two signals whose
    handler is still Python's default (``default_int_handler``, ``SIG_DFL``); on exit the
    previous handlers come back. The handler records the first signal in ``signal`` ("SIGINT"
    or "SIGTERM") and raises it where the main thread is (KeyboardInterrupt, or Terminated for
    SIGTERM), so a blocked read or wait is left at once. Inside ``held()`` it only records it;
    the block raises it when it ends (or, with ``then_raise=False``, leaves it to the caller),
    except in the stretches it marks ``unheld()`` (its waits).
    Blocking the signals with ``pthread_sigmask`` does not protect a block: the process's other
    threads (a pool's) take them and the main thread still runs the handler in the middle. A
    raise that Python swallows (a handler that runs inside a finaliser: "Exception ignored")
    still leaves the record, so callers look at ``signal`` too. A second signal always raises,
    held or not: the way out now.
    """

    _SIGNALS = {"SIGINT": (signal.SIGINT, signal.default_int_handler),
                "SIGTERM": (signal.SIGTERM, signal.SIG_DFL)}

    def __init__(self):
        self.signal: str | None = None
        self._holding = 0
        self._previous: dict[int, object] = {}

    def __enter__(self) -> Interruptions:
        if threading.current_thread() is threading.main_thread():
            for number, default in self._SIGNALS.values():
                if signal.getsignal(number) is default:
                    self._previous[number] = signal.signal(number, self._received)
        return self

    def __exit__(self, kind, value, traceback) -> None:
        for number, previous in self._previous.items():
            signal.signal(number, previous)
        self._previous.clear()

    @contextlib.contextmanager
    def held(self, *, then_raise: bool = True):
        """A block a first signal does not cut: it is recorded, and raised when the block ends
        (``then_raise``) if it arrived during it."""
        before = self.signal
        self._holding += 1
        try:
            yield
        finally:
            self._holding -= 1
        if then_raise and before is None and self.signal is not None:
            raise self._exception(self.signal)

    @contextlib.contextmanager
    def unheld(self):
        """Inside a ``held()`` block, a stretch (a wait) where a first signal raises at once,
        as outside it; one recorded just before is raised on entry."""
        if self.signal is not None and self._holding:
            raise self._exception(self.signal)
        holding, self._holding = self._holding, 0
        try:
            yield
        finally:
            self._holding = holding

    @staticmethod
    def _exception(name: str) -> KeyboardInterrupt:
        return Terminated() if name == "SIGTERM" else KeyboardInterrupt()

    def _received(self, number, frame) -> None:
        name = signal.Signals(number).name
        if self.signal is not None or not self._holding:
            self.signal = self.signal or name
            raise self._exception(name)
        self.signal = name


def _remove_stale_temporaries(jobs, output_root: str) -> None:
    """Delete temporary files (``io.atomic_path``'s ``.STEM.*.tmpEXT``) that a killed run left,
    in the output folders inside ``output_root`` (never through a link out of it)."""
    by_folder: dict[str, list[tuple[str, str]]] = {}
    for job in jobs:
        for path in job.outputs:
            try:
                check_within(output_root, path)
            except OutputError:
                continue
            stem, ext = os.path.splitext(os.path.basename(path))
            by_folder.setdefault(os.path.dirname(path), []).append((f".{stem}.", f".tmp{ext}"))
    for folder, patterns in by_folder.items():
        try:
            names = [name for name in os.listdir(folder) if name.startswith(".")]
        except OSError:
            continue
        wanted = set(patterns)
        for name in names:
            for prefix, suffix in wanted:
                middle = name[len(prefix):len(name) - len(suffix)]
                # mkstemp's random part: 8 characters, no dot (so .a.v2.* is not .a.*'s)
                if name.startswith(prefix) and name.endswith(suffix) and len(middle) == 8 \
                        and "." not in middle:
                    with contextlib.suppress(OSError):
                        os.remove(os.path.join(folder, name))
