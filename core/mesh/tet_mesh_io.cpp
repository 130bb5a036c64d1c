#include "core/mesh/tet_mesh_io.h"

#include <algorithm>
#include <cmath>

#include "core/io/file_extension.h"
#include "core/io/gmsh_msh.h"
#include "core/io/vtk_xml.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_orientation.h"
#include "core/util/error.h"

namespace hexable {

namespace {

// Every point of a file must be finite, used by a tetrahedron or not: NaN would break the
// ordering that merges repeated points (not a strict weak order), and a NaN the mesh does not
// use is still a damaged file (docs/formats.md, "Tet meshes and octahedral fields").
std::vector<Vec3> finite_points(const std::vector<std::array<double, 3>>& p, const std::string& file) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (double x : p[i])
      if (!std::isfinite(x))
        throw Error(file + ": point " + vert_name(static_cast<int>(i)) +
                    " (counting from 0) has a coordinate that is not finite");
  return {p.begin(), p.end()};
}

// Some gmsh meshes repeat a node (two ids, identical coordinates), which cuts the tetrahedra
// around it apart. Each repeated point maps to its first id; the copies stay, unused. Points
// that one tetrahedron joins are distinct vertices at one position (the crossing diagonals of a
// flat tetrahedron split at their midpoints) and are kept apart.
std::vector<int> merge_repeated_points(const std::vector<Vec3>& p, const std::vector<std::array<int, 4>>& tets,
                                       const std::string& file, std::vector<std::string>& warnings) {
  std::vector<int> order(p.size()), to(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = static_cast<int>(i), to[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p[a] != p[b] ? p[a] < p[b] : a < b; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p[order[k]] == p[order[k - 1]]) to[order[k]] = to[order[k - 1]];
  std::vector<char> apart(p.size(), 0);  // per first id: its copies share a tetrahedron
  for (const auto& t : tets)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        if (t[i] != t[j] && to[t[i]] == to[t[j]]) apart[to[t[i]]] = 1;
  int merged = 0, first = -1, kept = 0, first_kept = -1;
  for (std::size_t x = 0; x < p.size(); ++x) {
    if (to[x] == static_cast<int>(x)) continue;
    if (apart[to[x]]) {
      if (kept++ == 0) first_kept = static_cast<int>(x);
      continue;
    }
    if (merged++ == 0) first = static_cast<int>(x);
  }
  if (merged > 0)
    warnings.push_back(file + ": " + std::to_string(merged) + " repeated points merged (first: " +
                       vert_name(first) + " = " + vert_name(to[first]) + ")");
  if (kept > 0)
    warnings.push_back(file + ": " + std::to_string(kept) + " points at the position of another kept apart, a "
                       "tetrahedron joins them (first: " + vert_name(first_kept) + " at " + vert_name(to[first_kept]) + ")");
  for (std::size_t x = 0; x < p.size(); ++x)
    if (apart[to[x]]) to[x] = static_cast<int>(x);
  return to;
}

std::vector<std::array<int, 4>> renumbered(std::vector<std::array<int, 4>> tets, const std::vector<int>& to) {
  for (auto& t : tets)
    for (int& v : t) v = to[v];
  return tets;
}

// build_tet_mesh() with the file name on its errors and warnings.
TetMesh build_from_file(const std::vector<Vec3>& points, std::vector<std::array<int, 4>> tets,
                        const std::string& file, std::vector<std::string>& warnings,
                        TetOrientation how = TetOrientation::kFaces) {
  std::vector<std::string> w;
  TetMesh m;
  try {
    m = build_tet_mesh_oriented(points, std::move(tets), &w, how);
  } catch (const Error& e) {
    throw Error(file + ": " + e.what());
  }
  for (const auto& s : w) warnings.push_back(file + ": " + s);
  return m;
}

// Whether the cycle f is one of the half-faces of an OpenVolumeMesh cell built from t: (v0 v1 v2),
// (v0 v2 v3), (v0 v3 v1), (v1 v3 v2), up to rotation. The four of a polyhedron orient the sphere
// of its boundary consistently exactly when each is one of them.
bool kernel_half_face(const std::array<int, 4>& t, const std::vector<int>& f) {
  static constexpr int kKernel[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  for (const auto& k : kKernel)
    for (int r = 0; r < 3; ++r)
      if (f[0] == t[k[r]] && f[1] == t[k[(r + 1) % 3]] && f[2] == t[k[(r + 2) % 3]]) return true;
  return false;
}

}  // namespace

TetMeshFile tet_mesh_from_vtk(const io::VtkLegacy& vtk, const std::string& file) {
  TetMeshFile out;
  std::vector<std::array<int, 4>> tets;
  std::vector<TaggedCell> features;
  const io::VtkArray* ids = vtk.find_cell_data("CellEntityIds");
  const std::vector<Vec3> points = finite_points(vtk.points, file);
  for (int c = 0; c < vtk.num_cells(); ++c)
    if (const auto cell = vtk.cell(c); vtk.cell_types[c] == 10 && cell.size() == 4)
      tets.push_back({cell[0], cell[1], cell[2], cell[3]});
  const std::vector<int> to = merge_repeated_points(points, tets, file, out.warnings);
  tets = renumbered(std::move(tets), to);
  int skipped = 0, first_skipped = -1;
  auto where = [&](int c) {
    return file + ":" + std::to_string(vtk.cell_lines[c]) + ": cell " + std::to_string(c);
  };
  for (int c = 0; c < vtk.num_cells(); ++c) {
    const auto cell = vtk.cell(c);
    const int type = vtk.cell_types[c];
    const int want = type == 10 ? 4 : type == 1 ? 1 : type == 3 ? 2 : type == 5 ? 3 : -1;
    if (want < 0) {
      if (skipped++ == 0) first_skipped = c;
      continue;
    }
    if (static_cast<int>(cell.size()) != want)
      throw Error(where(c) + ": VTK type " + std::to_string(type) + " with " +
                  std::to_string(cell.size()) + " vertices (expected " + std::to_string(want) + ")");
    if (type != 10 && ids) {
      const double tag = ids->values[static_cast<std::size_t>(c) * ids->components];
      if (!(std::abs(tag) < 1e9) || tag != std::floor(tag))
        throw Error(where(c) + ": CellEntityIds value is not an integer");
      TaggedCell f{{}, static_cast<int>(tag), where(c)};
      for (int v : cell) f.vertices.push_back(to[v]);
      features.push_back(std::move(f));
    }
  }
  if (skipped > 0)
    out.warnings.push_back(file + ": " + std::to_string(skipped) +
                           " cells of other types skipped (first: cell " + std::to_string(first_skipped) +
                           ", VTK type " + std::to_string(vtk.cell_types[first_skipped]) + ")");
  if (tets.empty()) throw Error(file + ": no tetrahedra (VTK cell type 10)");
  out.mesh = build_from_file(points, std::move(tets), file, out.warnings);
  apply_feature_tags(out.mesh, features);
  return out;
}

TetMeshFile tet_mesh_from_medit(const io::Medit& medit, const std::string& file) {
  TetMeshFile out;
  const io::MeditElements* tet = medit.find("Tetrahedra");
  if (!tet || tet->size() == 0) throw Error(file + ": no Tetrahedra section");
  std::vector<std::array<int, 4>> tets;
  const std::vector<Vec3> points = finite_points(medit.vertices, file);
  for (int i = 0; i < tet->size(); ++i) {
    const auto e = tet->element(i);
    tets.push_back({e[0], e[1], e[2], e[3]});
  }
  const std::vector<int> to = merge_repeated_points(points, tets, file, out.warnings);
  tets = renumbered(std::move(tets), to);
  out.mesh = build_from_file(points, std::move(tets), file, out.warnings);
  int skipped = 0;
  std::vector<TaggedCell> features;
  for (const char* key : {"Edges", "Triangles"}) {
    const io::MeditElements* sec = medit.find(key);
    if (!sec) continue;
    for (int i = 0; i < sec->size(); ++i) {
      std::vector<int> e;
      for (int v : sec->element(i)) e.push_back(to[v]);
      const bool is_edge = sec->nodes == 2;
      const bool ok = is_edge ? find_edge(out.mesh, e[0], e[1]) >= 0
                              : find_face(out.mesh, e[0], e[1], e[2]) >= 0;
      if (!ok) {
        ++skipped;
        continue;
      }
      features.push_back({e, sec->refs[i],
                          file + ":" + std::to_string(sec->lines[i]) + ": " + key + " " + std::to_string(i + 1)});
    }
  }
  if (skipped > 0)
    out.warnings.push_back(file + ": " + std::to_string(skipped) +
                           " Edges/Triangles that are not mesh edges or faces skipped");
  apply_feature_tags(out.mesh, features);
  return out;
}

// OpenVolumeMesh orders a tetrahedron's vertices from its half-faces: the cycle of the first,
// then the vertex off it (TetrahedralMeshTopologyKernel::get_cell_vertices). Its kernel lists
// the half-faces of a cell built from (v0 v1 v2 v3) as (v0 v1 v2), (v0 v2 v3), (v0 v3 v1),
// (v1 v3 v2), so that order is the one the cell was built from (docs/formats.md). Orientation is
// taken from the half-faces, not the rounded coordinates; the handedness of the file is that of
// the majority of its cells of nonzero volume (as listed on a tie): a file whose cells are all
// mirrored is accepted; a cell of zero
// volume or inverted against the others by the coordinates is kept with a warning; a half-face
// used twice is an error naming the polyhedron.
TetMeshFile tet_mesh_from_ovm(const io::Ovm& ovm, const std::string& file) {
  TetMeshFile out;
  std::vector<std::array<int, 4>> tets;
  const auto points = finite_points(ovm.vertices, file);
  std::vector<int> used(2 * static_cast<std::size_t>(ovm.faces.size()), -1);
  auto where = [&](int c) {
    return file + ":" + std::to_string(ovm.polyhedra.lines[c]) + ": polyhedron " + std::to_string(c);
  };
  int positive = 0, negative = 0;  // cells of clearly positive and clearly negative volume as listed
  for (int c = 0; c < ovm.polyhedra.size(); ++c) {
    const auto hfs = ovm.polyhedra[c];
    if (hfs.size() != 4) throw Error(where(c) + ": " + std::to_string(hfs.size()) + " faces (not a tetrahedron)");
    for (int x : hfs) {
      if (used[x] >= 0)
        throw Error(where(c) + ": half-face " + std::to_string(x) + " is also a half-face of polyhedron " +
                    std::to_string(used[x]) + " (the two lie on the same side of face " + std::to_string(x / 2) + ")");
      used[x] = c;
    }
    const auto f0 = ovm.halfface_vertices(hfs[0]);
    if (f0.size() != 3) throw Error(where(c) + ": a face is not a triangle");
    std::array<int, 4> t = {f0[0], f0[1], f0[2], -1};
    for (std::size_t k = 1; k < 4; ++k) {
      const auto f = ovm.halfface_vertices(hfs[k]);
      if (f.size() != 3) throw Error(where(c) + ": a face is not a triangle");
      for (int v : f)
        if (v != t[0] && v != t[1] && v != t[2]) t[3] = v;
    }
    if (t[3] < 0) throw Error(where(c) + ": its faces do not span four vertices");
    for (std::size_t k = 1; k < 4; ++k)
      if (!kernel_half_face(t, ovm.halfface_vertices(hfs[k])))
        throw Error(where(c) + ": half-face " + std::to_string(hfs[k]) + " is oriented against half-face " +
                    std::to_string(hfs[0]) + " of the same polyhedron (inconsistent orientation)");
    const std::array<int, 4> mirrored = {t[0], t[1], t[3], t[2]};
    positive += !is_degenerate_tet(points, t);
    negative += !is_degenerate_tet(points, mirrored);
    tets.push_back(t);
  }
  if (tets.empty()) throw Error(file + ": no polyhedra");
  // Cells of zero volume vote for neither handedness, and a tie keeps the cells as listed: so the
  // cells written back (mirrored or not) are read the same way again.
  if (negative > positive) {
    for (auto& t : tets) std::swap(t[2], t[3]);
    out.warnings.push_back(file + ": every polyhedron lists its half-faces mirrored (outward normals)");
  }
  out.mesh = build_from_file(points, std::move(tets), file, out.warnings, TetOrientation::kListed);
  return out;
}

// gmsh: tetrahedra (type 4) in file order; points (15), lines (1) and triangles (2) are feature
// cells tagged by their physical tag, or by their elementary tag when their entity is in no
// physical group; other types are skipped with one warning.
TetMeshFile tet_mesh_from_msh(const io::Msh& msh, const std::string& file) {
  TetMeshFile out;
  const std::vector<Vec3> points = finite_points(msh.points, file);
  std::vector<std::array<int, 4>> tets;
  if (const io::MshElements* b = msh.find(4))
    for (int i = 0; i < b->size(); ++i) tets.push_back({b->element(i)[0], b->element(i)[1], b->element(i)[2], b->element(i)[3]});
  const std::vector<int> to = merge_repeated_points(points, tets, file, out.warnings);
  tets = renumbered(std::move(tets), to);
  std::vector<TaggedCell> features;
  std::string skipped;
  for (const io::MshElements& b : msh.types) {
    if (b.type != 4 && b.type != 15 && b.type != 1 && b.type != 2) {
      skipped += (skipped.empty() ? "" : ", ") + std::to_string(b.size()) + " of type " + std::to_string(b.type) +
                 " (first on line " + std::to_string(b.lines[0]) + ")";
      continue;
    }
    for (int i = 0; i < b.size(); ++i) {
      if (b.type == 4) continue;
      const auto e = b.element(i);
      TaggedCell f{{}, b.physical[i] > 0 ? b.physical[i] : b.entity[i],
                   file + ":" + std::to_string(b.lines[i]) + ": element of type " + std::to_string(b.type)};
      for (int v : e) f.vertices.push_back(to[v]);
      features.push_back(std::move(f));
    }
  }
  if (!skipped.empty()) out.warnings.push_back(file + ": elements skipped: " + skipped);
  if (tets.empty())
    throw Error(file + ": no tetrahedra (gmsh element type 4" +
                (msh.find(11) ? "; second-order tetrahedra (type 11) are not read: mesh with order 1)" : ")"));
  out.mesh = build_from_file(points, std::move(tets), file, out.warnings);
  apply_feature_tags(out.mesh, features);
  return out;
}

TetMeshFile read_tet_mesh(const std::string& path) {
  const std::string ext = io::file_extension(path);
  if (ext == ".vtk") return tet_mesh_from_vtk(io::read_vtk_legacy(path), path);
  if (ext == ".mesh") return tet_mesh_from_medit(io::read_medit(path), path);
  if (ext == ".ovm") return tet_mesh_from_ovm(io::read_ovm(path), path);
  if (ext == ".msh") return tet_mesh_from_msh(io::read_msh(path), path);
  if (ext == ".vtu") return tet_mesh_from_vtk(io::read_vtu(path), path);
  throw Error(path + ": unknown tet mesh format (expected .vtk, .vtu, .mesh, .msh or .ovm)");
}

std::string write_tet_mesh_vtk(const TetMesh& m) {
  io::VtkLegacy vtk;
  vtk.title = "hexable tet mesh";
  vtk.points = m.points;
  for (const auto& t : m.tets) vtk.add_cell(10, t);
  return io::write_vtk_legacy(vtk);
}

}  // namespace hexable
