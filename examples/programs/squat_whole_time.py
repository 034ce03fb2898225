def squat_whole_time():
    # "stay low in a squat the whole time"
    load_motion("motion_0")
    do_translate("waist", "down", at_global_moment("entire_motion"))
    save_motion("motion_1")
