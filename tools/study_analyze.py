#!/usr/bin/python3
"""The analysis of a vfsim study folder (vfsim study analyze DIR runs this).

Reads DIR/trials.csv (one row per trial: participant, condition, task, trial, block,
position, practice, status, then each metric). Practice trials and trials that did not
complete are left out. The statistics are statsmodels' and scipy's, not hand-written:

- per task, metric and condition: the mean over participants of each participant's mean,
  and a 95 % t interval;
- the comparison of the conditions, each participant measured under every one of them:
  a repeated-measures ANOVA (statsmodels AnovaRM) on the participants' means, and a
  linear mixed model (statsmodels MixedLM: the metric on the condition, the participant
  a random intercept) on every trial;
- each pair of conditions: a paired t-test (scipy) on the participants' means, the p
  values corrected for the number of pairs by Holm's method (statsmodels
  multipletests), Cohen's d_z as the effect size;
- what the tests assume, checked: the paired differences' normality (Shapiro-Wilk),
  and, with three or more conditions, sphericity, which AnovaRM does not test
  (the paired tests do not need it);
- order and learning: the metric by block (the condition's place in each participant's
  order), and the mixed model's slope over blocks.

Writes DIR/analysis.json and DIR/analysis.md. Usage: study_analyze.py DIR [--alpha A]
"""
import argparse
import itertools
import json
import math
import os
import sys
import warnings

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.anova import AnovaRM
from statsmodels.stats.multitest import multipletests
import statsmodels.formula.api as smf


def ci95(values):
    v = np.asarray(values, dtype=float)
    n = len(v)
    m = float(np.mean(v))
    if n < 2:
        return m, float("nan"), float("nan")
    half = float(stats.t.ppf(0.975, n - 1) * np.std(v, ddof=1) / math.sqrt(n))
    return m, m - half, m + half


def finite(x):
    return None if x is None or not np.isfinite(x) else float(x)


def analyse(frame, metric, alpha):
    """One task's one metric: the conditions compared."""
    d = frame[["participant", "condition", "block", metric]].dropna()
    out = {"metric": metric, "n_trials": int(len(d))}
    means = d.groupby(["participant", "condition"], as_index=False)[metric].mean()
    conditions = list(dict.fromkeys(frame["condition"]))
    # Participants measured under every condition: the design the tests assume.
    complete = means.groupby("participant")["condition"].nunique() == len(conditions)
    kept = complete[complete].index
    means = means[means["participant"].isin(kept)]
    out["participants"] = int(len(kept))
    out["conditions"] = []
    for c in conditions:
        m, lo, hi = ci95(means.loc[means["condition"] == c, metric]) if len(kept) else (float("nan"),) * 3
        out["conditions"].append({"condition": c, "mean": finite(m), "ci95": [finite(lo), finite(hi)]})
    if len(kept) < 3 or len(conditions) < 2:
        out["note"] = "fewer than 3 participants measured under every condition, or one condition: no test"
        return out
    wide = means.pivot(index="participant", columns="condition", values=metric)[conditions]
    # Repeated-measures ANOVA on the participants' means.
    try:
        rm = AnovaRM(means, depvar=metric, subject="participant", within=["condition"]).fit()
        row = rm.anova_table.iloc[0]
        out["anova_rm"] = {"F": finite(row["F Value"]), "df": [finite(row["Num DF"]), finite(row["Den DF"])],
                           "p": finite(row["Pr > F"])}
    except Exception as e:  # a metric without variation, for one
        out["anova_rm"] = {"error": str(e).splitlines()[0]}
    # A linear mixed model on every trial: the participant a random intercept.
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            dd = d[d["participant"].isin(kept)].rename(columns={metric: "y"})
            full = smf.mixedlm("y ~ C(condition, levels=%r)" % conditions, dd, groups=dd["participant"]).fit(reml=False)
            null = smf.mixedlm("y ~ 1", dd, groups=dd["participant"]).fit(reml=False)
            slope = smf.mixedlm("y ~ block", dd, groups=dd["participant"]).fit(reml=False)
        lr = 2 * (full.llf - null.llf)
        df = len(conditions) - 1
        out["mixed_lm"] = {"lr": finite(lr), "df": df, "p": finite(stats.chi2.sf(lr, df)),
                           "participant_sd": finite(math.sqrt(max(float(full.cov_re.iloc[0, 0]), 0.0))),
                           "residual_sd": finite(math.sqrt(full.scale)), "converged": bool(full.converged),
                           "warnings": sorted({str(w.message).splitlines()[0] for w in caught})}
        out["order"] = {"slope_per_block": finite(slope.params["block"]), "p": finite(slope.pvalues["block"]),
                        "by_block": [{"block": int(b), "mean": finite(g["y"].mean())}
                                     for b, g in dd.groupby("block")]}
    except Exception as e:
        out["mixed_lm"] = {"error": str(e).splitlines()[0]}
    # Pairs: paired t-tests, Holm-corrected; d_z; the differences' normality.
    pairs = []
    for a, b in itertools.combinations(conditions, 2):
        diff = (wide[a] - wide[b]).to_numpy(dtype=float)
        sd = float(np.std(diff, ddof=1))
        t = stats.ttest_rel(wide[a], wide[b])
        m, lo, hi = ci95(diff)
        sw = stats.shapiro(diff) if len(diff) >= 3 and sd > 0 else None
        pairs.append({"a": a, "b": b, "mean_difference": finite(m), "ci95": [finite(lo), finite(hi)],
                      "t": finite(t.statistic), "p": finite(t.pvalue),
                      "d_z": finite(m / sd) if sd > 0 else None,
                      "shapiro_p": finite(sw.pvalue) if sw else None})
    ps = [p["p"] if p["p"] is not None else 1.0 for p in pairs]
    reject, holm, _, _ = multipletests(ps, alpha=alpha, method="holm")
    for p, h, r in zip(pairs, holm, reject):
        p["p_holm"] = finite(h)
        p["different"] = bool(r)
        p["normal_differences"] = p["shapiro_p"] is None or p["shapiro_p"] > 0.05
    out["pairs"] = pairs
    out["sphericity"] = ("holds: two conditions" if len(conditions) == 2 else
                         "not tested (AnovaRM does not; with three or more conditions read the paired tests)")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--alpha", type=float, default=0.05)
    args = ap.parse_args()
    path = os.path.join(args.dir, "trials.csv")
    trials = pd.read_csv(path)
    metrics = [c for c in trials.columns if c not in
               ("participant", "condition", "task", "trial", "block", "position", "practice", "status")]
    used = trials[(trials["practice"] == 0) & (trials["status"] == "completed")]
    result = {"alpha": args.alpha, "trials": int(len(trials)), "analysed": int(len(used)),
              "left_out": {"practice": int((trials["practice"] != 0).sum()),
                           "not_completed": int(((trials["practice"] == 0) & (trials["status"] != "completed")).sum())},
              "tasks": []}
    for task, frame in used.groupby("task", sort=False):
        result["tasks"].append({"task": task, "metrics": [analyse(frame, m, args.alpha) for m in metrics]})
    with open(os.path.join(args.dir, "analysis.json"), "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    lines = ["# Study analysis", "",
             "%d trials, %d analysed (%d practice and %d that did not complete left out); alpha = %g." %
             (result["trials"], result["analysed"], result["left_out"]["practice"],
              result["left_out"]["not_completed"], args.alpha), "",
             "Means are over participants of each one's mean, with 95 % t intervals. The conditions are compared "
             "by a repeated-measures ANOVA on those means and a linear mixed model on every trial (the participant "
             "a random intercept; a likelihood-ratio test); each pair by a paired t-test, Holm-corrected, with "
             "Cohen's d_z. The paired tests assume normal differences (Shapiro-Wilk below).", ""]
    for t in result["tasks"]:
        for m in t["metrics"]:
            lines.append("## %s: %s (%d participants)" % (t["task"], m["metric"], m["participants"]))
            lines.append("")
            lines.append("| condition | mean | 95 % CI |")
            lines.append("|---|---|---|")
            for c in m["conditions"]:
                lines.append("| %s | %s | %s |" % (c["condition"], fmt(c["mean"]),
                                                    "%s .. %s" % (fmt(c["ci95"][0]), fmt(c["ci95"][1]))))
            lines.append("")
            if "note" in m:
                lines += [m["note"], ""]
                continue
            a = m.get("anova_rm", {})
            if "F" in a:
                lines.append("Repeated-measures ANOVA: F(%s, %s) = %s, p = %s." %
                             (fmt(a["df"][0]), fmt(a["df"][1]), fmt(a["F"]), fmt(a["p"])))
            lm = m.get("mixed_lm", {})
            if "lr" in lm:
                lines.append("Mixed model: LR = %s on %d df, p = %s (participant sd %s, residual sd %s%s)%s" %
                             (fmt(lm["lr"]), lm["df"], fmt(lm["p"]), fmt(lm["participant_sd"]),
                              fmt(lm["residual_sd"]), "" if lm["converged"] else "; NOT CONVERGED",
                              (". statsmodels warned: " + "; ".join(w.rstrip(".") for w in lm["warnings"]) +
                               " (in this model or its null and order models): its p is then less sure; the "
                               "ANOVA and the paired tests do not rest on it.")
                              if lm["warnings"] else "."))
            o = m.get("order")
            if o:
                lines.append("Order: %s per block, p = %s; by block %s." %
                             (fmt(o["slope_per_block"]), fmt(o["p"]),
                              ", ".join("%d: %s" % (b["block"], fmt(b["mean"])) for b in o["by_block"])))
            lines.append("Sphericity: %s." % m["sphericity"])
            lines.append("")
            lines.append("| pair | difference | 95 % CI | t | p | p (Holm) | d_z | differences normal (Shapiro p) |")
            lines.append("|---|---|---|---|---|---|---|---|")
            for p in m["pairs"]:
                lines.append("| %s − %s | %s | %s .. %s | %s | %s | %s%s | %s | %s (%s) |" %
                             (p["a"], p["b"], fmt(p["mean_difference"]), fmt(p["ci95"][0]), fmt(p["ci95"][1]),
                              fmt(p["t"]), fmt(p["p"]), fmt(p["p_holm"]), " **different**" if p["different"] else "",
                              fmt(p["d_z"]), "yes" if p["normal_differences"] else "NO", fmt(p["shapiro_p"])))
            lines.append("")
    with open(os.path.join(args.dir, "analysis.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


def fmt(x):
    if x is None:
        return "—"
    if isinstance(x, (int,)) or (isinstance(x, float) and x == int(x) and abs(x) < 1e6):
        return "%g" % x
    return "%.4g" % x


if __name__ == "__main__":
    sys.exit(main())
