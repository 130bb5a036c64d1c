#include "core/mesh/hex_to_tet.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/rotation.h"
#include "core/util/wedge_angle.h"

namespace hexable {

namespace {
// Faces of a VTK hexahedron, outward for a positively oriented one.
constexpr int kHexFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// Parametric corners of the VTK hexahedron.
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

int local_of(const std::array<int, 8>& hex, int v) {
  for (int i = 0; i < 8; ++i)
    if (hex[i] == v) return i;
  return -1;
}

// The axes [d1 | d3 | n] of quad f of `hex` seen from its corner at global vertex v0 towards
// v1 and v3, n the direction through the quad pointing out of (sign +1) or into (-1) the hex.
Mat3d quad_frame(const std::array<int, 8>& hex, int f, int v0, int v1, int v3, int sign) {
  const int l0 = local_of(hex, v0), l1 = local_of(hex, v1), l3 = local_of(hex, v3);
  int in = -1;  // a corner not on the quad, to find the inward direction
  for (int i = 0; i < 8; ++i)
    if (std::find(std::begin(kHexFace[f]), std::end(kHexFace[f]), i) == std::end(kHexFace[f])) in = i;
  Mat3d m{};
  for (int k = 0; k < 3; ++k) {
    m[k][0] = kCorner[l1][k] - kCorner[l0][k];
    m[k][1] = kCorner[l3][k] - kCorner[l0][k];
  }
  // The normal axis is the one in which the quad's corners agree; out is away from `in`.
  for (int k = 0; k < 3; ++k) {
    if (m[k][0] != 0 || m[k][1] != 0) continue;
    const int out = kCorner[l0][k] - kCorner[in][k];
    m[k][2] = sign * out;
  }
  return m;
}

// R with R * a == b column by column, for signed permutation matrices a and b.
Oct transition(const Mat3d& a, const Mat3d& b) {
  Mat3d r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += b[i][k] * a[j][k];
  return closest(r);
}

Vec3 centre(const std::vector<Vec3>& p, const int* ids, int n) {
  Vec3 c = {0, 0, 0};
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) c[k] += p[ids[i]][k] / n;
  return c;
}

// The frames of the two tetrahedra of a hexahedron at one of its edges differ by a turn about
// the edge of (wedge - 90 degrees); the twist sums of edge_type.h see turns of up to a half turn,
// so the two faces of every hex edge must meet at less than 270 degrees. `tets` ends with the
// 24 tetrahedra (a, b, face centre, cell centre) of hexahedron h.
void check_wedges(const std::vector<Vec3>& p, const std::vector<std::array<int, 4>>& tets, int h) {
  std::array<std::pair<std::array<int, 2>, double>, 24> angle;
  for (int k = 0; k < 24; ++k) {
    const auto& t = tets[tets.size() - 24 + k];
    angle[k] = {{std::min(t[0], t[1]), std::max(t[0], t[1])}, wedge_angle(p[t[0]], p[t[1]], p[t[2]], p[t[3]])};
  }
  std::sort(angle.begin(), angle.end());
  for (int k = 0; k < 24; k += 2)
    if (!(angle[k].second + angle[k + 1].second < 1.5 * M_PI))
      throw Error("h" + std::to_string(h) + ": its faces at hex edge " + vert_name(angle[k].first[0]) + "-" +
                  vert_name(angle[k].first[1]) + " meet at 270 degrees or more (too concave for the 24-tet split)");
}

// Frame of tetrahedron t = (a, b, face centre, cell centre) of the split, a and b at local
// corners la and lb of its hexahedron, on face f: parametric a -> b to the edge, the parametric
// normal of f to the outward normal of the face triangle (opposite the cell centre).
Quat tet_frame(const TetMesh& m, int t, int la, int lb, int f) {
  const Vec3 e = unit(sub(m.points[m.tets[t][1]], m.points[m.tets[t][0]]));
  Vec3 n = m.half_face_normal(half_face(t, 3));
  const double d = dot(n, e);  // zero up to rounding: the triangle contains the edge
  for (int k = 0; k < 3; ++k) n[k] -= d * e[k];
  n = unit(n);
  const Vec3 world[3] = {e, n, cross(e, n)};
  Vec3 pe{}, pn{};
  for (int k = 0; k < 3; ++k) pe[k] = kCorner[lb][k] - kCorner[la][k];
  pn[dir_axis(kHexFaceNormal[f])] = dir_sign(kHexFaceNormal[f]);
  const Vec3 param[3] = {pe, pn, cross(pe, pn)};
  Mat3d r{};
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] += world[c][i] * param[c][j];
  return matrix_to_quat(r);
}
}  // namespace

HexSplit split_hexes(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes) {
  const int nv = static_cast<int>(points.size());
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int v : hexes[h])
      if (v < 0 || v >= nv)
        throw Error("h" + std::to_string(h) + ": vertex id " + std::to_string(v) + " out of range");
  // Shared face centres: sort the 6 faces of every hexahedron by their vertex set.
  struct Face {
    std::array<int, 4> key;
    int hex, face;
  };
  std::vector<Face> faces;
  faces.reserve(6 * hexes.size());
  for (int h = 0; h < static_cast<int>(hexes.size()); ++h)
    for (int f = 0; f < 6; ++f) {
      Face x{{}, h, f};
      for (int i = 0; i < 4; ++i) x.key[i] = hexes[h][kHexFace[f][i]];
      std::sort(x.key.begin(), x.key.end());
      faces.push_back(x);
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.key != b.key ? a.key < b.key : a.hex < b.hex;
  });
  std::vector<Vec3> pts = points;
  std::vector<int> face_vertex(6 * hexes.size());
  std::vector<std::pair<Face, Face>> shared;  // quads of two hexahedra
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2)
      throw Error("h" + std::to_string(faces[i + 2].hex) + ": its quad is shared by more than two hexahedra");
    const int id = static_cast<int>(pts.size());
    pts.push_back(centre(points, faces[i].key.data(), 4));
    for (std::size_t k = i; k < j; ++k) face_vertex[6 * faces[k].hex + faces[k].face] = id;
    if (j - i == 2) shared.emplace_back(faces[i], faces[i + 1]);
    i = j;
  }
  HexSplit out;
  std::vector<std::array<int, 4>> tets;
  for (int h = 0; h < static_cast<int>(hexes.size()); ++h) {
    const int c = static_cast<int>(pts.size());
    pts.push_back(centre(points, hexes[h].data(), 8));
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < 4; ++i) {
        // The face is outward, so (a, b, face centre) seen from the cell centre is clockwise:
        // swapping makes the tetrahedron positively oriented for a convex hexahedron.
        const std::array<int, 4> t = {hexes[h][kHexFace[f][(i + 1) % 4]], hexes[h][kHexFace[f][i]],
                                      face_vertex[6 * h + f], c};
        if (!(tet_signed_volume(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]) > 0))
          throw Error("h" + std::to_string(h) + ": inverted or degenerate hexahedron (the tetrahedron of its " +
                      "24-tet split on face " + std::to_string(f) + " at hex edge " + vert_name(t[0]) + "-" +
                      vert_name(t[1]) + " is not positively oriented)");
        tets.push_back(t);
        out.tet_hex.push_back(h);
      }
    check_wedges(pts, tets, h);
  }
  out.mesh = build_tet_mesh(std::move(pts), std::move(tets));
  // After the orientation checks: the quads of two positively oriented hexahedra are seen with
  // opposite orientations, so every transition is a rotation.
  std::vector<Oct> quad_transition(6 * hexes.size());  // from the hex to its neighbour
  for (const auto& [a, b] : shared) {
    const int* fa = kHexFace[a.face];
    const int v0 = hexes[a.hex][fa[0]], v1 = hexes[a.hex][fa[1]], v3 = hexes[a.hex][fa[3]];
    const Oct r = transition(quad_frame(hexes[a.hex], a.face, v0, v1, v3, 1),
                             quad_frame(hexes[b.hex], b.face, v0, v1, v3, -1));
    quad_transition[6 * a.hex + a.face] = r;
    quad_transition[6 * b.hex + b.face] = r.inverse();
  }
  out.frames.resize(out.mesh.num_tets());
  for (int t = 0; t < out.mesh.num_tets(); ++t) {
    const int f = (t % 24) / 4, i = t % 4;
    out.frames[t] = tet_frame(out.mesh, t, kHexFace[f][(i + 1) % 4], kHexFace[f][i], f);
  }
  // The face of tet 24h + 4f + i opposite the cell centre (local vertex 3) lies on quad f of
  // hexahedron h.
  out.matching.assign(out.mesh.num_half_faces(), Oct::identity());
  for (int t = 0; t < out.mesh.num_tets(); ++t)
    if (out.mesh.opposite[half_face(t, 3)] >= 0) out.matching[half_face(t, 3)] = quad_transition[6 * (t / 24) + (t % 24) / 4];
  return out;
}

}  // namespace hexable
