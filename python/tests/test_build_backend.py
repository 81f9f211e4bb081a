"""The pip build backend (python/_build_backend/vfsim_build.py) builds each
checkout in its own folder and never packages another checkout's C++: a
build folder configured from elsewhere is refused when the user named it and
replaced when it is the backend's own temporary one."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "_build_backend"))
import vfsim_build  # noqa: E402


def _configure(build, source):
    os.makedirs(build, exist_ok=True)
    with open(os.path.join(build, "CMakeCache.txt"), "w") as f:
        f.write("# a CMake cache\nCMAKE_HOME_DIRECTORY:INTERNAL=%s\nCMAKE_BUILD_TYPE:STRING=Release\n" % source)
        f.write("keep-me\n")


class BuildFolder(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.a = os.path.join(self.tmp.name, "clone-a")
        self.b = os.path.join(self.tmp.name, "clone-b")
        os.makedirs(self.a)
        os.makedirs(self.b)

    def tearDown(self):
        self.tmp.cleanup()

    def test_two_checkouts_build_in_two_folders(self):
        self.assertNotEqual(vfsim_build.build_dir(self.a), vfsim_build.build_dir(self.b))
        self.assertEqual(vfsim_build.build_dir(self.a), vfsim_build.build_dir(self.a + "/."))

    def test_a_folder_configured_from_this_checkout_is_reused(self):
        build = os.path.join(self.tmp.name, "build")
        _configure(build, self.a)
        self.assertEqual(vfsim_build.usable_build(build, root=self.a, given=True), build)
        self.assertTrue(os.path.exists(os.path.join(build, "CMakeCache.txt")))

    def test_another_checkouts_folder_named_by_the_user_is_refused_naming_both(self):
        build = os.path.join(self.tmp.name, "build")
        _configure(build, self.a)
        with self.assertRaises(RuntimeError) as e:
            vfsim_build.usable_build(build, root=self.b, given=True)
        self.assertIn(os.path.realpath(self.a), str(e.exception))
        self.assertIn(os.path.realpath(self.b), str(e.exception))
        self.assertTrue(os.path.exists(os.path.join(build, "CMakeCache.txt")), "a user's folder is never cleared")

    def test_another_checkouts_temporary_folder_is_built_afresh(self):
        build = os.path.join(self.tmp.name, "build")
        _configure(build, self.a)
        self.assertEqual(vfsim_build.usable_build(build, root=self.b, given=False), build)
        self.assertFalse(os.path.exists(os.path.join(build, "CMakeCache.txt")))


if __name__ == "__main__":
    unittest.main()
