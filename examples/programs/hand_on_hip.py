def hand_on_hip():
    # "keep your left hand on your hip the whole time"
    load_motion("motion_0")
    do_fix_joint("left_hand", "left_hip", at_global_moment("entire_motion"))
    save_motion("motion_1")
