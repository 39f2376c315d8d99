<launch>
  <!-- One Azure Kinect (or Orbbec Femto under the Azure Kinect SDK wrapper) as a sensor of the
       fusion: the driver's body tracking (body_tracking_data, body_index_map/image_raw,
       depth/camera_info of Azure_Kinect_ROS_Driver with body_tracking_enabled:=true) into
       SENSOR/skeletons, SENSOR/user_mask and SENSOR/camera_info
       (skeleton_fusion/AzureKinectAdapterNodelet; azure_kinect_adapter_ros.h tells the
       conventions). The driver itself is started by its own launch file. -->
  <arg name="sensor" default="azure1" doc="sensor name: the namespace of the adapter's output topics"/>
  <arg name="driver_ns" default="" doc="namespace of the driver's topics (body_tracking_data, ...), relative to the including namespace; empty: the including namespace itself"/>
  <arg name="joint_map" default="$(find skeleton_fusion)/config/joint_map_azure_kinect.yaml" doc="joint map file, 32 K4ABT joints -> the 15 joints"/>
  <arg name="confidence" default="1.0" doc="confidence (0..1] of every joint: the driver's markers carry no K4ABT confidence level"/>
  <arg name="use_body_index_map" default="true" doc="publish user_mask and camera_info from body_index_map; false: skeletons only"/>
  <arg name="body_index_map_values" default="id" doc="what body_index_map's pixels hold: id (the driver's: body id mod 255) or index (the SDK's raw map: the body's index in the frame)"/>
  <arg name="output_frame" default="" doc="frame of the output; empty: the depth camera_info's (the driver's depth_camera_link, an optical frame). Must be the depth camera's optical frame when masks are published"/>
  <arg name="manager" default="" doc="nodelet manager to load into, by a name relative to the including namespace; empty: a manager of its own, SENSOR/SENSOR_adapter_manager"/>

  <arg name="own_manager" value="$(eval manager == '')"/>
  <arg name="manager_path" value="$(eval sensor + '/' + sensor + '_adapter_manager' if manager == '' else manager)"/>
  <arg name="driver_prefix" value="$(eval driver_ns + '/' if driver_ns != '' else '')"/>
  <group ns="$(arg sensor)">
    <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="$(arg sensor)_adapter_manager"
          args="manager" output="screen"/>
  </group>
  <!-- Topic names are parameters, resolved in this file's namespace whichever manager runs the
       nodelet (a nodelet's own node handle takes its manager's namespace, where remappings
       made here do not apply). -->
  <node pkg="nodelet" type="nodelet" name="$(arg sensor)_adapter" output="screen"
        args="load skeleton_fusion/AzureKinectAdapterNodelet $(arg manager_path)">
    <rosparam subst_value="true">
      sensor_name: $(arg sensor)
      body_tracking_topic: $(arg driver_prefix)body_tracking_data
      body_index_map_topic: $(arg driver_prefix)body_index_map/image_raw
      camera_info_topic: $(arg driver_prefix)depth/camera_info
      joint_map: "$(arg joint_map)"
      confidence: $(arg confidence)
      use_body_index_map: $(arg use_body_index_map)
      body_index_map_values: "$(arg body_index_map_values)"
      output_frame: "$(arg output_frame)"
    </rosparam>
  </node>
</launch>
