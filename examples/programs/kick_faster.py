def kick_faster():
    # "kick faster"
    load_motion("motion_0")
    # the kick is the left foot's rise and fall around its highest point
    do_change_speed("fast", before_joint("left_foot", "highest"), after_joint("left_foot", "highest"))
    save_motion("motion_1")
