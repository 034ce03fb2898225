def jump_at_start():
    # "jump at the start"
    load_motion("motion_0")
    # both feet leave the ground together and the hips rise with them, half a second in
    do_translate("left_foot", "up", at_frame(30))
    do_translate("right_foot", "up", at_frame(30))
    do_translate("waist", "up", at_frame(30), amount="a_lot")
    save_motion("motion_1")
