#!/usr/bin/env bash
# The installed package's components ask only for what they need
# (cmake/vfsimConfig.cmake.in). Against a package installed in PREFIX:
# - examples/custom_law's plugin builds with find_package(vfsim COMPONENTS
#   plugin), every other dependency's package disabled and its headers
#   poisoned (an #error ahead of the real one on the include path), so a
#   plugin header that included yaml-cpp, MuJoCo, JSON or GL would fail;
# - the default find_package(vfsim) fails the same way (the disabling bites),
#   and a file including schema.h (YAML) fails to compile (the poison bites);
# - `experiment` is found without GLFW and SDL2; `live` is not;
# - an unknown component is refused, naming the allowed ones.
# Usage: components_test.sh PREFIX SOURCE_DIR SCRATCH
set -uo pipefail
prefix=$1 root=$2 scratch=$3
fail=0
poison="$scratch/poison"
for h in yaml-cpp/yaml.h mujoco/mujoco.h nlohmann/json.hpp GLFW/glfw3.h SDL2/SDL.h SDL.h nlopt.hpp lodepng.h; do
  mkdir -p "$(dirname "$poison/$h")"
  echo "#error \"$h included: a plugin's headers need Eigen alone\"" > "$poison/$h"
done
# Every package a plugin must not need, disabled for find_package.
no_deps=()
for p in mujoco yaml-cpp nlohmann_json glfw3 SDL2 NLopt Threads; do no_deps+=("-DCMAKE_DISABLE_FIND_PACKAGE_$p=ON"); done

configure() {  # configure NAME SOURCE [cmake args...]: 0 if it configures and builds
  local name=$1 src=$2; shift 2
  cmake -S "$src" -B "$scratch/$name" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "$@" \
    > "$scratch/$name.log" 2>&1 && cmake --build "$scratch/$name" -j 2 >> "$scratch/$name.log" 2>&1
}
expect() {  # expect ok|fails WHAT NAME SOURCE [cmake args...]
  local want=$1 what=$2; shift 2
  if configure "$@"; then got=ok; else got=fails; fi
  if [[ $got == "$want" ]]; then
    echo "ok: $what"
  else
    echo "FAIL: $what (it $got; $scratch/$1.log:)"; tail -15 "$scratch/$1.log"; fail=1
  fi
}

expect ok "the example's plugin builds with vfsim's plugin component, Eigen and nothing else" \
  plugin_only "$root/examples/custom_law" -DSPRING_PLUGIN_ONLY=ON "${no_deps[@]}" "-DCMAKE_CXX_FLAGS=-I$poison"
if [[ -f $scratch/plugin_only/libspring_to_path_plugin.so ]]; then
  echo "ok: it is a plugin: $(cd "$scratch/plugin_only" && ls libspring_to_path_plugin.so)"
else
  echo "FAIL: no libspring_to_path_plugin.so was built"; fail=1
fi
expect fails "the whole package is not found with those packages disabled" \
  whole "$root/examples/custom_law" "${no_deps[@]}"

mkdir -p "$scratch/yaml_header"
cat > "$scratch/yaml_header/CMakeLists.txt" << 'EOF'
cmake_minimum_required(VERSION 3.18)
project(yaml_header LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vfsim REQUIRED COMPONENTS plugin)
file(WRITE ${CMAKE_BINARY_DIR}/schema.cc "#include \"tools/scenario/schema.h\"\n")
add_library(yaml_header MODULE ${CMAKE_BINARY_DIR}/schema.cc)
target_link_libraries(yaml_header PRIVATE vfsim::plugin)
EOF
expect fails "the poison bites: schema.h (the YAML reader's archive) does not compile against it" \
  yaml_header "$scratch/yaml_header" "${no_deps[@]}" "-DCMAKE_CXX_FLAGS=-I$poison"

mkdir -p "$scratch/components"
cat > "$scratch/components/CMakeLists.txt" << 'EOF'
cmake_minimum_required(VERSION 3.18)
project(components LANGUAGES CXX)
find_package(vfsim REQUIRED COMPONENTS ${WANT})
foreach(t ${TARGETS})
  if(NOT TARGET vfsim::${t})
    message(FATAL_ERROR "no vfsim::${t}")
  endif()
endforeach()
EOF
expect ok "experiment is found without GLFW and SDL2" \
  experiment "$scratch/components" -DWANT=experiment "-DTARGETS=experiment;scenario;sim;controller" \
  -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON
expect fails "live is not found without SDL2" \
  live "$scratch/components" -DWANT=live -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON
expect ok "live is found when SDL2 and GLFW are" live_ok "$scratch/components" -DWANT=live "-DTARGETS=live;experiment"
expect fails "an unknown component is refused" unknown "$scratch/components" -DWANT=no_such_part
if grep -q "has no component 'no_such_part' (allowed: controller, plugin" "$scratch/unknown.log"; then
  echo "ok: the refusal names the component and the allowed ones"
else
  echo "FAIL: the unknown component's message"; cat "$scratch/unknown.log"; fail=1
fi
exit $fail
