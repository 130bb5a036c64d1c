#include "core/field/oct_field.h"

#include <cmath>

#include "core/util/error.h"

namespace hexable {

void normalise_frames(std::vector<Quat>& frames, std::vector<std::string>* warnings) {
  int changed = 0, first = -1;
  for (int t = 0; t < static_cast<int>(frames.size()); ++t) {
    Quat& q = frames[t];
    double n2 = 0;
    for (double x : q) {
      if (!std::isfinite(x)) throw Error(tet_name(t) + ": frame quaternion is not finite");
      n2 += x * x;
    }
    if (!(n2 > 1e-24)) throw Error(tet_name(t) + ": frame quaternion is zero");
    if (std::abs(n2 - 1) > 1e-9) {
      const double n = std::sqrt(n2);
      for (double& x : q) x /= n;
      if (changed++ == 0) first = t;
    }
  }
  if (changed > 0 && warnings)
    warnings->push_back(std::to_string(changed) + " non-unit frame quaternions normalised (first: " +
                        tet_name(first) + ")");
}

Oct derived_matching(const Quat& qi, const Quat& qj) {
  return closest(quat_mul(quat_conj(qj), qi));
}

OctField field_from_frames(const TetMesh& m, std::vector<Quat> frames,
                           std::vector<std::string>* warnings) {
  if (static_cast<int>(frames.size()) != m.num_tets())
    throw Error("field has " + std::to_string(frames.size()) + " frames for " +
                std::to_string(m.num_tets()) + " tetrahedra");
  normalise_frames(frames, warnings);
  OctField f;
  f.matching.assign(m.num_half_faces(), Oct::identity());
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0 || o < h) continue;
    const Oct r = derived_matching(frames[h / 4], frames[o / 4]);
    f.matching[h] = r;
    f.matching[o] = r.inverse();
  }
  f.frames = std::move(frames);
  return f;
}

void validate(const TetMesh& m, const OctField& f) {
  if (static_cast<int>(f.frames.size()) != m.num_tets() ||
      static_cast<int>(f.matching.size()) != m.num_half_faces())
    throw Error("invalid field: " + std::to_string(f.frames.size()) + " frames and " +
                std::to_string(f.matching.size()) + " matchings for " +
                std::to_string(m.num_tets()) + " tetrahedra");
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0 && !f.matching[h].is_identity())
      throw Error("invalid field: boundary " + half_face_name(h) + " has a non-identity matching");
    if (o >= 0 && f.matching[o] != f.matching[h].inverse())
      throw Error("invalid field: matchings of " + half_face_name(h) + " and " +
                  half_face_name(o) + " are not inverse (R_ji != R_ij^-1)");
  }
}

OctField change_gauge(const TetMesh& m, const OctField& f, const std::vector<Oct>& g) {
  if (static_cast<int>(g.size()) != m.num_tets())
    throw Error("change_gauge: one group element per tetrahedron expected");
  OctField out = f;
  for (int t = 0; t < m.num_tets(); ++t)
    out.frames[t] = quat_mul(f.frames[t], quat_conj(g[t].quaternion()));
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o >= 0) out.matching[h] = g[o / 4] * f.matching[h] * g[h / 4].inverse();
  }
  return out;
}

}  // namespace hexable
