"""The file format follows the extension through meo.load / Motion.save (meo_motion_load/save):
BVH, glTF and GLB (docs/FORMATS.md, "By extension")."""
import os
import pathlib

import numpy as np
import pytest

import meo

MOCAP = pathlib.Path(os.environ.get("MEO_MOCAP_DIR", pathlib.Path(__file__).resolve().parents[4] / "shared/data/mocap"))


@pytest.mark.parametrize("ext", ["glb", "gltf", "GLB"])
def test_gltf_save_and_load(tmp_path, ext):
    with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip:
        out = tmp_path / ("clip." + ext)
        clip.save(out)
        with meo.load(out) as back:
            assert back.frame_count == clip.frame_count
            assert back.fps == clip.fps
            assert back.joint_names == clip.joint_names
            assert np.abs(back.positions() - clip.positions()).max() < 1e-4
            # And back to BVH from the glTF.
            back.save(tmp_path / "again.bvh")
        with meo.load(tmp_path / "again.bvh") as again:
            assert np.abs(again.positions() - clip.positions()).max() < 1e-4


def test_unsupported_extensions_name_the_supported_ones(tmp_path):
    with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip:
        with pytest.raises(meo.MeoError, match="meo writes bvh, gltf, glb"):
            clip.save(tmp_path / "clip.obj")
        with pytest.raises(meo.MeoError, match="glTF"):
            clip.save(tmp_path / "clip.fbx")
    assert not (tmp_path / "clip.obj").exists()
    with pytest.raises(meo.MeoError, match="meo reads bvh, gltf, glb, fbx"):
        meo.load(tmp_path / "missing.txt")
    with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip:
        clip.save(tmp_path / "a.glb")
    with pytest.raises(meo.MeoError, match="frame rate override applies to BVH only"):
        meo.load(tmp_path / "a.glb", fps=30)
