import os
import pathlib
import subprocess

import numpy as np
import pytest

import meo
from meo import _lib

MOCAP = pathlib.Path(os.environ.get("MEO_MOCAP_DIR", pathlib.Path(__file__).resolve().parents[4] / "shared/data/mocap"))


def test_every_exported_function_is_bound():
    path = _lib.lib._name
    out = subprocess.run(["nm", "-D", "--defined-only", path], capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in out.splitlines() if " T " in line and line.split()[-1].startswith("meo_")}
    assert exported, "no meo_ symbols found in " + path
    assert exported - set(_lib.PROTOTYPES) == set(), "exported but not bound"
    assert _lib.MISSING == set(_lib.PROTOTYPES) - exported
    if _lib.MISSING:
        pytest.skip(f"{path} does not export {sorted(_lib.MISSING)} (declared in the headers, not implemented yet)")


def test_version_matches_binding():
    assert meo.version() == _lib.BINDING_VERSION


def test_load_positions_and_retarget():
    with meo.load(MOCAP / "cmu-daz/salsa/01.bvh", fps=60) as clip:
        assert clip.fps == 60
        assert clip.joint_names[0] == "hip"
        assert clip.parents[0] == -1
        xyz = clip.positions(0, 10)
        assert xyz.shape == (10, len(clip.joint_names), 3)
        assert np.isfinite(xyz).all()
        with clip.retarget() as body:
            assert body.rig == "daz"
            assert len(body.joint_names) == 22 and body.joint_names[15] == "head"
            b = body.positions()
            assert b.shape[0] == clip.frame_count
            # Grounded: the lowest foot joint over the clip (after the lead-in) is on the floor.
            feet = b[10:, [7, 8, 10, 11], 1]
            assert abs(feet.min()) < 0.05
            # Head above pelvis by a body's worth.
            assert (b[:, 15, 1] - b[:, 0, 1]).mean() > 0.4


def test_errors_are_exceptions_with_messages(tmp_path):
    with pytest.raises(meo.MeoError) as e:
        meo.load(tmp_path / "missing.bvh")
    assert e.value.status == _lib.MEO_ERROR_IO
    assert "missing.bvh" in str(e.value)
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 x 0\n")
    with pytest.raises(meo.MeoError) as e:
        meo.load(bad)
    assert e.value.status == _lib.MEO_ERROR_PARSE
    assert "bad.bvh:10" in str(e.value) and "'x' is not a number" in str(e.value)
    with meo.load(MOCAP / "cmu-daz/standard.bvh") as clip:
        with pytest.raises(meo.MeoError) as e:
            clip.positions(0, 100)
        assert e.value.status == _lib.MEO_ERROR_OUT_OF_RANGE
        with pytest.raises(meo.MeoError):
            clip.retarget(rig="bandai")


def test_save_round_trip_and_close(tmp_path):
    clip = meo.load(MOCAP / "cmu-mb/01_01.bvh")
    out = tmp_path / "copy.bvh"
    clip.save(out)
    with meo.load(out) as again:
        assert np.abs(again.positions(0, 5) - clip.positions(0, 5)).max() < 1e-4
    clip.close()
    clip.close()  # closing twice is fine
    with pytest.raises(ValueError):
        clip.frame_count
