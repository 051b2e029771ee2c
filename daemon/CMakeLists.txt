add_subdirectory(config)
# The fuzz build needs only the libraries its targets link (the runtime links tools/eval's TUM
# writer, which that build leaves out).
if(NOT LRODOM_FUZZ)
  add_subdirectory(dds)
  add_subdirectory(runtime)
  add_subdirectory(app)
endif()
