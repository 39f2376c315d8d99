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
    position: [-1.25, 2.165, 1.3]
    orientation: [0.0, 0.0, 0.0, 1.0]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    masks: false
