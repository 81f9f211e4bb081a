"""A PEP 517 build backend for vfsim's Python package, standard library only.

Debian 12 has no scikit-build-core and the machines here reach no package
index, so this backend builds the wheel itself: CMake configures the whole
repository (the parent of python/) in Release with the Python module on and
the tests off, builds the module, and the wheel holds vfsim/__init__.py, the
extension and the models (found by the package through $VFSIM_MODELS).

$VFSIM_PIP_BUILD_DIR: an existing CMake build of this checkout to reuse
(tools/test passes its own); otherwise a build folder under the system's
temporary directory named by the checkout's path, kept between installs so
that rebuilds are incremental. A build folder is reused only when its
CMakeCache.txt was configured from this checkout; one configured from another
is refused (VFSIM_PIP_BUILD_DIR) or replaced (the temporary one), never used,
so a wheel holds its own checkout's C++. The build goes through ccache when
it is installed; `pip install -v ./python` shows its progress.
"""
import base64
import hashlib
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON_DIR = os.path.dirname(HERE)
ROOT = os.path.dirname(PYTHON_DIR)


def _version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(vfsim VERSION ([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("vfsim_build: no `project(vfsim VERSION ...)` in " + os.path.join(ROOT, "CMakeLists.txt"))
    return m.group(1)


def _tag():
    impl = "cp%d%d" % sys.version_info[:2]
    plat = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return impl, impl, plat


def _metadata():
    return ("Metadata-Version: 2.1\nName: vfsim\nVersion: %s\n"
            "Summary: Virtual-fixture admittance control of a simulated PA10-6C\n"
            "Requires-Python: >=3.9\nRequires-Dist: numpy\n" % _version())


def build_dir(root=ROOT):
    """The temporary build folder of the checkout at `root`: one per checkout."""
    key = hashlib.sha256(os.path.realpath(root).encode()).hexdigest()[:16]
    return os.path.join(tempfile.gettempdir(), "vfsim-pip-build-" + key)


def configured_from(build):
    """The source folder a CMake build folder was configured from, or None."""
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                if line.startswith("CMAKE_HOME_DIRECTORY:"):
                    return os.path.realpath(line.split("=", 1)[1].strip())
    except FileNotFoundError:
        return None
    return None


def usable_build(build, root=ROOT, given=False):
    """`build` if it is empty or this checkout's; another checkout's is
    refused when the user named it, cleared when it is our temporary one."""
    source = configured_from(build)
    if source is None or source == os.path.realpath(root):
        return build
    if given:
        raise RuntimeError("vfsim_build: VFSIM_PIP_BUILD_DIR=%s was configured from %s, not from this checkout (%s);"
                           " name this checkout's build, or unset it" % (build, source, os.path.realpath(root)))
    print("vfsim_build: %s was configured from %s; building afresh" % (build, source), file=sys.stderr)
    shutil.rmtree(build)
    return build


def _build_module():
    given = os.environ.get("VFSIM_PIP_BUILD_DIR")
    build = usable_build(given or build_dir(), given=bool(given))
    cmake = shutil.which("cmake")
    if not cmake:
        raise RuntimeError("vfsim_build: cmake is missing (Debian: apt-get install cmake; tools/setup.sh lists the rest)")
    print("vfsim_build: building the extension in " + build, file=sys.stderr)
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        args = [cmake, "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DVFSIM_PYTHON=ON",
                "-DBUILD_TESTING=OFF", "-DPython3_EXECUTABLE=" + sys.executable]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(args, check=True, stdout=sys.stderr)
    jobs = str(len(os.sched_getaffinity(0)))
    subprocess.run([cmake, "--build", build, "--target", "vfsim_python", "-j", jobs], check=True, stdout=sys.stderr)
    package = os.path.join(build, "python", "vfsim")
    ext = [f for f in os.listdir(package) if f.startswith("_vfsim") and f.endswith(".so")]
    if len(ext) != 1:
        raise RuntimeError("vfsim_build: expected one _vfsim*.so in %s, found %s" % (package, ext))
    return os.path.join(package, ext[0])


def _record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (arcname, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    name = "vfsim-%s.dist-info" % _version()
    os.makedirs(os.path.join(metadata_directory, name), exist_ok=True)
    with open(os.path.join(metadata_directory, name, "METADATA"), "w") as f:
        f.write(_metadata())
    return name


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    version = _version()
    extension = _build_module()
    files = [("vfsim/__init__.py", os.path.join(PYTHON_DIR, "vfsim", "__init__.py")),
             ("vfsim/" + os.path.basename(extension), extension)]
    models = os.path.join(ROOT, "models")
    for dirpath, _, names in sorted(os.walk(models)):
        for n in sorted(names):
            full = os.path.join(dirpath, n)
            files.append(("vfsim/models/" + os.path.relpath(full, models).replace(os.sep, "/"), full))
    impl, abi, plat = _tag()
    wheel_name = "vfsim-%s-%s-%s-%s.whl" % (version, impl, abi, plat)
    info = "vfsim-%s.dist-info" % version
    record = []
    with zipfile.ZipFile(os.path.join(wheel_directory, wheel_name), "w", zipfile.ZIP_DEFLATED) as whl:
        def add(arcname, data):
            whl.writestr(arcname, data)
            record.append(_record_line(arcname, data))
        for arcname, path in files:
            with open(path, "rb") as f:
                add(arcname, f.read())
        add(info + "/METADATA", _metadata().encode())
        add(info + "/WHEEL", ("Wheel-Version: 1.0\nGenerator: vfsim_build\nRoot-Is-Purelib: false\nTag: %s-%s-%s\n"
                              % (impl, abi, plat)).encode())
        record.append(info + "/RECORD,,")
        whl.writestr(info + "/RECORD", "\n".join(record) + "\n")
    return wheel_name
