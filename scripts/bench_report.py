#!/usr/bin/env python3
"""Tables and plots of make bench (scripts/bench.sh).

  bench_report.py edge-length MESH.obj PERCENT
      PERCENT of MESH's bounding-box diagonal in parametric units: the
      diagonal times sqrt(UV area / surface area) (the QGP target edge length
      of the paper's Section 7.1, which gives it in % of the diagonal).
  bench_report.py tables OUT PAPER.tsv
      reads OUT/runs.tsv, OUT/table1.list, OUT/runs/*/*/ (stages.tsv,
      metrics.json, the --stats logs), OUT/solvers/scale.tsv, OUT/scaling.tsv
      and writes table1.md/.csv, table2.md/.csv, sweep.csv, figure8.png,
      solvers.md, scaling.md/.csv, scaling.png (gnuplot).
Every number comes from those files; the paper's from PAPER.tsv.
"""
import csv
import json
import math
import os
import statistics
import subprocess
import sys


def edge_length(mesh, percent):
    v, vt, area3, areauv = [], [], 0.0, 0.0
    with open(mesh) as f:
        for line in f:
            if line.startswith("v "):
                v.append(tuple(map(float, line.split()[1:4])))
            elif line.startswith("vt "):
                vt.append(tuple(map(float, line.split()[1:3])))
            elif line.startswith("f "):
                c = [w.split("/") for w in line.split()[1:4]]
                p = [v[int(x[0]) - 1] for x in c]
                t = [vt[int(x[1]) - 1] for x in c]
                e1 = [p[1][i] - p[0][i] for i in range(3)]
                e2 = [p[2][i] - p[0][i] for i in range(3)]
                cr = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
                area3 += 0.5 * math.sqrt(sum(x * x for x in cr))
                areauv += 0.5 * abs((t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]))
    if not v or area3 <= 0 or areauv <= 0:
        sys.exit("bench_report: %s: no faces with area" % mesh)
    lo = [min(p[i] for p in v) for i in range(3)]
    hi = [max(p[i] for p in v) for i in range(3)]
    diag = math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3)))
    print(repr(percent / 100.0 * diag * math.sqrt(areauv / area3)))


def read_tsv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines, delimiter="\t"))


def stats_of(path, tool):
    out = {}
    if os.path.exists(path):
        with open(path, errors="replace") as f:
            for line in f:
                w = line.split()
                if len(w) >= 4 and w[0] == tool + ":" and w[1] == "stats:":
                    out[w[2]] = w[3]
    return out


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def read_first(path):
    try:
        with open(path) as f:
            return f.read().strip()
    except OSError:
        return ""


class Run:
    """One pipeline run folder."""

    def __init__(self, out, model, method, param, rel, rc):
        self.model, self.method, self.param, self.rc = model, method, param, int(rc)
        d = os.path.join(out, rel)
        self.dir = d
        self.stages = {s["stage"]: s for s in read_tsv_noheader(os.path.join(d, "stages.tsv"))}
        self.metrics = {}
        mj = os.path.join(d, "metrics.json")
        if os.path.exists(mj):
            try:
                with open(mj) as f:
                    self.metrics = json.load(f)
            except ValueError:
                pass
        self.q = stats_of(os.path.join(d, "quantize.err"), "tmq-quantize")
        self.e = stats_of(os.path.join(d, "embed.err"), "tmq-embed")
        self.t_mcg = num(read_first(os.path.join(d, "trace.inside"))) or num(self.metrics.get("t_mcg_ms"))
        self.t_ilp = num(read_first(os.path.join(d, "quantize.inside"))) or num(self.metrics.get("t_ilp_ms"))
        walls = read_first(os.path.join(d, "trace.wall")).split()
        self.trace_runs = len(walls)
        self.edge_length = num(read_first(os.path.join(d, "edge_length")))
        self.failed_stage, self.message = None, ""
        for name, s in self.stages.items():
            if s["rc"] != "0" and self.failed_stage is None:
                self.failed_stage, self.message = name, s["message"]
        if self.failed_stage is None and self.metrics and not self.metrics.get("all_pass", True):
            bad = [c["name"] for c in self.metrics.get("checks", []) if c.get("status") == "fail"]
            self.message = "checks failed: " + ", ".join(bad)

    def get(self, key):
        return self.metrics.get(key)

    def peak_mb(self):
        p = [num(s["peak_mb"]) for s in self.stages.values() if num(s["peak_mb"]) is not None]
        return max(p) if p else None

    def wall(self, stage):
        s = self.stages.get(stage)
        return num(s["wall_s"]) if s else None

    def ok(self):
        return self.rc == 0 and bool(self.metrics)


def read_tsv_noheader(path):
    out = []
    if os.path.exists(path):
        with open(path, errors="replace") as f:
            for line in f:
                w = line.rstrip("\n").split("\t")
                if len(w) >= 4:
                    out.append({"stage": w[0], "rc": w[1], "wall_s": w[2], "peak_mb": w[3],
                                "message": w[4] if len(w) > 4 else ""})
    return out


def fmt(x, kind):
    if x is None or x == "" or x == "-":
        return "-"
    x = float(x)
    if kind == "int":
        return "%d" % round(x)
    if kind == "deg":
        return "%.1f°" % x
    if kind == "msj":
        return "%.3f" % x
    if kind == "ms":
        return ("%.1f ms" if x < 10 else "%.0f ms") % x
    if kind == "s":
        return "%.2f s" % x
    if kind == "mb":
        return "%.0f MB" % x
    return str(x)


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
    return "\n".join(out) + "\n"


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def gnuplot(out, script, name):
    path = os.path.join(out, name + ".gp")
    with open(path, "w") as f:
        f.write(script)
    try:
        r = subprocess.run(["gnuplot", name + ".gp"], cwd=out, capture_output=True, text=True)
    except FileNotFoundError:
        print("bench_report: gnuplot not found (Debian gnuplot-nox): no %s.png" % name, file=sys.stderr)
        return False
    if r.returncode != 0:
        print("bench_report: gnuplot failed on %s.gp: %s" % (name, r.stderr[-400:]), file=sys.stderr)
        return False
    return True


PAPER_NAME = {"rocker-arm": "rocker-arm", "rocker-arm2500": "rocker-arm", "block": "block", "duck": "duck",
              "cones44": "brain"}

T1_HEADER = ["Model", "by", "#Faces", "#Cones", "α", "#Traces", "#Arcs", "#Vars", "#P", "d_mean", "d_max",
             "MSJ_avg", "t_MCG", "t_ILP", "t_embed", "rounds", "peak", "rc", "note"]
T1_CSV = ["model", "by", "faces", "cones", "alpha", "traces", "arcs", "variables", "patches", "d_mean", "d_max",
          "msj_avg", "t_mcg_ms", "t_ilp_ms", "t_embed_s", "rounds", "peak_mb", "rc", "note"]


def t1_values(r):
    g = r.get
    faces = g("faces")
    return [r.model, "tmq", faces, g("cones"), r.param, g("traces") or r.q.get("traces"),
            g("arcs") or r.q.get("arcs"), g("variables") or r.q.get("variables"), g("patches"), g("d_mean"),
            g("d_max"), g("msj_avg"), r.t_mcg, r.t_ilp, r.wall("embed"), r.q.get("separation_rounds"), r.peak_mb(),
            r.rc, note_of(r)]


def note_of(r):
    s = ""
    if r.failed_stage:
        s = "%s exit %s: %s" % (r.failed_stage, r.stages[r.failed_stage]["rc"], r.message)
    elif r.message:
        s = r.message
    if r.failed_stage == "embed" and r.stages["embed"]["rc"] == "8":
        s += " (the layout without quad mesh: --keep-layout)"
    s = s.replace("tmq-", "").strip()
    return s[:220] + ("…" if len(s) > 220 else "")


def paper_t1_values(p):
    return [p["model"].upper() if p["model"] == "brain" else p["model"], "paper", p["faces"], p["cones"], p["param"],
            p["traces"], p["arcs"], p["vars"], p["patches"], p["d_mean"], p["d_max"], p["msj_avg"], p["t_mcg_ms"],
            p["t_ilp_ms"], None, None, None, None, "Gurobi" if p["model"] != "brain" else "the paper's BRAIN (not cones44)"]


def t1_md_row(v):
    kinds = [None, None, "int", "int", "deg", "int", "int", "int", "int", "deg", "deg", "msj", "ms", "ms", "s", "int",
             "mb", None, None]
    return [fmt(x, k) if k else ("-" if x is None else x) for x, k in zip(v, kinds)]


def tables(out, paper_path):
    paper = read_tsv(paper_path)
    runs = {}
    for row in read_tsv(os.path.join(out, "runs.tsv")):
        runs[(row["model"], row["method"], row["param"])] = Run(out, row["model"], row["method"], row["param"],
                                                               row["dir"], row["rc"])
    date = read_first(os.path.join(out, "date.txt"))
    notes = read_first(os.path.join(out, "notes.txt"))
    rc = 0

    # Table 1
    t1_md, t1_csv = [], []
    listed = [l.split("\t") for l in read_first(os.path.join(out, "table1.list")).splitlines() if l]
    for i, (m, a) in enumerate(listed):
        r = runs.get((m, "tmq", a))
        if not r:
            continue
        v = t1_values(r)
        t1_md.append(t1_md_row(v))
        t1_csv.append(v)
        last_of_model = i + 1 == len(listed) or listed[i + 1][0] != m
        if last_of_model:
            for p in paper:
                if p["table"] == "1" and p["model"] == PAPER_NAME.get(m):
                    pv = paper_t1_values(p)
                    t1_md.append(["*%s*" % c if c != "-" else c for c in t1_md_row(pv)])
                    t1_csv.append(pv)
    for row in read_tsv_noheader_generic(os.path.join(out, "inputs", "failed.tsv"), 3):
        v = [row[0], "tmq"] + [None] * 15 + [row[1], "input: " + row[2].replace("tmq-", "")]
        t1_md.append(t1_md_row(v))
        t1_csv.append(v)
    if t1_md:
        with open(os.path.join(out, "table1.md"), "w") as f:
            f.write("# Table 1 (measured %s)\n\n" % date)
            f.write("Ours (`by` tmq) beside the paper's figures (*italics*, Lyon, Campen, Kobbelt 2021, Table 1; "
                    "their machine, Gurobi). t_MCG, t_ILP: the tools' own times (median of the runs where cheap); "
                    "t_embed, peak: whole process (GNU time; peak = the largest stage's maximum resident set). "
                    "rounds: separation rounds of `tmq-quantize solve --mesh`. rc: exit code of the run "
                    "(7 a failed check or embedding, 8 output with a defect; see formats/FORMATS.md).\n\n")
            f.write(md_table(T1_HEADER, t1_md))
            if notes:
                f.write("\n```\n%s\n```\n" % notes)
        write_csv(os.path.join(out, "table1.csv"), T1_CSV, t1_csv)
        print(open(os.path.join(out, "table1.md")).read())

    # Table 2 and the sweep
    models = []
    for (m, method, _p) in runs:
        if method == "qgp" and m not in models:
            models.append(m)
    sweep = []
    t2_md, t2_csv = [], []
    for m in models:
        ours = sorted([r for (mm, me, _), r in runs.items() if mm == m and me == "tmq"], key=lambda r: float(r.param))
        qgp = sorted([r for (mm, me, _), r in runs.items() if mm == m and me == "qgp"], key=lambda r: float(r.param))
        for r in qgp + ours:
            sweep.append([m, r.method, r.param, r.edge_length, r.get("patches"), r.get("d_mean"), r.get("d_max"),
                          r.get("msj_avg"), r.rc, note_of(r)])
        good = [r for r in ours if r.get("patches")]
        matched = []
        for q in qgp:
            t2_csv.append([m, "qgp", q.param + "%", q.get("patches"), q.get("d_mean"), q.get("d_max"),
                           q.get("msj_avg"), q.rc, note_of(q)])
            t2_md.append([m, "tmq qgp", q.param + "% (L " + fmt(q.edge_length, "msj") + ")"] + [
                fmt(q.get("patches"), "int"), fmt(q.get("d_mean"), "deg"), fmt(q.get("d_max"), "deg"),
                fmt(q.get("msj_avg"), "msj"), q.rc, note_of(q)])
            if q.get("patches") and good:
                best = min(good, key=lambda r: abs(math.log(r.get("patches") / q.get("patches"))))
                if best not in matched:
                    matched.append(best)
        for p in paper:
            if p["table"] == "2" and p["model"] == m and p["method"] == "cbk15":
                t2_md.append(["*%s*" % m, "*paper CBK15*", "*%s%%*" % p["param"], "*%s*" % p["patches"],
                              "*%s°*" % p["d_mean"], "*%s°*" % p["d_max"], "*%s*" % p["msj_avg"], "", ""])
                t2_csv.append([m, "paper-cbk15", p["param"] + "%", p["patches"], p["d_mean"], p["d_max"],
                               p["msj_avg"], "", ""])
        for r in sorted(matched, key=lambda r: float(r.param)):
            t2_csv.append([m, "tmq", r.param, r.get("patches"), r.get("d_mean"), r.get("d_max"), r.get("msj_avg"),
                           r.rc, note_of(r)])
            t2_md.append([m, "tmq ours", r.param + "°", fmt(r.get("patches"), "int"), fmt(r.get("d_mean"), "deg"),
                          fmt(r.get("d_max"), "deg"), fmt(r.get("msj_avg"), "msj"), r.rc, note_of(r)])
        for p in paper:
            if p["table"] == "2" and p["model"] == m and p["method"] == "ours":
                t2_md.append(["*%s*" % m, "*paper ours*", "*%s°*" % p["param"], "*%s*" % p["patches"],
                              "*%s°*" % p["d_mean"], "*%s°*" % p["d_max"], "*%s*" % p["msj_avg"], "", ""])
                t2_csv.append([m, "paper-ours", p["param"], p["patches"], p["d_mean"], p["d_max"], p["msj_avg"], "", ""])
    if t2_md:
        with open(os.path.join(out, "table2.md"), "w") as f:
            f.write("# Table 2: QGP baseline against ours (measured %s)\n\n" % date)
            f.write("`tmq qgp`: tmq-quantize --objective qgp --edge-length L (L in % of the bounding-box diagonal, "
                    "in parametric units), the T-mesh traced at alpha 45, the same pipeline otherwise. `tmq ours`: "
                    "for each QGP row the alpha of the sweep 5..45 whose #P is nearest (log ratio). *Italics*: the "
                    "paper's Table 2.\n\n")
            f.write(md_table(["Model", "Method", "L / α", "#P", "d_mean", "d_max", "MSJ_avg", "rc", "note"], t2_md))
        write_csv(os.path.join(out, "table2.csv"),
                  ["model", "method", "param", "patches", "d_mean", "d_max", "msj_avg", "rc", "note"], t2_csv)
        print(open(os.path.join(out, "table2.md")).read())
    if sweep:
        write_csv(os.path.join(out, "sweep.csv"),
                  ["model", "method", "param", "edge_length", "patches", "d_mean", "d_max", "msj_avg", "rc", "note"],
                  sweep)
        figure8(out, sweep, paper, models)

    solvers(out)
    scaling(out)
    return rc


def read_tsv_noheader_generic(path, n):
    out = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                w = line.rstrip("\n").split("\t")
                if len(w) >= n:
                    out.append(w)
    return out


def figure8(out, sweep, paper, models):
    # data blocks: per method, the runs with a layout; paper points separately
    with open(os.path.join(out, "figure8.dat"), "w") as f:
        for method in ("tmq", "qgp"):
            f.write("# %s: model param patches d_mean d_max\n" % method)
            for m in models:
                for s in sweep:
                    if s[0] == m and s[1] == method and s[4]:
                        f.write("%s %s %s %s %s\n" % (m, s[2], s[4], s[5], s[6]))
                f.write("\n")
            f.write("\n")
        for method in ("ours", "cbk15"):
            f.write("# paper %s\n" % method)
            for m in models:
                for p in paper:
                    if p["table"] == "2" and p["model"] == m and p["method"] == method:
                        f.write("%s %s %s %s %s\n" % (m, p["param"], p["patches"], p["d_mean"], p["d_max"]))
                f.write("\n")
            f.write("\n")
    script = """# #P against d_max and d_mean (the paper's Figure 8), from figure8.dat (bench_report.py)
set terminal pngcairo size 1600,650 enhanced font "Sans,11"
set output "figure8.png"
set multiplot layout 1,2 title "Layout patches #P against separatrix deviation: ours (alpha 5..45) and the QGP baseline (L 1, 5, 20 %% of the diagonal), %s"
set logscale y
set grid
set key top right
set ylabel "#P"
set xlabel "d_{max} (degrees)"
plot "figure8.dat" index 0 using 5:3 with linespoints lw 2 pt 7 lc rgb "#e07020" title "tmq ours", \\
     "" index 1 using 5:3 with linespoints lw 2 pt 5 lc rgb "#2060c0" title "tmq QGP baseline", \\
     "" index 2 using 5:3 with points pt 6 ps 1.5 lc rgb "#e07020" title "paper: ours", \\
     "" index 3 using 5:3 with points pt 4 ps 1.5 lc rgb "#2060c0" title "paper: CBK15"
set xlabel "d_{mean} (degrees)"
plot "figure8.dat" index 0 using 4:3 with linespoints lw 2 pt 7 lc rgb "#e07020" title "tmq ours", \\
     "" index 1 using 4:3 with linespoints lw 2 pt 5 lc rgb "#2060c0" title "tmq QGP baseline", \\
     "" index 2 using 4:3 with points pt 6 ps 1.5 lc rgb "#e07020" title "paper: ours", \\
     "" index 3 using 4:3 with points pt 4 ps 1.5 lc rgb "#2060c0" title "paper: CBK15"
unset multiplot
""" % ", ".join(models)
    gnuplot(out, script, "figure8")


def solvers(out):
    rows = read_tsv(os.path.join(out, "solvers", "scale.tsv"))
    if not rows:
        return
    base = {}
    for r in rows:
        if r["solver"] == "cbc":
            base[(r["model"], r["alpha"])] = num(r["solve_ms"])
    md = []
    for r in rows:
        b = base.get((r["model"], r["alpha"]))
        s = num(r["solve_ms"])
        ratio = "%.2f" % (s / b) if b and s is not None else "-"
        md.append([r["model"], r["alpha"], r["solver"], r["variables"], r["rows"], fmt(s, "ms"), ratio, r["status"],
                   r["wall_s"] + " s", r["peak_mb"] + " MB", r["objective"]])
    with open(os.path.join(out, "solvers.md"), "w") as f:
        f.write("# Solvers side by side on the same LP (alpha 45; medians)\n\n"
                "solve_ms: the tool's solve time (the CBC and GLPK programs: the whole program run on the MPS); "
                "ratio: against the CBC library on the same model in the same bench run.\n\n")
        f.write(md_table(["model", "α", "solver", "#vars", "#rows", "solve", "ratio", "status", "wall", "peak",
                          "objective"], md))
    print(open(os.path.join(out, "solvers.md")).read())


def scaling(out):
    rows = read_tsv(os.path.join(out, "scaling.tsv"))
    if not rows:
        return
    write_csv(os.path.join(out, "scaling.csv"), list(rows[0].keys()), [list(r.values()) for r in rows])
    md = [[r["series"], r["faces"], r["cones"], r["stage"], r["rc"], fmt(num(r["wall_s"]), "s"),
           fmt(num(r["peak_mb"]), "mb"), fmt(num(r["inside_ms"]), "ms")] for r in rows]
    with open(os.path.join(out, "scaling.md"), "w") as f:
        f.write("# Scaling: time and peak memory per stage (tmq-gen cones --widths random; trace alpha 45, "
                "quantize --max-rounds 0)\n\n")
        f.write(md_table(["series", "#faces", "#cones", "stage", "rc", "wall", "peak", "inside"], md))
    print(open(os.path.join(out, "scaling.md")).read())
    for series in ("faces", "cones"):
        with open(os.path.join(out, "scaling-%s.dat" % series), "w") as f:
            for st in ("gen", "trace", "quantize", "embed"):
                f.write("# %s: faces cones wall_s peak_mb\n" % st)
                for r in rows:
                    if r["series"] == series and r["stage"] == st and r["rc"] == "0":
                        f.write("%s %s %s %s\n" % (r["faces"], r["cones"], r["wall_s"], r["peak_mb"]))
                f.write("\n\n")
    script = """# time and memory per stage against #faces and #cones, log-log (bench_report.py)
set terminal pngcairo size 1600,1100 enhanced font "Sans,11"
set output "scaling.png"
set multiplot layout 2,2 title "tmq stages at scale (tmq-gen cones; whole process, GNU time)"
set logscale xy
set grid
set key top left
st(i) = word("gen trace quantize embed", i + 1)
set xlabel "#faces (12 cones)"
set ylabel "wall time (s)"
plot for [i=0:3] "scaling-faces.dat" index i using 1:3 with linespoints lw 2 title st(i)
set ylabel "peak memory (MB)"
plot for [i=0:3] "scaling-faces.dat" index i using 1:4 with linespoints lw 2 title st(i)
set xlabel "#cones (about 95k faces)"
set ylabel "wall time (s)"
plot for [i=0:3] "scaling-cones.dat" index i using 2:3 with linespoints lw 2 title st(i)
set ylabel "peak memory (MB)"
plot for [i=0:3] "scaling-cones.dat" index i using 2:4 with linespoints lw 2 title st(i)
unset multiplot
"""
    gnuplot(out, script, "scaling")


def main(argv):
    if len(argv) == 4 and argv[1] == "edge-length":
        edge_length(argv[2], float(argv[3]))
        return 0
    if len(argv) == 4 and argv[1] == "tables":
        return tables(argv[2], argv[3])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
