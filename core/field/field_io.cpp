#include "core/field/field_io.h"

#include <cmath>
#include <fstream>
#include <span>
#include <sstream>

#include "core/io/file_extension.h"
#include "core/io/vtk_xml.h"
#include "core/io/text_reader.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

namespace hexable {

namespace {

constexpr int kTetType = 10;

const io::VtkArray* four_component_array(const io::VtkLegacy& vtk, const char* name, const char* layout,
                                         const std::string& file) {
  const io::VtkArray* a = vtk.find_cell_data(name);
  if (a && a->components != 4)
    throw Error(file + ": cell array '" + name + "' has " + std::to_string(a->components) + " components (expected 4: " +
                layout + ")");
  return a;
}

// The in-memory half-face of file half-face i of cell c (opposite the cell's vertex i). The mesh
// builder may reorder a tetrahedron's vertices (negative orientation) and merges repeated
// points, so the vertex is found by its id or, where it was merged, by its coordinates.
int half_face_of(const TetMesh& m, const io::VtkLegacy& vtk, int c, int t, int i) {
  for (int j = 0; j < 4; ++j)
    if (m.tets[t][j] == vtk.cell(c)[i]) return half_face(t, j);
  const auto& p = vtk.points[vtk.cell(c)[i]];
  for (int j = 0; j < 4; ++j)
    if (m.points[m.tets[t][j]] == Vec3{p[0], p[1], p[2]}) return half_face(t, j);
  throw Error("internal: cell " + std::to_string(c) + " does not match " + tet_name(t));
}

// Reads `matching`, checks ids, boundary identities and R_ji = R_ij^-1 (thesis 4.2).
std::vector<Oct> read_matchings(const io::VtkLegacy& vtk, const io::VtkArray& a, const TetMesh& m,
                                const std::vector<int>& cells, const std::string& file) {
  std::vector<Oct> r(m.num_half_faces(), Oct::identity());
  std::vector<int> file_slot(m.num_half_faces(), -1);
  auto where = [&](int h) {
    const int c = cells[h / 4];
    return file + ":" + std::to_string(vtk.cell_lines[c]) + ": cell " + std::to_string(c) + " (" + tet_name(h / 4) +
           "), half-face " + half_face_name(h) + " (matching[" + std::to_string(file_slot[h]) + "])";
  };
  for (int t = 0; t < m.num_tets(); ++t)
    for (int i = 0; i < 4; ++i) {
      const int h = half_face_of(m, vtk, cells[t], t, i);
      file_slot[h] = i;
      const double v = a.values[4 * static_cast<std::size_t>(cells[t]) + i];
      if (!(v >= 0 && v < Oct::order) || v != std::floor(v)) {
        std::ostringstream s;
        s << v;
        throw Error(where(h) + ": matching " + s.str() + " is not a group id (an integer 0..23)");
      }
      r[h] = Oct::from_id(static_cast<int>(v));
    }
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0 && !r[h].is_identity())
      throw Error(where(h) + ": boundary half-face with matching " + std::to_string(r[h].id()) +
                  " (a boundary half-face carries the identity, 0)");
    if (o > h && r[o] != r[h].inverse())
      throw Error(where(h) + " and " + where(o) + ": matchings " + std::to_string(r[h].id()) + " and " +
                  std::to_string(r[o].id()) + " are not inverse (R_ji != R_ij^-1)");
  }
  return r;
}

}  // namespace

OctField FieldFile::field(const std::string& file) const {
  if (frames.empty()) throw Error(file + ": no 'frame' cell array");
  if (matching.empty()) return field_from_frames(mesh, frames);
  return {frames, matching};
}

void normalise_file_frames(std::vector<Quat>& frames, const std::string& file, const std::vector<int>& cells,
                           std::vector<std::string>& warnings) {
  for (int t = 0; t < static_cast<int>(frames.size()); ++t) {
    try {
      std::vector<Quat> one = {frames[t]};
      normalise_frames(one);
    } catch (const Error&) {
      const std::string where = cells.empty() ? tet_name(t) : "cell " + std::to_string(cells[t]) + " (" + tet_name(t) + ")";
      throw Error(file + ": " + where + ": frame quaternion is zero or not finite");
    }
  }
  std::vector<std::string> w;
  normalise_frames(frames, &w);
  for (const auto& s : w) warnings.push_back(file + ": " + s);
}

FieldFile field_from_vtk(const io::VtkLegacy& vtk, const std::string& file) {
  const io::VtkArray* frame = four_component_array(vtk, "frame", "w x y z", file);
  const io::VtkArray* matching = four_component_array(vtk, "matching", "one group id per half-face", file);
  if (matching && !frame) throw Error(file + ": cell array 'matching' without 'frame'");
  TetMeshFile tf = tet_mesh_from_vtk(vtk, file);
  FieldFile out{std::move(tf.mesh), {}, {}, 0, std::move(tf.warnings)};
  if (!frame) return out;
  std::vector<int> cells;
  for (int c = 0; c < vtk.num_cells(); ++c)
    if (vtk.cell_types[c] == kTetType) {
      const double* v = frame->values.data() + 4 * static_cast<std::size_t>(c);
      out.frames.push_back({v[0], v[1], v[2], v[3]});
      cells.push_back(c);
    }
  normalise_file_frames(out.frames, file, cells, out.warnings);
  if (!matching) return out;
  out.matching = read_matchings(vtk, *matching, out.mesh, cells, file);
  int first = -1;
  out.frame_disagreements = frame_disagreements(out.mesh, {out.frames, out.matching}, &first);
  if (out.frame_disagreements > 0)
    out.warnings.push_back(file + ": the frames' closest() matching differs from the file's on " +
                           std::to_string(out.frame_disagreements) + " interior faces (first: " +
                           half_face_name(first) + "); the file's matchings are used");
  return out;
}

FieldFile read_field(const std::string& path) {
  const std::string ext = io::file_extension(path);
  if (ext == ".vtk") return field_from_vtk(io::read_vtk_legacy(path), path);
  if (ext == ".vtu") return field_from_vtk(io::read_vtu(path), path);
  TetMeshFile tf = read_tet_mesh(path);
  return {std::move(tf.mesh), {}, {}, 0, std::move(tf.warnings)};
}

std::string write_field_vtk(const TetMesh& m, const OctField& f) {
  validate(m, f);
  io::VtkLegacy vtk;
  vtk.title = "hexable octahedral field";
  vtk.points.assign(m.points.begin(), m.points.end());
  io::VtkArray frames{"frame", 4, {}}, matching{"matching", 4, {}}, ids{"CellEntityIds", 1, {}};
  // For pictures (docs/visualizing.md): the frame axes u, v, w (the columns of the rotation) as
  // cell vectors to glyph, and `id`, the element's number (t12, v3, e7, f9 -> 12, 3, 7, 9).
  io::VtkArray axis[3] = {{"axis_u", 3, {}}, {"axis_v", 3, {}}, {"axis_w", 3, {}}}, id{"id", 1, {}};
  frames.values.reserve(4 * f.frames.size());
  matching.values.reserve(4 * f.frames.size());
  for (int t = 0; t < m.num_tets(); ++t) {
    vtk.add_cell(kTetType, m.tets[t]);
    frames.values.insert(frames.values.end(), f.frames[t].begin(), f.frames[t].end());
    for (int i = 0; i < 4; ++i) matching.values.push_back(f.matching[half_face(t, i)].id());
    ids.values.push_back(0);
    const Mat3d r = quat_to_matrix(f.frames[t]);
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) axis[a].values.push_back(r[k][a]);
    id.values.push_back(t);
  }
  // Feature cells (thesis 6.2), so that a repaired field keeps its constraints; their `frame`
  // and `matching` values are placeholders, ignored on reading.
  auto feature = [&](int type, std::span<const int> v, int tag, int element) {
    vtk.add_cell(type, v);
    frames.values.insert(frames.values.end(), {1, 0, 0, 0});
    matching.values.insert(matching.values.end(), {0, 0, 0, 0});
    ids.values.push_back(tag);
    for (auto& a : axis) a.values.insert(a.values.end(), {0, 0, 0});
    id.values.push_back(element);
  };
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.tags.vertex[v] >= 0) feature(1, std::array<int, 1>{v}, m.tags.vertex[v], v);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) feature(3, m.edges[e], m.tags.edge[e], e);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.tags.half_face[h] >= 0 && (m.opposite[h] < 0 || h < m.opposite[h]))
      feature(5, m.half_face_vertices(h), m.tags.half_face[h], h);
  const bool has_features = vtk.num_cells() > m.num_tets();
  vtk.cell_data.push_back(std::move(frames));
  vtk.cell_data.push_back(std::move(matching));
  if (has_features) vtk.cell_data.push_back(std::move(ids));
  for (auto& a : axis) vtk.cell_data.push_back(std::move(a));
  vtk.cell_data.push_back(std::move(id));
  return io::write_vtk_legacy(vtk);
}

std::vector<Quat> read_qtn(std::istream& in, const std::string& file, int expected) {
  io::TextReader r(in, file);
  r.set_comment_char('#');
  std::vector<Quat> q;
  while (!r.at_end()) {
    if (static_cast<int>(q.size()) == expected) r.fail("more than " + std::to_string(expected) + " quaternions");
    Quat x{};
    x[0] = r.real("w");
    x[1] = r.real("x");
    x[2] = r.real("y");
    x[3] = r.real("z");
    for (double v : x)
      if (!std::isfinite(v)) r.fail("cell " + std::to_string(q.size()) + ": quaternion is not finite");
    q.push_back(x);
  }
  if (static_cast<int>(q.size()) != expected)
    throw Error(file + ": " + std::to_string(q.size()) + " quaternions for " + std::to_string(expected) + " tetrahedra");
  return q;
}

std::vector<Quat> read_qtn(const std::string& path, int expected) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  return read_qtn(in, path, expected);
}

std::string write_qtn(const std::vector<Quat>& frames) {
  std::ostringstream out;
  out.precision(17);
  for (const Quat& q : frames) out << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  return out.str();
}

}  // namespace hexable
