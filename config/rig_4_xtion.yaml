# Four ASUS Xtions on a square, 2.5 m from the centre: front, left, back, right of a subject
# facing +x. Keys as in rig_3_xtion.yaml.
world_frame: world
sensors:
  - name: xtion1
    position: [2.5, 0.0, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
  - name: xtion2
    position: [0.0, 2.5, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
  - name: xtion3
    position: [-2.5, 0.0, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
  - name: xtion4
    position: [0.0, -2.5, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
