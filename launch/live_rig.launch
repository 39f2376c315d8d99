<launch>
  <!-- A live rig of three Xtions: one driver per sensor (each in a nodelet manager of its own,
       on this host or another), the sensors' poses from the rig file as static TF, and the
       fusion. Hosts must share one clock (chrony or NTP, see the README): the fusion groups
       captures within the sync window (30 ms at 30 Hz) of each other. -->
  <arg name="rig" default="$(find skeleton_fusion)/config/rig_3_xtion.yaml"
       doc="rig file whose sensor names are xtion1..3: their poses in the world frame (measured)"/>
  <arg name="xtion1_device" default="#1" doc="device_id of xtion1: #n, a serial, an OpenNI2 URI or an .oni file"/>
  <arg name="xtion2_device" default="#2" doc="device_id of xtion2"/>
  <arg name="xtion3_device" default="#3" doc="device_id of xtion3"/>
  <arg name="machines" default="$(find skeleton_fusion)/launch/machines_local.launch"
       doc="launch file declaring the &lt;machine&gt;s the drivers may run on"/>
  <arg name="xtion1_machine" default="" doc="machine of xtion1's driver (declared in machines); empty: this host"/>
  <arg name="xtion2_machine" default="" doc="machine of xtion2's driver; empty: this host"/>
  <arg name="xtion3_machine" default="" doc="machine of xtion3's driver; empty: this host"/>
  <arg name="width" default="320" doc="depth width of every sensor (320, or 640 with a USB controller per sensor)"/>
  <arg name="height" default="240" doc="depth height of every sensor"/>
  <arg name="nite2_path" default="" doc="libNiTE2.so or its directory; empty: $NITE2, $NITE2_REDIST64, the loader's path"/>
  <arg name="params" default="$(find skeleton_fusion)/config/fusion.yaml" doc="fusion parameters"/>
  <arg name="rviz" default="false" doc="open rviz on the fusion"/>
  <arg name="frame_prefix" default="" doc="prefix of every TF frame of this rig (world, sensors, fused joints), e.g. rigA/ with the whole file in a namespace; empty: none"/>

  <include file="$(arg machines)"/>
  <include file="$(find skeleton_fusion)/launch/xtion.launch">
    <arg name="sensor" value="xtion1"/>
    <arg name="device_id" value="$(arg xtion1_device)"/>
    <arg name="machine" value="$(arg xtion1_machine)"/>
    <arg name="width" value="$(arg width)"/>
    <arg name="height" value="$(arg height)"/>
    <arg name="nite2_path" value="$(arg nite2_path)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include file="$(find skeleton_fusion)/launch/xtion.launch">
    <arg name="sensor" value="xtion2"/>
    <arg name="device_id" value="$(arg xtion2_device)"/>
    <arg name="machine" value="$(arg xtion2_machine)"/>
    <arg name="width" value="$(arg width)"/>
    <arg name="height" value="$(arg height)"/>
    <arg name="nite2_path" value="$(arg nite2_path)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include file="$(find skeleton_fusion)/launch/xtion.launch">
    <arg name="sensor" value="xtion3"/>
    <arg name="device_id" value="$(arg xtion3_device)"/>
    <arg name="machine" value="$(arg xtion3_machine)"/>
    <arg name="width" value="$(arg width)"/>
    <arg name="height" value="$(arg height)"/>
    <arg name="nite2_path" value="$(arg nite2_path)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <node pkg="skeleton_fusion" type="rig_tf_node" name="rig_tf">
    <param name="rig" value="$(arg rig)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
  </node>
  <include file="$(find skeleton_fusion)/launch/fusion.launch">
    <arg name="params" value="$(arg params)"/>
    <arg name="sensors" value="[xtion1, xtion2, xtion3]"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find skeleton_fusion)/rviz/fusion.rviz"/>
</launch>
