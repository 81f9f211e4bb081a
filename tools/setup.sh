# Sourced by tools/test and tools/reproduce: installs the Debian 12 packages
# vfsim needs (only the missing ones) and configures and builds a tree.
# Needs $VFSIM_ROOT set to the checkout.

# What the project builds with. Keep README.md's list in step with this one.
VFSIM_PACKAGES=(
  g++ make cmake        # toolchain
  ccache                # vfsim_build compiles through it: a second clone's builds come from the cache
  libeigen3-dev         # controller/: the laws
  libgtest-dev          # tests/
  libbenchmark-dev      # tests/bench/
  libmujoco-dev         # sim/: MuJoCo 2.2.2
  libfcl-dev            # sim/mesh_region: distances to anatomy's meshes (FCL 0.7)
  libqhull-dev          # named by libmujoco-dev's CMake config, not pulled in by it
  libgl-dev libglx-dev libopengl-dev  # its find_dependency(OpenGL), likewise
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev  # tools/: scenarios, CLI, summaries
  libnlopt-cxx-dev      # tools/: vfsim calibrate (BOBYQA, Nelder-Mead)
  libosmesa6-dev liblodepng-dev  # sim/: offscreen rendering (OSMesa, opened at run time) and PNG
  ffmpeg                # videos: H.264 MP4 through a pipe; ffprobe for the tests
  libmujoco-samples     # tests/bench/: MuJoCo's record.cc, the rendering baseline
  clang libclang-rt-14-dev  # tools/test: libFuzzer and its sanitizer runtimes
  python3-jsonschema python3-yaml  # tests/: scenarios/vfsim.schema.json checked by a real validator
  parallel              # tools/cluster/: the GNU parallel recipe, run for real by the tests (3 local shards)
  pybind11-dev python3-dev python3-numpy  # python/: the vfsim module for /usr/bin/python3, ticks as NumPy arrays
  python3-pandas        # python/: ticks as a DataFrame (optional for users; the tests cover it with and without)
  python3-statsmodels python3-scipy  # vfsim study analyze/power: tools/study_analyze.py (mixed models, tests)
  libglfw3-dev          # tools/live/: vfsim live's window
  libsdl2-dev           # tools/live/: its gamepad device (SDL2 game controllers; the tests use its virtual joystick)
  libspnav-dev          # tools/live/: its SpaceMouse device (through spacenavd; the tests stand in for the daemon)
  xvfb xauth xdotool    # tests/cli/live_test.sh: the window under a virtual X server, driven by a scripted mouse
)

vfsim_install_packages() {
  local missing=() p
  for p in "${VFSIM_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  if [[ $(id -u) != 0 ]]; then
    echo "vfsim: missing Debian packages: ${missing[*]}" >&2
    echo "vfsim: run as root, or: sudo apt-get install ${missing[*]}" >&2
    return 1
  fi
  echo "vfsim: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# vfsim_build DIR [cmake -D options...]: configure and build into $VFSIM_ROOT/DIR.
# With ccache installed it compiles through it, paths taken relative to the
# checkout (CCACHE_BASEDIR), so that a fresh clone elsewhere hits the cache;
# -g builds would also hash their build folder, which differs per clone
# (CCACHE_NOHASHDIR; their debug info then names the first clone's folder).
# Only tools/scenario/source_dir.cc and tests/source_tree.cc carry the
# checkout's path, and miss.
# $VFSIM_BUILD_TARGET: build only those targets, space-separated (what the pass runs).
vfsim_build() {
  local dir="$VFSIM_ROOT/$1"
  shift
  local launcher=()
  if command -v ccache > /dev/null; then
    # In the launcher, not the environment: a later `cmake --build DIR` by
    # hand compiles the same way and keeps the cache valid for other clones.
    launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=env;CCACHE_BASEDIR=$VFSIM_ROOT;CCACHE_NOHASHDIR=1;ccache")
  fi
  cmake -S "$VFSIM_ROOT" -B "$dir" -DVFSIM_WERROR=ON "${launcher[@]}" "$@" >/dev/null
  local targets=()
  read -ra targets <<< "${VFSIM_BUILD_TARGET:-}"
  cmake --build "$dir" -j "$(nproc)" ${targets[@]:+--target "${targets[@]}"}
}

# vfsim_phase TEXT: "== [m:ss] TEXT", the time since the script started
# (what the README's quoted times are read from).
vfsim_phase() {
  printf '== [%d:%02d] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*"
}
