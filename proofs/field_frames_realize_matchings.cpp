// Frames that realize their matchings (thesis 5.1.4, eq. 5.14; 4.2): for fields hexable writes,
// the frames in the file derive the file's matchings. Four kinds, each written to a file and read
// back:
//  - merged from hex inputs (`merge --from-hex`: edge fans of valence 3 and 5, a jittered grid);
//  - merged from field graphs (`merge --from-field` of the identity field on Delaunay boxes);
//  - repaired random balls (`repair --random`: a uniform random field on a CGAL ball, steps
//    (0)-(5), then rounds of frames recomputed for the matchings and repairs from them, as
//    `repair -o` writes them, reframed_repair.h);
//  - repaired aligned HexMe fields (`repair --aligned --method full` on data/hexme meshes).
// Checked on the file: every interior face's matching is closest() of its frames, except, for
// repaired fields, the faces the producing run reported (a repaired random ball packs singular
// edges closer than its tetrahedra can turn: a floor on the fields with none left); no regular
// edge has a full twist (the frames' signed lifts multiply to +1 around it; computed here from
// the frames and the matchings alone); the singularity graph of the frames alone (matchings
// derived by closest()) equals the matchings' graph edge by edge (kind, index, valence) where
// the frames agree everywhere; `check` of the file equals the producing run's counts; on the
// aligned HexMe fields the check with the repair's own frames equals the check with the
// recomputed ones (on random balls it does not: noted, docs/fields.md).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <unistd.h>

#include "core/cgal/delaunay.h"
#include "core/cgal/domain_mesh.h"
#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/field/sh/aligned_field.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/repair/check/meshability.h"
#include "core/repair/correction_driver.h"
#include "core/repair/reframed_repair.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

// What the producing run said about the field it wrote.
struct Produced {
  std::string kind, name;
  TetMesh mesh;
  OctField field;
  MeshabilityCounts counts;  // the run's check of the field as written
  int reported_disagreeing = 0;
  std::optional<MeshabilityCounts> repair_frames;  // repaired: the check with the repair's own frames
};

struct FrameTally {
  int fields = 0, exact = 0, singular_fields = 0;
  long faces = 0, edges_compared = 0;
};

// Regular interior edges around which the frames turn by a full turn: each face's lift signed
// nearest to the frames, multiplied around the fan, gives -1.
int full_twists(const TetMesh& m, const OctField& f) {
  int n = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (m.edge_boundary[e]) continue;
    const EdgeFan fan = edge_fan(m, e);
    Oct hol = Oct::identity();
    Quat prod = {1, 0, 0, 0};
    for (int k = 0; k < fan.size(); ++k) {
      const int h = fan.exits[k];
      hol = f.matching[h] * hol;
      Quat l = f.matching[h].quaternion();
      if (quat_dot(quat_mul(f.frames[h / 4], quat_conj(l)), f.frames[m.opposite[h] / 4]) < 0) l = quat_scale(l, -1);
      prod = quat_mul(l, prod);
    }
    n += hol.is_identity() && prod[0] < 0;
  }
  return n;
}

void check_file(const Produced& p, const SignatureTable& table, FrameTally& tally, proofs::Verdict& v) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hexable_field_frames_" + std::to_string(getpid()) + ".vtk")).string();
  std::ofstream(path) << write_field_vtk(p.mesh, p.field);
  const FieldFile file = read_field(path);
  const OctField f = file.field(path);
  std::filesystem::remove(path);
  const std::string where = p.kind + " " + p.name;
  ++tally.fields;
  tally.faces += (file.mesh.num_half_faces() - std::count(file.mesh.opposite.begin(), file.mesh.opposite.end(), -1)) / 2;
  const int dis = frame_disagreements(file.mesh, f);
  v.check(dis == p.reported_disagreeing, where + ": " + std::to_string(dis) + " faces disagree with their matchings, the run reported " +
                                            std::to_string(p.reported_disagreeing));
  tally.exact += dis == 0;
  v.check(full_twists(file.mesh, f) == 0, where + ": a regular edge with a full twist");
  if (dis == 0) {
    const std::vector<EdgeType> by_matchings = edge_types(file.mesh, f);
    const std::vector<EdgeType> by_frames = edge_types(file.mesh, field_from_frames(file.mesh, file.frames));
    bool same = true, singular = false;
    for (int e = 0; e < file.mesh.num_edges(); ++e) {
      same = same && by_frames[e].kind == by_matchings[e].kind && by_frames[e].index4 == by_matchings[e].index4 &&
             by_frames[e].valence == by_matchings[e].valence;
      singular = singular || by_matchings[e].index4 != 0;
    }
    v.check(same, where + ": the frames' singularity graph differs from the matchings'");
    tally.edges_compared += file.mesh.num_edges();
    tally.singular_fields += singular;
  }
  v.check(check_meshability(file.mesh, f, table).counts == p.counts, where + ": check of the file differs from the run's");
}

std::string counts_line(const MeshabilityCounts& c) {
  return std::to_string(c.non_meshable_edges) + " non-meshable edges, " + std::to_string(c.non_meshable_vertices) +
         " vertices, " + std::to_string(c.zipper_nodes) + " zipper nodes";
}

Produced merged(const std::string& kind, const std::string& name, const MergeProblem& problem, const SignatureTable& table,
                proofs::Verdict& v) {
  const MergeRun run = run_merge(problem);
  Produced p{kind, name, {}, {}, {}, 0, std::nullopt};
  if (!v.check(run.feasible(), kind + " " + name + ": not merged")) return p;
  p.mesh = run.problem.mesh;
  p.field = run.field;
  p.counts = check_meshability(p.mesh, p.field, table).counts;
  return p;
}

// As `repair -o` writes a field: the rounds of frames recomputed for the matchings and repairs
// from them (core/repair/reframed_repair.h), the best round's field with its recomputed frames.
Produced repaired(const std::string& kind, const std::string& name, TetMesh m, OctField f, const CorrectionOptions& opt,
                  const SignatureTable& table, MeshabilityCounts* first_round = nullptr) {
  const ReframedRepair r = correct_field_reframed(m, f, table, opt, 4);
  if (first_round) *first_round = r.rounds.front();
  Produced p{kind, name, m, f, r.report.after, frame_disagreements(m, f), r.after_repair_frames};
  return p;
}

int defects(const MeshabilityCounts& c) { return c.non_meshable_edges + c.non_meshable_vertices; }

}  // namespace

HEXABLE_CLAIM(field_frames_realize_matchings,
              "The frames hexable writes (merged from hex inputs and field graphs, repaired random balls and aligned "
              "HexMe fields) realize the file's matchings on every interior face the run does not report, with no "
              "full twist around a regular edge; the frames' graph is the matchings' and check of the file is the run's",
              "thesis 5.1.4, eq. 5.14, Algorithm 5; 4.2", true) {
  const SignatureTable table = load_signature_tables(ctx.data_dir + "/vertex_types/interior.json");
  FrameTally tally;
  int per_kind[4] = {0, 0, 0, 0}, same_verdict = 0;
  auto run = [&](int kind, const Produced& p) {
    if (p.mesh.num_tets() == 0) return;
    check_file(p, table, tally, v);
    ++per_kind[kind];
  };
  for (int valence : {3, 5})
    run(0, merged("hex", "fan " + std::to_string(valence), merge_problem_from_hex(hex_edge_fan(valence, 2)).problem, table, v));
  const HexMesh grid = jittered_grid(3, 3, 2, 0.2, ctx.seed);
  run(0, merged("hex", "jittered grid", merge_problem_from_hex(grid).problem, table, v));
  Rng rng(ctx.seed);
  for (int b = 0; b < 2; ++b) {
    const std::vector<Vec3> pts = box_points(rng, {1, 1.5, 0.8}, 120 + 60 * b);
    const TetMesh m = build_tet_mesh(pts, delaunay_tetrahedra(pts));
    const OctField id = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
    run(1, merged("field graph", "box " + std::to_string(b), merge_problem_from_field(m, id, "box").problem, table, v));
  }
  DomainMeshOptions o;
  o.cell_size = 0.3;
  o.seed = 1;
  const TetSoup soup = mesh_simple_domain(SimpleDomain::ball, o);
  const TetMesh ball = build_tet_mesh(soup.points, soup.tets);
  MeshabilityCounts first_round;
  const Produced rb = repaired("random ball", "h=0.3 seed " + std::to_string(ctx.seed), ball,
                               field_from_frames(ball, uniform_random_frames(ball.num_tets(), ctx.seed)), CorrectionOptions{},
                               table, &first_round);
  // The repair's own reading (random frames the repair never moved, disagreeing with most
  // matchings) is not asserted; the file's check is (check_file), and the rounds from recomputed
  // frames must not leave more defects than the first recomputation read.
  v.check(defects(rb.counts) <= defects(first_round), "random ball: the kept round has more defects than the first");
  v.note("random ball: the check with the repair's frames " + counts_line(*rb.repair_frames) + "; with the first " +
         "recomputed frames " + counts_line(first_round) + ", with the frames written " + counts_line(rb.counts) + "; " +
         std::to_string(rb.reported_disagreeing) + " faces the recomputed frames cannot realize");
  run(2, rb);
  for (const char* name : {"s02c_prism", "s01c_cube"}) {
    const std::string path = ctx.data_dir + "/hexme/" + name + ".vtk";
    if (!v.check(std::filesystem::exists(path), "missing " + path)) continue;
    sh::AlignedField a = sh::aligned_field(read_tet_mesh(path).mesh);
    const Produced p = repaired("aligned HexMe", name, std::move(a.mesh), std::move(a.field), method_options(RepairMethod::full), table);
    // Aligned fields' repaired frames realize nearly every matching: the verdict is the same with either frames.
    same_verdict += v.check(*p.repair_frames == p.counts, std::string(name) + ": check with the repair's frames (" +
                                                             counts_line(*p.repair_frames) + ") differs from the recomputed (" +
                                                             counts_line(p.counts) + ")");
    run(3, p);
  }
  v.floor(per_kind[0], 3, "fields merged from hex inputs");
  v.floor(per_kind[1], 2, "fields merged from field graphs");
  v.floor(per_kind[2], 1, "repaired random balls");
  v.floor(per_kind[3], 2, "repaired aligned HexMe fields");
  v.floor(same_verdict, 2, "aligned HexMe fields whose check is the same with the repair's and the recomputed frames");
  v.floor(tally.exact, 7, "fields whose frames realize every matching");
  v.floor(tally.singular_fields, 3, "of those, fields with singular edges (graph compared edge by edge)");
  v.note(std::to_string(tally.fields) + " fields, " + std::to_string(tally.faces) + " interior faces, " +
         std::to_string(tally.edges_compared) + " edges compared");
}
