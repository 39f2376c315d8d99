cmake_minimum_required(VERSION 3.10)
project(skeleton_fusion)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2_ros tf2_msgs std_msgs sensor_msgs geometry_msgs
  visualization_msgs message_filters rosbag message_generation diagnostic_updater
  dynamic_reconfigure std_srvs)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
pkg_check_modules(OPENNI2 REQUIRED libopenni2)

add_message_files(FILES Skeleton.msg SkeletonArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
generate_dynamic_reconfigure_options(cfg/Fusion.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES skeleton_fusion_core skeleton_fusion_sim skeleton_fusion_eval skeleton_fusion_driver skeleton_fusion_ros
  CATKIN_DEPENDS roscpp nodelet std_msgs sensor_msgs geometry_msgs message_runtime
    diagnostic_updater dynamic_reconfigure
  DEPENDS EIGEN3)

# --- Core: ROS-free. Only this package's headers and Eigen; links no catkin library. ---------
add_library(skeleton_fusion_core
  src/core/skeleton_model.cpp
  src/core/pinhole_camera.cpp
  src/core/binary_mask.cpp
  src/core/silhouette_renderer.cpp
  src/core/observation_model.cpp
  src/core/dynamic_model.cpp
  src/core/joint_kalman_filter.cpp
  src/core/skeleton_kalman_filter.cpp
  src/core/viterbi_smoother.cpp
  src/core/hypotheses.cpp
  src/core/fusion_engine.cpp
  src/core/person_fusion.cpp
  src/core/debug_overlay.cpp
  src/core/recent_samples.cpp
  src/core/synthetic_scene.cpp)
target_include_directories(skeleton_fusion_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(skeleton_fusion_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})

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
  src/sim/simulation_spec.cpp)
target_include_directories(skeleton_fusion_sim SYSTEM PUBLIC ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(skeleton_fusion_sim skeleton_fusion_core ${YAML_CPP_LIBRARIES})

# --- Evaluation core: ROS-free. Accuracy against ground truth, the paper's Figure 4 and more. -
add_library(skeleton_fusion_eval
  src/eval/truth_track.cpp
  src/eval/accuracy_metrics.cpp
  src/eval/best_sensor.cpp
  src/eval/latency_search.cpp
  src/eval/evaluation_report.cpp
  src/eval/evaluation_session.cpp)
target_link_libraries(skeleton_fusion_eval skeleton_fusion_core)

# --- Driver core: ROS-free (NiTE2 loaded at run time with dlopen; depth-only segmentation). --
add_library(skeleton_fusion_driver
  src/driver/depth_user_segmenter.cpp
  src/driver/device_clock.cpp
  src/driver/nite2_library.cpp
  src/driver/nite2_user_tracker.cpp
  src/driver/openni2_device.cpp)
target_include_directories(skeleton_fusion_driver SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(skeleton_fusion_driver skeleton_fusion_core ${OPENNI2_LIBRARIES}
  ${CMAKE_DL_LIBS})

# --- ROS layer: message conversions (the nodelets of later issues build on it). -------------
add_library(skeleton_fusion_ros
  src/ros/conversions.cpp
  src/ros/simulation_messages.cpp
  src/ros/skeleton_markers.cpp
  src/ros/simulation_bag.cpp
  src/ros/simulator_ros.cpp
  src/ros/fusion_params_io.cpp
  src/ros/bag_fusion.cpp
  src/ros/bag_evaluation.cpp
  src/ros/evaluation_ros.cpp
  src/ros/xtion_driver_ros.cpp
  src/ros/fusion_ros.cpp)
target_compile_definitions(skeleton_fusion_ros PRIVATE
  SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(skeleton_fusion_ros PUBLIC include)
target_include_directories(skeleton_fusion_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(skeleton_fusion_ros skeleton_fusion_core skeleton_fusion_sim
  skeleton_fusion_eval skeleton_fusion_driver ${catkin_LIBRARIES})

# --- Nodelets (ten lines each) and node wrappers ----------------------------------------------
add_library(skeleton_fusion_nodelets
  src/nodelets/simulator_nodelet.cpp
  src/nodelets/fusion_nodelet.cpp
  src/nodelets/xtion_driver_nodelet.cpp)
target_link_libraries(skeleton_fusion_nodelets skeleton_fusion_ros)
add_executable(simulator_node src/nodes/simulator_node.cpp)
target_link_libraries(simulator_node skeleton_fusion_ros)
add_executable(fusion_node src/nodes/fusion_node.cpp)
target_link_libraries(fusion_node skeleton_fusion_ros)
add_executable(rig_tf_node src/nodes/rig_tf_node.cpp)
target_link_libraries(rig_tf_node skeleton_fusion_ros)
add_executable(xtion_driver_node src/nodes/xtion_driver_node.cpp)
target_link_libraries(xtion_driver_node skeleton_fusion_ros)
add_executable(evaluation_node src/nodes/evaluation_node.cpp)
target_link_libraries(evaluation_node skeleton_fusion_ros)
add_dependencies(skeleton_fusion_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

# --- Executables -----------------------------------------------------------------------------
add_executable(fusion_demo src/tools/fusion_demo.cpp)
target_link_libraries(fusion_demo skeleton_fusion_ros)
target_compile_definitions(fusion_demo PRIVATE
  SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(fuse_bag src/tools/fuse_bag.cpp)
target_link_libraries(fuse_bag skeleton_fusion_ros)
target_compile_definitions(fuse_bag PRIVATE
  SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(evaluate src/tools/evaluate.cpp)
target_link_libraries(evaluate skeleton_fusion_ros)
target_compile_definitions(evaluate PRIVATE
  SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(simulate_rig src/tools/simulate_rig.cpp)
target_link_libraries(simulate_rig skeleton_fusion_ros)
target_compile_definitions(simulate_rig PRIVATE
  SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_fusion test/bench/bench_fusion.cpp)
  target_link_libraries(bench_fusion skeleton_fusion_core benchmark::benchmark)
else()
  message(WARNING "Google Benchmark (libbenchmark-dev) not found: bench_fusion is not built")
endif()

install(TARGETS skeleton_fusion_core skeleton_fusion_sim skeleton_fusion_eval skeleton_fusion_driver skeleton_fusion_ros
  skeleton_fusion_nodelets simulator_node fusion_node xtion_driver_node rig_tf_node evaluation_node simulate_rig fuse_bag evaluate fusion_demo
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- Tests -------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # Core unit tests: no master, no ROS libraries.
  foreach(core_test
      test_skeleton_model test_pinhole_camera test_binary_mask test_silhouette_renderer
      test_observation_model test_dynamic_model test_joint_kalman_filter
      test_skeleton_kalman_filter test_viterbi_smoother test_hypotheses test_fusion_engine
      test_synthetic_scene test_frame_grouper test_person_fusion
      test_debug_overlay test_recent_samples)
    catkin_add_gtest(${core_test} test/core/${core_test}.cpp)
    target_link_libraries(${core_test} skeleton_fusion_core gtest_main)
  endforeach()
  # Simulator unit tests: no master. CMU files are read from ../shared when it is there.
  foreach(sim_test test_bvh_loader test_procedural_motion test_rig_config test_depth_renderer
      test_nite_error_model test_rig_simulator)
    catkin_add_gtest(${sim_test} test/sim/${sim_test}.cpp)
    target_link_libraries(${sim_test} skeleton_fusion_sim gtest_main)
    target_compile_definitions(${sim_test} PRIVATE
      SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # Evaluation core unit tests: hand-made sequences with known answers.
  foreach(eval_test test_truth_track test_accuracy_metrics test_best_sensor test_latency_search
      test_evaluation_report test_evaluation_session)
    catkin_add_gtest(${eval_test} test/eval/${eval_test}.cpp)
    target_link_libraries(${eval_test} skeleton_fusion_eval gtest_main)
  endforeach()
  # Driver core unit tests: no master, no device. A test double of NiTE2's C API, built as
  # libNiTE2.so in a directory of its own, is loaded through the real run-time loading path.
  add_library(fake_nite2 SHARED test/driver/fake_nite2.cpp)
  target_include_directories(fake_nite2 PRIVATE include)
  set_target_properties(fake_nite2 PROPERTIES OUTPUT_NAME NiTE2
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_nite2)
  foreach(driver_test test_depth_user_segmenter test_device_clock test_nite2_library
      test_openni2_device)
    catkin_add_gtest(${driver_test} test/driver/${driver_test}.cpp)
    target_link_libraries(${driver_test} skeleton_fusion_driver gtest_main)
  endforeach()
  add_dependencies(test_nite2_library fake_nite2)
  target_compile_definitions(test_nite2_library PRIVATE
    FAKE_NITE2_PATH="$<TARGET_FILE:fake_nite2>")

  # ROS layer unit test (message types, no master).
  catkin_add_gtest(test_conversions test/ros/test_conversions.cpp)
  target_link_libraries(test_conversions skeleton_fusion_ros gtest_main)
  catkin_add_gtest(test_simulation_bag test/ros/test_simulation_bag.cpp)
  target_link_libraries(test_simulation_bag skeleton_fusion_ros gtest_main)
  target_compile_definitions(test_simulation_bag PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_bag_fusion test/ros/test_bag_fusion.cpp)
  target_link_libraries(test_bag_fusion skeleton_fusion_ros gtest_main)
  target_compile_definitions(test_bag_fusion PRIVATE
    SKELETON_FUSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_bag_evaluation test/ros/test_bag_evaluation.cpp)
  target_link_libraries(test_bag_evaluation skeleton_fusion_ros gtest_main)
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
  target_link_libraries(test_fusion_graph skeleton_fusion_ros gtest)
  add_rostest(test/ros/fusion_missing_sensor.test DEPENDENCIES test_fusion_graph)
  # A simulated bag for the playback test, written at build time.
  set(PLAYBACK_BAG ${CMAKE_CURRENT_BINARY_DIR}/playback_walk_circle.bag)
  add_custom_command(OUTPUT ${PLAYBACK_BAG}
    COMMAND simulate_rig --motion builtin:walk_circle --duration 20 --output ${PLAYBACK_BAG}
    DEPENDS simulate_rig COMMENT "Simulating the playback test's bag")
  add_custom_target(playback_bag ALL DEPENDS ${PLAYBACK_BAG})
  configure_file(test/ros/fusion_playback.test.in ${CMAKE_CURRENT_BINARY_DIR}/fusion_playback.test @ONLY)
  add_rostest(${CMAKE_CURRENT_BINARY_DIR}/fusion_playback.test DEPENDENCIES test_fusion_graph playback_bag)
  add_rostest(test/ros/fusion_one_sensor.test DEPENDENCIES test_fusion_graph)
  add_rostest(test/ros/fusion_ten_sensors.test DEPENDENCIES test_fusion_graph)
  add_rostest_gtest(test_evaluation_sources test/ros/evaluation_sources.test
    test/ros/test_evaluation_sources.cpp)
  target_link_libraries(test_evaluation_sources skeleton_fusion_ros gtest)
  set(FAKE_NITE2_DIR ${CMAKE_CURRENT_BINARY_DIR}/fake_nite2)
  configure_file(test/ros/xtion_driver.test.in ${CMAKE_CURRENT_BINARY_DIR}/xtion_driver.test @ONLY)
  add_rostest_gtest(test_xtion_driver ${CMAKE_CURRENT_BINARY_DIR}/xtion_driver.test
    test/ros/test_xtion_driver.cpp)
  target_link_libraries(test_xtion_driver ${catkin_LIBRARIES} gtest)
  add_dependencies(test_xtion_driver fake_nite2 ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/ros/xtion_driver_without_nite.test DEPENDENCIES test_xtion_driver)
  target_include_directories(test_xtion_driver PRIVATE include)
  add_rostest_gtest(test_sensor_loss test/ros/fusion_sensor_loss.test test/ros/test_sensor_loss.cpp)
  target_link_libraries(test_sensor_loss skeleton_fusion_ros gtest)
endif()
