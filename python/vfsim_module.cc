// vfsim's Python binding (the native part of the `vfsim` package; the
// package's __init__.py adds pandas and the friendly names). Scenarios load
// through the same checks as the program; runs go through the same loop; a
// law may be written in Python by subclassing Controller.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <sstream>

#include "controller/admittance_controller.h"
#include "controller/admittance_laws.h"
#include "controller/controller.h"
#include "tools/scenario/build_info.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"
#include "tools/experiment/sweep.h"

namespace py = pybind11;
using namespace vfsim;

namespace {

// Quaternions cross as [w, x, y, z] arrays.
Eigen::Vector4d Wxyz(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Quat FromWxyz(const Eigen::Vector4d& v) { return Quat(v[0], v[1], v[2], v[3]); }

// A Python subclass of Controller: Tick dispatches to its `tick` method.
class PyController : public Controller {
 public:
  // A tick that returns anything but a TickOutput is the law's fault, named
  // as such (the loop records what a law throws), not a cast error.
  TickOutput Tick(const TickInput& in) override {
    py::gil_scoped_acquire gil;
    const py::function tick = py::get_override(static_cast<const Controller*>(this), "tick");
    if (!tick) throw std::runtime_error("the law defines no tick(self, inp)");
    const py::object out = tick(in);
    if (!py::isinstance<TickOutput>(out))
      throw std::runtime_error("tick returned " +
                               (out.is_none() ? std::string("None") : py::str(py::type::of(out).attr("__name__")).cast<std::string>()) +
                               ", not a vfsim.TickOutput");
    return out.cast<TickOutput>();
  }
  void Reset() override { PYBIND11_OVERRIDE_NAME(void, Controller, "reset", Reset, ); }
};

// The loop owns its law; a Python law stays owned by Python. This hands the
// loop a borrowed one and keeps the Python object alive for the run.
class Borrowed : public Controller {
 public:
  Borrowed(Controller* law, py::object keep) : law_(law), keep_(std::move(keep)) {}
  // Ctrl-C in Python's law is the user's, not the law's fault: the run ends
  // interrupted (the loop polls `interrupt`) and run() raises it again.
  TickOutput Tick(const TickInput& in) override {
    try {
      return law_->Tick(in);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_KeyboardInterrupt)) throw;
      interrupt->store(true);
      return TickOutput{};
    }
  }
  void Reset() override { law_->Reset(); }
  std::atomic<bool>* interrupt = nullptr;

 private:
  Controller* law_;
  py::object keep_;
};

// Every tick's ticks.csv columns, kept in memory.
class TickArray : public TickSink {
 public:
  void OnTick(const TickRecord& r) override {
    const std::size_t n = values_.size();
    values_.resize(n + static_cast<std::size_t>(TickColumnCount()));
    TickValues(r, values_.data() + n);
  }
  py::array_t<double> Take() {
    const py::ssize_t rows = static_cast<py::ssize_t>(values_.size() / static_cast<std::size_t>(TickColumnCount()));
    py::array_t<double> a({rows, static_cast<py::ssize_t>(TickColumnCount())});
    std::copy(values_.begin(), values_.end(), a.mutable_data());
    return a;
  }

 private:
  std::vector<double> values_;
};

// run(scenario, law=None) -> (summary JSON text, ticks array)
py::tuple Run(const Scenario& s, py::object law) {
  std::unique_ptr<Borrowed> borrowed;
  std::atomic<bool> interrupted{false};
  if (!law.is_none()) {
    borrowed = std::make_unique<Borrowed>(law.cast<Controller*>(), law);
    borrowed->interrupt = &interrupted;
  }
  const std::shared_ptr<const RobotModel> robot = LoadRobot(s);
  TickArray ticks;
  RunOutcome out;
  if (borrowed) {
    out = RunInMemory(s, *robot, &interrupted, &ticks, std::move(borrowed));  // the law needs the GIL: kept
    if (interrupted) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  } else {
    py::gil_scoped_release free;  // C++ only: other Python threads may run
    out = RunInMemory(s, *robot, nullptr, &ticks);
  }
  return py::make_tuple(SummaryJson(s, *robot, out.result, out.metrics), ticks.Take(), out.result.wall_time_s);
}

}  // namespace

PYBIND11_MODULE(_vfsim, m) {
  m.doc() = "vfsim: virtual-fixture admittance control of a simulated PA10-6C (native part)";
  m.attr("__version__") = VFSIM_VERSION;
  m.attr("git_commit") = GitCommit();
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Scenario>(m, "Scenario", "A scenario, loaded and checked as `vfsim run` does")
      .def_readonly("name", &Scenario::name)
      .def_readonly("file", &Scenario::file)
      .def_readonly("duration_s", &Scenario::duration_s)
      .def_readonly("seed", &Scenario::seed)
      .def_readonly("law_name", &Scenario::law_name)
      .def_property_readonly("resolved_yaml", [](const Scenario& s) { return ResolvedScenarioText(s); })
      .def_property_readonly("c_U", [](const Scenario& s) -> Vec6 { return s.control.gains.c_U; })
      .def_property_readonly("c_V", [](const Scenario& s) -> Vec6 { return s.control.gains.c_V; })
      .def_property_readonly("k_V", [](const Scenario& s) { return s.control.k_V_per_s; })
      .def_property_readonly("twist_limits", [](const Scenario& s) {
        return py::make_tuple(s.control.limits.linear_mps, s.control.limits.angular_radps);
      })
      .def(
          "fixture",
          [](const Scenario& s, const TickInput& in) -> py::object {
            ProjectionPair P;
            DeviationError e;
            if (!EvaluateFixture(s.fixture, in.tcp, in.target, &P, &e)) return py::none();
            return py::make_tuple(P.P_U, P.P_V, e);
          },
          "The fixture at a tick: (P_U, P_V, DeviationError) in C, or None if it has become degenerate");

  m.def("load", &LoadScenario, py::arg("file"), py::arg("name") = "", py::arg("sets") = std::vector<std::string>{},
        py::arg("first") = std::vector<Override>{}, py::call_guard<py::gil_scoped_release>());
  py::class_<Override>(m, "Override").def(py::init<std::string, std::string>());

  py::class_<DeviationError>(m, "DeviationError", "Eq. (10)-(14), (19), in C")
      .def(py::init<>())
      .def_readwrite("e", &DeviationError::e_C)
      .def_readwrite("e_V", &DeviationError::e_V_C)
      .def_readwrite("pos_m", &DeviationError::pos_m)
      .def_readwrite("ori_rad", &DeviationError::ori_rad);

  py::class_<TickInput>(m, "TickInput", "What a law sees at a tick (base frame B, C at the TCP)")
      .def(py::init<>())
      .def_property(
          "tcp_p", [](const TickInput& i) -> Vec3 { return i.tcp.p_B; }, [](TickInput& i, const Vec3& p) { i.tcp.p_B = p; })
      .def_property(
          "tcp_q", [](const TickInput& i) { return Wxyz(i.tcp.q_B); },
          [](TickInput& i, const Eigen::Vector4d& q) { i.tcp.q_B = FromWxyz(q); })
      .def_property(
          "target_p", [](const TickInput& i) -> Vec3 { return i.target.p_B; },
          [](TickInput& i, const Vec3& p) { i.target.p_B = p; })
      .def_property(
          "target_q", [](const TickInput& i) { return Wxyz(i.target.q_B); },
          [](TickInput& i, const Eigen::Vector4d& q) { i.target.q_B = FromWxyz(q); })
      .def_readwrite("wrench", &TickInput::wrench_C, "gamma at the TCP in C: [f (N); tau (N m)]")
      .def_readwrite("t", &TickInput::t_s);

  py::enum_<ActiveLaw>(m, "ActiveLaw")
      .value("none", ActiveLaw::kNone)
      .value("manual", ActiveLaw::kManual)
      .value("autonomous", ActiveLaw::kAutonomous);

  py::class_<TickOutput>(m, "TickOutput", "What a law returns: twists in C (m/s, rad/s)")
      .def(py::init<>())
      .def_readwrite("law", &TickOutput::law)
      .def_readwrite("error", &TickOutput::error)
      .def_readwrite("gamma", &TickOutput::gamma_C)
      .def_readwrite("twist_law", &TickOutput::twist_law_C)
      .def_readwrite("twist_cmd", &TickOutput::twist_cmd_C)
      .def_readwrite("compensation", &TickOutput::compensation_C)
      .def_readwrite("saturated", &TickOutput::saturated)
      .def_readwrite("faults", &TickOutput::faults);

  py::class_<Controller, PyController>(m, "Controller",
                                       "A law: subclass it and define tick(self, inp) -> TickOutput (and reset(self))")
      .def(py::init<>())
      .def("tick", &Controller::Tick)
      .def("reset", &Controller::Reset);
  m.def(
      "paper_law", [](const Scenario& s) { return MakeLaw(s); },
      "The scenario's own law (the paper's, by control.mode), to call or to wrap");

  m.def("tick_columns", [] { return TickColumnNames(); });
  m.def("run", &Run, py::arg("scenario"), py::arg("law") = py::none());

  m.def(
      "sweep",
      [](const std::string& file, const std::string& name, const std::vector<std::string>& sets,
         const std::vector<std::string>& varies, int trials, int jobs, const std::string& out_dir, bool resume,
         bool force) {
        SweepSpec spec;
        spec.file = file;
        spec.name = name;
        spec.sets = sets;
        for (const std::string& v : varies) spec.varies.push_back(ParseVary(v));
        spec.trials = trials;
        SweepOptions o;
        o.jobs = jobs;
        o.existing = resume ? ExistingOutput::kResume : force ? ExistingOutput::kForce : ExistingOutput::kRefuse;
        o.progress = false;
        RunSweep(spec, o, out_dir);
      },
      py::arg("file"), py::arg("name"), py::arg("sets"), py::arg("vary"), py::arg("trials"), py::arg("jobs"),
      py::arg("out_dir"), py::arg("resume"), py::arg("force"), py::call_guard<py::gil_scoped_release>());
}
