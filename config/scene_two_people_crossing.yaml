# Two people walk past each other through the middle of the rig (config/rig_3_xtion.yaml's
# sensors at 2.5 m round the origin): one along +y at x = 0.3 m, the other along -y at
# x = -0.3 m, 0.6 m apart (shoulders about 0.2 m apart) as they pass at t = 3.25 s. Seen from
# xtion1 (+x) the second is behind the first as they pass; xtion2 and xtion3 see each of them
# hide the other at other moments. Both are there from the start (tracked at first sight).
# Keys of each person (sim/scene.h): motion (builtin:NAME or FILE.bvh, required), duration
# (s; longer makes a built-in motion so long, shorter is its beginning; default its own), offset (s into the motion at the start), x, y
# (m, where the motion's origin goes), heading (degrees about z, counter-clockwise), start, stop
# (s of scene time; default: from 0 until the motion ends). At most 6 people.
name: two_people_crossing
people:
  - motion: builtin:walk_line   # 3 m straight ahead in 6.5 s, from (0.3, -1.5) to (0.3, 1.5)
    x: 0.3
    heading: 90
  - motion: builtin:walk_line   # from (-0.3, 1.5) to (-0.3, -1.5)
    x: -0.3
    heading: -90
