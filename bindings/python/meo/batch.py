"""Batch editing: one plain-language instruction (or a list of them, applied in turn) or one MEO
program, applied to many clips, on any executor.

    import meo.batch
    results = meo.batch.apply(["a.bvh", "b.bvh"], instruction="faster")            # serial
    with concurrent.futures.ProcessPoolExecutor(4) as pool:
        results = meo.batch.apply(paths, instruction="kick higher", client=pool)
    from dask.distributed import Client
    results = meo.batch.apply(clips, program=text, client=Client("tcp://scheduler:8786"))

`client` is anything with submit(fn, *args) returning futures with .result() (concurrent.futures
executors, dask.distributed.Client); None runs the clips one after another in this process. Each
clip runs in its own Session on the worker (the worker must be able to `import meo`: install the
package there, or pass PYTHONPATH/MEO_LIBRARY in its environment). Clips are paths (which the
workers must see) or BVH bytes (sent with the task, no shared file system needed). Results come
back in input order as ClipResult: the edited clip as BVH bytes on its own skeleton, the reports and
programs of every step; all picklable. A clip that takes its worker process down fails alone (see
apply()); the others keep their results.
"""
import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

from . import _workers

__all__ = ["ClipResult", "apply", "clip_from_path"]

# Session keyword arguments a batch may set (Translator and Model handles cannot travel to workers).
_SESSION_KEYS = {"rig", "rig_map", "window", "foot_cleanup", "preserve_extrema", "infiller", "model_dir", "steps"}

Clip = Union[str, "os.PathLike[str]", bytes, Tuple[str, bytes]]


@dataclass
class ClipResult:
    """One clip's outcome. `bvh`: the final motion on the clip's own skeleton (b"" on error);
    `reports` / `programs`: one per step; `error` / `status`: the failure (on_error="return")."""

    clip: str
    bvh: bytes = b""
    reports: List[Dict[str, Any]] = field(default_factory=list)
    programs: List[str] = field(default_factory=list)
    error: Optional[str] = None
    status: int = 0

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def report(self) -> Dict[str, Any]:
        """The last step's report."""
        return self.reports[-1]

    def motion(self) -> Any:
        """The edited clip as a meo.Motion (parsed from `bvh`)."""
        from . import Motion
        return Motion.from_bvh_bytes(self.bvh, name=self.clip)


def clip_from_path(path: Union[str, "os.PathLike[str]"]) -> Tuple[str, bytes]:
    """(name, bytes) of a BVH file read here: sent with the task, so workers need no shared files."""
    with open(path, "rb") as f:
        return os.fspath(path), f.read()


def _task(clip: Clip) -> Dict[str, Any]:
    if isinstance(clip, (bytes, bytearray, memoryview)):
        return {"name": "clip", "data": bytes(clip)}
    if isinstance(clip, tuple):
        name, data = clip
        return {"name": str(name), "data": bytes(data)}
    return {"name": os.fspath(clip), "path": os.fspath(clip)}


def edit_clip(task: Dict[str, Any]) -> ClipResult:
    """Runs one task in this process (what each worker calls). Public so that a custom scheduler can
    call it; `task` is what apply() builds: name, path or data, steps, kind, context, llm, session,
    load, on_error."""
    import meo  # on the worker

    name = task["name"]
    try:
        load = task.get("load", {})
        if "data" in task:
            motion = meo.Motion.from_bvh_bytes(task["data"], name=name, **load)
        else:
            motion = meo.load(task["path"], **load)
        with motion, meo.Session(motion, **task.get("session", {})) as session:
            result = ClipResult(clip=name)
            for step in task["steps"]:
                if task["kind"] == "program":
                    edit = session.run(step)
                else:
                    edit = session.edit(step, context=task.get("context"), llm=task.get("llm"))
                result.reports.append(edit.report)
                result.programs.append(session.program(edit.index))
            with session.motion() as out:
                result.bvh = out.to_bvh_bytes()
            return result
    except meo.MeoError as e:
        if task.get("on_error", "raise") == "raise":
            raise
        return ClipResult(clip=name, error=str(e), status=e.status)


class _Serial:
    """The default client: runs each task when submitted, in this process."""

    class _Done:
        def __init__(self, fn: Any, args: Sequence[Any]) -> None:
            self._error: Optional[BaseException] = None
            try:
                self._value = fn(*args)
            except BaseException as e:  # re-raised by result(), like a future
                self._error = e

        def result(self) -> Any:
            if self._error is not None:
                raise self._error
            return self._value

    def submit(self, fn: Any, *args: Any) -> "_Serial._Done":
        return _Serial._Done(fn, args)


def apply(clips: Iterable[Clip], instruction: Union[str, Sequence[str], None] = None,
          program: Union[str, Sequence[str], None] = None, *, client: Any = None, context: Optional[str] = None,
          llm: Optional[Dict[str, Any]] = None, on_error: str = "raise", fps: Optional[float] = None,
          unit_scale: Optional[float] = None, **session: Any) -> List[ClipResult]:
    """Applies `instruction` (plain language; a list: several edits in turn, e.g. ["kick higher",
    "faster"]) or `program` (MEO program text; a list: in turn) to every clip and returns their
    ClipResults in input order. `context` / `llm`: as Session.edit; `fps` / `unit_scale`: as
    meo.load; other keywords go to meo.Session (infiller, window, rig, ...). on_error="raise" (the
    default) raises the first failing clip's MeoError once every clip is done, with `.results`
    (every clip's ClipResult); "return" records it in that ClipResult. A clip whose worker process
    dies (a crash, a signal) fails alone with MEO_ERROR_INTERNAL (InternalError) saying so: on a
    concurrent.futures.ProcessPoolExecutor, the clips lost with the broken pool run again one at a
    time on a fresh one-process pool (the pool given stays broken), so the others keep their results."""
    if (instruction is None) == (program is None):
        raise TypeError("meo.batch.apply: give exactly one of instruction= or program=")
    unknown = set(session) - _SESSION_KEYS
    if unknown:
        raise TypeError(f"meo.batch.apply: unknown keyword(s) {sorted(unknown)}; Session options are "
                        f"{sorted(_SESSION_KEYS)}")
    if on_error not in ("raise", "return"):
        raise ValueError(f"meo.batch.apply: on_error must be 'raise' or 'return', not {on_error!r}")
    text = instruction if instruction is not None else program
    steps = [text] if isinstance(text, str) else list(text)  # type: ignore[arg-type]
    if not steps or not all(isinstance(s, str) and s.strip() for s in steps):
        raise ValueError("meo.batch.apply: the instruction/program is empty")
    load = {k: v for k, v in (("fps", fps), ("unit_scale", unit_scale)) if v is not None}
    common = {"steps": steps, "kind": "program" if program is not None else "instruction", "context": context,
              "llm": llm, "session": {k: (os.fspath(v) if k in ("rig_map", "model_dir") else v)
                                      for k, v in session.items()},
              "load": load, "on_error": on_error}
    tasks = [dict(common, **_task(c)) for c in clips]
    runner = client if client is not None else _Serial()
    futures = [runner.submit(edit_clip, t) for t in tasks]
    return _gather(futures, tasks, client, on_error)


def _outcome(future: Any) -> Any:
    try:
        return future.result()
    except Exception as e:  # kept with the clip; what is raised is decided once all are in
        return e


def _lost_message(error: BaseException, name: str, rerun: bool) -> str:
    if isinstance(error, _workers.WorkerDied):
        return str(error)
    return (f"{name}: the worker process running this clip died ({type(error).__name__}: {error}); it was not run "
            "again" + ("" if rerun else " (meo.batch reruns clips on a concurrent.futures.ProcessPoolExecutor only)"))


def _as_result(outcome: Any, name: str, rerun: bool) -> ClipResult:
    """A failed clip's ClipResult: its MeoError, or MEO_ERROR_INTERNAL for a dead worker or a bug."""
    from . import _lib
    from ._errors import MeoError
    if isinstance(outcome, ClipResult):
        return outcome
    if isinstance(outcome, MeoError):
        return ClipResult(clip=name, error=str(outcome), status=outcome.status)
    if _workers.is_lost_worker(outcome):
        return ClipResult(clip=name, error=_lost_message(outcome, name, rerun), status=_lib.MEO_ERROR_INTERNAL)
    return ClipResult(clip=name, error=f"{type(outcome).__name__}: {outcome}", status=_lib.MEO_ERROR_INTERNAL)


def _gather(futures: List[Any], tasks: List[Dict[str, Any]], client: Any, on_error: str) -> List[ClipResult]:
    """Every clip's outcome, even when workers died: the clips of a broken process pool run again
    one at a time on a fresh one (the clip that kills its worker fails alone). on_error="raise"
    raises the first failing clip's error in input order, with `.results` holding every clip's
    ClipResult; "return" records meo's errors and dead workers, and raises only other exceptions."""
    from ._errors import InternalError, MeoError
    outcomes = [_outcome(f) for f in futures]
    lost = [i for i, o in enumerate(outcomes) if isinstance(o, BaseException) and _workers.is_lost_worker(o)]
    rerun = bool(lost) and _workers.can_rerun(client)
    if rerun:
        for i, again in zip(lost, _workers.rerun_alone(client, edit_clip, [tasks[i] for i in lost])):
            outcomes[i] = again
    results = [_as_result(o, t["name"], rerun) for o, t in zip(outcomes, tasks)]
    for outcome, result in zip(outcomes, results):
        if not isinstance(outcome, BaseException):
            continue
        meo_error = isinstance(outcome, MeoError)
        lost_worker = _workers.is_lost_worker(outcome)
        if on_error == "return" and (meo_error or lost_worker):
            continue
        error = InternalError(result.status, result.error or "") if lost_worker else outcome
        error.results = results  # type: ignore[attr-defined]
        raise error
    return results
