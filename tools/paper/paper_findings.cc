// The paper's findings: each sentence, its measure and its band.
#include "tools/paper/paper_findings.h"

#include "controller/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <optional>

namespace vfsim {

namespace {

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {  // ties share their mean rank
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

using Value = std::optional<double>;

// What a finding needs of the simulation, and of the paper.
struct Inputs {
  const PaperSim& sim;
  const PaperValues& paper;
  const RowRuns* Row(const std::string& experiment, const std::string& law) const {
    const auto e = sim.rows.find(experiment);
    if (e == sim.rows.end()) return nullptr;
    const auto r = e->second.find(law);
    return r == e->second.end() || r->second.pos_mm.empty() ? nullptr : &r->second;
  }
  // sim: row a's mean error over row b's (pos or ori).
  Value Ratio(const std::string& experiment, const std::string& a, const std::string& b, bool pos) const {
    const RowRuns *ra = Row(experiment, a), *rb = Row(experiment, b);
    if (!ra || !rb) return std::nullopt;
    return pos ? ra->pos() / rb->pos() : ra->ori() / rb->ori();
  }
  // The paper's: table's row a over row b.
  std::string PaperRatio(const char* table, const char* a, const char* b, bool pos) const {
    const PaperCell &x = paper.Table(table).at(a), &y = paper.Table(table).at(b);
    return Fixed(pos ? x.pos_mm / y.pos_mm : x.ori_deg / y.ori_deg, 3);
  }
  // The mean over the seeds both rows ran of the correlation of their series.
  Value SeriesCorrelation(const std::string& experiment, const std::string& a, const std::string& b, bool pos) const {
    const RowRuns *ra = Row(experiment, a), *rb = Row(experiment, b);
    if (!ra || !rb) return std::nullopt;
    const auto& sa = pos ? ra->pos_series : ra->ori_series;
    const auto& sb = pos ? rb->pos_series : rb->ori_series;
    std::vector<double> r;
    for (std::size_t s = 0; s < std::min(sa.size(), sb.size()); ++s) r.push_back(Correlation(sa[s], sb[s]));
    if (r.empty()) return std::nullopt;
    return Mean(r);
  }
  // The mean over the seeds of the rank correlation of a row's series with time.
  Value Trend(const std::string& experiment, const std::string& law, bool pos) const {
    const RowRuns* r = Row(experiment, law);
    if (!r) return std::nullopt;
    std::vector<double> rho;
    for (const auto& s : pos ? r->pos_series : r->ori_series) rho.push_back(TrendCorrelation(s));
    if (rho.empty()) return std::nullopt;
    return Mean(rho);
  }
  const KdRun* Kd(double k) const {
    const auto it = sim.kd.find(k);
    return it == sim.kd.end() ? nullptr : &it->second;
  }
};

struct Definition {
  const char *id, *section, *quote, *measure;
  double lo, hi;
  std::function<std::string(const Inputs&)> paper;
  std::function<Value(const Inputs&)> value;
  const char* by_construction = "";  // why it holds whatever the simulation does; "" for evidence
};

constexpr double kInf = 1e300;

std::function<std::string(const Inputs&)> Words(const char* words) {
  return [words](const Inputs&) { return std::string(words); };
}

const std::vector<Definition>& Definitions() {
  static const std::vector<Definition> defs = {
      // Sec. 5.1, Fig. 5: manual compensation from 6 mm off the line, by k_d.
      {"kd.zero_keeps_the_error", "5.1, Fig. 5", "No error compensation occurred when k_d = 0.",
       "k_d = 0: the position error at the end over the one at the start", 0.9, 1.1, Words("no compensation"),
       [](const Inputs& in) -> Value {
         const KdRun* k = in.Kd(0);
         if (!k) return std::nullopt;
         return k->last_mm / k->first_mm;
       },
       "at k_d = 0, Eq. 15's D_e is P_U gamma and Eq. 16 is Eq. 6: no term acts on the error"},
      {"kd.faster_as_kd_grows", "5.1, Fig. 5",
       "Increasing the value of k_d yielded a faster compensation of the position error.",
       "steps up in k_d whose time to halve the position error (the seeds' median; never: infinite) does not "
       "fall",
       0, 0, Words("faster with every increase"),
       [](const Inputs& in) -> Value {
         if (in.sim.kd.size() < 2) return std::nullopt;
         int rises = 0;
         double last = kInf * 10;  // above any time, "never" included
         for (const auto& [k, run] : in.sim.kd) rises += run.halve_s >= last, last = run.halve_s;
         return rises;
       }},
      {"kd.position_reduced_with_kd", "5.1, Fig. 5",
       "the position error was reduced when incrementing the value of k_d",
       "steps up in k_d whose mean position error does not fall", 0, 0, Words("reduced with every increase"),
       [](const Inputs& in) -> Value {
         if (in.sim.kd.size() < 2) return std::nullopt;
         int rises = 0;
         double last = kInf;
         for (const auto& [k, run] : in.sim.kd) rises += run.mean_pos_mm >= last, last = run.mean_pos_mm;
         return rises;
       }},
      {"kd.orientation_deviated_considerably", "5.1, Fig. 5",
       "Notice that the end-effector orientation deviated considerably from the desired one despite the values of "
       "k_d.",
       "the smallest mean orientation error over k_d, over Table I's uncompensated one (a fitted cell): at least "
       "half of what no compensation leaves",
       0.5, kInf,
       [](const Inputs& in) {
         return Fixed(in.paper.table1.at("manual").ori_deg / in.paper.table1.at("none").ori_deg, 3) +
                " (Table I manual / none)";
       },
       [](const Inputs& in) -> Value {
         const RowRuns* none = in.Row("translational", "none");
         if (in.sim.kd.empty() || !none) return std::nullopt;
         double least = kInf;
         for (const auto& [k, run] : in.sim.kd) least = std::min(least, run.mean_ori_deg);
         return least / none->ori();
       }},
      {"kd.orientation_not_influenced", "5.1, Fig. 5",
       "the orientation components were not influenced by k_d during translational movements",
       "the largest over the smallest mean orientation error over k_d", 1, 1.5, Words("not influenced"),
       [](const Inputs& in) -> Value {
         if (in.sim.kd.size() < 2) return std::nullopt;
         double lo = kInf, hi = 0;
         for (const auto& [k, run] : in.sim.kd) lo = std::min(lo, run.mean_ori_deg), hi = std::max(hi, run.mean_ori_deg);
         return hi / lo;
       }},
      {"kd.notable_up_to_0.9", "5.1, Fig. 5", "A notable enhancement in performance occurred for values up to k_d = 0.9",
       "what k_d = 0.9 removes of the mean position error beyond k_d = 0.7, as a share of k_d = 0's", 0.1, kInf,
       Words("notable enhancement up to 0.9"),
       [](const Inputs& in) -> Value {
         const KdRun *a = in.Kd(0.7), *b = in.Kd(0.9), *z = in.Kd(0);
         if (!a || !b || !z) return std::nullopt;
         return (a->mean_pos_mm - b->mean_pos_mm) / z->mean_pos_mm;
       }},
      {"kd.little_gain_past_0.9", "5.1, Fig. 5", "while higher values produced no significant improvement",
       "what k_d = 0.99 removes of the final position error beyond k_d = 0.9, as a share of the start's", 0, 0.05,
       Words("no significant improvement"),
       [](const Inputs& in) -> Value {
         const KdRun *a = in.Kd(0.9), *b = in.Kd(0.99), *z = in.Kd(0);
         if (!a || !b || !z) return std::nullopt;
         return (a->last_mm - b->last_mm) / z->first_mm;
       }},

      // Sec. 5.2.1, Figs. 6-8, Table I: the translational fixture.
      {"translational.manual_pos_far_below_none", "5.2.1, Table I",
       "Table I shows the mean position and orientation error for the three cases (manual: 0.1006 mm, none: 6.4582 mm)",
       "manual's mean position error over none's", 0, 0.1,
       [](const Inputs& in) { return in.PaperRatio("table1", "manual", "none", true); },
       [](const Inputs& in) { return in.Ratio("translational", "manual", "none", true); }},
      {"translational.autonomous_pos_far_below_none", "5.2.1, Table I",
       "Table I shows the mean position and orientation error for the three cases (autonomous: 0.1012 mm, none: "
       "6.4582 mm)",
       "autonomous's mean position error over none's", 0, 0.1,
       [](const Inputs& in) { return in.PaperRatio("table1", "autonomous", "none", true); },
       [](const Inputs& in) { return in.Ratio("translational", "autonomous", "none", true); }},
      {"translational.manual_autonomous_position_same_order", "5.2.1, Fig. 6",
       "Both the manual and autonomous controllers exhibited a similar behavior relating to the position; i.e., both "
       "had a position error of the same order.",
       "manual's mean position error over autonomous's", 1.0 / 3, 3,
       [](const Inputs& in) { return in.PaperRatio("table1", "manual", "autonomous", true); },
       [](const Inputs& in) { return in.Ratio("translational", "manual", "autonomous", true); }},
      {"translational.orientation_great_difference", "5.2.1, Fig. 7",
       "However, it is in the orientation error where a great difference arose.",
       "manual's mean orientation error less autonomous's, over none's (a fitted cell): at least half of what no "
       "compensation leaves",
       0.5, kInf,
       [](const Inputs& in) {
         const std::map<std::string, PaperCell>& t = in.paper.table1;
         return Fixed((t.at("manual").ori_deg - t.at("autonomous").ori_deg) / t.at("none").ori_deg, 3);
       },
       [](const Inputs& in) -> Value {
         const RowRuns *m = in.Row("translational", "manual"), *a = in.Row("translational", "autonomous"),
                       *n = in.Row("translational", "none");
         if (!m || !a || !n) return std::nullopt;
         return (m->ori() - a->ori()) / n->ori();
       }},
      {"translational.manual_ori_about_none", "5.2.1, Fig. 7, Table I",
       "While the orientation error behavior of the manual compensation looked very similar to the case in which no "
       "compensation at all occurred",
       "manual's mean orientation error over none's", 0.5, 2,
       [](const Inputs& in) { return in.PaperRatio("table1", "manual", "none", false); },
       [](const Inputs& in) { return in.Ratio("translational", "manual", "none", false); }},
      {"translational.manual_ori_follows_none", "5.2.1, Fig. 7",
       "While the orientation error behavior of the manual compensation looked very similar to the case in which no "
       "compensation at all occurred",
       "the correlation of manual's and none's orientation error over time (same seed)", 0.5, 1,
       Words("looked very similar"),
       [](const Inputs& in) { return in.SeriesCorrelation("translational", "manual", "none", false); }},
      {"translational.autonomous_ori_several_fold", "5.2.1, Fig. 7, Table I",
       "the error was strongly reduced when applying autonomous error compensation",
       "autonomous's mean orientation error over none's", 0, 0.5,
       [](const Inputs& in) { return in.PaperRatio("table1", "autonomous", "none", false); },
       [](const Inputs& in) { return in.Ratio("translational", "autonomous", "none", false); }},

      // Sec. 5.2.2, Figs. 10-11, Table II: the pivot.
      {"pivot.decoupled_as_in_translation", "5.2.2, Table II",
       "the decoupling of position and orientation during manual compensation occurred in a similar way as in the "
       "translational case",
       "in each experiment, manual over none of the other kind of error, divided by manual over none of the "
       "motion's own kind (translation: orientation over position; pivot: position over orientation); the smaller "
       "of the two: decoupled in both, at least tenfold",
       10, kInf,
       [](const Inputs& in) {
         const std::map<std::string, PaperCell>&t1 = in.paper.table1, &t2 = in.paper.table2;
         const double trans = (t1.at("manual").ori_deg / t1.at("none").ori_deg) /
                              (t1.at("manual").pos_mm / t1.at("none").pos_mm);
         const double pivot = (t2.at("manual").pos_mm / t2.at("none").pos_mm) /
                              (t2.at("manual").ori_deg / t2.at("none").ori_deg);
         return Fixed(std::min(trans, pivot), 3) + " (translation " + Fixed(trans, 1) + ", pivot " + Fixed(pivot, 1) +
                ")";
       },
       [](const Inputs& in) -> Value {
         const Value to = in.Ratio("translational", "manual", "none", false),
                     tp = in.Ratio("translational", "manual", "none", true),
                     po = in.Ratio("pivot", "manual", "none", false), pp = in.Ratio("pivot", "manual", "none", true);
         if (!to || !tp || !po || !pp) return std::nullopt;
         return std::min(*to / *tp, *pp / *po);
       }},
      {"pivot.none_manual_strong_deviations", "5.2.2, Fig. 10",
       "in the cases of no compensation and manual compensation the position of the TCP presented strong deviations "
       "from the reference pivot point",
       "the smaller of none's and manual's mean position error (mm): strong, at least ten times the 0.1 mm the "
       "paper's compensated rows reach in Table I",
       1, kInf,
       [](const Inputs& in) {
         const std::map<std::string, PaperCell>& t = in.paper.table2;
         return Fixed(std::min(t.at("none").pos_mm, t.at("manual").pos_mm), 3);
       },
       [](const Inputs& in) -> Value {
         const RowRuns *n = in.Row("pivot", "none"), *m = in.Row("pivot", "manual");
         if (!n || !m) return std::nullopt;
         return std::min(n->pos(), m->pos());
       }},
      {"pivot.none_manual_same_pattern", "5.2.2, Fig. 10", "both of them having the same patron",
       "the correlation of none's and manual's position error over time (same seed)", 0.5, 1,
       Words("the same pattern"),
       [](const Inputs& in) { return in.SeriesCorrelation("pivot", "none", "manual", true); }},
      {"pivot.manual_pos_about_none", "5.2.2, Fig. 10, Table II",
       "in the cases of no compensation and manual compensation the position of the TCP presented strong deviations "
       "from the reference pivot point, both of them having the same patron",
       "manual's mean position error over none's", 0.5, 2,
       [](const Inputs& in) { return in.PaperRatio("table2", "manual", "none", true); },
       [](const Inputs& in) { return in.Ratio("pivot", "manual", "none", true); }},
      {"pivot.autonomous_pos_several_fold", "5.2.2, Fig. 10, Table II",
       "Autonomous compensation, on the contrary, reduced the position error.",
       "autonomous's mean position error over none's", 0, 0.5,
       [](const Inputs& in) { return in.PaperRatio("table2", "autonomous", "none", true); },
       [](const Inputs& in) { return in.Ratio("pivot", "autonomous", "none", true); }},
      {"pivot.manual_ori_far_below_none", "5.2.2, Fig. 11, Table II",
       "The orientation error was reduced in a similar manner in both manual and autonomous compensation",
       "manual's mean orientation error over none's", 0, 0.1,
       [](const Inputs& in) { return in.PaperRatio("table2", "manual", "none", false); },
       [](const Inputs& in) { return in.Ratio("pivot", "manual", "none", false); }},
      {"pivot.autonomous_ori_far_below_none", "5.2.2, Fig. 11, Table II",
       "The orientation error was reduced in a similar manner in both manual and autonomous compensation",
       "autonomous's mean orientation error over none's", 0, 0.1,
       [](const Inputs& in) { return in.PaperRatio("table2", "autonomous", "none", false); },
       [](const Inputs& in) { return in.Ratio("pivot", "autonomous", "none", false); }},
      {"pivot.manual_autonomous_ori_similar", "5.2.2, Fig. 11, Table II",
       "The orientation error was reduced in a similar manner in both manual and autonomous compensation",
       "manual's mean orientation error over autonomous's", 1.0 / 3, 3,
       [](const Inputs& in) { return in.PaperRatio("table2", "manual", "autonomous", false); },
       [](const Inputs& in) { return in.Ratio("pivot", "manual", "autonomous", false); }},
      {"pivot.none_ori_increases", "5.2.2, Fig. 11",
       "while the error continuously increased when no compensation was executed",
       "the rank correlation of none's orientation error with time", 0.8, 1, Words("continuously increased"),
       [](const Inputs& in) { return in.Trend("pivot", "none", false); }},

      // Sec. 5 and 6: soft guidance, and the far target.
      {"sec5.soft_guidance_allows_deviation", "5",
       "Any soft guidance level, 0 < c_V < 1, would allow deviations along the non-preferred subspace.",
       "Table I's uncompensated mean position error under soft guidance (the none row's c_V) over hard (c_V = 0)", 2,
       kInf, Words("soft guidance allows deviations"),
       [](const Inputs& in) { return in.Ratio("translational", "none", "none_hard", true); },
       "Eq. 6 passes c_U c_V P_V gamma, so any force off the line moves the tool off it when c_V > 0"},
      {"sec6.far_target_autonomous_moves", "6",
       "the robot would automatically begin to compensate for the error, producing an unexpected and even more "
       "undesirable movement",
       "a target 100 mm away under autonomous compensation, nobody pushing: the farthest the TCP travelled (mm) in "
       "20 s",
       50, kInf, Words("the robot begins to move"),
       [](const Inputs& in) -> Value {
         const auto it = in.sim.far_travel_mm.find("autonomous");
         if (it == in.sim.far_travel_mm.end()) return std::nullopt;
         return it->second;
       },
       "Eq. 18's k_V e_V does not depend on the force"},
      {"sec6.far_target_manual_waits", "6",
       "This is not the case if manual compensation is active, where the controller redefines the VF and the robot "
       "waits until the user compensates the error himself/herself.",
       "the same target under manual compensation: the farthest the TCP travelled (mm)", 0, 0.1,
       Words("the robot waits"),
       [](const Inputs& in) -> Value {
         const auto it = in.sim.far_travel_mm.find("manual");
         if (it == in.sim.far_travel_mm.end()) return std::nullopt;
         return it->second;
       },
       "with nobody pushing gamma = 0, and Eq. 16 is then zero"},
      {"sec6.combined_manual_above_threshold", "6",
       "by establishing an error threshold above which the manual compensator becomes active",
       "the same target under the threshold combination: the farthest the TCP travelled (mm)", 0, 0.1,
       Words("manual above the threshold: the robot waits"),
       [](const Inputs& in) -> Value {
         const auto it = in.sim.far_travel_mm.find("combined");
         if (it == in.sim.far_travel_mm.end()) return std::nullopt;
         return it->second;
       },
       "the combination starts in manual compensation, and 100 mm is above its threshold"},
      {"sec6.combined_autonomous_below_threshold", "6",
       "Once the preferred subspace is reached, i.e., the error is below the threshold value, autonomous compensation "
       "becomes active.",
       "from Sec. 5.1's start, 6 mm above the target (above the threshold), under the threshold combination with "
       "the hand stroking: the latest time over the seeds at which manual compensation has brought the error "
       "below the threshold and autonomous compensation takes over, as a share of that seed's strokes (infinite "
       "if a seed never hands over; within the strokes: at most 1)",
       0, 1, Words("autonomous once below the threshold"),
       [](const Inputs& in) -> Value {
         if (in.sim.handover.empty()) return std::nullopt;
         double latest = 0;
         for (const HandOver& h : in.sim.handover)
           latest = std::max(latest, h.t_s < 0 || h.strokes_s <= 0 ? kInf : h.t_s / h.strokes_s);
         return latest;
       }},
      {"sec6.autonomous_compensates_the_other_kind", "6",
       "while doing movements of one type, possible deviation error of the other type is automatically compensated",
       "in the pivot (a rotation), what autonomous compensation removes of manual's mean position error (mm): "
       "at least 1 mm, ten times Table I's compensated level",
       1, kInf,
       [](const Inputs& in) {
         const std::map<std::string, PaperCell>& t = in.paper.table2;
         return Fixed(t.at("manual").pos_mm - t.at("autonomous").pos_mm, 3);
       },
       [](const Inputs& in) -> Value {
         const RowRuns *m = in.Row("pivot", "manual"), *a = in.Row("pivot", "autonomous");
         if (!m || !a) return std::nullopt;
         return m->pos() - a->pos();
       }},
      {"sec6.compensation_while_force", "6",
       "The experiments presented above demonstrate that the compensation takes place as long as an input force "
       "induced by the user is applied.",
       "manual compensation from Sec. 5.1's start at k_d = 0.3, one stroke out and back, then the hand lets go for "
       "12 s: what the position error falls after the release, over what it fell while the hand pushed (below 0: "
       "it rose, the arm settling as the hand's weight left)",
       -kInf, 0.05, Words("no force, no compensation"),
       [](const Inputs& in) -> Value {
         if (in.sim.release.empty()) return std::nullopt;
         std::vector<double> after, during;
         for (const Release& r : in.sim.release)
           after.push_back(r.at_release_mm - r.end_mm), during.push_back(r.start_mm - r.at_release_mm);
         return Mean(after) / Mean(during);
       },
       "with the hand gone gamma = 0, and Eq. 16 is then zero; what moves is the arm and the sensor"},
  };
  return defs;
}

}  // namespace

double RowRuns::pos() const { return Mean(pos_mm); }
double RowRuns::ori() const { return Mean(ori_deg); }

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n), mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

double TrendCorrelation(const std::vector<double>& a) {
  std::vector<double> t(a.size());
  std::iota(t.begin(), t.end(), 0.0);
  return Correlation(Ranks(a), t);
}

double RankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  return Correlation(Ranks(a), Ranks(b));
}

std::vector<std::string> PaperFindingIds() {
  std::vector<std::string> ids;
  for (const Definition& d : Definitions()) ids.push_back(d.id);
  return ids;
}

std::vector<Finding> PaperFindings(const PaperSim& sim, const PaperValues& paper) {
  const Inputs in{sim, paper};
  std::vector<Finding> out;
  for (const Definition& d : Definitions()) {
    const Value v = d.value(in);
    if (!v) continue;
    out.push_back(
        {d.id, d.section, d.quote, d.measure, *v, d.lo, d.hi, d.paper(in), *v >= d.lo && *v <= d.hi, d.by_construction});
  }
  return out;
}

}  // namespace vfsim
