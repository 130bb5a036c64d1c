// Which zipper nodes step (5) of thesis 7.4.1 fixes: "We iterate all singular arcs and take the
// furthest zipper node from the start vertex of the arc if the number of zipper nodes on the arc
// is odd. Besides, we fix zipper nodes with sufficiently long incident singular segments." The
// rest are geometric noise (zigzags, Fig. 7.14b) that the thesis leaves to relocation (7.4.2).
// Here the graph's arcs end at every node, so "an arc" with zipper nodes on it is a chain of
// arcs joined at fundamental zipper nodes (exactly two interior arcs there); a chain starts at an
// arc end that is not such a node (or anywhere on a closed chain) and the furthest node is the
// last one met. Long segments: both arcs at the node have at least `long_segment` edges.
#pragma once
#include <vector>

#include "core/field/singularity_graph.h"

namespace hexable {

struct ZipperSelection {
  std::vector<int> selected;  // vertices, chain order then the long-segment ones
  std::vector<int> rest;      // the other zipper nodes, in id order
};

ZipperSelection select_zipper_nodes(const FieldGraph& g, int long_segment = 4);

}  // namespace hexable
