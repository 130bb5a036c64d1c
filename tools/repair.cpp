// `hexable repair FILE`: the frame field correction of thesis 7.4.1 (core/operations/
// correction_driver.h) on a tet mesh with a field from the file or a seeded random one; counts
// of non-meshable elements before and after, the operations done, the time. Progress on stderr.
// Step (1) edits the mesh (collapses, splits), so `-o` writes the edited mesh with its field.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <span>
#include <nlohmann/json.hpp>

#include "core/field/random_field.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_edit.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/operations/correction_driver.h"
#include "core/util/error.h"
#include "tools/command.h"

namespace {

struct Options {
  std::string file, out, vertex_types = HEXABLE_DATA_DIR "/vertex_types/interior.json";
  std::uint64_t random = 0, smooth = 0;
  int anneal = hexable::TighteningOptions{}.anneal_sweeps;
  std::uint64_t anneal_seed = 1;
  int rounds = 4, smoothing = 0, decompose = 4;
  bool json = false, quiet = false, no_tighten = false, polar_sector_repair = false, selected_zippers = false;
};

nlohmann::ordered_json counts_json(const hexable::MeshabilityCounts& c) {
  return {{"non_meshable_edges", c.non_meshable_edges},
          {"non_meshable_vertices", c.non_meshable_vertices},
          {"zipper_nodes", c.zipper_nodes},
          {"compound_edges", c.compound_edges},
          {"polar_wedges", c.polar_wedges},
          {"feature_polar_sectors", c.feature_polar_sectors}};
}

// Eq. 2.3 of the field's graph (field_hopf_poincare.h), null when not defined.
nlohmann::ordered_json hopf_poincare_of(const hexable::TetMesh& m, const hexable::OctField& f,
                                        const hexable::SignatureTable& table) {
  const auto hp = hexable::field_hopf_poincare(hexable::field_singularity_graph(m, f, table));
  return hp ? hexable::hopf_poincare_json(*hp) : nlohmann::ordered_json();
}

// The repaired mesh and field: the tetrahedra (edited by step 1) with frames and, per
// tetrahedron, the matching ids of its four half-faces, then the feature cells with their
// CellEntityIds (docs/formats.md, "Repaired fields"), since the repair lives in the matchings
// and the mesh. Unused vertices (left by collapses) are dropped first.
std::string write_repaired_vtk(hexable::TetMesh m, const hexable::OctField& f) {
  hexable::compact_unused_vertices(m);
  hexable::io::VtkLegacy vtk;
  vtk.title = "hexable repaired octahedral field";
  vtk.points.assign(m.points.begin(), m.points.end());
  hexable::io::VtkArray frames{"frame", 4, {}}, matching{"matching", 4, {}}, ids{"CellEntityIds", 1, {}};
  for (int t = 0; t < m.num_tets(); ++t) {
    vtk.add_cell(10, m.tets[t]);
    frames.values.insert(frames.values.end(), f.frames[t].begin(), f.frames[t].end());
    for (int i = 0; i < 4; ++i) matching.values.push_back(f.matching[4 * t + i].id());
    ids.values.push_back(0);
  }
  auto feature = [&](int type, std::span<const int> v, int tag) {
    vtk.add_cell(type, v);
    frames.values.insert(frames.values.end(), {1, 0, 0, 0});  // ignored on non-tetrahedra
    matching.values.insert(matching.values.end(), {0, 0, 0, 0});
    ids.values.push_back(tag);
  };
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.tags.vertex[v] >= 0) feature(1, std::array<int, 1>{v}, m.tags.vertex[v]);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) feature(3, m.edges[e], m.tags.edge[e]);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.tags.half_face[h] >= 0 && (m.opposite[h] < 0 || h < m.opposite[h]))
      feature(5, m.half_face_vertices(h), m.tags.half_face[h]);
  vtk.cell_data.push_back(std::move(frames));
  vtk.cell_data.push_back(std::move(matching));
  vtk.cell_data.push_back(std::move(ids));
  return hexable::io::write_vtk_legacy(vtk);
}

void run(const Options& o) {
  using namespace hexable;
  if (o.random && o.smooth) throw Error("--random and --smooth-random exclude each other");
  if (o.rounds < 1) throw Error("--rounds must be at least 1");
  if (o.smoothing < 0) throw Error("--smoothing must not be negative");
  if (o.decompose < 0) throw Error("--decompose-candidates must not be negative");
  TetMeshFile in = read_tet_mesh(o.file);
  std::vector<Quat> frames = in.frames;
  if (o.random || o.smooth) {
    frames = o.random ? uniform_random_frames(in.mesh.num_tets(), o.random) : smooth_random_frames(in.mesh, o.smooth);
    if (!o.quiet)
      std::fprintf(stderr, "hexable repair: %s random field, seed %llu\n", o.random ? "uniform" : "smooth",
                   static_cast<unsigned long long>(o.random ? o.random : o.smooth));
  } else if (frames.empty()) {
    throw Error(o.file + ": no 'frame' cell array; give --random SEED or --smooth-random SEED");
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  OctField f = field_from_frames(in.mesh, frames);
  CorrectionOptions opt;
  opt.max_rounds = o.rounds;
  opt.smoothing_iterations = o.smoothing;
  opt.decompose_candidates = o.decompose;
  opt.polar_sector_repair = o.polar_sector_repair;
  opt.all_zipper_nodes = !o.selected_zippers;
  opt.tighten = !o.no_tighten;
  opt.tightening.anneal_sweeps = o.anneal;
  opt.tightening.seed = o.anneal_seed;
  if (!o.quiet) opt.progress = [](const std::string& s) { std::fprintf(stderr, "hexable repair: %s\n", s.c_str()); };
  const int tets_before = in.mesh.num_tets();
  const SignatureTable table = load_interior_signatures(o.vertex_types);
  const nlohmann::ordered_json hopf_before = hopf_poincare_of(in.mesh, f, table);
  const auto t0 = std::chrono::steady_clock::now();
  const CorrectionReport r = correct_field(in.mesh, f, table, opt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  validate(in.mesh);
  validate(in.mesh, f);
  if (!o.out.empty()) cli::write_output(o.out, write_repaired_vtk(in.mesh, f), {o.file});
  nlohmann::ordered_json ops = nlohmann::ordered_json::object(), fails = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.operations) ops[k] = v;
  for (const auto& [k, v] : r.failures) fails[k] = v;
  nlohmann::ordered_json j = {{"file", o.file}, {"tetrahedra", tets_before}, {"tetrahedra_after", in.mesh.num_tets()}};
  if (o.random || o.smooth) {
    j["frames"] = o.random ? "random" : "smooth-random";
    j["seed"] = o.random ? o.random : o.smooth;
  } else {
    j["frames"] = "file";
  }
  j["tightening"] = {{"enabled", opt.tighten},
                     {"seed", opt.tightening.seed},
                     {"first_round_sweeps", opt.tightening.anneal_sweeps},
                     {"anneal_rounds", r.tightening.anneals},
                     {"twists", r.tightening.twists},
                     {"proposals", r.tightening.proposals},
                     {"potential_before", r.tightening.potential_before},
                     {"potential_after", r.tightening.potential_after}};
  j["before"] = counts_json(r.before);
  j["before"]["hopf_poincare"] = hopf_before;
  j["after"] = counts_json(r.after);
  j["after"]["hopf_poincare"] = hopf_poincare_of(in.mesh, f, table);
  j["operations"] = ops;
  j["failures"] = fails;
  j["failure_examples"] = r.first_reasons;
  j["rounds"] = r.rounds;
  j["seconds"] = seconds;
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %d tetrahedra (%d after), %d rounds, %.2f s\n", o.file.c_str(), tets_before, in.mesh.num_tets(),
              r.rounds, seconds);
  for (const char* side : {"before", "after"})
    std::printf("  %-6s %d non-meshable edges, %d non-meshable vertices, %d zipper nodes, %d compound edges\n", side,
                j[side]["non_meshable_edges"].get<int>(), j[side]["non_meshable_vertices"].get<int>(),
                j[side]["zipper_nodes"].get<int>(), j[side]["compound_edges"].get<int>());
  std::printf("  operations:");
  for (const auto& [k, v] : r.operations) std::printf(" %s %d", k.c_str(), v);
  std::printf("\n");
}

}  // namespace

HEXABLE_COMMAND(repair, "Frame field correction toward a locally meshable field (thesis 7.4.1)") {
  auto o = std::make_shared<Options>();
  sub.add_option("FILE", o->file, "Tet mesh (.vtk, .mesh, .ovm), with a 'frame' array unless a random field is asked")
      ->required();
  auto* r = sub.add_option("--random", o->random, "Independent uniform random frame per tetrahedron (seed)");
  auto* s = sub.add_option("--smooth-random", o->smooth, "Smooth random field, low-frequency rotations (seed)");
  r->excludes(s);
  sub.add_option("-o,--output", o->out, "Write the repaired mesh and field (frames, matchings, feature cells) as legacy VTK");
  sub.add_option("--rounds", o->rounds, "Maximum rounds of steps (1)-(5) (default 4)");
  sub.add_option("--smoothing", o->smoothing, "Algorithm 5 sweeps after the topological steps (default 0)");
  sub.add_option("--decompose-candidates", o->decompose,
                 "Step (3): arc detachments tried per non-meshable vertex, 0 skips it (default 4)");
  sub.add_option("--vertex-types", o->vertex_types, "Vertex type tables: interior.json (boundary.json beside it) or their folder");
  sub.add_flag("--polar-sector-repair", o->polar_sector_repair,
               "Step (5): try S3 (polar-sector repair) when S2 and S1 fail; it adds two zipper nodes");
  sub.add_flag("--selected-zippers-only", o->selected_zippers,
               "Step (5): only the zipper nodes thesis 7.4.1 selects (odd chains, long arcs), not all");
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--no-tighten", o->no_tighten,
               "Skip step (0), arc tightening by greedy and annealed disk twists (not in the thesis): run steps "
               "(1)-(5) alone");
  sub.add_option("--anneal", o->anneal, "Step (0): sweeps of the first annealing round (later rounds double)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--anneal-seed", o->anneal_seed, "Step (0): seed of the annealing")->capture_default_str();
  sub.add_flag("--quiet", o->quiet, "No progress on stderr");
  sub.callback([o] { run(*o); });
}
