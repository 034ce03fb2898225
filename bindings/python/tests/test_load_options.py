"""meo.load(animation=, skin=, sample_fps=) and Motion.from_bytes (GLB, glTF JSON, BVH) through load
options version 2 (include/meo/meo_motion.h). The two-animation GLB is built here from two real
Bandai clips of the same rig, since meo writes one animation per file."""
import base64
import json
import struct

import numpy as np
import pytest

import meo
from conftest import MOCAP

BOW = MOCAP / "bandai-eval/dataset-1_bow_normal_001.bvh"  # 138 frames at 30 fps
RUN = MOCAP / "bandai-eval/dataset-1_run_normal_001.bvh"  # 24 frames at 30 fps
DATA_URI = "data:application/octet-stream;base64,"


def gltf_json(path, tmp_path):
    out = tmp_path / (path.stem + ".gltf")
    with meo.load(path) as clip:
        clip.save(out)
    doc = json.loads(out.read_text())
    assert len(doc["buffers"]) == 1 and doc["buffers"][0]["uri"].startswith(DATA_URI)
    data = base64.b64decode(doc["buffers"][0]["uri"][len(DATA_URI):])
    return doc, data


def glb_bytes(doc, data):
    """A GLB: the 12-byte header, the JSON chunk (space-padded) and the BIN chunk (zero-padded)."""
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    total = 12 + 8 + len(text) + 8 + len(data)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(data), 0x004E4942) + data)


@pytest.fixture(scope="module")
def two_clips(tmp_path_factory):
    """(GLB bytes, .gltf JSON text, path of the .glb) of one file with animations "bow" and "run"."""
    tmp = tmp_path_factory.mktemp("two_clips")
    a, a_data = gltf_json(BOW, tmp)
    b, b_data = gltf_json(RUN, tmp)
    node_of = {n["name"]: i for i, n in enumerate(a["nodes"])}
    offset = len(a_data) + (-len(a_data) % 4)
    data = a_data + b"\0" * (offset - len(a_data)) + b_data
    views, accessors = len(a["bufferViews"]), len(a["accessors"])
    for v in b["bufferViews"]:
        a["bufferViews"].append(dict(v, buffer=0, byteOffset=v.get("byteOffset", 0) + offset))
    for acc in b["accessors"]:
        a["accessors"].append(dict(acc, bufferView=acc["bufferView"] + views))
    anim = b["animations"][0]
    for s in anim["samplers"]:
        s["input"] += accessors
        s["output"] += accessors
    for c in anim["channels"]:
        c["target"]["node"] = node_of[b["nodes"][c["target"]["node"]]["name"]]
    a["animations"][0]["name"] = "bow"
    anim["name"] = "run"
    a["animations"].append(anim)
    a["buffers"] = [{"byteLength": len(data)}]
    glb = glb_bytes(a, data)
    a["buffers"] = [{"byteLength": len(data), "uri": DATA_URI + base64.b64encode(data).decode()}]
    path = tmp / "two_clips.glb"
    path.write_bytes(glb)
    return glb, json.dumps(a), path


def test_load_chooses_the_animation(two_clips):
    _, _, path = two_clips
    with meo.load(BOW) as bow, meo.load(RUN) as run, meo.load(path) as first, \
            meo.load(path, animation=1) as by_index, meo.load(path, animation="run") as by_name, \
            meo.load(path, animation="1", skin=0) as by_text:
        assert first.frame_count == 138 and by_index.frame_count == 24 and by_name.frame_count == 24
        assert by_text.frame_count == 24
        assert np.abs(first.positions() - bow.positions()).max() < 1e-4
        assert np.abs(by_index.positions() - run.positions()).max() < 1e-4
        assert np.array_equal(by_index.positions(), by_name.positions())
        assert np.abs(first.positions()[0] - by_index.positions()[0]).max() > 0.05


def test_sample_fps_resamples(two_clips):
    _, _, path = two_clips
    with meo.load(path, animation="run") as at30, meo.load(path, animation="run", sample_fps=60) as at60:
        assert at60.fps == 60 and at60.frame_count == 2 * 24 - 1
        assert np.abs(at60.positions()[::2] - at30.positions()).max() < 1e-6


def test_errors_name_the_file_and_its_animations(two_clips, tmp_path):
    _, _, path = two_clips
    with pytest.raises(meo.InvalidArgumentError, match=r"no animation 'jump'; the file has 0 'bow', 1 'run'"):
        meo.load(path, animation="jump")
    with pytest.raises(meo.InvalidArgumentError, match=r"no skin 'face'"):
        meo.load(path, skin="face")
    with pytest.raises(meo.InvalidArgumentError, match=r"options.animation .* applies to glTF and FBX only"):
        meo.load(RUN, animation=1)
    with pytest.raises(meo.InvalidArgumentError, match=r"options.sample_fps applies to glTF and FBX only"):
        meo.load(RUN, sample_fps=60)
    with pytest.raises(ValueError, match="zero or more"):
        meo.load(path, animation=-1)
    with pytest.raises(TypeError, match="animation must be a name"):
        meo.load(path, animation=1.5)
    with pytest.raises(ValueError, match="must not contain a NUL"):
        meo.load(path, animation="bow\0run")


def test_from_bytes_reads_glb_gltf_and_bvh(two_clips):
    glb, gltf_text, path = two_clips
    for animation in (None, "run"):
        with meo.load(path, animation=animation) as file, \
                meo.Motion.from_bytes(glb, name="asset.glb", animation=animation) as mem, \
                meo.Motion.from_bytes(gltf_text.encode(), name="asset.gltf", animation=animation) as js:
            assert mem.frame_count == file.frame_count and mem.joint_names == file.joint_names
            assert np.abs(mem.positions() - file.positions()).max() < 1e-9
            assert np.abs(js.positions() - file.positions()).max() < 1e-9
    with meo.load(RUN) as run, meo.Motion.from_bytes(RUN.read_bytes(), name="run.bvh") as mem, \
            meo.Motion.from_bvh_bytes(RUN.read_bytes(), name="run.bvh") as old:
        assert np.array_equal(mem.positions(), run.positions())
        assert np.array_equal(old.positions(), run.positions())
    with pytest.raises((meo.ParseError, meo.InvalidArgumentError), match="cut.glb"):
        meo.Motion.from_bytes(glb[: len(glb) // 2], name="cut.glb")
    with pytest.raises(meo.InvalidArgumentError, match="no animation 'jump'"):
        meo.Motion.from_bytes(glb, name="asset.glb", animation="jump")
