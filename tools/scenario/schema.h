// The scenario schema, declared once. Each config struct has a Serialize
// that names every field with its YAML key, unit, bounds and one line of
// meaning (archive.h); the struct's own value is the default. Two archives
// walk it: one reads a scenario (ScenarioReader: checked, with file:line
// messages, and the resolved scenario.yaml), one collects the declarations for
// the generated documentation (`vfsim schema --markdown`) and the JSON Schema
// (`--json`).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tools/scenario/archive.h"
#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"

namespace vfsim {

// Reads through a ScenarioReader (which owns the checks and the messages).
class ReadArchive final : public Archive {
 public:
  explicit ReadArchive(ScenarioReader reader) : r_(std::move(reader)) {}
  void Number(const char* key, double* v, double lo, double hi, const char* unit, const char* doc,
              Conv conv) override;
  void Integer(const char* key, long* v, long lo, long hi, const char* unit, const char* doc) override;
  void Bool(const char* key, bool* v, const char* doc) override;
  void Text(const char* key, std::string* v, const char* doc, const char* shown_default) override;
  void Choice(const char* key, std::string* v, const std::vector<std::string>& allowed, const char* doc) override;
  void Numbers(const char* key, Eigen::VectorXd* v, double lo, double hi, const char* unit, const char* doc,
               Conv conv) override;
  bool OptionalNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                       const char* doc, const char* shown_default, Conv conv) override;
  void RequiredNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                       const char* doc) override;
  bool JointNumbers(const char* key, int joints, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                    const char* doc, const char* shown_default, Conv conv) override;
  void Child(const char* key, const char* doc, const std::function<void(Archive*)>& body) override;
  bool OptionalChild(const char* key, const char* doc, const char* shown_default,
                     const std::function<void(Archive*)>& body) override;
  void List(const char* key, const char* doc, const std::function<void(Archive*, int)>& element) override;
  void OneOf(const std::vector<Alternative>& alternatives) override;
  void External(const char* key, const char* doc, const char* shape) override;
  void Required(const char* key, const char* allowed) override {
    if (!r_.Has(key)) r_.Fail(key, "missing", allowed);
  }
  bool reading() const override { return true; }
  bool Has(const char* key) const override { return r_.Has(key); }
  [[noreturn]] void Fail(const std::string& key, const std::string& what, const std::string& allowed) const override {
    r_.Fail(key, what, allowed);
  }
  // Refuses unknown keys.
  void Finish() { r_.Finish(); }
  ScenarioReader& reader() { return r_; }

 private:
  ScenarioReader r_;
};

// One declared field, for the documentation.
struct FieldDoc {
  enum class Kind { kNumber, kInteger, kBool, kText, kChoice, kNumbers, kMap, kList, kOneOf, kExternal };
  Kind kind = Kind::kNumber;
  std::string key;  // this level's key; for kOneOf alternatives, the kind name
  std::string doc, unit, shown_default;
  double lo = 0, hi = 0;
  int size = 0;                      // kNumbers
  bool per_joint = false;            // kNumbers: one per joint, 1 to kMaxJoints
  bool optional = false;             // no default value: absent unless given
  bool required = false;             // must be given
  std::vector<std::string> choices;  // kChoice
  std::string default_text;          // the default as the file would write it
  std::vector<FieldDoc> children;    // kMap, kList (the element), kOneOf (alternatives)
  bool human = false;                // a documented human range (Archive::HumanRange)
  double human_lo = 0, human_hi = 0;
  std::string human_basis;
};

// The field at a dotted key below `root` ("hand.effort.bias_N"), or null.
const FieldDoc* FieldAt(const FieldDoc& root, const std::string& dotted);

// A documented human range, by its dotted key.
struct HumanRangeDoc {
  std::string key;
  double lo = 0, hi = 0;
  std::string unit, basis;
};
// Every human range declared under `root`, in declaration order.
std::vector<HumanRangeDoc> HumanRanges(const FieldDoc& root);

// Collects the declarations.
class DocArchive final : public Archive {
 public:
  explicit DocArchive(FieldDoc* root) : node_(root) {}
  void Number(const char* key, double* v, double lo, double hi, const char* unit, const char* doc,
              Conv conv) override;
  void Integer(const char* key, long* v, long lo, long hi, const char* unit, const char* doc) override;
  void Bool(const char* key, bool* v, const char* doc) override;
  void Text(const char* key, std::string* v, const char* doc, const char* shown_default) override;
  void Choice(const char* key, std::string* v, const std::vector<std::string>& allowed, const char* doc) override;
  void Numbers(const char* key, Eigen::VectorXd* v, double lo, double hi, const char* unit, const char* doc,
               Conv conv) override;
  bool OptionalNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                       const char* doc, const char* shown_default, Conv conv) override;
  void RequiredNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                       const char* doc) override;
  bool JointNumbers(const char* key, int joints, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                    const char* doc, const char* shown_default, Conv conv) override;
  void Child(const char* key, const char* doc, const std::function<void(Archive*)>& body) override;
  bool OptionalChild(const char* key, const char* doc, const char* shown_default,
                     const std::function<void(Archive*)>& body) override;
  void List(const char* key, const char* doc, const std::function<void(Archive*, int)>& element) override;
  void OneOf(const std::vector<Alternative>& alternatives) override;
  void External(const char* key, const char* doc, const char* shape) override;
  void HumanRange(const char* key, double lo, double hi, const char* basis) override;
  void Required(const char* key, const char* allowed) override;
  bool reading() const override { return false; }
  bool Has(const char*) const override { return false; }
  [[noreturn]] void Fail(const std::string& key, const std::string& what, const std::string& allowed) const override;

 private:
  FieldDoc& Add(FieldDoc::Kind kind, const char* key, const char* doc, const char* unit = "");
  FieldDoc* node_;
  std::string required_next_;  // Required said of a field not yet declared
};

// A file format's documentation from its declaration: `declare(archive, T*)`
// run over a scratch T by a DocArchive.
template <typename T, typename Declare>
FieldDoc DocumentOf(Declare declare) {
  FieldDoc root;
  root.kind = FieldDoc::Kind::kMap;
  DocArchive a(&root);
  T scratch;
  declare(&a, &scratch);
  return root;
}

// What a declaration reads beyond the archive (its lists of any length, its
// value trees), from the file ReadThrough opened: its root, and its layer for
// file:line. A declaration is given null when it documents.
struct OwnFileSource {
  const YAML::Node& root;
  const Layer& layer;
};

// One of vfsim's own files read through its declaration: the file read and
// checked (ReadYamlFile, `what` naming it), its `kind:` required, then
// `declare(archive, T*, const OwnFileSource*)` and every key left unread refused.
template <typename T, typename Declare>
T ReadThrough(const std::string& path, const char* what, FileKind kind, Declare declare) {
  const YAML::Node root = ReadYamlFile(path, what);
  RequireKind(root, path, kind);
  const Layer layer{root, path};
  const OwnFileSource source{root, layer};
  T out;
  ReadArchive a(ScenarioReader({layer}, "", YAML::Node(YAML::NodeType::Map)));
  declare(&a, &out, &source);
  a.Finish();
  return out;
}

// The generated documentation: the field table of scenarios/README.md.
std::string SchemaMarkdown(const FieldDoc& root);
// A JSON Schema (draft 2020-12) of a scenario file: one scenario, or a base
// with named scenarios.
std::string SchemaJson(const FieldDoc& root);
// A JSON Schema of one of vfsim's own files (`kind` names it, `what` says
// what it is): its fields as they are declared.
std::string FormatSchemaJson(const FieldDoc& root, const std::string& kind, const std::string& what);

}  // namespace vfsim
