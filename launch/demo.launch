<launch>
  <!-- The whole package on the simulated 3-Xtion rig: the simulator and the fusion in one
       nodelet manager (zero-copy), and rviz. -->
  <arg name="motion" default="builtin:demo"
       doc="builtin:NAME (walk_circle, turn_in_place, squats, arms, bend_to_floor, random_poses, demo, walk_line, visit) or a BVH file"/>
  <arg name="seed" default="1" doc="random seed of the simulated sensors' errors"/>
  <arg name="rig" default="$(find skeleton_fusion)/config/rig_3_xtion.yaml" doc="rig file"/>
  <arg name="errors" default="default"
       doc="NiTE error model: a profile (default, literature, harsh) or a .yaml file"/>
  <arg name="params" default="$(find skeleton_fusion)/config/fusion.yaml" doc="fusion parameters"/>
  <arg name="rviz" default="true" doc="open rviz"/>
  <arg name="frame_prefix" default="" doc="prefix of every TF frame, e.g. rigA/, to run several demos in namespaces side by side"/>

  <node pkg="nodelet" type="nodelet" name="skeleton_fusion_manager" args="manager" output="screen"/>
  <include file="$(find skeleton_fusion)/launch/simulator.launch">
    <arg name="rig" value="$(arg rig)"/>
    <arg name="motion" value="$(arg motion)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="errors" value="$(arg errors)"/>
    <arg name="manager" value="skeleton_fusion_manager"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include file="$(find skeleton_fusion)/launch/fusion.launch">
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="manager" value="skeleton_fusion_manager"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find skeleton_fusion)/rviz/fusion.rviz"/>
</launch>
