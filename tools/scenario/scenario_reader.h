// Reading scenario YAML with the checks a user deserves: every key known,
// every value of the right type and within bounds, and an error that names
// `file:line: key: what is wrong (allowed: ...)`. Values come from layers in
// precedence order (--set overrides, then a variant, then the base), looked up
// rather than merged so each keeps the file and line it came from. Every value
// read, defaults included, is recorded into a resolved YAML tree.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "controller/number_format.h"
#include "controller/spatial.h"

namespace vfsim {

// Bad user input; the message is complete and ready to print.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// YAML text to a node, refusing with InputError ("source:line: ..." with
// lines, "source: ..." without) what a scenario must not contain though YAML
// allows it: aliases and anchors, duplicate keys, keys that are maps or lists,
// several documents, nesting deeper than 32 levels.
YAML::Node LoadYaml(const std::string& text, const std::string& source, bool with_lines);

// A YAML file a user wrote, read and checked as LoadYaml does: InputError if
// it is missing, unreadable, over 1 MiB or holds a NUL byte; `what` names it
// in those messages ("scenario file"). `sha256`: the text's checksum.
YAML::Node ReadYamlFile(const std::string& file, const char* what = "file", std::string* sha256 = nullptr);

// A path a file gives: as given if absolute, else relative to `dir`
// (normalised lexically: no "." or ".." left that the text did not need).
std::string ResolvedPath(const std::string& given, const std::string& dir);
// The same relative to the directory of `file`: how every path written in a
// scenario, calibration or fit file is read.
std::string PathBeside(const std::string& file, const std::string& given);

struct Layer {
  YAML::Node node;     // a map (or undefined)
  std::string source;  // the file, or "--set key=value"
  bool from_set = false;
  Layer() = default;
  Layer(YAML::Node n, std::string s, bool set = false) : node(std::move(n)), source(std::move(s)), from_set(set) {}
  Layer(const Layer&) = default;
  // Assignment rebinds the node: YAML::Node's own operator= writes through to
  // the node it refers to, so a vector of layers that shifts by assignment
  // (insert, erase) would overwrite the documents themselves.
  Layer& operator=(const Layer& other) {
    node.reset(other.node);
    source = other.source;
    from_set = other.from_set;
    return *this;
  }
};

class ScenarioReader {
 public:
  ScenarioReader(std::vector<Layer> layers, std::string prefix, YAML::Node out);

  double Number(const std::string& key, double def, double lo, double hi, const std::string& unit);
  long Integer(const std::string& key, long def, long lo, long hi);
  bool Bool(const std::string& key, bool def);
  std::string Text(const std::string& key, const std::string& def);
  std::string Choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& allowed);
  // A list of n numbers, each within [lo, hi].
  Eigen::VectorXd Numbers(const std::string& key, const Eigen::VectorXd& def, double lo, double hi,
                          const std::string& unit);
  std::optional<Eigen::VectorXd> OptionalNumbers(const std::string& key, int n, double lo, double hi,
                                                 const std::string& unit);
  bool Has(const std::string& key) const;
  // Accepts key in Finish without reading it or recording it (a key read by
  // another reader, and not part of the resolved scenario).
  void Skip(const std::string& key) { known_.insert(key); }

  // The sub-map at key, from every layer that has it.
  ScenarioReader Child(const std::string& key);
  // A list at key, taken whole from the highest layer that has one; each
  // element a map read by its own reader.
  std::vector<ScenarioReader> List(const std::string& key);
  // For a list element written as {name: {...}}: its single key.
  std::string SingleKey(const std::vector<std::string>& allowed);

  // Refuses any key in any layer that nobody asked for.
  void Finish();

  [[noreturn]] void Fail(const std::string& key, const std::string& what,
                         const std::string& allowed) const;
  // "file:line" of a (dotted) key as Fail would name it, for a message about
  // a file the key points to.
  std::string WhereIs(const std::string& key) const;
  const std::string& prefix() const { return prefix_; }

 private:
  // Reads key as a T within [lo, hi]; `type` names it in messages.
  template <typename T>
  T Scalar(const std::string& key, T def, T lo, T hi, const std::string& unit, const char* type);
  // The value at key in the highest layer that has it (undefined if none).
  YAML::Node Find(const std::string& key, const Layer** layer) const;
  [[noreturn]] void FailAt(const Layer& layer, const YAML::Node& node, const std::string& key,
                           const std::string& what, const std::string& allowed) const;
  // "file:line: " (or "--set k=v: ") of where key is written, for Fail and WhereIs.
  std::string Located(const std::string& key) const;
  std::string Path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  std::vector<Layer> layers_;
  std::string prefix_;
  YAML::Node out_;
  std::set<std::string> known_;
};

// "file:line: " for a node of a layer (or "--set k=v: ").
std::string Where(const Layer& layer, const YAML::Node& node);

// For keys of vfsim's own files read by hand (the ledger, the posterior
// study, a fit's value trees), where a key must be given: missing is refused
// naming the key and what it must be. Declared fields use Archive::Required.
void RequireKey(const ScenarioReader& r, const std::string& key, const char* allowed);
std::string RequiredText(ScenarioReader& r, const std::string& key);

// The node at a dotted key ("a.b.c") of a map, or an undefined node; looks
// without creating entries and without writing through.
YAML::Node NodeAt(const YAML::Node& map, const std::string& dotted);

// Every leaf of a map as (dotted key, node), in the map's order.
std::vector<std::pair<std::string, YAML::Node>> LeafNodes(const YAML::Node& map);

// Parses "a.b.c=value" into the layer {a: {b: {c: value}}}; value is YAML.
// `flag` names where the assignment came from in messages ("--set k=v: ...").
Layer SetOverride(const std::string& assignment, const std::string& flag = "--set");

}  // namespace vfsim
