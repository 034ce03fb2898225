"""An iterative session in Python: edit, refine, correct by loading an earlier motion.

    PYTHONPATH=bindings/python /usr/bin/python3 examples/python/edit_session.py IN.bvh OUT_DIR
"""
import pathlib
import sys

import meo


def program(load, save, *calls):
    body = "".join(f"    {c}\n" for c in calls)
    return f'def edit():\n    load_motion("motion_{load}")\n{body}    save_motion("motion_{save}")\n'


def main(path, out_dir):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with meo.load(path) as clip, meo.Session(clip) as s:
        peak = s.query("left_hand", "highest")
        steps = [
            ("raise your left hand", program(0, 1, f'do_translate("left_hand", "up", at_frame({peak}))')),
            ("higher", program(1, 2, f'do_translate("left_hand", "up", at_frame({peak}), amount="a_lot")')),
            ("no, the other hand", program(0, 3, f'do_translate("right_hand", "up", at_frame({peak}))')),
        ]
        for instruction, text in steps:
            edit = s.run(text, instruction)
            print(f"{instruction!r:24} -> {edit}")
            edit.motion().save(out / f"{edit.name}.bvh")


if __name__ == "__main__":
    main(*sys.argv[1:3])
