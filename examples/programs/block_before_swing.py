def block_before_swing():
    # "block your face with your left hand before you swing"
    load_motion("motion_0")
    # the strike is the right hand's furthest reach; the guard comes up just before it and stays
    do_relative_translate("left_hand", "head", "in_front", before_joint("right_hand", "furthest_from_body"),
                          when_joint("right_hand", "furthest_from_body"))
    save_motion("motion_1")
