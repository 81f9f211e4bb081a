# Run at every build (tools/scenario/CMakeLists.txt): writes OUT, the commit the
# program is built from, and touches it only when that changed. That is the
# last commit of everything but results/ (what the program writes does not
# make another program): results regenerated at a code commit and committed
# on their own name the code commit, and a clean clone of the results commit
# reproduces them byte for byte. "-dirty" when tracked files outside results/
# differ from it; "unknown" outside a git checkout.
execute_process(COMMAND git -C "${SRC}" log -1 --format=%H -- . ":(exclude)results"
                RESULT_VARIABLE rc OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(rc EQUAL 0 AND commit)
  execute_process(COMMAND git -C "${SRC}" status --porcelain --untracked-files=no -- . ":(exclude)results"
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
