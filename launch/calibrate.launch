<launch>
  <!-- The rig calibration live: run the drivers (live_rig.launch without a rig measured, or any
       source of <sensor>/skeletons: the simulator, a playing bag), then this; walk around the
       rig, upright, through the whole area, for `duration` seconds. Each sensor's progress is
       logged every 2 s (captures with someone, views shared with another sensor, the area of
       its view covered), an estimate of every sensor's frustum is shown every
       `estimate_every` s (orange); at the end the rig file is written (poses as orientation + position;
       intrinsics, resolution, range, rate and masks kept from `rig` when given) and each
       sensor's estimated field of view is shown on calibration/frustums (rviz:=true opens it).
       The offline twin on a recorded bag: rosrun skeleton_fusion calibrate_rig. -->
  <arg name="output" doc="the rig file to write (required), e.g. $(env HOME)/my_rig.yaml"/>
  <arg name="sensors" default="[xtion1, xtion2, xtion3]" doc="the sensors' namespaces, 2 to 16"/>
  <arg name="rig" default="" doc="a rig file whose intrinsics, resolution, range, rate and masks are kept (its poses are not used); empty: each sensor's camera_info, else an Xtion's"/>
  <arg name="reference" default="" doc="the sensor the world's x axis points at; empty: the first"/>
  <arg name="world_frame" default="world" doc="the rig file's world frame"/>
  <arg name="duration" default="60" doc="s of skeletons to collect, from the first person seen (5 to 3600); if they are not enough, another as long"/>
  <arg name="estimate_every" default="10" doc="s between the estimates of every sensor's frustum shown (orange) while collecting, 2 to 600; 0: none"/>
  <arg name="rviz" default="false" doc="open rviz on the sensors' frustums (estimates while collecting, the calibrated ones once the rig file is written)"/>

  <node pkg="skeleton_fusion" type="calibration_node" name="calibration" output="screen">
    <rosparam param="sensors" subst_value="true">$(arg sensors)</rosparam>
    <param name="output" value="$(arg output)"/>
    <param name="rig" value="$(arg rig)"/>
    <param name="reference" value="$(arg reference)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="estimate_every" value="$(arg estimate_every)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="calibration_rviz"
        args="-d $(find skeleton_fusion)/rviz/calibration.rviz"/>
</launch>
