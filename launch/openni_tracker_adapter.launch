<launch>
  <!-- openni_tracker / openni2_tracker as a sensor of the fusion, skeletons only: its TF frames
       (head_1, left_hand_1, ... under openni_depth_frame) into SENSOR/skeletons
       (skeleton_fusion/OpenniTrackerAdapterNodelet; openni_tracker_adapter_ros.h tells the
       conventions). The tracker itself is started by its own launch file. -->
  <arg name="sensor" default="xtion1" doc="sensor name: the namespace of the adapter's output topic"/>
  <arg name="joint_map" default="$(find skeleton_fusion)/config/joint_map_openni.yaml" doc="joint map file, the trackers' 15 frame names -> the 15 joints"/>
  <arg name="tf_prefix" default="" doc="prefix of the tracker's frames, e.g. xtion1/ (old tf's tf_prefix of the tracker); empty: none"/>
  <arg name="parent_frame" default="openni_depth_frame" doc="parent of the joint frames (the tracker's camera_frame_id); empty: any"/>
  <arg name="output_frame" default="" doc="frame of the output skeletons (e.g. the sensor's optical frame, by tf2); empty: the parent frame"/>
  <arg name="rate" default="30" doc="Hz at which skeletons are published (0..120]"/>
  <arg name="max_age" default="0.2" doc="s: a joint frame older than this is not used, a user with none fresher is left out"/>
  <arg name="swap_left_right" default="false" doc="exchange left and right joints (a tracker whose labels come out mirrored)"/>
  <arg name="manager" default="" doc="nodelet manager to load into, by a name relative to the including namespace; empty: a manager of its own, SENSOR/SENSOR_adapter_manager"/>

  <arg name="own_manager" value="$(eval manager == '')"/>
  <arg name="manager_path" value="$(eval sensor + '/' + sensor + '_adapter_manager' if manager == '' else manager)"/>
  <group ns="$(arg sensor)">
    <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="$(arg sensor)_adapter_manager"
          args="manager" output="screen"/>
  </group>
  <node pkg="nodelet" type="nodelet" name="$(arg sensor)_adapter" output="screen"
        args="load skeleton_fusion/OpenniTrackerAdapterNodelet $(arg manager_path)">
    <rosparam subst_value="true">
      sensor_name: $(arg sensor)
      joint_map: "$(arg joint_map)"
      tf_prefix: "$(arg tf_prefix)"
      parent_frame: "$(arg parent_frame)"
      output_frame: "$(arg output_frame)"
      rate: $(arg rate)
      max_age: $(arg max_age)
      swap_left_right: $(arg swap_left_right)
    </rosparam>
  </node>
</launch>
