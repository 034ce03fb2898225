"""Clips whose worker process died (meo.batch): telling that failure from a clip's own error, and
running those clips again one at a time on a fresh process pool, so that the clip that takes its
worker down is named and every other clip still gets its result (bindings/python/README.md,
"Batches")."""
import concurrent.futures
import signal
import time
from typing import Any, Callable, Dict, List, Optional


class WorkerDied(Exception):
    """A clip's worker process ended (a crash, os._exit, a signal, the out-of-memory killer)."""


def is_lost_worker(error: BaseException) -> bool:
    """True for a future that failed because its worker died, not because of the clip: a broken
    concurrent.futures pool (every clip in flight or queued there fails with it) or a dask
    KilledWorker (dask has already retried the clip on other workers)."""
    return isinstance(error, (concurrent.futures.BrokenExecutor, WorkerDied)) or type(error).__name__ == "KilledWorker"


def _how_it_ended(processes: List[Any]) -> str:
    """", exit code 3" or ", killed by SIGKILL" from the pool's worker processes, when known."""
    for p in processes:
        try:
            p.join(timeout=5)
            code = p.exitcode
            # The pool's own manager thread may be reaping the same child: until it records the
            # status, exitcode reads None (waitpid gives ECHILD here). It is set a moment later.
            for _ in range(40):
                if code is not None:
                    break
                time.sleep(0.025)
                code = p.exitcode
        except Exception:  # a process object of another multiprocessing flavour
            continue
        if code is None or code == 0:
            continue
        if code < 0:
            try:
                return f", killed by {signal.Signals(-code).name}"
            except ValueError:
                return f", killed by signal {-code}"
        return f", exit code {code}"
    return ""


def _fresh_pool(like: Any) -> concurrent.futures.ProcessPoolExecutor:
    """A one-process pool started like `like` (its multiprocessing context and initializer)."""
    return concurrent.futures.ProcessPoolExecutor(1, mp_context=getattr(like, "_mp_context", None),
                                                  initializer=getattr(like, "_initializer", None),
                                                  initargs=getattr(like, "_initargs", ()))


def rerun_alone(like: Any, fn: Callable[[Dict[str, Any]], Any], tasks: List[Dict[str, Any]]) -> List[Any]:
    """fn(task) for each task, one at a time in a fresh worker process (replaced when one dies): each
    entry is fn's result, the exception it raised, or WorkerDied naming the task's clip."""
    out: List[Any] = []
    pool: Optional[concurrent.futures.ProcessPoolExecutor] = _fresh_pool(like)
    try:
        for task in tasks:
            future = pool.submit(fn, task)
            processes = list(getattr(pool, "_processes", {}).values())
            try:
                out.append(future.result())
            except concurrent.futures.BrokenExecutor as e:
                how = _how_it_ended(processes)
                out.append(WorkerDied(f"{task['name']}: the worker process running this clip died{how} "
                                      f"({type(e).__name__}), also when it ran alone on a fresh worker: a crash "
                                      "in libmeo (please report it with the clip) or the out-of-memory killer"))
                pool.shutdown(wait=True)
                pool = _fresh_pool(like)
            except Exception as e:  # the clip's own error (a MeoError), returned as the pool would
                out.append(e)
    finally:
        pool.shutdown(wait=True)
    return out


def can_rerun(client: Any) -> bool:
    """Clips lost with a broken concurrent.futures process pool can run again on a fresh one."""
    return isinstance(client, concurrent.futures.ProcessPoolExecutor)
