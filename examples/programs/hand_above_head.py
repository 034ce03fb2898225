def hand_above_head():
    # "hold your right hand above your head for the second half"
    load_motion("motion_0")
    do_relative_translate("right_hand", "head", "above", at_global_moment("middle_of_motion"),
                          at_global_moment("end_of_motion"))
    save_motion("motion_1")
