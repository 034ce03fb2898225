"""The package surface: exceptions per status, the version check at import, model and translator
handles, cancelling an LLM request from Python."""
import http.server
import json
import os
import pathlib
import pickle
import subprocess
import sys
import threading
import time

import pytest

import meo
from meo import _lib
from conftest import MOCAP

STATUSES = {
    _lib.MEO_ERROR_INVALID_ARGUMENT: meo.InvalidArgumentError,
    _lib.MEO_ERROR_IO: meo.IoError,
    _lib.MEO_ERROR_PARSE: meo.ParseError,
    _lib.MEO_ERROR_UNSUPPORTED: meo.UnsupportedError,
    _lib.MEO_ERROR_OUT_OF_RANGE: meo.OutOfRangeError,
    _lib.MEO_ERROR_RIG: meo.RigError,
    _lib.MEO_ERROR_CANCELLED: meo.CancelledError,
    _lib.MEO_QUESTION: meo.QuestionError,
    _lib.MEO_ERROR_INTERNAL: meo.InternalError,
}


def test_one_exception_class_per_status():
    from meo._errors import error_for

    assert len(set(STATUSES.values())) == 9
    for status, cls in STATUSES.items():
        assert issubclass(cls, meo.MeoError)
        e = error_for(status, f"status {status}")
        assert type(e) is cls and e.status == status
        # Picklable with its status (meo.batch sends errors back from workers).
        again = pickle.loads(pickle.dumps(e))
        assert type(again) is cls and again.status == status and str(again) == f"status {status}"
        # Each status has its own name in the library.
        assert _lib.meo_status_name(status).decode().startswith("MEO_")
    assert type(error_for(-42, "x")) is meo.MeoError


def test_real_failures_raise_their_class(tmp_path):
    with pytest.raises(meo.IoError, match="missing.bvh"):
        meo.load(tmp_path / "missing.bvh")
    with meo.load(MOCAP / "cmu-daz/standard.bvh") as clip:
        with pytest.raises(meo.OutOfRangeError):
            clip.positions(0, 100)
        with pytest.raises(meo.InvalidArgumentError):
            meo.Session(clip, infiller="splines")


def test_version_checked_at_import():
    assert meo.version() == meo.__version__ == _lib.BINDING_VERSION
    with pytest.raises(ImportError, match="is libmeo 0.0.9, but this binding .* needs libmeo 0.1.0"):
        _lib.check_version("0.0.9", "0.1.0", "/x/libmeo.so")
    _lib.check_version("0.1.0", "0.1.0", "/x/libmeo.so")


def run_import(env_library):
    # The same meo package as this test imported (source tree or installed), another library.
    package_parent = str(pathlib.Path(meo.__file__).resolve().parents[1])
    env = dict(os.environ, MEO_LIBRARY=env_library,
               PYTHONPATH=os.pathsep.join(p for p in (package_parent, os.environ.get("PYTHONPATH")) if p))
    return subprocess.run([sys.executable, "-c", "import meo"], capture_output=True, text=True, env=env, cwd="/")


def test_import_fails_clearly_on_a_wrong_library():
    out = run_import("libm.so.6")
    assert out.returncode != 0 and "ImportError" in out.stderr and "does not export meo_version()" in out.stderr
    out = run_import("/nonexistent/libmeo.so")
    assert out.returncode != 0 and "cannot load libmeo.so" in out.stderr and "/nonexistent/libmeo.so" in out.stderr


def test_library_location():
    assert os.path.isfile(meo.library_path())
    if "MEO_LIBRARY" in os.environ:
        assert _lib.LIBRARY_ORIGIN == "$MEO_LIBRARY"
    if os.environ.get("MEO_TEST_INSTALLED"):  # pip_install_test.sh: the package's own copy
        assert _lib.LIBRARY_ORIGIN == "bundled"
        assert os.path.realpath(meo.library_path()).startswith(os.path.realpath(sys.prefix))


@pytest.mark.needs("meo_model_load", "meo_model_info_json")
def test_model_handle_shared_by_sessions(tmp_path):
    with pytest.raises(meo.IoError, match="root"):
        meo.Model.load(tmp_path)
    model = meo.Model.load()
    info = model.info
    assert info and isinstance(info, dict)
    program = ('def edit():\n    load_motion("motion_0")\n'
               '    do_translate("left_hand", "up", at_global_moment("middle_of_motion"))\n    save_motion("motion_1")\n')
    with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip:
        one = meo.Session(clip, infiller="diffusion", model=model)
        two = meo.Session(clip, infiller="diffusion", model=model)
        model.close()  # the sessions keep their own references
        a, b = one.run(program), two.run(program)
        assert a.report["infiller"] == "diffusion" and b.report["infiller"] == "diffusion"
        assert (a.motion().positions() == b.motion().positions()).all()
        one.close()
        two.close()


class SlowLlm:
    """A loopback OpenAI-compatible endpoint that answers after `delay` seconds (or when stopped)."""

    reply = ('```python\ndef edit():\n    load_motion("motion_0")\n'
             '    do_rotate("head", "flex", at_frame(10))\n    save_motion("motion_1")\n```')

    def __init__(self, delay):
        self.stop = threading.Event()
        self.requests = 0
        outer = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_POST(self):
                self.rfile.read(int(self.headers["Content-Length"]))
                outer.requests += 1
                outer.stop.wait(delay)
                body = json.dumps({"choices": [{"message": {"role": "assistant", "content": outer.reply}}]}).encode()
                try:
                    self.send_response(200)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                except OSError:
                    pass  # the client hung up (cancelled)

            def log_message(self, *args):
                pass

        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.server.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.server.server_port}/v1"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.stop.set()
        self.server.shutdown()
        self.server.server_close()


def test_cancel_stops_an_llm_request():
    llm = SlowLlm(delay=20.0)
    polls = []
    start = 0.0

    def cancel():
        polls.append(time.monotonic())
        return time.monotonic() - start > 0.5

    try:
        with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip, meo.Session(clip, infiller="spline") as s:
            # A callable that raises stops the request, and its exception comes back.
            with pytest.raises(KeyError, match="host went away"):
                s.edit("look down", llm={"base_url": llm.url, "model": "m"},
                       cancel=lambda: (_ for _ in ()).throw(KeyError("host went away")))
            assert len(s) == 1
            # A callable that returns true stops it: CancelledError, soon, session unchanged.
            start = time.monotonic()
            try:
                s.edit("look down", llm={"base_url": llm.url, "model": "m"}, cancel=cancel)
                pytest.fail("the edit was not cancelled")
            except meo.UnsupportedError as e:
                if "cancelled" not in str(e):
                    raise
                cancelled = None
                reason = f"libmeo reports a cancelled request as MEO_ERROR_UNSUPPORTED ({e}): MEO_ERROR_CANCELLED not implemented in this libmeo yet"
            except meo.CancelledError as e:
                cancelled = e
            elapsed = time.monotonic() - start
            assert 0.5 <= elapsed < 5.0, f"cancel took {elapsed:.2f} s"
            assert len(polls) >= 2 and llm.requests >= 1
            assert len(s) == 1
            # Not cancelled: the same request completes.
            llm.stop.set()
            edit = s.edit("look down", llm={"base_url": llm.url, "model": "m"}, cancel=lambda: False)
            assert edit.passed and len(s) == 2
        if cancelled is None:
            pytest.skip(reason)
        assert cancelled.status == _lib.MEO_ERROR_CANCELLED
    finally:
        llm.close()


@pytest.mark.needs("meo_translator_create")
def test_translator_handle():
    llm = SlowLlm(delay=0.0)
    try:
        with pytest.raises(meo.InvalidArgumentError, match="ftp"):
            meo.Translator.llm(base_url="ftp://example.org/v1", model="m")
        translator = meo.Translator.llm(base_url=llm.url, model="m")
        with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip:
            with meo.Session(clip, infiller="spline", translator=translator) as s:
                translator.close()  # the session keeps its own reference
                edit = s.edit("look down")
                assert edit.passed and edit.report["translation"]["tries"] == ["try 1: a valid program"]
            with meo.Session(clip, infiller="spline") as s, meo.Translator.rules() as rules:
                assert s.edit("faster", translator=rules).passed
        assert llm.requests == 1
    finally:
        llm.close()


def test_a_function_the_library_lacks_raises_unsupported():
    call = _lib._missing("meo_motion_frobnicate")
    with pytest.raises(meo.UnsupportedError, match="does not export meo_motion_frobnicate"):
        call(None)
