// Reading the paper's values.
#include "tools/scenario/paper_values.h"

#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/schema.h"
#include "tools/scenario/build_info.h"

namespace vfsim {

namespace {

const char* const kLaws[] = {"none", "manual", "autonomous"};

void DeclareTable(Archive* a, const char* key, const char* doc, std::map<std::string, PaperCell>* table) {
  a->Required(key, "a map of none, manual, autonomous");
  a->Child(key, doc, [&](Archive* t) {
    for (const char* law : kLaws) {
      PaperCell& cell = (*table)[law];
      t->Required(law, "{pos_mm, ori_deg}");
      t->Child(law, "", [&](Archive* c) {
        RequiredNumber(c, "pos_mm", &cell.pos_mm, 0, 1e6, "mm", "the mean position error, Eq. (19)");
        RequiredNumber(c, "ori_deg", &cell.ori_deg, 0, 360, "deg", "the mean orientation error, Eq. (19)");
      });
    }
  });
}

// The file's fields, declared once: read through ReadArchive, documented by
// `vfsim schema --kind paper_values`.
// `ctx`: the file read, for the two lists of any length read here (null: documenting).
void DeclarePaperValues(Archive* a, PaperValues* p, const OwnFileSource* ctx) {
  std::string kind = ToString(FileKind::kPaperValues);
  a->Choice("kind", &kind, {kind}, "what the file is (required)");
  DeclareTable(a, "table1", "Table I: the translational fixture, by law (none, manual, autonomous)", &p->table1);
  DeclareTable(a, "table2", "Table II: the pivot rotation, by law", &p->table2);
  a->External("kd_values", "Fig. 5's values of k_d, as written (the sweep's values and the report's rows), 0 .. 1",
              R"({"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1}, "minItems": 1})");
  a->Required("kd_values", "a list of numbers");
  if (ctx) {
    const YAML::Node kd = ctx->root["kd_values"];
    if (!kd.IsSequence() || kd.size() == 0)
      throw InputError(Where(ctx->layer, kd) + "kd_values: expected a list of numbers (allowed: e.g. [0, 0.5, 0.9])");
    for (const YAML::Node& v : kd) {
      double x = 0;
      if (!v.IsScalar() || !YAML::convert<double>::decode(v, x))
        throw InputError(Where(ctx->layer, v) + "kd_values: '" + (v.IsScalar() ? v.Scalar() : "?") +
                         "' is not a number (allowed: numbers 0 .. 1)");
      p->kd_values.push_back(v.Scalar());
    }
  }
  a->Required("gains", "{k_d, k_V}");
  a->Child("gains", "Sec. 5's gains", [&](Archive* g) {
    RequiredNumber(g, "k_d", &p->k_d, 0, 1, "", "manual compensation's gain (Eq. 15)");
    RequiredNumber(g, "k_V", &p->k_V, 0, 1e6, "1/s", "autonomous compensation's gain (Eq. 18)");
  });
  a->External("deviations", "the findings argued not to be reproducible: finding id -> the argument (text)",
              R"({"type": "object", "additionalProperties": {"type": "string"}})");
  if (ctx) {
    if (const YAML::Node d = ctx->root["deviations"]) {
      if (!d.IsMap()) throw InputError(Where(ctx->layer, d) + "deviations: expected a map (allowed: finding id: argument)");
      for (auto it = d.begin(); it != d.end(); ++it) {
        if (!it->second.IsScalar())
          throw InputError(Where(ctx->layer, it->second) + "deviations." + it->first.as<std::string>() +
                           ": expected the argument as text");
        p->deviations[it->first.as<std::string>()] = it->second.Scalar();
      }
    }
  }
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
  PaperValues p = ReadThrough<PaperValues>(path, "paper values file", FileKind::kPaperValues, DeclarePaperValues);
  p.path = path;
  return p;
}

FieldDoc PaperValuesSchema() {
  return DocumentOf<PaperValues>([](Archive* a, PaperValues* p) { DeclarePaperValues(a, p, nullptr); });
}

std::string PaperValuesPath() { return SourceDir() + "/scenarios/paper/paper_values.yaml"; }

}  // namespace vfsim
