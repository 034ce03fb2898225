"""meo.Session on a real kick: run programs, undo by loading an earlier motion, reports, queries."""
import os
import pathlib

import numpy as np
import pytest

import meo

MOCAP = pathlib.Path(os.environ.get("MEO_MOCAP_DIR", pathlib.Path(__file__).resolve().parents[4] / "shared/data/mocap"))


def program(load, save, *calls):
    body = "".join(f"    {c}\n" for c in calls)
    return f'def edit():\n    load_motion("motion_{load}")\n{body}    save_motion("motion_{save}")\n'


@pytest.fixture(scope="module")
def walk():
    clip = meo.load(MOCAP / "cmu-cc/002_01.bvh")
    yield clip
    clip.close()


def test_run_edit_and_read_back(walk, tmp_path):
    with meo.Session(walk) as s:
        assert len(s) == 1 and s.next_name == "motion_1"
        peak = s.query("left_hand", "highest")
        edit = s.run(program(0, 1, f'do_translate("left_hand", "up", at_frame({peak}))'), "raise your left hand")
        assert edit.index == 1 and edit.passed, edit.report
        assert edit.report["instruction"] == "raise your left hand"
        assert edit.report["ops"][0]["first_frame"] == peak
        before = s.motion(0, on_source_rig=False).positions()
        after = edit.motion(on_source_rig=False).positions()
        wrist = 20  # canonical left_wrist
        assert after[peak, wrist, 1] > before[peak, wrist, 1] + 0.1
        on_rig = edit.motion()
        assert on_rig.joint_names == walk.joint_names
        on_rig.save(tmp_path / "raised.bvh")
        assert meo.load(tmp_path / "raised.bvh").frame_count == walk.frame_count
        assert 'do_translate("left_hand", "up"' in s.program(1)


def test_undo_by_loading_motion_0_and_speed(walk):
    # The spline infill touches only the edited limb, so the other arm can be compared exactly; the
    # diffusion infill re-generates the whole body inside the edit window.
    with meo.Session(walk, infiller="spline") as s:
        s.run(program(0, 1, 'do_rotate("right_elbow", "flex", at_global_moment("middle_of_motion"))'))
        fixed = s.run(program(0, 2, 'do_rotate("left_elbow", "flex", at_global_moment("middle_of_motion"))'))
        assert fixed.index == 2
        zero = s.motion(0, on_source_rig=False).positions()
        two = s.motion(2, on_source_rig=False).positions()
        assert np.allclose(zero[:, 21], two[:, 21])  # the right wrist is back to the source
        fast = s.run(program(2, 3, 'do_change_speed("fast", at_global_moment("entire_motion"))'))
        assert fast.passed
        assert s.motion(3).frame_count < s.motion(2).frame_count
        # Source times: motion 0 is its own clock; the faster motion_3 covers the same source time
        # in fewer frames, so each of its frames advances the source clock by more than 1 / fps.
        fps = walk.fps
        assert np.allclose(s.source_times(0), np.arange(walk.frame_count) / fps)
        t3 = s.source_times(3)
        assert len(t3) == s.motion(3).frame_count
        assert t3[0] == 0 and abs(t3[-1] - (walk.frame_count - 1) / fps) < 1e-6
        assert np.all(np.diff(t3) > 1.2 / fps)


def test_errors_leave_the_session_unchanged(walk):
    with meo.Session(walk) as s:
        with pytest.raises(meo.MeoError, match="right_elbow cannot be translated"):
            s.run(program(0, 1, 'do_translate("right_elbow", "up", at_frame(3))'))
        with pytest.raises(meo.MeoError, match="imports are not allowed"):
            s.run("def edit():\n    import os\n")
        with pytest.raises(meo.MeoError, match="motion_1"):
            s.run(program(0, 4, 'do_rotate("head", "flex", at_frame(3))'))
        assert len(s) == 1
        with pytest.raises(meo.MeoError, match="171 frames"):
            s.run(program(0, 1, 'do_rotate("head", "flex", at_frame(100000))'))
        assert len(s) == 1


def test_playhead_contacts_and_normalize(walk):
    with meo.Session(walk) as s:
        s.set_playhead(90)
        edit = s.run(program(0, 1, 'do_change_speed("pause", get_current_frame())'))
        assert edit.report["ops"][0]["first_frame"] == 90 and edit.passed
        runs = s.contacts("left_foot")
        assert len(runs) >= 2 and all(a <= b for a, b in runs)
    text = program(0, 1, 'do_translate("waist", "down", at_global_moment("entire_motion"))')
    as_json = meo.normalize_program(text, as_json=True)
    assert '"meo-program"' in as_json
    assert meo.normalize_program(as_json) == text


def test_edit_from_plain_language():
    with meo.load(MOCAP / "cmu-daz/martial/03.bvh") as clip, meo.Session(clip) as s:
        first = s.edit("kick higher", context="a person kicks with the left leg")
        assert first.passed and first.report["instruction"] == "kick higher"
        assert 'do_translate("left_foot", "up"' in s.program()
        translation = first.report["translation"]
        assert translation["translator"] == "rules" and "left foot up" in translation["reading"]
        assert translation["assumptions"] == [] and translation["tries"] == []
        faster = s.edit("faster")
        assert faster.report["load"] == "motion_1" and s.motion(2).frame_count < s.motion(1).frame_count
        undo = s.edit("undo")
        assert undo.report["load"] == "motion_1" and len(s) == 4
        with pytest.raises(meo.MeoError, match="cartwheel"):
            s.edit("do a cartwheel")
        assert len(s) == 4


def test_edit_through_a_loopback_llm():
    import http.server
    import json
    import threading

    reply = ('```python\ndef edit():\n    load_motion("motion_0")\n'
             '    do_rotate("head", "flex", at_frame(10))\n    save_motion("motion_1")\n```')
    seen = []

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self):
            seen.append(json.loads(self.rfile.read(int(self.headers["Content-Length"]))))
            body = json.dumps({"choices": [{"message": {"role": "assistant", "content": reply}}]}).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):
            pass

    server = http.server.HTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    lines = []
    try:
        meo.set_log_callback(lambda level, message: lines.append(message))
        with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip, meo.Session(clip) as s:
            edit = s.edit("look down", llm={"base_url": f"http://127.0.0.1:{server.server_port}/v1", "model": "m"})
            assert edit.passed and edit.report["translation"]["tries"] == ["try 1: a valid program"]
        assert seen and seen[0]["model"] == "m"
        assert '# Instruction: "look down"' in seen[0]["messages"][-1]["content"]
        assert any("asking m for a program" in l for l in lines)
    finally:
        meo.set_log_callback(None)
        server.shutdown()


def test_infiller_choice(walk, tmp_path):
    edit_program = program(0, 1, 'do_translate("left_hand", "up", at_global_moment("middle_of_motion"))')
    with meo.Session(walk, infiller="spline") as s:
        assert s.run(edit_program).report["infiller"] == "spline"
    with pytest.raises(meo.MeoError) as e:
        meo.Session(walk, infiller="diffusion", model_dir=tmp_path / "no-model")
    assert "no-model/root.json" in str(e.value) or "without libtorch" in str(e.value)
    with pytest.raises(meo.MeoError) as e:
        meo.Session(walk, infiller="splines")
    assert "auto, diffusion or spline" in str(e.value)


class ScriptedLlm:
    """A loopback chat-completions server answering with `replies` in order; `bodies` records each request."""

    def __init__(self, replies):
        import http.server
        import json
        import threading

        self.bodies = []
        outer = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_POST(self):
                outer.bodies.append(json.loads(self.rfile.read(int(self.headers["Content-Length"]))))
                content = replies[min(len(outer.bodies), len(replies)) - 1]
                body = json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)

            def log_message(self, *args):
                pass

        self.server = http.server.HTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_port}/v1"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.server.shutdown()


def look_down(save):
    return ('```python\ndef edit():\n    load_motion("motion_0")\n'
            f'    do_rotate("head", "flex", at_frame(10))\n    save_motion("motion_{save}")\n```')


def test_llm_settings_reach_the_server():
    llm = ScriptedLlm([look_down(1), look_down(2), look_down(3)])
    try:
        with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip, meo.Session(clip, infiller="spline") as s:
            # Through Session.edit's dict: temperature 0 is sent as 0, not taken for "the default".
            s.edit("look down", llm={"base_url": llm.url, "model": "m", "temperature": 0, "max_tokens": 300,
                                     "seed": 3, "structured": "grammar"})
            first = llm.bodies[-1]
            assert first["temperature"] == 0 and first["max_tokens"] == 300 and first["seed"] == 3
            assert first["grammar"].startswith("root ::= ") and "response_format" not in first
            # Through a Translator: seed 0 is a seed; "none" sends neither schema nor grammar.
            with meo.Translator.llm(base_url=llm.url, model="m", temperature=0.0, seed=0, structured="none") as t:
                s.edit("look down", translator=t)
            second = llm.bodies[-1]
            assert second["temperature"] == 0 and second["seed"] == 0
            assert "grammar" not in second and "response_format" not in second
            # Unset: the defaults (0.2, the JSON schema, no seed).
            s.edit("look down", llm={"base_url": llm.url, "model": "m"})
            third = llm.bodies[-1]
            assert third["temperature"] == 0.2 and "seed" not in third and "max_tokens" not in third
            assert third["response_format"]["type"] == "json_schema"
            with pytest.raises(meo.InvalidArgumentError, match="temprature"):
                s.edit("look down", llm={"base_url": llm.url, "model": "m", "temprature": 0})
            with pytest.raises(meo.InvalidArgumentError, match="llm_structured"):
                s.edit("look down", llm={"base_url": llm.url, "model": "m", "structured": "xml"})
            assert len(llm.bodies) == 3 and len(s) == 4
    finally:
        llm.close()


def test_llm_tries_and_a_question():
    invalid = ('```python\ndef edit():\n    load_motion("motion_0")\n'
               '    do_rotate("left_wing", "flex", at_frame(10))\n    save_motion("motion_1")\n```')
    llm = ScriptedLlm([invalid, "Which hand, the left or the right one?"])
    try:
        with meo.load(MOCAP / "cmu-cc/002_01.bvh") as clip, meo.Session(clip, infiller="spline") as s:
            # One try: the invalid reply is not sent back for another.
            with pytest.raises(meo.MeoError, match="1 try"):
                s.edit("raise a hand", llm={"base_url": llm.url, "model": "m", "tries": 1})
            assert len(llm.bodies) == 1
            # A question is its own outcome: QuestionError holding the question, nothing changed.
            with pytest.raises(meo.QuestionError) as asked:
                s.edit("raise a hand", llm={"base_url": llm.url, "model": "m"})
            assert "Which hand, the left or the right one?" in asked.value.question
            assert asked.value.status == -8 and len(s) == 1 and len(llm.bodies) == 2
    finally:
        llm.close()
