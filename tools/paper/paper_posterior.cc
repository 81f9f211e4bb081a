// The prediction bands conditioned on the None rows: the study file, its
// runs, people.csv, and REPORT.md's section.
#include "tools/paper/paper_posterior.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "controller/number_format.h"
#include "tools/experiment/calibration.h"
#include "tools/paper/paper_findings.h"
#include "tools/paper/paper_runs.h"
#include "tools/scenario/build_info.h"
#include "tools/scenario/file_kind.h"
#include "tools/scenario/scenario_reader.h"
#include "tools/scenario/scenario_schema.h"
#include "tools/scenario/schema.h"
#include "tools/scenario/sha256.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

const char* kVariants[] = {"documented", "uncited held", "uncited widened"};

std::string VariantDir(const std::string& v) {
  std::string d = v;
  std::replace(d.begin(), d.end(), ' ', '_');
  return d;
}

// The design of one variant: every documented human range; the uncited ones
// left out (held at their defaults) or widened about their middle, within
// the field's own bounds.
Design DesignOf(const PosteriorStudy& study, const std::string& variant) {
  Design d;
  d.samples = variant == kVariants[0] ? study.draws : study.uncited_draws;
  d.kind = "lhs";
  d.seed = study.seed;
  const FieldDoc schema = ScenarioSchema();
  for (const HumanRangeDoc& h : HumanRanges(schema)) {
    const bool uncited = std::find(study.uncited.begin(), study.uncited.end(), h.key) != study.uncited.end();
    if (uncited && variant == kVariants[1]) continue;
    double lo = h.lo, hi = h.hi;
    if (uncited && variant == kVariants[2]) {
      const double mid = (lo + hi) / 2, half = study.widen * (hi - lo) / 2;
      lo = mid - half, hi = mid + half;
      // Within what the field accepts (a stiffness stays positive, a share within 0 .. 1).
      const FieldDoc* at = FieldAt(schema, h.key);
      if (at) lo = std::max(lo, at->lo), hi = std::min(hi, at->hi);
    }
    d.bounds.push_back({h.key, lo, hi});
  }
  return d;
}


const PaperCell& PaperOf(const PaperValues& paper, const std::string& experiment, const std::string& law) {
  return paper.Table(experiment == "translational" ? "table1" : "table2").at(law);
}

double PaperCellOf(const PaperValues& paper, const std::string& cell) {
  const std::string experiment = cell.substr(0, cell.find('/'));
  const std::string law = cell.substr(cell.find('/') + 1, cell.rfind('/') - cell.find('/') - 1);
  const PaperCell& p = PaperOf(paper, experiment, law);
  return cell.substr(cell.rfind('/') + 1) == "pos" ? p.pos_mm : p.ori_deg;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

PosteriorStudy ReadPosteriorStudy(const std::string& path) {
  OwnFile file(path, "posterior study", FileKind::kPosterior);
  PosteriorStudy s;
  s.path = path;
  ScenarioReader& r = file.reader;  // OwnFile has taken `kind:`
  s.draws = static_cast<int>(r.Integer("draws", 256, 16, 100000));
  s.seed = static_cast<std::uint64_t>(r.Integer("seed", 1, 0, 1L << 53));
  {
    RequireKey(r, "tolerance", "{factor, basis}");
    ScenarioReader t = r.Child("tolerance");
    s.tolerance = t.Number("factor", 2, 1.01, 100, "a factor either way of the paper's None cells");
    s.tolerance_basis = RequiredText(t, "basis");
    t.Finish();
  }
  if (r.Has("uncited")) {
    ScenarioReader u = r.Child("uncited");
    s.uncited_draws = static_cast<int>(u.Integer("draws", 128, 16, 100000));
    s.widen = u.Number("widen", 1.5, 1.01, 10, "how many times as wide");
    u.Skip("keys");
    u.Finish();
    const YAML::Node keys = NodeAt(file.root, "uncited.keys");
    std::set<std::string> human;
    for (const HumanRangeDoc& h : HumanRanges(ScenarioSchema())) human.insert(h.key);
    if (!keys.IsSequence() || keys.size() == 0)
      throw InputError(Where(file.layer, keys.IsDefined() ? keys : file.root) +
                       "uncited.keys: expected a list of human ranges (allowed: the scenario schema's human ranges)");
    for (const YAML::Node& k : keys) {
      const std::string key = k.IsScalar() ? k.Scalar() : "";
      if (!human.count(key)) {
        std::string allowed;
        for (const std::string& h : human) allowed += (allowed.empty() ? "" : ", ") + h;
        throw InputError(Where(file.layer, k) + "uncited.keys: '" + key + "' is not a documented human range (allowed: " +
                         allowed + ")");
      }
      s.uncited.push_back(key);
    }
  }
  r.Finish();
  return s;
}

std::vector<std::string> PosteriorCells() {
  std::vector<std::string> cells;
  for (const PaperGroup& g : PaperMatrix())
    if (g.table)
      for (const char* q : {"pos", "ori"}) cells.push_back(g.experiment + "/" + g.law + "/" + q);
  return cells;
}

bool KeptBy(const Person& p, const PaperValues& paper, double tolerance) {
  for (const std::string& cell : PosteriorCells()) {
    if (cell.find("/none/") == std::string::npos) continue;
    const auto it = p.cells.find(cell);
    if (it == p.cells.end() || !std::isfinite(it->second) || it->second <= 0) return false;
    const double ratio = it->second / PaperCellOf(paper, cell);
    if (ratio > tolerance || ratio < 1 / tolerance) return false;
  }
  return true;
}

std::string PosteriorInputsHash(const std::string& paper_dir) {
  std::string all = Sha256File(paper_dir + "/posterior.yaml") + Sha256File(paper_dir + "/fitted.yaml");
  std::set<std::string> files;
  for (const PaperGroup& g : PaperMatrix())
    if (g.table) files.insert(g.file);
  for (const std::string& f : files) all += Sha256File(paper_dir + "/" + f);
  return Sha256Hex(all);
}

std::vector<Person> RunPosterior(const std::string& paper_dir, const PosteriorStudy& study, int jobs,
                                 const std::string& out_dir, bool resume, const Shard& shard, bool progress,
                                 const std::atomic<bool>* stop, std::ostream& log) {
  const PaperValues paper = ReadPaperValues(paper_dir + "/paper_values.yaml");
  SweepOptions options;
  options.jobs = jobs;
  options.shard = shard;
  options.existing = resume ? ExistingOutput::kResume : ExistingOutput::kForce;
  options.progress = true;
  options.tty = progress;
  options.stop = stop;
  std::vector<Person> people;
  std::vector<std::string> keys;  // the documented design's, for people.csv's columns
  for (const std::string variant : kVariants) {
    if (variant != kVariants[0] && study.uncited.empty()) continue;
    const Design design = DesignOf(study, variant);
    if (variant == kVariants[0])
      for (const Bound& b : design.bounds) keys.push_back(b.key);
    std::vector<Person> these(static_cast<std::size_t>(design.samples));
    for (std::size_t i = 0; i < these.size(); ++i) these[i].variant = variant, these[i].draw = static_cast<int>(i);
    for (const PaperGroup& g : PaperMatrix()) {
      if (!g.table) continue;
      if (stop && stop->load()) return {};
      log << "posterior, " << variant << ": " << g.experiment << ", " << g.law << " (" << design.samples
          << " people)\n";
      // A shard runs into shards/K_of_N/; the run that gathers them merges
      // every shard's folder of this row into runs/ first, then resumes there.
      const std::string row_dir = VariantDir(variant) + "/" + g.dir;
      const std::string dir = shard.count > 1 ? out_dir + "/shards/" + std::to_string(shard.index) + "_of_" +
                                                    std::to_string(shard.count) + "/" + row_dir
                                              : out_dir + "/runs/" + row_dir;
      if (shard.count == 1 && !fs::exists(dir + "/sweep.json") && fs::exists(out_dir + "/shards")) {
        std::vector<std::string> parts;
        for (const fs::directory_entry& e : fs::directory_iterator(out_dir + "/shards"))
          if (fs::exists(e.path() / row_dir / "sweep.json")) parts.push_back((e.path() / row_dir).string());
        std::sort(parts.begin(), parts.end());
        std::vector<std::string> columns;
        if (!parts.empty()) MergeSweeps(parts, dir, ExistingOutput::kForce, &columns);
      }
      const SweepResult result = RunSweep(PeopleSpec(paper_dir, g, design), options, dir);
      for (std::size_t i = 0; i < result.rows.size() && i < these.size(); ++i) {
        const SweepRow& row = result.rows[i];
        const std::size_t first = row.point.values.size() - design.bounds.size();
        for (std::size_t k = 0; k < design.bounds.size(); ++k)
          these[i].values[design.bounds[k].key] = std::stod(row.point.values[first + k]);
        if (!row.ran || row.summary.status != RunStatus::kCompleted) continue;
        these[i].cells[g.experiment + "/" + g.law + "/pos"] = row.summary.mean_pos_mm;
        these[i].cells[g.experiment + "/" + g.law + "/ori"] = row.summary.mean_ori_deg;
      }
    }
    people.insert(people.end(), these.begin(), these.end());
  }
  if (shard.count > 1) {
    log << "posterior: shard " << shard.index << " of " << shard.count
        << " done; people.csv is written by a run without --shard, with --resume, once every shard is\n";
    return {};
  }
  for (Person& p : people) p.kept = KeptBy(p, paper, study.tolerance);
  std::ostringstream csv;
  csv << "# vfsim " << GitCommit() << ": the posterior study of scenarios/paper/posterior.yaml\n"
      << "# inputs " << PosteriorInputsHash(paper_dir) << "\n"
      << "variant,draw";
  for (const std::string& k : keys) csv << "," << k;
  for (const std::string& c : PosteriorCells()) csv << "," << c;
  csv << ",kept\n";
  for (const Person& p : people) {
    csv << p.variant << "," << p.draw;
    for (const std::string& k : keys) {
      const auto it = p.values.find(k);
      csv << "," << (it == p.values.end() ? std::string() : ShortestDecimal(it->second));
    }
    for (const std::string& c : PosteriorCells()) {
      const auto it = p.cells.find(c);
      csv << "," << (it == p.cells.end() ? std::string() : ShortestDecimal(it->second));
    }
    csv << "," << (p.kept ? 1 : 0) << "\n";
  }
  fs::create_directories(out_dir);
  WriteTextFile(out_dir + "/people.csv", csv.str());
  log << "wrote " << out_dir << "/people.csv\n";
  return people;
}

std::vector<Person> ReadPeople(const std::string& path, std::string* inputs, std::string* made_by) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": no such file (allowed: people.csv written by `vfsim reproduce --posterior`)");
  std::string line;
  std::vector<std::string> columns;
  std::vector<Person> people;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("# inputs ", 0) == 0) {
      *inputs = line.substr(9);
      continue;
    }
    if (line.rfind("# vfsim ", 0) == 0) {
      *made_by = line.substr(8, line.find(':') - 8);
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = SplitCsv(line);
    if (columns.empty()) {
      columns = f;
      continue;
    }
    if (f.size() != columns.size())
      throw InputError(path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) + " fields where the header has " +
                       std::to_string(columns.size()) + " (allowed: people.csv as vfsim wrote it)");
    Person p;
    p.variant = f[0];
    p.draw = std::stoi(f[1]);
    for (std::size_t i = 2; i + 1 < f.size(); ++i) {
      if (f[i].empty()) continue;
      (columns[i].find('/') != std::string::npos ? p.cells : p.values)[columns[i]] = std::stod(f[i]);
    }
    p.kept = f.back() == "1";
    people.push_back(std::move(p));
  }
  return people;
}

namespace {

// The drawn values that spread a cell over the kept people (documented
// ranges) most: the two largest |Spearman rho|, in words.
std::string WhatSpreads(const std::vector<Person>& people, const std::string& cell) {
  std::vector<const Person*> kept;
  for (const Person& p : people)
    if (p.variant == kVariants[0] && p.kept && p.cells.count(cell)) kept.push_back(&p);
  if (kept.size() < 4) return "too few kept to say";
  std::vector<std::pair<double, std::string>> rho;
  for (const auto& [key, unused] : kept.front()->values) {
    std::vector<double> x, y;
    for (const Person* p : kept) x.push_back(p->values.at(key)), y.push_back(p->cells.at(cell));
    rho.push_back({RankCorrelation(x, y), key});
  }
  std::sort(rho.begin(), rho.end(), [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
  std::string words;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, rho.size()); ++i)
    words += (i ? "; " : "") + std::string("`") + rho[i].second + "` ρ " + Fixed(rho[i].first, 2) + " (ρ² " +
             Fixed(rho[i].first * rho[i].first, 2) + ")";
  return words;
}

}  // namespace

void WritePosterior(std::ostream& md, const std::string& paper_dir, const PaperValues& paper,
                    const std::string& people_csv, const std::map<std::string, double>& fit_cells) {
  if (!fs::exists(people_csv) || !fs::exists(paper_dir + "/posterior.yaml")) return;
  const PosteriorStudy study = ReadPosteriorStudy(paper_dir + "/posterior.yaml");
  std::string inputs, made_by;
  const std::vector<Person> people = ReadPeople(people_csv, &inputs, &made_by);
  md << "## Prediction bands conditioned on the None rows\n\n";
  if (inputs != PosteriorInputsHash(paper_dir))
    md << "**Stale:** `" << fs::path(people_csv).filename().string()
       << "` was made from another study file, fit or scenarios than these; rerun `vfsim reproduce --posterior`. "
          "The bands below are of those.\n\n";
  if (made_by != GitCommit())
    md << "**Made by another build:** vfsim " << made_by << ", not this one (" << GitCommit()
       << "); its runs may not be this code's. Rerun `vfsim reproduce --posterior` to refresh it.\n\n";
  md << "People drawn from the hand's documented human ranges (a Latin hypercube, `scenarios/paper/posterior.yaml`), "
        "each person's six table rows run once at the fit's robot and sensor; a person is kept whose four None cells "
        "are each within a factor "
     << ShortestDecimal(study.tolerance) << " of the paper's (approximate Bayesian computation by rejection). The "
     << "tolerance, and why, was written in the study file before the predicted cells were looked at: "
     << study.tolerance_basis << " The bands are the predicted cells' 5–95 % over the people kept. Made by vfsim "
     << made_by << ".\n\n";
  std::string uncited;
  for (const std::string& k : study.uncited) uncited += (uncited.empty() ? "`" : ", `") + k + "`";
  if (!uncited.empty())
    md << "Ranges with no cited basis (" << uncited << ") are also held at their defaults and widened "
       << ShortestDecimal(study.widen) << "× about their middle, each with " << study.uncited_draws
       << " people: the bands' width with and without what is not sourced.\n\n";
  // The columns: every documented person (no conditioning), then the people
  // kept of each variant.
  struct Column {
    std::string variant, title;
    bool kept_only;
  };
  std::vector<Column> columns;
  for (const char* v : kVariants) {
    if (!std::any_of(people.begin(), people.end(), [&](const Person& p) { return p.variant == v; })) continue;
    if (std::string(v) == kVariants[0]) columns.push_back({v, "documented, every person", false});
    columns.push_back({v, std::string(v) + ", kept", true});
  }
  md << "| cell | paper |";
  for (const Column& c : columns) md << " " << c.title << ": 5 % · 50 % · 95 % |";
  md << " why the kept band is that wide |\n|---|---|";
  for (std::size_t i = 0; i <= columns.size(); ++i) md << "---|";
  md << "\n| people | |";
  for (const Column& c : columns) {
    int kept = 0, all = 0, faulted = 0;
    for (const Person& p : people)
      if (p.variant == c.variant) all += 1, kept += p.kept, faulted += p.cells.size() < PosteriorCells().size();
    md << " " << (c.kept_only ? std::to_string(kept) + " kept of " : std::string()) << all
       << (faulted ? " (" + std::to_string(faulted) + " with a run that faulted)" : std::string()) << " |";
  }
  md << " |\n";
  int inside = 0, within = 0, predicted = 0, either = 0;
  for (const std::string& cell : PosteriorCells()) {
    if (cell.find("/none/") != std::string::npos) continue;
    const double p = PaperCellOf(paper, cell);
    md << "| " << cell << " | " << Significant(p, 4) << " |";
    for (const Column& c : columns) {
      std::vector<double> x;
      for (const Person& q : people)
        if (q.variant == c.variant && (q.kept || !c.kept_only) && q.cells.count(cell)) x.push_back(q.cells.at(cell));
      const double lo = Quantile(x, 0.05), mid = Quantile(x, 0.5), hi = Quantile(x, 0.95);
      const bool in = !x.empty() && p >= lo && p <= hi;
      if (c.variant == kVariants[0] && c.kept_only) {
        ++predicted;
        inside += in;
        within += !x.empty() && mid >= p / 2 && mid <= 2 * p;
        const auto fit = fit_cells.find(cell);
        either += in || (fit != fit_cells.end() && fit->second >= p / 2 && fit->second <= 2 * p);
      }
      md << " " << (x.empty() ? std::string("nobody kept") : Significant(lo, 3) + " · " + Significant(mid, 3) + " · " +
                                                                  Significant(hi, 3) + (in ? " ✓" : ""))
         << " |";
    }
    md << " " << WhatSpreads(people, cell) << " |\n";
  }
  md << "\n**Predicted cells whose conditioned band (documented ranges) holds the paper's value: " << inside << " of "
     << predicted << "**; whose median is within 2×: " << within << " of " << predicted
     << "; within 2× at the fit (the tables) or inside the conditioned band: " << either << " of " << predicted
     << ". ✓: the paper's value inside the band. A band is as wide as the people the None rows let through: a wide one says the predicted cell "
        "depends on what the None rows do not fix. Why a band is that wide: the drawn values whose rank correlation "
        "with the cell over the kept people (documented ranges) is largest, ρ² the share of the cell's rank variance "
        "each alone would explain.\n\n";
}

}  // namespace vfsim
