# skeleton_fusion: import format of the KERAAL dataset's Kinect v2 files
# (G3-Kinect-<EX>-P1T1-Unknown-C-0.txt, see ../shared/data/real/keraal/README.md):
#   rosrun skeleton_fusion import_skeletons --format config/import_format_kinect_v2_keraal.yaml \
#       --input G3-Kinect-CTK-P1T1-Unknown-C-0.txt --output keraal.bag --sensor kinect --duration 6.5
# One row per frame: 25 joints x (x, y, z, qx, qy, qz, qw), 175 values separated by spaces, a
# trailing CR allowed; no header, no timestamps, no tracking states.

# kind: table (any table, laid out by the keys below) or trc (OpenSim's TRC marker file, whose
#   layout is fixed). Default table.
kind: table
# separator: spaces (any run of spaces or tabs), comma, tab or semicolon (one between cells, a
#   cell may be empty). A trailing CR is always accepted. Default spaces.
separator: spaces
# skip_lines: lines skipped at the top before anything is read (e.g. a title). Default 0.
skip_lines: 0
# header_row: the first line after skip_lines names the columns (needed by columns/layout:
#   names and a timestamp column given by name). Default false.
header_row: false
# column_count: the cells every row must have, or the row is bad (dropped, named by its line).
#   Default: the header row's count, else up to the last column the layout uses (175 here:
#   25 x 7). Given here so that a row missing only its quaternions is refused too.
column_count: 175
# columns: where each source joint's values are.
#   layout: stride (joint i's values start at column first + i * stride; x, y, z and
#     confidence are offsets within them, 0-based) or names (found in the header row by names
#     in which {joint} stands for the source joint's name, e.g. "{joint}_x"). Default stride.
#   first: the first joint's first column (0-based). Default 0.
#   stride: the columns of one joint. Default 3.
#   x, y, z: offsets (stride) or names (names) of the position's columns. Default 0, 1, 2 /
#     {joint}_x, {joint}_y, {joint}_z.
#   confidence: offset or name of a confidence or tracking-state column, or none. Default none:
#     every joint read is tracked (confidence 1) unless untracked_when_zero or untracked_cells
#     say otherwise.
columns:
  layout: stride
  first: 0
  stride: 7        # x, y, z and the joint's orientation quaternion (not read)
  x: 0
  y: 1
  z: 2
  confidence: none # KERAAL's files carry no tracking state
# confidence_values: a confidence column's values -> confidences 0..1, for tracking states; a
#   value not in the table makes the row bad. Default: none (the column is the confidence,
#   clamped to 0..1). For Kinect v2 TrackingState (NotTracked, Inferred, Tracked) write
#   {0: 0.0, 1: 0.5, 2: 1.0} (inferred as NiTE's 0.5). KERAAL's files have no such column.
# confidence_values: {0: 0.0, 1: 0.5, 2: 1.0}
# untracked_cells: cells meaning "not seen" (the joint gets confidence 0), e.g. ["", NaN];
#   any other cell that is not a finite number makes the row bad. Default: none.
# untracked_when_zero: a joint whose x, y and z are all 0 is not tracked (confidence 0), as the
#   Kinect SDK writes it. Default true.
untracked_when_zero: true
# units: of the positions: m, cm, mm, or file (TRC: the header's Units). Default m.
units: m
# axes: the output's x, y, z as signed axes of the file. For a sensor the output is its optical
#   frame (x right, y down, z forward); for ground truth the MoCap/world frame (z up). Kinect v2
#   camera space is x to the sensor's left, y up, z forward: optical x = -x, y = -y, z = z.
#   Default [x, y, z].
axes: [-x, -y, z]
# timestamp: a column with each row's time: column (0-based number, or a header name) and unit
#   (s, ms, us, ns). A row whose time is not after the previous row's is dropped; a step over
#   gap_factor x the median step is reported as a gap (the row is kept at its own stamp).
#   Default: none. KERAAL's files have none.
# timestamp: {column: 0, unit: ms}
# rate: Hz of the rows when there is no timestamp column: row i at --start + i / rate. --rate
#   and --duration of import_skeletons override it (and the timestamps). Kinect v2 runs at 30 Hz;
#   import KERAAL's files with --duration so that the Kinect and MoCap rows of one exercise
#   span the same interval. Default: none (then --rate or --duration is needed).
rate: 30
# gap_factor: with timestamps, a step over this many median steps is a gap. Default 1.5.
gap_factor: 1.5
# joint_map: the source joints -> the 15 joints: a joint map file (relative to this file's
#   folder) or an inline map (source_joints, confidence, joints; see
#   include/skeleton_fusion/config/joint_map_file.h). Required.
joint_map: joint_map_kinect_v2.yaml
# output: sensor (/<sensor>/skeletons in <sensor>_depth_optical_frame, with /tf_static world ->
#   that frame: import_skeletons --sensor-position / --sensor-look-at, default a camera at
#   (0, 0, 1 m) looking along world +x) or ground_truth (/mocap/skeletons in `frame`, no TF).
#   Required.
output: sensor
# frame: ground_truth only: the frame_id of /mocap/skeletons. Default mocap.
