def knee_to_chest():
    # "lift your right knee to your chest at the top of the jump"
    load_motion("motion_0")
    # the hip carries the thigh up, the knee folds the shin under it
    do_rotate("right_hip", "flex", when_joint("waist", "highest"), amount="a_lot")
    do_rotate("right_knee", "flex", when_joint("waist", "highest"), amount="a_lot")
    save_motion("motion_1")
