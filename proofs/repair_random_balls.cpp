// The random-field stress test of thesis 7.4 (Fig. 7.19) on CGAL tet meshes of the unit ball,
// run with the correction as implemented here (core/operations/correction_driver.h: step (1)
// splits and wedge repairs, a restricted step (3) -- only on the smallest ball, it costs seconds
// on the others -- and step (5) S1 zipping; steps (2), (4), S2, S3 and the collapse are not
// implemented). What
// is checked is what this implementation guarantees: the field stays consistent
// (R_ji = R_ij^-1), the numbers of compound and of non-meshable edges never grow, and the
// driver's final counts are those of a fresh check. The thesis's result -- zero non-meshable
// edges and vertices at the end -- is NOT reproduced: the notes give the counts before and
// after for every ball and seed, which stay far from zero.
#include <string>

#include "core/cgal/domain_mesh.h"
#include "core/field/random_field.h"
#include "core/operations/correction_driver.h"
#include "proofs/harness/claim.h"

namespace {

std::string line(const hexable::MeshabilityCounts& c) {
  return std::to_string(c.non_meshable_edges) + " edges / " + std::to_string(c.non_meshable_vertices) +
         " vertices / " + std::to_string(c.zipper_nodes) + " zipper / " + std::to_string(c.compound_edges) +
         " compound";
}

}  // namespace

HEXABLE_CLAIM(repair_random_balls,
              "On uniform random fields on tet meshes of a ball, the correction keeps matchings consistent and never "
              "increases the numbers of compound and non-meshable edges (it does not reach zero: see notes)",
              "thesis 7.4.1, Fig. 7.19", true) {
  using namespace hexable;
  const SignatureTable table = load_interior_signatures(ctx.data_dir + "/vertex_types/interior.json");
  for (double h : {0.3, 0.2, 0.15}) {
    DomainMeshOptions o;
    o.cell_size = h;
    o.seed = 1;
    const TetSoup soup = mesh_simple_domain(SimpleDomain::ball, o);
    const TetMesh m = build_tet_mesh(soup.points, soup.tets);
    for (std::uint64_t k = 0; k < 2; ++k) {
      const std::uint64_t seed = ctx.seed + k;
      TetMesh mk = m;  // the correction edits the mesh (step 1)
      OctField f = field_from_frames(mk, uniform_random_frames(mk.num_tets(), seed));
      CorrectionOptions opt;
      opt.decompose_candidates = h > 0.25 ? 4 : 0;  // step (3) costs seconds on the larger balls
      const CorrectionReport r = correct_field(mk, f, table, opt);
      const std::string where = "ball h=" + std::to_string(h).substr(0, 4) + " (" + std::to_string(m.num_tets()) +
                                " tets), random seed " + std::to_string(seed);
      try {
        validate(mk, f);
        v.check(true, "");
      } catch (const std::exception& e) {
        v.fail(where + ": " + e.what());
      }
      v.check(r.after.compound_edges <= r.before.compound_edges, where + ": compound edges grew");
      v.check(r.after.non_meshable_edges <= r.before.non_meshable_edges, where + ": non-meshable edges grew");
      v.check(r.after == check_meshability(mk, f, table).counts, where + ": final counts differ from a fresh check");
      v.note(where + ": before " + line(r.before) + "; after " + line(r.after) + "; " +
             std::to_string(r.operations.at("split")) + " splits, " + std::to_string(r.operations.at("decompose")) +
             " detachments" + (opt.decompose_candidates ? "" : " (step 3 off)") + ", " +
             std::to_string(r.operations.at("zip")) + " zips");
    }
  }
}
