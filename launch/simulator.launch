<launch>
  <!-- The simulated multi-Xtion rig, live: per-sensor skeletons, user masks, camera_info, the
       sensors' static TF and mocap/skeletons, as a real rig of driver nodelets would give.
       Every name is relative: include it in a <group ns="..."> (with a frame_prefix) to run
       several rigs side by side. -->
  <arg name="rig" default="$(find skeleton_fusion)/config/rig_3_xtion.yaml"
       doc="rig file: the sensors, their poses and intrinsics"/>
  <arg name="errors" default="default"
       doc="NiTE error model of the simulated sensors: a profile (default, literature, harsh: config/nite_error_model_NAME.yaml) or a .yaml file"/>
  <arg name="motion" default="builtin:demo"
       doc="builtin:NAME (walk_circle, turn_in_place, squats, arms, bend_to_floor, random_poses, demo, walk_line, visit) or a BVH file"/>
  <arg name="scene" default=""
       doc="several people instead of motion: a scene file, or NAME for config/scene_NAME.yaml (two_people_crossing, experimenter_walks_in, three_people); empty: motion"/>
  <arg name="seed" default="1" doc="random seed of the sensors' errors"/>
  <arg name="rate" default="0" doc="rate of every sensor in Hz; 0 keeps the rig file's (30), 20 is the paper's"/>
  <arg name="phase_spread" default="0.01" doc="s, 0 to 1: each sensor's capture phase is uniform in [0, this); free-running sensors have any phase of the frame period (0.0333 at 30 Hz)"/>
  <arg name="depth" default="false" doc="also publish each sensor's depth/image_raw (16UC1, mm) and depth/camera_info"/>
  <arg name="sensors_without_masks" default="[]"
       doc="sensors that publish skeletons only (no user_mask, no camera_info), as a Kinect under its own tracker: a YAML list of names, or [all]"/>
  <arg name="loop" default="true" doc="start the motion again when it ends"/>
  <arg name="bvh_map" default="" doc="YAML joint map of a BVH motion; empty: the built-in CMU maps"/>
  <arg name="bvh_scale" default="0.056444" doc="metres per BVH unit (CMU's: 0.056444)"/>
  <arg name="bvh_positions" default="auto" doc="how a BVH's position channels combine with its OFFSETs: auto, absolute or relative"/>
  <arg name="frame_prefix" default="" doc="prefix of every TF frame of this rig (world, sensors), e.g. rigA/; empty: none"/>
  <arg name="manager" default="" doc="nodelet manager to load into, by a name relative to this namespace; empty: a manager of its own"/>
  <arg name="rviz" default="false" doc="open rviz on the simulation"/>

  <arg name="own_manager" value="$(eval manager == '')"/>
  <arg name="manager_name" value="$(eval 'skeleton_fusion_manager' if manager == '' else manager)"/>
  <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="skeleton_fusion_manager"
        args="manager" output="screen"/>

  <!-- With the bond (bondcpp's 4 s heartbeat timeout): the simulator subscribes to nothing, so
       no other process can flood the network thread of its manager that carries the heartbeats (see the comment in
       fusion.launch). -->
  <node pkg="nodelet" type="nodelet" name="simulator" output="screen"
        args="load skeleton_fusion/SimulatorNodelet $(arg manager_name)">
    <param name="rig" value="$(arg rig)"/>
    <param name="errors" value="$(arg errors)"/>
    <param name="motion" value="$(arg motion)"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="phase_spread" value="$(arg phase_spread)"/>
    <param name="depth" value="$(arg depth)"/>
    <rosparam param="sensors_without_masks" subst_value="true">$(arg sensors_without_masks)</rosparam>
    <param name="loop" value="$(arg loop)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
    <param name="bvh_map" value="$(arg bvh_map)"/>
    <param name="bvh_scale" value="$(arg bvh_scale)"/>
    <param name="bvh_positions" value="$(arg bvh_positions)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find skeleton_fusion)/rviz/simulator.rviz"/>
</launch>
