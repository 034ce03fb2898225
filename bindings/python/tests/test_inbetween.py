"""Motion.inbetween (meo_motion_inbetween): frames outside the gap and at the keys exact, the inside
regenerated, clear errors."""
import numpy as np
import pytest

import meo
from conftest import MOCAP


@pytest.fixture
def kick():
    with meo.load(MOCAP / "cmu-daz/martial/03.bvh") as m:
        yield m


@pytest.mark.needs("meo_motion_inbetween")
def test_inbetween_keeps_outside_and_keys(kick):
    fps = kick.fps
    a, b, key = round(14.0 * fps), round(16.0 * fps), round(15.0 * fps)
    with kick.inbetween(14.0, 16.0, keys=[15.0], infiller="spline") as out:
        assert out.joint_names == kick.joint_names and out.frame_count == kick.frame_count
        r0, r1 = kick.local_rotations(), out.local_rotations()
        t0, t1 = kick.root_translations(), out.root_translations()
        outside = np.r_[0:a + 1, b:kick.frame_count, key]
        assert np.array_equal(r0[outside], r1[outside]) and np.array_equal(t0[outside], t1[outside])
        inside = np.r_[a + 1:key, key + 1:b]
        assert not np.allclose(r0[inside], r1[inside])
    # "auto" is the spline.
    with kick.inbetween(14.0, 16.0, keys=[15.0]) as auto, kick.inbetween(14.0, 16.0, keys=[15.0], infiller="spline") as s:
        assert np.array_equal(auto.local_rotations(), s.local_rotations())


@pytest.mark.needs("meo_motion_inbetween")
def test_inbetween_errors(kick):
    with pytest.raises(meo.InvalidArgumentError, match="must be before"):
        kick.inbetween(2.0, 1.0)
    with pytest.raises(meo.InvalidArgumentError, match="past the clip's end"):
        kick.inbetween(1.0, 100.0)
    with pytest.raises(meo.InvalidArgumentError, match="outside the gap"):
        kick.inbetween(1.0, 2.0, keys=[3.0])
    with pytest.raises(meo.InvalidArgumentError, match="auto, diffusion or spline"):
        kick.inbetween(1.0, 2.0, infiller="splines")
