"""In-memory motions with numpy: a host's skeleton and clip in as arrays, a plain-language edit, the
edited clip out on the same skeleton, checked against the file-based path (include/meo/meo_motion.h,
"In-memory motions")."""
import ctypes
import pathlib

import numpy as np
import pytest

import meo
from conftest import MOCAP

ARRAYS = ("meo_motion_create", "meo_motion_local_rotations", "meo_motion_root_translations",
          "meo_motion_rest_offsets", "meo_motion_unit_scale")
BUFFERS = ("meo_motion_load_memory", "meo_motion_save_memory")


def same_rotations(a, b):
    """Largest difference between two (F, J, 4) quaternion arrays, q and -q being the same rotation."""
    sign = np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    return float(np.abs(a - sign * b).max())


def host_arrays(clip):
    """What a host holds: names, parents, rest offsets and root translations in its own units (the
    file's), local rotations x y z w."""
    scale = clip.unit_scale
    return dict(names=clip.names, parents=np.array(clip.parents, dtype=np.int32),
                rest_offsets=clip.rest_offsets / scale, local_rotations=clip.local_rotations(),
                root_translations=clip.root_translations() / scale, fps=clip.fps, unit_scale=scale)


@pytest.mark.needs(*ARRAYS)
def test_round_trip_through_arrays_matches_the_file_path():
    path = MOCAP / "cmu-daz/martial/03.bvh"
    context = "a person kicks with the left leg"
    with meo.load(path) as clip:
        arrays = host_arrays(clip)
        frames, joints = clip.frame_count, len(clip.names)
        assert arrays["local_rotations"].shape == (frames, joints, 4)
        assert np.allclose(np.linalg.norm(arrays["local_rotations"], axis=-1), 1.0, atol=1e-9)
        with meo.Motion.from_arrays(**arrays) as host:
            # The motion made from the arrays is the file's clip.
            assert host.names == clip.names and host.parents == clip.parents and host.fps == clip.fps
            assert np.abs(host.positions() - clip.positions()).max() < 1e-6
            assert np.abs(host.rest_offsets - clip.rest_offsets).max() < 1e-9
            assert same_rotations(host.local_rotations(), arrays["local_rotations"]) < 1e-9
            # The same plain-language edit on both (the default infill: the diffusion model when it loads).
            with meo.Session(clip) as by_file, meo.Session(host) as by_memory:
                a = by_file.edit("kick higher", context=context)
                b = by_memory.edit("kick higher", context=context)
                assert a.passed and b.passed
                assert by_file.program() == by_memory.program()
                assert a.report["ops"] == b.report["ops"] and a.report["fidelity"] == b.report["fidelity"]
                assert a.report["infiller"] == b.report["infiller"]
                with a.motion() as from_file, b.motion() as from_memory:
                    # Out on the host's own skeleton: same joints, parents, rest offsets.
                    assert from_memory.names == arrays["names"]
                    assert from_memory.parents == list(arrays["parents"])
                    assert np.abs(from_memory.rest_offsets - arrays["rest_offsets"] * arrays["unit_scale"]).max() < 1e-9
                    assert from_memory.frame_count == from_file.frame_count
                    assert same_rotations(from_memory.local_rotations(), from_file.local_rotations()) < 1e-6
                    assert np.abs(from_memory.root_translations() - from_file.root_translations()).max() < 1e-6
                    assert np.abs(from_memory.positions() - from_file.positions()).max() < 1e-6
                    # The edit moved something (not a no-op round trip).
                    assert np.abs(from_memory.positions() - clip.positions()).max() > 0.05


@pytest.mark.needs(*ARRAYS)
def test_rest_rotations_give_the_host_its_own_values_back():
    rng = np.random.default_rng(7)
    names = ["root", "spine", "head"]
    parents = [-1, 0, 1]
    offsets = np.array([[0, 0, 0], [0, 10, 0], [0, 10, 0]], dtype=float)
    rest = rng.normal(size=(3, 4))
    rest /= np.linalg.norm(rest, axis=1, keepdims=True)
    local = rng.normal(size=(5, 3, 4))
    local /= np.linalg.norm(local, axis=2, keepdims=True)
    root = rng.normal(size=(5, 3))
    with meo.Motion.from_arrays(names, parents, offsets, local, root, fps=30, unit_scale=0.01,
                                rest_rotations=rest) as m:
        assert m.unit_scale == pytest.approx(0.01)
        assert same_rotations(m.local_rotations(rest_rotations=rest), local) < 1e-9
        assert np.abs(m.root_translations() - root * 0.01).max() < 1e-12
        # Without them: meo's rotation, rest * host (not the host's values).
        assert same_rotations(m.local_rotations(), local) > 1e-3


@pytest.mark.needs(*ARRAYS)
def test_bad_arrays_raise_invalid_argument_naming_the_argument():
    names = ["root", "a"]
    parents = [-1, 0]
    offsets = np.zeros((2, 3))
    rot = np.tile([0.0, 0.0, 0.0, 1.0], (4, 2, 1))
    root = np.zeros((4, 3))

    def bad(match, **change):
        args = dict(names=names, parents=parents, rest_offsets=offsets, local_rotations=rot, root_translations=root,
                    fps=30.0)
        args.update(change)
        with pytest.raises(meo.InvalidArgumentError, match=match):
            meo.Motion.from_arrays(**args)

    bad("root_translations", root_translations=np.zeros((3, 3)))
    bad("rest_offsets", rest_offsets=np.zeros((3, 3)))
    bad("parents", parents=[-1])
    nan = rot.copy()
    nan[2, 1, 0] = np.nan
    bad("local_rotations|NaN|finite", local_rotations=nan)
    long = rot.copy()
    long[1, 0] = [0, 0, 0, 2.0]
    bad("local_rotations|unit", local_rotations=long)
    bad("parent", parents=[-1, 1])   # a joint its own parent
    bad("parent", parents=[0, -1])   # root not first / forward reference
    bad("fps", fps=0.0)
    bad("fps", fps=float("nan"))
    bad("joint", names=[], parents=[], rest_offsets=np.zeros((0, 3)), local_rotations=np.zeros((4, 0, 4)))
    bad("name", names=["root", "root"])
    bad("parents", parents=["x", "y"])


@pytest.mark.needs(*ARRAYS)
def test_arrays_the_c_abi_cannot_hold_are_refused_not_changed(monkeypatch):
    """Parents are int32 and names NUL-terminated in the C ABI: a parent of 2**40 used to wrap to 0,
    a name was cut at its NUL and an int became a name. Each is refused naming the argument and the
    index, before meo_motion_create is called."""
    calls = []
    create = meo._lib.meo_motion_create
    monkeypatch.setattr(meo._lib, "meo_motion_create", lambda *a: calls.append(a) or create(*a))
    arrays = dict(names=["root", "a"], parents=[-1, 0], rest_offsets=np.zeros((2, 3)),
                  local_rotations=np.tile([0.0, 0.0, 0.0, 1.0], (4, 2, 1)), root_translations=np.zeros((4, 3)),
                  fps=30.0)

    def refused(error, match, **change):
        with pytest.raises(error, match=match):
            meo.Motion.from_arrays(**dict(arrays, **change))

    past = r"is not a joint index \(past the 32-bit range\)"
    refused(meo.InvalidArgumentError, r"parents\[1\] = 1099511627776 " + past, parents=[-1, 2**40])
    refused(meo.InvalidArgumentError, r"parents\[1\] = 4294967296 " + past,
            parents=np.array([-1, 2**32], dtype=np.int64))
    refused(meo.InvalidArgumentError, r"parents\[0\] = -2147483649 " + past, parents=[-2**31 - 1, 0])
    refused(meo.InvalidArgumentError, r"parents\[1\] = 1180591620717411303424 " + past, parents=[-1, 2**70])
    refused(meo.InvalidArgumentError, r"parents\[1\] = 0.5 is not a whole number", parents=[-1, 0.5])
    refused(meo.InvalidArgumentError, r"parents\[1\] = nan is not a whole number", parents=[-1, float("nan")])
    refused(meo.InvalidArgumentError, r"parents\[0\] is bool True", parents=[True, False])
    refused(meo.InvalidArgumentError, r"parents\[1\] is str '0'", parents=[-1, "0"])
    refused(meo.InvalidArgumentError, r"parents has shape \(2, 1\)", parents=[[-1], [0]])
    refused(meo.InvalidArgumentError, r"names\[1\] \('a\\x00b'\) contains a NUL character at position 1",
            names=["root", "a\0b"])
    refused(meo.InvalidArgumentError, r"names\[1\] .* is not valid text", names=["root", "\ud800"])
    refused(TypeError, r"names\[1\] is int 7, not a str", names=["root", 7])
    refused(TypeError, r"names\[0\] is bytes b'root', not a str", names=[b"root", "a"])
    refused(TypeError, r"names is one str", names="ra")
    assert calls == [], "a refused input reached meo_motion_create"
    # What converts without change still works: whole floats, int64, numpy strings.
    for parents in (np.array([-1.0, 0.0]), np.array([-1, 0], dtype=np.int64), (-1, 0)):
        with meo.Motion.from_arrays(**dict(arrays, parents=parents, names=np.array(["root", "a"]))) as m:
            assert m.parents == [-1, 0] and m.names == ["root", "a"]
    assert len(calls) == 3


@pytest.mark.needs(*ARRAYS, "meo_limit_get")
def test_the_frame_bound_meo_motion_h_states_is_the_frames_limit():
    """include/meo/meo_motion.h said meo_motion_create refuses past 10^7 frames; the bound is the
    `frames` limit, 10^6 by default. The header now says so, and create refuses one frame past it."""
    header = (pathlib.Path(__file__).resolve().parents[3] / "include/meo/meo_motion.h").read_text()
    start = header.index("/* Creates a motion from arrays.")
    comment = header[start:header.index("MEO_API meo_status meo_motion_create", start)]
    assert "10^7" not in comment and "by default 10^6" in comment
    limit = ctypes.c_double()
    assert meo._lib.meo_limit_get(ctypes.byref(limit), b"frames") == 0
    frames = int(limit.value)
    assert frames == 10**6, "MEO_LIMITS changed the frames limit; the default is what the header states"
    past = f"frame_count {frames + 1} is past the frames limit of {frames}"
    with pytest.raises(meo.InvalidArgumentError, match=past):
        meo.Motion.from_arrays(["root"], [-1], np.zeros((1, 3)), np.zeros((frames + 1, 1, 4)),
                               np.zeros((frames + 1, 3)), fps=30.0)


@pytest.mark.needs(*BUFFERS)
def test_bvh_bytes_round_trip(tmp_path):
    path = MOCAP / "cmu-cc/002_01.bvh"
    data = path.read_bytes()
    with meo.load(path) as from_file, meo.Motion.from_bvh_bytes(data, name="walk.bvh") as from_bytes:
        assert from_bytes.frame_count == from_file.frame_count
        assert np.array_equal(from_bytes.positions(), from_file.positions())
        from_file.save(tmp_path / "saved.bvh")
        assert from_bytes.to_bvh_bytes() == (tmp_path / "saved.bvh").read_bytes()
    truncated = data[: len(data) // 3]
    with pytest.raises(meo.ParseError, match="walk.bvh"):
        meo.Motion.from_bvh_bytes(truncated, name="walk.bvh")
    with pytest.raises(meo.ParseError):
        meo.Motion.from_bvh_bytes(b"")


@pytest.mark.needs(*ARRAYS, *BUFFERS)
def test_arrays_to_bvh_bytes_and_back():
    with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip, meo.Motion.from_arrays(**host_arrays(clip)) as host:
        text = host.to_bvh_bytes()
        assert text.startswith(b"HIERARCHY")
        with meo.Motion.from_bvh_bytes(text, name="host.bvh", unit_scale=clip.unit_scale) as again:
            assert again.names == host.names and again.frame_count == host.frame_count
            # BVH text holds a fixed number of decimals: equal to that precision.
            assert np.abs(again.positions() - host.positions()).max() < 1e-4
