# A subject squats at the centre of the rig facing xtion1 (+x) for 30 s; at t = 4 s an
# experimenter enters from +y (between xtion1 and xtion2), walks 1.5 m in to stand 0.45 m to
# the subject's left (torsos closer than the error model's merge_distance, 0.5 m, part of the
# time), stands there 5 s (t = 9-14 s), turns round and walks back out, gone at t = 25.5 s. The
# experimenter is new to the sensors: tracked only after the detection delay. Keys: see
# config/scene_two_people_crossing.yaml.
name: experimenter_walks_in
people:
  - motion: builtin:squats      # the subject: a squat every ~3 s
    duration: 30.0
  - motion: builtin:visit       # in from (0, 1.95) to (0, 0.45), 5 s there, back out
    start: 4.0
    x: 0.0
    y: 0.45
    heading: -90
