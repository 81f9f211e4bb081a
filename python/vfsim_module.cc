// vfsim's Python binding (the native part of the `vfsim` package; the
// package's __init__.py adds pandas and the friendly names). Scenarios load
// through the same checks as the program; runs go through the same loop; a
// law may be written in Python by subclassing Controller.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <dlfcn.h>

#include <atomic>
#include <optional>
#include <sstream>

#include "controller/admittance_controller.h"
#include "controller/admittance_laws.h"
#include "controller/controller.h"
#include "tools/scenario/build_info.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/output_dir.h"
#include "tools/scenario/law_plugins.h"
#include "tools/scenario/sha256.h"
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
// loop a borrowed one and keeps the Python object alive for the run. Runs
// release the GIL (a sweep's threads run their physics in parallel); a tick
// of a Python law takes it, and no Python object outlives it unguarded.
class Borrowed : public Controller {
 public:
  Borrowed(py::object law, std::atomic<bool>* interrupt) : keep_(std::move(law)), interrupt_(interrupt) {
    law_ = keep_.cast<Controller*>();
  }
  ~Borrowed() override {
    py::gil_scoped_acquire gil;
    keep_ = py::object();
  }
  // Ctrl-C in Python's law is the user's, not the law's fault: the run ends
  // interrupted (the loop polls `interrupt`) and the caller raises it again.
  // Any other Python error is the law's: the loop records its type and its
  // whole message (a TypeError's says what was expected on its later lines),
  // the lines joined, without the traceback.
  TickOutput Tick(const TickInput& in) override {
    py::gil_scoped_acquire gil;
    try {
      return law_->Tick(in);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_KeyboardInterrupt)) {
        std::string message = std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
        std::string joined;
        for (std::size_t start = 0; start <= message.size();) {
          const std::size_t end = std::min(message.find('\n', start), message.size());
          std::string line = message.substr(start, end - start);
          while (!line.empty() && line.front() == ' ') line.erase(0, 1);
          if (!line.empty()) joined += (joined.empty() ? "" : " | ") + line;
          start = end + 1;
        }
        throw std::runtime_error(joined.substr(0, 2000));
      }
      interrupt_->store(true);
      return TickOutput{};
    }
  }
  void Reset() override {
    py::gil_scoped_acquire gil;
    law_->Reset();
  }

 private:
  py::object keep_;
  Controller* law_ = nullptr;
  std::atomic<bool>* interrupt_;
};

// What the summary calls a Python law: its `name` attribute, else its class's.
std::string LawName(const py::object& law) {
  if (py::hasattr(law, "name")) return py::str(law.attr("name"));
  return py::str(py::type::of(law).attr("__name__"));
}

// The SHA-256 of the source file that defines a law (its class, or the
// factory function), "" where Python knows none (a class made at the prompt,
// a builtin): the run then says "unhashed" and a resumed sweep runs it again.
// What that file imports is not hashed.
std::string SourceSha256(py::handle law_or_factory) {
  try {
    py::module_ inspect = py::module_::import("inspect");
    py::handle target = law_or_factory;
    if (!inspect.attr("isclass")(target).cast<bool>() && !inspect.attr("isfunction")(target).cast<bool>() &&
        !inspect.attr("ismethod")(target).cast<bool>())
      target = py::type::of(law_or_factory);
    const py::object file = inspect.attr("getsourcefile")(target);
    return file.is_none() ? "" : Sha256File(file.cast<std::string>());
  } catch (const std::exception&) {  // TypeError (a builtin), OSError, an unreadable file: unhashed
    PyErr_Clear();
    return "";
  }
}

// A Python law for one run (`law`: a Controller) or for each of a sweep's
// points (`factory`: called with the point's Scenario, returns a Controller).
CodeLaw PythonLaw(py::object law_or_factory, bool factory, std::atomic<bool>* interrupt) {
  CodeLaw c;
  c.from = "python";
  c.code_sha256 = SourceSha256(law_or_factory);
  if (!factory) {
    if (!py::isinstance<Controller>(law_or_factory))
      throw py::type_error("law: a vfsim.Controller (a subclass with tick(self, inp)), not " +
                           std::string(py::str(py::type::of(law_or_factory).attr("__name__"))));
    c.name = LawName(law_or_factory);
    // One run: the same object (its state is the caller's to see afterwards).
    auto shared = std::make_shared<py::object>(law_or_factory);
    c.make = [shared, interrupt](const Scenario&) -> std::unique_ptr<Controller> {
      py::gil_scoped_acquire gil;
      return std::make_unique<Borrowed>(*shared, interrupt);
    };
    return c;
  }
  if (!PyCallable_Check(law_or_factory.ptr()))
    throw py::type_error("law: a factory, called with each point's Scenario and returning a vfsim.Controller");
  c.name = "";  // the caller's (vfsim.sweep's law_name)
  auto shared = std::make_shared<py::object>(law_or_factory);
  c.make = [shared, interrupt](const Scenario& s) -> std::unique_ptr<Controller> {
    py::gil_scoped_acquire gil;
    py::object law = (*shared)(s);
    if (!py::isinstance<Controller>(law))
      throw std::runtime_error("the law factory returned " + std::string(py::str(py::type::of(law).attr("__name__"))) +
                               ", not a vfsim.Controller");
    return std::make_unique<Borrowed>(law, interrupt);
  };
  return c;
}

// Python's Ctrl-C, held while C++ ran, raised now.
void RaiseIfInterrupted(const std::atomic<bool>& interrupted) {
  if (!interrupted) return;
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}


// Every tick's ticks.csv columns, kept in memory.
class TickArray : public TickSink {
 public:
  explicit TickArray(const std::vector<std::string>& joints) : layout_(joints) {}
  void OnTick(const TickRecord& r) override {
    const std::size_t n = values_.size();
    values_.resize(n + static_cast<std::size_t>(layout_.count()));
    layout_.Values(r, values_.data() + n);
  }
  py::array_t<double> Take() {
    const py::ssize_t rows = static_cast<py::ssize_t>(values_.size() / static_cast<std::size_t>(layout_.count()));
    py::array_t<double> a({rows, static_cast<py::ssize_t>(layout_.count())});
    std::copy(values_.begin(), values_.end(), a.mutable_data());
    return a;
  }
  const std::vector<std::string>& columns() const { return layout_.names(); }

 private:
  TickLayout layout_;
  std::vector<double> values_;
};

// run(scenario, law=None, out="") -> (summary JSON text, ticks array, wall s).
// out: the run folder `vfsim run -o` writes, with the law's name in it.
py::tuple Run(const Scenario& s, py::object law, const std::string& out_dir, bool force) {
  std::atomic<bool> interrupted{false};
  std::optional<CodeLaw> code;
  if (!law.is_none()) code = PythonLaw(law, false, &interrupted);
  const std::shared_ptr<const RobotModel> robot = LoadRobot(s);
  TickArray ticks(s.robot_names.joints);
  RunOutcome out;
  const Scenario named = WithLaw(s, code ? &*code : nullptr);
  {
    py::gil_scoped_release free;  // other Python threads may run; the law's ticks take the GIL
    if (out_dir.empty()) {
      out = RunInMemory(s, *robot, &interrupted, &ticks, code ? code->make(s) : nullptr);
    } else {
      PrepareOutputDir(out_dir, "out", force ? ExistingOutput::kForce : ExistingOutput::kRefuse, /*can_resume=*/false);
      out = RunScenario(s, *robot, out_dir, &interrupted, &ticks, code ? &*code : nullptr);
    }
  }
  RaiseIfInterrupted(interrupted);
  return py::make_tuple(SummaryJson(named, *robot, out.result, out.metrics), ticks.Take(), out.result.wall_time_s,
                        ticks.columns());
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

  py::enum_<ActiveLaw> active_law(m, "ActiveLaw");  // its names from the controller's one table
  for (const EnumName<ActiveLaw>& e : kActiveLawNames) active_law.value(e.name, e.value);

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

  m.def(
      "tick_columns", [](const std::vector<std::string>& joints) { return TickLayout(joints).names(); },
      py::arg("joints") = RobotNames{}.joints);
  m.def("run", &Run, py::arg("scenario"), py::arg("law") = py::none(), py::arg("out") = "", py::arg("force") = false);
  m.def(
      "render",
      [](const Scenario& s, py::object law, const std::string& video, const std::string& still, double at,
         const std::string& size, double fps, const std::string& camera) {
        RenderRequest req;
        req.video_path = video, req.still_path = still, req.still_at_s = at, req.fps = fps, req.frame.camera = camera;
        ParseSize(size, "size", &req.frame.width, &req.frame.height);
        if (video.empty() == still.empty() && video.empty())
          throw InputError("render: video= or still= (or both: allowed: a .mp4 and/or a .png path)");
        std::atomic<bool> interrupted{false};
        std::optional<CodeLaw> code;
        if (!law.is_none()) code = PythonLaw(law, false, &interrupted);
        const std::shared_ptr<const RobotModel> robot = LoadRobot(s);
        std::unique_ptr<RunRenderer> renderer = PrepareRender(s, *robot, &req);
        RunResult r;
        {
          py::gil_scoped_release free;
          r = RenderScenario(s, *robot, renderer.get(), req, &interrupted, code ? &*code : nullptr);
        }
        RaiseIfInterrupted(interrupted);
        return std::string(ToString(r.status));
      },
      py::arg("scenario"), py::arg("law"), py::arg("video"), py::arg("still"), py::arg("at"), py::arg("size"),
      py::arg("fps"), py::arg("camera"));
  m.def(
      "load_plugin",
      [](const std::string& path) {
        // The plugin calls vfsim's code, which is in this module: its symbols
        // become global (Python loads extension modules with RTLD_LOCAL).
        Dl_info self;
        if (dladdr(reinterpret_cast<void*>(&LawName), &self) && self.dli_fname)
          dlopen(self.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
        AllowPlugin(path);
        LoadPlugin(path, "load_plugin(" + path + ")");
      },
      py::arg("path"));

  m.def(
      "sweep",
      [](const std::string& file, const std::string& name, const std::vector<std::string>& sets,
         const std::vector<std::string>& varies, int trials, int jobs, const std::string& out_dir, bool resume,
         bool force, py::object law, const std::string& law_name) {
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
        std::atomic<bool> interrupted{false};
        o.stop = &interrupted;
        std::optional<CodeLaw> code;
        if (!law.is_none()) {
          code = PythonLaw(law, true, &interrupted);
          code->name = law_name;
          o.law = &*code;
        }
        {
          py::gil_scoped_release free;  // the points' threads take the GIL for a Python law's ticks only
          RunSweep(spec, o, out_dir);
        }
        RaiseIfInterrupted(interrupted);
      },
      py::arg("file"), py::arg("name"), py::arg("sets"), py::arg("vary"), py::arg("trials"), py::arg("jobs"),
      py::arg("out_dir"), py::arg("resume"), py::arg("force"), py::arg("law") = py::none(),
      py::arg("law_name") = "");
}
