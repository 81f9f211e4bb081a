// Reading the paper's values.
#include "tools/scenario/paper_values.h"

#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/build_info.h"

namespace vfsim {

namespace {

const char* const kLaws[] = {"none", "manual", "autonomous"};

std::map<std::string, PaperCell> ReadTable(ScenarioReader& r, const std::string& key) {
  RequireKey(r, key, "a map of none, manual, autonomous");
  ScenarioReader t = r.Child(key);
  std::map<std::string, PaperCell> table;
  for (const char* law : kLaws) {
    RequireKey(t, law, "{pos_mm, ori_deg}");
    ScenarioReader c = t.Child(law);
    table[law] = {RequiredNumber(c, "pos_mm"), RequiredNumber(c, "ori_deg")};
    c.Finish();
  }
  t.Finish();
  return table;
}

}  // namespace

const std::map<std::string, PaperCell>& PaperValues::Table(const std::string& name) const {
  if (name == "table1") return table1;
  if (name == "table2") return table2;
  throw std::out_of_range("no paper table '" + name + "' (allowed: table1, table2)");
}

std::optional<double> PaperValues::Value(const std::string& dotted) const {
  const std::size_t a = dotted.find('.'), b = dotted.find('.', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos) return std::nullopt;
  const std::string table = dotted.substr(0, a), law = dotted.substr(a + 1, b - a - 1), q = dotted.substr(b + 1);
  if (table != "table1" && table != "table2") return std::nullopt;
  const auto& t = Table(table);
  const auto it = t.find(law);
  if (it == t.end()) return std::nullopt;
  if (q == "pos_mm") return it->second.pos_mm;
  if (q == "ori_deg") return it->second.ori_deg;
  return std::nullopt;
}

PaperValues ReadPaperValues(const std::string& path) {
  OwnFile file(path, "paper values file", FileKind::kPaperValues);
  const YAML::Node& root = file.root;
  const Layer& layer = file.layer;
  ScenarioReader& r = file.reader;
  PaperValues p;
  p.path = path;
  p.table1 = ReadTable(r, "table1");
  p.table2 = ReadTable(r, "table2");
  // k_d values: numbers, kept as the file writes them.
  RequireKey(r, "kd_values", "a list of numbers");
  r.Skip("kd_values");
  const YAML::Node kd = root["kd_values"];
  if (!kd.IsSequence() || kd.size() == 0)
    throw InputError(Where(layer, kd) + "kd_values: expected a list of numbers (allowed: e.g. [0, 0.5, 0.9])");
  for (const YAML::Node& v : kd) {
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x))
      throw InputError(Where(layer, v) + "kd_values: '" + (v.IsScalar() ? v.Scalar() : "?") +
                       "' is not a number (allowed: numbers 0 .. 1)");
    p.kd_values.push_back(v.Scalar());
  }
  {
    RequireKey(r, "gains", "{k_d, k_V}");
    ScenarioReader g = r.Child("gains");
    p.k_d = RequiredNumber(g, "k_d");
    p.k_V = RequiredNumber(g, "k_V");
    g.Finish();
  }
  r.Skip("deviations");
  if (const YAML::Node d = root["deviations"]) {
    if (!d.IsMap()) throw InputError(Where(layer, d) + "deviations: expected a map (allowed: finding id: argument)");
    for (auto it = d.begin(); it != d.end(); ++it) {
      if (!it->second.IsScalar())
        throw InputError(Where(layer, it->second) + "deviations." + it->first.as<std::string>() +
                         ": expected the argument as text");
      p.deviations[it->first.as<std::string>()] = it->second.Scalar();
    }
  }
  r.Finish();
  return p;
}

std::string PaperValuesPath() { return SourceDir() + "/scenarios/paper/paper_values.yaml"; }

}  // namespace vfsim
