# lrodomd's topics read by a second DDS vendor, eProsima Fast DDS (Debian's libfastrtps-dev and
# fastddsgen), with types that fastddsgen generates from the same ROS 2 IDL. Where either is
# missing the test is there and skips, saying so.
find_program(LRODOM_FASTDDSGEN fastddsgen)
find_package(fastrtps QUIET)
find_package(fastcdr QUIET)

if(LRODOM_FASTDDSGEN AND fastrtps_FOUND AND fastcdr_FOUND)
  set(types_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds_types)
  set(types_sources "")
  foreach(idl ${LRODOM_IDL_FILES})
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND types_sources ${types_dir}/${name}.cxx ${types_dir}/${name}PubSubTypes.cxx)
  endforeach()
  # -cs: IDL is case-insensitive, so without it a member pose_ clashes with the type Pose_.
  add_custom_command(
    OUTPUT ${types_sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${types_dir}
    COMMAND ${LRODOM_FASTDDSGEN} -cs -replace -I ${PROJECT_SOURCE_DIR}/idl -d ${types_dir}
            ${LRODOM_IDL_FILES} > ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen.log
    DEPENDS ${LRODOM_IDL_FILES}
    COMMENT "fastddsgen: ROS 2 message types for the Fast DDS subscriber")
  # Generated code: not held to the project's warnings.
  add_library(lrodom_fastdds_types STATIC ${types_sources})
  target_include_directories(lrodom_fastdds_types PUBLIC ${types_dir})
  target_link_libraries(lrodom_fastdds_types PUBLIC fastrtps fastcdr)

  add_executable(fastdds_subscriber fastdds_subscriber.cpp)
  target_link_libraries(fastdds_subscriber PRIVATE lrodom_fastdds_types lrodom_eval)
  lrodom_target_warnings(fastdds_subscriber)

  add_executable(test_interop test_fastdds_interop.cpp)
  target_link_libraries(test_interop PRIVATE lrodom_sim_runner lrodom_sim_scenario lrodom_sim_labels
                        lrodom_eval GTest::gtest_main)
  target_compile_definitions(test_interop PRIVATE LRODOMD_PATH="$<TARGET_FILE:lrodomd>"
                             FASTDDS_SUBSCRIBER_PATH="$<TARGET_FILE:fastdds_subscriber>")
  add_dependencies(test_interop lrodomd fastdds_subscriber)
  lrodom_target_warnings(test_interop)
  gtest_discover_tests(test_interop DISCOVERY_MODE PRE_TEST
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 600)
else()
  add_test(NAME FastDdsInterop.SkippedWithoutFastDds
           COMMAND sh -c "echo 'SKIP: eProsima Fast DDS is not installed (Debian packages libfastrtps-dev and fastddsgen; tools/setup.sh installs them)'; exit 77")
  set_tests_properties(FastDdsInterop.SkippedWithoutFastDds PROPERTIES SKIP_RETURN_CODE 77)
endif()
