// Usage of `meo train`, shared by the meo command table (tools/commands.cpp) and meo-train itself
// (tools/train_main.cpp), which is a separate program because it links libtorch.
#pragma once

namespace meo::cli {

inline constexpr char kTrainUsage[] =
    "usage: meo train --data TRAIN_DIR -o MODEL_DIR [--role root|body|all|inbetween] [--holdout HOLDOUT_DIR]\n"
    "                 [--steps N] [--batch B] [--lr LR] [--width D] [--layers L] [--every K] [--seed S]\n"
    "                 [--threads T] [--dropout P] [--loss l2|l1] [--limb-share P]\n"
    "  TRAIN_DIR / HOLDOUT_DIR come from `meo dataset`; MODEL_DIR receives ROLE.pt and ROLE.json\n"
    "  (the engine uses root.* then body.*), and training resumes from them when they are there.\n"
    "  The learning rate decays along a cosine to a tenth of LR at step N. --loss l1: absolute error in\n"
    "  the motion's own units instead of the squared error of normalised channels. --limb-share P (body\n"
    "  model): in that share of windows only some limbs are edited, the others known, as the engine\n"
    "  knows them when an edit leaves them alone; the engine then does the same with this model.\n"
    "  Defaults: --steps 2000 --batch 64 --lr 2e-4 --width 256 --layers 4 --every 100 --seed 1.\n"
    "  --role inbetween: the residual in-betweener (MODEL_DIR/inbetween.pt, .json; --holdout required),\n"
    "  with [--layers BLOCKS] [--kernel K] [--data-fraction F] [--position-weight W] [--velocity-weight W]\n"
    "  [--skeleton BVH]; defaults --steps 6000 --batch 32 --lr 1e-3 --width 128 --layers 8 --kernel 5\n"
    "  --every 250 --threads 1.\n"
    "  (meo train runs the meo-train program beside meo, built only with libtorch.)\n";

}  // namespace meo::cli
