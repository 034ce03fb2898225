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
programs of every step; all picklable.
"""
import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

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
    default) re-raises the first failing clip's MeoError; "return" records it in that ClipResult."""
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
    return [f.result() for f in futures]
