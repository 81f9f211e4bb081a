// The two archives, and the documentation and JSON Schema made from the
// declarations.
#include "tools/scenario/schema.h"

#include <nlohmann/json.hpp>

#include "controller/units.h"
#include "sim/robot_model.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace vfsim {

namespace {


Eigen::VectorXd FileValues(const Eigen::VectorXd& v, Conv conv) {
  Eigen::VectorXd f(v.size());
  for (int i = 0; i < v.size(); ++i) f[i] = FileValue(v[i], conv);
  return f;
}

Eigen::VectorXd ToStructs(const Eigen::VectorXd& f, Conv conv) {
  Eigen::VectorXd v(f.size());
  for (int i = 0; i < f.size(); ++i) v[i] = ToStruct(f[i], conv);
  return v;
}

}  // namespace

double ToStruct(double file_value, Conv conv) {
  switch (conv) {
    case Conv::kMm: return file_value / 1000;
    case Conv::kDeg: return file_value * kRadPerDeg;
    case Conv::kNone: break;
  }
  return file_value;
}

double FileValue(double v, Conv conv) {
  if (conv == Conv::kNone) return v;
  const double f = conv == Conv::kMm ? v * 1000 : v / kRadPerDeg;
  return std::strtod(Significant(f, 12).c_str(), nullptr);
}

void Vec3Field(Archive* a, const char* key, Vec3* v, double lo, double hi, const char* unit, const char* doc,
               Conv conv) {
  Eigen::VectorXd x = *v;
  a->Numbers(key, &x, lo, hi, unit, doc, conv);
  *v = Vec3(x[0], x[1], x[2]);
}

void RangeField(Archive* a, const char* key, double* min, double* max, double lo, double hi, const char* unit,
                const char* doc) {
  Eigen::VectorXd x(2);
  x << *min, *max;
  a->Numbers(key, &x, lo, hi, unit, doc, Conv::kNone);
  if (a->reading() && x[0] > x[1]) a->Fail(key, "minimum above maximum", "[min, max]");
  *min = x[0], *max = x[1];
}

// ---------------------------------------------------------------- reading

void ReadArchive::Number(const char* key, double* v, double lo, double hi, const char* unit, const char*,
                         Conv conv) {
  *v = ToStruct(r_.Number(key, FileValue(*v, conv), lo, hi, unit), conv);
}

void ReadArchive::Integer(const char* key, long* v, long lo, long hi, const char*, const char*) {
  *v = r_.Integer(key, *v, lo, hi);
}

void ReadArchive::Bool(const char* key, bool* v, const char*) { *v = r_.Bool(key, *v); }

void ReadArchive::Text(const char* key, std::string* v, const char*, const char*) { *v = r_.Text(key, *v); }

void ReadArchive::Choice(const char* key, std::string* v, const std::vector<std::string>& allowed, const char*) {
  *v = r_.Choice(key, *v, allowed);
}

void ReadArchive::Numbers(const char* key, Eigen::VectorXd* v, double lo, double hi, const char* unit, const char*,
                          Conv conv) {
  *v = ToStructs(r_.Numbers(key, FileValues(*v, conv), lo, hi, unit), conv);
}

bool ReadArchive::OptionalNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                                  const char*, const char*, Conv conv) {
  const std::optional<Eigen::VectorXd> x = r_.OptionalNumbers(key, n, lo, hi, unit);
  if (!x) return false;
  *v = ToStructs(*x, conv);
  return true;
}

bool ReadArchive::JointNumbers(const char* key, int joints, Eigen::VectorXd* v, double lo, double hi,
                               const char* unit, const char* doc, const char* shown_default, Conv conv) {
  const bool given = r_.Has(key);
  if (v->size() == joints)
    Numbers(key, v, lo, hi, unit, doc, conv);
  else
    OptionalNumbers(key, joints, v, lo, hi, unit, doc, shown_default, conv);
  return given;
}

void ReadArchive::RequiredNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi,
                                  const char* unit, const char* doc) {
  if (!r_.Has(key)) r_.Fail(key, "missing", std::to_string(n) + " numbers");
  OptionalNumbers(key, n, v, lo, hi, unit, doc, "", Conv::kNone);
}

void ReadArchive::Child(const char* key, const char*, const std::function<void(Archive*)>& body) {
  ReadArchive child(r_.Child(key));
  body(&child);
  child.Finish();
}

bool ReadArchive::OptionalChild(const char* key, const char* doc, const char*,
                                const std::function<void(Archive*)>& body) {
  if (!r_.Has(key)) {
    r_.Skip(key);
    return false;
  }
  Child(key, doc, body);
  return true;
}

void ReadArchive::List(const char* key, const char*, const std::function<void(Archive*, int)>& element) {
  std::vector<ScenarioReader> items = r_.List(key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    ReadArchive e(items[i]);
    element(&e, static_cast<int>(i));
    e.Finish();
  }
}

void ReadArchive::OneOf(const std::vector<Alternative>& alternatives) {
  std::vector<std::string> names;
  for (const Alternative& alt : alternatives) names.push_back(alt.key);
  const std::string kind = r_.SingleKey(names);
  for (const Alternative& alt : alternatives)
    if (kind == alt.key) Child(alt.key, alt.doc, alt.body);
}

void ReadArchive::External(const char* key, const char*, const char*) { r_.Skip(key); }

// ---------------------------------------------------------- documentation

FieldDoc& DocArchive::Add(FieldDoc::Kind kind, const char* key, const char* doc, const char* unit) {
  FieldDoc f;
  f.kind = kind;
  f.key = key;
  f.doc = doc;
  f.unit = unit;
  f.required = !required_next_.empty() && required_next_ == key;
  required_next_.clear();
  node_->children.push_back(std::move(f));
  return node_->children.back();
}

void DocArchive::Number(const char* key, double* v, double lo, double hi, const char* unit, const char* doc,
                        Conv conv) {
  FieldDoc& f = Add(FieldDoc::Kind::kNumber, key, doc, unit);
  f.lo = lo, f.hi = hi;
  f.default_text = ShortestDecimal(FileValue(*v, conv));
}

void DocArchive::HumanRange(const char* key, double lo, double hi, const char* basis) {
  for (auto it = node_->children.rbegin(); it != node_->children.rend(); ++it) {
    if (it->key != key) continue;
    it->human = true, it->human_lo = lo, it->human_hi = hi, it->human_basis = basis;
    return;
  }
}

namespace {

void CollectHuman(const FieldDoc& f, const std::string& path, std::vector<HumanRangeDoc>* out) {
  if (f.human) out->push_back({path, f.human_lo, f.human_hi, f.unit, f.human_basis});
  if (f.kind == FieldDoc::Kind::kMap)
    for (const FieldDoc& c : f.children) CollectHuman(c, path.empty() ? c.key : path + "." + c.key, out);
}

}  // namespace

const FieldDoc* FieldAt(const FieldDoc& root, const std::string& dotted) {
  const FieldDoc* at = &root;
  std::size_t from = 0;
  while (at) {
    const std::size_t dot = dotted.find('.', from);
    const std::string part = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const FieldDoc* next = nullptr;
    for (const FieldDoc& c : at->children)
      if (c.key == part) next = &c;
    at = next;
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return at;
}

std::vector<HumanRangeDoc> HumanRanges(const FieldDoc& root) {
  std::vector<HumanRangeDoc> out;
  CollectHuman(root, "", &out);
  return out;
}

void DocArchive::Integer(const char* key, long* v, long lo, long hi, const char* unit, const char* doc) {
  FieldDoc& f = Add(FieldDoc::Kind::kInteger, key, doc, unit);
  f.lo = static_cast<double>(lo), f.hi = static_cast<double>(hi);
  f.default_text = std::to_string(*v);
}

void DocArchive::Bool(const char* key, bool* v, const char* doc) {
  Add(FieldDoc::Kind::kBool, key, doc).default_text = *v ? "true" : "false";
}

void DocArchive::Text(const char* key, std::string* v, const char* doc, const char* shown_default) {
  FieldDoc& f = Add(FieldDoc::Kind::kText, key, doc);
  f.default_text = *v;
  f.shown_default = shown_default;
}

void DocArchive::Choice(const char* key, std::string* v, const std::vector<std::string>& allowed, const char* doc) {
  FieldDoc& f = Add(FieldDoc::Kind::kChoice, key, doc);
  f.choices = allowed;
  f.default_text = *v;
}

namespace {

std::string ListText(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + ShortestDecimal(v[i]);
  return s + "]";
}

}  // namespace

void DocArchive::Numbers(const char* key, Eigen::VectorXd* v, double lo, double hi, const char* unit, const char* doc,
                         Conv conv) {
  FieldDoc& f = Add(FieldDoc::Kind::kNumbers, key, doc, unit);
  f.lo = lo, f.hi = hi;
  f.size = static_cast<int>(v->size());
  f.default_text = ListText(FileValues(*v, conv));
}

bool DocArchive::OptionalNumbers(const char* key, int n, Eigen::VectorXd*, double lo, double hi, const char* unit,
                                 const char* doc, const char* shown_default, Conv) {
  FieldDoc& f = Add(FieldDoc::Kind::kNumbers, key, doc, unit);
  f.lo = lo, f.hi = hi;
  f.size = n;
  f.optional = true;
  f.shown_default = shown_default;
  return false;
}

bool DocArchive::JointNumbers(const char* key, int, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                              const char* doc, const char* shown_default, Conv conv) {
  if (v->size() > 0)
    Numbers(key, v, lo, hi, unit, doc, conv);
  else
    OptionalNumbers(key, 0, v, lo, hi, unit, doc, shown_default, conv);
  FieldDoc& f = node_->children.back();
  f.per_joint = true;
  if (*shown_default) f.shown_default = shown_default;
  return false;
}

void DocArchive::RequiredNumbers(const char* key, int n, Eigen::VectorXd*, double lo, double hi, const char* unit,
                                 const char* doc) {
  FieldDoc& f = Add(FieldDoc::Kind::kNumbers, key, doc, unit);
  f.lo = lo, f.hi = hi;
  f.size = n;
  f.required = true;
}

void DocArchive::Child(const char* key, const char* doc, const std::function<void(Archive*)>& body) {
  FieldDoc& f = Add(FieldDoc::Kind::kMap, key, doc);
  DocArchive child(&f);
  body(&child);
}

bool DocArchive::OptionalChild(const char* key, const char* doc, const char* shown_default,
                               const std::function<void(Archive*)>& body) {
  FieldDoc& f = Add(FieldDoc::Kind::kMap, key, doc);
  f.optional = true;
  f.shown_default = shown_default;
  DocArchive child(&f);
  body(&child);
  return false;
}

void DocArchive::List(const char* key, const char* doc, const std::function<void(Archive*, int)>& element) {
  FieldDoc& f = Add(FieldDoc::Kind::kList, key, doc);
  f.default_text = "[]";
  f.children.emplace_back();
  f.children[0].kind = FieldDoc::Kind::kMap;
  DocArchive e(&f.children[0]);
  element(&e, -1);
}

void DocArchive::OneOf(const std::vector<Alternative>& alternatives) {
  FieldDoc& f = Add(FieldDoc::Kind::kOneOf, "", "");
  for (const Alternative& alt : alternatives) {
    DocArchive holder(&f);
    holder.Child(alt.key, alt.doc, alt.body);
  }
}

void DocArchive::Required(const char* key, const char*) {
  for (auto it = node_->children.rbegin(); it != node_->children.rend(); ++it)
    if (it->key == key) {
      it->required = true;
      return;
    }
  required_next_ = key;  // said before the field is declared (a map checked before its body)
}

void DocArchive::External(const char* key, const char* doc, const char* shape) {
  Add(FieldDoc::Kind::kExternal, key, doc).shown_default = shape;
}

void DocArchive::Fail(const std::string& key, const std::string&, const std::string&) const {
  // Documentation never checks values: a Serialize that fails here is a bug.
  throw std::logic_error("DocArchive::Fail(" + key + ") called while documenting");
}

// -------------------------------------------------------------- generation

namespace {

std::string Code(const std::string& s) { return "`" + s + "`"; }

std::string Bounds(const FieldDoc& f) {
  switch (f.kind) {
    case FieldDoc::Kind::kNumber:  // unbounded: a value whose bounds are another field's (a calibration's knob)
      if (std::isinf(f.lo) && std::isinf(f.hi)) return "any finite number";
      return ShortestDecimal(f.lo) + " .. " + ShortestDecimal(f.hi);
    case FieldDoc::Kind::kInteger: return "whole, " + ShortestDecimal(f.lo) + " .. " + ShortestDecimal(f.hi);
    case FieldDoc::Kind::kNumbers:
      return (f.per_joint ? std::string("one per joint") : std::to_string(f.size) + " values") + ", each " +
             ShortestDecimal(f.lo) + " .. " + ShortestDecimal(f.hi);
    case FieldDoc::Kind::kChoice: {
      std::string s;
      for (const std::string& c : f.choices) s += (s.empty() ? "" : ", ") + Code(c);
      return s;
    }
    case FieldDoc::Kind::kBool: return "`true`, `false`";
    default: return "";
  }
}

std::string Default(const FieldDoc& f) {
  if (!f.shown_default.empty()) return f.kind == FieldDoc::Kind::kExternal ? "—" : f.shown_default;
  if (f.optional) return "—";
  if (f.required) return "(required)";
  if (f.kind == FieldDoc::Kind::kMap || f.kind == FieldDoc::Kind::kOneOf) return "";
  if (f.kind == FieldDoc::Kind::kText || f.kind == FieldDoc::Kind::kChoice)
    return f.default_text.empty() ? "(required)" : Code(f.default_text);
  return f.default_text;
}

std::string Cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void Rows(const FieldDoc& f, const std::string& path, std::ostringstream& os) {
  const auto row = [&](const std::string& key, const std::string& bounds) {
    os << "| " << Code(key) << " | " << Cell(Default(f)) << " | " << Cell(f.unit) << " | " << Cell(bounds) << " | "
       << Cell(f.doc) << " |\n";
  };
  switch (f.kind) {
    case FieldDoc::Kind::kMap:
      // A map with a meaning of its own (an optional pose, a list kind) gets a row.
      if (!f.doc.empty()) row(path, f.optional ? "a map, fields below" : "");
      for (const FieldDoc& c : f.children) Rows(c, path + "." + c.key, os);
      break;
    case FieldDoc::Kind::kList:
      row(path, "a list");
      for (const FieldDoc& c : f.children[0].children)
        Rows(c, path + "[i]" + (c.kind == FieldDoc::Kind::kOneOf ? "" : "." + c.key), os);
      break;
    case FieldDoc::Kind::kOneOf:
      for (const FieldDoc& alt : f.children) Rows(alt, path + "." + alt.key, os);
      break;
    case FieldDoc::Kind::kExternal: row(path, ""); break;
    default:
      row(path, Bounds(f) + (f.human ? "; human " + ShortestDecimal(f.human_lo) + " .. " + ShortestDecimal(f.human_hi)
                                       : std::string()));
  }
}

using json = nlohmann::ordered_json;

json Describe(const FieldDoc& f) {
  std::string d = f.doc;
  if (!f.unit.empty()) d += (d.empty() ? "" : " ") + std::string("[") + f.unit + "]";
  return d;
}

json Schema(const FieldDoc& f);

json ObjectSchema(const FieldDoc& f) {
  json props = json::object();
  json one_of = json::array();
  for (const FieldDoc& c : f.children) {
    if (c.kind == FieldDoc::Kind::kOneOf) {
      for (const FieldDoc& alt : c.children)
        one_of.push_back({{"type", "object"},
                          {"properties", {{alt.key, Schema(alt)}}},
                          {"required", {alt.key}},
                          {"additionalProperties", false},
                          {"description", alt.doc}});
    } else {
      props[c.key] = Schema(c);
    }
  }
  if (!one_of.empty()) return {{"oneOf", one_of}};
  json o = {{"type", json::array({"object", "null"})}, {"properties", props}, {"additionalProperties", false}};
  json required = json::array();
  for (const FieldDoc& c : f.children)
    if (c.required) required.push_back(c.key);
  if (!required.empty()) o["required"] = required;
  if (!f.doc.empty()) o["description"] = Describe(f);
  return o;
}

json Schema(const FieldDoc& f) {
  json s;
  switch (f.kind) {
    case FieldDoc::Kind::kNumber:
      s = {{"type", "number"}};
      if (std::isfinite(f.lo)) s["minimum"] = f.lo;
      if (std::isfinite(f.hi)) s["maximum"] = f.hi;
      s["default"] = std::strtod(f.default_text.c_str(), nullptr);
      break;
    case FieldDoc::Kind::kInteger:
      s = {{"type", "integer"}, {"minimum", static_cast<long>(f.lo)}, {"maximum", static_cast<long>(f.hi)},
           {"default", std::strtol(f.default_text.c_str(), nullptr, 10)}};
      break;
    case FieldDoc::Kind::kBool: s = {{"type", "boolean"}, {"default", f.default_text == "true"}}; break;
    case FieldDoc::Kind::kText:
      s = {{"type", "string"}};
      if (f.shown_default.empty() && !f.default_text.empty()) s["default"] = f.default_text;
      break;
    case FieldDoc::Kind::kChoice: s = {{"enum", f.choices}, {"default", f.default_text}}; break;
    case FieldDoc::Kind::kNumbers:
      s = {{"type", f.optional ? json::array({"array", "null"}) : json("array")},
           {"items", {{"type", "number"}, {"minimum", f.lo}, {"maximum", f.hi}}},
           {"minItems", f.per_joint ? 1 : f.size},
           {"maxItems", f.per_joint ? kMaxJoints : f.size}};
      if (!f.optional && !f.required) s["default"] = json::parse(f.default_text);
      break;
    case FieldDoc::Kind::kMap: return ObjectSchema(f);
    case FieldDoc::Kind::kList:
      s = {{"type", json::array({"array", "null"})}, {"items", ObjectSchema(f.children[0])}};
      break;
    case FieldDoc::Kind::kExternal: s = json::parse(f.shown_default); break;
    case FieldDoc::Kind::kOneOf: break;  // inside ObjectSchema
  }
  if (!f.doc.empty()) s["description"] = Describe(f);
  return s;
}

}  // namespace

std::string SchemaMarkdown(const FieldDoc& root) {
  std::ostringstream os;
  os << "| key | default | unit | bounds | meaning |\n|---|---|---|---|---|\n";
  for (const FieldDoc& c : root.children) Rows(c, c.key, os);
  return os.str();
}

std::string SchemaJson(const FieldDoc& root) {
  json scenario = ObjectSchema(root);
  scenario["description"] = "One vfsim scenario: every field optional, each with its default.";
  json doc = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "https://vfsim.invalid/scenarios/vfsim.schema.json"},
      {"title", "vfsim scenario"},
      {"description",
       "A vfsim scenario file (generated by `vfsim schema --json`; scenarios/README.md documents each field). "
       "Either one scenario, or a `base` with named `scenarios` that override it."},
      {"$defs", {{"scenario", scenario}}},
      {"anyOf",
       {{{"$ref", "#/$defs/scenario"}},
        {{"type", "object"},
         {"required", {"scenarios"}},
         {"properties",
          {{"kind", {{"const", "scenario"}}},
           {"base", {{"$ref", "#/$defs/scenario"}}},
           {"scenarios", {{"type", "object"}, {"additionalProperties", {{"$ref", "#/$defs/scenario"}}}}}}},
         {"additionalProperties", false}},
        // vfsim's other files under scenarios/, each saying its kind: their
        // own formats (scenarios/README.md), not a scenario's.
        {{"type", "object"},
         {"description", "another vfsim file: a calibration file, a fit, a paper's values, a ledger or a posterior study (scenarios/README.md)"},
         {"required", {"kind"}},
         {"properties", {{"kind", {{"enum", {"calibration", "fit", "paper_values", "ledger", "posterior"}}}}}}}}}};
  return doc.dump(2) + "\n";
}

std::string FormatSchemaJson(const FieldDoc& root, const std::string& kind, const std::string& what) {
  json doc = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"$id", "https://vfsim.invalid/scenarios/" + kind + ".schema.json"},
              {"title", "vfsim " + kind},
              {"description", what + " (generated by `vfsim schema --kind " + kind +
                                  " --json`; scenarios/README.md documents each field)"}};
  const json object = ObjectSchema(root);  // held: iterating the temporary, GCC 12 warns
  for (auto it = object.begin(); it != object.end(); ++it)
    if (it.key() != "description") doc[it.key()] = it.value();
  doc["type"] = "object";
  return doc.dump(2) + "\n";
}

}  // namespace vfsim
