# Warnings for lrodom's own targets (not for third-party headers, which come in as SYSTEM).
function(lrodom_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(LRODOM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
