"""Aggregates the job records of workflow/Snakefile (written by run_job.py).

evaluation: per method, the share of meshes locally meshable at edges and at vertices (thesis
Fig. 7.17, first two columns), the same per HexMe category (variant c/u/b, model set s/n; the
categories of Fig. 7.20), and per-mesh time; the thesis's figures beside ours; with meshes made
by gmsh from a HexMe checkout, gmsh's version and the models it could not mesh; per mesh and
method a link to the picture of the singularity graph before and after. Writes PREFIX.json and
PREFIX.md first, then the plots PREFIX_{meshability,categories,time}.{svg,png}: whatever the jobs
did (all of them failed, say), every file is written and the failures are listed.

stress: per ball size, the share of random fields that end locally meshable, the invariants
checked (mesh and field valid: the repair validates both and fails otherwise; final counts equal
to a fresh check of the written file, where `hexable check` ran) and time percentiles; every
failing case as a replayable command line in the failures file.

Counts are taken from the check of the written file when it ran (a record of status `ok`), else
from the repair's own report, and the summary says which.
"""
import argparse
import json
import math
import re
import shlex
import sys

import seamless_column

COUNT_KEYS = ("non_meshable_edges", "non_meshable_vertices", "zipper_nodes", "compound_edges")

# Thesis 7.6.1 (Fig. 7.17): models of the 189 HexMe meshes locally meshable at edges and vertices.
THESIS = {
    "models": 189,
    "edges": {"thesis": 189, "llx12": 109, "jhw14": 110},
    "vertices": {"thesis": 188, "llx12": 14, "jhw14": 21},
}
THESIS_METHOD = {"full": "thesis", "thesis": "thesis", "llx12": "llx12", "jhw14": "jhw14"}
NAME = re.compile(r"^([a-z])(\d+)([a-z])_")


def load(path):
    with open(path) as f:
        return json.load(f)


def counts_in(report):
    """The meshability counts of a `hexable check` report: at its top level or under `counts`,
    `meshability` or `after` (the repair report's own key)."""
    if not isinstance(report, dict):
        return None
    for where in (report, report.get("counts"), report.get("meshability"), report.get("after")):
        if isinstance(where, dict) and all(k in where for k in COUNT_KEYS[:2]):
            return {k: where.get(k) for k in COUNT_KEYS}
    return None


def outcome(repair, check):
    """One case: the status of the repair, the counts used and where they come from, and whether
    the check of the written file agrees with the repair's report (None when it did not run)."""
    report = repair.get("report") or {}
    reported = counts_in(report.get("after")) if repair.get("status") == "ok" else None
    checked = counts_in(check.get("report")) if check and check.get("status") == "ok" else None
    counts, source = (checked, "check") if checked else (reported, "repair report")
    agrees = None if checked is None or reported is None else all(checked[k] == reported[k] for k in COUNT_KEYS)
    # The one-ring test of the written file (`check --one-ring`, docs/meshability.md): locally
    # meshable at vertices when no edge is non-meshable and every tested vertex passed.
    one_ring = (check.get("report") or {}).get("one_ring") if check and check.get("status") == "ok" else None
    return {
        "status": repair.get("status"),
        "check_status": check.get("status") if check else None,
        "counts": counts,
        "counts_from": source if counts else None,
        "check_agrees": agrees,
        "edge_meshable": bool(counts) and counts["non_meshable_edges"] == 0,
        "vertex_meshable": bool(counts) and counts["non_meshable_edges"] == 0 and counts["non_meshable_vertices"] == 0,
        "one_ring_meshable": None if one_ring is None or not counts else
                             counts["non_meshable_edges"] == 0 and one_ring.get("failed") == 0,
        "left": left_in(check.get("report") if checked else None, report),
        "seconds": repair.get("seconds"),
        "cpu_seconds": repair.get("cpu_seconds"),
        "node_tables": node_tables_in(check),
        "scaled_jacobian": scaled_jacobian_in(report),
    }


def scaled_jacobian_in(report):
    """Min and mean scaled Jacobian of the repaired tet mesh (`tet_quality.after` of the repair
    report, thesis Table 7.1), or None."""
    q = ((report or {}).get("tet_quality") or {}).get("after")
    return None if not q else {"min": q.get("min_scaled_jacobian"), "mean": q.get("mean_scaled_jacobian")}


def scaled_jacobian_cell(q):
    return "-" if not q else "%.2f / %.3f" % (q["min"], q["mean"])


def node_tables_in(check):
    """With `check_args: --max-hexahedra N` (or valence options): the node classes against the larger
    table, and the one-ring verdicts per class, without the per-node list."""
    t = (check.get("report") or {}).get("node_tables") if check and check.get("status") == "ok" else None
    return None if not t else {"bounds": t.get("bounds"), "counts": t.get("counts"), "one_ring": t.get("one_ring"),
                               "none_by_miss": t.get("none_by_miss")}


def node_tables_total(cases):
    """The node classes summed over the cases that have them; None when none has."""
    tables = [c["node_tables"] for c in cases if c.get("node_tables")]
    if not tables:
        return None
    total = {"meshes": len(tables), "bounds": tables[0]["bounds"], "counts": {}, "one_ring": {}, "none_by_miss": {}}
    for t in tables:
        for k, v in (t.get("none_by_miss") or {}).items():
            r = total["none_by_miss"].setdefault(k, {"nodes": 0, "one_ring_passed": 0, "one_ring_failed": 0})
            for field in r:
                r[field] += v.get(field, 0)
        for k, v in (t.get("counts") or {}).items():
            total["counts"][k] = total["counts"].get(k, 0) + v
        for k, v in (t.get("one_ring") or {}).items():
            r = total["one_ring"].setdefault(k, {"passed": 0, "failed": 0})
            r["passed"] += v.get("passed", 0)
            r["failed"] += v.get("failed", 0)
    return total
def left_in(check_report, repair_report):
    """The non-meshable vertices left by category (core/repair/defect_categories.h): the check's
    `categories`, else the repair report's `after_categories`; None when neither has them."""
    for where in ((check_report or {}).get("categories"), (repair_report or {}).get("after_categories")):
        if isinstance(where, dict):
            return where
    return None


def left_totals(cases):
    """Per category: the vertices left over all cases and the cases where some are left."""
    out = {}
    for c in cases:
        for k, n in (c.get("left") or {}).items():
            t = out.setdefault(k, {"vertices": 0, "meshes": 0})
            t["vertices"] += n
            t["meshes"] += n > 0
    return out


def by_key(records, keys):
    out = {}
    for path in records:
        r = load(path)
        out[tuple(str(r.get(k)) for k in keys)] = r
    return out


def category(mesh):
    """(model set, variant) of a HexMe name such as s12b_cube_rounded_1: ('s', 'b')."""
    m = NAME.match(mesh)
    return (m.group(1), m.group(3)) if m else ("?", "?")


def share(cases, key):
    n = len(cases)
    k = sum(1 for c in cases if c[key])
    return {"meshable": k, "of": n, "share": round(k / n, 4) if n else None}


def percentile(xs, p):
    """Nearest-rank percentile of a non-empty list."""
    xs = sorted(xs)
    return xs[max(0, min(len(xs) - 1, math.ceil(p / 100 * len(xs)) - 1))]


def time_stats(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return None
    return {"total": round(sum(xs), 2), "p50": percentile(xs, 50), "p90": percentile(xs, 90), "max": max(xs)}


def meshing(records):
    """The gmsh jobs of a HexMe checkout: gmsh's version(s), how many made a mesh, the others."""
    if not records:
        return None
    recs = [load(p) for p in records]
    ok = [r for r in recs if r.get("status") == "ok"]
    versions = sorted({(r.get("report") or {}).get("gmsh") for r in ok} - {None})
    failed = [{"mesh": r.get("mesh"), "status": r.get("status"), "why": last_line(r.get("stderr_tail"))}
              for r in recs if r.get("status") != "ok"]
    return {"gmsh": versions, "meshes": len(recs), "meshed": len(ok), "failed": sorted(failed, key=lambda f: f["mesh"])}


def last_line(text):
    lines = [line for line in (text or "").splitlines() if line.strip()]
    return lines[-1] if lines else ""


def evaluation(repairs, checks, field, meshes=(), pictures=(), params=()):
    rep = by_key(repairs, ("mesh", "method"))
    prm = by_key(params, ("mesh", "method"))
    chk = by_key(checks, ("mesh", "method"))
    pic = by_key(pictures, ("mesh", "method"))
    methods = list(dict.fromkeys(k[1] for k in rep))
    meshes_made, meshes = meshes, sorted(dict.fromkeys(k[0] for k in rep))
    per_mesh, summary, categories = [], {}, {}
    for method in methods:
        cases = []
        for mesh in meshes:
            r = rep.get((mesh, method))
            if r is None:
                continue
            c = outcome(r, chk.get((mesh, method)))
            c["param"] = seamless_column.outcome(prm.get((mesh, method)))
            p = pic.get((mesh, method))
            c.update({"mesh": mesh, "method": method, "tetrahedra": (r.get("report") or {}).get("tetrahedra"),
                      "picture": "pictures/%s/%s.png" % (mesh, method) if p and p.get("status") == "ok" else None})
            cases.append(c)
        per_mesh += cases
        statuses = {}
        for c in cases:
            statuses[c["status"]] = statuses.get(c["status"], 0) + 1
        summary[method] = {
            "meshes": len(cases),
            "statuses": statuses,
            "edges": share(cases, "edge_meshable"),
            "vertices": share(cases, "vertex_meshable"),
            "vertices_one_ring": share([c for c in cases if c["one_ring_meshable"] is not None], "one_ring_meshable"),
            "node_tables": node_tables_total(cases),
            "counts_from_check": sum(1 for c in cases if c["counts_from"] == "check"),
            "check_disagrees": sum(1 for c in cases if c["check_agrees"] is False),
            "seconds": time_stats([c["seconds"] for c in cases]),
            "cpu_seconds": time_stats([c["cpu_seconds"] for c in cases]),
            "left": left_totals(cases),
            "seamless": seamless_column.summary(cases),
        }
        groups = {}
        for c in cases:
            model, variant = category(c["mesh"])
            groups.setdefault("variant " + variant, []).append(c)
            groups.setdefault("models " + model, []).append(c)
        categories[method] = {
            g: {"edges": share(cs, "edge_meshable"), "vertices": share(cs, "vertex_meshable")}
            for g, cs in sorted(groups.items())
        }
    return {"field": field, "meshes": len(meshes), "meshing": meshing(meshes_made), "methods": summary,
            "categories": categories, "thesis": THESIS, "per_mesh": per_mesh}


def pct(x):
    return "-" if x is None else "%.1f%%" % (100 * x)


def thesis_cell(kind, method):
    t = THESIS[kind].get(THESIS_METHOD.get(method))
    return "-" if t is None else "%d/%d (%s)" % (t, THESIS["models"], pct(t / THESIS["models"]))


def evaluation_md(s):
    lines = ["# Evaluation summary", "",
             "%d meshes, fields: %s. Locally meshable at edges: no non-meshable edge; at vertices: no non-meshable "
             "edge or vertex (core/repair/check/meshability.h). Thesis figures: Fig. 7.17, of 189 HexMe models, from "
             "feature-aligned fields ([RSL16]); `full` and `thesis` are both set beside the thesis's method." %
             (s["meshes"], s["field"]), ""]
    if s.get("meshing"):
        g = s["meshing"]
        lines += ["Meshes made from a HexMe checkout by gmsh %s (`workflow/scripts/hexme_mesh.py`): %d of %d meshed." %
                  (", ".join(g["gmsh"]) or "(no run succeeded)", g["meshed"], g["meshes"]), ""]
        lines += ["- %s: gmsh job %s: %s" % (f["mesh"], f["status"], f["why"] or "-") for f in g["failed"]]
        lines += [""] if g["failed"] else []
    seam_head, seam_rule = seamless_column.header_cells()
    lines += [
             "| method | meshes | jobs ok | edges meshable | thesis | vertices meshable | vertices meshable (one-ring) | "
             "thesis | counts from check | check disagrees | wall total / p50 / max (s) | CPU total (s) |" + seam_head,
             "|---|---|---|---|---|---|---|---|---|---|---|---|" + seam_rule]
    for m, r in s["methods"].items():
        t = r["seconds"] or {"total": 0, "p50": 0, "max": 0}
        cpu = "-" if not r.get("cpu_seconds") else "%.0f" % r["cpu_seconds"]["total"]
        one = r.get("vertices_one_ring") or {"meshable": 0, "of": 0, "share": None}
        lines.append("| %s | %d | %d | %d (%s) | %s | %d (%s) | %d of %d (%s) | %s | %d | %d | %.0f / %.1f / %.1f | %s |" % (
            m, r["meshes"], r["statuses"].get("ok", 0), r["edges"]["meshable"], pct(r["edges"]["share"]),
            thesis_cell("edges", m), r["vertices"]["meshable"], pct(r["vertices"]["share"]), one["meshable"],
            one["of"], pct(one["share"]), thesis_cell("vertices", m),
            r["counts_from_check"], r["check_disagrees"], t["total"], t["p50"], t["max"], cpu) +
            seamless_column.row_cells(r.get("seamless"), THESIS_METHOD.get(m), THESIS["models"]))
    lines += seamless_column.section(s["methods"])
    tables = [(m, r["node_tables"]) for m, r in s["methods"].items() if r.get("node_tables")]
    if tables:
        lines += ["", "## Nodes against a larger vertex-type table (docs/meshability.md)", "",
                  "Per method, summed over the checks: nodes typed by the standard tables, only by the larger table, by "
                  "neither, and defect nodes (zipper, turning point, compound); the one-ring test's verdicts on the "
                  "tested nodes of each class (passed / failed).", "",
                  "| method | meshes | bounds (D; B; H) | standard | wider only | none | defect | one-ring: standard | "
                  "wider only | none |", "|---|---|---|---|---|---|---|---|---|---|"]
        for m, t in tables:
            b, c, o = t["bounds"] or {}, t["counts"], t["one_ring"]
            ring = ["%d / %d" % (o[k]["passed"], o[k]["failed"]) if k in o else "-" for k in ("standard", "wider_only", "none")]
            lines.append("| %s | %d | %s; %s; %s | %d | %d | %d | %d | %s |" % (
                m, t["meshes"], b.get("interior_valences"), b.get("boundary_valences"), b.get("max_hexahedra"),
                c.get("standard", 0), c.get("wider_only", 0), c.get("none", 0), c.get("defect", 0), " | ".join(ring)))
        for m, t in tables:
            why = t.get("none_by_miss") or {}
            if why:
                lines.append("")
                lines.append("%s, the `none` nodes by why the larger table has no type (docs/meshability.md, \"Why a node "
                             "has no type\"; nodes, one-ring passed / failed): " % m + "; ".join(
                                 "%s %d (%d / %d)" % (k, v["nodes"], v["one_ring_passed"], v["one_ring_failed"])
                                 for k, v in sorted(why.items())) + ".")
    lines += ["", "## By category (variant c/u/b, model set s/n; Fig. 7.20's categories)", "",
              "| method | category | meshes | edges meshable | vertices meshable |", "|---|---|---|---|---|"]
    for m, groups in s["categories"].items():
        for g, r in groups.items():
            lines.append("| %s | %s | %d | %d (%s) | %d (%s) |" % (
                m, g, r["edges"]["of"], r["edges"]["meshable"], pct(r["edges"]["share"]), r["vertices"]["meshable"],
                pct(r["vertices"]["share"])))
    keys = list(dict.fromkeys(k for r in s["methods"].values() for k in r.get("left") or {}))
    if keys:
        lines += ["", "## What is left, by category (core/repair/defect_categories.h)", "",
                  "Non-meshable vertices left in all meshes (meshes with any); `unmatched_arc_end` and "
                  "`unmatched_boundary_arc` are parts of the boundary unmatched ones, `constrained_polar` (vertices with a constrained polar sector) is not "
                  "counted by the check.", "",
                  "| method | " + " | ".join(keys) + " |", "|---|" + "---|" * len(keys)]
        for m, r in s["methods"].items():
            left = r.get("left") or {}
            lines.append("| %s | " % m + " | ".join(
                "%d (%d)" % (left[k]["vertices"], left[k]["meshes"]) if k in left else "-" for k in keys) + " |")
    failed = [c for c in s["per_mesh"] if c["status"] != "ok"]
    if failed:
        lines += ["", "## Jobs that did not succeed", ""]
        lines += ["- %s %s: %s" % (c["mesh"], c["method"], c["status"]) for c in failed]
    lines += ["", "## Per mesh", "", "Pictures: the singularity graph of the aligned field and after the method "
              "(thesis Fig. 7.18; -1/4 green, +1/4 blue, non-meshable black, invalid nodes red, features grey).", "",
              "| mesh | method | status | edges / vertices left | vertices left by category | wall s | CPU s | "
              "scaled Jacobian min / mean (thesis Table 7.1: 0.04-0.31 / 0.93-0.98) | graph | seamless map |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for c in sorted(s["per_mesh"], key=lambda c: (c["mesh"], c["method"])):
        left = "-" if not c["counts"] else "%d / %d" % (c["counts"]["non_meshable_edges"],
                                                       c["counts"]["non_meshable_vertices"])
        held = ", ".join("%s %d" % (k, n) for k, n in (c.get("left") or {}).items() if n) or "-"
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c["mesh"], c["method"], c["status"], left, held, "-" if c["seconds"] is None else "%.1f" % c["seconds"],
            "-" if c.get("cpu_seconds") is None else "%.1f" % c["cpu_seconds"], scaled_jacobian_cell(c.get("scaled_jacobian")),
            "[before / after](%s)" % c["picture"] if c.get("picture") else "-") +
            " %s |" % seamless_column.cell(c.get("param")))
    return "\n".join(lines) + "\n"


def save(fig, prefix, name):
    for ext in ("svg", "png"):
        fig.savefig("%s_%s.%s" % (prefix, name, ext), dpi=120 if ext == "png" else None, bbox_inches="tight")


def evaluation_plots(s, prefix):
    """The three plots; a plot that cannot be drawn is replaced by one saying why, so that every
    output exists. Returns the reasons, for summary.md."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    problems = []
    for name, plot in (("meshability", meshability_plot), ("categories", categories_plot), ("time", time_plot)):
        fig, ax = plt.subplots(figsize=(7, 3.5))
        try:
            plot(s, ax)
        except Exception as e:  # noqa: BLE001 -- a plot must never cost the summary
            problems.append("%s plot: %s" % (name, e))
            fig.clf()
            fig.text(0.5, 0.5, "no %s plot: %s" % (name, e), ha="center", wrap=True)
        save(fig, prefix, name)
        plt.close(fig)
    return problems


def meshability_plot(s, ax):
    methods = list(s["methods"])
    width = 0.2
    for i, kind in enumerate(("edges", "vertices")):
        xs = [j + (2 * i - 1.5) * width for j in range(len(methods))]
        ax.bar(xs, [100 * (s["methods"][m][kind]["share"] or 0) for m in methods], width, label="ours, " + kind)
        ref = [THESIS[kind].get(THESIS_METHOD.get(m)) for m in methods]
        ax.bar([x + width for x in xs], [100 * r / THESIS["models"] if r is not None else 0 for r in ref], width,
               hatch="//", fill=False, label="thesis, " + kind)
    ax.set_xticks(range(len(methods)), methods)
    ax.set_ylabel("meshes locally meshable (%)")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=7, ncol=2)


def categories_plot(s, ax):
    methods = list(s["methods"])
    groups = sorted({g for m in methods for g in s["categories"][m]})
    width = 0.8 / max(1, len(methods))
    for i, m in enumerate(methods):
        vals = [100 * (s["categories"][m].get(g, {}).get("vertices", {}).get("share") or 0) for g in groups]
        ax.bar([j + i * width for j in range(len(groups))], vals, width, label=m)
    ax.set_xticks([j + 0.4 - width / 2 for j in range(len(groups))], groups)
    ax.set_ylabel("locally meshable at vertices (%)")
    ax.set_ylim(0, 105)
    if methods:
        ax.legend(fontsize=7)


def time_plot(s, ax):
    """Repair time over size, of the jobs that ran (log-log; linear axes and a note when none did)."""
    drawn = 0
    for m in s["methods"]:
        cs = [c for c in s["per_mesh"] if c["method"] == m and c["status"] == "ok" and c["seconds"] is not None
              and c["tetrahedra"]]
        if cs:
            ax.scatter([c["tetrahedra"] for c in cs], [max(c["seconds"], 1e-3) for c in cs], s=10, label=m)
            drawn += len(cs)
    if drawn:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no repair job succeeded", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("repair job time (s)")


def stress(repairs, checks):
    chk = {}
    for path in checks:
        chk[path[: -len(".check.json")] + ".json"] = load(path)
    sizes, failures = {}, []
    for path in repairs:
        r = load(path)
        c = outcome(r, chk.get(path))
        c.update({"cell_size": r.get("cell_size"), "seed": r.get("seed")})
        sizes.setdefault(str(r.get("cell_size")), []).append(c)
        why = []
        if c["status"] != "ok":
            why.append(c["status"])
        elif not c["vertex_meshable"]:
            why.append("not locally meshable")
        if c["check_agrees"] is False:
            why.append("counts differ from a fresh check of the written file")
        if why:
            failures.append("# %s: %s\n%s && %s" % (path, ", ".join(why), r.get("mesh_command", "true"),
                                                   shlex.join(r.get("command", []))))
    out = {"sizes": {}, "failures": len(failures)}
    for h, cs in sorted(sizes.items()):
        out["sizes"][h] = {
            "cases": len(cs),
            "jobs_ok": sum(1 for c in cs if c["status"] == "ok"),
            "locally_meshable": share(cs, "vertex_meshable"),
            "checked_against_file": sum(1 for c in cs if c["check_agrees"] is not None),
            "check_disagrees": sum(1 for c in cs if c["check_agrees"] is False),
            "seconds": time_stats([c["seconds"] for c in cs]),
        }
    return out, failures


def stress_md(s):
    lines = ["# Stress summary: uniform random fields on CGAL balls (thesis 7.6.2, Fig. 7.19)", "",
             "Mesh and field valid: a job is `ok` only when the repair's own validation passed. Checked against "
             "the file: cases whose final counts were compared with `hexable check` of the written file.", "",
             "| cell size | cases | jobs ok | locally meshable | checked against the file | disagree | "
             "time p50 / p90 / max (s) |", "|---|---|---|---|---|---|---|"]
    for h, r in s["sizes"].items():
        t = r["seconds"] or {"p50": 0, "p90": 0, "max": 0}
        lines.append("| %s | %d | %d | %d (%s) | %d | %d | %.1f / %.1f / %.1f |" % (
            h, r["cases"], r["jobs_ok"], r["locally_meshable"]["meshable"], pct(r["locally_meshable"]["share"]),
            r["checked_against_file"], r["check_disagrees"], t["p50"], t["p90"], t["max"]))
    lines += ["", "%d failing cases, replayable from failures.txt." % s["failures"]]
    return "\n".join(lines) + "\n"


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=("evaluation", "stress"))
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--field", default="")
    ap.add_argument("--failures", default="")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--repairs", nargs="*", default=[])
    ap.add_argument("--checks", nargs="*", default=[])
    ap.add_argument("--meshes", nargs="*", default=[])
    ap.add_argument("--pictures", nargs="*", default=[])
    ap.add_argument("--params", nargs="*", default=[])
    a = ap.parse_args(argv)
    if a.kind == "evaluation":
        s = evaluation(a.repairs, a.checks, a.field, a.meshes, a.pictures, a.params)
        write_summary(a.prefix, s, evaluation_md(s))
        if not a.no_plots:
            problems = evaluation_plots(s, a.prefix)
            if problems:
                s["plot_problems"] = problems
                write_summary(a.prefix, s, evaluation_md(s) + "\n## Plots not drawn\n\n" +
                              "".join("- %s\n" % p for p in problems))
    else:
        s, failures = stress(a.repairs, a.checks)
        with open(a.failures, "w") as f:
            f.write("".join(line + "\n" for line in failures))
        write_summary(a.prefix, s, stress_md(s))
    return 0


def write_summary(prefix, s, md):
    with open(prefix + ".json", "w") as f:
        json.dump(s, f, indent=1)
    with open(prefix + ".md", "w") as f:
        f.write(md)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
