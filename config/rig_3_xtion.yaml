# Three ASUS Xtions around the subject, as in Masse et al. (RFIA 2014): one frontal (the
# subject starts facing +x), two to the sides and behind, 2.5 m from the centre of the scene.
# Keys per sensor:
#   name        topics <name>/skeletons, <name>/user_mask, <name>/camera_info; TF frame
#               <name>_depth_optical_frame
#   position    [x, y, z] m in the world frame (z up, floor at 0)
#   look_at     [x, y, z] m, a world point on the optical axis (image up is world +z)
#   orientation [x, y, z, w] instead of look_at: the optical frame's quaternion in the world
#               (any roll; calibrate_rig writes it). Exactly one of look_at and orientation.
#   intrinsics  fx, fy, cx, cy (pixels) at the native width x height (Xtion depth: 640x480,
#               58 x 45 degrees, fx = fy = 570.3)
#   resolution  [w, h] published resolution; intrinsics are scaled to it (320x240 default,
#               160x120 as the paper renders)
#   range       [min, max] m of valid depth (Xtion: 0.8 to 3.5)
#   rate        Hz (Xtion: 30)
#   masks       true (default): it publishes user_mask and camera_info; false: skeletons
#               only, as a Kinect under its own tracker (simulate_rig --no-masks does the same)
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
    position: [-1.607, 1.915, 1.3]   # 130 degrees round from xtion1
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
  - name: xtion3
    position: [-1.607, -1.915, 1.3]  # -130 degrees
    look_at: [0.0, 0.0, 0.9]
    intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, width: 640, height: 480}
    resolution: [320, 240]
    range: [0.8, 3.5]
    rate: 30.0
