"""The Python package as a researcher uses it: scenarios, runs, ticks as NumPy
arrays and DataFrames, sweeps, and a law written in Python in the 200 Hz loop.
Run: PYTHONPATH=BUILD/python /usr/bin/python3 -m unittest discover -s python/tests
(VFSIM and VFSIM_SOURCE name the program and the checkout; tools/test sets them)."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np

import vfsim

SRC = os.environ.get("VFSIM_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
VFSIM = os.environ.get("VFSIM", os.path.join(SRC, "build", "vfsim"))
TRANSLATIONAL = os.path.join(SRC, "scenarios", "paper", "translational.yaml")

# The custom-law example's scenario without its C++ law: the TCP starts 5 mm
# below the line fixture (along base y), the hand strokes along it.
SPRING = textwrap.dedent("""\
    duration_s: 4
    start:
      tcp: {p_mm: [621, 0, 543], rpy_deg: [-90, 0, -90]}
    fixture:
      units:
        - {kind: linear, frame: base, direction: [0, 1, 0]}
    hand:
      script:
        - hold: {duration_s: 0.5}
        - stroke: {direction: [0, 1, 0], amplitude_mm: 40, speed_mps: 0.04}
    """)


class SpringLaw(vfsim.Controller):
    """Guidance along the fixture (Eq. 6) plus a spring k e_V back onto it whose
    pull is capped at a speed: the C++ example of examples/custom_law/, in numpy."""

    def __init__(self, scenario, k_per_s=3.0, cap_mps=0.002):
        super().__init__()
        self.s, self.k, self.cap = scenario, k_per_s, cap_mps
        self.c_U = scenario.c_U

    def tick(self, inp):
        out = vfsim.TickOutput()
        fixture = self.s.fixture(inp)
        if fixture is None:
            out.faults = 4  # degenerate fixture
            return out
        P_U, _, error = fixture
        out.error = error
        hand = self.c_U * (P_U @ inp.wrench)
        pull = self.k * error.e_V
        speed = np.linalg.norm(pull[:3])
        if speed > self.cap:
            pull *= self.cap / speed
        out.law = vfsim.ActiveLaw.autonomous
        out.gamma = inp.wrench
        out.twist_law = out.twist_cmd = hand + pull
        return out


class PassThrough(vfsim.Controller):
    """The paper's law, called from Python: the loop must not notice."""

    def __init__(self, scenario):
        super().__init__()
        self.inner = vfsim.paper_law(scenario)
        self.calls = 0

    def tick(self, inp):
        self.calls += 1
        return self.inner.tick(inp)


def short(name="autonomous", **sets):
    return vfsim.load(TRANSLATIONAL, name=name, set={"duration_s": 1.5, **sets})


class Scenarios(unittest.TestCase):
    def test_bad_input_is_a_value_error_naming_file_line_and_key(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("duration_s: 1\ncontrol: {mode: sideways}\n")
        with self.assertRaises(ValueError) as e:
            vfsim.load(f.name)
        self.assertIn(f"{f.name}:2: control.mode: 'sideways'", str(e.exception))
        with self.assertRaises(vfsim.InputError):
            short(**{"control.k_V": -1})

    def test_overrides_from_a_dict_reach_the_resolved_scenario(self):
        s = short(seed=7, **{"control.k_V": 2.5})
        self.assertEqual(s.seed, 7)
        self.assertIn("k_V: 2.5", s.resolved_yaml)


class Runs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = short()
        cls.r = vfsim.run(cls.s)

    def test_ticks_are_numpy_columns_of_ticks_csv(self):
        self.assertEqual(self.r.columns, vfsim.tick_columns())
        self.assertEqual(self.r.array.shape, (self.r.summary["ticks"], len(self.r.columns)))  # the values as the names
        self.assertEqual(self.r.columns[:3], ["t", "mode", "p_tcp_x"])
        t = self.r.ticks["t"]
        self.assertIsInstance(t, np.ndarray)
        self.assertEqual(len(t), self.r.summary["ticks"])
        self.assertAlmostEqual(float(np.diff(t).mean()), 1 / 200, delta=1e-4)  # the 200 Hz tick, within a step

    def test_the_summary_agrees_with_the_ticks(self):
        # The C++ metrics against numpy over the same column: two computations.
        err = self.r.ticks["err_pos_mm"]
        m = self.r.summary["metrics"]["err_pos_mm"]
        self.assertAlmostEqual(m["mean"], float(err.mean()), delta=1e-12 + 1e-9 * m["mean"])
        self.assertEqual(m["max"], float(err.max()))
        self.assertEqual(self.r.status, "completed")
        self.assertRegex(self.r.summary["provenance"]["git_commit"], r"^([0-9a-f]{40}(-dirty)?|unknown)$")

    def test_a_run_in_python_is_the_run_of_the_program(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "run")
            subprocess.run([VFSIM, "run", TRANSLATIONAL, "--name", "autonomous", "--set", "duration_s=1.5", "-o", out],
                           check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(out, "ticks.csv")) as f:
                self.assertEqual(f.readline().rstrip("\n").split(","), vfsim.tick_columns())
            csv = np.genfromtxt(os.path.join(out, "ticks.csv"), delimiter=",", skip_header=1)
        numeric = [i for i, c in enumerate(self.r.columns) if c != "mode"]
        # Exactly: ticks.csv writes each number so that it reads back as the same double.
        self.assertTrue(np.array_equal(self.r.array[:, numeric], csv[:, numeric], equal_nan=True))

    def test_dataframe_is_indexed_by_time(self):
        df = self.r.dataframe()
        self.assertEqual(df.index.name, "t")
        self.assertEqual(len(df), len(self.r.array))
        self.assertEqual(float(df["err_pos_mm"].max()), self.r.summary["metrics"]["err_pos_mm"]["max"])

    def test_without_pandas_the_arrays_remain_and_dataframe_says_what_to_install(self):
        code = textwrap.dedent(f"""
            import sys; sys.modules["pandas"] = None
            import vfsim
            r = vfsim.run(vfsim.load({TRANSLATIONAL!r}, name="none", set={{"duration_s": 0.2}}))
            assert len(r.ticks["t"]) == r.summary["ticks"]
            try:
                r.dataframe()
            except ImportError as e:
                assert "python3-pandas" in str(e), e
                print("ok")
            """)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ)
        self.assertEqual(out.stdout.strip(), "ok", out.stderr)


class PythonLaws(unittest.TestCase):
    def test_the_paper_law_through_python_gives_the_same_run_bit_for_bit(self):
        s = short(name="manual")
        law = PassThrough(s)
        native, through = vfsim.run(s), vfsim.run(s, law=law)
        self.assertEqual(law.calls, native.summary["ticks"])
        self.assertTrue(np.array_equal(native.array, through.array))
        print(f"\ncost per tick: C++ law {native.cost_per_tick_us:.1f} us, through Python "
              f"{through.cost_per_tick_us:.1f} us (one run each; python/bench_law.py measures properly)")

    def test_a_spring_law_in_python_brings_the_tool_back_no_faster_than_its_cap(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write(SPRING)
        s = vfsim.load(f.name)
        r = vfsim.run(s, law=SpringLaw(s, cap_mps=0.002))
        self.assertEqual(r.status, "completed")
        err, t = r.ticks["err_pos_mm"], r.ticks["t"]
        self.assertAlmostEqual(err[0], 5.0, delta=0.05)  # started 5 mm off the line
        self.assertLess(err[-1], 0.05)                    # and came back onto it
        # The fastest approach over 0.1 s windows stays under the 2 mm/s cap
        # (plus 10 % for the servo's overshoot); 5 mm at 2 mm/s takes >= 2.5 s.
        w = 20
        fastest = max((err[i] - err[i + w]) / (t[i + w] - t[i]) for i in range(len(err) - w))
        self.assertLess(fastest, 2.0 * 1.1)
        self.assertGreater(fastest, 2.0 * 0.8)  # and it does pull, near the cap
        self.assertGreater(t[np.argmax(err < 0.5)], 2.0)
        # Without the spring (the paper's None law) the tool stays off the line.
        none = vfsim.run(s)
        self.assertGreater(none.ticks["err_pos_mm"][-1], 4.0)

    def test_a_law_that_raises_is_the_laws_fault_with_the_python_error(self):
        class Broken(vfsim.Controller):
            def tick(self, inp):
                if inp.t > 0.1:
                    raise RuntimeError("my law is broken")
                return vfsim.TickOutput()
        r = vfsim.run(short(), law=Broken())
        self.assertEqual(r.status, "fault")
        self.assertEqual(r.summary["fault"]["kind"], "law_fault")
        self.assertIn("RuntimeError: my law is broken", r.summary["fault"]["detail"])
        # It threw on the first tick after 0.1 s (the 21st, on the first step
        # at or after t = 0.1 s); that tick and the 20 before it are kept.
        t_fault = r.summary["fault"]["t_s"]
        self.assertTrue(0.1 < t_fault < 0.1 + 1 / 1538, t_fault)
        self.assertEqual(len(r.ticks["t"]), 21)
        self.assertEqual(r.ticks["t"][-1], t_fault)

    def test_a_laws_type_error_keeps_what_was_expected(self):
        class WrongCall(vfsim.Controller):
            def tick(self, inp):
                out = vfsim.TickOutput()
                out.twist_cmd = "fast"  # not a 6-vector: pybind11 says what it takes on its later lines
                return out
        r = vfsim.run(short(), law=WrongCall())
        self.assertEqual(r.status, "fault")
        detail = r.summary["fault"]["detail"]
        self.assertIn("TypeError: ", detail)
        self.assertIn("The following argument types are supported", detail)
        self.assertIn("1. (self: vfsim._vfsim.TickOutput, arg0: numpy.ndarray[numpy.float64[6, 1]])", detail)
        self.assertIn("Invoked with", detail)

    def test_a_tick_that_returns_no_tick_output_is_named_as_the_laws(self):
        class ReturnsNone(vfsim.Controller):
            def tick(self, inp):
                pass
        class ReturnsList(vfsim.Controller):
            def tick(self, inp):
                return [0.0] * 6
        for law, what in ((ReturnsNone(), "tick returned None, not a vfsim.TickOutput"),
                          (ReturnsList(), "tick returned list, not a vfsim.TickOutput")):
            r = vfsim.run(short(), law=law)
            self.assertEqual(r.summary["fault"]["kind"], "law_fault")
            self.assertIn(what, r.summary["fault"]["detail"])
            self.assertIn("at t = 0.000 s", r.summary["fault"]["detail"])


def spring_file(d, text=SPRING):
    path = os.path.join(d, "spring.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


class TicksAsNpy(unittest.TestCase):
    """record.format: npy writes NumPy's own format: np.load reads it, and it
    holds the doubles the run returned, as ticks.csv does."""

    def test_np_load_reads_the_runs_own_doubles_and_read_ticks_reads_either_format(self):
        with tempfile.TemporaryDirectory() as d:
            s = vfsim.load(spring_file(d), set={"record.format": "npy"})
            r = vfsim.run(s, out=os.path.join(d, "npy"))
            a = np.load(os.path.join(d, "npy", "ticks.npy"))
            self.assertEqual(a.dtype, np.float64)
            self.assertEqual(a.shape, r.array.shape)
            self.assertTrue(np.array_equal(a.view(np.uint64), r.array.view(np.uint64)))
            self.assertFalse(os.path.exists(os.path.join(d, "npy", "ticks.csv")))
            import json
            with open(os.path.join(d, "npy", "ticks.npy.json")) as f:
                self.assertEqual(json.load(f)["columns"], r.columns)
            vfsim.run(vfsim.load(spring_file(d)), out=os.path.join(d, "csv"))
            from_npy, from_csv = vfsim.read_ticks(os.path.join(d, "npy")), vfsim.read_ticks(os.path.join(d, "csv"))
            self.assertEqual(list(from_npy), list(from_csv))
            for c in from_npy:
                self.assertTrue(np.array_equal(from_npy[c].view(np.uint64), from_csv[c].view(np.uint64)), c)
            self.assertTrue(np.array_equal(from_csv["mode"], r.ticks["mode"]))  # the law's number, not its name


class PythonLawsWithEverything(unittest.TestCase):
    """A Python law gets what a C++ one has: a run folder vfsim plot draws,
    sweeps, renders, and its name in every summary."""

    def test_a_python_laws_run_folder_names_it_and_vfsim_plot_draws_it(self):
        with tempfile.TemporaryDirectory() as d:
            s = vfsim.load(spring_file(d))
            r = vfsim.run(s, law=SpringLaw(s), out=os.path.join(d, "run"))
            self.assertEqual(r.summary["law"], "SpringLaw")
            self.assertEqual(r.summary["law_from"], "python")
            import json
            with open(os.path.join(d, "run", "summary.json")) as f:
                on_disk = json.load(f)
            self.assertEqual(on_disk["law"], "SpringLaw")
            # The folder's ticks are the ones returned, to the bit (ticks.csv
            # writes each number so that it reads back exactly), and the spring worked.
            ticks = np.genfromtxt(os.path.join(d, "run", "ticks.csv"), delimiter=",", names=True)
            for name in ("t", "err_pos_mm", "p_tcp_y", "ev_py"):
                self.assertTrue(np.array_equal(ticks[name], r.ticks[name]), name)
            self.assertLess(ticks["err_pos_mm"][-1], 0.1)
            out = subprocess.run([VFSIM, "plot", os.path.join(d, "run"), "-o", os.path.join(d, "p.png"),
                                  "--kind", "error"], capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("1 series", out.stdout)
            self.assertGreater(os.path.getsize(os.path.join(d, "p.png")), 1000)
            # A law may name itself; a used folder is refused, replaced with force.
            class Named(SpringLaw):
                name = "capped_spring"
            with self.assertRaisesRegex(vfsim.InputError, "out .*run"):
                vfsim.run(s, law=Named(s), out=os.path.join(d, "run"))
            r = vfsim.run(s, law=Named(s), out=os.path.join(d, "run"), force=True)
            self.assertEqual(r.summary["law"], "capped_spring")

    def test_a_sweep_builds_a_python_law_for_each_point(self):
        with tempfile.TemporaryDirectory() as d:
            made = []

            def factory(s):
                made.append(s.duration_s)
                return SpringLaw(s, cap_mps=0.002)
            vfsim.sweep(spring_file(d), os.path.join(d, "sw"), vary={"duration_s": [3, 4]}, jobs=2, law=factory,
                        law_name="spring")
            self.assertEqual(sorted(made), [3, 4])
            import json
            for point in ("duration_s=3__seed=1", "duration_s=4__seed=1"):
                with open(os.path.join(d, "sw", point, "summary.json")) as f:
                    summary = json.load(f)
                self.assertEqual((summary["status"], summary["law"], summary["law_from"]),
                                 ("completed", "spring", "python"))
                # The spring brought the tool back (the scenario's own law leaves it 5 mm off).
                self.assertLess(summary["metrics"]["err_pos_last_mm"], 0.5)

    def test_a_law_that_drifts_while_reporting_no_error_is_flagged_in_every_row(self):
        class Drifts(vfsim.Controller):
            """1 mm/s along z, inside the fixture's bound, while saying "no error"."""

            def tick(self, inp):
                out = vfsim.TickOutput()
                error = vfsim.DeviationError()  # zero: a report
                out.error = error
                out.law = vfsim.ActiveLaw.autonomous
                out.twist_law = out.twist_cmd = np.array([0, 0, 0.001, 0, 0, 0.0])
                return out
        with tempfile.TemporaryDirectory() as d:
            rows = vfsim.sweep(spring_file(d), os.path.join(d, "sw"), vary={"seed": [1, 2]}, jobs=1,
                               law=lambda s: Drifts(), law_name="drifts")
            rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
            self.assertEqual(len(rows), 2)
            for row in rows:
                self.assertEqual(row["status"], "completed")
                self.assertGreater(int(row["law_error_mismatch_ticks"]), 100, row)
                self.assertIn("chatter_windows", row)
            import hashlib
            import json
            with open(os.path.join(d, "sw", "seed=1", "summary.json")) as f:
                summary = json.load(f)
            with open(__file__, "rb") as f:  # the file that defines the factory
                self.assertEqual(summary["law_code_sha256"], hashlib.sha256(f.read()).hexdigest())
            with open(os.path.join(d, "sw", "seed=1", "scenario.yaml")) as f:
                self.assertIn("from python, is not in this file: its source sha256 " + summary["law_code_sha256"],
                              f.read())
            merged = subprocess.run([VFSIM, "merge", os.path.join(d, "sw"), "-o", os.path.join(d, "m")],
                                    capture_output=True, text=True)
            self.assertEqual(merged.returncode, 0, merged.stderr)
            self.assertIn("mismatch", merged.stdout)

    def test_a_python_law_renders(self):
        with tempfile.TemporaryDirectory() as d:
            s = vfsim.load(spring_file(d))
            png = os.path.join(d, "end.png")
            try:
                status = vfsim.render(s, law=SpringLaw(s), still=png, at=1.0, size="320x240")
            except RuntimeError as e:  # no OSMesa on this machine: the render tests say so
                self.skipTest(str(e))
            self.assertEqual(status, "completed")
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with self.assertRaisesRegex(vfsim.InputError, "video= or still="):
                vfsim.render(s, law=SpringLaw(s))

    def test_a_law_that_is_no_controller_is_a_type_error(self):
        with self.assertRaisesRegex(TypeError, "law: a vfsim.Controller"):
            vfsim.run(short(), law=lambda inp: None)


@unittest.skipUnless(os.environ.get("VFSIM_TEST_PLUGIN"), "VFSIM_TEST_PLUGIN: a law plugin (tests/CMakeLists.txt)")
class Plugins(unittest.TestCase):
    def test_a_cpp_law_plugin_runs_from_python(self):
        plugin = os.environ["VFSIM_TEST_PLUGIN"]
        with tempfile.TemporaryDirectory() as d:
            named = spring_file(d, SPRING + "control:\n  law: spring_to_path\n  plugin: %s\n" % plugin)
            env = dict(os.environ)
            env.pop("VFSIM_PLUGINS", None)
            # A file alone does not load it (in a fresh interpreter: nothing loaded yet).
            code = f"import vfsim\ntry:\n    vfsim.load({named!r})\nexcept vfsim.InputError as e:\n    print(e)"
            out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
            self.assertIn("a scenario file alone never loads one", out.stdout, out.stderr)
            self.assertIn("vfsim.load_plugin", out.stdout)
            vfsim.load_plugin(plugin)
            s = vfsim.load(named)
            self.assertEqual(s.law_name, "spring_to_path")
            r = vfsim.run(s)
            self.assertEqual((r.status, r.summary["law"]), ("completed", "spring_to_path"))
            self.assertLess(r.ticks["err_pos_mm"][-1], 0.5)


class Sweeps(unittest.TestCase):
    def test_a_sweep_from_python_writes_what_the_program_writes(self):
        with tempfile.TemporaryDirectory() as d:
            rows = vfsim.sweep(TRANSLATIONAL, os.path.join(d, "py"), name="autonomous", set={"duration_s": 0.5},
                               vary={"control.k_V": [2, 5]}, trials=2, jobs=2)
            subprocess.run([VFSIM, "sweep", TRANSLATIONAL, "--name", "autonomous", "--set", "duration_s=0.5",
                            "--vary", "control.k_V=2,5", "--trials", "2", "-o", os.path.join(d, "cli")],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(os.path.join(d, "py", "sweep.csv")) as a, open(os.path.join(d, "cli", "sweep.csv")) as b:
                self.assertEqual(a.read(), b.read())
        self.assertEqual(len(rows), 4)
        self.assertEqual(list(rows["seed"]), [1, 2, 1, 2])
        self.assertTrue((rows["status"] == "completed").all())
        with self.assertRaises(ValueError):  # the same refusal as the program's
            with tempfile.TemporaryDirectory() as d:
                open(os.path.join(d, "x"), "w").close()
                vfsim.sweep(TRANSLATIONAL, d, name="none", vary={"control.k_V": [1]})


if __name__ == "__main__":
    unittest.main()
