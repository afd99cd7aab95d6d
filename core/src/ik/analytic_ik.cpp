#include "baseplan/ik/analytic_ik.h"

#include <algorithm>
#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/common/pose.h"
#include "required_model.h"

namespace baseplan::ik {
namespace {

using Vec3 = Eigen::Vector3d;

// Rigid motion of a unit twist (axis w through r) by theta: rotation R, translation r - R r.
Eigen::Isometry3d twistMotion(const Vec3& w, const Vec3& r, double theta) {
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.linear() = Eigen::AngleAxisd(theta, w).toRotationMatrix();
  E.translation() = r - E.linear() * r;
  return E;
}

// Subproblem 1: the angle rotating p about (w, r) onto q (projections on the plane normal to w).
double subproblem1(const Vec3& w, const Vec3& r, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - r, v = q - r;
  const Vec3 up = u - w * w.dot(u), vp = v - w * w.dot(v);
  return std::atan2(w.dot(up.cross(vp)), up.dot(vp));
}

// Subproblem 3: the angles rotating p about (w, r) to distance delta from q. Returns the count.
int subproblem3(const Vec3& w, const Vec3& r, const Vec3& p, const Vec3& q, double delta,
                double out[2]) {
  const Vec3 u = p - r, v = q - r;
  const Vec3 up = u - w * w.dot(u), vp = v - w * w.dot(v);
  const double a = up.norm(), b = vp.norm();
  const double h = w.dot(p - q);
  const double d2 = delta * delta - h * h;
  if (a < 1e-12 || b < 1e-12) return 0;  // the distance does not depend on the angle
  const double theta0 = std::atan2(w.dot(up.cross(vp)), up.dot(vp));
  double c = (a * a + b * b - d2) / (2 * a * b);
  if (c > 1 + 1e-9 || c < -1 - 1e-9) return 0;
  c = std::clamp(c, -1.0, 1.0);
  const double e = std::acos(c);
  out[0] = theta0 - e;
  if (e < 1e-12) return 1;
  out[1] = theta0 + e;
  return 2;
}

// Subproblem 2: exp(xi1 t1) exp(xi2 t2) p = q for axes w1, w2 meeting at r. Returns the count of
// (t1, t2) pairs.
int subproblem2(const Vec3& w1, const Vec3& w2, const Vec3& r, const Vec3& p, const Vec3& q,
                double t1[2], double t2[2]) {
  const Vec3 u = p - r, v = q - r;
  const double c12 = w1.dot(w2);
  const double den = c12 * c12 - 1.0;
  const double alpha = (c12 * w2.dot(u) - w1.dot(v)) / den;
  const double beta = (c12 * w1.dot(v) - w2.dot(u)) / den;
  const Vec3 n = w1.cross(w2);
  const double n2 = n.squaredNorm();
  double g2 = (u.squaredNorm() - alpha * alpha - beta * beta - 2 * alpha * beta * c12) / n2;
  const double scale = std::max(1e-12, u.squaredNorm() / n2);
  if (g2 < -1e-9 * scale) return 0;
  const double g = g2 > 0 ? std::sqrt(g2) : 0.0;
  const int count = g > 1e-12 ? 2 : 1;
  for (int k = 0; k < count; ++k) {
    const Vec3 c = r + alpha * w1 + beta * w2 + (k == 0 ? g : -g) * n;
    t2[k] = subproblem1(w2, r, p, c);
    t1[k] = subproblem1(w1, r, c, q);
  }
  return count;
}

// Range of |exp(xi t) p - q| over t in [lo, hi] (hi - lo >= 2 pi: every angle).
void distanceRange(const Vec3& w, const Vec3& r, const Vec3& p, const Vec3& q, double lo, double hi,
                   double& dmin, double& dmax) {
  const Vec3 u = p - r, v = q - r;
  const Vec3 up = u - w * w.dot(u), vp = v - w * w.dot(v);
  const double a = up.norm(), b = vp.norm(), h = w.dot(p - q);
  const double theta0 = std::atan2(w.dot(up.cross(vp)), up.dot(vp));
  // d^2(t) = a^2 + b^2 - 2 a b cos(theta0 - t) + h^2.
  const auto d = [&](double t) {
    return std::sqrt(std::max(0.0, a * a + b * b - 2 * a * b * std::cos(theta0 - t) + h * h));
  };
  dmin = std::min(d(lo), d(hi));
  dmax = std::max(d(lo), d(hi));
  const auto inside = [&](double t) {  // some t + 2 k pi in [lo, hi]
    const double k = std::ceil((lo - t) / (2 * M_PI));
    return t + 2 * M_PI * k <= hi;
  };
  if (inside(theta0)) dmin = std::min(dmin, d(theta0));
  if (inside(theta0 + M_PI)) dmax = std::max(dmax, d(theta0 + M_PI));
}

// Closest points of two lines; false when parallel (|w1 x w2| < tol).
bool lineIntersection(const Vec3& r1, const Vec3& w1, const Vec3& r2, const Vec3& w2, double tol,
                      Vec3& point, double& gap) {
  const Vec3 n = w1.cross(w2);
  const double n2 = n.squaredNorm();
  if (std::sqrt(n2) < tol) return false;
  const Vec3 d = r2 - r1;
  const double t1 = d.cross(w2).dot(n) / n2, t2 = d.cross(w1).dot(n) / n2;
  const Vec3 p1 = r1 + t1 * w1, p2 = r2 + t2 * w2;
  point = 0.5 * (p1 + p2);
  gap = (p1 - p2).norm();
  return true;
}

double distanceToLine(const Vec3& p, const Vec3& r, const Vec3& w) {
  const Vec3 d = p - r;
  return (d - w * w.dot(d)).norm();
}

}  // namespace

std::string AnalyticIkOptions::validate() const {
  if (!(free_joint_step > 0) || !std::isfinite(free_joint_step))
    return "free_joint_step: expected > 0";
  if (!(position_tolerance > 0)) return "position_tolerance: expected > 0";
  if (!(orientation_tolerance > 0)) return "orientation_tolerance: expected > 0";
  if (!(reach_position_tolerance >= 0 && reach_position_tolerance <= 0.01))
    return "reach_position_tolerance: expected in [0, 0.01] m, got " +
           significant(reach_position_tolerance);
  if (!(reach_orientation_tolerance >= 0 && reach_orientation_tolerance <= 0.1))
    return "reach_orientation_tolerance: expected in [0, 0.1] rad, got " +
           significant(reach_orientation_tolerance);
  if (!(near_distance > 0)) return "near_distance: expected > 0";
  if (const std::string why = dls.validate(); !why.empty()) return "dls." + why;
  return {};
}

AnalyticStructure detectAnalyticStructure(const robot::ArmChain& chain, double tol) {
  AnalyticStructure s;
  const int n = chain.dof();
  if (n != 6 && n != 7) {
    s.why = "expected 6 or 7 arm joints, got " + std::to_string(n);
    return s;
  }
  for (int i = 0; i < n; ++i)
    if (chain.joints()[i].prismatic) {
      s.why = "arm joint " + std::to_string(i) + " is prismatic; expected revolute joints only";
      return s;
    }
  s.free_joint = n == 7 ? 0 : -1;
  s.core = n == 7 ? 1 : 0;
  // Axes at q = 0 in the root frame.
  std::vector<Vec3> w(n), r(n);
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    F = F * chain.joints()[i].X_PrevJoint;
    w[i] = (F.linear() * chain.joints()[i].axis).normalized();
    r[i] = F.translation();
  }
  const int c = s.core;
  const auto name = [&](int k) { return "arm joint " + std::to_string(c + k); };
  double gap = 0;
  if (!lineIntersection(r[c], w[c], r[c + 1], w[c + 1], tol, s.S, gap)) {
    s.why = name(0) + " and " + name(1) + " (the shoulder) have parallel axes";
    return s;
  }
  if (gap > tol) {
    s.why = "the axes of " + name(0) + " and " + name(1) + " do not meet (they pass " +
            std::to_string(gap) + " m apart): no shoulder point";
    return s;
  }
  if (!lineIntersection(r[c + 3], w[c + 3], r[c + 4], w[c + 4], tol, s.W, gap)) {
    s.why = name(3) + " and " + name(4) + " have parallel axes: no spherical wrist";
    return s;
  }
  if (gap > tol) {
    s.why = "the axes of " + name(3) + " and " + name(4) + " do not meet (they pass " +
            std::to_string(gap) + " m apart): no spherical wrist";
    return s;
  }
  if (w[c + 4].cross(w[c + 5]).norm() < tol) {
    s.why = name(4) + " and " + name(5) + " have parallel axes: no spherical wrist";
    return s;
  }
  if (const double d = distanceToLine(s.W, r[c + 5], w[c + 5]); d > tol) {
    s.why = "the axis of " + name(5) + " passes " + std::to_string(d) +
            " m from the point where " + name(3) + " and " + name(4) +
            " meet: no spherical wrist";
    return s;
  }
  if (distanceToLine(s.S, r[c + 2], w[c + 2]) < tol || distanceToLine(s.W, r[c + 2], w[c + 2]) < tol) {
    s.why = "the axis of " + name(2) + " (the elbow) passes through the shoulder or the wrist point: "
            "it does not change their distance";
    return s;
  }
  s.ok = true;
  return s;
}

AnalyticIk::AnalyticIk(std::shared_ptr<const robot::RobotModel> model,
                       const AnalyticIkOptions& options)
    : model_(std::move(model)),
      chain_(requiredModel(model_, "AnalyticIk").armChain()),
      options_(options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("AnalyticIk: options." + why);
  structure_ = detectAnalyticStructure(chain_);
  if (!structure_.ok)
    throw InputError::field("AnalyticIk", model_->name(), "an arm with a free joint, a shoulder, "
                            "an elbow and a spherical wrist", structure_.why);
  const int n = chain_.dof();
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    F = F * chain_.joints()[i].X_PrevJoint;
    twists_.push_back({(F.linear() * chain_.joints()[i].axis).normalized(), F.translation()});
  }
  M_ = F * chain_.X_LastTip();
  M_inv_ = M_.inverse();
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    continuous_.push_back(chain_.joints()[i].continuous ? 1 : 0);
    lower_[i] = continuous_[i] ? -M_PI : chain_.joints()[i].lower;
    upper_[i] = continuous_[i] ? M_PI : chain_.joints()[i].upper;
  }
  const int c = structure_.core;
  const Twist& e = twists_[c + 2];
  distanceRange(e.w, e.r, structure_.W, structure_.S, lower_[c + 2], upper_[c + 2], elbow_min_,
                elbow_max_);
  const double tip_from_wrist = (M_.translation() - structure_.W).norm();
  reach_slack_ =
      options_.reach_position_tolerance + options_.reach_orientation_tolerance * tip_from_wrist;
  if (structure_.free_joint >= 0) {
    const Twist& f = twists_[structure_.free_joint];
    const Vec3 d = structure_.S - f.r;
    shoulder_height_ = f.w.dot(d);
    shoulder_radius_ = (d - f.w * shoulder_height_).norm();
    const bool vertical = std::abs(std::abs(f.w.z()) - 1.0) < 1e-9;
    max_horizontal_reach_ = f.r.head<2>().norm() + (vertical ? shoulder_radius_ : d.norm()) +
                            elbow_max_ + tip_from_wrist + reach_slack_;
  } else {
    max_horizontal_reach_ =
        structure_.S.head<2>().norm() + elbow_max_ + tip_from_wrist + reach_slack_;
  }
}

bool AnalyticIk::moveIntoReach(Eigen::Isometry3d& g, double q_free, const Eigen::Isometry3d& T,
                               Eigen::Isometry3d& target) const {
  const Vec3& S = structure_.S;
  const Vec3 gW = g * structure_.W;
  const double delta = (gW - S).norm();
  if (delta >= elbow_min_ && delta <= elbow_max_) {
    target = T;
    return true;
  }
  const double p_tol = options_.reach_position_tolerance;
  const double r_tol = options_.reach_orientation_tolerance;
  if (p_tol == 0 && r_tol == 0) return false;
  // Aim just inside the range, so that the elbow's subproblem keeps its (double) root.
  constexpr double kInside = 1e-9;  // [m]
  const bool beyond = delta > elbow_max_;
  const double goal = beyond ? elbow_max_ - kInside : elbow_min_ + kInside;
  const Vec3 P = g * M_.translation();  // the target's tip point
  const Vec3 v = gW - P;
  // Turning v about the tip point towards the direction W must move (towards S when beyond the
  // reach, away from it when too near) changes |W - S| fastest.
  const Vec3 towards = beyond ? Vec3(S - gW) : Vec3(gW - S);
  Vec3 axis = v.cross(towards);
  const bool can_turn = r_tol > 0 && axis.norm() > 1e-12 * v.norm() * towards.norm();
  if (can_turn) axis.normalize();
  const auto turned = [&](double theta) {  // the rigid turn by theta about the tip point P
    Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
    if (theta > 0) {
      D.linear() = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
      D.translation() = P - D.linear() * P;
    }
    return D;
  };
  const auto shortfall = [&](const Eigen::Isometry3d& D) {  // translation still needed [m]
    const double d = (D * gW - S).norm();
    return beyond ? d - goal : goal - d;
  };
  double theta = 0.0;
  if (shortfall(turned(0.0)) > p_tol) {
    if (!can_turn || shortfall(turned(r_tol)) > p_tol) return false;
    // A turn after which the translation suffices, bisected between none and the largest (over so
    // small an angle the shortfall decreases with the turn, so this is the smallest).
    double lo = 0.0, hi = r_tol;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      (shortfall(turned(mid)) > p_tol ? lo : hi) = mid;
    }
    theta = hi;
  }
  const Eigen::Isometry3d D = turned(theta);
  const Vec3 W1 = D * gW;
  const double d1 = (W1 - S).norm();
  const double need = std::clamp(beyond ? d1 - goal : goal - d1, 0.0, p_tol);
  if (d1 < 1e-12) return false;
  const Vec3 unit = (beyond ? Vec3(S - W1) : Vec3(W1 - S)) / d1;
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = need * unit;
  g = moved * D * g;
  const int f = structure_.free_joint;
  target =
      (f >= 0 ? twistMotion(twists_[f].w, twists_[f].r, q_free) : Eigen::Isometry3d::Identity()) *
      g * M_;
  return true;
}

int AnalyticIk::solveAt(const Eigen::Isometry3d& T, double q_free, AnalyticSolutions& out) const {
  out.count = 0;
  const int n = chain_.dof(), c = structure_.core, f = structure_.free_joint;
  Eigen::Isometry3d g = T * M_inv_;
  if (f >= 0) {
    if (!continuous_[f] && (q_free < lower_[f] - 1e-12 || q_free > upper_[f] + 1e-12)) return 0;
    g = twistMotion(twists_[f].w, twists_[f].r, -q_free) * g;
  }
  Eigen::Isometry3d target;  // what the solutions reach: T itself when it is within reach
  if (!moveIntoReach(g, q_free, T, target)) return 0;
  const Vec3& S = structure_.S;
  const Vec3& W = structure_.W;
  const Vec3 gW = g * W;
  const double delta = (gW - S).norm();
  const Twist &t1 = twists_[c], &t2 = twists_[c + 1], &t3 = twists_[c + 2], &t4 = twists_[c + 3],
              &t5 = twists_[c + 4], &t6 = twists_[c + 5];
  double elbow[2];
  const int ne = subproblem3(t3.w, t3.r, W, S, delta, elbow);
  // A point on the last axis other than W, and one off it, for the wrist.
  const Vec3 p6 = W + t6.w;
  Vec3 side = t6.w.cross(Vec3::UnitX());
  if (side.norm() < 0.5) side = t6.w.cross(Vec3::UnitY());
  const Vec3 p_off = W + side.normalized();
  double raw[7];
  for (int a = 0; a < ne; ++a) {
    const Eigen::Isometry3d E3 = twistMotion(t3.w, t3.r, elbow[a]);
    double s1[2], s2[2];
    const int ns = subproblem2(t1.w, t2.w, S, E3 * W, gW, s1, s2);
    for (int b = 0; b < ns; ++b) {
      const Eigen::Isometry3d E123 =
          twistMotion(t1.w, t1.r, s1[b]) * twistMotion(t2.w, t2.r, s2[b]) * E3;
      const Eigen::Isometry3d h = E123.inverse() * g;
      double w4[2], w5[2];
      const int nw = subproblem2(t4.w, t5.w, W, p6, h * p6, w4, w5);
      for (int k = 0; k < nw; ++k) {
        const Eigen::Isometry3d E45 =
            twistMotion(t4.w, t4.r, w4[k]) * twistMotion(t5.w, t5.r, w5[k]);
        const double w6 = subproblem1(t6.w, t6.r, p_off, E45.inverse() * (h * p_off));
        const double core[6] = {s1[b], s2[b], elbow[a], w4[k], w5[k], w6};
        if (f >= 0) raw[f] = q_free;
        for (int i = 0; i < 6; ++i) raw[c + i] = core[i];
        // Every combination of each joint's admissible values (a bounded joint whose range
        // exceeds 2 pi may take one angle twice).
        double values[7][4];
        int counts[7];
        bool any = true;
        for (int i = 0; i < n && any; ++i) {
          counts[i] = 0;
          if (i == f) {
            values[i][counts[i]++] = continuous_[i] ? wrapAngle(q_free) : q_free;
            continue;
          }
          if (continuous_[i]) {
            values[i][counts[i]++] = wrapAngle(raw[i]);
            continue;
          }
          const double k0 = std::ceil((lower_[i] - 1e-12 - raw[i]) / (2 * M_PI));
          for (double kk = k0; counts[i] < 4; ++kk) {
            const double v = raw[i] + 2 * M_PI * kk;
            if (v > upper_[i] + 1e-12) break;
            values[i][counts[i]++] = std::clamp(v, lower_[i], upper_[i]);
          }
          any = counts[i] > 0;
        }
        if (!any) continue;
        int idx[7] = {0, 0, 0, 0, 0, 0, 0};
        for (;;) {
          if (out.count >= AnalyticSolutions::kMaxSolutions) return out.count;
          AnalyticSolutions::Vector& q = out.q[out.count];
          q.resize(n);
          for (int i = 0; i < n; ++i) q[i] = values[i][idx[i]];
          const Eigen::Isometry3d X = chain_.tipPose(q);
          const double dp = (X.translation() - target.translation()).norm();
          const double dr = Eigen::AngleAxisd(target.linear().transpose() * X.linear()).angle();
          if (dp <= options_.position_tolerance && dr <= options_.orientation_tolerance)
            ++out.count;
          int i = 0;
          while (i < n && ++idx[i] >= counts[i]) idx[i++] = 0;
          if (i == n) break;
        }
      }
    }
  }
  return out.count;
}

std::vector<double> AnalyticIk::freeJointSamples(const Eigen::Isometry3d& T) const {
  const int f = structure_.free_joint;
  if (f < 0) return {0.0};
  const double lo = lower_[f], hi = upper_[f], step = options_.free_joint_step;
  const Twist& t = twists_[f];
  const Vec3 W_target = T * (M_inv_ * structure_.W);
  // Where the elbow can span |W - S(q_f)|: with phi = q_f - theta0,
  //   |W - S(q_f)|^2 = a^2 + b^2 + h^2 - 2 a b cos(phi),
  // so elbow_min <= |W - S| <= elbow_max holds for alpha_min <= |phi| <= alpha_max (mod 2 pi).
  const Vec3 u = structure_.S - t.r, v = W_target - t.r;
  const Vec3 up = u - t.w * t.w.dot(u), vp = v - t.w * t.w.dot(v);
  const double a = up.norm(), b = vp.norm(), h = t.w.dot(structure_.S - W_target);
  const double theta0 = std::atan2(t.w.dot(up.cross(vp)), up.dot(vp));
  const double base = a * a + b * b + h * h;
  const auto angle = [&](double d) {  // |phi| at which |W - S| = d
    if (a * b < 1e-15) return base <= d * d ? M_PI : 0.0;
    return std::acos(std::clamp((base - d * d) / (2 * a * b), -1.0, 1.0));
  };
  // The grasp tolerance moves W by up to reach_slack_ (moveIntoReach).
  const double amin = angle(std::max(0.0, elbow_min_ - reach_slack_));
  const double amax = angle(elbow_max_ + reach_slack_);
  // Windows [theta0 + amin, theta0 + amax] and [theta0 - amax, theta0 - amin], every 2 pi shift
  // intersected with [lo, hi].
  std::vector<std::pair<double, double>> windows;
  if (amax >= amin) {
    for (int sign : {1, -1}) {
      const double w0 = sign > 0 ? theta0 + amin : theta0 - amax;
      const double w1 = sign > 0 ? theta0 + amax : theta0 - amin;
      for (int k = -2; k <= 2; ++k) {
        const double s0 = std::max(lo, w0 + 2 * M_PI * k), s1 = std::min(hi, w1 + 2 * M_PI * k);
        if (s0 <= s1) windows.emplace_back(s0, s1);
      }
    }
  }
  // The regular samples inside a window, and each window's midpoint and ends (a window narrower
  // than the step would otherwise be missed; an end where amin = 0 is theta0 itself, where |W - S|
  // is smallest: the only values at which a target just beyond the reach may be solvable within the
  // grasp tolerance).
  std::vector<double> samples;
  const int count = static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
  for (int k = 0; k < count; ++k) {
    const double v = lo + k * step;
    for (const auto& [s0, s1] : windows)
      if (v >= s0 && v <= s1) {
        samples.push_back(v);
        break;
      }
  }
  for (const auto& [s0, s1] : windows) {
    samples.push_back(0.5 * (s0 + s1));
    samples.push_back(s0);
    samples.push_back(s1);
  }
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end(),
                            [](double x, double y) { return std::abs(x - y) < 1e-12; }),
                samples.end());
  // Visit first the angle turning the zero-configuration wrist point towards the target's wrist
  // point about the free axis (the arm's plane faces the target there), then outwards.
  const double best = subproblem1(t.w, t.r, structure_.W, W_target);
  const auto distance = [&](double v) {
    return continuous_[f] ? std::abs(std::remainder(v - best, 2 * M_PI)) : std::abs(v - best);
  };
  std::stable_sort(samples.begin(), samples.end(),
                   [&](double x, double y) { return distance(x) < distance(y); });
  return samples;
}

bool AnalyticIk::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  if (!mayHaveCandidates(X_RootTip)) return false;
  AnalyticSolutions solutions;
  Eigen::VectorXd q(chain_.dof());
  for (double v : freeJointSamples(X_RootTip)) {
    solveAt(X_RootTip, v, solutions);
    for (int k = 0; k < solutions.count; ++k) {
      q = solutions.q[k];
      if (visit(q, kNoConfigId)) return true;
    }
  }
  return false;
}

std::vector<double> AnalyticIk::candidateBatches(const Eigen::Isometry3d& X_RootTip) const {
  if (!mayHaveCandidates(X_RootTip)) return {};
  return freeJointSamples(X_RootTip);
}

bool AnalyticIk::forEachCandidateInBatch(
    const Eigen::Isometry3d& X_RootTip, double q_free,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  AnalyticSolutions solutions;
  solveAt(X_RootTip, q_free, solutions);
  Eigen::VectorXd q(chain_.dof());
  for (int k = 0; k < solutions.count; ++k) {
    q = solutions.q[k];
    if (visit(q, kNoConfigId)) return true;
  }
  return false;
}

bool AnalyticIk::mayHaveCandidates(const Eigen::Isometry3d& T) const {
  const Vec3 W_target = T * (M_inv_ * structure_.W);
  double dmin, dmax;
  const int f = structure_.free_joint;
  const double slack = 1e-9 + reach_slack_;  // [m] (the grasp tolerance moves W by up to this)
  if (f >= 0) {
    const Twist& t = twists_[f];
    // Over a full turn of the free joint |W - S| spans [sqrt((a - b)^2 + h^2),
    // sqrt((a + b)^2 + h^2)] (a, b: the points' distances from the free axis, h: their offset
    // along it): most targets are rejected by that alone, before the exact range.
    const Vec3 u = structure_.S - t.r, v = W_target - t.r;
    const double hu = t.w.dot(u), hv = t.w.dot(v);
    const double a = std::sqrt(std::max(0.0, u.squaredNorm() - hu * hu));
    const double b = std::sqrt(std::max(0.0, v.squaredNorm() - hv * hv));
    const double h2 = (hu - hv) * (hu - hv);
    if ((a - b) * (a - b) + h2 > (elbow_max_ + slack) * (elbow_max_ + slack)) return false;
    if ((a + b) * (a + b) + h2 < (elbow_min_ - slack) * (elbow_min_ - slack)) return false;
    distanceRange(t.w, t.r, structure_.S, W_target, lower_[f], upper_[f], dmin, dmax);
  } else {
    dmin = dmax = (W_target - structure_.S).norm();
  }
  return dmax >= elbow_min_ - slack && dmin <= elbow_max_ + slack;
}

double AnalyticIk::nearestAdmissible(int i, double raw, double near, bool& ok) const {
  if (continuous_[i]) {
    ok = true;
    return wrapAngle(raw);
  }
  // The value raw + 2 k pi within [lower, upper] nearest `near` (ranges may exceed 2 pi).
  double best = 0.0, best_d = INFINITY;
  const double k0 = std::ceil((lower_[i] - 1e-12 - raw) / (2 * M_PI));
  for (double k = k0;; ++k) {
    const double v = raw + 2 * M_PI * k;
    if (v > upper_[i] + 1e-12) break;
    if (const double d = std::abs(v - near); d < best_d) {
      best_d = d;
      best = std::clamp(v, lower_[i], upper_[i]);
    }
  }
  ok = best_d < INFINITY;
  return best;
}

bool AnalyticIk::solveBranchNear(const Eigen::Isometry3d& T, const Eigen::VectorXd& seed,
                                 Eigen::VectorXd& q) const {
  const int n = chain_.dof(), c = structure_.core, f = structure_.free_joint;
  if (seed.size() != n) return false;
  Eigen::Isometry3d g = T * M_inv_;
  if (f >= 0) {
    if (!continuous_[f] && (seed[f] < lower_[f] - 1e-12 || seed[f] > upper_[f] + 1e-12))
      return false;
    g = twistMotion(twists_[f].w, twists_[f].r, -seed[f]) * g;
  }
  Eigen::Isometry3d target;
  if (!moveIntoReach(g, f >= 0 ? seed[f] : 0.0, T, target)) return false;
  const auto diff = [&](int i, double v) {
    return continuous_[i] ? std::abs(std::remainder(v - seed[i], 2 * M_PI)) : std::abs(v - seed[i]);
  };
  const Vec3& S = structure_.S;
  const Vec3& W = structure_.W;
  const Vec3 gW = g * W;
  const Twist &t1 = twists_[c], &t2 = twists_[c + 1], &t3 = twists_[c + 2], &t4 = twists_[c + 3],
              &t5 = twists_[c + 4], &t6 = twists_[c + 5];
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, AnalyticSolutions::kMaxDof, 1> out(n);
  if (f >= 0) out[f] = continuous_[f] ? wrapAngle(seed[f]) : seed[f];
  bool ok = false;
  // Elbow: the root nearest the seed's elbow.
  double elbow[2];
  const int ne = subproblem3(t3.w, t3.r, W, S, (gW - S).norm(), elbow);
  double best_d = INFINITY;
  for (int a = 0; a < ne; ++a) {
    const double v = nearestAdmissible(c + 2, elbow[a], seed[c + 2], ok);
    if (ok && diff(c + 2, v) < best_d) best_d = diff(c + 2, v), out[c + 2] = v;
  }
  if (best_d == INFINITY) return false;
  // Shoulder: the pair nearest the seed's.
  const Eigen::Isometry3d E3 = twistMotion(t3.w, t3.r, out[c + 2]);
  double s1[2], s2[2];
  const int ns = subproblem2(t1.w, t2.w, S, E3 * W, gW, s1, s2);
  best_d = INFINITY;
  for (int b = 0; b < ns; ++b) {
    bool ok1 = false, ok2 = false;
    const double v1 = nearestAdmissible(c, s1[b], seed[c], ok1);
    const double v2 = nearestAdmissible(c + 1, s2[b], seed[c + 1], ok2);
    if (!ok1 || !ok2) continue;
    if (const double d = std::max(diff(c, v1), diff(c + 1, v2)); d < best_d)
      best_d = d, out[c] = v1, out[c + 1] = v2;
  }
  if (best_d == INFINITY) return false;
  // Wrist: the triple nearest the seed's.
  const Eigen::Isometry3d E123 =
      twistMotion(t1.w, t1.r, out[c]) * twistMotion(t2.w, t2.r, out[c + 1]) * E3;
  const Eigen::Isometry3d h = E123.inverse() * g;
  const Vec3 p6 = W + t6.w;
  Vec3 side = t6.w.cross(Vec3::UnitX());
  if (side.norm() < 0.5) side = t6.w.cross(Vec3::UnitY());
  const Vec3 p_off = W + side.normalized();
  double w4[2], w5[2];
  const int nw = subproblem2(t4.w, t5.w, W, p6, h * p6, w4, w5);
  best_d = INFINITY;
  for (int k = 0; k < nw; ++k) {
    const Eigen::Isometry3d E45 = twistMotion(t4.w, t4.r, w4[k]) * twistMotion(t5.w, t5.r, w5[k]);
    const double w6 = subproblem1(t6.w, t6.r, p_off, E45.inverse() * (h * p_off));
    bool ok4 = false, ok5 = false, ok6 = false;
    const double v4 = nearestAdmissible(c + 3, w4[k], seed[c + 3], ok4);
    const double v5 = nearestAdmissible(c + 4, w5[k], seed[c + 4], ok5);
    const double v6 = nearestAdmissible(c + 5, w6, seed[c + 5], ok6);
    if (!ok4 || !ok5 || !ok6) continue;
    if (const double d = std::max({diff(c + 3, v4), diff(c + 4, v5), diff(c + 5, v6)}); d < best_d)
      best_d = d, out[c + 3] = v4, out[c + 4] = v5, out[c + 5] = v6;
  }
  if (best_d == INFINITY) return false;
  for (int i = 0; i < n; ++i)
    if (diff(i, out[i]) > options_.near_distance) return false;
  const Eigen::Isometry3d X = chain_.tipPose(out);
  if ((X.translation() - target.translation()).norm() > options_.position_tolerance ||
      Eigen::AngleAxisd(target.linear().transpose() * X.linear()).angle() >
          options_.orientation_tolerance)
    return false;
  q = out;
  return true;
}

bool AnalyticIk::solveNear(const Eigen::Isometry3d& T, const Eigen::VectorXd& seed,
                           Eigen::VectorXd& q) const {
  const int n = chain_.dof(), f = structure_.free_joint;
  if (seed.size() != n || !seed.allFinite()) return false;
  // The seed's own branch first (one FK check); the full enumeration when that branch has left
  // the limits or the tolerance.
  if (solveBranchNear(T, seed, q)) return true;
  const auto distance = [&](const AnalyticSolutions::Vector& a, const Eigen::VectorXd& b) {
    double d = 0.0;
    for (int i = 0; i < n; ++i) {
      const double di = continuous_[i] ? std::remainder(a[i] - b[i], 2 * M_PI) : a[i] - b[i];
      d = std::max(d, std::abs(di));
    }
    return d;
  };
  const auto nearest = [&](const Eigen::VectorXd& from, Eigen::VectorXd& to) {
    AnalyticSolutions s;
    solveAt(T, f >= 0 ? from[f] : 0.0, s);
    int best = -1;
    double best_d = options_.near_distance;
    for (int k = 0; k < s.count; ++k)
      if (const double d = distance(s.q[k], from); d <= best_d) {
        best_d = d;
        best = k;
      }
    if (best < 0) return false;
    to = s.q[best];
    return true;
  };
  if (nearest(seed, q)) return true;
  // The seed's free-joint value has no solution of its branch (e.g. near a limit): let damped
  // least squares move every joint, then snap onto the exact solution of the branch it reached.
  const RefineResult r = solveDls(chain_, T, seed, options_.dls);
  if (!r.converged()) return false;
  if (!nearest(r.q, q)) q = r.q;
  return true;
}

}  // namespace baseplan::ik
