<launch>
  <!-- One Xtion driver: <sensor>/skeletons, <sensor>/user_mask, <sensor>/camera_info (and
       <sensor>/depth/image_raw, 16UC1 mm, with <sensor>/depth/camera_info), frame
       <sensor>_depth_optical_frame. NiTE2 is loaded at run
       time when installed (nite2_path, or $NITE2 / $NITE2_REDIST64); NiTE looks for its data
       directory NiTE2/ in the working directory: start the manager in the SDK's Redist folder
       (or link Redist/NiTE2 into ~/.ros). Without NiTE the user mask comes from the depth. -->
  <arg name="sensor" default="xtion1" doc="sensor name: its namespace, topics and frame prefix"/>
  <arg name="device_id" default="#1" doc="#n (the n-th device), a serial number, an OpenNI2 URI, or an .oni file"/>
  <arg name="width" default="320" doc="depth width (320 or 640)"/>
  <arg name="height" default="240" doc="depth height (240 or 480)"/>
  <arg name="fps" default="30" doc="depth frame rate"/>
  <arg name="publish_depth" default="false" doc="also publish depth/image_raw (16UC1, mm) and depth/camera_info"/>
  <arg name="nite2_path" default="" doc="libNiTE2.so or the directory holding it; empty: $NITE2, $NITE2_REDIST64, the loader's path"/>
  <arg name="external_skeletons" default="" doc="SkeletonArray topic of another detector, used when NiTE is absent"/>
  <arg name="manager" default="" doc="nodelet manager to load into, by a name relative to the including namespace; empty: a manager of its own (on this host), SENSOR/SENSOR_manager"/>
  <arg name="frame_prefix" default="" doc="prefix of the sensor's TF frame, e.g. rigA/ (several rigs on one TF tree); empty: none"/>
  <arg name="machine" default="" doc="machine (declared by the including file) to run the driver on, as a standalone nodelet; empty: this host"/>

  <arg name="own_manager" value="$(eval manager == '')"/>
  <!-- Every name is relative to the namespace this file is included in, so that the whole file
       (or live_rig.launch) can be pushed into another namespace. -->
  <arg name="manager_path" value="$(eval sensor + '/' + sensor + '_manager' if manager == '' else manager)"/>
  <arg name="local" value="$(eval machine == '')"/>
  <group ns="$(arg sensor)">
    <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="$(arg sensor)_manager"
          args="manager" output="screen"/>
  </group>
  <!-- The driver's loader runs in the including namespace, where a manager named relative to
       it is found; the driver's topics are remapped into the sensor's namespace. It keeps the
       bond (bondcpp's 4 s heartbeat timeout): the driver's manager subscribes to no sensor's
       topics, so no other process can flood the network thread that carries the heartbeats (fusion.launch says why that
       matters, docs/live_rig.md has the measurements). -->
  <node if="$(arg local)" pkg="nodelet" type="nodelet" name="$(arg sensor)_driver" output="screen"
        args="load skeleton_fusion/XtionDriverNodelet $(arg manager_path)">
      <remap from="skeletons" to="$(arg sensor)/skeletons"/>
      <remap from="user_mask" to="$(arg sensor)/user_mask"/>
      <remap from="camera_info" to="$(arg sensor)/camera_info"/>
      <remap from="depth/image_raw" to="$(arg sensor)/depth/image_raw"/>
      <remap from="depth/camera_info" to="$(arg sensor)/depth/camera_info"/>
      <rosparam subst_value="true">
        sensor_name: $(arg sensor)
        device_id: "$(arg device_id)"
        width: $(arg width)
        height: $(arg height)
        fps: $(arg fps)
        publish_depth: $(arg publish_depth)
        nite2_path: "$(arg nite2_path)"
        external_skeletons: "$(arg external_skeletons)"
        frame_prefix: "$(arg frame_prefix)"
      </rosparam>
  </node>
  <!-- The same on another host (a <machine> of the including file); the manager runs there too. -->
  <node unless="$(arg local)" pkg="nodelet" type="nodelet" name="$(arg sensor)_driver" output="screen"
        machine="$(arg machine)" args="standalone skeleton_fusion/XtionDriverNodelet">
      <remap from="skeletons" to="$(arg sensor)/skeletons"/>
      <remap from="user_mask" to="$(arg sensor)/user_mask"/>
      <remap from="camera_info" to="$(arg sensor)/camera_info"/>
      <remap from="depth/image_raw" to="$(arg sensor)/depth/image_raw"/>
      <remap from="depth/camera_info" to="$(arg sensor)/depth/camera_info"/>
      <rosparam subst_value="true">
        sensor_name: $(arg sensor)
        device_id: "$(arg device_id)"
        width: $(arg width)
        height: $(arg height)
        fps: $(arg fps)
        publish_depth: $(arg publish_depth)
        nite2_path: "$(arg nite2_path)"
        external_skeletons: "$(arg external_skeletons)"
        frame_prefix: "$(arg frame_prefix)"
      </rosparam>
  </node>
</launch>
