# Warning and sanitizer flags shared by every target of the project.
add_library(corridor_warnings INTERFACE)
target_compile_options(corridor_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CORRIDOR_WERROR)
  target_compile_options(corridor_warnings INTERFACE -Werror)
endif()

if(CORRIDOR_SANITIZE_THREAD AND (CORRIDOR_SANITIZE OR CORRIDOR_FUZZ))
  message(FATAL_ERROR "ThreadSanitizer cannot be combined with AddressSanitizer or the fuzz build")
endif()

if(CORRIDOR_SANITIZE)
  # Applied globally so that every object, test and tool shares one runtime.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CORRIDOR_SANITIZE_THREAD)
  # Global for the same reason: one TSan runtime, and every access of ours instrumented.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(CORRIDOR_FUZZ)
  # libFuzzer ships with clang only. Every object gets coverage counters and ASan+UBSan; only the
  # fuzz executable links libFuzzer's main (-fsanitize=fuzzer, in tests/fuzz).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CORRIDOR_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
