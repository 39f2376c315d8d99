<launch>
  <!-- The live evaluation: the fused output (and each sensor's raw skeleton) against a MoCap
       system. Publishes evaluation/summary (the JSON report, latched) every summary_period
       and logs the fused row. Ground truth: a SkeletonArray topic (default: the simulator's
       mocap/skeletons), or a MoCap bridge's TF frames or pose topics through a joint map
       (truth_config:=$(find skeleton_fusion)/config/evaluation_mocap_tf.yaml, or ..._pose.yaml). -->
  <arg name="estimates" default="[fusion/skeletons, xtion1/skeletons, xtion2/skeletons, xtion3/skeletons]"
       doc="SkeletonArray topics to evaluate (YAML list): fusion/skeletons, fusion/METHOD/skeletons, SENSOR/skeletons"/>
  <arg name="truth_topic" default="mocap/skeletons" doc="ground truth SkeletonArray topic (truth source skeleton_array)"/>
  <arg name="truth_config" default="" doc="YAML with truth/source (tf, pose, point) and truth/joints; empty: the truth_topic"/>
  <arg name="world_frame" default="world" doc="frame the estimates and the truth are compared in"/>
  <arg name="latency" default="auto" doc="s the estimates are stamped after the truth they show, or auto (estimated from the sensors)"/>
  <arg name="match_gate" default="0.5" doc="m: a skeleton farther than this (MPJPE over the joints both have) from a person is not theirs"/>
  <arg name="summary_period" default="5.0" doc="s between summaries"/>
  <arg name="json" default="" doc="file the JSON report is written to at each summary; empty: none"/>
  <arg name="csv" default="" doc="file the CSV report is written to at each summary; empty: none"/>

  <node pkg="skeleton_fusion" type="evaluation_node" name="evaluation" output="screen">
    <rosparam param="estimates" subst_value="true">$(arg estimates)</rosparam>
    <param name="truth/topic" value="$(arg truth_topic)"/>
    <rosparam if="$(eval truth_config != '')" command="load" file="$(arg truth_config)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="latency" value="$(arg latency)"/>
    <param name="match_gate" value="$(arg match_gate)"/>
    <param name="summary_period" value="$(arg summary_period)"/>
    <param name="json" value="$(arg json)"/>
    <param name="csv" value="$(arg csv)"/>
  </node>
</launch>
