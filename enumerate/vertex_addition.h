// The growth step of a canonical ordering [de Fraysseix-Pach-Pollack 1990], shared by the
// sphere generator and the second disc generator (enumerate/triangulations.h): a new vertex
// attached to a path of m >= 2 consecutive boundary vertices adds m - 1 triangles, and the
// path's inner vertices become interior with two more triangles each.
#pragma once
#include "enumerate/growing_link.h"
#include "enumerate/triangulations.h"

namespace hexable::enumerate {

struct AdditionBounds {
  ValenceSet interior;   // degrees allowed when a vertex becomes interior
  int boundary_cap = 0;  // most triangles a vertex may have while it stays on the boundary
  int max_triangles = 0;
};

// Adds to `next` every link obtained from `g` by one vertex addition within the bounds.
void add_vertex_extensions(const GrowingLink& g, const AdditionBounds& bounds, LinkLevel& next);

}  // namespace hexable::enumerate
