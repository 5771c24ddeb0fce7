# Pieces of the scorer prompt (judge.txt), chosen by wording and prompting ablation.
# Calibration points are the method's (Li, Yu, She et al. 2024): detect 100 / 0 / 50,
# place 100 / 0 / 50; the words are ours.
calibration:
  detect: |-
    Rate from 0 to 100 how well the object's current place fits the task.
    100 means the object is perfectly placed and can stay.
    0 means its place contradicts the task and the object must move.
    50 means it is hard to judge.
  place: |-
    Rate from 0 to 100 how suitable the place is for the object.
    100 means it is the best place for this object in the whole house.
    0 means the place is unsuitable for it.
    50 means it is a good place only under special conditions.
  activity: |-
    Rate from 0 to 100 how relevant the object is to the activity.
    100 means the activity cannot be done without it.
    0 means it has nothing to do with the activity.
    50 means it may help, depending on how the activity is done.
uncalibrated:
  detect: Rate from 0 to 100 how well the object's current place fits the task.
  place: Rate from 0 to 100 how suitable the place is for the object.
  activity: Rate from 0 to 100 how relevant the object is to the activity.
subject:
  detect: "Object: {subject_name}. {subject_text}"
  place: "Object: {subject_name}. {subject_text}"
  activity: "Activity: {subject_name}."
place:
  detect: "Its current place: the {place_name} in the {room}. {place_text}"
  place: "Place: the {place_name} in the {room}. {place_text}"
  activity: "Object: the {place_name} in the {room}. {place_text}"
answer:
  # Ends with "Score:" so that even a small model starts its reply with the number.
  generate: |-
    Answer with the score, then one short sentence on why.
    Score:
  likelihood: |-
    Answer with one digit only: the score on a scale from 0 to 9, where 0 stands for 0, 9 stands for 100 and 4 or 5 for about 50.
# Worked examples for the example ablations. fixed-example always uses the first one of the
# wording; random-example draws one (seeded by the subject); self-example builds one from the
# scene itself (the subject with its best-known other place, see aeg/scoring.py).
examples:
  detect:
    - {subject: "toothbrush", place: "sink in the bathroom", score: 95, why: "toothbrushes are kept by the bathroom sink"}
    - {subject: "frying pan", place: "bed in the bedroom", score: 0, why: "cookware does not belong on a bed"}
    - {subject: "book", place: "sofa in the living room", score: 50, why: "a book read on the sofa may stay there for a while"}
  place:
    - {subject: "dinner plate", place: "kitchen cabinet in the kitchen", score: 100, why: "plates are stored in kitchen cabinets"}
    - {subject: "pillow", place: "stove in the kitchen", score: 0, why: "a pillow on a stove is unsuitable and unsafe"}
    - {subject: "laptop", place: "bed in the bedroom", score: 50, why: "a laptop may sit on a bed only while in use"}
  activity:
    - {subject: "make coffee", place: "coffee maker in the kitchen", score: 100, why: "it brews the coffee"}
    - {subject: "make coffee", place: "bathtub in the bathroom", score: 0, why: "it plays no part in making coffee"}
    - {subject: "read a book", place: "floor lamp in the living room", score: 50, why: "light helps but is not needed by day"}
example_format: |-
  Example: {subject} on the {place} -> Score: {score}. Analysis: {why}.
# The compact scorer (judge_compact.txt, prompting "compact", likelihood mode only): one line
# for the subject and one for the place, categories and rooms only, so the same question in
# another scene (other ids, other descriptions) is the same prompt and hits the reply cache.
compact:
  answer: "Answer with one digit, 0 to 9 (0 stands for 0, 9 for 100, 4 or 5 for 50)."
  subject:
    detect: "Object: {subject_name}."
    place: "Object: {subject_name}."
    activity: "Activity: {subject_name}."
  place:
    detect: "Its current place: the {place_name} in the {room}."
    place: "Place: the {place_name} in the {room}."
    activity: "Object: the {place_name} in the {room}."
  # a room as a whole (hierarchical retrieval scores rooms before their receptacles)
  room:
    detect: "Its current place: somewhere in the {room}."
    place: "Place: somewhere in the {room}."
