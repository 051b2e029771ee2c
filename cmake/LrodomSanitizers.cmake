# Sanitizers apply to everything built in this tree, so libraries and tests agree on the runtime.
if(LRODOM_SANITIZE)
  add_compile_options(-fsanitize=${LRODOM_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LRODOM_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # g++ 12 reports members of a std::variant alternative as maybe-uninitialized when copying
    # the variant in an instrumented build (a known false positive); the optimised build keeps
    # the warning.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(LRODOM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LRODOM_FUZZ needs clang (configure with CXX=clang++ CC=clang)")
  endif()
  # Libraries get coverage instrumentation; only the fuzz executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
