// Seeded vertex links built to be valid (thesis 2.1.3: an interior vertex's link is a sphere
// triangulation, a boundary vertex's a disc), for the properties of link_rotation and the
// vertex-type tables: random triangle soups are almost never spheres or discs, so the links are
// made by construction instead, and broken on purpose for the rejection class.
#pragma once
#include <cstdint>

#include "core/topology/vertex_link.h"
#include "core/util/random.h"

namespace hexable::test {

enum class LinkKind { sphere, disc, flipped };

// An oriented sphere triangulation with `vertices` >= 4 vertices: a tetrahedron grown by
// triangle splits (1-3), mixed by edge flips that keep it simplicial (no valence below 3).
VertexLink random_sphere(Rng& rng, int vertices);
// A disc: a sphere of `vertices` + 1 vertices less the star of one vertex (the link of a
// boundary vertex), or with `vertices` >= 4 a sphere less one triangle.
VertexLink random_disc(Rng& rng, int vertices);
// The kind asked for; `flipped` is a sphere or disc (at least two triangles) with one triangle's
// orientation reversed, which no link rotation accepts.
VertexLink random_link(Rng& rng, LinkKind kind, int vertices);
// The same link under a random vertex renaming, triangle order and rotation of each triangle.
VertexLink scrambled(const VertexLink& l, Rng& rng);

}  // namespace hexable::test
