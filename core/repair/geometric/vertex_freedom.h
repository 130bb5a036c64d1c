// How a vertex may move so that the boundary and the features stay exact (thesis 7.4.2,
// objective 3 and the constraints of the relocation problem): feature points are fixed
// (x - p = 0), a vertex on a feature curve moves along its tangent ((x - p) x t = 0), a vertex on
// a feature surface or the boundary within its tangent plane ((x - p) . n = 0). The thesis moves
// along the tangent of a curved curve or surface (and projects back); here a vertex moves only
// where that keeps the surface exactly: along a curve only where its two curve edges are
// collinear, within a plane only where every surface face at it (per surface) lies in that plane,
// otherwise it is fixed. On the flat and straight parts of a model nothing is approximated.
#pragma once
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/util/vec3.h"

namespace hexable {

enum class Freedom : unsigned char { fixed, line, plane, free };
const char* freedom_name(Freedom f);

struct VertexFreedom {
  Freedom kind = Freedom::free;
  Vec3 direction{};  // line: the unit tangent; plane: the unit normal
  int ends[2] = {-1, -1};  // line: the two curve neighbours, between which the vertex stays
};

// Per vertex of m (unused vertices fixed).
std::vector<VertexFreedom> vertex_freedoms(const TetMesh& m);

// The part of the displacement d that the freedom allows.
Vec3 allowed_displacement(const VertexFreedom& f, const Vec3& d);

// Whether x is a place the freedom allows for a vertex at p: on the line strictly between its
// curve neighbours, on the plane, anywhere when free, at p when fixed (up to rounding).
bool allowed_position(const TetMesh& m, const VertexFreedom& f, const Vec3& p, const Vec3& x);

}  // namespace hexable
