// The seamless map (core/param/seamless/, thesis 7.5.1) of hex-induced fields
// (core/mesh/hex_to_tet.h, exact matchings): the hex mesh itself is a valid seamless map (up to
// scale), so the map must be valid (locally injective, conforming, aligned, the field's indices
// reproduced), and its singular edges must be the hex mesh's. The comparison is read from the
// map file as `hexable param -o` writes it (per-corner `u`, docs/formats.md "Seamless map") with
// the claim's own geometry: about every hex edge, the sum of the dihedral angles of the image
// tetrahedra must be the hex valence times pi/2 (the number of hexahedra about the edge: a
// quarter turn each), every image tetrahedron must be positive, and every boundary face must lie in
// a plane u_k = const. Inputs: edge fans of
// valence 3-6, jittered, twisted and pillowed grids and seeded random hex meshes, each field
// written as a field file and read back.
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "core/field/field_io.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/seamless/map_vtk.h"
#include "core/param/seamless/seamless_map.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

struct Counts {
  int meshes = 0, optimised = 0, hex_edges = 0, singular = 0, boundary_singular = 0, tets = 0, boundary_faces = 0;
};

std::string temp_path(const std::string& what) {
  return (std::filesystem::temp_directory_path() /
          ("hexable_param_hex_induced_" + std::to_string(getpid()) + "_" + what + ".vtk")).string();
}

// The map file's corners: per tetrahedron, its mesh vertices and their u.
struct MapFile {
  std::vector<std::array<int, 4>> vertex;
  std::vector<std::array<Eigen::Vector3d, 4>> u;
};

MapFile read_map(const std::string& path) {
  const io::VtkLegacy v = io::read_vtk_legacy(path);
  const io::VtkArray* u = v.find_point_data("u");
  const io::VtkArray* vertex = v.find_point_data("vertex");
  if (!u || !vertex) throw Error(path + ": no point data u and vertex");
  MapFile f;
  for (int c = 0; c < v.num_cells(); ++c) {
    const auto ids = v.cell(c);
    std::array<int, 4> vs;
    std::array<Eigen::Vector3d, 4> us;
    for (int k = 0; k < 4; ++k) {
      vs[k] = static_cast<int>(vertex->values[ids[k]]);
      us[k] = Eigen::Vector3d(u->values[3 * ids[k]], u->values[3 * ids[k] + 1], u->values[3 * ids[k] + 2]);
    }
    f.vertex.push_back(vs);
    f.u.push_back(us);
  }
  return f;
}

// Sum over the image tetrahedra containing {a, b} of their dihedral angles at the image edge.
double image_angle(const MapFile& f, const std::vector<int>& tets, int a, int b) {
  double angle = 0;
  for (int t : tets) {
    Eigen::Vector3d ua = Eigen::Vector3d::Zero(), ub = ua, w[2];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      if (f.vertex[t][k] == a) ua = f.u[t][k];
      else if (f.vertex[t][k] == b) ub = f.u[t][k];
      else w[n++] = f.u[t][k];
    }
    const Eigen::Vector3d d = (ub - ua).normalized();
    const Eigen::Vector3d x = (w[0] - ua) - (w[0] - ua).dot(d) * d, y = (w[1] - ua) - (w[1] - ua).dot(d) * d;
    angle += std::atan2(x.cross(y).norm(), x.dot(y));
  }
  return angle;
}

// Every boundary face of the map file in a plane u_k = const of its tetrahedron's chart.
void check_boundary_planes(const TetMesh& m, const MapFile& mf, const std::string& what, Counts& c,
                           hexable::proofs::Verdict& v) {
  for (int h = 0; h < m.num_half_faces(); ++h) {
    if (m.opposite[h] >= 0) continue;
    const int t = m.half_face_tet(h);
    double flattest = std::numeric_limits<double>::infinity(), scale = 1;
    for (int a = 0; a < 3; ++a) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int x : m.half_face_vertices(h))
        for (int k = 0; k < 4; ++k)
          if (mf.vertex[t][k] == x) lo = std::min(lo, mf.u[t][k][a]), hi = std::max(hi, mf.u[t][k][a]);
      flattest = std::min(flattest, hi - lo), scale = std::max({scale, std::abs(lo), std::abs(hi)});
    }
    ++c.boundary_faces;
    v.check(flattest < 1e-9 * scale,
            what + ": boundary " + half_face_name(h) + " is in no plane u_k = const in the map file");
  }
}

void compare(const HexMesh& h, const std::string& what, Counts& c, hexable::proofs::Verdict& v) {
  const HexSplit split = split_hexes(h.points, h.hexes);
  const std::string field_path = temp_path("field"), map_path = temp_path("map");
  std::ofstream(field_path) << write_field_vtk(split.mesh, OctField{split.frames, split.matching});
  const FieldFile in = read_field(field_path);
  std::filesystem::remove(field_path);
  const OctField f = in.field(what);
  const SeamlessMap s = seamless_map(in.mesh, f, edge_types(in.mesh, f));
  if (!v.check(s.validity.valid, what + ": the map is not valid: " + s.validity.failure + " " + s.unmet)) return;
  std::ofstream(map_path) << write_map_vtk(in.mesh, s.map);
  const MapFile mf = read_map(map_path);
  std::filesystem::remove(map_path);
  ++c.meshes, c.optimised += s.optimisation.initial_residual > 1e-6, c.tets += in.mesh.num_tets();
  for (int t = 0; t < in.mesh.num_tets(); ++t) {
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = mf.u[t][k + 1] - mf.u[t][0];
    v.check(e.determinant() > 0, what + ": " + tet_name(t) + " is not positive in the map file");
  }
  check_boundary_planes(in.mesh, mf, what, c, v);
  std::vector<std::vector<int>> vertex_tets(in.mesh.num_vertices());
  for (int t = 0; t < static_cast<int>(mf.vertex.size()); ++t)
    for (int x : mf.vertex[t]) vertex_tets[x].push_back(t);
  const HexTopology topo = build_topology(h);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const auto [a, b] = topo.edge_vertices[e];
    std::vector<int> around;
    for (int t : vertex_tets[a])
      for (int x : mf.vertex[t]) around.push_back(x == b ? t : -1);
    std::erase(around, -1);
    const double quarter_turns = image_angle(mf, around, a, b) / (std::numbers::pi / 2);
    const int val = topo.edge_valence[e];
    const bool singular = topo.edge_boundary[e] ? val != 2 : val != 4;
    ++c.hex_edges, c.singular += singular, c.boundary_singular += singular && topo.edge_boundary[e];
    v.check(std::abs(quarter_turns - val) < 1e-3, what + ": hex edge v" + std::to_string(a) + "-v" + std::to_string(b) +
                                                       " of valence " + std::to_string(val) + " maps to " +
                                                       std::to_string(quarter_turns) + " quarter turns");
  }
}

}  // namespace

HEXABLE_CLAIM(param_hex_induced_map,
              "The seamless map of a hex-induced field is valid (locally injective, conforming, aligned, the "
              "field's indices reproduced), and the image angle about every hex edge, read from the written map "
              "file, is its hex valence times pi/2, and every boundary face lies in a plane u_k = const there",
              "thesis 7.5.1 (eqs. 7.1-7.2), 7.6 (a valid seamless map), 4.3", true) {
  Counts c;
  for (int valence = 3; valence <= 6; ++valence) compare(hex_edge_fan(valence, 1), "edge fan " + std::to_string(valence), c, v);
  compare(jittered_grid(2, 2, 2, 0.2, ctx.seed), "jittered grid", c, v);
  compare(twisted(jittered_grid(2, 2, 2, 0.1, ctx.seed + 1), 0.5), "twisted grid", c, v);
  Rng rng(ctx.seed);
  compare(random_pillow(structured_grid(2, 2, 2), rng, 3), "pillowed grid", c, v);
  compare(random_pillow(structured_grid(2, 2, 1), rng, 2), "pillowed slab", c, v);
  v.floor(c.meshes, 8, "hex meshes with a valid map");
  v.floor(c.optimised, 6, "meshes whose map was optimised (not conforming at the start)");
  v.floor(c.singular, 200, "singular hex edges compared");
  v.floor(c.singular - c.boundary_singular, 50, "interior singular hex edges compared");
  v.floor(c.boundary_faces, 500, "boundary faces read from the map file in a plane u_k = const");
  v.floor(c.boundary_singular, 150, "boundary hex edges of valence other than 2 compared");
  v.note("hex edges compared: " + std::to_string(c.hex_edges) + ", tetrahedra: " + std::to_string(c.tets));
}
