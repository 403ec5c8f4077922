#!/usr/bin/env python3
"""CPU time per explored cell against cells explored, from scripts/scale.sh's scale.csv, as an
SVG (standard library only), and the per-case medians as a markdown table on stdout.

    scripts/plot-scale.py scale.csv OUT.svg

x: cells explored in the run (log scale); y: CPU time of the process (user + sys, world
preparation included) per explored cell in microseconds (log scale); one dot per run, one colour per case, each case's median as
a bar. A flat row of bars means the cost of a run grows in proportion to what it explores.
"""
import csv
import math
import statistics
import sys

COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    if not rows:
        sys.exit("plot-scale.py: %s has no runs" % sys.argv[1])
    cases = []
    for r in rows:
        if r["case"] not in cases:
            cases.append(r["case"])
    pts = {c: [(float(r["explored_cells"]), float(r["cpu_us_per_explored_cell"]))
               for r in rows if r["case"] == c] for c in cases}
    xs = [p[0] for c in cases for p in pts[c]]
    ys = [p[1] for c in cases for p in pts[c]]
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    if x1 == x0:
        x1 += 1
    if y1 == y0:
        y1 += 1
    W, H, L, R, T, B = 720, 420, 70, 190, 40, 50

    def sx(v):
        return L + (math.log10(v) - x0) / (x1 - x0) * (W - L - R)

    def sy(v):
        return H - B - (math.log10(v) - y0) / (y1 - y0) * (H - T - B)

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'font-family="sans-serif" font-size="12">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="22" font-size="14">CPU time per explored cell against cells '
           'explored</text>' % L]
    for e in range(x0, x1 + 1):
        x = sx(10 ** e)
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, T, x, H - B))
        out.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (x, H - B + 16, e))
    for e in range(y0, y1 + 1):
        for m in (1, 2, 5):  # a decade is a short span here: label 1, 2 and 5 of each
            if e == y1 and m > 1:
                break
            y = sy(m * 10 ** e)
            out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#%s"/>'
                       % (L, y, W - R, y, "ddd" if m == 1 else "eee"))
            out.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>'
                       % (L - 6, y + 4, m * 10 ** e))
    out.append('<text x="%d" y="%d" text-anchor="middle">cells explored</text>'
               % ((L + W - R) // 2, H - 12))
    out.append('<text x="16" y="%d" transform="rotate(-90 16 %d)" text-anchor="middle">'
               'CPU per explored cell [µs]</text>' % ((T + H - B) // 2, (T + H - B) // 2))
    print("| case | runs | cells explored (median) | CPU per explored cell [µs] (median) | "
          "wall per explored cell [µs] (median) | real-time factor (median) | "
          "world preparation share (median) | peak RSS [MB] (median) | bytes per map cell |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for i, c in enumerate(cases):
        col = COLOURS[i % len(COLOURS)]
        for x, y in pts[c]:
            out.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (sx(x), sy(y), col))
        mx = statistics.median(p[0] for p in pts[c])
        my = statistics.median(p[1] for p in pts[c])
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="%s" stroke-width="3"/>'
                   % (sx(mx) - 12, sy(my), sx(mx) + 12, sy(my), col))
        ly = T + 16 + 18 * i
        out.append('<circle cx="%d" cy="%d" r="4" fill="%s"/>' % (W - R + 16, ly - 4, col))
        out.append('<text x="%d" y="%d">%s</text>' % (W - R + 26, ly, c))
        cr = [r for r in rows if r["case"] == c]
        share = statistics.median(float(r["prep_wall_s"]) / (float(r["prep_wall_s"]) +
                                                             float(r["wall_s"])) for r in cr)
        rss = statistics.median(float(r["peak_rss_mb"]) for r in cr)
        print("| %s | %d | %.0f | %.3f | %.3f | %.0f | %.2f | %.0f | %.1f |" % (
            c, len(cr), mx, my, statistics.median(float(r["us_per_explored_cell"]) for r in cr),
            statistics.median(float(r["real_time_factor"]) for r in cr), share, rss,
            rss * 2**20 / float(cr[0]["map_cells"])))
    out.append("</svg>")
    open(sys.argv[2], "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
