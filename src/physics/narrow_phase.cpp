#include "narrow_phase.hpp"

#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace sinew {

void segments_closest(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, Vec3& c1,
                      Vec3& c2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
}

BoxHit box_point(const Vec3& center, const Quat& rot, const Vec3& half, const Vec3& p) {
  const Vec3 local = glm::conjugate(rot) * (p - center);
  const Vec3 clamped = glm::clamp(local, -half, half);
  if (clamped != local) {
    const Vec3 d = local - clamped;
    const double len = glm::length(d);
    return {center + rot * clamped, rot * (d / len), len};
  }
  // Inside: leave through the nearest face.
  int axis = 0;
  double best = half.x - std::abs(local.x);
  for (int k = 1; k < 3; ++k) {
    const double gap = half[k] - std::abs(local[k]);
    if (gap < best) best = gap, axis = k;
  }
  Vec3 n(0.0), s = local;
  n[axis] = local[axis] < 0.0 ? -1.0 : 1.0;
  s[axis] = n[axis] * half[axis];
  return {center + rot * s, rot * n, -best};
}

Vec3 segment_near_box(const Vec3& a, const Vec3& b, const Vec3& center, const Quat& rot,
                      const Vec3& half) {
  Vec3 s = 0.5 * (a + b);
  for (int k = 0; k < 4; ++k) {
    const Vec3 local = glm::clamp(glm::conjugate(rot) * (s - center), -half, half);
    s = segment_point(a, b, center + rot * local);
  }
  return s;
}

bool box_box(const Vec3& ca, const Quat& qa, const Vec3& ha, const Vec3& cb, const Quat& qb,
             const Vec3& hb, BoxBoxHit& hit) {
  const glm::dmat3 Ra = glm::mat3_cast(qa), Rb = glm::mat3_cast(qb);  // columns: the axes
  const Vec3 d = cb - ca;
  auto extent = [](const glm::dmat3& R, const Vec3& h, const Vec3& L) {
    return h.x * std::abs(glm::dot(R[0], L)) + h.y * std::abs(glm::dot(R[1], L)) +
           h.z * std::abs(glm::dot(R[2], L));
  };
  // Faces: a's (0-2), then b's (3-5).
  double face_overlap = 1e300;
  int face = -1;
  for (int k = 0; k < 6; ++k) {
    const Vec3 L = k < 3 ? Ra[k] : Rb[k - 3];
    const double o = extent(Ra, ha, L) + extent(Rb, hb, L) - std::abs(glm::dot(d, L));
    if (o < 0.0) return false;
    // b's face only when clearly better: a steady choice between near-equal faces.
    const bool better = k < 3 ? o < face_overlap : o < 0.95 * face_overlap - 1e-4;
    if (better) face_overlap = o, face = k;
  }
  double edge_overlap = 1e300;
  int edge_a = -1, edge_b = -1;
  Vec3 edge_axis(0.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Vec3 L = glm::cross(Ra[i], Rb[j]);
      const double len = glm::length(L);
      // Nearly parallel edges (within about 0.06 degrees): the face axes cover them, and their
      // closest points are ill-conditioned.
      if (len < 1e-3) continue;
      L /= len;
      const double o = extent(Ra, ha, L) + extent(Rb, hb, L) - std::abs(glm::dot(d, L));
      if (o < 0.0) return false;
      if (o < edge_overlap) edge_overlap = o, edge_a = i, edge_b = j, edge_axis = L;
    }
  }
  hit.count = 0;
  if (edge_a >= 0 && edge_overlap < 0.95 * face_overlap - 1e-4) {
    const Vec3 n = glm::dot(d, edge_axis) < 0.0 ? -edge_axis : edge_axis;
    // Each box's edge along its axis that lies furthest toward the other box.
    Vec3 pa = ca, pb = cb;
    for (int k = 0; k < 3; ++k) {
      if (k != edge_a) pa += (glm::dot(Ra[k], n) > 0.0 ? ha[k] : -ha[k]) * Ra[k];
      if (k != edge_b) pb += (glm::dot(Rb[k], n) < 0.0 ? hb[k] : -hb[k]) * Rb[k];
    }
    const Vec3 ea = ha[edge_a] * Ra[edge_a], eb = hb[edge_b] * Rb[edge_b];
    Vec3 on_a, on_b;
    segments_closest(pa - ea, pa + ea, pb - eb, pb + eb, on_a, on_b);
    hit.normal = n;
    hit.on_a[0] = on_a;
    hit.on_b[0] = on_b;
    hit.depth[0] = edge_overlap;
    hit.count = 1;
    return true;
  }
  // A face: the reference box's face toward the other (incident) box.
  const bool a_ref = face < 3;
  const glm::dmat3& R = a_ref ? Ra : Rb;
  const glm::dmat3& I = a_ref ? Rb : Ra;
  const Vec3 &cr = a_ref ? ca : cb, &ci = a_ref ? cb : ca;
  const Vec3 &hr = a_ref ? ha : hb, &hi = a_ref ? hb : ha;
  const int k = face % 3;
  const Vec3 n_ref = glm::dot(ci - cr, R[k]) < 0.0 ? -R[k] : R[k];  // toward the incident box
  // The incident face: the incident box's face most nearly against n_ref.
  int j = 0;
  for (int m = 1; m < 3; ++m) {
    if (std::abs(glm::dot(I[m], n_ref)) > std::abs(glm::dot(I[j], n_ref))) j = m;
  }
  const Vec3 face_center = ci + (glm::dot(I[j], n_ref) > 0.0 ? -hi[j] : hi[j]) * I[j];
  const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  const Vec3 u = hi[j1] * I[j1], v = hi[j2] * I[j2];
  Vec3 poly[8] = {face_center + u + v, face_center - u + v, face_center - u - v,
                  face_center + u - v};
  int count = 4;
  // Sutherland-Hodgman against the four sides of the reference face.
  for (int side = 0; side < 4 && count > 0; ++side) {
    const Vec3 axis = (side & 1 ? -1.0 : 1.0) * R[(k + 1 + side / 2) % 3];
    const double limit = hr[(k + 1 + side / 2) % 3] + glm::dot(axis, cr);
    Vec3 out[8];
    int kept = 0;
    for (int m = 0; m < count; ++m) {
      const Vec3 &p = poly[m], &q = poly[(m + 1) % count];
      const double dp = glm::dot(axis, p) - limit, dq = glm::dot(axis, q) - limit;
      if (dp <= 0.0 && kept < 8) out[kept++] = p;
      if (((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) && kept < 8) {
        out[kept++] = p + (dp / (dp - dq)) * (q - p);
      }
    }
    count = kept;
    for (int m = 0; m < count; ++m) poly[m] = out[m];
  }
  const double plane = glm::dot(n_ref, cr) + hr[k];
  hit.normal = a_ref ? n_ref : -n_ref;
  for (int m = 0; m < count; ++m) {
    const double depth = plane - glm::dot(n_ref, poly[m]);
    if (depth <= 0.0) continue;
    const Vec3 on_ref = poly[m] + depth * n_ref;
    hit.on_b[hit.count] = a_ref ? poly[m] : on_ref;
    hit.on_a[hit.count] = a_ref ? on_ref : poly[m];
    hit.depth[hit.count] = depth;
    ++hit.count;
  }
  return hit.count > 0;
}

}  // namespace sinew
