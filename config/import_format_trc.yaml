# skeleton_fusion: import format of OpenSim's TRC marker files (the export format of Vicon Nexus,
# Qualisys, OptiTrack Motive, Cortex) as ground truth, for the Plug-in Gait marker set:
#   rosrun skeleton_fusion import_skeletons --format config/import_format_trc.yaml \
#       --input trial.trc --output trial.bag --append
# A TRC file: PathFileType; a line of header names (DataRate, CameraRate, NumFrames, NumMarkers,
# Units, ...) and one of their values; "Frame#  Time  <marker>  <marker> ..." (each name over
# its three columns); "X1 Y1 Z1 X2 ..."; then one row per frame, tab-separated (a file without
# tabs is split on spaces), a marker not seen left empty or NaN. The layout is fixed: only the
# keys below apply. Every key is described in config/import_format_kinect_v2_keraal.yaml.

kind: trc
# untracked_cells: cells that mean "marker not seen" (the joint's confidence is 0); any other
#   cell that is not a number makes the row bad. Default none.
untracked_cells: ["", NaN, nan]
untracked_when_zero: true  # some exporters write 0 0 0 for a lost marker
units: file                # the header's Units (mm or m); or m / mm to override it
# OpenSim's convention is Y up (X forward, Z right): the z-up MoCap frame is (X, -Z, Y). For a
# file in a Z-up lab frame (Vicon, Qualisys as exported) write [x, y, z].
axes: [x, -z, y]
gap_factor: 1.5            # a step of the Time column over 1.5 median steps is a gap
# The marker-to-joint map. Its markers are found by name in the file (the map does not list
# source_joints); see the map file for each joint's choice.
joint_map: joint_map_plug_in_gait.yaml
output: ground_truth       # /mocap/skeletons, no TF: evaluate --align rigid fits it
frame: mocap
