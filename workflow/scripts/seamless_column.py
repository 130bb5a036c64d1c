"""The "valid seamless map" column of the evaluation (thesis 7.6.1, Fig. 7.17, third bar; 7.5.1).

Per mesh and method the `param` job's record (`hexable param REPAIRED.vtk --json`, run by
run_job.py): a map is valid when the job succeeded and its report says `valid` (locally
injective, conforming, aligned, the field's edge indices reproduced; docs/seamless_map.md).
Every other outcome counts as not valid, and is told apart: `not_attempted` (the check of the
repaired file found it not locally meshable at edges: a valid seamless map induces a hex mesh
about every edge, so such a field has none), `timeout` (the `param_seconds` limit), `failed`,
`skipped` (the repair did not succeed), and, of the maps computed, which validity test failed.
A map found only on a red refinement of the repaired mesh (`--refine`, thesis 7.4.3) is valid and
counted apart too.
"""

# Thesis 7.6.1 (Fig. 7.17; lines 1487, 1497): valid seamless maps of the 189 HexMe models; the
# baselines' fields parametrised by [NRP11].
THESIS_VALID = {"thesis": 109, "llx12": 4, "jhw14": 4}
TESTS = ("injective", "conforming", "aligned", "topology_reproduced")


def outcome(record):
    """One case: `valid`, `invalid` (with the tests that failed), or the job's status; None when
    the run had no param job."""
    if record is None:
        return None
    status = record.get("status")
    report = record.get("report") or {}
    out = {"status": status, "cpu_seconds": record.get("cpu_seconds"), "seconds": record.get("seconds")}
    if status == "ok":
        out["status"] = "valid" if report.get("valid") is True else "invalid"
        out["failed_tests"] = [t for t in TESTS if report.get(t) is False]
        out["refinements"] = report.get("refinements", 0)
    return out


def summary(cases):
    """Over the cases of one method (each with its `param` outcome): valid maps of all meshes, the
    other outcomes counted apart, and the param CPU time."""
    params = [c["param"] for c in cases if c.get("param")]
    if not params:
        return None
    n = len(cases)
    statuses, failed, refined = {}, {}, 0
    for p in params:
        statuses[p["status"]] = statuses.get(p["status"], 0) + 1
        refined += p["status"] == "valid" and p.get("refinements", 0) > 0
        for t in p.get("failed_tests") or []:
            failed[t] = failed.get(t, 0) + 1
    valid = statuses.get("valid", 0)
    cpu = [p["cpu_seconds"] for p in params if p.get("cpu_seconds") is not None]
    return {"valid": valid, "of": n, "share": round(valid / n, 4) if n else None, "statuses": statuses,
            "valid_refined": refined, "failed_tests": failed, "cpu_seconds_total": round(sum(cpu), 2)}


def pct(x):
    return "-" if x is None else "%.1f%%" % (100 * x)


def thesis_cell(thesis_method, models):
    t = THESIS_VALID.get(thesis_method)
    return "-" if t is None else "%d/%d (%s)" % (t, models, pct(t / models))


def header_cells():
    """The two columns appended to the method table: ours and the thesis's."""
    return " valid seamless map | thesis |", "---|---|"


def row_cells(s, thesis_method, models):
    if not s:
        return " - | %s |" % thesis_cell(thesis_method, models)
    return " %d of %d (%s) | %s |" % (s["valid"], s["of"], pct(s["share"]), thesis_cell(thesis_method, models))


def section(methods):
    """The outcomes behind the column, per method; no lines when no run had param jobs."""
    rows = [(m, r["seamless"]) for m, r in methods.items() if r.get("seamless")]
    if not rows:
        return []
    lines = ["", "## Seamless map (`hexable param`, thesis 7.5.1; docs/seamless_map.md)", "",
             "Valid: locally injective, conforming, aligned, every edge index reproduced. Not attempted: the check "
             "found the repaired field not locally meshable at edges (a valid seamless map induces a hex mesh "
             "about every edge, so there is none); counted as not valid, as are time-outs (`param_seconds`). "
             "Valid after refinement: valid only on the red refinement of the repaired mesh (`param_args`).", "",
             "| method | valid | of them after refinement | invalid | not attempted (not locally meshable) | timeout | "
             "failed | skipped | invalid by test | param CPU total (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for m, s in rows:
        st = s["statuses"]
        tests = ", ".join("%s %d" % (t, k) for t, k in sorted(s["failed_tests"].items())) or "-"
        lines.append("| %s | %d | %d | %d | %d | %d | %d | %d | %s | %.1f |" % (
            m, st.get("valid", 0), s.get("valid_refined", 0), st.get("invalid", 0), st.get("not_attempted", 0),
            st.get("timeout", 0), st.get("failed", 0), st.get("skipped", 0), tests, s["cpu_seconds_total"]))
    return lines


def cell(p):
    """The per-mesh column."""
    if not p:
        return "-"
    if p["status"] == "invalid":
        return "invalid (%s)" % (", ".join("not " + t.replace("_", " ") for t in p["failed_tests"]) or "?")
    if p["status"] == "not_attempted":
        return "not attempted (not locally meshable)"
    if p["status"] == "valid" and p.get("refinements", 0) > 0:
        return "valid (mesh refined %d x)" % p["refinements"]
    return p["status"]
