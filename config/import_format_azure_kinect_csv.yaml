# skeleton_fusion: import format of Azure Kinect body-tracking CSV exports (one body per row),
# with a header row naming the columns: a timestamp, then per joint <JOINT>_x, <JOINT>_y,
# <JOINT>_z in millimetres in the depth camera's frame and <JOINT>_confidence (the SDK's
# k4abt_joint_confidence_level_t: 0 none, 1 low, 2 medium, 3 high), JOINT as in
# config/joint_map_azure_kinect.yaml (PELVIS, SPINE_NAVEL, ...). Other columns are ignored.
#   rosrun skeleton_fusion import_skeletons --format config/import_format_azure_kinect_csv.yaml \
#       --input body.csv --output azure.bag --sensor azure
# Every key is described in config/import_format_kinect_v2_keraal.yaml.

kind: table
separator: comma     # one comma between cells; a trailing CR is accepted
skip_lines: 0        # lines before the header row
header_row: true     # the first line names the columns
columns:
  layout: names      # found by name in the header row; {joint} is the source joint's name
  x: "{joint}_x"
  y: "{joint}_y"
  z: "{joint}_z"
  confidence: "{joint}_confidence"
# The SDK's confidence levels as confidences: none -> 0 (not tracked), low -> 0.5 (predicted,
# not seen: as NiTE's inferred joints), medium and high -> 1 (the SDK gives no high yet).
confidence_values: {0: 0.0, 1: 0.5, 2: 1.0, 3: 1.0}
untracked_when_zero: true  # a joint at (0, 0, 0) is not tracked
units: mm
axes: [x, y, z]            # the depth camera's frame is already x right, y down, z forward
# The device timestamp of each row, in microseconds (k4abt_frame_get_device_timestamp_usec).
timestamp: {column: timestamp_usec, unit: us}
gap_factor: 1.5            # a step over 1.5 median steps is reported as a gap
joint_map: joint_map_azure_kinect.yaml
output: sensor             # /<sensor>/skeletons in <sensor>_depth_optical_frame
