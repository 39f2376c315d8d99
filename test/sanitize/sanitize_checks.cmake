# What `scripts/test --sanitize` builds and runs in its sanitizer workspace (docs/testing.md):
# every gtest that needs no master (catkin_add_gtest, whatever file registered it), the tools,
# the fuzz targets and the tools' malformed-input check; no nodelet, node or rostest (an
# instrumented nodelet library cannot be loaded by Debian's uninstrumented nodelet manager).
# Included at the end of CMakeLists.txt's tests, when every test is registered.
add_test(NAME tools_on_malformed_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/sanitize/check_tools_on_malformed_input
    ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME} ${CMAKE_CURRENT_SOURCE_DIR})

# sanitize_core_checks (scripts/test --sanitize --core, when CI lacks the time for the whole):
# the ROS-free part only, its tests labelled ros_free: the gtests that link neither the ROS
# layer nor the bag tools, and the fuzz targets of the ROS-free loaders.
set(sanitize_tools simulate_rig fuse_bag evaluate import_skeletons calibrate_rig fusion_demo
  fit_joint_sigmas)
add_custom_target(sanitize_checks)
add_custom_target(sanitize_core_checks)
add_dependencies(sanitize_core_checks fake_nite2 fuzz_bvh fuzz_rig_config fuzz_fusion_params)
add_dependencies(sanitize_checks sanitize_core_checks ${sanitize_tools} fuzz_conversions)
foreach(fuzz_target bvh rig_config fusion_params)
  set_property(TEST fuzz_replay_${fuzz_target} APPEND PROPERTY LABELS ros_free)
  if(SKELETON_FUSION_LIBFUZZER)
    set_property(TEST fuzz_${fuzz_target} APPEND PROPERTY LABELS ros_free)
  endif()
endforeach()
get_property(registered_tests DIRECTORY PROPERTY TESTS)
foreach(registered_test ${registered_tests})
  # catkin_add_gtest's tests are _ctest_<package>_gtest_<target>; rostests' are ..._rostest_...
  if(registered_test MATCHES "^_ctest_${PROJECT_NAME}_gtest_(.+)$")
    set(gtest_target ${CMAKE_MATCH_1})
    add_dependencies(sanitize_checks ${gtest_target})
    get_target_property(gtest_libraries ${gtest_target} LINK_LIBRARIES)
    if(NOT gtest_libraries MATCHES "skeleton_fusion_(ros_common|bag_tools|[a-z_]*_ros)(;|$)")
      add_dependencies(sanitize_core_checks ${gtest_target})
      set_property(TEST ${registered_test} APPEND PROPERTY LABELS ros_free)
    endif()
  endif()
endforeach()
