// The matching update behind arc zipping and unzipping (thesis 7.3.1). A disk D is a set of
// interior half-faces, all oriented from one side W of the surface. Twisting D by a flat section
// h (one element per W-side chart, transported through the W-side half fans of the edges inside
// D) sets R'_ij = R_ij h_i^-1 on every half-face i -> j of D and R'_ji = (R'_ij)^-1. Edges inside
// D cross it twice in opposite senses, so their holonomy is unchanged; edges off D do not cross
// it; only the edges of the disk boundary dD (one face of D in their fan) change, each by h^-1
// on the right or h on the left of its holonomy in the W chart. This is eq. 7.3.1's
// R_{i->i+1} = (R_{k->0} ... R_{i+1->i+2})^-1 rot(u, a) (R_{i-1->i} ... R_{0->1})^-1 at each boundary
// edge, with the remaining matchings of D found by transport (the role chart zippering [LZC+18]
// plays in the thesis). A section exists only when the W side of D is free of singularities
// touching D's interior; otherwise the twist reports why it cannot be applied.
#pragma once
#include <string>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct DiskSection {
  std::vector<int> half_faces;  // the disk, W side
  std::vector<Oct> h;           // per half-face: the section in the chart of its tetrahedron
  std::string failure;          // empty when the section exists
};

// Transports h_ref at half-face disk[ref] over the disk. Fails (failure names the element) when a
// half-face is a boundary face or repeated, a disk edge has more than two disk faces in its fan,
// the disk is not connected through its inner edges, W is not one consistent side, a singular
// edge lies inside D, or the transported section disagrees with itself (a singularity touching
// the W side of D).
DiskSection disk_section(const TetMesh& m, const OctField& f, const std::vector<int>& disk, int ref, Oct h_ref);

// Applies the section: R'_ij = R_ij h_i^-1 and R'_ji = R'_ij^-1 on each half-face of the disk.
void apply_disk_section(const TetMesh& m, OctField& f, const DiskSection& s);

// Edges with exactly one face of the disk in their fan (the disk boundary dD), sorted.
std::vector<int> disk_boundary_edges(const TetMesh& m, const std::vector<int>& disk);
// The half-face on triangle {a, b, c} whose outward vertex order is a cyclic shift of (a, b, c),
// or -1 (no such face, or that side is the boundary). Disks built triangle by triangle with a
// consistent vertex order are oriented from one side.
int oriented_half_face(const TetMesh& m, int a, int b, int c);
// The three edges of half-face h.
std::array<int, 3> half_face_edges(const TetMesh& m, int h);

}  // namespace hexable
