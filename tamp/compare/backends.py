"""Where compare's jobs run: in this process, in local worker processes, or on a Ray cluster.

A :class:`Backend` takes jobs (:meth:`Backend.submit`) and hands back each attempt's outcome
as it finishes (:meth:`Backend.next_done`): the run's row, or a :class:`Crash` when the
worker died before answering (a process crash, a killed Ray worker). Retrying crashed jobs
is the runner's, so every backend retries alike (:func:`tamp.compare.runner.run_all`).

Backends are looked up by name in :data:`BACKENDS` (``tamp compare --backend NAME``). This
module imports neither multiprocessing nor Ray at import time: ``tamp`` lists the names on
every run, and Ray is an optional extra (``pip install -e '.[ray]'``).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, ClassVar

from tamp.cores import usable_cores

if TYPE_CHECKING:
    from multiprocessing.connection import Connection
    from multiprocessing.process import BaseProcess



Job = Any  # whatever ``work`` takes (the runner's Job, picklable): backends never look inside


@dataclass(frozen=True)
class Crash:
    """A job's attempt that ended without a row: its worker died (``reason`` says how)."""

    reason: str


class BackendUnavailable(Exception):
    """The backend cannot run here (an optional package is missing); the message says how to install it."""


class Backend:
    """Runs jobs somewhere; one outcome per submitted attempt, in completion order."""

    name: ClassVar[str] = ""

    def __init__(self, work: Callable[[Job], dict], workers: int = 1, address: str | None = None) -> None:
        """``work``: a module-level function (workers receive it by reference) from a job to its row."""
        self.work = work
        self.workers = max(1, workers)
        self.address = address

    @classmethod
    def check(cls) -> None:
        """Raise :class:`BackendUnavailable` when this backend cannot run here."""

    def submit(self, index: int, job: Job) -> None:
        raise NotImplementedError

    def next_done(self) -> tuple[int, dict | Crash]:
        """Block until a submitted attempt finishes: (its index, its row or a :class:`Crash`)."""
        raise NotImplementedError

    def running(self) -> list[int]:
        """The indices of the attempts running now, where the backend knows them (else none)."""
        return []

    def close(self) -> None:
        """Stop the workers (also after an interrupt: none is left running)."""

    def __enter__(self) -> Backend:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class InlineBackend(Backend):
    """Every job in this process (``--workers 0``): sees planners registered here; a crash ends the sweep."""

    name = "inline"

    def __init__(self, work: Callable[[Job], dict], workers: int = 1, address: str | None = None) -> None:
        super().__init__(work, workers, address)
        self._queue: deque[tuple[int, Job]] = deque()

    def submit(self, index: int, job: Job) -> None:
        self._queue.append((index, job))

    def next_done(self) -> tuple[int, dict | Crash]:
        index, job = self._queue.popleft()
        return index, self.work(job)

    def running(self) -> list[int]:
        return [self._queue[0][0]] if self._queue else []  # the next one runs as soon as the caller asks


def _serve(conn: Connection, work: Callable[[Job], dict], threads: int = 1) -> None:
    """A worker process: run each job it receives, send its row back; ``None`` or EOF ends it.
    ``threads``: its share of the cores, for the language model (unless ``TAMP_LLM_THREADS``
    says otherwise)."""
    import os
    import signal

    os.environ.setdefault("TAMP_LLM_THREADS", str(threads))
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

    # Ctrl-C reaches the whole process group: the parent stops the sweep and ends its workers.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):  # the parent is gone
            return
        if message is None:
            return
        index, job = message
        row = work(job)
        try:
            conn.send((index, row))
        except OSError:  # the parent is gone
            return


@dataclass
class _Worker:
    process: BaseProcess
    conn: Connection
    index: int | None = None  # the job it runs now


class ProcessBackend(Backend):
    """Local worker processes, one job each at a time.

    Not a ``ProcessPoolExecutor``: a worker that dies there breaks the whole pool, and the
    jobs then running on the other workers are lost with it, with no telling which job
    killed it. Here each worker's job is known, a dead worker's job alone gets the
    :class:`Crash`, and a fresh worker takes its place.
    """

    name = "process"

    def __init__(self, work: Callable[[Job], dict], workers: int = 1, address: str | None = None) -> None:
        import multiprocessing

        super().__init__(work, workers, address)
        self._context = multiprocessing.get_context("spawn")  # fresh interpreters: no forked OMPL/FCL state
        self._workers: list[_Worker] = []
        self._queue: deque[tuple[int, Job]] = deque()
        self._threads = max(1, usable_cores() // self.workers)  # each worker's share of the cores

    def _spawn(self) -> _Worker:
        parent, child = self._context.Pipe()
        process = self._context.Process(target=_serve, args=(child, self.work, self._threads), name="tamp-compare-worker")
        process.start()
        child.close()  # only the worker holds its end: its death reads as EOF here
        worker = _Worker(process, parent)
        self._workers.append(worker)
        return worker

    def _dispatch(self) -> None:
        idle = [w for w in self._workers if w.index is None]
        while self._queue and (idle or len(self._workers) < self.workers):
            worker = idle.pop() if idle else self._spawn()
            index, job = self._queue[0]
            try:
                worker.conn.send((index, job))
            except OSError:  # it died idle (killed from outside): the job is not charged, a fresh worker takes it
                self._retire(worker)
                continue
            self._queue.popleft()
            worker.index = index

    def submit(self, index: int, job: Job) -> None:
        self._queue.append((index, job))
        self._dispatch()

    def _retire(self, worker: _Worker) -> None:
        self._workers.remove(worker)
        worker.conn.close()
        worker.process.join(timeout=5)

    def next_done(self) -> tuple[int, dict | Crash]:
        from multiprocessing.connection import wait

        busy = [w for w in self._workers if w.index is not None]
        if not busy:
            raise RuntimeError("next_done with no job submitted")
        by_handle: dict[Any, _Worker] = {}
        for w in busy:
            by_handle[w.conn] = by_handle[w.process.sentinel] = w
        worker = by_handle[wait(list(by_handle))[0]]
        index = worker.index
        assert index is not None
        worker.index = None
        outcome: dict | Crash
        try:
            if not worker.conn.poll():  # only the sentinel: it died with nothing sent
                raise EOFError
            _, outcome = worker.conn.recv()
        except (EOFError, OSError):
            self._retire(worker)
            outcome = Crash(_death(worker.process.exitcode))
        self._dispatch()
        return index, outcome

    def running(self) -> list[int]:
        return sorted(w.index for w in self._workers if w.index is not None)

    def close(self) -> None:
        for w in self._workers:
            try:
                w.conn.send(None)
            except OSError:
                pass
        for w in self._workers:
            w.process.join(timeout=0 if w.index is not None else 5)  # a busy one is mid-run: do not wait for it
            if w.process.is_alive():
                w.process.terminate()
                w.process.join(timeout=5)
            w.conn.close()
        self._workers.clear()
        self._queue.clear()


def _death(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        return f"worker process died (killed by signal {-exitcode})"
    return f"worker process died (exit code {exitcode}: a crash or out of memory)"


RAY_HINT = "--backend ray needs Ray: pip install ray (in a tamp checkout: pip install -e '.[ray]')"


class RayBackend(Backend):
    """Ray tasks: a new local cluster of ``workers`` CPUs (``ray.init(num_cpus=workers)``), or the
    running cluster at ``address`` (``auto``, ``ray://host:10001``), whose CPUs set the
    parallelism. Each job is one task of one CPU; the problem and domain paths are made
    absolute, so every node must see them at the same paths (a shared file system)."""

    name = "ray"

    def __init__(self, work: Callable[[Job], dict], workers: int = 1, address: str | None = None) -> None:
        super().__init__(work, workers, address)
        self.check()
        import ray

        self._ray = ray
        self._started = False
        if not ray.is_initialized():
            if address:
                ray.init(address=address)
            else:  # "local": a new cluster even where `ray start` left one (ray.init() would join it)
                ray.init(address="local", num_cpus=self.workers, include_dashboard=False)
            self._started = True  # ours to close: a local cluster stops, a joined one is only left
        # Ray retries a task on a crashed worker by itself; off, so crashes count in the runner's --retries.
        self._task = ray.remote(num_cpus=1, max_retries=0)(_ray_run)
        self._refs: dict[Any, int] = {}
        self._queue: deque[tuple[int, Job]] = deque()
        # A few tasks per CPU in flight, the rest queued here: ray.wait scans every ref it is
        # given, and a cancelled sweep then leaves little queued on the cluster.
        self._limit = 2 * max(1, int(ray.cluster_resources().get("CPU", self.workers)))

    @classmethod
    def check(cls) -> None:
        try:
            import ray  # noqa: F401
        except ImportError:
            raise BackendUnavailable(RAY_HINT) from None

    def submit(self, index: int, job: Job) -> None:
        self._queue.append((index, job))
        self._fill()

    def _fill(self) -> None:
        while self._queue and len(self._refs) < self._limit:
            index, job = self._queue.popleft()
            self._refs[self._task.remote(self.work, job)] = index

    def next_done(self) -> tuple[int, dict | Crash]:
        if not self._refs:
            raise RuntimeError("next_done with no job submitted")
        (ref,), _ = self._ray.wait(list(self._refs), num_returns=1)
        index = self._refs.pop(ref)
        self._fill()
        try:
            return index, self._ray.get(ref)
        except self._ray.exceptions.RayError as exc:  # WorkerCrashedError, a lost node, ...: run_job itself never raises
            return index, Crash(f"Ray task failed ({type(exc).__name__}: {_first_line(exc)})")

    def close(self) -> None:
        for ref in self._refs:
            self._ray.cancel(ref, force=True)
        self._refs.clear()
        self._queue.clear()
        if self._started:
            self._ray.shutdown()


def _ray_run(work: Callable[[Job], dict], job: Job) -> dict:
    return work(job)


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else "no message"


BACKENDS: dict[str, type[Backend]] = {b.name: b for b in (ProcessBackend, RayBackend)}


def backend(name: str, work: Callable[[Job], dict], workers: int = 1, address: str | None = None) -> Backend:
    """A started backend by name; ``process`` with ``workers == 0`` runs in this process."""
    if name == ProcessBackend.name and workers == 0:
        return InlineBackend(work, workers, address)
    try:
        cls = BACKENDS[name]
    except KeyError:
        raise ValueError(f"unknown backend {name!r}; backends: {', '.join(BACKENDS)}") from None
    return cls(work, workers, address)
