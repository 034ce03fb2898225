#!/usr/bin/env python3
"""Writes paraphrases.tsv and paraphrases_holdout.tsv (docs/NATURAL_LANGUAGE.md, "The paraphrase table").

The rows were written from docs/MEO_LANGUAGE.md, the paper's examples and the clip list
(/work/shared/data/mocap/MANIFEST.tsv), before the rule grammar was read, in the voice of animators
and game developers. Expected column: `refuse`, or ops separated by `;` (alternatives separated by
` || `), each `KIND JOINT DIRECTION key=value...` with KIND rotate / translate / relative / fix /
speed; JOINT / DIRECTION may list alternatives with `|` or be `*`; keys: amount, time, end, target
(time forms: start middle end entire frame:N playhead when:J:M before:J:M after:J:M; when and as
match each other). Keys not given are not checked. The holdout split is 40% of each category,
chosen by a hash of the id, and is never looked at while improving the grammar.
"""
import hashlib, os, sys

CLIPS = {
    "DKICK": "cmu-daz/martial/03.bvh@13.5-16.5",
    "DSALSA": "cmu-daz/salsa/01.bvh@0-4",
    "DINDIAN": "cmu-daz/indian/04.bvh@0-4",
    "CWALK": "cmu-cc/002_01.bvh",
    "CJUMP": "cmu-cc/001_01.bvh@2.4-5.0",
    "CPUNCH": "cmu-cc/002_05.bvh@3-6",
    "CDANCE": "cmu-cc/005_03.bvh@0-3",
    "BKICK": "bandai-eval/dataset-1_kick_normal_001.bvh@9.5-11.9",
    "BPUNCH": "bandai-eval/dataset-1_punch_normal_001.bvh",
    "BWAVER": "bandai-eval/dataset-2_wave-right-hand_normal_001.bvh",
    "BWAVEL": "bandai-eval/dataset-2_wave-left-hand_elderly_001.bvh",
    "BRAISEL": "bandai-eval/dataset-2_raise-up-left-hand_normal_001.bvh",
    "BRAISER": "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh",
    "BWALK": "bandai-eval/dataset-1_walk_normal_001.bvh",
    "BBOW": "bandai-eval/dataset-1_bow_normal_001.bvh",
    "MHOP": "cmu-mb/131_03.bvh@5.5-8",
    "MWALK": "cmu-mb/131_01.bvh@2-6",
    "MJUMP": "cmu-mb/01_01.bvh@2-6",
}

R = []  # (category, clip, context, history, instruction, expected)


def add(cat, clip, ctx, hist, instr, exp):
    R.append((cat, clip, ctx, hist, instr, exp))


def other(s):
    return "left" if s == "right" else "right"


# --- raise / lower a limb ----------------------------------------------------------------------
for clip, ctx in [("CWALK", "a person walks forward"), ("BWALK", "a person walks"), ("MWALK", "a man walks in a stylish way"),
                  ("DSALSA", "a person dances salsa")]:
    for s in ["left", "right"]:
        add("raise_lower", clip, ctx, "", f"raise the {s} hand a little", f"translate {s}_hand up amount=slightly || rotate {s}_shoulder flex|abduct amount=slightly")
        add("raise_lower", clip, ctx, "", f"drop the {s} hand lower", f"translate {s}_hand down || rotate {s}_shoulder adduct|extend")
        add("raise_lower", clip, ctx, "", f"lift the {s} foot higher off the ground", f"translate {s}_foot up || rotate {s}_hip flex")
add("raise_lower", "CWALK", "a person walks forward", "", "hands up!", "translate left_hand up; translate right_hand up || rotate left_shoulder flex|abduct; rotate right_shoulder flex|abduct")
add("raise_lower", "BWALK", "a person walks", "", "can we get the right hand up by the face at the end", "translate right_hand up time=end || relative right_hand head above|in_front|towards|next_to time=end")
add("raise_lower", "CDANCE", "a person dances", "", "bring the left foot down a touch", "translate left_foot down amount=slightly")
add("raise_lower", "MWALK", "a man walks in a stylish way", "", "push the right hand way out in front", "translate right_hand forward amount=a_lot || rotate right_shoulder flex amount=a_lot")
add("raise_lower", "DINDIAN", "a person performs an indian dance", "", "lower both hands a bit", "translate left_hand down amount=slightly; translate right_hand down amount=slightly || rotate left_shoulder adduct|extend amount=slightly; rotate right_shoulder adduct|extend amount=slightly")
add("raise_lower", "BBOW", "a person bows", "", "keep the hands lower the whole time", "translate left_hand down time=entire; translate right_hand down time=entire")
add("raise_lower", "CWALK", "a person walks forward", "", "pull the left hand back behind the hip", "translate left_hand backward || relative left_hand left_hip behind || rotate left_shoulder extend")
add("raise_lower", "MJUMP", "a person jumps forward", "", "tuck the feet up higher", "translate left_foot up; translate right_foot up || rotate left_knee flex; rotate right_knee flex || rotate left_hip flex; rotate right_hip flex")
add("raise_lower", "DKICK", "a person kicks with the right leg", "", "lift the left heel up a bit at frame 40", "translate left_foot up amount=slightly time=frame:40")
add("raise_lower", "BWAVER", "a person waves the right hand", "", "raise the right hand way higher", "translate right_hand up amount=a_lot || rotate right_shoulder flex|abduct amount=a_lot")
add("raise_lower", "CWALK", "a person walks forward", "", "move the right foot out wider", "translate right_foot outward || rotate right_hip abduct")
add("raise_lower", "BWALK", "a person walks", "", "bring the hands in closer to the body", "translate left_hand inward; translate right_hand inward")

# --- kick -------------------------------------------------------------------------------------
kicks = [("kick higher", "up", ""), ("the kick needs more height", "up", ""), ("get that kick up higher", "up", ""),
         ("can the kick go higher?", "up", ""), ("kick way higher", "up", "a_lot"), ("kick a tiny bit lower", "down", "slightly"),
         ("lower the kick", "down", ""), ("extend the kick further out", "forward", ""), ("more reach on the kick", "forward", ""),
         ("kick wider", "outward", ""), ("bring the kick down a notch", "down", "slightly"), ("kick harder", "up|forward", ""),
         ("kick really high", "up", "a_lot"), ("snap the kick higher", "up", "")]
for instr, d, amt in kicks:
    for clip, ctx, s in [("DKICK", "a person does a side kick with the right leg", "right"), ("BKICK", "a fighter kicks with the right leg", "right"),
                         ("DKICK", "a person kicks with the left foot", "left")]:
        a = f" amount={amt}" if amt else ""
        add("kick", clip, ctx, "", instr, f"translate {s}_foot {d} time=when:{s}_foot:highest{a}")

# --- punch ------------------------------------------------------------------------------------
punches = [("punch further", "forward"), ("extend the punch", "forward"), ("throw the punch higher", "up"), ("punch lower, into the belly", "down"),
           ("more reach on the jab", "forward"), ("the strike should go higher", "up"), ("punch a bit further out", "forward"),
           ("aim the punch lower", "down"), ("punch way further", "forward")]
for instr, d in punches:
    for clip, ctx, s in [("CPUNCH", "a person punches with the right hand", "right"), ("BPUNCH", "a boxer throws a left punch", "left"),
                         ("DKICK", "a person punches with the left fist", "left")]:
        amt = " amount=slightly" if "a bit" in instr else (" amount=a_lot" if "way" in instr else "")
        add("punch", clip, ctx, "", instr, f"translate {s}_hand {d} time=when:{s}_hand:furthest_from_body{amt}")

# --- jump / hop -------------------------------------------------------------------------------
for clip, ctx in [("CJUMP", "a person jumps forward"), ("MJUMP", "a kid jumps forward on the playground"), ("MHOP", "a man hops in place")]:
    add("jump_hop", clip, ctx, "", "jump higher", "translate waist up time=when:waist:highest")
    add("jump_hop", clip, ctx, "", "more air on the jump", "translate waist up time=when:waist:highest")
    add("jump_hop", clip, ctx, "", "jump a lot higher", "translate waist up time=when:waist:highest amount=a_lot")
    add("jump_hop", clip, ctx, "", "make the jump a little lower", "translate waist down time=when:waist:highest amount=slightly")
for clip, ctx in [("CWALK", "a person walks forward"), ("BWALK", "a person walks"), ("MWALK", "a man walks in a stylish way"), ("DSALSA", "a person dances salsa")]:
    add("jump_hop", clip, ctx, "", "hop at the start", "translate waist up time=start")
    add("jump_hop", clip, ctx, "", "now leap", "translate waist up time=playhead")
    add("jump_hop", clip, ctx, "", "add a little hop at the end", "translate waist up time=end amount=slightly")
    add("jump_hop", clip, ctx, "", "jump in the middle", "translate waist up time=middle")
    add("jump_hop", clip, ctx, "", "do a big jump at frame 30", "translate waist up time=frame:30 amount=a_lot")
add("jump_hop", "BWALK", "a person walks", "", "spring up into the air right here", "translate waist up time=playhead")
add("jump_hop", "CWALK", "a person walks forward", "", "have him hop when the left foot leaves the ground", "translate waist up time=when:left_foot:leaves_ground")

# --- speed / timing ---------------------------------------------------------------------------
sp = [("speed it up", "fast", "entire"), ("make the whole thing slower", "slow", "entire"), ("slow down the kick", "slow", "when:right_foot:highest"),
      ("speed up the kick a lot", "fast", "when:right_foot:highest"), ("hold the pose at the top of the kick", "pause", "when:right_foot:highest"),
      ("freeze at the end", "pause", "end"), ("pause for a beat in the middle", "pause", "middle"), ("play it in slow motion", "slow", "entire"),
      ("faster at the start", "fast", "start"), ("slow the ending down", "slow", "end"), ("make it snappier", "fast", "*"),
      ("the wind-up before the kick should be slower", "slow", "before:right_foot:highest"), ("hold still right here", "pause", "playhead"),
      ("everything after the kick should be quicker", "fast", "after:right_foot:highest")]
for instr, spd, t in sp:
    for clip, ctx in [("DKICK", "a person kicks with the right leg"), ("BKICK", "a fighter kicks with the right leg")]:
        add("speed_timing", clip, ctx, "", instr, f"speed - {spd}" + ("" if t == "*" else f" time={t}"))
for clip, ctx in [("CWALK", "a person walks forward"), ("MWALK", "a man walks in a stylish way")]:
    add("speed_timing", clip, ctx, "", "walk faster", "speed - fast time=entire")
    add("speed_timing", clip, ctx, "", "slow the walk way down", "speed - slow time=entire amount=a_lot")

# --- bend / turn / rotate ---------------------------------------------------------------------
rot = [("bend the {s} knee more", "rotate {s}_knee flex"), ("straighten the {s} leg", "rotate {s}_knee extend"),
       ("bend the {s} elbow", "rotate {s}_elbow flex"), ("lock out the {s} arm", "rotate {s}_elbow extend"),
       ("straighten out the {s} elbow a little", "rotate {s}_elbow extend amount=slightly")]
for tmpl, exp in rot:
    for clip, ctx, s in [("CWALK", "a person walks forward", "left"), ("BWALK", "a person walks", "right"), ("DSALSA", "a person dances salsa", "left")]:
        add("bend_rotate", clip, ctx, "", tmpl.format(s=s), exp.format(s=s))
for clip, ctx in [("CWALK", "a person walks forward"), ("MWALK", "a man walks in a stylish way"), ("DINDIAN", "a person performs an indian dance"), ("BBOW", "a person bows")]:
    add("bend_rotate", clip, ctx, "", "lean forward", "rotate waist flex")
    add("bend_rotate", clip, ctx, "", "lean back a bit", "rotate waist extend amount=slightly")
    add("bend_rotate", clip, ctx, "", "look down at the floor", "rotate head flex")
    add("bend_rotate", clip, ctx, "", "chin up", "rotate head extend")
    add("bend_rotate", clip, ctx, "", "hunch over more", "rotate waist flex amount=a_lot")
    add("bend_rotate", clip, ctx, "", "bend both knees", "rotate left_knee flex; rotate right_knee flex")

# --- too / also / both ------------------------------------------------------------------------
add("too_both", "BWAVER", "a person waves the right hand", "", "wave with the other hand as well", "translate left_hand up || rotate left_shoulder flex|abduct")
add("too_both", "BWAVEL", "an old person waves the left hand", "", "wave with the other hand too", "translate right_hand up || rotate right_shoulder flex|abduct")
add("too_both", "BWAVER", "a person waves the right hand", "", "wave with both hands", "translate left_hand up || rotate left_shoulder flex|abduct || translate left_hand up; translate right_hand up || rotate left_shoulder flex|abduct; rotate right_shoulder flex|abduct")
add("too_both", "BRAISER", "a person raises the right hand", "", "raise the left hand too", "translate left_hand up || rotate left_shoulder flex|abduct")
add("too_both", "BRAISEL", "a person raises the left hand", "", "and the right one as well", "translate right_hand up || rotate right_shoulder flex|abduct")
add("too_both", "BRAISEL", "a person raises the left hand", "", "raise both arms", "translate left_hand up; translate right_hand up || rotate left_shoulder flex|abduct; rotate right_shoulder flex|abduct || translate right_hand up || rotate right_shoulder flex|abduct")
add("too_both", "CPUNCH", "a person punches with the right hand", "", "punch with the left hand too", "translate left_hand forward")
add("too_both", "BPUNCH", "a boxer throws a left punch", "", "throw the right one as well", "translate right_hand forward")
add("too_both", "CWALK", "a person walks forward", "raise your left hand", "the right hand too", "translate right_hand up")
add("too_both", "CWALK", "a person walks forward", "raise your left hand", "do the same with the right hand", "translate right_hand up")
add("too_both", "BWALK", "a person walks", "bend your left knee", "also the right knee", "rotate right_knee flex")
add("too_both", "BWALK", "a person walks", "bend your left elbow", "same for the other arm", "rotate right_elbow flex")
add("too_both", "MWALK", "a man walks in a stylish way", "lift your right foot", "the other foot too", "translate left_foot up")
add("too_both", "MWALK", "a man walks in a stylish way", "raise your right hand at the end", "both hands", "translate left_hand up time=end || translate left_hand up time=end; translate right_hand up time=end")
add("too_both", "DSALSA", "a person dances salsa", "spread your left arm out to the side", "the right arm as well", "rotate right_shoulder abduct")
add("too_both", "DKICK", "a person kicks with the right leg", "", "kick with both legs", "refuse")
add("too_both", "CJUMP", "a person jumps forward", "", "swing both arms up when you jump", "translate left_hand up time=when:waist:highest; translate right_hand up time=when:waist:highest || rotate left_shoulder flex time=when:waist:highest; rotate right_shoulder flex time=when:waist:highest")
add("too_both", "BWAVER", "a person waves the right hand", "", "catch with both hands", "relative left_hand right_hand contact|towards|next_to || relative right_hand left_hand contact|towards|next_to")
add("too_both", "CPUNCH", "a person punches with the right hand", "", "bring the other hand up as well", "translate left_hand up")
add("too_both", "BRAISER", "a person raises the right hand", "", "lift the other arm also", "translate left_hand up || rotate left_shoulder flex|abduct")
add("too_both", "CDANCE", "a person dances", "straighten your right knee", "and the left one", "rotate left_knee extend")
add("too_both", "DINDIAN", "a person performs an indian dance", "bend your right elbow more", "the left elbow too", "rotate left_elbow flex")
add("too_both", "BWAVEL", "an old person waves the left hand", "", "raise the other hand as well", "translate right_hand up || rotate right_shoulder flex|abduct")
add("too_both", "CWALK", "a person walks forward", "put your left hand on your hip", "other hand too", "relative right_hand right_hip contact || fix right_hand right_hip")
add("too_both", "BWALK", "a person walks", "lower your right hand", "do the left hand too", "translate left_hand down")
add("too_both", "DKICK", "a person kicks with the right leg", "kick higher", "now the other leg too", "translate left_foot up")

# --- pronoun / ellipsis follow-ups ------------------------------------------------------------
add("pronoun_ellipsis", "BRAISEL", "a person lifts the left arm", "", "lift it more", "rotate left_shoulder flex|abduct amount=a_lot || translate left_hand up amount=a_lot || rotate left_shoulder flex|abduct || translate left_hand up")
add("pronoun_ellipsis", "BRAISER", "a person lifts the right arm", "", "raise it higher", "rotate right_shoulder flex|abduct || translate right_hand up")
add("pronoun_ellipsis", "BWAVER", "a person waves the right hand", "", "lower it a bit", "translate right_hand down amount=slightly || rotate right_shoulder adduct|extend amount=slightly")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "raise your right hand", "and higher", "translate right_hand up")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "raise your right hand", "higher", "translate right_hand up")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "raise your right hand", "even higher", "translate right_hand up amount=a_lot")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "raise your right hand", "a bit more", "translate right_hand up amount=slightly|normal|a_lot")
add("pronoun_ellipsis", "BWALK", "a person walks", "lift your left foot", "more", "translate left_foot up")
add("pronoun_ellipsis", "BWALK", "a person walks", "lift your left foot", "now lower it", "translate left_foot down")
add("pronoun_ellipsis", "BWALK", "a person walks", "bend your right knee", "bend it more", "rotate right_knee flex")
add("pronoun_ellipsis", "BWALK", "a person walks", "bend your right knee", "now straighten it", "rotate right_knee extend")
add("pronoun_ellipsis", "DKICK", "a person kicks with the right leg", "kick higher", "higher", "translate right_foot up time=when:right_foot:highest")
add("pronoun_ellipsis", "DKICK", "a person kicks with the right leg", "kick higher", "and faster", "speed - fast")
add("pronoun_ellipsis", "DKICK", "a person kicks with the right leg", "kick higher", "even more", "translate right_foot up amount=a_lot")
add("pronoun_ellipsis", "BKICK", "a fighter kicks with the right leg", "kick higher", "too high, bring it down a bit", "translate right_foot down amount=slightly")
add("pronoun_ellipsis", "CPUNCH", "a person punches with the right hand", "punch further", "further", "translate right_hand forward")
add("pronoun_ellipsis", "CPUNCH", "a person punches with the right hand", "punch further", "and higher", "translate right_hand up")
add("pronoun_ellipsis", "CJUMP", "a person jumps forward", "jump higher", "higher still", "translate waist up time=when:waist:highest")
add("pronoun_ellipsis", "CJUMP", "a person jumps forward", "jump higher", "again", "translate waist up time=when:waist:highest")
add("pronoun_ellipsis", "MWALK", "a man walks in a stylish way", "lean forward", "more", "rotate waist flex")
add("pronoun_ellipsis", "MWALK", "a man walks in a stylish way", "lean forward", "less, lean back a little", "rotate waist extend amount=slightly")
add("pronoun_ellipsis", "BWAVEL", "an old person waves the left hand", "", "make it go higher", "translate left_hand up || rotate left_shoulder flex|abduct")
add("pronoun_ellipsis", "DSALSA", "a person dances salsa with the right arm raised", "", "drop it lower", "translate right_hand down || rotate right_shoulder adduct|extend")
add("pronoun_ellipsis", "DINDIAN", "a person dances with the left leg lifted", "", "lift it higher", "translate left_foot up || rotate left_hip flex")
add("pronoun_ellipsis", "MHOP", "a man hops in place", "", "make it higher", "translate waist up")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "raise your left hand at the end", "no, the other hand", "translate right_hand up time=end")
add("pronoun_ellipsis", "CWALK", "a person walks forward", "bend your left knee", "undo that", "restore")
add("pronoun_ellipsis", "BWALK", "a person walks", "move your right hand forward", "and up", "translate right_hand up")
add("pronoun_ellipsis", "BWALK", "a person walks", "move your right hand forward", "a lot more", "translate right_hand forward amount=a_lot")
add("pronoun_ellipsis", "BRAISEL", "a person lifts the left arm", "", "keep it there", "fix left_hand in_place")

# --- timing clauses ---------------------------------------------------------------------------
tc = [
    ("CWALK", "a person walks forward", "raise your left hand when the right foot is highest", "translate left_hand up time=when:right_foot:highest"),
    ("CWALK", "a person walks forward", "lean forward when the left foot is lowest", "rotate waist flex time=when:left_foot:lowest"),
    ("CWALK", "a person walks forward", "as soon as the right foot touches the ground, bend the right knee", "rotate right_knee flex time=when:right_foot:touches_ground"),
    ("CWALK", "a person walks forward", "as soon as the left foot leaves the ground, lift it higher", "translate left_foot up time=when:left_foot:leaves_ground|after:left_foot:leaves_ground"),
    ("BWALK", "a person walks", "when the right hand is furthest out, push it further", "translate right_hand forward|outward time=when:right_hand:furthest_from_body"),
    ("BWALK", "a person walks", "lower your head when the left hand is closest to the body", "rotate head flex time=when:left_hand:closest_to_body"),
    ("DKICK", "a person kicks with the right leg", "raise both arms out to the side when the kick is highest", "rotate left_shoulder abduct time=when:right_foot:highest; rotate right_shoulder abduct time=when:right_foot:highest"),
    ("DKICK", "a person kicks with the right leg", "while kicking, lean back", "rotate waist extend time=when:right_foot:highest"),
    ("DKICK", "a person kicks with the right leg", "lean back while you kick", "rotate waist extend time=when:right_foot:highest"),
    ("DKICK", "a person kicks with the right leg", "as soon as you kick, put your hands up by your face", "relative left_hand head in_front|above|towards|next_to; relative right_hand head in_front|above|towards|next_to"),
    ("BKICK", "a fighter kicks with the right leg", "look down when the right foot is highest", "rotate head flex time=when:right_foot:highest"),
    ("BKICK", "a fighter kicks with the right leg", "when the kicking foot is at its lowest, bend the knee", "rotate right_knee flex time=when:right_foot:lowest"),
    ("CJUMP", "a person jumps forward", "spread the arms while you are in the air", "rotate left_shoulder abduct time=when:waist:highest; rotate right_shoulder abduct time=when:waist:highest"),
    ("CJUMP", "a person jumps forward", "when the hips are highest, tuck the knees", "rotate left_knee flex time=when:waist:highest; rotate right_knee flex time=when:waist:highest || rotate left_hip flex time=when:waist:highest; rotate right_hip flex time=when:waist:highest"),
    ("CJUMP", "a person jumps forward", "bend the knees more when the waist is lowest", "rotate left_knee flex time=when:waist:lowest; rotate right_knee flex time=when:waist:lowest"),
    ("CJUMP", "a person jumps forward", "as soon as you land, lean forward", "rotate waist flex time=when:left_foot:touches_ground|when:right_foot:touches_ground|after:left_foot:touches_ground|after:right_foot:touches_ground"),
    ("MJUMP", "a kid jumps forward on the playground", "at the top of the jump, raise your hands", "translate left_hand up time=when:waist:highest; translate right_hand up time=when:waist:highest"),
    ("MJUMP", "a kid jumps forward on the playground", "when the left foot is highest, lift the right foot too", "translate right_foot up time=when:left_foot:highest"),
    ("MHOP", "a man hops in place", "when the waist is highest, point the left toe down", "translate left_foot down time=when:waist:highest"),
    ("MWALK", "a man walks in a stylish way", "when the right foot is furthest from the body, straighten the right knee", "rotate right_knee extend time=when:right_foot:furthest_from_body"),
    ("MWALK", "a man walks in a stylish way", "once the left foot hits the ground, lean back a little", "rotate waist extend amount=slightly time=when:left_foot:touches_ground|after:left_foot:touches_ground"),
    ("BPUNCH", "a boxer throws a left punch", "when the punch is furthest out, drop the head", "rotate head flex time=when:left_hand:furthest_from_body"),
    ("BPUNCH", "a boxer throws a left punch", "while punching, keep the right hand by the face", "relative right_hand head in_front|next_to|towards|contact time=when:left_hand:furthest_from_body || fix right_hand head"),
    ("CPUNCH", "a person punches with the right hand", "lean into it while you punch", "rotate waist flex time=when:right_hand:furthest_from_body"),
    ("CPUNCH", "a person punches with the right hand", "when the right hand is highest, bend the left knee", "rotate left_knee flex time=when:right_hand:highest"),
    ("BWAVER", "a person waves the right hand", "when the right hand is highest, tilt the head back", "rotate head extend time=when:right_hand:highest"),
    ("BWAVER", "a person waves the right hand", "while waving, lean to the side", "refuse"),
    ("BRAISEL", "a person raises the left hand", "as soon as the left hand is highest, freeze", "speed - pause time=when:left_hand:highest"),
    ("BRAISER", "a person raises the right hand", "slow down when the right hand is highest", "speed - slow time=when:right_hand:highest"),
    ("DSALSA", "a person dances salsa", "when the left foot is lowest, bend the left knee", "rotate left_knee flex time=when:left_foot:lowest"),
    ("DSALSA", "a person dances salsa", "when the right hand is furthest from the body, straighten the right elbow", "rotate right_elbow extend time=when:right_hand:furthest_from_body"),
    ("DINDIAN", "a person performs an indian dance", "when the left hand is highest, look up", "rotate head extend time=when:left_hand:highest"),
    ("DINDIAN", "a person performs an indian dance", "when the right foot is highest, raise the right hand", "translate right_hand up time=when:right_foot:highest"),
    ("CDANCE", "a person dances", "when the right foot is highest, spread your arms out", "rotate left_shoulder abduct time=when:right_foot:highest; rotate right_shoulder abduct time=when:right_foot:highest"),
    ("CDANCE", "a person dances", "as soon as the left foot touches the ground, freeze", "speed - pause time=when:left_foot:touches_ground"),
    ("BBOW", "a person bows", "when the head is lowest, hold for a moment", "speed - pause time=when:head:lowest|when:waist:lowest"),
    ("CWALK", "a person walks forward", "speed up when the left foot is highest", "speed - fast time=when:left_foot:highest"),
    ("BWALK", "a person walks", "right after the left foot touches down, lean forward", "rotate waist flex time=after:left_foot:touches_ground|when:left_foot:touches_ground"),
    ("BWALK", "a person walks", "just before the right foot leaves the ground, bend the right knee", "rotate right_knee flex time=before:right_foot:leaves_ground"),
    ("MWALK", "a man walks in a stylish way", "when the left hand is lowest, push it back", "translate left_hand backward time=when:left_hand:lowest"),
]
for clip, ctx, instr, exp in tc:
    add("timing_clause", clip, ctx, "", instr, exp)

# --- side from motion (the context names no side) --------------------------------------------
sm = [
    ("BKICK", "a person kicks", "kick higher", "translate right_foot up time=when:right_foot:highest"),
    ("BKICK", "a fighter does a kick", "raise the leg higher", "translate right_foot up || rotate right_hip flex"),
    ("BKICK", "a person kicks", "bend the knee more at the top of the kick", "rotate right_knee flex time=when:right_foot:highest"),
    ("BKICK", "a person kicks", "straighten the kicking leg", "rotate right_knee extend"),
    ("BKICK", "a person kicks", "the leg should go higher", "translate right_foot up || rotate right_hip flex"),
    ("BKICK", "a person kicks", "lift the foot more", "translate right_foot up"),
    ("BRAISEL", "a person raises a hand", "raise the arm higher", "translate left_hand up || rotate left_shoulder flex|abduct"),
    ("BRAISEL", "a person raises a hand", "lift the hand a lot higher", "translate left_hand up amount=a_lot || rotate left_shoulder flex|abduct amount=a_lot"),
    ("BRAISEL", "a person raises a hand", "bend the elbow of the raised arm", "rotate left_elbow flex"),
    ("BRAISEL", "a person raises a hand", "the hand should end lower", "translate left_hand down"),
    ("BRAISER", "someone puts a hand up", "raise the hand higher", "translate right_hand up || rotate right_shoulder flex|abduct"),
    ("BRAISER", "someone puts a hand up", "straighten the arm", "rotate right_elbow extend"),
    ("BRAISER", "someone puts a hand up", "the arm should go up further", "translate right_hand up || rotate right_shoulder flex|abduct"),
    ("BRAISER", "someone puts a hand up", "lower the hand a bit", "translate right_hand down amount=slightly || rotate right_shoulder adduct|extend amount=slightly"),
    ("BWAVER", "a person waves", "wave higher", "translate right_hand up || rotate right_shoulder flex|abduct"),
    ("BWAVER", "a person waves", "bring the waving hand down a bit", "translate right_hand down amount=slightly"),
    ("BWAVER", "a person waves", "raise the hand higher", "translate right_hand up || rotate right_shoulder flex|abduct"),
    ("BWAVEL", "an old person waves", "wave higher", "translate left_hand up || rotate left_shoulder flex|abduct"),
    ("BWAVEL", "an old person waves", "lift the arm more", "translate left_hand up || rotate left_shoulder flex|abduct"),
    ("BWAVEL", "an old person waves", "straighten the elbow", "rotate left_elbow extend"),
    ("BPUNCH", "a boxer punches", "punch further", "translate left_hand forward time=when:left_hand:furthest_from_body"),
    ("BPUNCH", "a boxer punches", "the punch should go higher", "translate left_hand up time=when:left_hand:furthest_from_body"),
    ("BPUNCH", "a boxer punches", "lock out the punching arm", "rotate left_elbow extend"),
    ("CPUNCH", "a person throws punches", "punch further", "translate right_hand forward time=when:right_hand:furthest_from_body"),
    ("CPUNCH", "a person throws punches", "extend the arm more on the punch", "translate right_hand forward time=when:right_hand:furthest_from_body || rotate right_elbow extend"),
    ("CPUNCH", "a person throws punches", "aim the punch higher", "translate right_hand up time=when:right_hand:furthest_from_body"),
    ("BKICK", "", "kick higher", "translate right_foot up time=when:right_foot:highest"),
    ("BPUNCH", "", "punch further", "translate left_hand forward time=when:left_hand:furthest_from_body"),
    ("BRAISEL", "", "raise the hand higher", "translate left_hand up || rotate left_shoulder flex|abduct"),
    ("BWAVER", "", "wave higher", "translate right_hand up || rotate right_shoulder flex|abduct"),
]
for clip, ctx, instr, exp in sm:
    add("side_from_motion", clip, ctx, "", instr, exp)

# --- anatomical direction words ---------------------------------------------------------------
ad = [("raise your {s} arm forward", "rotate {s}_shoulder flex"), ("raise the {s} arm out to the side", "rotate {s}_shoulder abduct"),
      ("lift the {s} arm up in front", "rotate {s}_shoulder flex"), ("bring the {s} arm across the body", "rotate {s}_shoulder adduct"),
      ("swing the {s} arm back behind you", "rotate {s}_shoulder extend"), ("lift the {s} leg out to the side", "rotate {s}_hip abduct"),
      ("raise the {s} leg forward", "rotate {s}_hip flex"), ("swing the {s} leg back", "rotate {s}_hip extend"),
      ("bring the {s} knee up to the chest", "rotate {s}_hip flex || rotate {s}_hip flex; rotate {s}_knee flex"),
      ("open the {s} arm out sideways a lot", "rotate {s}_shoulder abduct amount=a_lot"), ("reach the {s} arm straight up in front", "rotate {s}_shoulder flex"),
      ("cross the {s} leg over", "rotate {s}_hip adduct")]
for i, (tmpl, exp) in enumerate(ad):
    for clip, ctx, s in [("CWALK", "a person walks forward", "left"), ("BWALK", "a person walks", "right"), ("MWALK", "a man walks in a stylish way", "left" if i % 2 else "right")]:
        add("anatomical_direction", clip, ctx, "", tmpl.format(s=s), exp.format(s=s))
add("anatomical_direction", "DSALSA", "a person dances salsa", "", "arms out to the sides", "rotate left_shoulder abduct; rotate right_shoulder abduct")
add("anatomical_direction", "DINDIAN", "a person performs an indian dance", "", "arms forward at the start", "rotate left_shoulder flex time=start; rotate right_shoulder flex time=start")

# --- refusals / out of scope ------------------------------------------------------------------
ref = ["make it more dramatic", "do a backflip", "spin around", "turn around to face the camera", "make him look angry", "add a sword swing",
       "walk in a circle", "moonwalk instead", "twist the torso to the left", "turn the head to the right", "make the character taller",
       "export this as fbx", "make it look more natural", "give it more personality", "add a cartwheel", "fix the foot sliding",
       "make it feel heavier", "change the style to zombie", "the character should be female", "what does this clip do?", "loop it",
       "rotate the whole character 90 degrees", "add a second character", "make the fingers curl into a fist"]
clips_cycle = ["CWALK", "BWALK", "MWALK", "DSALSA", "DKICK", "CJUMP"]
for i, instr in enumerate(ref):
    c = clips_cycle[i % len(clips_cycle)]
    add("refuse", c, "", "", instr, "refuse")
add("refuse", "BKICK", "a person kicks", "", "kick with the left leg instead", "refuse")
add("refuse", "CWALK", "a person walks forward", "", "walk backwards", "refuse")

# --- repeated-event scope ---------------------------------------------------------------------
# Relabelled when the engine got occurrence= (docs/MEO_LANGUAGE.md, "Repeated moments"): occ=2 is
# "the second", occ=all "every"; "the last" stays a refusal (occurrences count from the first).
FT = "time=when:left_foot:touches_ground|when:right_foot:touches_ground"
rep = [("DKICK", "a person does two kicks with the right leg", "the second kick higher", "translate right_foot up time=when:right_foot:highest occ=2"),
       ("DKICK", "a person kicks several times with the right leg", "make every kick higher", "translate right_foot up time=when:right_foot:highest occ=all"),
       ("DKICK", "a person kicks several times with the right leg", "only the first kick should be higher", "translate right_foot up time=when:right_foot:highest occ=1"),
       ("DKICK", "a person kicks several times with the right leg", "the last kick lower", "refuse"),
       ("CWALK", "a person walks forward", "every step should be longer", "translate left_foot|right_foot forward " + FT + " occ=all || translate left_foot forward occ=all; translate right_foot forward occ=all"),
       ("CWALK", "a person walks forward", "lift the foot higher on the third step", "translate left_foot|right_foot up " + FT + " occ=3"),
       ("MHOP", "a man hops several times", "make each hop higher", "translate waist up time=when:waist:highest occ=all"),
       ("MHOP", "a man hops several times", "the first hop higher", "translate waist up time=when:waist:highest occ=1"),
       ("CPUNCH", "a person punches with the right hand several times", "the second punch further", "translate right_hand forward time=when:right_hand:furthest_from_body occ=2"),
       ("CPUNCH", "a person punches with the right hand several times", "all the punches should go higher", "translate right_hand up time=when:right_hand:furthest_from_body occ=all"),
       ("BKICK", "a fighter kicks twice with the right leg", "the first kick should be lower", "translate right_foot down time=when:right_foot:highest occ=1"),
       ("BPUNCH", "a boxer throws left punches", "make the last punch go further", "refuse"),
       ("MJUMP", "a kid does several forward jumps", "the second jump higher", "translate waist up time=when:waist:highest occ=2"),
       ("MJUMP", "a kid does several forward jumps", "every jump higher", "translate waist up time=when:waist:highest occ=all"),
       ("BWAVER", "a person waves the right hand back and forth", "the second wave higher", "translate right_hand up time=when:right_hand:highest occ=2")]
for clip, ctx, instr, exp in rep:
    add("repeated_event", clip, ctx, "", instr, exp)

# --- compound "after X, do Y" -----------------------------------------------------------------
cp = [("DKICK", "a person kicks with the right leg", "after the kick, put your hands up to guard your face", "relative left_hand head in_front|above|towards|next_to time=after:right_foot:highest; relative right_hand head in_front|above|towards|next_to time=after:right_foot:highest"),
      ("DKICK", "a person kicks with the right leg", "after kicking, crouch down", "translate waist down time=after:right_foot:highest"),
      ("DKICK", "a person kicks with the right leg", "before the kick, lean back", "rotate waist extend time=before:right_foot:highest"),
      ("DKICK", "a person kicks with the right leg", "kick higher and lean back", "translate right_foot up time=when:right_foot:highest; rotate waist extend"),
      ("BKICK", "a fighter kicks with the right leg", "after the kick, finish in a squat", "translate waist down time=after:right_foot:highest|end"),
      ("BKICK", "a fighter kicks with the right leg", "kick higher, then slow down at the end", "translate right_foot up time=when:right_foot:highest; speed - slow time=end"),
      ("CJUMP", "a person jumps forward", "after landing, squat down", "translate waist down time=after:left_foot:touches_ground|after:right_foot:touches_ground|after:waist:highest"),
      ("CJUMP", "a person jumps forward", "before the jump, crouch lower", "translate waist down time=before:waist:highest"),
      ("CJUMP", "a person jumps forward", "jump higher and spread your arms", "translate waist up time=when:waist:highest; rotate left_shoulder abduct; rotate right_shoulder abduct"),
      ("CPUNCH", "a person punches with the right hand", "after the punch, drop the hand", "translate right_hand down time=after:right_hand:furthest_from_body"),
      ("CPUNCH", "a person punches with the right hand", "punch further and lean forward", "translate right_hand forward time=when:right_hand:furthest_from_body; rotate waist flex"),
      ("BPUNCH", "a boxer throws a left punch", "before the punch, pull the left hand back", "translate left_hand backward time=before:left_hand:furthest_from_body"),
      ("BPUNCH", "a boxer throws a left punch", "after punching, look down", "rotate head flex time=after:left_hand:furthest_from_body"),
      ("CWALK", "a person walks forward", "raise the left hand at the start and lower it at the end", "translate left_hand up time=start; translate left_hand down time=end"),
      ("CWALK", "a person walks forward", "lean forward and bend the knees", "rotate waist flex; rotate left_knee flex; rotate right_knee flex"),
      ("BWALK", "a person walks", "after the left foot touches the ground, raise the right hand", "translate right_hand up time=after:left_foot:touches_ground"),
      ("BWALK", "a person walks", "hop at the start, then walk slower", "translate waist up time=start; speed - slow"),
      ("MWALK", "a man walks in a stylish way", "jump at the end and raise both hands", "translate waist up time=end; translate left_hand up time=end; translate right_hand up time=end"),
      ("MWALK", "a man walks in a stylish way", "after the right foot leaves the ground, lean back", "rotate waist extend time=after:right_foot:leaves_ground"),
      ("MHOP", "a man hops in place", "after the hop, bend your knees", "rotate left_knee flex time=after:waist:highest; rotate right_knee flex time=after:waist:highest"),
      ("MJUMP", "a kid jumps forward on the playground", "before jumping, swing the arms back", "rotate left_shoulder extend time=before:waist:highest; rotate right_shoulder extend time=before:waist:highest"),
      ("DSALSA", "a person dances salsa", "raise the right hand and lower the left", "translate right_hand up; translate left_hand down"),
      ("DINDIAN", "a person performs an indian dance", "look up and lean back at the end", "rotate head extend time=end; rotate waist extend time=end"),
      ("CDANCE", "a person dances", "bend the left knee, then freeze at the end", "rotate left_knee flex; speed - pause time=end"),
      ("BRAISER", "a person raises the right hand", "after raising the hand, hold it there", "fix right_hand in_place time=after:right_hand:highest || speed - pause time=after:right_hand:highest|when:right_hand:highest")]
for clip, ctx, instr, exp in cp:
    add("compound", clip, ctx, "", instr, exp)

# --- contact / posture ------------------------------------------------------------------------
ct = [("CWALK", "a person walks forward", "hands on hips the whole time", "fix left_hand left_hip; fix right_hand right_hip || relative left_hand left_hip contact; relative right_hand right_hip contact"),
      ("BWALK", "a person walks", "clap the hands at the end", "relative left_hand right_hand contact time=end || relative right_hand left_hand contact time=end"),
      ("MWALK", "a man walks in a stylish way", "put the right hand on the head", "relative right_hand head contact"),
      ("DKICK", "a person kicks with the right leg", "keep the left foot planted", "fix left_foot ground"),
      ("CJUMP", "a person jumps forward", "touch the left knee with the left hand at the end", "relative left_hand left_knee contact time=end"),
      ("DSALSA", "a person dances salsa", "keep the right hand in front of the chest", "relative right_hand chest in_front"),
      ("BBOW", "a person bows", "keep the hands behind the back", "relative left_hand waist|chest behind; relative right_hand waist|chest behind"),
      ("CDANCE", "a person dances", "hold the left hand still", "fix left_hand in_place"),
      ("DINDIAN", "a person performs an indian dance", "bring the hands together in front of the chest", "relative left_hand right_hand contact || relative right_hand left_hand contact || relative left_hand chest in_front; relative right_hand chest in_front"),
      ("BPUNCH", "a boxer throws a left punch", "keep the right hand up by the chin", "relative right_hand head next_to|in_front|towards|contact|above || fix right_hand head"),
      ("MHOP", "a man hops in place", "put the left hand on the right shoulder", "relative left_hand right_shoulder contact"),
      ("CWALK", "a person walks forward", "keep the right foot on the ground at the start", "fix right_foot ground time=start")]
for clip, ctx, instr, exp in ct:
    add("contact_posture", clip, ctx, "", instr, exp)


def main():
    out = os.path.dirname(os.path.abspath(__file__))
    rows = []
    count = {}
    for cat, clip, ctx, hist, instr, exp in R:
        count[cat] = count.get(cat, 0) + 1
        rid = f"{cat}-{count[cat]:03d}"
        for f in (ctx, hist, instr, exp):
            assert "\t" not in f and "\n" not in f
        rows.append((rid, cat, CLIPS[clip], ctx, hist, instr, exp))
    # holdout: per category, the 40% of ids with the smallest sha1
    hold = set()
    for cat in count:
        ids = sorted((hashlib.sha1(r[0].encode()).hexdigest(), r[0]) for r in rows if r[1] == cat)
        for _, rid in ids[: round(0.4 * len(ids))]:
            hold.add(rid)
    head = "id\tcategory\tclip\tcontext\thistory\tinstruction\texpected\n"
    with open(os.path.join(out, "paraphrases.tsv"), "w") as f:
        f.write(head)
        for r in rows:
            if r[0] not in hold: f.write("\t".join(r) + "\n")
    with open(os.path.join(out, "paraphrases_holdout.tsv"), "w") as f:
        f.write(head)
        for r in rows:
            if r[0] in hold: f.write("\t".join(r) + "\n")
    print(len(rows), "rows,", len(hold), "holdout;", dict(sorted(count.items())), file=sys.stderr)


main()
