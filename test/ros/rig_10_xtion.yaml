# Ten Xtions on a circle of 2.5 m (test of more than nine sensors: message_filters'
# synchronizers stop at nine inputs). Keys as in config/rig_3_xtion.yaml.
world_frame: world
sensors:
  - name: xtion1
    position: [2.500, 0.000, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion2
    position: [2.023, 1.469, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion3
    position: [0.773, 2.378, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion4
    position: [-0.773, 2.378, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion5
    position: [-2.023, 1.469, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion6
    position: [-2.500, 0.000, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion7
    position: [-2.023, -1.469, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion8
    position: [-0.773, -2.378, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion9
    position: [0.773, -2.378, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
  - name: xtion10
    position: [2.023, -1.469, 1.3]
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [160, 120]
