#!/usr/bin/python3
"""Issue 18's target table from bench/rounds.sh output (docs/benchmarks.md, "Issue 18 targets").

    bench/targets_table.py ROUNDS.jsonl [--clock cpu|wall] [--native CONFIG]

For each configuration (the "config" field: e.g. v4, v3, native) and target row: splinekit's
median over the rounds, the best peer's (the peer with the lowest median; SciPy's lines come
from a configuration of their own and count for every configuration), the ratio peer /
splinekit of the medians, and the spread: the lowest and highest per-round ratio (splinekit
and the peer of the same round). --clock cpu (default) uses the lines' "cpu" field (thread
CPU time; SciPy's lines from bench/scipy_cpu.py carry CPU time in their value), wall the
medians of the wall-clock times. With --native, a last table: each configuration's splinekit
median over the native configuration's, per row.
"""
import json
import statistics
import sys
from collections import defaultdict

# (workload, variant, n or None, target ratio to the best peer, peers considered or None: all)
TARGETS = [
    ("W1", "sorted", 1000, 10, None),
    ("W1", "random", 1000, 5, None),
    ("W2", "sorted", 1000, 10, None),
    ("W2", "random", 1000, 5, None),
    ("W3", "build", 1000000, 3, None),
    ("W3", "eval-sorted", 1000000, 3, None),
    ("W3", "eval-random", 1000000, 4, None),
    ("W3u", "eval-random", 1000000, 2, None),
    ("W4", "centripetal-alpha0.5", 1000, 3, None),
    ("W4", "uniform-alpha0", 1000, 3, None),
    ("W5", "chord-notaknot", 100000, 4, {"scipy"}),
    ("W5", "chord-knotavg-clamped", 100000, 4, {"scipy"}),
    ("W5", "uniform-natural", 100000, 4, {"scipy"}),
]

# the peers' variant names where they differ from splinekit's (Boost's W3u natural slopes)
PEER_VARIANTS = {("W3u", "eval-random"): {"eval-random", "eval-random-natural-slopes"}}


def value(d, clock):
    if clock == "cpu" and "cpu" in d:
        return d["cpu"]
    if d.get("clock") == "process_time" or clock == "wall":
        return d.get("ns_per_point", d.get("build_ms"))
    return None


def main():
    args = sys.argv[1:]
    path = args.pop(0)
    clock, native = "cpu", None
    while args:
        a = args.pop(0)
        if a == "--clock":
            clock = args.pop(0)
        elif a == "--native":
            native = args.pop(0)
    rows = [json.loads(l) for l in open(path) if l.strip()]
    # times[(config, system, workload, variant, n)][round] = value
    times = defaultdict(dict)
    configs, loads = [], []
    for d in rows:
        v = value(d, clock)
        if v is None:
            continue
        c = d["config"]
        if d["system"] != "scipy" and c not in configs:
            configs.append(c)
        times[(c, d["system"], d["workload"], d["variant"], d["n"])][d["round"]] = v
        loads.append(d.get("load", float("nan")))
    scipy_config = {c for c, s, *_ in times if s == "scipy"}
    isa = {d["config"]: (d.get("isa"), d.get("dispatch"), d.get("fma")) for d in rows
           if d["system"] == "splinekit"}
    print(f"clock: {clock}; load average {min(loads):.1f}-{max(loads):.1f}; "
          f"rounds {sorted({d['round'] for d in rows})}")
    for c in configs:
        print(f"\nconfiguration {c} (isa, dispatch, fma: {isa.get(c)})\n")
        print("| workload | target | splinekit | best peer | peer | ratio | spread | met |")
        print("|---|---|---|---|---|---|---|---|")
        for w, var, n, tgt, only in TARGETS:
            sk = times.get((c, "splinekit", w, var, n))
            if not sk:
                continue
            best = None
            for (cc, s, ww, vv, nn), t in times.items():
                if s == "splinekit" or ww != w or nn != n:
                    continue
                if vv not in PEER_VARIANTS.get((w, var), {var}):
                    continue
                if cc != c and cc not in scipy_config:
                    continue
                if only and s not in only:
                    continue
                med = statistics.median(t.values())
                if best is None or med < best[1]:
                    best = (s, med, t)
            skm = statistics.median(sk.values())
            if best is None:
                print(f"| {w} {var} n={n} | {tgt}x | {skm:.3g} | - | - | - | - | - |")
                continue
            per = [best[2][r] / sk[r] for r in sk if r in best[2]]
            ratio = best[1] / skm
            print(f"| {w} {var} n={n} | {tgt}x | {skm:.3g} | {best[0]} | {best[1]:.3g} | "
                  f"{ratio:.2f} | {min(per):.2f}-{max(per):.2f} | "
                  f"{'yes' if ratio >= tgt else '**no**'} |")
    if native:
        others = [c for c in configs if c != native]
        print(f"\nsplinekit against the {native} configuration (median ratio; spread of the "
              f"per-round ratios)\n")
        print("| workload | " + " | ".join(f"{c} / {native}" for c in others) + " |")
        print("|---|" + "---|" * len(others))
        keys = sorted({(w, v, n) for (c, s, w, v, n) in times if s == "splinekit"})
        for w, v, n in keys:
            nat = times.get((native, "splinekit", w, v, n))
            if not nat:
                continue
            cells = []
            for c in others:
                t = times.get((c, "splinekit", w, v, n))
                if not t:
                    cells.append("-")
                    continue
                per = [t[r] / nat[r] for r in t if r in nat]
                cells.append(f"{statistics.median(t.values()) / statistics.median(nat.values()):.2f}"
                             f" ({min(per):.2f}-{max(per):.2f})")
            print(f"| {w} {v} n={n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
