// A sweep's design: ranges, random designs, points, shards.
#include "tools/experiment/sweep_design.h"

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

namespace {

// Range and design values: 12 significant digits, so that 0:0.1:0.9 gives
// 0.3, not 0.30000000000000004.
std::string RangeValue(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  return Significant(v, 12);
}

bool ParseDouble(const std::string& text, double* v) {
  if (text.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*v);
}

constexpr std::size_t kMaxValues = 100000;

// "first:step:last" or "linspace(first,last,n)"; false if the text is neither.
bool ParseRange(const std::string& flag_text, const std::string& spec, std::vector<std::string>* values) {
  const std::string allowed = " (allowed: v1,v2,..., first:step:last with a step toward last, or linspace(first,last,n)"
                              " with n >= 2; at most 100000 values)";
  if (spec.rfind("linspace(", 0) == 0) {
    double a = 0, b = 0, n = 0;
    std::vector<std::string> parts;
    if (spec.back() == ')') {
      std::stringstream in(spec.substr(9, spec.size() - 10));
      for (std::string p; std::getline(in, p, ',');) parts.push_back(p);
    }
    if (parts.size() != 3 || !ParseDouble(parts[0], &a) || !ParseDouble(parts[1], &b) || !ParseDouble(parts[2], &n) ||
        n < 2 || n != std::floor(n) || n > kMaxValues)
      throw InputError("--vary " + flag_text + ": not a linspace" + allowed);
    for (int i = 0; i < n; ++i) values->push_back(RangeValue(i + 1 == n ? b : a + (b - a) * i / (n - 1)));
    return true;
  }
  if (std::count(spec.begin(), spec.end(), ':') != 2 || spec.find_first_of("[{,") != std::string::npos) return false;
  const std::size_t c1 = spec.find(':'), c2 = spec.find(':', c1 + 1);
  double a = 0, step = 0, b = 0;
  if (!ParseDouble(spec.substr(0, c1), &a) || !ParseDouble(spec.substr(c1 + 1, c2 - c1 - 1), &step) ||
      !ParseDouble(spec.substr(c2 + 1), &b))
    return false;  // not numbers: a value that happens to hold colons
  const double count = std::floor((b - a) / step + 1e-9) + 1;
  if (step == 0 || !(count >= 1) || count > kMaxValues)
    throw InputError("--vary " + flag_text + ": the range " + spec + " is empty or too long" + allowed);
  for (long i = 0; i < static_cast<long>(count); ++i) values->push_back(RangeValue(a + step * static_cast<double>(i)));
  return true;
}

bool IsSeed(const std::string& key) { return key == "seed"; }

// A uniform double in [0, 1) from the generator's top 53 bits: the same on
// every standard library (std::uniform_real_distribution is not).
double Unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::string Sanitised(std::string name) {  // folder names: letters, digits and = . _ -
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '=' || c == '.' || c == '_' || c == '-')) c = '_';
  return name;
}

}  // namespace

Vary ParseVary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--vary " + text + ": expected key=v1,v2,... (allowed: a scenario key and its values)");
  Vary v{text.substr(0, eq), {}};
  const std::string spec = text.substr(eq + 1);
  if (!ParseRange(text, spec, &v.values)) {
    // Two numbers with a colon look like a range missing its step.
    if (const auto colon = spec.find(':'); colon != std::string::npos && spec.find(':', colon + 1) == std::string::npos &&
                                           spec.find_first_of(",[{") == std::string::npos) {
      double a = 0, b = 0;
      if (ParseDouble(spec.substr(0, colon), &a) && ParseDouble(spec.substr(colon + 1), &b))
        throw InputError("--vary " + text + ": a range needs its step (allowed: first:step:last, e.g. " + v.key + "=" +
                         spec.substr(0, colon) + ":" + ShortestDecimal((b - a) / 10) + ":" + spec.substr(colon + 1) +
                         ", or linspace(first,last,n), or v1,v2,...)");
    }
    int depth = 0;
    std::string cur;
    for (char c : spec) {
      if (c == '[' || c == '{') ++depth;
      if (c == ']' || c == '}') --depth;
      if (c == ',' && depth == 0) {
        v.values.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    v.values.push_back(cur);
  }
  std::set<std::string> seen;
  for (const std::string& value : v.values) {
    if (value.empty()) throw InputError("--vary " + text + ": an empty value (allowed: v1,v2,...)");
    if (!seen.insert(value).second)
      throw InputError("--vary " + text + ": " + value + " twice (allowed: each value once)");
    if (IsSeed(v.key) && value.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--vary " + text + ": seed " + value + " (allowed: non-negative whole numbers)");
  }
  return v;
}

Bound ParseBound(const std::string& text) {
  const auto eq = text.find('='), colon = text.find(':', eq == std::string::npos ? 0 : eq);
  Bound b;
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos ||
      !ParseDouble(text.substr(eq + 1, colon - eq - 1), &b.low) || !ParseDouble(text.substr(colon + 1), &b.high) ||
      !(b.low < b.high))
    throw InputError("--bounds " + text + ": expected key=low:high with low < high (allowed: a scenario number key)");
  b.key = text.substr(0, eq);
  if (IsSeed(b.key)) throw InputError("--bounds " + text + ": seeds are not sampled (allowed: --vary seed=... or --trials)");
  return b;
}

std::vector<std::vector<std::string>> SampleDesign(const Design& d) {
  std::mt19937_64 g(d.seed);
  const std::size_t n = static_cast<std::size_t>(d.samples), dims = d.bounds.size();
  std::vector<std::vector<double>> unit(n, std::vector<double>(dims));
  for (std::size_t k = 0; k < dims; ++k) {
    std::vector<std::size_t> strata(n);
    for (std::size_t i = 0; i < n; ++i) strata[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(strata[i - 1], strata[g() % i]);  // Fisher-Yates
    for (std::size_t i = 0; i < n; ++i)
      unit[i][k] = d.kind == "lhs" ? (static_cast<double>(strata[i]) + Unit(g)) / static_cast<double>(n) : Unit(g);
  }
  std::vector<std::vector<std::string>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < dims; ++k)
      out[i].push_back(RangeValue(d.bounds[k].low + (d.bounds[k].high - d.bounds[k].low) * unit[i][k]));
  return out;
}

std::vector<std::string> SweepColumns(const SweepSpec& spec) {
  std::vector<std::string> columns;
  for (const Vary& v : spec.varies)
    if (!IsSeed(v.key)) columns.push_back(v.key);
  for (const Bound& b : spec.design.bounds) columns.push_back(b.key);
  return columns;
}

std::vector<SweepPoint> ExpandSweep(const SweepSpec& spec, std::uint64_t base_seed) {
  std::set<std::string> keys;
  const Vary* seeds = nullptr;
  for (const Vary& v : spec.varies) {
    if (!keys.insert(v.key).second) throw InputError("--vary " + v.key + ": varied twice (allowed: each key once)");
    if (IsSeed(v.key)) seeds = &v;
  }
  for (const Bound& b : spec.design.bounds)
    if (!keys.insert(b.key).second)
      throw InputError("--bounds " + b.key + ": already varied (allowed: each key in one --vary or --bounds)");
  if (seeds && spec.trials != 1)
    throw InputError("--trials " + std::to_string(spec.trials) +
                     " with --vary seed=...: the varied seeds are the trials (allowed: one of them)");
  if ((spec.design.samples > 0) != !spec.design.bounds.empty())
    throw InputError("--sample and --bounds: a random design needs both (allowed: --sample N --bounds key=low:high ...)");
  if (spec.design.kind != "lhs" && spec.design.kind != "uniform")
    throw InputError("--design " + spec.design.kind + " (allowed: lhs, uniform)");

  std::vector<SweepPoint> points{SweepPoint{}};
  for (const Vary& v : spec.varies) {
    if (IsSeed(v.key)) continue;
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (const std::string& value : v.values) {
        SweepPoint q = p;
        q.overrides.push_back({"--vary", v.key + "=" + value});
        q.values.push_back(value);
        q.dir_name += (q.dir_name.empty() ? "" : "__") + v.key + "=" + value;
        next.push_back(q);
      }
    points = next;
  }
  if (spec.design.samples > 0) {
    const std::vector<std::vector<std::string>> samples = SampleDesign(spec.design);
    // A sample's folder is named by its number in the design (its values are
    // in sweep.csv and its scenario.yaml): a name of every sampled value
    // would pass the file system's 255 characters for a dozen keys.
    const int width = static_cast<int>(std::to_string(samples.size() - 1).size());
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points)
      for (std::size_t i = 0; i < samples.size(); ++i) {
        SweepPoint q = p;
        for (std::size_t k = 0; k < samples[i].size(); ++k) {
          const std::string& key = spec.design.bounds[k].key;
          q.overrides.push_back({"--bounds", key + "=" + samples[i][k]});
          q.values.push_back(samples[i][k]);
        }
        std::string number = std::to_string(i);
        number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
        q.dir_name += (q.dir_name.empty() ? "" : "__") + std::string("sample=") + number;
        next.push_back(q);
      }
    points = next;
  }
  if (spec.derive)
    for (SweepPoint& p : points)
      for (Override& o : spec.derive(p)) p.overrides.push_back(std::move(o));
  std::vector<std::uint64_t> seed_list;
  if (seeds)
    for (const std::string& s : seeds->values) seed_list.push_back(std::stoull(s));
  else
    for (int t = 0; t < spec.trials; ++t) seed_list.push_back(base_seed + static_cast<std::uint64_t>(t));
  std::vector<SweepPoint> out;
  std::map<std::string, std::string> folders;  // folder name -> the point it names
  for (const SweepPoint& p : points)
    for (std::uint64_t seed : seed_list) {
      SweepPoint q = p;
      q.seed = seed;
      q.overrides.push_back({seeds ? "--vary" : "--trials", "seed=" + std::to_string(seed)});
      const std::string raw = q.dir_name + (q.dir_name.empty() ? "" : "__") + "seed=" + std::to_string(seed);
      q.dir_name = Sanitised(raw);
      if (q.dir_name.size() > 240)
        throw InputError("--vary: the folder name " + q.dir_name.substr(0, 60) + "... is " +
                         std::to_string(q.dir_name.size()) +
                         " characters long (allowed: up to 240; vary fewer keys at once, or sample them with --bounds)");
      // Values that differ only in characters a folder name cannot hold would share a folder.
      if (const auto [it, fresh] = folders.emplace(q.dir_name, raw); !fresh)
        throw InputError("--vary: " + it->second + " and " + raw + " would both be the folder " + q.dir_name +
                         " (allowed: values that differ in letters, digits or = . _ -)");
      out.push_back(q);
    }
  return out;
}

Shard ParseShard(const std::string& text) {
  Shard s;
  int used = 0;
  if (std::sscanf(text.c_str(), "%d/%d%n", &s.index, &s.count, &used) != 2 || used != static_cast<int>(text.size()) ||
      s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("--shard " + text + " (allowed: K/N with 0 <= K < N, e.g. 0/4 .. 3/4)");
  return s;
}

}  // namespace vfsim
