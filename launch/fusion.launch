<launch>
  <!-- The fusion nodelet: groups the sensors' captures by stamp, fuses them, and publishes
       fusion/skeletons, fusion/skeletons_smoothed, fusion/markers, fusion/debug_image (while
       subscribed), /diagnostics and TF frames <frame_prefix><tf_prefix><joint>_<track id>, all
       names relative to the namespace it is included in. Live tuning:
       rosrun rqt_reconfigure rqt_reconfigure, or rosrun dynamic_reconfigure dynparam set /fusion mu 0.12 -->
  <arg name="sensors" default="[xtion1, xtion2, xtion3]"
       doc="sensor namespaces (YAML list), 1 to 16; each publishes skeletons, user_mask, camera_info"/>
  <arg name="sensors_without_masks" default="[]"
       doc="those of sensors that publish skeletons only (a Kinect under its own tracker, openni_tracker): fused without the observation term and never waited on for a mask; any other sensor is fused so too until its first user_mask"/>
  <arg name="params" default="$(find skeleton_fusion)/config/fusion.yaml"
       doc="fusion parameters (method, window, lag, mu, sigma, gate, ...)"/>
  <arg name="frame_prefix" default="" doc="prefix of every TF frame of this rig, e.g. rigA/ (world_frame and tf_prefix follow it); empty: none"/>
  <arg name="world_frame" default="world" doc="frame of the fused output (after frame_prefix)"/>
  <arg name="tf_prefix" default="fused/" doc="prefix of the per-joint TF frames (after frame_prefix)"/>
  <arg name="sync_window" default="0" doc="s: captures of one instant lie within this; 0: measured from the stamps, the arc of the frame period that holds the sensors' phases plus 4 ms, at most 90 % of the period (30 ms at 30 Hz), since free-running sensors capture at any phase"/>
  <arg name="max_wait" default="0.05" doc="s: a group is fused at most this long after its first capture arrived"/>
  <arg name="gone_after" default="1.0" doc="s: a sensor silent this long is no longer waited for (it rejoins with its next capture)"/>
  <arg name="publish_sensor_markers" default="true" doc="draw each sensor's raw skeleton in fusion/markers"/>
  <arg name="manager" default="" doc="nodelet manager to load into, by a name relative to this namespace; empty: a manager of its own"/>
  <arg name="max_capture_rate" default="150" doc="Hz; a sensor sending more than three messages per capture at this rate (a flood) is not listened to for 0.75 s at a time; 0: never. A sensor faster than this, or than 2.5 times the fastest other sensor, is thinned to one capture per instant of the others"/>
  <arg name="clock_tolerance" default="0.25" doc="s, 0.02 to 60 and above sync_window; a sensor whose stamps stray this far from the rig's (stamp minus arrival, against the other sensors' median), go back or are 0 is quarantined on its own: its captures dropped, counted, its diagnostics ERROR with the reason"/>
  <arg name="rejoin_after" default="0.5" doc="s, 0 to 10; a quarantined sensor is fused again after this long of sane stamps"/>
  <arg name="max_joint_distance" default="10.0" doc="m; a sensor's joint farther than this from it is refused"/>
  <arg name="bond" default="true" doc="bond the loader to the manager (each notices the other's end); false: --no-bond, see below"/>
  <arg name="respawn" default="false" doc="restart the loader (which loads the nodelet again) if it ends; a safety net only, see below"/>

  <arg name="own_manager" value="$(eval manager == '')"/>
  <arg name="manager_name" value="$(eval 'fusion_manager' if manager == '' else manager)"/>
  <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="fusion_manager"
        args="manager" output="screen"/>

  <!-- The bond between this loader and the manager: each side sends a heartbeat a second, and
       one that hears none for 4 s (bondcpp's fixed timeout: nodelet 1.10 lets a launch file set
       neither it nor the period; /bond_disable_heartbeat_timeout would switch it off for every
       bond of the ROS graph, so it is not set here) unloads the nodelet or ends the loader,
       "Bond broken, exiting". A sensor flooding its topics on a busy machine did that: roscpp
       reads all of a process's connections on one thread, which drains a flooded connection
       before it serves any other, so the manager did not read the loader's heartbeats for over
       4 s. The fusion now stops listening to a flooding sensor (max_capture_rate), and the bond
       holds (test/ros/fusion_under_load.test). bond:=false (the loader's no-bond option) is for a
       machine so overloaded that its manager cannot read for 4 s even so: the nodelet is then
       unloaded through the manager's unload service when the loader stops (roslaunch's SIGINT),
       but stays loaded if the loader is killed outright, and is not loaded again when the
       manager restarts. respawn:=true restarts the loader whenever it ends, broken bond or not;
       the break is still logged, so it does not hide one. -->
  <arg name="no_bond" value="$(eval '' if bond else '--no-bond')"/>
  <node pkg="nodelet" type="nodelet" name="fusion" output="screen" respawn="$(arg respawn)"
        args="load skeleton_fusion/FusionNodelet $(arg manager_name) $(arg no_bond)">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam param="sensors" subst_value="true">$(arg sensors)</rosparam>
    <rosparam param="sensors_without_masks" subst_value="true">$(arg sensors_without_masks)</rosparam>
    <param name="world_frame" value="$(arg frame_prefix)$(arg world_frame)"/>
    <param name="tf_prefix" value="$(arg frame_prefix)$(arg tf_prefix)"/>
    <param name="sync_window" value="$(arg sync_window)"/>
    <param name="max_wait" value="$(arg max_wait)"/>
    <param name="gone_after" value="$(arg gone_after)"/>
    <param name="publish_sensor_markers" value="$(arg publish_sensor_markers)"/>
    <param name="max_capture_rate" value="$(arg max_capture_rate)"/>
    <param name="clock_tolerance" value="$(arg clock_tolerance)"/>
    <param name="rejoin_after" value="$(arg rejoin_after)"/>
    <param name="max_joint_distance" value="$(arg max_joint_distance)"/>
  </node>
</launch>
