"""End-to-end tests of workflow/Snakefile on two tiny meshes (ctest `workflow.dry`,
`workflow.evaluation`, `workflow.stress`, `workflow.all_fail`).

The meshes are CGAL balls and tori made by `hexable mesh`, named as HexMe meshes so that the
categories are read; fields are feature-aligned (`field: aligned`, `hexable smooth`), as in the
evaluation. `all_fail` gives it two files that are no meshes: every job fails or is skipped, and
the summary must still be written. Usage: test_workflow.py HEXABLE {dry|evaluation|stress|all_fail}
"""
import json
import os
import subprocess
import sys
import tempfile

SNAKEFILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "Snakefile")
METHODS = ["full", "thesis", "llx12", "jhw14"]


def sh(cmd, cwd):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("command failed (%d): %s\n%s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-3000:], p.stderr[-3000:]))
    return p.stdout + p.stderr


def expect(ok, what):
    if not ok:
        sys.exit("workflow test: " + what)


def setup(hexable, d, broken=False):
    os.makedirs(os.path.join(d, "meshes"))
    if broken:
        for name in ("s90u_ball", "n90b_torus"):
            with open(os.path.join(d, "meshes", name + ".vtk"), "w") as f:
                f.write("# vtk DataFile Version 2.0\nnot a mesh\nASCII\nDATASET POLYDATA\n")
    else:
        sh([hexable, "mesh", "ball", "--cell-size", "0.6", "-o", "meshes/s90u_ball.vtk"], d)
        sh([hexable, "mesh", "torus", "--cell-size", "0.5", "-o", "meshes/n90b_torus.vtk"], d)
    with open(os.path.join(d, "test.yaml"), "w") as f:
        json.dump({"meshes": "meshes", "out": "out", "hexable": hexable, "field": "aligned",
                   "methods": METHODS, "check": "auto", "hexme": "", "select": "*", "pictures": True,
                   "param": True, "param_seconds": 120,
                   "limits": {k: {"minutes": 5, "mem_mb": 4000}
                              for k in ("field", "repair", "check", "mesh", "gmsh", "picture", "param")},
                   "stress": {"cell_sizes": [0.6], "seed_first": 1, "seed_count": 2, "method": "full"}}, f)


def snakemake(d, *args):
    return sh(["snakemake", "-s", SNAKEFILE, "--cores", "1", *args, "--configfile", "test.yaml"], d)


def load(d, path):
    with open(os.path.join(d, path)) as f:
        return json.load(f)


def dry(d):
    out = snakemake(d, "-n", "all", "stress")
    # Per mesh and method one repair and one check job, one summary; per seed one of each, a ball.
    for rule, n in (("repair", 8), ("check", 8), ("field_check", 2), ("picture", 8), ("param", 8), ("summary", 1), ("ball", 1), ("stress_repair", 2),
                    ("stress_check", 2), ("stress_summary", 1)):
        expect(("rule %s:" % rule) in out and out.count("rule %s:" % rule) == n,
               "dry run: expected %d jobs of rule %s\n%s" % (n, rule, out[-2000:]))


def evaluation(d):
    snakemake(d, "all")
    s = load(d, "out/summary.json")
    expect(s["meshes"] == 2, "summary: %d meshes, not 2" % s["meshes"])
    expect(sorted(s["methods"]) == sorted(METHODS), "summary: methods %s" % list(s["methods"]))
    for m, r in s["methods"].items():
        expect(r["meshes"] == 2 and r["statuses"].get("ok") == 2, "summary: %s jobs %s" % (m, r["statuses"]))
    for mesh in ("s90u_ball", "n90b_torus"):
        field = load(d, "out/field/%s.json" % mesh)
        expect(field["status"] == "ok" and field["report"]["tetrahedra"] > 0, "field job of %s: %s" % (mesh, field))
    for m in METHODS:
        rec = load(d, "out/repair/s90u_ball/%s.json" % m)
        expect(rec["report"]["frames"] == "file", "repair of %s did not start from the aligned field file" % m)
        expect(rec["report"]["method"] == m, "repair record of %s names %s" % (m, rec["report"]["method"]))
        expect(os.path.getsize(os.path.join(d, "out/repair/s90u_ball/%s.vtk" % m)) > 0, "no repaired file for " + m)
    for plot in ("meshability", "categories", "time"):
        for ext in ("svg", "png"):
            expect(os.path.getsize(os.path.join(d, "out/summary_%s.%s" % (plot, ext))) > 0, "no plot %s.%s" % (plot, ext))
    md = open(os.path.join(d, "out/summary.md")).read()
    expect("189/189" in md and "| full | variant b |" in md, "summary.md: no thesis figure or category table")
    # A picture per mesh and method, each linked from its row; its graph files drawn from the checks.
    for mesh in ("s90u_ball", "n90b_torus"):
        for m in METHODS:
            png = "pictures/%s/%s.png" % (mesh, m)
            with open(os.path.join(d, "out", png), "rb") as f:
                expect(f.read(8) == b"\x89PNG\r\n\x1a\n", "no picture " + png)
            expect("[before / after](%s)" % png in md, "summary.md does not link " + png)
        graph = open(os.path.join(d, "out/check/%s/field.graph.vtk" % mesh)).read()
        expect("SCALARS part" in graph, "the field's graph file has no `part` array")
    seamless(d, s, md)
    # Nothing is recomputed when nothing changed.
    again = snakemake(d, "-n", "all")
    expect("Nothing to be done" in again, "a second run would recompute:\n" + again[-1500:])


def seamless(d, s, md):
    """The param job of every repair: attempted exactly where the check of the file has no
    non-meshable edge, its map file written, and the summary's column counting the valid reports."""
    ran, valid = 0, {m: 0 for m in METHODS}
    for mesh in ("s90u_ball", "n90b_torus"):
        for m in METHODS:
            rec = load(d, "out/param/%s/%s.json" % (mesh, m))
            edges = load(d, "out/check/%s/%s.json" % (mesh, m))["report"]["counts"]["non_meshable_edges"]
            expect(rec["status"] == ("not_attempted" if edges else "ok"), "param %s %s: %s (check: %d non-meshable edges)"
                   % (mesh, m, rec["status"], edges))
            if rec["status"] == "ok":
                ran += 1
                valid[m] += rec["report"]["valid"] is True
                expect(rec["report"]["tetrahedra"] > 0, "param report of %s %s has no tetrahedra" % (mesh, m))
                with open(os.path.join(d, "out/param/%s/%s.vtk" % (mesh, m))) as f:
                    expect("u" in f.read().split(), "the map of %s %s has no u" % (mesh, m))
    expect(ran >= 4, "only %d param jobs ran (floor 4)" % ran)
    for m in METHODS:
        expect(s["methods"][m]["seamless"]["valid"] == valid[m], "summary: %s valid maps %s, records %d"
               % (m, s["methods"][m]["seamless"], valid[m]))
    expect("valid seamless map" in md and "109/189" in md and "4/189" in md, "summary.md: no seamless-map column")


def stress(d):
    snakemake(d, "stress")
    s = load(d, "out/stress_summary.json")
    expect(s["sizes"]["0.6"]["cases"] == 2, "stress: %s" % s["sizes"])
    expect(os.path.exists(os.path.join(d, "out/failures.txt")), "no failures.txt")
    failures = open(os.path.join(d, "out/failures.txt")).read().count("\n") // 2
    meshable = s["sizes"]["0.6"]["locally_meshable"]["meshable"]
    expect(failures == s["failures"] == 2 - meshable, "failures.txt has %d cases, summary %d" % (failures, s["failures"]))


def all_fail(d):
    snakemake(d, "all")
    s = load(d, "out/summary.json")
    for m, r in s["methods"].items():
        expect(r["statuses"] == {"skipped": 2}, "summary: %s jobs %s, not 2 skipped" % (m, r["statuses"]))
    expect("plot_problems" not in s, "plots not drawn: %s" % s.get("plot_problems"))
    for plot in ("meshability", "categories", "time"):
        for ext in ("svg", "png"):
            expect(os.path.getsize(os.path.join(d, "out/summary_%s.%s" % (plot, ext))) > 0, "no plot %s.%s" % (plot, ext))
    md = open(os.path.join(d, "out/summary.md")).read()
    for mesh in ("s90u_ball", "n90b_torus"):
        expect(load(d, "out/field/%s.json" % mesh)["status"] == "failed", "the field job of %s did not fail" % mesh)
        for m in METHODS:
            expect("- %s %s: skipped" % (mesh, m) in md, "summary.md does not list %s %s" % (mesh, m))


def main(argv):
    hexable, kind = os.path.abspath(argv[0]), argv[1]
    with tempfile.TemporaryDirectory(prefix="hexable_workflow_") as d:
        setup(hexable, d, broken=kind == "all_fail")
        {"dry": dry, "evaluation": evaluation, "stress": stress, "all_fail": all_fail}[kind](d)
    print("workflow test %s: ok" % kind)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
