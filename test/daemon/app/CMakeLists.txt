add_executable(test_daemon_app test_lrodomd_cli.cpp)
target_link_libraries(test_daemon_app PRIVATE lrodom_sim_runner lrodom_sim_scenario lrodom_sim_labels
                      GTest::gtest_main)
target_compile_definitions(test_daemon_app PRIVATE LRODOMD_PATH="$<TARGET_FILE:lrodomd>"
                           LRODOM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
add_dependencies(test_daemon_app lrodomd)
lrodom_target_warnings(test_daemon_app)
gtest_discover_tests(test_daemon_app DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 600)

# systemd's notify protocol against a fake manager socket.
add_executable(test_daemon_systemd test_systemd_notifier.cpp)
target_link_libraries(test_daemon_systemd PRIVATE lrodom_daemon_app GTest::gtest_main)
lrodom_target_warnings(test_daemon_systemd)
gtest_discover_tests(test_daemon_systemd DISCOVERY_MODE PRE_TEST)

# What DDS subscribers of lrodomd receive, through lrodom-echo.
add_executable(test_daemon_dds_output test_lrodomd_dds.cpp)
target_link_libraries(test_daemon_dds_output PRIVATE lrodom_sim_runner lrodom_sim_scenario
                      lrodom_sim_labels lrodom_eval GTest::gtest_main)
target_compile_definitions(test_daemon_dds_output PRIVATE LRODOMD_PATH="$<TARGET_FILE:lrodomd>"
                           LRODOM_ECHO_PATH="$<TARGET_FILE:lrodom-echo>")
add_dependencies(test_daemon_dds_output lrodomd lrodom-echo)
lrodom_target_warnings(test_daemon_dds_output)
gtest_discover_tests(test_daemon_dds_output DISCOVERY_MODE PRE_TEST
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 600)

# lrodomd live on UDP through a veth pair; needs root, iproute2 and tcpreplay, else skips (77).
add_test(NAME daemon_app.live_veth
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_veth_test.sh $<TARGET_FILE:lrodomd>
                 $<TARGET_FILE:lrodom-sim>)
set_tests_properties(daemon_app.live_veth PROPERTIES LABELS root SKIP_RETURN_CODE 77 TIMEOUT 240)
