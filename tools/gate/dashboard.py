"""The performance dashboard (scripts/history.sh publish OUT; docs/gate.md, "Dashboard"): a static
site of the history store that opens from file:// and requests nothing outside OUT.

  OUT/index.html             every case of every toolchain: a sparkline, the latest value and
                             change, a flag when a change in the history crossed the case's limit
  OUT/case-N.html            one case: instructions (and time, where paired runs recorded it) over
                             the commits, regressions and improvements marked; hovering or
                             clicking a point shows the commit, its subject, the change and the
                             top functions; the same as a table below
  OUT/gallery.html           the figures of results/*/reference, drawn by plotting/ (--no-gallery:
                             left out); OUT/style.css, OUT/site.js; OUT/.wsd-owned (site_folder.py)

  dashboard.py OUT [--store DIR] [--no-gallery]      (scripts/history.sh publish OUT)

The top of the gate tools: it reads the store (store.py, every record validated), the limits
(limits.py) and, through history.py, git: the commits' subjects (the records do not repeat them)
and how far the history lags behind HEAD (marked on every page when it is not 0). Every string
from a record or git is HTML-escaped on the way out (the JSON island: no <, > or &).

Plots are SVG drawn by matplotlib at publish time and inlined into the page: no plotting code
runs in the browser, no library is vendored, and each point is an SVG group with id pt-I (time:
tpt-I), each marker regression-I or improvement-I, that site.js makes interactive. A change
counts as a regression (improvement) when it exceeds the case's limit as the gate computes it
from the same history (history.case_limit with the default 2 % threshold); time changes are
flagged beyond 5 % (in the table).
"""

import argparse
import html
import io
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import history  # noqa: E402
import limits  # noqa: E402
import site_folder  # noqa: E402
import store  # noqa: E402
from common import BadInput, run_tool  # noqa: E402

INSTRUCTION_THRESHOLD = 0.02
TIME_THRESHOLD = 0.05
# (script, experiment, extra arguments, caption): the figures of tests/figures, one robot of the
# moment accuracy's per-robot figures.
FIGURES = [
    ("moment_accuracy", "moment_accuracy", ["--robot", "panda"], "Moment accuracy against order, per back end"),
    ("density_accuracy", "density_accuracy", [], "Density accuracy: held-out log-likelihood"),
    ("density_fig1", "density_accuracy", [], "Fig. 1: component counts, batch mixture against AGM-HOM"),
    ("density_fig2", "density_fig2", [], "Fig. 2: the planar chain's samples, split and fit"),
    ("pass_density", "pass_ur10e", [], "Fig. 4a: the density on the PASS plane"),
    ("pass_trees", "pass_ur10e", ["1"], "Fig. 5: RRT* trees and paths, seed 1"),
    ("pass_tracking", "pass_ur10e", ["1"], "Fig. 6: tracking along the paths, seed 1"),
    ("dexterity_maps", "dexterity_maps", [], "Density, reachability index and manipulability on the plane"),
    ("dexterity_paths", "dexterity_paths", [], "Paths of J1, J2, Jm and Jr scored by every measure"),
    ("planner_benchmark", "planner_benchmark", [], "Planner benchmark: cost and success over time"),
]

STYLE = """body{font:14px/1.4 system-ui,sans-serif;margin:1.5em auto;max-width:1100px;padding:0 1em;color:#222}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em}a{color:#0b5cad}
table{border-collapse:collapse;margin:.5em 0}td,th{border-bottom:1px solid #ddd;padding:.25em .6em;text-align:left;
vertical-align:top}td.num,th.num{text-align:right;font-variant-numeric:tabular-nums}
.flag{color:#fff;background:#c62828;border-radius:3px;padding:0 .35em;font-size:.85em}
.better{color:#fff;background:#2e7d32;border-radius:3px;padding:0 .35em;font-size:.85em}
.plot svg{width:100%;height:auto}.plot [id^=pt-],.plot [id^=tpt-]{cursor:pointer}
#detail{border:1px solid #bbb;background:#fafafa;padding:.6em .9em;min-height:4.5em;white-space:pre-wrap;
font-family:ui-monospace,monospace;font-size:12.5px}
td.fn{max-width:430px;overflow-wrap:anywhere;font-size:12px}
.gallery figure{display:inline-block;margin:0 1em 1.5em 0;max-width:520px;vertical-align:top}
.gallery img{max-width:520px;border:1px solid #ddd}small{color:#666}"""

SCRIPT = """(function () {
  var island = document.getElementById('case-data');
  if (!island) return;
  var data = JSON.parse(island.textContent);
  var detail = document.getElementById('detail');
  var pinned = null;
  function pct(x) { return x === null ? '-' : (x > 0 ? '+' : '') + (100 * x).toFixed(2) + ' %'; }
  function describe(series, i) {
    var p = data[series][i];
    var lines = [p.commit.slice(0, 12) + '  ' + p.date + '  ' + p.subject,
                 series + ': ' + p.label + '   change ' + pct(p.change) + (p.flag ? '   ' + p.flag.toUpperCase() : '')];
    (p.functions || []).forEach(function (f) {
      lines.push('  self ' + (f.change > 0 ? '+' : '') + f.change.toLocaleString('en') + '  ' + f.function + '  ' + f.where);
    });
    if (p.extra) lines.push(p.extra);
    return lines.join('\\n');
  }
  function hook(prefix, series) {
    document.querySelectorAll('[id^="' + prefix + '"]').forEach(function (el) {
      var i = parseInt(el.id.slice(prefix.length), 10);
      el.addEventListener('mouseenter', function () { if (pinned === null) detail.textContent = describe(series, i); });
      el.addEventListener('click', function () {
        pinned = pinned === el.id ? null : el.id;
        detail.textContent = describe(series, i) + (pinned ? '\\n(pinned: click the point again to release)' : '');
      });
    });
  }
  hook('pt-', 'instructions');
  hook('tpt-', 'time');
})();
"""


def page(title, body, scripts=False):
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>%s</title>"
            "<link rel=\"stylesheet\" href=\"style.css\"></head><body>\n%s\n%s</body></html>\n"
            % (html.escape(title), body, "<script src=\"site.js\"></script>\n" if scripts else ""))


def commit_order(records):
    """The commits of a toolchain's records in the store's order, with their date and subject."""
    seen, order = set(), []
    for r in store.sorted_records(records):
        if r["commit"] not in seen:
            seen.add(r["commit"])
            order.append(r)
    return order


def log(message):
    print("history: %s" % message, file=sys.stderr, flush=True)


def series(records, case, mode, threshold, subjects):
    """The points of one case and mode: commit, date, subject, value, change against the record
    before, flag ("regression", "improvement" or None), functions."""
    ordered = store.chain(records, case, mode)
    if mode == "instructions":
        limit = limits.case_limit(records, case, threshold)[0]
    else:
        limit = threshold
        by_commit = {}
        for r in ordered:  # one value per commit: the median of its paired runs
            by_commit.setdefault(r["commit"], []).append(r)
        ordered = [dict(rs[0], seconds=sorted(x["seconds"] for x in rs)[len(rs) // 2]) for rs in by_commit.values()]
    points, previous = [], None
    for r in ordered:
        value = r["instructions"] if mode == "instructions" else r["seconds"]
        change = value / previous - 1.0 if previous else None
        flag = None
        if change is not None and change > limit:
            flag = "regression"
        elif change is not None and change < -limit:
            flag = "improvement"
        if mode == "instructions":
            label = "{:,}".format(value)
        else:
            label = "%.4g µs" % (1e6 * value) if value < 1e-3 else "%.4g ms" % (1e3 * value)
        extra = None
        if mode == "time":
            extra = "paired, %d rounds, %s, load %s" % (r["rounds"], r["machine"],
                                                        "-".join("%.1f" % x for x in r["load"]) or "?")
        points.append({"commit": r["commit"], "date": r["date"][:16].replace("T", " "), "subject": subjects.get(r["commit"], "(not in this repository)"),
                       "value": value, "label": label, "change": change, "flag": flag,
                       "functions": r.get("functions", []), "extra": extra})
        previous = value
    return points, limit


def plot_svg(case, panels, commits):
    """The case's plot as inline SVG: one panel per mode, x = the commit's place in the store."""
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "wsd-history"
    matplotlib.rcParams["svg.fonttype"] = "path"
    import matplotlib.pyplot as plt
    place = {c["commit"]: i for i, c in enumerate(commits)}
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.9 * len(panels)), squeeze=False, sharex=True)
    for ax, (mode, points) in zip(axes[:, 0], panels):
        if mode == "instructions":
            scale, unit = 1e-6, "instructions [millions]"
        elif max(p["value"] for p in points) < 1e-3:
            scale, unit = 1e6, "CPU time [µs]"
        else:
            scale, unit = 1e3, "CPU time [ms]"
        xs = [place[p["commit"]] for p in points]
        ys = [p["value"] * scale for p in points]
        ax.plot(xs, ys, "-", color="#90a4ae", lw=1, zorder=1)
        prefix = "pt-" if mode == "instructions" else "tpt-"
        for i, (x, y, p) in enumerate(zip(xs, ys, points)):
            ax.plot([x], [y], "o", color="C0" if mode == "instructions" else "C1", ms=6, zorder=3, gid="%s%d" % (prefix, i))
            if p["flag"] and mode == "instructions":
                ax.plot([x], [y], "o", ms=13, mfc="none", mew=2, zorder=2, gid="%s-%d" % (p["flag"], i),
                        color="#c62828" if p["flag"] == "regression" else "#2e7d32")
        ax.set_ylabel(unit, fontsize=9)
        ax.grid(alpha=0.3)
        low, high = min(ys), max(ys)
        pad = max(0.02 * high, high - low) * 0.15
        ax.set_ylim(low - pad, high + pad)
        ax.ticklabel_format(axis="y", useOffset=False, style="plain")
    axes[-1, 0].set_xticks(range(len(commits)))
    axes[-1, 0].set_xticklabels([c["commit"][:7] for c in commits], rotation=60, fontsize=7, ha="right")
    axes[-1, 0].set_xlim(-0.5, len(commits) - 0.5)
    axes[0, 0].set_title(case, fontsize=10, parse_math=False)  # a case named $...$ is text, not mathtext
    fig.tight_layout()
    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    text = buffer.getvalue()
    return text[text.index("<svg"):]


def sparkline(points, width=140, height=26):
    values = [p["value"] for p in points]
    low, high = min(values), max(values)
    span = max(high - low, 0.01 * high) or 1.0  # at least 1 %: jitter of a few instructions stays flat
    low = 0.5 * (low + high - span)
    step = width / max(len(values) - 1, 1)
    coords = [(i * step, height - 3 - (v - low) / span * (height - 6)) for i, v in enumerate(values)]
    dots = "".join('<circle cx="%.1f" cy="%.1f" r="2.5" fill="%s"/>' % (x, y, "#c62828" if p["flag"] == "regression" else "#2e7d32")
                   for (x, y), p in zip(coords, points) if p["flag"])
    return ('<svg class="spark" width="%d" height="%d" viewBox="0 0 %d %d"><polyline fill="none" stroke="#1565c0" '
            'stroke-width="1.3" points="%s"/>%s</svg>' % (width, height, width, height,
                                                          " ".join("%.1f,%.1f" % c for c in coords), dots))


def change_text(change):
    if change is None:
        return "-"
    return "0.00 %" if abs(change) < 5e-5 else "%+.2f %%" % (100.0 * change)


def case_page(toolchain, case, panels, limit, commits):
    rows = []
    for mode, points in panels:
        for p in points:
            functions = "<br>".join("%s %s <small>%s</small>" % (
                "{:+,}".format(f["change"]), html.escape(f["function"][:100]), html.escape(f["where"]))
                for f in p["functions"])
            flag = '<span class="%s">%s</span>' % ("flag" if p["flag"] == "regression" else "better", p["flag"]) if p["flag"] else ""
            rows.append("<tr><td>%s</td><td><code>%s</code></td><td>%s</td><td>%s</td><td class=num>%s</td>"
                        "<td class=num>%s %s</td><td class=fn>%s</td></tr>" % (
                            mode, html.escape(p["commit"][:12]), html.escape(p["date"]), html.escape(p["subject"][:90]),
                            html.escape(p["label"]),
                            change_text(p["change"]), flag, functions))
    data = {mode: points for mode, points in panels}
    data.setdefault("instructions", [])
    data.setdefault("time", [])
    island = json.dumps(data, sort_keys=True)
    for character, escape in (("<", "\\u003c"), (">", "\\u003e"), ("&", "\\u0026")):  # no markup in the island
        island = island.replace(character, escape)
    if "instructions" in dict(panels):
        rule = "instruction limit %.2g %% (from the history, as the gate computes it)" % (100.0 * limit)
    else:
        rule = "paired time medians, changes beyond %.0f %% flagged in the table" % (100.0 * TIME_THRESHOLD)
    body = ("<p><a href=\"index.html\">&larr; all cases</a></p><h1>%s</h1><p>toolchain <code>%s</code>; "
            "%s; hover or click a point.</p>"
            "<div class=\"plot\" id=\"plot\">%s</div><div id=\"detail\">hover over a point</div>"
            "<h2>Records</h2><table><tr><th>mode</th><th>commit</th><th>date</th><th>subject</th>"
            "<th class=num>value</th><th class=num>change</th><th>top functions (self)</th></tr>%s</table>"
            "<script type=\"application/json\" id=\"case-data\">%s</script>"
            % (html.escape(case), html.escape(toolchain), rule, plot_svg(case, panels, commits),
               "\n".join(rows), island))
    return page("wsd: " + case, body, scripts=True)


def draw_gallery(out):
    """Draws the figures into OUT/figures; the gallery page's body."""
    figures = os.path.join(out, "figures")
    os.makedirs(figures, exist_ok=True)
    items = []
    for script, experiment, extra, caption in FIGURES:
        folder = os.path.join(figures, script)
        results = os.path.join(store.ROOT, "results", experiment, "reference")
        command = [sys.executable, os.path.join(store.ROOT, "plotting", script + ".py"), results] + extra + [
            "--out", folder]
        result = subprocess.run(command, capture_output=True, text=True, cwd=store.ROOT)
        if result.returncode != 0:
            log("gallery: %s failed: %s" % (script, (result.stderr.strip().splitlines() or ["?"])[-1]))
            continue
        for name in sorted(os.listdir(folder)):
            if name.endswith(".png"):
                items.append('<figure><a href="figures/%s/%s"><img src="figures/%s/%s" alt="%s"></a>'
                             '<figcaption>%s <small>(%s: plotting/%s.py results/%s/reference)</small></figcaption></figure>'
                             % (script, name, script, name, html.escape(caption), html.escape(caption), name, script,
                                experiment))
    return "<div class=\"gallery\">%s</div>" % "\n".join(items) if items else "<p>No figure could be drawn.</p>"


def staleness(folder, repo):
    """The index's line on how far the history lags behind HEAD (history.lag), marked when stale."""
    try:
        behind, newest, sparse = history.lag(folder, repo)
    except BadInput as error:
        return '<p class="stale"><span class="flag">stale?</span> cannot compare with git: %s</p>' % html.escape(str(error))
    few = "; %d cases have fewer than %d points" % (len(sparse), history.MIN_POINTS) if sparse else ""
    if behind:
        return ('<p class="stale"><span class="flag">stale</span> history: %d commits behind HEAD (newest recorded %s)%s; '
                'run <code>scripts/history.sh record</code>.</p>' % (behind, (newest or "none")[:12], few))
    return "<p>history: 0 commits behind HEAD (newest recorded %s)%s.</p>" % ((newest or "none")[:12], few)


def latest_verdict(out):
    """The newest reproduction verdict (results/<stamp>-verdict.md of scripts/reproduce.sh), copied
    into OUT as verdict.md and shown on the gallery page; a line saying there is none otherwise."""
    folder = os.path.join(store.ROOT, "results")
    found = sorted(f for f in os.listdir(folder) if f.endswith("-verdict.md")) if os.path.isdir(folder) else []
    if not found:
        return "<p>No reproduction verdict yet (<code>scripts/reproduce.sh</code> writes results/&lt;stamp&gt;-verdict.md).</p>"
    shutil.copyfile(os.path.join(folder, found[-1]), os.path.join(out, "verdict.md"))
    with open(os.path.join(folder, found[-1]), encoding="utf-8") as stream:
        text = stream.read()
    return ('<h2>Latest reproduction verdict</h2><p><a href="verdict.md">results/%s</a></p><pre>%s</pre>'
            % (html.escape(found[-1]), html.escape(text)))


def publish(args):
    out = site_folder.check_out(args.out)
    stores = store.load_store(args.store)
    if not any(stores.values()):
        raise BadInput("%s: no records to publish (scripts/history.sh record first)" % args.store)
    try:
        with site_folder.Staging(out) as staging:
            number = write_site(staging, stores, args)
            site_folder.replace(out, staging)
    except OSError as error:  # a full disk, a folder made read-only meanwhile: OUT as it was
        raise BadInput("%s: cannot write the site (%s)" % (args.out, error.strerror or error))
    size = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(out) for f in fs)
    log("published %d case pages to %s (%.2f MB)" % (number, out, size / 1e6))
    return 0


def write_site(staging, stores, args):
    """Writes every page into the staging folder; the number of case pages."""
    with open(os.path.join(staging, "style.css"), "w", encoding="utf-8") as stream:
        stream.write(STYLE)
    with open(os.path.join(staging, "site.js"), "w", encoding="utf-8") as stream:
        stream.write(SCRIPT)
    subjects = history.subjects(args.repo)
    sections, number = [], 0
    for toolchain, records in sorted(stores.items()):
        commits = commit_order(records)
        rows = []
        for case in sorted({r["case"] for r in records}):
            panels, limit = [], INSTRUCTION_THRESHOLD
            for mode in ("instructions", "time"):
                if any(r["case"] == case and r["mode"] == mode for r in records):
                    points, case_limit = series(records, case, mode, INSTRUCTION_THRESHOLD if mode == "instructions"
                                                else TIME_THRESHOLD, subjects)
                    panels.append((mode, points))
                    if mode == "instructions":
                        limit = case_limit
            number += 1
            name = "case-%d.html" % number
            with open(os.path.join(staging, name), "w", encoding="utf-8") as stream:
                stream.write(case_page(toolchain, case, panels, limit, commits))
            points = panels[0][1]
            flagged = [p for p in points if p["flag"] == "regression"]
            flag = '<span class="flag">regression at %s</span>' % ", ".join(p["commit"][:7] for p in flagged) if flagged else ""
            rows.append("<tr><td><a href=\"%s\">%s</a></td><td>%s</td><td>%s</td><td class=num>%s</td><td class=num>%s</td>"
                        "<td>%s</td></tr>" % (name, html.escape(case), panels[0][0], sparkline(points),
                                              html.escape(points[-1]["label"]),
                                              change_text(points[-1]["change"]), flag))
        first, last = commits[0], commits[-1]
        sections.append("<h2>Toolchain <code>%s</code></h2><p>%d commits, %s (%s) to %s (%s).</p>"
                        "<table><tr><th>case</th><th>mode</th><th>history</th><th class=num>latest</th>"
                        "<th class=num>latest change</th><th>flags</th></tr>%s</table>"
                        % (html.escape(toolchain), len(commits), first["commit"][:7], html.escape(first["date"][:10]),
                           last["commit"][:7], html.escape(last["date"][:10]), "\n".join(rows)))
    gallery = "" if args.no_gallery else ' &middot; <a href="gallery.html">figure gallery</a>'
    body = ("<h1>wsd performance history</h1><p>Instruction counts of the fixed workloads (callgrind, "
            "<code>scripts/history.sh record</code>) and paired time medians, per commit%s. "
            "Red: a change beyond the case's limit.</p>%s%s" % (gallery, staleness(args.store, args.repo),
                                                                  "\n".join(sections)))
    with open(os.path.join(staging, "index.html"), "w", encoding="utf-8") as stream:
        stream.write(page("wsd performance history", body))
    if not args.no_gallery:
        with open(os.path.join(staging, "gallery.html"), "w", encoding="utf-8") as stream:
            stream.write(page("wsd figure gallery", "<p><a href=\"index.html\">&larr; history</a></p>"
                              "<h1>Figures of results/*/reference</h1>" + latest_verdict(staging) +
                              draw_gallery(staging)))
    return number


def main():
    parser = argparse.ArgumentParser(prog="history.sh publish", description=__doc__.split("\n\n")[0])
    parser.error = lambda message: history.fail("%s (usage: scripts/history.sh publish OUT [--no-gallery])" % message)
    parser.add_argument("out")
    parser.add_argument("--store", default=store.STORE, help="the history folder (default results/history)")
    parser.add_argument("--no-gallery", action="store_true", help="leave out the figure gallery")
    parser.add_argument("--repo", default=store.ROOT, help="the repository whose git holds the commits (default this tree's)")
    args = parser.parse_args()
    args.store, args.repo = os.path.abspath(args.store), os.path.abspath(args.repo)
    return publish(args)


if __name__ == "__main__":
    site_folder.exit_on_signals()
    run_tool("history", main)
