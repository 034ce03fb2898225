"""meo.batch: one instruction or program on many clips, serially, on a thread pool, and on a dask
LocalCluster of 2 worker processes (identical results); a clip that kills its worker process on a
process pool fails alone."""
import concurrent.futures
import os
import pickle
import signal

import pytest

import meo
import meo.batch
from conftest import MOCAP, strip_timings

CLIPS = ["cmu-cc/002_01.bvh", "cmu-cc/007_01.bvh", "cmu-mb/01_01.bvh", "cmu-daz/martial/03.bvh"]
SLOWER = ('def edit():\n    load_motion("motion_0")\n'
          '    do_change_speed("slow", at_global_moment("entire_motion"))\n    save_motion("motion_1")\n')


def paths():
    return [str(MOCAP / c) for c in CLIPS]


def comparable(results):
    return [(r.clip, r.bvh, [strip_timings(x) for x in r.reports], r.programs, r.error, r.status) for r in results]


@pytest.fixture(scope="module")
def serial():
    return meo.batch.apply(paths(), instruction="faster", infiller="spline")


def test_serial_batch(serial):
    assert [r.clip for r in serial] == paths()
    for r, path in zip(serial, paths()):
        assert r.ok and r.report["fidelity"]["passed"] == r.report["fidelity"]["total"]
        assert 'do_change_speed("fast"' in r.programs[0]
        with meo.load(path) as source, r.motion() as out:
            assert out.joint_names == source.joint_names  # on the clip's own skeleton
            assert out.frame_count < source.frame_count
        again = pickle.loads(pickle.dumps(r))
        assert again == r


def test_bytes_in_a_program_and_several_steps():
    clips = [meo.batch.clip_from_path(p) for p in paths()[:2]]
    slower = meo.batch.apply(clips, program=SLOWER, infiller="spline")
    for r, (name, _data) in zip(slower, clips):
        assert r.clip == name and r.ok and 'do_change_speed("slow"' in r.programs[0]
        with r.motion() as out, meo.load(name) as source:
            assert out.frame_count > source.frame_count
    two = meo.batch.apply(clips, instruction=["faster", "undo"], infiller="spline")
    assert all(len(r.reports) == 2 and r.reports[1]["load"] == "motion_0" for r in two)


def test_errors_raise_or_are_returned():
    bad = ("broken.bvh", b"HIERARCHY\nROOT a\n{\n")
    with pytest.raises(meo.ParseError, match="broken.bvh"):
        meo.batch.apply([bad], instruction="faster")
    out = meo.batch.apply([bad, paths()[0]], instruction="faster", infiller="spline", on_error="return")
    assert not out[0].ok and out[0].status == meo._lib.MEO_ERROR_PARSE
    assert "broken.bvh" in out[0].error and out[1].ok
    with pytest.raises(TypeError, match="exactly one"):
        meo.batch.apply(paths(), instruction="faster", program=SLOWER)
    with pytest.raises(TypeError, match="infilller"):
        meo.batch.apply(paths(), instruction="faster", infilller="spline")


def test_thread_pool_matches_serial(serial):
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        threaded = meo.batch.apply(paths(), instruction="faster", infiller="spline", client=pool)
    assert comparable(threaded) == comparable(serial)


def test_dask_local_cluster_matches_serial(serial):
    distributed = pytest.importorskip("distributed", reason="needs python3-distributed (scripts/setup.sh test)")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        on_dask = meo.batch.apply(paths(), instruction="faster", infiller="spline", client=client)
        # The work ran in the worker processes, and they found the same meo.
        where = client.run(lambda: __import__("meo").library_path())
        assert len(where) == 2 and len(set(where.values())) == 1
        errors = meo.batch.apply([("broken.bvh", b"HIERARCHY\n")], instruction="faster", client=client,
                                 on_error="return")
        assert errors[0].status == meo._lib.MEO_ERROR_PARSE and "broken.bvh" in errors[0].error
        with pytest.raises(meo.ParseError):
            meo.batch.apply([("broken.bvh", b"HIERARCHY\n")], instruction="faster", client=client)
    assert comparable(on_dask) == comparable(serial)


_EDIT_CLIP = meo.batch.edit_clip


def edit_or_die(task):
    """meo.batch.edit_clip, except that a clip named die-exit.bvh or die-kill.bvh ends its worker
    process (os._exit(3), SIGKILL) as a crash in libmeo would. Module-level, so that the pool's
    workers find it by name."""
    if task["name"] == "die-exit.bvh":
        os._exit(3)
    if task["name"] == "die-kill.bvh":
        os.kill(os.getpid(), signal.SIGKILL)
    return _EDIT_CLIP(task)


# Under the sanitizer stage (scripts/sanitize.sh preloads libasan into the interpreter) a process pool
# forks a process whose threads hold ASan's locks, and the forked worker can hang on them for good
# (seen: a worker stuck on a futex for 8 minutes). The plain build runs this test.
@pytest.mark.skipif("libasan" in os.environ.get("LD_PRELOAD", ""),
                    reason="fork() from a process running ASan's preloaded runtime can deadlock the worker")
@pytest.mark.parametrize("name, how", [("die-exit.bvh", "exit code 3"), ("die-kill.bvh", "killed by SIGKILL")])
def test_a_clip_that_kills_its_worker_fails_alone(monkeypatch, serial, name, how):
    """A process pool whose worker dies fails every clip in flight or queued (BrokenProcessPool);
    apply() used to lose all results. The clips run again one at a time on a fresh pool: the one that
    kills its worker is named, the others get the results a serial run gives."""
    monkeypatch.setattr(meo.batch, "edit_clip", edit_or_die)
    good = paths()[:3]
    clips = good[:1] + [(name, (MOCAP / CLIPS[0]).read_bytes())] + good[1:]
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        out = meo.batch.apply(clips, instruction="faster", infiller="spline", client=pool, on_error="return")
    assert [r.clip for r in out] == [good[0], name] + good[1:]
    died = out[1]
    assert not died.ok and died.status == meo._lib.MEO_ERROR_INTERNAL and died.bvh == b""
    assert died.error.startswith(f"{name}: the worker process running this clip died, {how}"), died.error
    assert comparable(out[:1] + out[2:]) == comparable(serial[:3])
    # on_error="raise": the dead worker is an InternalError naming the clip, and every clip's
    # result travels with it.
    with concurrent.futures.ProcessPoolExecutor(2) as pool, pytest.raises(meo.InternalError, match=name) as raised:
        meo.batch.apply(clips, instruction="faster", infiller="spline", client=pool)
    assert comparable(raised.value.results) == comparable(out)
