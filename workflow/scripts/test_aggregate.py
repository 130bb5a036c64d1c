"""Unit test of aggregate.py and run_job.py on hand-written records (ctest `workflow.aggregate`)."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import aggregate  # noqa: E402
import run_job  # noqa: E402


def counts(edges, vertices):
    return {"non_meshable_edges": edges, "non_meshable_vertices": vertices, "zipper_nodes": 0, "compound_edges": 0}


def repair(mesh, method, status, edges=0, vertices=0, seconds=1.0):
    report = {"tetrahedra": 100, "after": counts(edges, vertices)} if status == "ok" else None
    return {"mesh": mesh, "method": method, "status": status, "exit_status": 0 if status == "ok" else 1,
            "seconds": seconds, "stderr_tail": "", "command": ["hexable", "repair", mesh], "report": report}


class Aggregation(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, obj):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            json.dump(obj, f)
        return path

    def test_shares_per_method_and_category_and_the_thesis_beside(self):
        repairs = [
            self.write("a.json", repair("s01b_cube", "full", "ok", seconds=2.0)),
            self.write("b.json", repair("s02u_prism", "full", "ok", edges=0, vertices=3, seconds=4.0)),
            self.write("c.json", repair("n01c_cross", "full", "timeout", seconds=9.0)),
            self.write("d.json", repair("s01b_cube", "llx12", "ok", edges=2, vertices=5)),
        ]
        s = aggregate.evaluation(repairs, [], "smooth-random")
        full = s["methods"]["full"]
        self.assertEqual(full["meshes"], 3)
        self.assertEqual(full["statuses"], {"ok": 2, "timeout": 1})
        self.assertEqual(full["edges"], {"meshable": 2, "of": 3, "share": 0.6667})
        self.assertEqual(full["vertices"]["meshable"], 1)  # a timed-out job is not meshable
        self.assertEqual(full["seconds"]["total"], 15.0)
        self.assertEqual(full["seconds"]["max"], 9.0)
        self.assertEqual(s["methods"]["llx12"]["edges"]["meshable"], 0)
        cat = s["categories"]["full"]
        self.assertEqual(cat["variant b"]["vertices"], {"meshable": 1, "of": 1, "share": 1.0})
        self.assertEqual(cat["variant u"]["vertices"]["meshable"], 0)
        self.assertEqual(cat["models n"]["edges"]["of"], 1)
        md = aggregate.evaluation_md(s)
        self.assertIn("189/189", md)  # the thesis's edge figure beside `full`
        self.assertIn("14/189", md)  # [LLX+12] at vertices
        self.assertIn("n01c_cross full: timeout", md)

    def test_the_scaled_jacobian_of_the_repaired_mesh_per_mesh(self):
        r = repair("s01b_cube", "thesis", "ok")
        r["report"]["tet_quality"] = {"after": {"min_scaled_jacobian": 0.1234, "mean_scaled_jacobian": 0.9567}}
        s = aggregate.evaluation([self.write("q.json", r), self.write("p.json", repair("s02u_prism", "thesis", "ok"))],
                                 [], "aligned")
        q = {c["mesh"]: c["scaled_jacobian"] for c in s["per_mesh"]}
        self.assertEqual(q["s01b_cube"], {"min": 0.1234, "mean": 0.9567})
        self.assertIsNone(q["s02u_prism"])
        md = aggregate.evaluation_md(s)
        self.assertIn("| 0.12 / 0.957 |", md)
        self.assertIn("thesis Table 7.1: 0.04-0.31 / 0.93-0.98", md)

    def test_counts_come_from_the_check_of_the_file_when_it_ran(self):
        rep = self.write("r.json", repair("s01b_cube", "full", "ok", edges=0, vertices=0))
        chk = self.write("c.json", {"mesh": "s01b_cube", "method": "full", "status": "ok",
                                    "report": {"counts": counts(0, 2)}})
        s = aggregate.evaluation([rep], [chk], "aligned")
        self.assertEqual(s["methods"]["full"]["counts_from_check"], 1)
        self.assertEqual(s["methods"]["full"]["check_disagrees"], 1)
        self.assertEqual(s["methods"]["full"]["vertices"]["meshable"], 0)  # the file's counts win
        unavailable = self.write("u.json", {"mesh": "s01b_cube", "method": "full", "status": "unavailable"})
        s = aggregate.evaluation([rep], [unavailable], "aligned")
        self.assertEqual(s["per_mesh"][0]["counts_from"], "repair report")
        self.assertIsNone(s["per_mesh"][0]["check_agrees"])

    def test_what_is_left_by_category_from_the_check_else_the_repair(self):
        left = {"zipper": 2, "touching_arc": 1, "unmatched_curve": 0}
        a = repair("s01b_cube", "full", "ok", vertices=3)
        a["report"]["after_categories"] = {"zipper": 9, "touching_arc": 0, "unmatched_curve": 0}
        b = repair("s02u_prism", "full", "ok", vertices=1)
        b["report"]["after_categories"] = {"zipper": 0, "touching_arc": 0, "unmatched_curve": 1}
        chk = self.write("c.json", {"mesh": "s01b_cube", "method": "full", "status": "ok",
                                    "report": {"counts": counts(0, 3), "categories": left}})
        s = aggregate.evaluation([self.write("a.json", a), self.write("b.json", b)], [chk], "aligned")
        self.assertEqual(s["methods"]["full"]["left"], {"zipper": {"vertices": 2, "meshes": 1},
                                                        "touching_arc": {"vertices": 1, "meshes": 1},
                                                        "unmatched_curve": {"vertices": 1, "meshes": 1}})
        md = aggregate.evaluation_md(s)
        self.assertIn("| full | 2 (1) | 1 (1) | 1 (1) |", md)
        self.assertIn("| s01b_cube | full | ok | 0 / 3 | zipper 2, touching_arc 1 |", md)

    def test_the_one_ring_column_counts_the_checks_that_ran_it(self):
        reps = [self.write("r%d.json" % i, repair(m, "full", "ok", edges=0, vertices=0))
                for i, m in enumerate(("s01b_cube", "s02u_prism", "n01c_cross"))]
        chks = [self.write("c0.json", {"mesh": "s01b_cube", "method": "full", "status": "ok",
                                       "report": {"counts": counts(0, 0), "one_ring": {"tested": 9, "failed": 0}}}),
                self.write("c1.json", {"mesh": "s02u_prism", "method": "full", "status": "ok",
                                       "report": {"counts": counts(0, 0), "one_ring": {"tested": 9, "failed": 2}}}),
                self.write("c2.json", {"mesh": "n01c_cross", "method": "full", "status": "ok",
                                       "report": {"counts": counts(0, 0)}})]
        s = aggregate.evaluation(reps, chks, "aligned")
        self.assertEqual(s["methods"]["full"]["vertices"]["meshable"], 3)  # the table verdict
        self.assertEqual(s["methods"]["full"]["vertices_one_ring"], {"meshable": 1, "of": 2, "share": 0.5})
        self.assertIn("| 1 of 2 (50.0%) | 188/189", aggregate.evaluation_md(s))

    def test_node_classes_against_a_larger_table_are_summed_over_the_checks(self):
        reps = [self.write("r%d.json" % i, repair(m, "full", "ok")) for i, m in enumerate(("s01b_cube", "s02u_prism"))]
        bounds = {"interior_valences": [3, 4, 5], "boundary_valences": [1, 2, 3, 4], "max_hexahedra": 12}

        def tables(standard, none, passed, failed):
            return {"bounds": bounds, "counts": {"standard": standard, "wider_only": 1, "none": none, "defect": 0},
                    "one_ring": {"none": {"passed": passed, "failed": failed}}, "nodes": [{"vertex": 1}],
                    "none_by_miss": {"beyond_bounds": {"nodes": none, "one_ring_passed": passed, "one_ring_failed": failed}}}
        chks = [self.write("c%d.json" % i, {"mesh": m, "method": "full", "status": "ok",
                                            "report": {"counts": counts(0, 0), "node_tables": t}})
                for i, (m, t) in enumerate((("s01b_cube", tables(5, 2, 1, 1)), ("s02u_prism", tables(7, 1, 0, 1))))]
        s = aggregate.evaluation(reps, chks, "aligned")
        t = s["methods"]["full"]["node_tables"]
        self.assertEqual(t["meshes"], 2)
        self.assertEqual(t["counts"], {"standard": 12, "wider_only": 2, "none": 3, "defect": 0})
        self.assertEqual(t["one_ring"]["none"], {"passed": 1, "failed": 2})
        self.assertEqual(t["none_by_miss"], {"beyond_bounds": {"nodes": 3, "one_ring_passed": 1, "one_ring_failed": 2}})
        self.assertIn("full, the `none` nodes by why the larger table has no type", aggregate.evaluation_md(s))
        self.assertIn("beyond_bounds 3 (1 / 2)", aggregate.evaluation_md(s))
        self.assertNotIn("nodes", s["per_mesh"][0]["node_tables"])  # the per-node lists stay in the checks
        self.assertIn("| full | 2 | [3, 4, 5]; [1, 2, 3, 4]; 12 | 12 | 2 | 3 | 0 | - | - | 1 / 2 |",
                      aggregate.evaluation_md(s))
        plain = aggregate.evaluation(reps, [], "aligned")
        self.assertIsNone(plain["methods"]["full"]["node_tables"])
        self.assertNotIn("larger vertex-type table", aggregate.evaluation_md(plain))

    def test_the_seamless_map_column_counts_valid_reports_and_tells_the_rest_apart(self):
        meshes = ("s01b_cube", "s02u_prism", "n01c_cross", "n02c_x", "s03c_y", "s04c_w")
        reps = [self.write("r%d.json" % i, repair(m, "full", "ok")) for i, m in enumerate(meshes)]

        def param(mesh, status, **report):
            return self.write("p_%s.json" % mesh, {"mesh": mesh, "method": "full", "status": status, "cpu_seconds": 2.5,
                                                   "report": report or None})
        prms = [param("s01b_cube", "ok", valid=True, injective=True, conforming=True, topology_reproduced=True),
                param("s02u_prism", "ok", valid=False, injective=True, conforming=False, topology_reproduced=False),
                param("n01c_cross", "not_attempted"), param("n02c_x", "timeout"),
                param("s04c_w", "ok", valid=True, injective=True, conforming=True, topology_reproduced=True, refinements=1)]
        s = aggregate.evaluation(reps, [], "aligned", params=prms)  # s03c_y: no param record
        seam = s["methods"]["full"]["seamless"]
        self.assertEqual((seam["valid"], seam["of"]), (2, 6))  # of every mesh, as the thesis's 109/189
        self.assertEqual(seam["statuses"], {"valid": 2, "invalid": 1, "not_attempted": 1, "timeout": 1})
        self.assertEqual(seam["valid_refined"], 1)
        self.assertEqual(seam["failed_tests"], {"conforming": 1, "topology_reproduced": 1})
        self.assertEqual(seam["cpu_seconds_total"], 12.5)
        md = aggregate.evaluation_md(s)
        self.assertIn("| 2 of 6 (33.3%) | 109/189 (57.7%) |", md)
        self.assertIn("| full | 2 | 1 | 1 | 1 | 1 | 0 | 0 | conforming 1, topology_reproduced 1 | 12.5 |", md)
        self.assertIn("| valid (mesh refined 1 x) |", md)
        self.assertIn("| s01b_cube | full | ok | 0 / 0 | - | 1.0 | - | - | - | valid |", md)
        self.assertIn("| invalid (not conforming, not topology reproduced) |", md)
        self.assertIn("| not attempted (not locally meshable) |", md)
        llx = aggregate.evaluation([self.write("l.json", repair("s01b_cube", "llx12", "ok"))], [], "aligned")
        self.assertIsNone(llx["methods"]["llx12"]["seamless"])  # a run without param jobs
        self.assertIn("| - | 4/189 (2.1%) |", aggregate.evaluation_md(llx))

    def test_stress_keeps_every_failure_as_a_command_line(self):
        ok = repair("ball", "full", "ok")
        bad = repair("ball", "full", "ok", vertices=1)
        crash = repair("ball", "full", "failed")
        for r, seed in ((ok, 1), (bad, 2), (crash, 3)):
            r.update({"cell_size": "0.3", "seed": str(seed), "mesh_command": "hexable mesh ball -o b.vtk",
                      "command": ["hexable", "repair", "b.vtk", "--random", str(seed)]})
        paths = [self.write("seed%d.json" % i, r) for i, r in enumerate((ok, bad, crash))]
        s, failures = aggregate.stress(paths, [])
        self.assertEqual(s["sizes"]["0.3"]["cases"], 3)
        self.assertEqual(s["sizes"]["0.3"]["jobs_ok"], 2)
        self.assertEqual(s["sizes"]["0.3"]["locally_meshable"]["meshable"], 1)
        self.assertEqual(len(failures), 2)
        self.assertIn("hexable mesh ball -o b.vtk && hexable repair b.vtk --random 2", failures[0])
        self.assertIn("failed", failures[1])

    def test_a_run_where_every_job_failed_still_writes_the_summary_and_every_plot(self):
        repairs = [self.write("r%d.json" % i, repair(m, method, status, seconds=0.0))
                   for i, (m, method, status) in enumerate((("s01c_cube", "full", "skipped"), ("s01c_cube", "llx12", "failed"),
                                                            ("n02u_x", "full", "timeout"), ("n02u_x", "llx12", "skipped")))]
        prefix = os.path.join(self.dir.name, "summary")
        self.assertEqual(aggregate.main(["evaluation", "--prefix", prefix, "--field", "aligned", "--repairs", *repairs]), 0)
        s = aggregate.load(prefix + ".json")
        self.assertEqual(s["methods"]["full"]["statuses"], {"skipped": 1, "timeout": 1})
        self.assertNotIn("plot_problems", s)  # drawn, not replaced by a note
        for plot in ("meshability", "categories", "time"):
            for ext in ("svg", "png"):
                self.assertGreater(os.path.getsize("%s_%s.%s" % (prefix, plot, ext)), 0, plot + "." + ext)
        md = open(prefix + ".md").read()
        for line in ("s01c_cube full: skipped", "s01c_cube llx12: failed", "n02u_x full: timeout"):
            self.assertIn(line, md)

    def test_gmsh_version_failed_models_and_picture_links(self):
        made = self.write("m1.json", {"mesh": "s01c_cube", "status": "ok", "report": {"gmsh": "4.8.4"}})
        bad = self.write("m2.json", {"mesh": "n05c_x", "status": "failed", "stderr_tail": "Info\nhexme_mesh: n05c_x: boom\n"})
        pic = self.write("p.json", {"mesh": "s01c_cube", "method": "full", "status": "ok"})
        rep = self.write("r.json", repair("s01c_cube", "full", "ok"))
        skipped = self.write("r2.json", repair("n05c_x", "full", "skipped"))
        s = aggregate.evaluation([rep, skipped], [], "aligned", [made, bad], [pic])
        self.assertEqual(s["meshing"]["gmsh"], ["4.8.4"])
        self.assertEqual((s["meshing"]["meshed"], s["meshing"]["meshes"]), (1, 2))
        md = aggregate.evaluation_md(s)
        self.assertIn("by gmsh 4.8.4", md)
        self.assertIn("- n05c_x: gmsh job failed: hexme_mesh: n05c_x: boom", md)
        self.assertIn("| s01c_cube | full | ok | 0 / 0 | - | 1.0 | - | - | [before / after](pictures/s01c_cube/full.png) |", md)
        self.assertIn("| n05c_x | full | skipped | - | - | 1.0 | - | - |", md)

    def test_percentiles_are_nearest_rank(self):
        self.assertEqual(aggregate.percentile([5, 1, 3, 2, 4], 50), 3)
        self.assertEqual(aggregate.percentile([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 90), 9)


class Jobs(unittest.TestCase):
    def test_a_failing_command_is_recorded_with_its_status_and_stderr(self):
        st = run_job.run([sys.executable, "-c", "import sys; sys.stderr.write('boom'); sys.exit(3)"], 0, 0)
        rec = run_job.record(["x"], *st, {"mesh": "m"})
        self.assertEqual((rec["status"], rec["exit_status"], rec["mesh"]), ("failed", 3, "m"))
        self.assertIn("boom", rec["stderr_tail"])

    def test_a_slow_command_times_out(self):
        st = run_job.run([sys.executable, "-c", "import time; time.sleep(5)"], 0.5, 0)
        self.assertEqual(st[0], "timeout")
        self.assertLess(st[2], 4)

    def test_a_command_beyond_its_cpu_limit_times_out(self):
        st = run_job.run([sys.executable, "-c", "while True: pass"], 60, 0, cpu_limit=1)
        self.assertEqual(st[0], "timeout")
        self.assertIn("CPU-time limit", st[4])
        self.assertLess(st[2], 30)

    def test_waiting_does_not_count_against_the_cpu_limit(self):
        # 1.5 s of wall time, almost no CPU: a load that slows a job must not time it out.
        st = run_job.run([sys.executable, "-c", "import time; time.sleep(1.5); print('{}')"], 0, 0, cpu_limit=1)
        self.assertEqual(st[0], "ok")
        self.assertGreater(st[2], 1.4)

    def test_a_json_report_is_kept(self):
        st = run_job.run([sys.executable, "-c", "print('{\"a\": 1}')"], 0, 0)
        self.assertEqual(run_job.record(["x"], *st, {})["report"], {"a": 1})

    def test_a_job_after_a_failed_one_is_skipped(self):
        with tempfile.TemporaryDirectory() as d:
            before = os.path.join(d, "before.json")
            with open(before, "w") as f:
                json.dump({"status": "timeout"}, f)
            self.assertEqual(run_job.precondition([before], "")[0], "skipped")
            self.assertEqual(run_job.precondition([], "false")[0], "unavailable")
            self.assertIsNone(run_job.precondition([], "true"))

    def test_a_job_gated_on_a_nonzero_count_is_not_attempted(self):
        with tempfile.TemporaryDirectory() as d:
            def gate(status, edges):
                path = os.path.join(d, "check.json")
                with open(path, "w") as f:
                    json.dump({"status": status, "report": {"counts": {"non_meshable_edges": edges}}}, f)
                return run_job.precondition([], "", [path + ":counts.non_meshable_edges"])
            self.assertEqual(gate("ok", 3)[0], "not_attempted")
            self.assertIn("counts.non_meshable_edges = 3", gate("ok", 3)[1])
            self.assertIsNone(gate("ok", 0))
            self.assertIsNone(gate("unavailable", 3))  # no verdict: the job runs
            self.assertIsNone(run_job.precondition([], "", [os.path.join(d, "missing.json") + ":counts.x"]))


if __name__ == "__main__":
    unittest.main()
