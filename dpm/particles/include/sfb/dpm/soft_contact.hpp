#pragma once
// The linear spring–dashpot contact with tangential history (thesis 3.3.2), for one pair of
// spheres or a sphere and a plane wall. Inline: it is the innermost loop of the DEM.
#include "sfb/dpm/materials.hpp"
#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

// History of one contact: the tangential spring's stretch delta_t and the contact normal at
// the step it was last updated (n_ab,0 of eqs. 3.42–3.44).
struct ContactHistory {
  Vec3 shear;
  Vec3 normal;
};

// Rotates delta_t with the contact frame from n0 to n (eqs. 3.42–3.44, Rodrigues' formula in
// the form that takes n0 onto n; the matrix as printed rotates the other way).
inline Vec3 rotate_history(Vec3 shear, Vec3 n0, Vec3 n) {
  // With c = n0 x n (|c| = sin phi) and (1 - cos phi) / sin^2 phi = 1 / (1 + cos phi), the
  // rotation needs no normalised axis and stays well conditioned as phi -> 0. A new contact
  // (n0 = 0) keeps its zero history.
  const Vec3 c = cross(n0, n);
  const double cos_phi = dot(n0, n);
  return cos_phi * shear + cross(c, shear) + (dot(c, shear) / (1 + cos_phi)) * c;
}

// Normal and tangential force on sphere a from a contact with overlap delta_n > 0 along the
// unit normal n (pointing from a to its partner), given the relative contact velocity v_ab
// (3.30), the spring–dashpot and sqrt(m_ab). Updates the history over dt; returns the
// tangential force separately for the torque (3.35).
struct ContactForce {
  Vec3 normal, tangential;
};

inline ContactForce contact_force(const SpringDashpot& s, double sqrt_m_ab, double dt,
                                  double delta_n, Vec3 n, Vec3 v_ab, ContactHistory& h) {
  const double vn = dot(v_ab, n);
  const Vec3 v_t = v_ab - vn * n;                                            // (3.31, 3.32)
  const double fn = -s.k_n * delta_n - s.eta_n_per_sqrt_m * sqrt_m_ab * vn;  // (3.36)
  const Vec3 f_n = fn * n;
  Vec3 shear = rotate_history(h.shear, h.normal, n);  // (3.41, 3.42)
  shear += dt * v_t;
  const double eta_t = s.eta_t_per_sqrt_m * sqrt_m_ab;
  Vec3 f_t = -s.k_t * shear - eta_t * v_t;                       // (3.39) sticking
  const double f_t2 = norm2(f_t), limit = s.mu * std::fabs(fn);  // |f_n|, as |n| = 1
  // (3.39) sliding: along v_t, or against the sticking force when v_t = 0. Written as selects
  // rather than branches, so that a batch of contacts runs in SIMD lanes (contact_batch.hpp).
  const bool slides = f_t2 > limit * limit;
  const double vt_norm = norm(v_t);
  const double along_vt = vt_norm > 0 ? 1 / vt_norm : 0;
  const double against_ft = vt_norm > 0 ? 0 : -1 / std::sqrt(f_t2);
  const Vec3 t = along_vt * v_t + against_ft * f_t;
  f_t = select(slides, -limit * t, f_t);
  shear = select(slides, (limit / s.k_t) * t, shear);  // (3.41) sliding
  h.shear = shear;
  h.normal = n;
  return {f_n, f_t};
}

}  // namespace sfb::dpm
