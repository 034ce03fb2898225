def arms_out_as_you_jump():
    # "throw your arms out to the sides as you jump"
    load_motion("motion_0")
    do_rotate("left_shoulder", "abduct", as_joint("waist", "highest"), amount="a_lot")
    do_rotate("right_shoulder", "abduct", as_joint("waist", "highest"), amount="a_lot")
    save_motion("motion_1")
