"""Sweep layer: the engines that run a campaign's jobs and hand back one row per job.

- `local`: long-lived worker processes on this machine (one per core by default), fed jobs over
  a pipe, LOCAL_JOBS_PER_WORKER at a time: a run costs ~15 ms on the compiled core, so there is
  no process start-up per run, and a worker has its next job while this process takes its row
  (and now and then rewrites the Parquet file). A worker that dies (a crash, a kill) turns the
  job it was running into an error row naming its exit; the jobs queued behind it go back to the
  others, and a new worker takes its place.
- `dask`: a Dask distributed scheduler (`--scheduler tcp://HOST:PORT`); each task runs a batch
  of jobs sized from the runs' measured wall time (`BatchSizer`: about TASK_TARGET_S of runs a
  task, smaller towards the end so the workers finish together), two tasks per worker thread in
  flight, the campaign's context (its config text, a few KB) in each task: scattered data is lost
  with the workers that hold it, a task's arguments are not. A run of the compiled core takes
  ~15 ms, so one task per run would spend as much of the machine on the scheduler and the client
  as on the runs. Dask reschedules the tasks of a worker that dies, and after `allowed-failures`
  deaths a task comes back as KilledWorker; Dask blames every task the worker held, so a batch's
  runs go again one task each, a run that comes back KilledWorker alone is tried once more (one
  such trial at a time), and only a run that fails its trial too becomes an error row
  (KilledWorker): the others' rows stand.
"""

from __future__ import annotations

import importlib.util

import collections
import enum
import json
import math
import os
import selectors
import signal
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Iterator, Sequence

from hilbench.core.errors import ConfigError
from hilbench.front.sweep.campaign import Job, JobQueue
from hilbench.front.sweep.worker import Row, RunContext, error_row, run_jobs, run_schedule_text

WORKER_STOP_S = 5.0         # a worker asked to stop (stdin closed) is killed after this
LOCAL_JOBS_PER_WORKER = 2   # jobs sent to a local worker ahead of its rows: the one it runs, the next
TASK_TARGET_S = 0.5         # a Dask task's runs take about this long: the scheduler's and client's
                            # few milliseconds per task are ~1 % of it, a lost task costs little
MAX_BATCH = 64              # runs per Dask task at most
TASKS_PER_THREAD = 2        # Dask tasks in flight per worker thread: one running, one queued
RUN_TIME_WINDOW = 32        # the batch size follows the median wall time of this many latest runs
THREADS_REFRESH_S = 2.0     # how often the engine asks the scheduler how many worker threads it has


class EngineKind(enum.Enum):
    LOCAL = "local"
    DASK = "dask"


def describe_exit(returncode: int | None) -> str:
    if returncode is None:
        return "still running"
    if returncode < 0:
        try:
            return f"killed by {signal.Signals(-returncode).name}"
        except ValueError:
            return f"killed by signal {-returncode}"
    return f"exit code {returncode}"


class _LocalWorker:
    """One worker process: jobs in on its stdin, rows out on a pipe of its own, output to its log."""

    def __init__(self, slot: int, context: RunContext, log_dir: Path) -> None:
        self.slot = slot
        self.log_path = log_dir / f"worker-{slot}.log"
        read_fd, write_fd = os.pipe()
        env = dict(os.environ)
        package_root = str(Path(__file__).resolve().parents[2])   # this checkout's hilbench, first
        env["PYTHONPATH"] = os.pathsep.join([package_root, *filter(None, [env.get("PYTHONPATH")])])
        with open(self.log_path, "ab") as log:
            self.proc = subprocess.Popen([sys.executable, "-m", "hilbench.front.sweep.worker", str(write_fd)],
                                         stdin=subprocess.PIPE, stdout=log, stderr=log, pass_fds=(write_fd,),
                                         env=env)
        os.close(write_fd)
        self.fd = read_fd
        self.buffer = b""
        self.jobs: collections.deque[Job] = collections.deque()   # sent, no row yet: the first is running
        assert self.proc.stdin is not None
        self.proc.stdin.write(context.to_json().encode() + b"\n")
        self.proc.stdin.flush()

    def send(self, job: Job) -> None:
        self.jobs.append(job)
        assert self.proc.stdin is not None
        try:
            self.proc.stdin.write(json.dumps({"run_id": job.run_id, "values": [list(v) for v in job.values]}).encode()
                                  + b"\n")
            self.proc.stdin.flush()
        except BrokenPipeError:   # it died: the end of its row pipe follows, and hands its jobs on
            pass

    def log_tail(self, lines: int = 3) -> str:
        try:
            text = self.log_path.read_text(encoding="utf-8", errors="replace").strip().splitlines()
        except OSError:
            return ""
        return " | ".join(text[-lines:])

    def stop(self) -> None:
        try:
            if self.proc.stdin is not None:
                self.proc.stdin.close()
        except OSError:
            pass
        try:
            self.proc.wait(WORKER_STOP_S)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self.fd)


class LocalEngine:
    """Worker processes on this machine, `workers` of them (default: one per core)."""

    kind = EngineKind.LOCAL

    def __init__(self, workers: int | None = None, log_dir: Path | None = None) -> None:
        self.workers = workers or os.cpu_count() or 1
        self.log_dir = log_dir
        self.restarts = 0   # workers that died and were replaced

    def describe(self) -> str:
        return f"local engine, {self.workers} worker processes"

    def run(self, context: RunContext, jobs: Sequence[Job] | JobQueue) -> Iterator[Row]:
        log_dir = self.log_dir or Path.cwd()
        log_dir.mkdir(parents=True, exist_ok=True)
        pending = JobQueue.of(jobs)   # drawn as workers take them
        selector = selectors.DefaultSelector()
        workers: list[_LocalWorker] = []

        def feed(worker: _LocalWorker) -> None:
            while pending and len(worker.jobs) < LOCAL_JOBS_PER_WORKER:
                worker.send(pending.popleft())

        def start(slot: int) -> None:
            worker = _LocalWorker(slot, context, log_dir)
            workers.append(worker)
            selector.register(worker.fd, selectors.EVENT_READ, worker)
            feed(worker)

        try:
            for slot in range(min(self.workers, len(pending))):
                start(slot)
            while any(w.jobs for w in workers):
                for key, _ in selector.select(timeout=1.0):
                    worker = key.data
                    chunk = os.read(worker.fd, 1 << 16)
                    if chunk:
                        worker.buffer += chunk
                        while b"\n" in worker.buffer:
                            line, _, worker.buffer = worker.buffer.partition(b"\n")
                            worker.jobs.popleft()   # its rows come in the order of its jobs
                            feed(worker)            # before the row is handed on: the worker keeps busy
                            yield json.loads(line)
                        continue
                    # EOF: the worker died in the first of its jobs, which becomes an error row; the
                    # jobs queued behind it go back to the front of the queue; a new worker takes its slot.
                    selector.unregister(worker.fd)
                    worker.proc.wait()
                    lost = worker.jobs.popleft() if worker.jobs else None
                    pending.extendleft(reversed(worker.jobs))
                    worker.jobs.clear()
                    why = describe_exit(worker.proc.returncode)
                    tail = worker.log_tail()
                    worker.stop()
                    workers.remove(worker)
                    if lost is not None:
                        yield error_row(lost.run_id, lost.values,
                                        f"WorkerCrashed: the worker process died ({why}) while running this run"
                                        + (f"; its log ends: {tail}" if tail else ""),
                                        run_schedule_text(context, lost.values))
                    if pending:
                        self.restarts += 1
                        start(worker.slot)
        finally:
            for worker in workers:
                worker.stop()
            selector.close()


class BatchSizer:
    """Runs per Dask task. A campaign's run time is not known before it runs (~15 ms on the compiled
    core, ~0.4 s on the Python loop, seconds for a first run that designs the controller), so the
    first tasks hold one run each; then a task holds about TASK_TARGET_S of runs at the median wall
    time of the latest RUN_TIME_WINDOW runs (capped at MAX_BATCH), and never more than the
    remaining runs over the tasks in flight (guided self-scheduling: the batches shrink towards
    the end, so no worker is left with a long last task while the others wait)."""

    def __init__(self) -> None:
        self.run_seconds: collections.deque[float] = collections.deque(maxlen=RUN_TIME_WINDOW)

    def observe(self, rows: Sequence[Row]) -> None:
        for row in rows:
            seconds = row.get("run_wall_seconds")
            if isinstance(seconds, (int, float)) and seconds > 0:
                self.run_seconds.append(float(seconds))

    def size(self, remaining: int, threads: int) -> int:
        if remaining <= 0:
            return 0
        if not self.run_seconds:
            return 1
        per_task = max(1, min(MAX_BATCH, int(TASK_TARGET_S / statistics.median(self.run_seconds))))
        guided = math.ceil(remaining / (TASKS_PER_THREAD * max(threads, 1)))
        return min(per_task, guided, remaining)


class DaskEngine:
    """A Dask distributed scheduler at `scheduler` (tcp://HOST:PORT); the workers need hilbench."""

    kind = EngineKind.DASK

    def __init__(self, scheduler: str, connect_timeout_s: float = 10.0) -> None:
        if not scheduler:
            raise ConfigError("--engine dask: --scheduler tcp://HOST:PORT is required")
        if importlib.util.find_spec("distributed") is None:   # refused before anything runs, not a traceback mid-run
            raise ConfigError("--engine dask: the Dask distributed package is not installed "
                              "(pip install 'hilbench[dask]')")
        self.scheduler = scheduler
        self.connect_timeout_s = connect_timeout_s

    def describe(self) -> str:
        return f"dask engine, scheduler {self.scheduler}"

    def run(self, context: RunContext, jobs: Sequence[Job] | JobQueue) -> Iterator[Row]:
        from distributed import Client, KilledWorker, as_completed

        self._probe()
        try:
            client = Client(self.scheduler, timeout=self.connect_timeout_s, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise ConfigError(f"--scheduler {self.scheduler}: cannot reach the Dask scheduler ({exc})") from exc
        with client:
            yield from self._run(client, as_completed, KilledWorker, context, jobs)

    def _probe(self) -> None:
        """A tcp:// scheduler must accept a connection before a Client is made: a Client that
        fails to connect leaves its IO loop thread running."""
        scheme, _, rest = self.scheduler.partition("://")
        if scheme != "tcp":
            return
        host, _, port = rest.rpartition(":")
        try:
            with socket.create_connection((host.strip("[]"), int(port)), timeout=self.connect_timeout_s):
                pass
        except ValueError:
            raise ConfigError(f"--scheduler {self.scheduler}: expected tcp://HOST:PORT") from None
        except OSError as exc:
            raise ConfigError(f"--scheduler {self.scheduler}: cannot reach the Dask scheduler ({exc})") from exc

    def _run(self, client: Any, as_completed: Any, killed_worker: type[Exception], context: RunContext,
             jobs: Sequence[Job] | JobQueue) -> Iterator[Row]:
        """Keep TASKS_PER_THREAD batches per worker thread in flight, sized by a BatchSizer; yield
        the rows of each batch as it finishes; release every future at the end."""
        import uuid

        token = uuid.uuid4().hex[:8]
        pending = JobQueue.of(jobs)   # drawn as workers take them
        sizer = BatchSizer()
        threads = max(1, sum(client.nthreads().values()))
        threads_at = time.monotonic()
        futures: dict[Any, list[Job]] = {}
        trials: collections.deque[Job] = collections.deque()   # runs whose own task came back KilledWorker
        on_trial: Any = None   # the future of the one run on trial
        tasks = 0

        def submit(chunk: list[Job] | None = None) -> Any:
            nonlocal tasks
            if chunk is None:
                chunk = [pending.popleft() for _ in range(sizer.size(len(pending), threads))]
            future = client.submit(run_jobs, context, [(j.run_id, j.values) for j in chunk], pure=False,
                                   key=f"hilbench-runs-{token}-{tasks}")
            tasks += 1
            futures[future] = chunk
            return future

        completed = as_completed([submit() for _ in range(min(len(pending), TASKS_PER_THREAD * threads))],
                                 loop=client.loop)
        try:
            for future in completed:
                chunk = futures.pop(future)
                failure: Exception | None = None
                try:
                    rows = future.result()
                except Exception as exc:   # KilledWorker: a run of the batch took workers down with it
                    failure = exc
                future.release()
                tried = future is on_trial
                if tried:
                    on_trial = None
                if failure is not None and isinstance(failure, killed_worker) and not tried:
                    # Dask blames a dead worker's death on every task it held, queued ones too. A
                    # batch: each of its runs again in a task of its own. A run alone: it goes on
                    # trial, alone among the trials; only a run on trial that comes back
                    # KilledWorker again is the culprit's error row.
                    if len(chunk) > 1:
                        for job in chunk:
                            completed.add(submit([job]))
                    else:
                        trials.extend(chunk)
                    rows = []
                elif failure is not None:
                    rows = [error_row(j.run_id, j.values, f"{type(failure).__name__}: {failure}",
                                      run_schedule_text(context, j.values)) for j in chunk]
                if on_trial is None and trials:
                    on_trial = submit([trials.popleft()])
                    completed.add(on_trial)
                sizer.observe(rows)
                if pending and time.monotonic() - threads_at >= THREADS_REFRESH_S:   # workers come and go
                    threads = max(1, sum(client.nthreads().values()))
                    threads_at = time.monotonic()
                while pending and len(futures) < TASKS_PER_THREAD * threads:
                    completed.add(submit())
                yield from rows
        finally:
            for future in futures:
                future.cancel()
                future.release()
