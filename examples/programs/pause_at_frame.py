def pause_at_frame():
    # "pause for a second at frame 90"
    load_motion("motion_0")
    do_change_speed("pause", at_frame(90))
    save_motion("motion_1")
