# What `scripts/test --sanitize` builds and runs in its sanitizer workspace (docs/testing.md):
# every gtest that needs no master (catkin_add_gtest, whatever file registered it), the tools,
# the fuzz targets and the tools' malformed-input check; no nodelet, node or rostest (an
# instrumented nodelet library cannot be loaded by Debian's uninstrumented nodelet manager).
# Included at the end of CMakeLists.txt's tests, when every test is registered.
add_test(NAME tools_on_malformed_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/sanitize/check_tools_on_malformed_input
    ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME} ${CMAKE_CURRENT_SOURCE_DIR})

set(sanitize_tools simulate_rig fuse_bag evaluate import_skeletons calibrate_rig fusion_demo
  fit_joint_sigmas)
add_custom_target(sanitize_checks)
add_dependencies(sanitize_checks ${sanitize_tools} fake_nite2 fuzz_bvh fuzz_rig_config
  fuzz_fusion_params fuzz_conversions)
get_property(registered_tests DIRECTORY PROPERTY TESTS)
foreach(registered_test ${registered_tests})
  # catkin_add_gtest's tests are _ctest_<package>_gtest_<target>; rostests' are ..._rostest_...
  if(registered_test MATCHES "^_ctest_${PROJECT_NAME}_gtest_(.+)$")
    add_dependencies(sanitize_checks ${CMAKE_MATCH_1})
  endif()
endforeach()
