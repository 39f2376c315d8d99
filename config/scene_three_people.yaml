# Three people in the rig: one walks two laps of a 1 m circle round the centre (20 s), one
# holds random poses at the centre inside that circle (hidden by the walker from each sensor in
# turn), and a third comes in at t = 6 s, turns on the spot 1.6 m from the centre in front of
# xtion2 (hiding part of the rig from it) and leaves at t = 16 s. Keys: see
# config/scene_two_people_crossing.yaml.
name: three_people
people:
  - motion: builtin:walk_circle  # counter-clockwise from (1, 0)
    duration: 20.0
  - motion: builtin:random_poses
    duration: 20.0
  - motion: builtin:turn_in_place
    duration: 10.0
    x: -0.9
    y: 1.35
    heading: 180
    start: 6.0
