# Run at every build (tools/scenario/CMakeLists.txt): writes OUT, the commit the
# program is built from, and touches it only when that changed. "-dirty" when
# tracked files differ from the commit; "unknown" outside a git checkout.
execute_process(COMMAND git -C "${SRC}" rev-parse HEAD RESULT_VARIABLE rc OUTPUT_VARIABLE commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(rc EQUAL 0 AND commit)
  execute_process(COMMAND git -C "${SRC}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes ERROR_QUIET)
  if(changes)
    string(APPEND commit "-dirty")
  endif()
else()
  set(commit "unknown")
endif()
file(WRITE "${OUT}.new" "// Generated at build time by cmake/build_info.cmake.\n"
     "#include \"tools/scenario/build_info.h\"\n"
     "const char* vfsim::GitCommit() { return \"${commit}\"; }\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUT}.new" "${OUT}")
file(REMOVE "${OUT}.new")
