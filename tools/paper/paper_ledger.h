// The ledger of every value the paper's scenarios rest on: declared once in
// scenarios/paper/ledger.yaml (each value's class and source), the fitted and
// chosen values taken from the fit itself, written into REPORT.md with each
// value's unit, its value per experiment and the cells it moves most (the
// committed sensitivity study). tests/paper fails if a value the scenarios,
// the fit or the sensitivity study name has no entry.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "controller/enum_names.h"

namespace vfsim {

// Where a value comes from. kFitted comes from the fit file, never from the
// ledger's own entries.
enum class LedgerClass { kStated, kPublished, kOurs, kChosen, kFitted };
inline constexpr EnumName<LedgerClass> kLedgerClassNames[] = {{LedgerClass::kStated, "stated"},
                                                              {LedgerClass::kPublished, "published"},
                                                              {LedgerClass::kOurs, "ours"},
                                                              {LedgerClass::kChosen, "chosen"},
                                                              {LedgerClass::kFitted, "fitted"}};

struct LedgerEntry {
  // A dotted scenario key; a hand script's values as hand.script.<kind>.<field>.
  std::string key;
  LedgerClass cls = LedgerClass::kOurs;
  // stated: the paper's sentence; published: the citation; ours: the basis;
  // chosen: on which rows, among what.
  std::string source;
  // A chosen value picked with a predicted cell in view: flagged in the report
  // and counted, until it is derived from a basis that names no predicted cell.
  bool predicted_cell_in_view = false;
};

struct Ledger {
  std::string path;
  std::vector<LedgerEntry> entries;
};

// InputError naming file:line and key for anything missing or unknown; the
// file must say `kind: ledger`.
Ledger ReadLedger(const std::string& path);

// Every key the cells rest on: the leaves of the paper's scenario files (their
// hand scripts' values as above), of the fit and of the sensitivity study.
std::vector<std::string> LedgerKeysRequired(const std::string& paper_dir);

// The required keys with neither an entry nor a place in the fit (fitted or chosen).
std::vector<std::string> MissingFromLedger(const std::string& paper_dir, const Ledger& ledger);

// REPORT.md's ledger section.
void WriteLedger(std::ostream& md, const std::string& paper_dir);

}  // namespace vfsim
