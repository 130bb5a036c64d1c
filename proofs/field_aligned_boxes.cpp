// The feature-aligned smooth field ([RSL16], core/field/sh/aligned_field.h), the input of the
// thesis' evaluation (7.4, 7.6.1): written to the field file with matchings and read back, it
// is aligned exactly (below 1e-6 degrees) on every boundary and feature triangle, and on
// axis-aligned boxes (random grid boxes, HexMe s01c) it is constant: no singular edge.
#include <filesystem>
#include <sstream>

#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/sh/aligned_field.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/generate/tet_grid.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/random.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;
using hexable::proofs::Verdict;

struct ReadBack {
  int singular = 0;
  int interior_edges = 0;    // the edges that could be singular
  int boundary_faces = 0;    // each is a feature triangle the alignment must have measured
  sh::AlignmentStats alignment;
};

// The field as a reader sees it: the file parsed again, frames from it, feature faces and
// alignment recomputed on the read mesh.
ReadBack read_back(const sh::AlignedField& a) {
  const std::string text = write_field_vtk(a.mesh, a.field);
  std::istringstream stream(text);
  const FieldFile in = field_from_vtk(io::read_vtk_legacy(stream, "aligned.vtk"), "aligned.vtk");
  const OctField f = in.field("aligned.vtk");
  ReadBack r;
  r.singular = static_cast<int>(sh::singular_edges(in.mesh, edge_types(in.mesh, f)).size());
  r.alignment = sh::face_alignment(in.mesh, in.frames, sh::feature_constraints(in.mesh));
  for (int e = 0; e < in.mesh.num_edges(); ++e) r.interior_edges += !in.mesh.edge_boundary[e];
  for (int h : in.mesh.opposite) r.boundary_faces += h < 0;
  return r;
}

// The alignment bound is empty on a mesh where no feature triangle was measured: every boundary
// triangle must be among the measured ones.
void check_alignment(Verdict& v, const ReadBack& r, const std::string& name) {
  v.check(r.alignment.max_deg < 1e-6, name + ": alignment " + std::to_string(r.alignment.max_deg) + " degrees");
  v.check(r.alignment.count >= r.boundary_faces, name + ": " + std::to_string(r.alignment.count) +
                                                     " feature triangle sides measured, fewer than its " +
                                                     std::to_string(r.boundary_faces) + " boundary triangles");
}

}  // namespace

HEXABLE_CLAIM(field_aligned_boxes,
              "The feature-aligned smooth field, read back from its file, has every boundary and feature "
              "triangle aligned to a frame axis within 1e-6 degrees, and is constant (no singular edge) on "
              "axis-aligned boxes: 8 random grid boxes, HexMe s01c, and aligned on 4 curved HexMe meshes and "
              "an industrial part (i10c)",
              "thesis 7.4, 7.6.1, 5.1.4 (alignment constraints)", true) {
  Rng rng(ctx.seed);
  int singular_meshes = 0;
  long triangles = 0, constant_edges = 0;
  for (int i = 0; i < 8; ++i) {
    const int nx = 1 + rng.below(5), ny = 1 + rng.below(5), nz = 1 + rng.below(5);
    const double h = rng.uniform(0.1, 2);
    const std::string name = "grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    const ReadBack r = read_back(sh::aligned_field(tet_grid(nx, ny, nz, h)));
    v.check(r.singular == 0, name + ": " + std::to_string(r.singular) + " singular edges");
    check_alignment(v, r, name);
    triangles += r.alignment.count;
    constant_edges += r.interior_edges;
  }
  const std::string dir = ctx.data_dir + "/hexme/";
  for (const char* file : {"s01c_cube.vtk", "s02c_prism.vtk", "s04c_tetrahedron.vtk", "s10c_cyl_cutsphere.vtk",
                           "n14c_octahedron.vtk", "i10c_simp.vtk"}) {
    if (!std::filesystem::exists(dir + file)) {
      v.fail("missing " + dir + file + " (data/hexme/README.md)");
      continue;
    }
    const ReadBack r = read_back(sh::aligned_field(read_tet_mesh(dir + file).mesh));
    if (std::string(file) == "s01c_cube.vtk") {
      v.check(r.singular == 0, std::string(file) + ": " + std::to_string(r.singular) + " singular edges");
      constant_edges += r.interior_edges;
    }
    check_alignment(v, r, file);
    singular_meshes += r.singular > 0;
    triangles += r.alignment.count;
  }
  // The boxes' interior edges are where a singular edge could appear; s01c alone has thousands.
  v.floor(constant_edges, 1000, "interior edges of boxes found regular");
  v.check(singular_meshes >= 2, "the curved meshes gave constant fields: the alignment check saw no singularity");
  v.note(std::to_string(singular_meshes) + " curved meshes with singular edges, " + std::to_string(triangles) +
         " feature triangle sides aligned");
}
