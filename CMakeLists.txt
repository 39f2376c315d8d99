cmake_minimum_required(VERSION 3.10)
project(skeleton_fusion)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# Each catkin component's own libraries are linked by the component that uses it (roscpp_LIBRARIES,
# rosbag_LIBRARIES, ...), so that fusion_node links neither rosbag nor OpenNI2 nor yaml-cpp.
find_package(catkin REQUIRED COMPONENTS
  roscpp roslib nodelet pluginlib tf2 tf2_ros tf2_msgs std_msgs sensor_msgs geometry_msgs
  visualization_msgs message_filters rosbag message_generation diagnostic_updater
  dynamic_reconfigure std_srvs)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Eigen3 REQUIRED)
# The core's images (debug overlay, depth-only segmentation) are cv::Mat; only these two modules.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
pkg_check_modules(OPENNI2 REQUIRED libopenni2)

add_message_files(FILES Skeleton.msg SkeletonArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
generate_dynamic_reconfigure_options(cfg/Fusion.cfg)

set(SKELETON_FUSION_LIBRARIES
  skeleton_fusion_core skeleton_fusion_sim skeleton_fusion_eval skeleton_fusion_calib skeleton_fusion_driver
  skeleton_fusion_params_file skeleton_fusion_joint_map_file skeleton_fusion_import skeleton_fusion_ros_common skeleton_fusion_fusion_ros
  skeleton_fusion_sim_ros skeleton_fusion_eval_ros skeleton_fusion_driver_ros
  skeleton_fusion_bag_tools skeleton_fusion_calibration_ros skeleton_fusion_adapters skeleton_fusion_adapters_ros)
set(SKELETON_FUSION_NODELETS
  skeleton_fusion_fusion_nodelet skeleton_fusion_simulator_nodelet skeleton_fusion_driver_nodelet
  skeleton_fusion_azure_kinect_adapter_nodelet skeleton_fusion_openni_tracker_adapter_nodelet)
set(SKELETON_FUSION_EXECUTABLES
  fusion_node simulator_node xtion_driver_node rig_tf_node evaluation_node
  simulate_rig fuse_bag evaluate fusion_demo fit_joint_sigmas import_skeletons calibrate_rig
  calibration_node)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${SKELETON_FUSION_LIBRARIES}
  CATKIN_DEPENDS roscpp roslib nodelet std_msgs sensor_msgs geometry_msgs visualization_msgs
    tf2 tf2_ros tf2_msgs message_filters rosbag message_runtime diagnostic_updater
    dynamic_reconfigure std_srvs
  DEPENDS EIGEN3 OpenCV)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${YAML_CPP_INCLUDE_DIRS}
  ${Boost_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# --- Core: ROS-free. This package's headers, Eigen and OpenCV (core, imgproc); no catkin library.
add_library(skeleton_fusion_core
  src/core/skeleton_model.cpp
  src/core/pinhole_camera.cpp
  src/core/binary_mask.cpp
  src/core/silhouette_renderer.cpp
  src/core/observation_model.cpp
  src/core/dynamic_model.cpp
  src/core/joint_kalman_filter.cpp
  src/core/skeleton_kalman_filter.cpp
  src/core/hypotheses.cpp
  src/core/fusion_method.cpp
  src/core/input_cleaner.cpp
  src/core/labelling_cues.cpp
  src/core/hypothesis_scorer.cpp
  src/core/fusion_engine.cpp
  src/core/fusion_param_keys.cpp
  src/core/person_fusion.cpp
  src/core/debug_overlay.cpp
  src/core/recent_samples.cpp
  src/core/flood_guard.cpp
  src/core/sensor_clock_guard.cpp
  src/core/capture_thinner.cpp
  src/core/input_plausibility.cpp
  src/core/joint_frames.cpp
  src/core/assignment.cpp
  src/core/person_association.cpp
  src/core/track_starter.cpp
  src/core/joint_map.cpp)
target_link_libraries(skeleton_fusion_core ${OpenCV_LIBS})

# --- The fusion's parameters from a YAML file (fuse_bag, fusion_demo): ROS-free, yaml-cpp. ---
add_library(skeleton_fusion_params_file src/config/fusion_params_file.cpp)
target_link_libraries(skeleton_fusion_params_file skeleton_fusion_joint_map_file skeleton_fusion_core
  ${YAML_CPP_LIBRARIES})

# --- Joint maps from YAML (config/joint_map_*.yaml, the BVH maps): ROS-free, yaml-cpp. -------
add_library(skeleton_fusion_joint_map_file src/config/joint_map_file.cpp src/config/yaml_checks.cpp)
target_link_libraries(skeleton_fusion_joint_map_file skeleton_fusion_core ${YAML_CPP_LIBRARIES})

# --- Importing tabular recordings (import_skeletons): ROS-free, yaml-cpp. ---------------------
add_library(skeleton_fusion_import
  src/import/import_format.cpp
  src/import/recording_reader.cpp)
target_link_libraries(skeleton_fusion_import skeleton_fusion_joint_map_file ${YAML_CPP_LIBRARIES})

# --- Simulator core: ROS-free (Eigen, yaml-cpp). The simulated rig of the demo and tests. ----
add_library(skeleton_fusion_sim
  src/sim/motion.cpp
  src/sim/bvh_loader.cpp
  src/sim/rig_config.cpp
  src/sim/body_capsules.cpp
  src/sim/depth_renderer.cpp
  src/sim/nite_error_model.cpp
  src/sim/rig_simulator.cpp
  src/sim/kinematic_body.cpp
  src/sim/stepping_gait.cpp
  src/sim/procedural_motion.cpp
  src/sim/motion_source.cpp
  src/sim/scene.cpp
  src/sim/simulation_spec.cpp)
target_link_libraries(skeleton_fusion_sim skeleton_fusion_joint_map_file ${YAML_CPP_LIBRARIES})

# --- Evaluation core: ROS-free. Accuracy against ground truth, the paper's Figure 4 and more. -
add_library(skeleton_fusion_eval
  src/eval/truth_track.cpp
  src/eval/percentile.cpp
  src/eval/steadiness_metrics.cpp
  src/eval/accuracy_metrics.cpp
  src/eval/rigid_alignment.cpp
  src/eval/truth_free_figures.cpp
  src/eval/scored_frame.cpp
  src/eval/common_joints.cpp
  src/eval/labelling_recovery.cpp
  src/eval/tracking_metrics.cpp
  src/eval/best_sensor.cpp
  src/eval/latency_search.cpp
  src/eval/json_text.cpp
  src/eval/evaluation_report.cpp
  src/eval/evaluation_session.cpp)
target_link_libraries(skeleton_fusion_eval skeleton_fusion_core)

# --- Rig calibration core: ROS-free. Every sensor's pose from the skeletons (calibrate_rig). --
add_library(skeleton_fusion_calib
  src/calib/sensor_recording.cpp
  src/calib/pairwise_fit.cpp
  src/calib/joint_refinement.cpp
  src/calib/world_frame.cpp
  src/calib/rig_calibration.cpp
  src/calib/calibrated_rig.cpp
  src/calib/calibration_progress.cpp)
target_link_libraries(skeleton_fusion_calib skeleton_fusion_eval skeleton_fusion_sim)

# --- Driver core: ROS-free (NiTE2 loaded at run time with dlopen; depth-only segmentation). --
add_library(skeleton_fusion_driver
  src/driver/depth_user_segmenter.cpp
  src/driver/device_clock.cpp
  src/driver/external_skeleton_labels.cpp
  src/driver/nite2_library.cpp
  src/driver/nite2_user_tracker.cpp
  src/driver/openni2_device.cpp)
target_include_directories(skeleton_fusion_driver SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(skeleton_fusion_driver skeleton_fusion_core ${OPENNI2_LIBRARIES}
  ${CMAKE_DL_LIBS})

# --- Adapters' conversion cores: ROS-free. Other trackers' output as this package's skeletons
# and masks (Azure Kinect body tracking, openni_tracker's TF frames), through joint maps.
add_library(skeleton_fusion_adapters
  src/adapters/azure_kinect_bodies.cpp
  src/adapters/openni_tracker_frames.cpp)
target_link_libraries(skeleton_fusion_adapters skeleton_fusion_joint_map_file)

# --- ROS layer, one library per component ------------------------------------------------------
# What every component shares: message conversions, markers, parameter reading, package files.
add_library(skeleton_fusion_ros_common
  src/ros/conversions.cpp
  src/ros/skeleton_markers.cpp
  src/ros/param_reading.cpp
  src/ros/package_files.cpp
  src/ros/topic_names.cpp
  src/ros/configuration_refusal.cpp)
target_link_libraries(skeleton_fusion_ros_common skeleton_fusion_core ${roscpp_LIBRARIES}
  ${diagnostic_updater_LIBRARIES}
  ${roslib_LIBRARIES})
add_dependencies(skeleton_fusion_ros_common ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

# The fusion (fusion_node, FusionNodelet).
add_library(skeleton_fusion_fusion_ros
  src/ros/fusion_ros.cpp
  src/ros/fusion_params_ros.cpp)
target_link_libraries(skeleton_fusion_fusion_ros skeleton_fusion_ros_common ${tf2_ros_LIBRARIES}
  ${message_filters_LIBRARIES} ${diagnostic_updater_LIBRARIES} ${dynamic_reconfigure_LIBRARIES})

# The live simulator (simulator_node, SimulatorNodelet) and rig_tf_node.
add_library(skeleton_fusion_sim_ros
  src/ros/simulation_messages.cpp
  src/ros/simulator_ros.cpp)
target_link_libraries(skeleton_fusion_sim_ros skeleton_fusion_ros_common skeleton_fusion_sim
  ${tf2_ros_LIBRARIES})

# The live evaluation (evaluation_node).
add_library(skeleton_fusion_eval_ros
  src/ros/evaluation_rows.cpp
  src/ros/evaluation_ros.cpp)
target_link_libraries(skeleton_fusion_eval_ros skeleton_fusion_ros_common skeleton_fusion_eval
  ${tf2_ros_LIBRARIES})

# The Xtion driver (xtion_driver_node, XtionDriverNodelet).
add_library(skeleton_fusion_driver_ros src/ros/xtion_driver_ros.cpp)
target_link_libraries(skeleton_fusion_driver_ros skeleton_fusion_ros_common skeleton_fusion_driver
  ${tf2_ros_LIBRARIES} ${std_srvs_LIBRARIES} ${diagnostic_updater_LIBRARIES})

# The adapters (AzureKinectAdapterNodelet, OpenniTrackerAdapterNodelet).
add_library(skeleton_fusion_adapters_ros
  src/ros/azure_kinect_adapter_ros.cpp
  src/ros/openni_tracker_adapter_ros.cpp)
target_link_libraries(skeleton_fusion_adapters_ros skeleton_fusion_ros_common
  skeleton_fusion_adapters ${tf2_ros_LIBRARIES})

# The bag tools (simulate_rig, fuse_bag, evaluate): rosbag.
add_library(skeleton_fusion_bag_tools
  src/ros/simulation_bag.cpp
  src/ros/bag_fusion.cpp
  src/ros/bag_evaluation.cpp
  src/ros/import_bag.cpp
  src/ros/bag_file.cpp
  src/ros/calibration_bag.cpp)
target_link_libraries(skeleton_fusion_bag_tools skeleton_fusion_sim_ros skeleton_fusion_eval_ros
  skeleton_fusion_calib
  skeleton_fusion_params_file skeleton_fusion_import ${rosbag_LIBRARIES} ${tf2_LIBRARIES})

# --- Nodelets (ten lines each, a library each) and node wrappers ------------------------------
add_library(skeleton_fusion_fusion_nodelet src/nodelets/fusion_nodelet.cpp)
target_link_libraries(skeleton_fusion_fusion_nodelet skeleton_fusion_fusion_ros ${nodelet_LIBRARIES})
add_library(skeleton_fusion_simulator_nodelet src/nodelets/simulator_nodelet.cpp)
target_link_libraries(skeleton_fusion_simulator_nodelet skeleton_fusion_sim_ros ${nodelet_LIBRARIES})
add_library(skeleton_fusion_driver_nodelet src/nodelets/xtion_driver_nodelet.cpp)
target_link_libraries(skeleton_fusion_driver_nodelet skeleton_fusion_driver_ros ${nodelet_LIBRARIES})
add_library(skeleton_fusion_azure_kinect_adapter_nodelet src/nodelets/azure_kinect_adapter_nodelet.cpp)
target_link_libraries(skeleton_fusion_azure_kinect_adapter_nodelet skeleton_fusion_adapters_ros
  ${nodelet_LIBRARIES})
add_library(skeleton_fusion_openni_tracker_adapter_nodelet
  src/nodelets/openni_tracker_adapter_nodelet.cpp)
target_link_libraries(skeleton_fusion_openni_tracker_adapter_nodelet skeleton_fusion_adapters_ros
  ${nodelet_LIBRARIES})

add_executable(fusion_node src/nodes/fusion_node.cpp)
target_link_libraries(fusion_node skeleton_fusion_fusion_ros)
add_executable(simulator_node src/nodes/simulator_node.cpp)
target_link_libraries(simulator_node skeleton_fusion_sim_ros)
# The live rig calibration (calibration_node, calibrate.launch).
add_library(skeleton_fusion_calibration_ros src/ros/calibration_ros.cpp)
target_link_libraries(skeleton_fusion_calibration_ros skeleton_fusion_bag_tools)
add_executable(calibration_node src/nodes/calibration_node.cpp)
target_link_libraries(calibration_node skeleton_fusion_calibration_ros)
add_executable(rig_tf_node src/nodes/rig_tf_node.cpp)
target_link_libraries(rig_tf_node skeleton_fusion_sim_ros)
add_executable(xtion_driver_node src/nodes/xtion_driver_node.cpp)
target_link_libraries(xtion_driver_node skeleton_fusion_driver_ros)
add_executable(evaluation_node src/nodes/evaluation_node.cpp)
target_link_libraries(evaluation_node skeleton_fusion_eval_ros)

# --- Command-line tools ----------------------------------------------------------------------
add_executable(simulate_rig src/tools/simulate_rig.cpp)
target_link_libraries(simulate_rig skeleton_fusion_bag_tools ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(fuse_bag src/tools/fuse_bag.cpp)
target_link_libraries(fuse_bag skeleton_fusion_bag_tools ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(evaluate src/tools/evaluate.cpp)
target_link_libraries(evaluate skeleton_fusion_bag_tools ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(import_skeletons src/tools/import_skeletons.cpp)
target_link_libraries(import_skeletons skeleton_fusion_bag_tools ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(calibrate_rig src/tools/calibrate_rig.cpp)
target_link_libraries(calibrate_rig skeleton_fusion_bag_tools ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(fusion_demo src/tools/fusion_demo.cpp)
target_link_libraries(fusion_demo skeleton_fusion_sim skeleton_fusion_eval
  skeleton_fusion_params_file skeleton_fusion_ros_common ${Boost_PROGRAM_OPTIONS_LIBRARY})
add_executable(fit_joint_sigmas src/tools/fit_joint_sigmas.cpp)
target_link_libraries(fit_joint_sigmas skeleton_fusion_sim skeleton_fusion_ros_common
  ${Boost_PROGRAM_OPTIONS_LIBRARY})

install(TARGETS ${SKELETON_FUSION_LIBRARIES} ${SKELETON_FUSION_NODELETS}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${SKELETON_FUSION_EXECUTABLES}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The user-facing scripts (rosrun skeleton_fusion NAME); evaluate --plot runs plot_accuracy.
catkin_install_python(PROGRAMS scripts/plot_accuracy scripts/benchmark_accuracy
  scripts/benchmark_live DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/package_paths.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- Tests -------------------------------------------------------------------------------------
# Test-only targets (the synthetic scene, the NiTE2 test double, the benchmark, the playback
# test's bag) are built by `catkin_make tests`, never by the default target.
if(CATKIN_ENABLE_TESTING)
  # A small synthetic scene for the core's tests and the benchmark (ROS-free).
  add_library(skeleton_fusion_test_support STATIC EXCLUDE_FROM_ALL test/support/synthetic_scene.cpp)
  target_include_directories(skeleton_fusion_test_support PUBLIC test/support)
  target_link_libraries(skeleton_fusion_test_support skeleton_fusion_core)

  # Core unit tests: no master, no ROS libraries.
  foreach(core_test
      test_skeleton_model test_pinhole_camera test_binary_mask test_silhouette_renderer
      test_observation_model test_dynamic_model test_joint_kalman_filter
      test_skeleton_kalman_filter test_viterbi_smoother test_hypotheses test_fusion_engine
      test_labelling_cues test_hypothesis_scorer
      test_frame_grouper test_person_fusion test_debug_overlay test_recent_samples
      test_joint_frames test_flood_guard test_input_plausibility test_assignment
      test_person_association test_joint_map test_sensor_clock_guard test_capture_thinner)
    catkin_add_gtest(${core_test} test/core/${core_test}.cpp)
    target_link_libraries(${core_test} skeleton_fusion_test_support gtest_main)
  endforeach()
  catkin_add_gtest(test_synthetic_scene test/support/test_synthetic_scene.cpp)
  target_link_libraries(test_synthetic_scene skeleton_fusion_test_support gtest_main)
  # The fusion's parameter keys against config/fusion.yaml and the YAML loader.
  catkin_add_gtest(test_fusion_params_file test/config/test_fusion_params_file.cpp)
  target_link_libraries(test_fusion_params_file skeleton_fusion_params_file gtest_main)
  target_compile_definitions(test_fusion_params_file PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # Joint map files and the importer's core (format files, rows): no master. The KERAAL files
  # are read from ../shared when they are there.
  foreach(import_test test_joint_map_file test_import_format test_recording_reader)
    if(import_test STREQUAL test_joint_map_file)
      catkin_add_gtest(${import_test} test/config/${import_test}.cpp)
    else()
      catkin_add_gtest(${import_test} test/import/${import_test}.cpp)
    endif()
    target_link_libraries(${import_test} skeleton_fusion_import gtest_main)
    target_include_directories(${import_test} PRIVATE test/support)  # temp_dir.h
    target_compile_definitions(${import_test} PRIVATE
      SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # Simulator unit tests: no master. CMU files are read from ../shared when it is there.
  foreach(sim_test test_bvh_loader test_procedural_motion test_rig_config test_depth_renderer
      test_nite_error_model test_rig_simulator test_scene)
    catkin_add_gtest(${sim_test} test/sim/${sim_test}.cpp)
    target_link_libraries(${sim_test} skeleton_fusion_sim skeleton_fusion_test_support gtest_main)
    target_compile_definitions(${sim_test} PRIVATE
      SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # Evaluation core unit tests: hand-made sequences with known answers.
  foreach(eval_test test_truth_track test_accuracy_metrics test_best_sensor test_latency_search
      test_evaluation_report test_evaluation_session test_common_joints test_labelling_recovery
      test_tracking_metrics test_rigid_alignment test_truth_free_figures)
    catkin_add_gtest(${eval_test} test/eval/${eval_test}.cpp)
    target_link_libraries(${eval_test} skeleton_fusion_eval skeleton_fusion_test_support gtest_main)
  endforeach()
  # Rig calibration core on synthetic skeletons (known poses).
  catkin_add_gtest(test_rig_calibration test/calib/test_rig_calibration.cpp)
  target_link_libraries(test_rig_calibration skeleton_fusion_calib gtest_main)
  # Driver core unit tests: no master, no device. A test double of NiTE2's C API, built as
  # libNiTE2.so in a directory of its own, is loaded through the real run-time loading path.
  add_library(fake_nite2 SHARED EXCLUDE_FROM_ALL test/driver/fake_nite2.cpp)
  add_dependencies(tests fake_nite2)
  target_include_directories(fake_nite2 PRIVATE include)
  set_target_properties(fake_nite2 PROPERTIES OUTPUT_NAME NiTE2
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_nite2)
  foreach(driver_test test_depth_user_segmenter test_device_clock test_nite2_library
      test_openni2_device test_external_skeleton_labels)
    catkin_add_gtest(${driver_test} test/driver/${driver_test}.cpp)
    target_link_libraries(${driver_test} skeleton_fusion_driver gtest_main)
  endforeach()
  target_include_directories(test_depth_user_segmenter PRIVATE test/support)  # depth_room.h
  add_dependencies(test_nite2_library fake_nite2)
  target_compile_definitions(test_nite2_library PRIVATE
    FAKE_NITE2_PATH="$<TARGET_FILE:fake_nite2>")

  # Adapters' cores: hand-made markers, index maps and TF frames, the package's joint maps.
  foreach(adapter_test test_azure_kinect_bodies test_openni_tracker_frames)
    catkin_add_gtest(${adapter_test} test/adapters/${adapter_test}.cpp)
    target_link_libraries(${adapter_test} skeleton_fusion_adapters gtest_main)
    target_include_directories(${adapter_test} PRIVATE test/support)  # package_data.h
    target_compile_definitions(${adapter_test} PRIVATE
      SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()

  # ROS layer unit test (message types, no master).
  catkin_add_gtest(test_conversions test/ros/test_conversions.cpp)
  target_link_libraries(test_conversions skeleton_fusion_ros_common gtest_main)
  catkin_add_gtest(test_simulation_bag test/ros/test_simulation_bag.cpp)
  target_link_libraries(test_simulation_bag skeleton_fusion_bag_tools gtest_main)
  target_compile_definitions(test_simulation_bag PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # import_skeletons' bags, on generated files and the KERAAL recordings of ../shared.
  catkin_add_gtest(test_import_bag test/ros/test_import_bag.cpp)
  target_link_libraries(test_import_bag skeleton_fusion_bag_tools gtest_main)
  target_include_directories(test_import_bag PRIVATE test/support)  # temp_dir.h
  target_compile_definitions(test_import_bag PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Real data: the KERAAL Kinect v2 + MoCap recordings of ../shared, imported, fused, evaluated.
  catkin_add_gtest(test_keraal test/ros/test_keraal.cpp)
  target_link_libraries(test_keraal skeleton_fusion_bag_tools gtest_main)
  target_include_directories(test_keraal PRIVATE test/support)  # temp_dir.h
  target_compile_definitions(test_keraal PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Files that are not readable bags: refused saying what and what to do.
  catkin_add_gtest(test_bag_file test/ros/test_bag_file.cpp)
  target_link_libraries(test_bag_file skeleton_fusion_bag_tools gtest_main)
  target_include_directories(test_bag_file PRIVATE test/support)  # temp_dir.h

  catkin_add_gtest(test_bag_fusion test/ros/test_bag_fusion.cpp)
  target_link_libraries(test_bag_fusion skeleton_fusion_bag_tools gtest_main)
  target_compile_definitions(test_bag_fusion PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # calibrate_rig's core on simulated bags: poses against the true rigs, fuse_bag --rig.
  catkin_add_gtest(test_calibrate_rig test/ros/test_calibrate_rig.cpp)
  target_link_libraries(test_calibrate_rig skeleton_fusion_bag_tools gtest_main)
  target_compile_definitions(test_calibrate_rig PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Several people end to end on the built-in scenes (about 20 s).
  catkin_add_gtest(test_several_people test/ros/test_several_people.cpp)
  target_link_libraries(test_several_people skeleton_fusion_bag_tools gtest_main)
  target_compile_definitions(test_several_people PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_bag_evaluation test/ros/test_bag_evaluation.cpp)
  target_link_libraries(test_bag_evaluation skeleton_fusion_bag_tools gtest_main)
  target_compile_definitions(test_bag_evaluation PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Every launch file parses and names what it runs (roslaunch-check).
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch IGNORE_UNSET_ARGS)

  # Graph tests (rostest: a master of their own).
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_simulator_graph test/ros/simulator_graph.test
    test/ros/test_simulator_graph.cpp)
  target_link_libraries(test_simulator_graph ${catkin_LIBRARIES} gtest)
  add_dependencies(test_simulator_graph ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(test_simulator_graph PRIVATE include)
  target_include_directories(test_simulator_graph SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_rostest_gtest(test_fusion_graph test/ros/fusion_graph.test test/ros/test_fusion_graph.cpp)
  target_link_libraries(test_fusion_graph skeleton_fusion_ros_common ${catkin_LIBRARIES} gtest)
  add_rostest(test/ros/fusion_missing_sensor.test DEPENDENCIES test_fusion_graph)
  # A simulated bag for the playback test, written at build time.
  set(PLAYBACK_BAG ${CMAKE_CURRENT_BINARY_DIR}/playback_walk_circle.bag)
  add_custom_command(OUTPUT ${PLAYBACK_BAG}
    COMMAND simulate_rig --motion builtin:walk_circle --duration 20 --output ${PLAYBACK_BAG}
      --rig ${CMAKE_CURRENT_SOURCE_DIR}/config/rig_3_xtion.yaml
      --errors ${CMAKE_CURRENT_SOURCE_DIR}/config/nite_error_model.yaml
    DEPENDS simulate_rig COMMENT "Simulating the playback test's bag")
  add_custom_target(playback_bag DEPENDS ${PLAYBACK_BAG})
  add_dependencies(tests playback_bag)
  configure_file(test/ros/fusion_playback.test.in ${CMAKE_CURRENT_BINARY_DIR}/fusion_playback.test @ONLY)
  add_rostest(${CMAKE_CURRENT_BINARY_DIR}/fusion_playback.test DEPENDENCIES test_fusion_graph playback_bag)
  add_rostest(test/ros/fusion_one_sensor.test DEPENDENCIES test_fusion_graph)
  add_rostest(test/ros/fusion_mixed_rig.test DEPENDENCIES test_fusion_graph)
  add_rostest(test/ros/fusion_two_people.test DEPENDENCIES test_fusion_graph)
  add_rostest(test/ros/fusion_ten_sensors.test DEPENDENCIES test_fusion_graph)
  add_rostest_gtest(test_evaluation_sources test/ros/evaluation_sources.test
    test/ros/test_evaluation_sources.cpp)
  target_link_libraries(test_evaluation_sources skeleton_fusion_eval_ros ${catkin_LIBRARIES} gtest)
  set(FAKE_NITE2_DIR ${CMAKE_CURRENT_BINARY_DIR}/fake_nite2)
  configure_file(test/ros/xtion_driver.test.in ${CMAKE_CURRENT_BINARY_DIR}/xtion_driver.test @ONLY)
  add_rostest_gtest(test_xtion_driver ${CMAKE_CURRENT_BINARY_DIR}/xtion_driver.test
    test/ros/test_xtion_driver.cpp)
  target_link_libraries(test_xtion_driver ${catkin_LIBRARIES} gtest)
  add_dependencies(test_xtion_driver fake_nite2 ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/ros/xtion_driver_without_nite.test DEPENDENCIES test_xtion_driver)
  target_include_directories(test_xtion_driver PRIVATE include)
  configure_file(test/ros/xtion_shared_nite.test.in ${CMAKE_CURRENT_BINARY_DIR}/xtion_shared_nite.test @ONLY)
  add_rostest_gtest(test_xtion_shared_nite ${CMAKE_CURRENT_BINARY_DIR}/xtion_shared_nite.test
    test/ros/test_xtion_shared_nite.cpp)
  target_link_libraries(test_xtion_shared_nite ${catkin_LIBRARIES} gtest)
  add_dependencies(test_xtion_shared_nite fake_nite2 ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(test_xtion_shared_nite PRIVATE include)
  # The adapters on synthetic upstream messages (python test nodes).
  add_rostest(test/ros/azure_kinect_adapter.test
    DEPENDENCIES skeleton_fusion_azure_kinect_adapter_nodelet ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/ros/openni_tracker_adapter.test
    DEPENDENCIES skeleton_fusion_openni_tracker_adapter_nodelet ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/ros/xtion_external_skeletons.test
    DEPENDENCIES skeleton_fusion_openni_tracker_adapter_nodelet skeleton_fusion_driver_nodelet
      ${PROJECT_NAME}_generate_messages_py)
  add_rostest_gtest(test_sensor_loss test/ros/fusion_sensor_loss.test test/ros/test_sensor_loss.cpp)
  target_link_libraries(test_sensor_loss skeleton_fusion_ros_common ${catkin_LIBRARIES} gtest)

  # The fusion nodelet of fusion.launch under load and a flood: about 40 s.
  find_package(bond REQUIRED)
  add_rostest_gtest(test_fault_isolation test/ros/fusion_fault_isolation.test
    test/ros/test_fault_isolation.cpp)
  target_link_libraries(test_fault_isolation ${catkin_LIBRARIES} gtest)
  target_include_directories(test_fault_isolation PRIVATE test/support)  # paced_publishing.h
  add_dependencies(test_fault_isolation ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest_gtest(test_fusion_under_load test/ros/fusion_under_load.test
    test/ros/test_fusion_under_load.cpp)
  target_link_libraries(test_fusion_under_load ${catkin_LIBRARIES} gtest)
  target_include_directories(test_fusion_under_load SYSTEM PRIVATE ${bond_INCLUDE_DIRS})
  target_include_directories(test_fusion_under_load PRIVATE test/support)  # paced_publishing.h
  add_dependencies(test_fusion_under_load ${PROJECT_NAME}_generate_messages_cpp)
  # The live calibration on the simulated rig (about 20 s).
  add_rostest_gtest(test_calibrate_live test/ros/calibrate_live.test test/ros/test_calibrate_live.cpp)
  target_link_libraries(test_calibrate_live skeleton_fusion_calib ${catkin_LIBRARIES} gtest)
  add_dependencies(test_calibrate_live calibration_node)
  add_rostest_gtest(test_two_rigs test/ros/two_rigs.test test/ros/test_two_rigs.cpp)
  target_link_libraries(test_two_rigs skeleton_fusion_ros_common ${catkin_LIBRARIES} gtest)
  add_rostest_gtest(test_bad_configuration test/ros/bad_configuration.test
    test/ros/test_bad_configuration.cpp)
  target_link_libraries(test_bad_configuration skeleton_fusion_ros_common ${catkin_LIBRARIES} gtest)
  add_dependencies(test_bad_configuration fusion_node simulator_node evaluation_node xtion_driver_node
    skeleton_fusion_fusion_nodelet skeleton_fusion_simulator_nodelet)
  # Shutdown while a group is being fused: the nodelet unloaded, fusion_node interrupted.
  add_rostest_gtest(test_fusion_shutdown test/ros/fusion_shutdown.test test/ros/test_fusion_shutdown.cpp)
  target_link_libraries(test_fusion_shutdown ${catkin_LIBRARIES} gtest)
  add_dependencies(test_fusion_shutdown fusion_node skeleton_fusion_fusion_nodelet
    skeleton_fusion_simulator_nodelet ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(test_fusion_shutdown PRIVATE include)
  target_compile_definitions(test_fusion_shutdown PRIVATE FUSION_NODE_PATH="$<TARGET_FILE:fusion_node>")

  # Packaging: catkin_lint, rosrun without a file-system loop, each node's linkage, the tools'
  # command lines, the install space alone (scripts/test runs `catkin_make install` before ctest).
  add_test(NAME packaging_catkin_lint
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_catkin_lint ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME packaging_documented_parameters
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_documented_parameters ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME packaging_rosrun COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_rosrun)
  add_test(NAME packaging_linkage
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_linkage ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
  add_test(NAME packaging_command_lines
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_command_lines ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
  # Malformed files and values, a table of 261 rows (issue 16): about 30 s.
  add_test(NAME packaging_malformed_inputs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_malformed_inputs ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
  add_test(NAME packaging_install_space
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/packaging/check_install_space ${CMAKE_INSTALL_PREFIX}
      ${CMAKE_CURRENT_SOURCE_DIR})

  # The per-frame cost benchmark (scripts/benchmark runs it).
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    # A test-only target, never installed: catkin_lint is told not to look.
    #catkin_lint: skip
    add_executable(bench_fusion EXCLUDE_FROM_ALL test/bench/bench_fusion.cpp)
    target_link_libraries(bench_fusion skeleton_fusion_test_support benchmark::benchmark)
    add_dependencies(tests bench_fusion)
    # The segmenter and the silhouette renderer against OpenCV (docs/benchmarks.md); test-only
    # too, within the skip above.
    add_executable(bench_images EXCLUDE_FROM_ALL test/bench/bench_images.cpp)
    target_link_libraries(bench_images skeleton_fusion_test_support skeleton_fusion_driver
      benchmark::benchmark)
    add_dependencies(tests bench_images)
  else()
    message(WARNING "Google Benchmark (libbenchmark-dev) not found: bench_fusion and bench_images are not built")
  endif()

  # Fuzz targets (replayed here; fuzzed by scripts/test --sanitize), then what the sanitizer job
  # builds: last, as it reads every test registered above. Test-only targets, never installed:
  # catkin_lint is told not to look.
  if(CATKIN_ENABLE_TESTING)
    #catkin_lint: skip
    include(test/fuzz/fuzz_targets.cmake)
    include(test/sanitize/sanitize_checks.cmake)
  endif()
endif()
