#!/usr/bin/python3
"""vfsim study analyze and power, against answers known beforehand.

1. A table of known numbers: four participants whose B - A differences are 1, 2, 3, 4.
   By hand: mean 2.5, sd sqrt(5/3) = 1.2910, t = 2.5 / (1.2910 / 2) = 3.8730 on 3 df,
   two-sided p = 0.0305 (a t table), d_z = 2.5 / 1.2910 = 1.9365; with two conditions the
   repeated-measures F is t^2 = 15.0.
2. A simulated study with a difference built in (the paper's translational task under soft
   and hard guidance: the soft lets the hand push the tool off the line) finds it; the same
   condition under two names, where nothing differs, is found different in about alpha of
   repeated studies (vfsim study power: 30 repeats of 4 people; at most 6 of 30 at alpha
   0.05, which a true rate of 0.05 exceeds with probability 0.0006).
Usage: study_test.py BUILD/vfsim SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

vfsim, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
work = tempfile.mkdtemp()
fails = 0


def check(what, ok, detail=""):
    global fails
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else ": " + str(detail)))
    fails += not ok


# 1. Known numbers, through the analysis alone.
d = os.path.join(work, "known")
os.makedirs(d)
with open(os.path.join(d, "trials.csv"), "w") as f:
    f.write("participant,condition,task,trial,block,position,practice,status,m\n")
    for i, base in enumerate([10.0, 11.0, 9.0, 12.0]):
        for c, v in (("A", base), ("B", base + i + 1)):
            f.write("P%d,%s,t,1,1,1,0,completed,%g\n" % (i, c, v))
        f.write("P%d,A,t,0,1,1,1,completed,99\n" % i)  # a practice trial: left out
r = subprocess.run(["/usr/bin/python3", os.path.join(src, "tools", "study_analyze.py"), d],
                   capture_output=True, text=True)
check("the analysis of a known table runs", r.returncode == 0, r.stderr)
a = json.load(open(os.path.join(d, "analysis.json")))
m = a["tasks"][0]["metrics"][0]
p = m["pairs"][0]
check("practice left out", a["analysed"] == 8 and a["left_out"]["practice"] == 4, a)
check("t = -3.8730 (A - B)", abs(p["t"] + 3.8730) < 1e-3, p)
check("p = 0.0305", abs(p["p"] - 0.0305) < 5e-4, p)
check("d_z = -1.9365", abs(p["d_z"] + 1.9365) < 1e-3, p)
check("F = t^2 = 15.0", abs(m["anova_rm"]["F"] - 15.0) < 1e-6, m["anova_rm"])
check("mean of A 10.5, its 95 % CI 10.5 -+ 3.182 * 1.291 / 2", abs(m["conditions"][0]["mean"] - 10.5) < 1e-12
      and abs(m["conditions"][0]["ci95"][1] - (10.5 + 3.1824 * 1.2910 / 2)) < 1e-3, m["conditions"][0])

# 2. Simulated: a difference built in, and none.
task = os.path.join(src, "scenarios", "paper", "translational.yaml")


def study(name, conditions, n=6):
    path = os.path.join(work, name + ".yaml")
    with open(path, "w") as f:
        f.write("kind: study\ntasks:\n  - {name: stroke, scenario: %s, variant: none}\nconditions:\n" % task)
        for c, s in conditions:
            f.write("  - {name: %s, set: {%s}}\n" % (c, s))
        f.write("trials: 1\nmetrics: [metrics.err_pos_mm.mean]\nparticipants: {simulated: %d}\n" % n)
    return path


built_in = study("built_in", [("soft", "control.c_V: 0.015"), ("hard", "control.c_V: 0")])
out = os.path.join(work, "built_in")
r = subprocess.run([vfsim, "study", "run", built_in, "-o", out, "-j", "2"], capture_output=True, text=True)
check("study run: exit 0", r.returncode == 0, r.stderr[-500:])
r = subprocess.run([vfsim, "study", "analyze", out], capture_output=True, text=True)
check("study analyze: exit 0", r.returncode == 0, r.stderr[-500:])
pair = json.load(open(os.path.join(out, "analysis.json")))["tasks"][0]["metrics"][0]["pairs"][0]
check("the built-in difference is found (Holm p < 0.05)", pair["different"] and pair["p_holm"] < 0.05, pair)
check("the plots are written", os.path.exists(os.path.join(out, "study_stroke_metrics.err_pos_mm.mean.png")))
rows = list(csv.DictReader(open(os.path.join(out, "trials.csv"))))
check("a tidy row per trial", len(rows) == 12 and {r["condition"] for r in rows} == {"soft", "hard"}, len(rows))

# The tidy table from Python: a DataFrame whose every number is its trial's summary.json's.
# (A build without the Python package, the sanitizer pass's, skips it: the Release pass has it.)
module = os.path.join(os.path.dirname(vfsim), "python")
if os.path.isdir(os.path.join(module, "vfsim")):
    sys.path.insert(0, module)
    import vfsim as vf  # noqa: E402

    frame = vf.read_study(out)
    plan = {t["participant"] + "/" + t["condition"] + "/" + str(t["trial"]): t["folder"]
            for t in json.load(open(os.path.join(out, "study.json")))["trials"]}
    agree = all(abs(row["metrics.err_pos_mm.mean"] - json.load(open(os.path.join(
        out, plan["%s/%s/%d" % (row["participant"], row["condition"], row["trial"])], "summary.json")))
        ["metrics"]["err_pos_mm"]["mean"]) < 1e-9 for _, row in frame.iterrows())
    check("vfsim.read_study: a DataFrame of every trial, each number its summary's", len(frame) == 12 and agree,
          len(frame))
else:
    print("skip vfsim.read_study: this build has no Python package (%s)" % module)

same = study("same", [("soft", "control.c_V: 0.015"), ("soft_again", "control.c_V: 0.015")], n=4)
out = os.path.join(work, "power")
r = subprocess.run([vfsim, "study", "power", same, "--participants", "4", "--repeats", "30", "-o", out, "-j", "2"],
                   capture_output=True, text=True)
check("study power: exit 0", r.returncode == 0, r.stderr[-500:])
power = list(csv.DictReader(open(os.path.join(out, "power.csv"))))
found = int(power[0]["found"])
check("nothing differs: found in at most 6 of 30 repeats (alpha 0.05)", int(power[0]["repeats"]) == 30 and found <= 6,
      power)
print("  (found in %d of 30)" % found)
check("the power output says it is a planning estimate",
      "planning estimate" in open(os.path.join(out, "power.md")).read())

print("%d failed" % fails)
sys.exit(fails > 0)
