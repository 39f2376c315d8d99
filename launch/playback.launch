<launch>
  <!-- A recorded (or simulated) bag played into the fusion, on the bag's clock. -->
  <arg name="bag" doc="bag to play, e.g. one written by simulate_rig"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="sensors" default="[xtion1, xtion2, xtion3]" doc="sensor namespaces of the bag (YAML list)"/>
  <arg name="params" default="$(find skeleton_fusion)/config/fusion.yaml" doc="fusion parameters"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="stop_at_end" default="true" doc="shut everything down when the bag has been played"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" output="screen" required="$(arg stop_at_end)"
        args="--clock --rate $(arg rate) $(arg bag)"/>
  <include file="$(find skeleton_fusion)/launch/fusion.launch">
    <arg name="sensors" value="$(arg sensors)"/>
    <arg name="params" value="$(arg params)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find skeleton_fusion)/rviz/fusion.rviz"/>
</launch>
