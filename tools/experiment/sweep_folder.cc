// A sweep's folder: sweep.json, sweep.csv, the points' rows, merge.
#include "tools/experiment/sweep_folder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/scenario/build_info.h"
#include "tools/experiment/csv.h"
#include "tools/experiment/parallel.h"
#include "tools/experiment/stats.h"
#include "tools/scenario/text_file.h"

namespace vfsim {

namespace fs = std::filesystem;
using nlohmann::ordered_json;


// What identifies a sweep, shard aside: sweep.json.
ordered_json SweepManifest(const SweepSpec& spec, const std::vector<std::string>& columns,
                      const std::vector<SweepPoint>& points, const std::string& provenance) {
  ordered_json j;
  j["vfsim_version"] = VFSIM_VERSION;
  j["git_commit"] = GitCommit();
  j["provenance"] = provenance;
  j["scenario"] = spec.recorded_file.empty() ? spec.file : spec.recorded_file;
  j["name"] = spec.name;
  j["sets"] = spec.sets;
  ordered_json varies = ordered_json::array();
  for (const Vary& v : spec.varies) varies.push_back({{"key", v.key}, {"values", v.values}});
  j["vary"] = varies;
  if (spec.design.samples > 0) {
    ordered_json bounds = ordered_json::array();
    for (const Bound& b : spec.design.bounds) bounds.push_back({{"key", b.key}, {"low", b.low}, {"high", b.high}});
    j["design"] = {{"kind", spec.design.kind}, {"samples", spec.design.samples}, {"seed", spec.design.seed},
                   {"bounds", bounds}};
  } else {
    j["design"] = nullptr;
  }
  j["trials"] = spec.trials;
  j["columns"] = columns;
  ordered_json list = ordered_json::array();
  for (const SweepPoint& p : points) list.push_back({{"dir", p.dir_name}, {"values", p.values}, {"seed", p.seed}});
  j["points"] = list;
  j["shard"] = nullptr;
  return j;
}

void WriteSweepJson(const fs::path& path, const ordered_json& j) { WriteTextFile(path.string(), j.dump(2) + "\n"); }

ordered_json ReadSweepJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read");
  try {
    return ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": not JSON: " + e.what());
  }
}

// The points of a sweep.json, in order, and its columns; InputError naming
// the file if it is not one vfsim wrote.
std::vector<SweepPoint> SweepPointsOf(const ordered_json& manifest, const fs::path& path, std::vector<std::string>* columns) {
  std::vector<SweepPoint> points;
  try {
    *columns = manifest.at("columns").get<std::vector<std::string>>();
    for (const ordered_json& j : manifest.at("points")) {
      SweepPoint p;
      p.dir_name = j.at("dir").get<std::string>();
      p.values = j.at("values").get<std::vector<std::string>>();
      p.seed = j.at("seed").get<std::uint64_t>();
      points.push_back(p);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not a sweep.json vfsim wrote (" + e.what() + ")");
  }
  return points;
}

// The row of a point, from its folder's summary.json (not run if none).
SweepRow ReadSweepRow(const fs::path& dir, const SweepPoint& p) {
  SweepRow r;
  r.point = p;
  const fs::path summary = dir / p.dir_name / "summary.json";
  if (!fs::exists(summary)) return r;
  r.ran = true;
  r.summary = ReadSummary(summary.string());
  return r;
}

void WriteSweepCsv(const fs::path& path, const std::string& provenance, const std::vector<std::string>& columns,
              const std::vector<SweepRow>& rows) {
  std::ostringstream csv;
  csv << "# " << provenance << "\n";
  csv << "run";
  for (const std::string& c : columns) csv << "," << CsvField(c);
  csv << ",seed,status";
  for (const RunFlag& f : RunFlags()) csv << "," << f.key;
  csv << ",mean_pos_mm,max_pos_mm,mean_ori_deg,max_ori_deg,t_half_pos_s\n";
  for (const SweepRow& r : rows) {
    csv << r.point.dir_name;
    for (const std::string& v : r.point.values) csv << "," << CsvQuoted(v);
    const SummaryDigest& d = r.summary;
    csv << "," << r.point.seed;
    if (!r.ran) {
      csv << ",not_run" << std::string(RunFlags().size() + 5, ',') << "\n";
      continue;
    }
    csv << "," << ToString(d.status);
    for (long n : d.flags) csv << "," << n;
    for (double v : {d.mean_pos_mm, d.max_pos_mm, d.mean_ori_deg, d.max_ori_deg, d.t_half_pos_s})
      csv << "," << Significant(v);
    csv << "\n";
  }
  WriteTextFile(path.string(), csv.str());
}

// The sweep's provenance line: vfsim and the checksums its points share.
std::string SweepProvenance(const std::vector<std::optional<Scenario>>& loaded) {
  std::set<std::string> models, tools;
  for (const auto& s : loaded) models.insert(s->provenance.model_sha256), tools.insert(s->provenance.tool_sha256);
  const Provenance& p = loaded.front()->provenance;
  const auto one = [](const std::set<std::string>& s) {
    return s.size() != 1 ? "varies (see summary.json)" : s.begin()->empty() ? "none (no tool)" : *s.begin();
  };
  return std::string("vfsim ") + VFSIM_VERSION + " commit " + GitCommit() + "; scenario sha256 " + p.scenario_sha256 +
         "; model sha256 " + one(models) + "; tool sha256 " + one(tools);
}

std::vector<SweepPoint> ReadSweepPoints(const std::string& dir, std::vector<std::string>* columns) {
  const fs::path path = fs::path(dir) / "sweep.json";
  return SweepPointsOf(ReadSweepJson(path), path, columns);
}

std::vector<SweepRow> MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir,
                                  ExistingOutput existing, std::vector<std::string>* columns, bool allow_missing) {
  std::optional<ordered_json> sweep;
  std::vector<std::string> shard_of;
  int count = 0;
  for (const std::string& d : dirs) {
    ordered_json m = ReadSweepJson(fs::path(d) / "sweep.json");
    const int n = m["shard"].is_null() ? 1 : m["shard"].value("count", 0);
    const int k = m["shard"].is_null() ? 0 : m["shard"].value("index", -1);
    m["shard"] = nullptr;
    if (!sweep) {
      sweep = m;
      count = n;
      shard_of.assign(static_cast<std::size_t>(std::max(n, 1)), "");
    } else if (m != *sweep || n != count) {
      throw InputError(d + ": a shard of another sweep than " + dirs.front() +
                       " (allowed: the shard folders of one `vfsim sweep ... --shard K/N` command, one vfsim build)");
    }
    if (k < 0 || k >= count) throw InputError(d + "/sweep.json: shard " + std::to_string(k) + " (allowed: 0 to N-1)");
    if (!shard_of[static_cast<std::size_t>(k)].empty())
      throw InputError(d + ": shard " + std::to_string(k) + "/" + std::to_string(count) + " again (also " +
                       shard_of[static_cast<std::size_t>(k)] + "; allowed: each shard once)");
    shard_of[static_cast<std::size_t>(k)] = d;
  }
  for (int k = 0; k < count; ++k)
    if (shard_of[static_cast<std::size_t>(k)].empty())
      throw InputError("shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is missing (allowed: every shard's folder once)");
  for (const std::string& d : dirs)
    if (fs::exists(out_dir) && fs::equivalent(d, out_dir))
      throw InputError("-o " + out_dir + ": is one of the shards (allowed: a new folder)");
  const std::vector<SweepPoint> points = SweepPointsOf(*sweep, fs::path(dirs.front()) / "sweep.json", columns);
  // Every point's row from its shard, read once, before anything is written:
  // the merge says which summaries are missing, and refuses points run with
  // other code than the rest.
  std::vector<SweepRow> rows;
  std::vector<fs::path> from;  // each point's folder in its shard
  std::vector<std::string> missing;
  std::map<std::string, std::string> code_of;  // code -> a point that ran with it
  for (std::size_t i = 0; i < points.size(); ++i) {
    const fs::path shard = shard_of[i % static_cast<std::size_t>(count)];
    rows.push_back(ReadSweepRow(shard, points[i]));
    from.push_back(shard / points[i].dir_name);
    if (!rows.back().ran) missing.push_back(from.back().string());
    else code_of.emplace(rows.back().summary.code, from.back().string());
  }
  if (!missing.empty() && !allow_missing) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 5) list += ", ... (" + std::to_string(missing.size()) + " in all)";
    throw InputError(std::to_string(missing.size()) + " of " + std::to_string(points.size()) +
                     " points have no summary.json: " + list +
                     " (allowed: run their shard again with `vfsim sweep ... --resume`, or `--allow-missing` to "
                     "merge them as not_run)");
  }
  // One code for every point: shards run with another plugin (or law) are not one sweep.
  if (code_of.size() > 1) {
    std::string list;
    for (const auto& [code, point] : code_of) list += (list.empty() ? "" : "; ") + point + ": " + (code.empty() ? "the scenario's law" : code);
    throw InputError("the shards' points ran with different code (" + list +
                     ") (allowed: shards run with the same plugin or law; run the odd shard again with --resume)");
  }
  PrepareOutputDir(out_dir, "-o", existing);
  const fs::path out(out_dir);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (fs::exists(from[i])) fs::copy(from[i], out / points[i].dir_name, fs::copy_options::recursive);
  WriteSweepJson(out / "sweep.json", *sweep);
  WriteSweepCsv(out / "sweep.csv", (*sweep)["provenance"].get<std::string>(), *columns, rows);
  return rows;
}

void PrintSweepTable(const std::vector<std::string>& columns, const std::vector<SweepRow>& rows, std::ostream& out) {
  std::map<std::vector<std::string>, std::vector<const SweepRow*>> groups;
  std::vector<std::vector<std::string>> order;
  for (const SweepRow& r : rows) {
    if (!r.ran) continue;
    if (!groups.count(r.point.values)) order.push_back(r.point.values);
    groups[r.point.values].push_back(&r);
  }
  for (const std::string& c : columns) out << c << "  ";
  out << "runs  faults  ";
  for (const RunFlag& f : RunFlags()) out << f.column << "  ";
  out << "mean_pos_mm  mean_ori_deg  max_pos_mm  max_ori_deg\n";
  for (const auto& key : order) {
    std::vector<double> pos, ori, maxp, maxo;
    int faults = 0;
    std::vector<int> flagged(RunFlags().size(), 0);  // runs with each flag
    for (const SweepRow* r : groups[key]) {
      const SummaryDigest& d = r->summary;
      pos.push_back(d.mean_pos_mm), ori.push_back(d.mean_ori_deg);
      maxp.push_back(d.max_pos_mm), maxo.push_back(d.max_ori_deg);
      faults += d.status != RunStatus::kCompleted;
      for (std::size_t i = 0; i < flagged.size(); ++i) flagged[i] += d.flags[i] != 0;
    }
    for (const std::string& v : key) out << v << "  ";
    out << groups[key].size() << "  " << faults << "  ";
    for (int n : flagged) out << n << "  ";
    out << PlusMinus(Of(pos), 4) << "  "
        << PlusMinus(Of(ori), 5) << "  " << Fixed(Of(maxp).mean, 4) << "  " << Fixed(Of(maxo).mean, 5)
        << "\n";
  }
}

}  // namespace vfsim
