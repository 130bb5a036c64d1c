// The random-field stress test of thesis 7.4 (Fig. 7.19) on CGAL tet meshes of the unit ball
// (three sizes; two random fields on the two coarser ones), run twice per case. On the smallest
// ball each run is repaired as `repair -o` does (core/repair/reframed_repair.h: the driver, then
// frames recomputed for the matchings, 5.1.4, and with step (0) up to three more repairs from
// those frames, the best round kept); on the larger ones as `repair -o --keep-frames` (the
// repair's own frames written), to keep the claim within a minute of CPU.
//  - with step (0), arc tightening (arc_tightening.h: greedy and annealed disk twists, our
//    stand-in for the geometric clean-up of 7.4.2), then steps (1)-(5): the repair's own reading
//    (with the frames it edited the matchings against) must be locally meshable; the reading
//    of the recomputed frames is not clean on these balls: the notes give it per round, a floor
//    is on the defects the rounds remove (docs/fields.md, "What the check reads from the frames");
//  - with steps (1)-(5) of 7.4.1 alone, as the thesis orders them but without 7.4.2: checked is
//    what they guarantee, on the field written (compound and non-meshable edges never grow,
//    non-meshable vertices decrease); they do NOT reach zero, and the notes give the counts and
//    the defects left by kind. Step (3), the costly one, runs there on the smallest ball and on
//    the middle one's first field only.
// Both runs must leave a valid mesh and field (R_ji = R_ij^-1), final counts (the report's
// `after`) equal to the check of the field written to a file and read back (recheck() below),
// and no more defects kept than the first recomputation read. Every case must start with work
// to do (non-meshable edges), and the floors are on the work done: the twists, splits and
// collapses, detachments and zips applied over all cases, the frame recomputations. The
// annealing seed is the claim's seed.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/cgal/domain_mesh.h"
#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/repair/correction_driver.h"
#include "core/repair/reframed_repair.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

int defects(const MeshabilityCounts& c) { return c.non_meshable_edges + c.non_meshable_vertices; }

std::string line(const MeshabilityCounts& c) {
  return std::to_string(c.non_meshable_edges) + " edges / " + std::to_string(c.non_meshable_vertices) +
         " vertices / " + std::to_string(c.zipper_nodes) + " zipper / " + std::to_string(c.compound_edges) +
         " compound";
}

// The non-meshable vertices left, by kind, and the step that leaves each kind.
std::string left_by_kind(const Meshability& r) {
  std::map<std::string, int> kinds;
  std::vector<char> node(r.vertex_ok.size(), 0);
  for (const FieldNode& n : r.graph.nodes) {
    node[n.vertex] = 1;
    if (r.vertex_ok[n.vertex]) continue;
    const char* step = n.cls == NodeClass::zipper     ? "step 5: S2/S1 refused"
                       : n.cls == NodeClass::compound ? "step 1: split/collapse refused"
                       : n.cls == NodeClass::valid    ? "on a non-meshable edge, step 1"
                                                      : "step 3: no one-ring detachment lowers the count";
    kinds[std::string(n.boundary ? "boundary " : "interior ") + node_class_name(n.cls) + " node (" + step + ")"]++;
  }
  int edge_only = 0;
  for (std::size_t v = 0; v < node.size(); ++v) edge_only += !r.vertex_ok[v] && !node[v];
  if (edge_only) kinds["not a node, on a non-meshable edge (step 1)"] = edge_only;
  std::string s;
  for (const auto& [k, c] : kinds) s += (s.empty() ? "" : ", ") + std::to_string(c) + " " + k;
  return s;
}

// The final counts are compared with the check of the field as `hexable repair -o` writes it,
// read back from the file (frames and matchings, core/field/field_io.h), so that the comparison
// does not rest on the driver's own state.
Meshability recheck(const TetMesh& m, const OctField& f, const SignatureTable& table, const std::string& where) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hexable_repair_random_balls_" + std::to_string(getpid()) + ".vtk")).string();
  std::ofstream(path) << write_field_vtk(m, f);
  const FieldFile back = read_field(path);
  std::filesystem::remove(path);
  if (back.mesh.tets != m.tets) throw Error(where + ": the tetrahedra read back are not those written");
  return check_meshability(back.mesh, back.field(path), table);
}

// As `repair -o` on the smallest ball (frame_rounds > 0: reframed_repair.h), as `repair -o
// --keep-frames` on the larger ones (frame_rounds == 0), whose recomputations would cost the
// claim minutes (docs/fields.md gives the rounds measured on h = 0.20).
ReframedRepair repair(TetMesh& m, OctField& f, const SignatureTable& table, const CorrectionOptions& opt, int frame_rounds) {
  if (frame_rounds > 0) return correct_field_reframed(m, f, table, opt, frame_rounds);
  ReframedRepair r;
  r.report = correct_field(m, f, table, opt);
  r.after_repair_frames = r.report.after;
  return r;
}

}  // namespace

HEXABLE_CLAIM(repair_random_balls,
              "Uniform random fields on tet meshes of a ball, repaired as `repair -o` writes them: the repair's own "
              "reading is locally meshable after arc tightening and steps (1)-(5), the report is the check of the "
              "file written (on the smallest ball with frames recomputed for the matchings, and rounds of repairs "
              "from those frames lower it); "
              "steps (1)-(5) alone keep mesh and matchings consistent, never increase the compound and non-meshable "
              "edges and lower the non-meshable vertices",
              "thesis 7.4.1, Fig. 7.19", true) {
  const SignatureTable table = load_signature_tables(ctx.data_dir + "/vertex_types/interior.json");
  // Three balls, two fields on the two coarser ones and one on the finest, each run twice.
  OperationCounts done{};
  int first_defects = 0, written_defects = 0, frame_rounds = 0, meshable_files = 0;
  const auto sum = [&done](std::initializer_list<RepairOp> ops) {
    std::int64_t n = 0;
    for (RepairOp op : ops) n += done[op];
    return n;
  };
  for (double h : {0.3, 0.2, 0.15}) {
    DomainMeshOptions o;
    o.cell_size = h;
    o.seed = 1;
    const TetSoup soup = mesh_simple_domain(SimpleDomain::ball, o);
    const TetMesh m = build_tet_mesh(soup.points, soup.tets);
    for (std::uint64_t k = 0; k < (h > 0.17 ? 2u : 1u); ++k) {
      const std::uint64_t seed = ctx.seed + k;
      for (const bool tighten : {true, false}) {
        TetMesh mk = m;  // the correction edits the mesh (step 1)
        OctField f = field_from_frames(mk, uniform_random_frames(mk.num_tets(), seed));
        CorrectionOptions opt;
        opt.tighten = tighten;
        opt.tightening.seed = ctx.seed;
        opt.decompose_candidates = tighten || h > 0.25 || (h > 0.17 && k == 0) ? 4 : 0;
        const auto t0 = std::chrono::steady_clock::now();
        const ReframedRepair rr = repair(mk, f, table, opt, h > 0.25 ? (tighten ? 4 : 1) : 0);
        const CorrectionReport& r = rr.report;
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::string where = "ball h=" + std::to_string(h).substr(0, 4) + " (" + std::to_string(m.num_tets()) +
                                  " tets), random seed " + std::to_string(seed) +
                                  (tighten ? ", step (0) + (1)-(5)" : ", steps (1)-(5) alone");
        std::string invalid;
        try {
          validate(mk);
          validate(mk, f);
        } catch (const std::exception& e) {
          invalid = e.what();
        }
        v.check(invalid.empty(), where + ": mesh or field invalid after the repair: " + invalid);
        const Meshability fresh = recheck(mk, f, table, where);
        v.check(r.after == fresh.counts, where + ": final counts differ from the check of the file written and read back");
        if (!rr.rounds.empty()) {
          v.check(defects(r.after) <= defects(rr.rounds.front()), where + ": the kept round has more defects than the first");
          first_defects += defects(rr.rounds.front());
          written_defects += defects(r.after);
          frame_rounds += static_cast<int>(rr.rounds.size());
        }
        v.check(r.before.non_meshable_edges > 0, where + ": the random field was locally meshable before the repair");
        for (std::size_t i = 0; i < OperationCounts::size(); ++i) done.n[i] += r.operations.n[i];
        if (tighten) {
          // The repair's own reading (the frames it edits the matchings against) is meshable; the
          // file's check, with frames that realize the matchings, is what is reported and noted.
          v.check(defects(rr.after_repair_frames) == 0,
                  where + ": not locally meshable by the repair's own frames: " + line(rr.after_repair_frames));
          meshable_files += !rr.rounds.empty() && defects(r.after) == 0;
        } else {
          v.check(r.after.compound_edges <= r.before.compound_edges, where + ": compound edges grew");
          v.check(r.after.non_meshable_edges <= r.before.non_meshable_edges, where + ": non-meshable edges grew");
          v.check(r.after.non_meshable_vertices < r.before.non_meshable_vertices,
                  where + ": non-meshable vertices did not decrease");
        }
        const auto& ops = r.operations;
        char time[32];
        std::snprintf(time, sizeof time, "%.2f s", secs);
        std::string rounds;
        for (const MeshabilityCounts& c : rr.rounds) rounds += (rounds.empty() ? "" : ", ") + std::to_string(defects(c));
        v.note(where + ": before " + line(r.before) + "; after (the file's check) " + line(r.after) + "; " +
               (rr.rounds.empty() ? "the repair's frames written"
                                  : "frame rounds " + rounds + ", round " + std::to_string(rr.kept_round + 1) + " kept") +
               "; " + time + "; " +
               (tighten ? std::to_string(ops[RepairOp::tighten]) + " tightening twists in " +
                              std::to_string(r.tightening.anneals) + " annealing rounds, "
                        : std::string()) +
               std::to_string(ops[RepairOp::split]) + " splits, " + std::to_string(ops[RepairOp::collapse]) + " collapses, " +
               std::to_string(ops[RepairOp::decompose]) + " arcs and " + std::to_string(ops[RepairOp::detach_zipper]) +
               " zipper nodes detached" + (opt.decompose_candidates ? "" : " (step 3 off)") + ", " +
               std::to_string(ops[RepairOp::unzip]) + " unzips, " + std::to_string(ops[RepairOp::zip]) + " zips" +
               (r.after.non_meshable_vertices + r.after.non_meshable_edges ? ". Left: " + left_by_kind(fresh) : ""));
      }
    }
  }
  // The rounds from recomputed frames lower the defects the file's check reads (ball 0.3: 25 and
  // 24 on the first recomputation, 2 and 10 kept, docs/fields.md).
  v.floor(frame_rounds, 8, "frame recomputations (h = 0.30: 2 cases of one, 2 of up to 4)");
  v.floor(first_defects - written_defects, 20, "defects the rounds from recomputed frames removed (file's check)");
  v.note(std::to_string(meshable_files) + " of the runs with step (0) and frame rounds locally meshable by the file's check; " +
         std::to_string(first_defects) + " defects on the first recomputation, " + std::to_string(written_defects) + " written");
  v.floor(sum({RepairOp::tighten}), 100000, "tightening twists applied (step 0)");
  v.floor(sum({RepairOp::split, RepairOp::collapse, RepairOp::wedge_split}), 1000, "splits and collapses applied (step 1)");
  v.floor(sum({RepairOp::decompose, RepairOp::detach_zipper}), 4, "arcs and zipper nodes detached (step 3)");
  v.floor(sum({RepairOp::zip, RepairOp::unzip, RepairOp::polar_sector}), 1, "zips, unzips and polar sectors applied (step 5)");
}
