#!/usr/bin/env python3
"""Per-run cost against map size from a bench's runs.csv, as an SVG (standard library only).

    scripts/plot-run-cost.py DIR/runs.csv OUT.svg [--title TEXT]

x: explored area of the run (m^2, log scale); y: wall time per explored square metre (ms/m^2,
log scale), one dot per run, coloured by map kind (the name before '@'), with each kind's
median as a bar. Flat medians mean the cost of a run grows in proportion to what it explores.
Prints the per-kind medians as a table.
"""
import csv
import math
import statistics
import sys


def main():
    args = sys.argv[1:]
    title = "wall time per explored m^2 against explored area"
    if "--title" in args:
        i = args.index("--title")
        title = args[i + 1]
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(args[0])))
    pts, plan = {}, {}
    for r in rows:
        area = float(r["explored_area_m2"])
        wall = float(r["wall_s"])
        if area <= 0 or wall <= 0:
            continue
        kind = r["map"].split("@")[0]
        pts.setdefault(kind, []).append((area, 1000.0 * wall / area))
        plan.setdefault(kind, []).append(1000.0 * float(r["planning_wall_s"]) / area)
    if not pts:
        sys.exit("no runs with explored area and wall time")
    xs = [p[0] for v in pts.values() for p in v]
    ys = [p[1] for v in pts.values() for p in v]
    x0, x1 = 10 ** math.floor(math.log10(min(xs))), 10 ** math.ceil(math.log10(max(xs)))
    y0, y1 = 10 ** math.floor(math.log10(min(ys))), 10 ** math.ceil(math.log10(max(ys)))
    W, H, L, R, T, B = 760, 460, 80, 170, 40, 60

    def sx(x):
        return L + (math.log10(x) - math.log10(x0)) / (math.log10(x1) - math.log10(x0)) * (W - L - R)

    def sy(y):
        return H - B - (math.log10(y) - math.log10(y0)) / (math.log10(y1) - math.log10(y0)) * (H - T - B)

    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="14">{title}</text>']
    d = x0
    while d <= x1 * 1.0001:
        out.append(f'<line x1="{sx(d):.1f}" y1="{T}" x2="{sx(d):.1f}" y2="{H - B}" stroke="#ddd"/>')
        out.append(f'<text x="{sx(d):.1f}" y="{H - B + 18}" text-anchor="middle">{d:g}</text>')
        d *= 10
    d = y0
    while d <= y1 * 1.0001:
        out.append(f'<line x1="{L}" y1="{sy(d):.1f}" x2="{W - R}" y2="{sy(d):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{sy(d) + 4:.1f}" text-anchor="end">{d:g}</text>')
        d *= 10
    out.append(f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" stroke="black"/>')
    out.append(f'<text x="{(L + W - R) / 2}" y="{H - 18}" text-anchor="middle">explored area per run [m^2]</text>')
    out.append(f'<text transform="translate(20,{(T + H - B) / 2}) rotate(-90)" text-anchor="middle">'
               f'wall time per explored m^2 [ms]</text>')
    print(f"{'kind':<18} {'runs':>5} {'median area m2':>15} {'median ms/m2':>13} {'planning ms/m2':>15}")
    for k, (kind, v) in enumerate(sorted(pts.items(), key=lambda kv: statistics.median(p[0] for p in kv[1]))):
        c = colors[k % len(colors)]
        for x, y in v:
            out.append(f'<circle cx="{sx(x):.1f}" cy="{sy(y):.1f}" r="2.2" fill="{c}" fill-opacity="0.5"/>')
        mx = statistics.median(p[0] for p in v)
        my = statistics.median(p[1] for p in v)
        out.append(f'<line x1="{sx(mx) - 14:.1f}" y1="{sy(my):.1f}" x2="{sx(mx) + 14:.1f}" y2="{sy(my):.1f}" '
                   f'stroke="black" stroke-width="3"/>')
        ly = T + 16 + 18 * k
        out.append(f'<circle cx="{W - R + 16}" cy="{ly - 4}" r="4" fill="{c}"/>')
        out.append(f'<text x="{W - R + 26}" y="{ly}">{kind} ({len(v)})</text>')
        print(f"{kind:<18} {len(v):>5} {mx:>15.1f} {my:>13.4f} {statistics.median(plan[kind]):>15.4f}")
    out.append(f'<text x="{W - R + 10}" y="{T + 16 + 18 * len(pts) + 8}" font-size="11">bar: median</text>')
    out.append("</svg>")
    with open(args[1], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
