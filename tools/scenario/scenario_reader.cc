// Layered, checked YAML reading.
#include "tools/scenario/scenario_reader.h"

#include <limits>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/scenario/sha256.h"

namespace vfsim {

void RequireKey(const ScenarioReader& r, const std::string& key, const char* allowed) {
  if (!r.Has(key)) r.Fail(key, "missing", allowed);
}

std::string RequiredText(ScenarioReader& r, const std::string& key) {
  RequireKey(r, key, "text");
  return r.Text(key, "");
}

std::string Where(const Layer& layer, const YAML::Node& node) {
  if (layer.from_set) return layer.source + ": ";
  std::ostringstream os;
  os << layer.source;
  if (node.IsDefined() && node.Mark().line >= 0) os << ":" << node.Mark().line + 1;
  os << ": ";
  return os.str();
}

namespace {

constexpr int kMaxDepth = 32;  // a scenario nests 4 levels

// A first pass over the file's events, before any node is built, for what
// YAML allows and a scenario must not have: aliases (a value stated twice by
// reference, and the way to make a small file expand without bound),
// duplicate keys (YAML::Load keeps one silently), several documents, and
// nesting deeper than a scenario's.
class Screen : public YAML::EventHandler {
 public:
  Screen(std::string source, bool with_lines) : source_(std::move(source)), with_lines_(with_lines) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) Fail(mark, "more than one YAML document", "one document: no second '---'");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    Fail(mark, "a YAML alias (*name)", "every value written out where it applies; no anchors or aliases");
  }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override {
    Fail(mark, "a YAML anchor (&name)", "every value written out where it applies; no anchors or aliases");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    Node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark, false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark, true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map;
    bool expect_key = true;
    std::set<std::string> keys;
  };
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& what, const std::string& allowed) const {
    throw InputError(source_ + (with_lines_ ? ":" + std::to_string(mark.line + 1) : std::string()) + ": " + what +
                     " (allowed: " + allowed + ")");
  }
  // A node: a key or a value of the enclosing map, or an element of a list.
  void Node(const YAML::Mark& mark, const std::string* scalar) {
    if (frames_.empty() || !frames_.back().map) return;
    Frame& f = frames_.back();
    if (f.expect_key && scalar && !f.keys.insert(*scalar).second)
      Fail(mark, *scalar + ": a duplicate key", "each key once per map");
    f.expect_key = !f.expect_key;
  }
  void Open(const YAML::Mark& mark, bool map) {
    if (!frames_.empty() && frames_.back().map && frames_.back().expect_key)
      Fail(mark, "a key that is a " + std::string(map ? "map" : "list"), "keys that are names: key: value");
    Node(mark, nullptr);
    if (static_cast<int>(frames_.size()) >= kMaxDepth)
      Fail(mark, "nesting deeper than " + std::to_string(kMaxDepth) + " levels", "a scenario's maps and lists");
    frames_.push_back(Frame{map, true, {}});
  }

  std::string source_;
  bool with_lines_;
  int documents_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

YAML::Node LoadYaml(const std::string& text, const std::string& source, bool with_lines) {
  const auto at = [&](const YAML::Mark& mark) {
    return source + (with_lines ? ":" + std::to_string(mark.line + 1) : std::string()) + ": ";
  };
  try {
    // Syntax first, so that a syntax error is reported as one; yaml-cpp
    // shares aliased nodes, so an alias bomb costs nothing here.
    YAML::Node node = YAML::Load(text);
    std::istringstream events(text);
    YAML::Parser parser(events);
    Screen screen(source, with_lines);
    while (parser.HandleNextDocument(screen)) {
    }
    return node;
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(at(e.mark) + "nesting too deep (allowed: a scenario's maps and lists)");
  } catch (const YAML::Exception& e) {
    // A tab where YAML wants spaces: the commonest cause, and yaml-cpp's
    // message does not say it. The first tab in a line's indentation, up to
    // the error's line, is named with its line and column.
    std::string tab;
    std::size_t line_start = 0;
    for (int line = 1; line_start <= text.size() && line <= e.mark.line + 1 && tab.empty(); ++line) {
      const std::size_t end = std::min(text.find('\n', line_start), text.size());
      for (std::size_t i = line_start; i < end && (text[i] == ' ' || text[i] == '\t'); ++i)
        if (text[i] == '\t') {
          tab = "; a tab in the indentation at line " + std::to_string(line) + ", column " +
                std::to_string(i - line_start + 1) + " (YAML indents with spaces only)";
          break;
        }
      line_start = end + 1;
    }
    throw InputError(at(e.mark) + (with_lines ? "YAML syntax error: " : "the value is not valid YAML: ") + e.msg +
                     (with_lines ? ", column " + std::to_string(e.mark.column + 1) : std::string()) + tab);
  }
}

namespace {

void AddLeaves(const YAML::Node& node, const std::string& prefix, std::vector<std::pair<std::string, YAML::Node>>* out) {
  if (!node.IsMap()) {
    out->emplace_back(prefix, node);
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it)
    AddLeaves(it->second, (prefix.empty() ? "" : prefix + ".") + it->first.as<std::string>(), out);
}

}  // namespace

std::vector<std::pair<std::string, YAML::Node>> LeafNodes(const YAML::Node& map) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  if (map.IsMap()) AddLeaves(map, "", &out);
  return out;
}

YAML::Node NodeAt(const YAML::Node& map, const std::string& dotted) {
  YAML::Node node;
  node.reset(map);
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    // "units[2]": the key, then the list's element.
    long index = -1;
    if (const auto open = part.find('['); open != std::string::npos && part.back() == ']') {
      index = std::strtol(part.c_str() + open + 1, nullptr, 10);
      part.resize(open);
    }
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& here = node;  // const: looking must not create entries
    const YAML::Node next = here[part];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(next);  // rebind: operator= would write through the reference
    if (index >= 0) {
      if (!node.IsSequence() || index >= static_cast<long>(node.size())) return YAML::Node(YAML::NodeType::Undefined);
      const YAML::Node& list = node;
      const YAML::Node item = list[static_cast<std::size_t>(index)];
      node.reset(item);
    }
  }
  return node;
}

Layer SetOverride(const std::string& assignment, const std::string& flag) {
  const auto eq = assignment.find('=');
  const std::string source = flag + " " + assignment;
  if (eq == std::string::npos || eq == 0)
    throw InputError(source + ": expected key=value, with dotted keys for nested fields");
  const std::string key = assignment.substr(0, eq);
  const YAML::Node value = LoadYaml(assignment.substr(eq + 1), source, false);
  // Build {k1: {k2: ... value}} from the innermost key out.
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw InputError(source + ": empty key segment in '" + key + "'");
    parts.push_back(part);
  }
  YAML::Node node = value;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*it] = node;
    node = parent;
  }
  return Layer{node, source, true};
}

ScenarioReader::ScenarioReader(std::vector<Layer> layers, std::string prefix, YAML::Node out)
    : layers_(std::move(layers)), prefix_(std::move(prefix)), out_(out) {
  for (const Layer& l : layers_) {
    if (l.node.IsDefined() && !l.node.IsNull() && !l.node.IsMap())
      FailAt(l, l.node, prefix_.empty() ? "(top level)" : prefix_, "expected a map of keys", "key: value lines");
  }
}

YAML::Node ScenarioReader::Find(const std::string& key, const Layer** layer) const {
  for (const Layer& l : layers_) {
    if (!l.node.IsMap()) continue;
    const YAML::Node& map = l.node;  // const: a missing key must not create an entry
    const YAML::Node v = map[key];
    if (v.IsDefined()) {
      *layer = &l;
      return v;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool ScenarioReader::Has(const std::string& key) const {
  const Layer* l = nullptr;
  return Find(key, &l).IsDefined();
}

void ScenarioReader::FailAt(const Layer& layer, const YAML::Node& node, const std::string& key,
                            const std::string& what, const std::string& allowed) const {
  throw InputError(Where(layer, node) + key + ": " + what + " (allowed: " + allowed + ")");
}

// "file:line: " of the layer and node that write key, as messages name it.
std::string ScenarioReader::Located(const std::string& key) const {
  const Layer* layer = nullptr;
  if (const YAML::Node node = Find(key, &layer); node.IsDefined()) return Where(*layer, node);
  // A dotted key ("control.thresholds.ori_manual_deg", "fixture.units[1].direction"):
  // the first layer that writes it.
  for (const Layer& l : layers_)
    if (const YAML::Node n = NodeAt(l.node, key); n.IsDefined()) return Where(l, n);
  // Not written anywhere: point at the enclosing map of the first layer.
  const Layer& first = layers_.empty() ? Layer{} : layers_.back();
  return Where(first, first.node);
}

namespace {

// Levenshtein's distance, for a misspelled key.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void ScenarioReader::Fail(const std::string& key, const std::string& what,
                          const std::string& allowed) const {
  // A key that is missing while one spelled like it is there: name that one,
  // which Finish would call unknown had the read got so far.
  std::string near;
  if (what == "missing")
    for (const Layer& l : layers_) {
      if (!l.node.IsMap()) continue;
      for (auto it = l.node.begin(); it != l.node.end(); ++it) {
        if (!it->first.IsScalar()) continue;
        const std::string k = it->first.as<std::string>();
        if (k != key && !known_.count(k) && EditDistance(k, key) <= std::max<std::size_t>(2, key.size() / 4)) {
          near = "; '" + k + "' is not a key here: did you mean '" + key + "'?";
          break;
        }
      }
      if (!near.empty()) break;
    }
  throw InputError(Located(key) + Path(key) + ": " + what + near + " (allowed: " + allowed + ")");
}

std::string ScenarioReader::WhereIs(const std::string& key) const {
  const std::string at = Located(key);  // "file:line: "
  return at.substr(0, at.size() - 2);
}

namespace {

std::string Range(double lo, double hi, const std::string& unit) {
  std::ostringstream os;
  os << lo << " .. " << hi;
  if (!unit.empty()) os << " " << unit;
  return os.str();
}

}  // namespace

template <typename T>
T ScenarioReader::Scalar(const std::string& key, T def, T lo, T hi, const std::string& unit,
                         const char* type) {
  known_.insert(key);
  const Layer* layer = nullptr;
  T v = def;
  if (const YAML::Node n = Find(key, &layer); n.IsDefined()) {
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<T>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) FailAt(*layer, n, Path(key), std::string("not ") + type, Range(lo, hi, unit));
    if (!(std::isfinite(static_cast<double>(v)) && v >= lo && v <= hi)) {
      std::ostringstream what;
      what << v << " is out of range";
      FailAt(*layer, n, Path(key), what.str(), Range(lo, hi, unit));
    }
  }
  return v;
}

double ScenarioReader::Number(const std::string& key, double def, double lo, double hi,
                              const std::string& unit) {
  const double v = Scalar<double>(key, def, lo, hi, unit, "a number");
  out_[key] = ShortestDecimal(v);
  return v;
}

long ScenarioReader::Integer(const std::string& key, long def, long lo, long hi) {
  const long v = Scalar<long>(key, def, lo, hi, "", "a whole number");
  out_[key] = v;
  return v;
}

bool ScenarioReader::Bool(const std::string& key, bool def) {
  known_.insert(key);
  const Layer* layer = nullptr;
  bool v = def;
  if (const YAML::Node n = Find(key, &layer); n.IsDefined()) {
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      FailAt(*layer, n, Path(key), "not true or false", "true, false");
    }
  }
  out_[key] = v;
  return v;
}

std::string ScenarioReader::Text(const std::string& key, const std::string& def) {
  known_.insert(key);
  const Layer* layer = nullptr;
  std::string v = def;
  if (const YAML::Node n = Find(key, &layer); n.IsDefined()) {
    if (!n.IsScalar()) FailAt(*layer, n, Path(key), "not a text value", "a string");
    v = n.as<std::string>();
  }
  out_[key] = v;
  return v;
}

std::string ScenarioReader::Choice(const std::string& key, const std::string& def,
                                   const std::vector<std::string>& allowed) {
  const Layer* layer = nullptr;
  const YAML::Node n = Find(key, &layer);
  const std::string v = Text(key, def);
  for (const std::string& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  FailAt(*layer, n, Path(key), "'" + v + "' is not one of the choices", list);
}

Eigen::VectorXd ScenarioReader::Numbers(const std::string& key, const Eigen::VectorXd& def, double lo,
                                        double hi, const std::string& unit) {
  std::optional<Eigen::VectorXd> v = OptionalNumbers(key, static_cast<int>(def.size()), lo, hi, unit);
  if (!v) {
    v = def;
    YAML::Node seq(YAML::NodeType::Sequence);
    for (int i = 0; i < def.size(); ++i) seq.push_back(ShortestDecimal(def[i]));
    seq.SetStyle(YAML::EmitterStyle::Flow);
    out_[key] = seq;
  }
  return *v;
}

std::optional<Eigen::VectorXd> ScenarioReader::OptionalNumbers(const std::string& key, int n, double lo,
                                                               double hi, const std::string& unit) {
  known_.insert(key);
  const Layer* layer = nullptr;
  const YAML::Node node = Find(key, &layer);
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  const std::string allowed = std::to_string(n) + " numbers, each " + Range(lo, hi, unit);
  if (!node.IsSequence() || static_cast<int>(node.size()) != n)
    FailAt(*layer, node, Path(key), "expected a list of " + std::to_string(n) + " numbers", allowed);
  Eigen::VectorXd v(n);
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < n; ++i) {
    const YAML::Node item = node[i];
    try {
      v[i] = item.as<double>();
    } catch (const YAML::Exception&) {
      FailAt(*layer, item, Path(key) + "[" + std::to_string(i) + "]", "not a number", allowed);
    }
    if (!(std::isfinite(v[i]) && v[i] >= lo && v[i] <= hi))
      FailAt(*layer, item, Path(key) + "[" + std::to_string(i) + "]", "out of range", allowed);
    seq.push_back(ShortestDecimal(v[i]));
  }
  seq.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = seq;
  return v;
}

ScenarioReader ScenarioReader::Child(const std::string& key) {
  known_.insert(key);
  std::vector<Layer> sub;
  for (const Layer& l : layers_) {
    if (!l.node.IsMap()) continue;
    const YAML::Node& map = l.node;
    const YAML::Node v = map[key];
    if (v.IsDefined()) sub.push_back(Layer{v, l.source, l.from_set});
  }
  // Written nowhere: keep the file, so that an error can still name it.
  if (sub.empty() && !layers_.empty()) sub.push_back(Layer{YAML::Node(), layers_.back().source, false});
  YAML::Node out(YAML::NodeType::Map);
  out_[key] = out;
  return ScenarioReader(std::move(sub), Path(key), out_[key]);
}

std::vector<ScenarioReader> ScenarioReader::List(const std::string& key) {
  known_.insert(key);
  const Layer* layer = nullptr;
  std::vector<ScenarioReader> items;
  YAML::Node out(YAML::NodeType::Sequence);
  out_[key] = out;
  const YAML::Node node = Find(key, &layer);
  if (!node.IsDefined() || node.IsNull()) return items;
  if (!node.IsSequence()) FailAt(*layer, node, Path(key), "expected a list", "a YAML list (- item)");
  for (std::size_t i = 0; i < node.size(); ++i) {
    YAML::Node item_out(YAML::NodeType::Map);
    out_[key].push_back(item_out);
    items.emplace_back(std::vector<Layer>{Layer{node[i], layer->source, layer->from_set}},
                       Path(key) + "[" + std::to_string(i) + "]", out_[key][i]);
  }
  return items;
}

std::string ScenarioReader::SingleKey(const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const Layer& l = layers_.front();
  if (!l.node.IsMap() || l.node.size() != 1)
    FailAt(l, l.node, prefix_, "expected one entry naming the kind", list);
  if (!l.node.begin()->first.IsScalar()) FailAt(l, l.node, prefix_, "a key that is not a name", list);
  const std::string k = l.node.begin()->first.as<std::string>();
  for (const std::string& a : allowed)
    if (a == k) return k;
  FailAt(l, l.node.begin()->first, prefix_, "'" + k + "' is not a known kind", list);
}

void ScenarioReader::Finish() {
  std::string list;
  for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
  for (const Layer& l : layers_) {
    if (!l.node.IsMap()) continue;
    for (auto it = l.node.begin(); it != l.node.end(); ++it) {
      if (!it->first.IsScalar()) FailAt(l, it->first, prefix_, "a key that is not a name", "key: value");
      const std::string k = it->first.as<std::string>();
      if (!known_.count(k)) FailAt(l, it->first, Path(k), "unknown key", list.empty() ? "none" : list);
    }
  }
}

namespace {
// A scenario or calibration file is a few kB: this is far above any real one.
constexpr std::streamoff kMaxFileBytes = 1 << 20;

}  // namespace

YAML::Node ReadYamlFile(const std::string& file, const char* what, std::string* sha256) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(file + ": no such file (allowed: an existing YAML file, e.g. scenarios/examples/path.yaml)");
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file)) throw InputError(file + ": cannot read the " + what);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > kMaxFileBytes)
    throw InputError(file + ": " + std::to_string(size) + " bytes (allowed: a " + what + " of at most 1 MiB)");
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (text.find('\0') != std::string::npos) {
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find('\0')), '\n');
    throw InputError(file + ":" + std::to_string(line) + ": a NUL byte (allowed: a YAML text file)");
  }
  if (sha256) *sha256 = Sha256Hex(text);
  return LoadYaml(text, file, true);
}

std::string ResolvedPath(const std::string& given, const std::string& dir) {
  const std::filesystem::path p(given);
  return (p.is_absolute() ? p : std::filesystem::path(dir) / p).lexically_normal().string();
}

std::string PathBeside(const std::string& file, const std::string& given) {
  return ResolvedPath(given, std::filesystem::path(file).parent_path().string());
}

}  // namespace vfsim
