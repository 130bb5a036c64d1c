// Fuzz target: the frame field correction (core/repair/correction_driver.h) with step (0),
// arc tightening, on arbitrary matchings. The bytes choose, for each interior face of a fixed
// split 2 x 1 x 1 hex grid (48 tetrahedra; the lower x side a feature surface), a group element
// applied as a one-triangle twist of the constant field, and the annealing seed. Whatever the
// field, the driver must leave a valid mesh and field (validate_mesh_and_field: manifold,
// positively oriented, consistent feature tags, R_ji = R_ij^-1, identity on the boundary) and
// final counts equal to a fresh check.
#include <cstdint>
#include <cstdlib>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/edge_collapse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  static const SignatureTable table = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  static const TetMesh base = [] {
    const HexMesh h = jittered_grid(2, 1, 1, 0.1, 3);
    TetMesh m = split_hexes(h.points, h.hexes).mesh;
    m.tags.vertex.assign(m.num_vertices(), -1);
    m.tags.edge.assign(m.num_edges(), -1);
    m.tags.half_face.assign(m.num_half_faces(), -1);
    for (int f = 0; f < m.num_half_faces(); ++f)
      if (m.opposite[f] < 0 && m.half_face_normal(f)[0] < -0.9) m.tags.half_face[f] = 1;
    return m;
  }();
  TetMesh m = base;
  OctField f = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
  std::size_t k = 0;
  for (int h = 0; h < m.num_half_faces() && k < size; ++h) {
    if (m.opposite[h] < h) continue;
    const Oct r = f.matching[h] * Oct::from_id(data[k++] % Oct::order);
    f.matching[h] = r;
    f.matching[m.opposite[h]] = r.inverse();
  }
  CorrectionOptions o;
  o.max_rounds = 2;
  o.decompose_candidates = 2;
  o.tightening.anneal_sweeps = 8;
  o.tightening.anneal_rounds = 2;
  o.tightening.seed = k < size ? data[k] : 1;
  const CorrectionReport r = correct_field(m, f, table, o);
  validate_mesh_and_field(m, f);
  if (!(r.after == check_meshability(m, f, table).counts)) std::abort();
  return 0;
}
