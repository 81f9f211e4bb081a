// The abstract archive a config struct's Serialize names its fields to (key,
// unit, bounds, meaning; the struct's value is the default), and the field
// helpers over it. Pure Eigen and the standard library: a law plugin declares
// its parameters through it and builds against vfsim::plugin with Eigen alone.
// The archives that read YAML and that document the fields are in schema.h.
#pragma once

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "controller/enum_names.h"
#include "controller/spatial.h"

namespace vfsim {

// How a file value becomes the struct's: mm -> m (/ 1000), deg -> rad
// (* pi / 180), or as it is. The loader has always converted this way, so
// resolved scenarios and results stay bit for bit what they were.
enum class Conv { kNone, kMm, kDeg };
double ToStruct(double file_value, Conv conv);
// A struct's value in the file's unit, to 12 significant digits when
// converted (2 deg stored in rad reads back as 2, not 2.0000000000000004).
double FileValue(double struct_value, Conv conv);

class Archive {
 public:
  virtual ~Archive() = default;
  // A number; the struct holds ToStruct(file value, conv). Bounds and unit
  // are the file's.
  virtual void Number(const char* key, double* v, double lo, double hi, const char* unit, const char* doc,
                      Conv conv = Conv::kNone) = 0;
  virtual void Integer(const char* key, long* v, long lo, long hi, const char* unit, const char* doc) = 0;
  virtual void Bool(const char* key, bool* v, const char* doc) = 0;
  // `shown_default`: the documented default when it is not a literal
  // ("the file stem"); empty: the value itself.
  virtual void Text(const char* key, std::string* v, const char* doc, const char* shown_default = "") = 0;
  virtual void Choice(const char* key, std::string* v, const std::vector<std::string>& allowed, const char* doc) = 0;
  // v->size() numbers, each within [lo, hi].
  virtual void Numbers(const char* key, Eigen::VectorXd* v, double lo, double hi, const char* unit, const char* doc,
                       Conv conv = Conv::kNone) = 0;
  // n numbers if the key is given (true), else v untouched. `shown_default`
  // says what applies without them.
  virtual bool OptionalNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                               const char* doc, const char* shown_default, Conv conv = Conv::kNone) = 0;
  // n numbers that must be given ("missing" otherwise).
  virtual void RequiredNumbers(const char* key, int n, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                               const char* doc) = 0;
  // One number per joint of the arm: `joints` of them when reading (the
  // count robot.names.joints gives), documented as 1 to kMaxJoints. With a
  // default of that count (v's) it is filled in as Numbers does; otherwise
  // v stays untouched unless given. True if given.
  virtual bool JointNumbers(const char* key, int joints, Eigen::VectorXd* v, double lo, double hi, const char* unit,
                            const char* doc, const char* shown_default, Conv conv = Conv::kNone) = 0;
  // A nested map.
  virtual void Child(const char* key, const char* doc, const std::function<void(Archive*)>& body) = 0;
  // A nested map that may be absent (true: present, body read); documented as
  // a map with its fields.
  virtual bool OptionalChild(const char* key, const char* doc, const char* shown_default,
                             const std::function<void(Archive*)>& body) = 0;
  // A list of maps, taken whole from the highest layer; `element` is called
  // for each (with its index), once with index -1 for the documentation.
  virtual void List(const char* key, const char* doc, const std::function<void(Archive*, int)>& element) = 0;
  // A list element written as {kind: {...}}: one of the alternatives.
  struct Alternative {
    const char* key;
    const char* doc;
    std::function<void(Archive*)> body;
  };
  virtual void OneOf(const std::vector<Alternative>& alternatives) = 0;
  // A key another part of the program reads (documented with a pointer to it).
  virtual void External(const char* key, const char* doc, const char* shape) = 0;
  // The documented human range of the number just declared as `key` (a hand
  // parameter), in the file's unit, and where it comes from: what the paper
  // protocol lets a fit use and what the posterior study samples. Only the
  // documentation records it.
  virtual void HumanRange(const char* /*key*/, double /*lo*/, double /*hi*/, const char* /*basis*/) {}

  // The field just declared as `key` must be given (vfsim's own files write
  // every key): reading refuses it as missing, naming `allowed`; the
  // documentation marks it required.
  virtual void Required(const char* /*key*/, const char* /*allowed*/) {}

  // Reading only: is the key written anywhere; refuse it with the key named.
  virtual bool reading() const = 0;
  virtual bool Has(const char* key) const = 0;
  [[noreturn]] virtual void Fail(const std::string& key, const std::string& what, const std::string& allowed) const = 0;
};

// Fixed-size helpers over Numbers.
void Vec3Field(Archive* a, const char* key, Vec3* v, double lo, double hi, const char* unit, const char* doc,
               Conv conv = Conv::kNone);
// A two-element [min, max] range; refused if min > max.
void RangeField(Archive* a, const char* key, double* min, double* max, double lo, double hi, const char* unit,
                const char* doc);
// An enum, by its names.
template <typename E>
void EnumField(Archive* a, const char* key, E* v, const std::vector<std::pair<std::string, E>>& names,
               const char* doc) {
  std::string text;
  std::vector<std::string> allowed;
  for (const auto& [name, value] : names) {
    allowed.push_back(name);
    if (value == *v) text = name;
  }
  a->Choice(key, &text, allowed, doc);
  for (const auto& [name, value] : names)
    if (name == text) *v = value;
}

// An enum by its table of names (controller/enum_names.h), all of them or
// only those in `only`.
template <typename E, std::size_t N>
void EnumField(Archive* a, const char* key, E* v, const EnumName<E> (&table)[N], const char* doc,
               std::initializer_list<E> only = {}) {
  std::vector<std::pair<std::string, E>> names;
  for (const EnumName<E>& e : table)
    if (only.size() == 0 || std::find(only.begin(), only.end(), e.value) != only.end()) names.push_back({e.name, e.value});
  EnumField(a, key, v, names, doc);
}

// Fields that must be given (vfsim's own files write every key): declared,
// then Required (reading refuses them missing; the documentation says so).
inline void RequiredNumber(Archive* a, const char* key, double* v, double lo, double hi, const char* unit,
                           const char* doc) {
  a->Number(key, v, lo, hi, unit, doc);
  a->Required(key, "a number");
}
inline void RequiredText(Archive* a, const char* key, std::string* v, const char* doc) {
  a->Text(key, v, doc, "(required)");
  a->Required(key, "text");
}

// A list of structs: reading, each element declared into a new T appended to
// *list; documenting, into a scratch one.
template <typename T, typename Body>
void ListOf(Archive* a, const char* key, const char* doc, std::vector<T>* list, Body body) {
  a->List(key, doc, [&](Archive* e, int i) {
    if (i < 0) {
      T scratch;
      body(e, &scratch, i);
      return;
    }
    list->emplace_back();
    body(e, &list->back(), i);
  });
}

}  // namespace vfsim
