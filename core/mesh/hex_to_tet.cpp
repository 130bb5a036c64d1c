#include "core/mesh/hex_to_tet.h"

#include <Eigen/Dense>
#include <algorithm>

#include "core/util/error.h"
#include "core/util/rotation_eigen.h"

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
}  // namespace

Quat hex_frame(const std::vector<Vec3>& p, const std::array<int, 8>& h, int hex_id) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  // Central differences of the trilinear map: the average of the four hex edges per direction.
  constexpr int kDirEdges[3][4][2] = {{{0, 1}, {3, 2}, {4, 5}, {7, 6}},
                                      {{0, 3}, {1, 2}, {4, 7}, {5, 6}},
                                      {{0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  for (int d = 0; d < 3; ++d)
    for (const auto& e : kDirEdges[d])
      for (int k = 0; k < 3; ++k) j(k, d) += (p[h[e[1]]][k] - p[h[e[0]]][k]) / 4;
  if (!(j.determinant() > 0))
    throw Error("h" + std::to_string(hex_id) + ": inverted or degenerate hexahedron (Jacobian " +
                "determinant at the centre is not positive)");
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  return matrix_to_quat(from_eigen(r));
}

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
  std::vector<Oct> quad_transition(6 * hexes.size());  // from the hex to its neighbour
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2)
      throw Error("h" + std::to_string(faces[i + 2].hex) + ": its quad is shared by more than two hexahedra");
    const int id = static_cast<int>(pts.size());
    pts.push_back(centre(points, faces[i].key.data(), 4));
    for (std::size_t k = i; k < j; ++k) face_vertex[6 * faces[k].hex + faces[k].face] = id;
    if (j - i == 2) {
      const Face &a = faces[i], &b = faces[i + 1];
      const int* fa = kHexFace[a.face];
      const int v0 = hexes[a.hex][fa[0]], v1 = hexes[a.hex][fa[1]], v3 = hexes[a.hex][fa[3]];
      const Oct r = transition(quad_frame(hexes[a.hex], a.face, v0, v1, v3, 1),
                               quad_frame(hexes[b.hex], b.face, v0, v1, v3, -1));
      quad_transition[6 * a.hex + a.face] = r;
      quad_transition[6 * b.hex + b.face] = r.inverse();
    }
    i = j;
  }
  HexSplit out;
  const int first_centre = static_cast<int>(pts.size());
  std::vector<std::array<int, 4>> tets;
  for (int h = 0; h < static_cast<int>(hexes.size()); ++h) {
    const Quat frame = hex_frame(points, hexes[h], h);
    const int c = static_cast<int>(pts.size());
    pts.push_back(centre(points, hexes[h].data(), 8));
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < 4; ++i) {
        std::array<int, 4> t = {hexes[h][kHexFace[f][i]], hexes[h][kHexFace[f][(i + 1) % 4]],
                                face_vertex[6 * h + f], c};
        // The face is outward, so (a, b, face centre) seen from the cell centre is clockwise:
        // swapping makes the tetrahedron positively oriented for a convex hexahedron.
        std::swap(t[0], t[1]);
        tets.push_back(t);
        out.frames.push_back(frame);
        out.tet_hex.push_back(h);
      }
  }
  out.mesh = build_tet_mesh(std::move(pts), std::move(tets));
  // The face of tet 24h + 4f + i opposite the cell centre lies on quad f of hexahedron h.
  out.matching.assign(out.mesh.num_half_faces(), Oct::identity());
  for (int t = 0; t < out.mesh.num_tets(); ++t) {
    const int h = t / 24, f = (t % 24) / 4;
    const int c = first_centre + h;
    for (int l = 0; l < 4; ++l)
      if (out.mesh.tets[t][l] == c && out.mesh.opposite[4 * t + l] >= 0)
        out.matching[4 * t + l] = quad_transition[6 * h + f];
  }
  return out;
}

}  // namespace hexable
