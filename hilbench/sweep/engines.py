"""Sweep layer: the engines that run a campaign's jobs and hand back one row per job.

- `local`: long-lived worker processes on this machine (one per core by default), each fed one
  job at a time over a pipe. A run costs a few milliseconds on the compiled core, so there is no
  process start-up per run. A worker that dies (a crash, a kill) turns the job it held into an
  error row naming its exit; a new worker takes its place.
- `dask`: a Dask distributed scheduler (`--scheduler tcp://HOST:PORT`); each task runs a batch
  of up to 8 jobs (about 32 tasks per worker thread), the campaign's context scattered to
  the workers once. Dask reschedules the tasks of a worker that dies; a task that keeps killing
  workers comes back as KilledWorker, which becomes the error row of each run of its batch.
"""

from __future__ import annotations

import enum
import json
import os
import selectors
import signal
import socket
import subprocess
import sys
from pathlib import Path
from typing import Any, Iterator, Sequence

from hilbench.errors import ConfigError
from hilbench.sweep.campaign import Job
from hilbench.sweep.worker import Row, RunContext, error_row, run_jobs

WORKER_STOP_S = 5.0   # a worker asked to stop (stdin closed) is killed after this
MAX_BATCH = 8         # runs per Dask task at most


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
            self.proc = subprocess.Popen([sys.executable, "-m", "hilbench.sweep.worker", str(write_fd)],
                                         stdin=subprocess.PIPE, stdout=log, stderr=log, pass_fds=(write_fd,),
                                         env=env)
        os.close(write_fd)
        self.fd = read_fd
        self.buffer = b""
        self.job: Job | None = None
        assert self.proc.stdin is not None
        self.proc.stdin.write(context.to_json().encode() + b"\n")
        self.proc.stdin.flush()

    def send(self, job: Job) -> None:
        self.job = job
        assert self.proc.stdin is not None
        self.proc.stdin.write(json.dumps({"run_id": job.run_id, "values": [list(v) for v in job.values]}).encode()
                              + b"\n")
        self.proc.stdin.flush()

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

    def run(self, context: RunContext, jobs: Sequence[Job]) -> Iterator[Row]:
        log_dir = self.log_dir or Path.cwd()
        log_dir.mkdir(parents=True, exist_ok=True)
        pending = list(reversed(jobs))
        selector = selectors.DefaultSelector()
        workers: list[_LocalWorker] = []
        try:
            for slot in range(min(self.workers, len(jobs))):
                worker = _LocalWorker(slot, context, log_dir)
                workers.append(worker)
                selector.register(worker.fd, selectors.EVENT_READ, worker)
                if pending:
                    worker.send(pending.pop())
            busy = sum(1 for w in workers if w.job is not None)
            while busy:
                for key, _ in selector.select(timeout=1.0):
                    worker = key.data
                    chunk = os.read(worker.fd, 1 << 16)
                    if chunk:
                        worker.buffer += chunk
                        while b"\n" in worker.buffer:
                            line, _, worker.buffer = worker.buffer.partition(b"\n")
                            worker.job = None
                            busy -= 1
                            yield json.loads(line)
                            if pending:
                                worker.send(pending.pop())
                                busy += 1
                        continue
                    # EOF: the worker died. Its job becomes an error row; a new worker takes its slot.
                    selector.unregister(worker.fd)
                    worker.proc.wait()
                    lost = worker.job
                    worker.job = None
                    why = describe_exit(worker.proc.returncode)
                    tail = worker.log_tail()
                    worker.stop()
                    workers.remove(worker)
                    if lost is not None:
                        busy -= 1
                        yield error_row(lost.run_id, lost.values,
                                        f"WorkerCrashed: the worker process died ({why}) while running this run"
                                        + (f"; its log ends: {tail}" if tail else ""))
                    if pending:
                        self.restarts += 1
                        replacement = _LocalWorker(worker.slot, context, log_dir)
                        workers.append(replacement)
                        selector.register(replacement.fd, selectors.EVENT_READ, replacement)
                        replacement.send(pending.pop())
                        busy += 1
        finally:
            for worker in workers:
                worker.stop()
            selector.close()


class DaskEngine:
    """A Dask distributed scheduler at `scheduler` (tcp://HOST:PORT); the workers need hilbench."""

    kind = EngineKind.DASK

    def __init__(self, scheduler: str, connect_timeout_s: float = 10.0) -> None:
        if not scheduler:
            raise ConfigError("--engine dask: --scheduler tcp://HOST:PORT is required")
        self.scheduler = scheduler
        self.connect_timeout_s = connect_timeout_s

    def describe(self) -> str:
        return f"dask engine, scheduler {self.scheduler}"

    @staticmethod
    def batch_size(jobs: int, threads: int) -> int:
        """Runs per Dask task: enough that the scheduler's cost per task (a millisecond or two of
        its CPU, on a machine whose cores run the workers) is small beside the runs' ~20 ms each,
        few enough that every worker gets about 32 tasks (a short tail at the end) and the
        progress bar moves."""
        return max(1, min(MAX_BATCH, jobs // (32 * max(threads, 1))))

    def run(self, context: RunContext, jobs: Sequence[Job]) -> Iterator[Row]:
        from distributed import Client, as_completed

        self._probe()
        try:
            client = Client(self.scheduler, timeout=self.connect_timeout_s, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise ConfigError(f"--scheduler {self.scheduler}: cannot reach the Dask scheduler ({exc})") from exc
        with client:
            yield from self._run(client, as_completed, context, jobs)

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

    def _run(self, client: Any, as_completed: Any, context: RunContext, jobs: Sequence[Job]) -> Iterator[Row]:
        """Submit the batches, yield their rows as they finish; release every future at the end."""
        import uuid

        token = uuid.uuid4().hex[:8]
        batch = self.batch_size(len(jobs), sum(client.nthreads().values()))
        context_future = client.scatter(context, broadcast=True)   # sent to each worker once
        futures = {}
        for start in range(0, len(jobs), batch):
            chunk = list(jobs[start:start + batch])
            future = client.submit(run_jobs, context_future, [(j.run_id, j.values) for j in chunk], pure=False,
                                   key=f"hilbench-runs-{token}-{chunk[0].run_id}")
            futures[future] = chunk
        try:
            for future in as_completed(futures, loop=client.loop):
                chunk = futures[future]
                try:
                    rows = future.result()
                except Exception as exc:   # KilledWorker: a run of the batch took workers down with it
                    rows = [error_row(j.run_id, j.values, f"{type(exc).__name__}: {exc}") for j in chunk]
                future.release()
                yield from rows
        finally:
            for future in futures:
                future.cancel()
                future.release()
