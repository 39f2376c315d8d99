<class_libraries>
  <library path="lib/libskeleton_fusion_simulator_nodelet">
    <class name="skeleton_fusion/SimulatorNodelet" type="skeleton_fusion::SimulatorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>The simulated multi-Xtion rig, live: per-sensor skeletons, user masks,
        camera_info, static TF and MoCap ground truth.</description>
    </class>
  </library>
  <library path="lib/libskeleton_fusion_fusion_nodelet">
    <class name="skeleton_fusion/FusionNodelet" type="skeleton_fusion::FusionNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Time-synchronised fusion of N depth sensors' skeletons and user masks
        (Kalman filters and a Viterbi smoother): fused skeletons, TF frames and markers.</description>
    </class>
  </library>
  <library path="lib/libskeleton_fusion_driver_nodelet">
    <class name="skeleton_fusion/XtionDriverNodelet" type="skeleton_fusion::XtionDriverNodelet"
           base_class_type="nodelet::Nodelet">
      <description>One ASUS Xtion (OpenNI2 device): skeletons and the user map from NiTE2 when it
        is installed (loaded at run time), else user masks from the depth; camera_info.</description>
    </class>
  </library>
  <library path="lib/libskeleton_fusion_azure_kinect_adapter_nodelet">
    <class name="skeleton_fusion/AzureKinectAdapterNodelet"
           type="skeleton_fusion::AzureKinectAdapterNodelet" base_class_type="nodelet::Nodelet">
      <description>The Azure Kinect ROS driver's body tracking (body_tracking_data markers,
        body_index_map) as a sensor's skeletons, user mask and camera_info.</description>
    </class>
  </library>
  <library path="lib/libskeleton_fusion_openni_tracker_adapter_nodelet">
    <class name="skeleton_fusion/OpenniTrackerAdapterNodelet"
           type="skeleton_fusion::OpenniTrackerAdapterNodelet" base_class_type="nodelet::Nodelet">
      <description>openni_tracker / openni2_tracker's per-user TF joint frames as a sensor's
        skeletons.</description>
    </class>
  </library>
</class_libraries>
