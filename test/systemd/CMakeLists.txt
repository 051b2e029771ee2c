# The systemd unit as configured for installation, checked by systemd's own tools (skips where
# systemd-analyze is missing), and the install layout.
add_test(NAME systemd.unit_verify_and_security
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_unit.sh
                 ${PROJECT_BINARY_DIR}/systemd/lrodomd.service)
set_tests_properties(systemd.unit_verify_and_security PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

add_test(NAME install.layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh
                                     ${PROJECT_BINARY_DIR})
set_tests_properties(install.layout PROPERTIES TIMEOUT 120)
