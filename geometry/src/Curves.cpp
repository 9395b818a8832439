#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Curves.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <vector>

namespace itplan::geometry {
namespace {

using core::kPi;
constexpr double kTurn = 2.0 * std::numbers::pi;
// Lengths (in radii) this much below zero still count as zero.
constexpr double kZero = 1e-10;

double mod2pi(double a) {
  double r = std::fmod(a, kTurn);
  if (r < 0.0) r += kTurn;
  return r >= kTurn ? 0.0 : r;
}

// Into (-pi, pi]: the Reeds-Shepp formulas' range, where their sign tests
// tell forward from reverse pieces.
double wrap_pi(double a) {
  double r = std::fmod(a, kTurn);
  if (r <= -kPi)
    r += kTurn;
  else if (r > kPi)
    r -= kTurn;
  return r;
}

void polar(double x, double y, double& r, double& theta) {
  r = std::hypot(x, y);
  theta = std::atan2(y, x);
}

// A candidate in the unit frame: the start at the origin facing +x, the
// goal at (x, y, phi), lengths in radii.
struct Word {
  std::array<Steer, 5> steer{};
  std::array<double, 5> length{};
  int count = 0;
  double total() const {
    double s = 0.0;
    for (int i = 0; i < count; ++i) s += std::abs(length[static_cast<std::size_t>(i)]);
    return s;
  }
};

constexpr Steer L = Steer::left, S = Steer::straight, R = Steer::right;

Pose2 drive_unit(const Pose2& p, Steer steer, double v) {
  switch (steer) {
    case Steer::left:
      return {p.x + std::sin(p.theta + v) - std::sin(p.theta), p.y - std::cos(p.theta + v) + std::cos(p.theta),
              p.theta + v};
    case Steer::right:
      return {p.x - std::sin(p.theta - v) + std::sin(p.theta), p.y + std::cos(p.theta - v) - std::cos(p.theta),
              p.theta - v};
    case Steer::straight:
      break;
  }
  return {p.x + v * std::cos(p.theta), p.y + v * std::sin(p.theta), p.theta};
}

// Keeps the shortest candidate that really ends at the goal: each closed form
// is checked by driving it, so a case that does not apply is never taken.
class Shortest {
 public:
  Shortest(double x, double y, double phi) : x_(x), y_(y), phi_(phi) {}

  void offer(std::initializer_list<Steer> steer, std::initializer_list<double> length) {
    Word w;
    auto s = steer.begin();
    for (const double l : length) {
      w.steer[static_cast<std::size_t>(w.count)] = *s++;
      w.length[static_cast<std::size_t>(w.count++)] = l;
    }
    if (!(w.total() < best_.total() - 1e-12) && found_) return;
    Pose2 p{};
    for (int i = 0; i < w.count; ++i)
      p = drive_unit(p, w.steer[static_cast<std::size_t>(i)], w.length[static_cast<std::size_t>(i)]);
    const double tol = 1e-7 * (1.0 + std::abs(x_) + std::abs(y_));
    if (std::abs(p.x - x_) > tol || std::abs(p.y - y_) > tol || std::abs(angle_difference(p.theta, phi_)) > 1e-7)
      return;
    best_ = w;
    found_ = true;
  }
  bool found() const { return found_; }
  const Word& best() const { return best_; }
  double x() const { return x_; }
  double y() const { return y_; }
  double phi() const { return phi_; }

 private:
  double x_, y_, phi_;
  Word best_{};
  bool found_ = false;
};

// ---- Dubins: tangents between the turning circles at both ends ----

void dubins_words(Shortest& out) {
  const double x = out.x(), y = out.y(), phi = out.phi();
  const Point2 left0{0.0, 1.0}, right0{0.0, -1.0};
  const Point2 left1{x - std::sin(phi), y + std::cos(phi)}, right1{x + std::sin(phi), y - std::cos(phi)};
  {  // LSL and RSR: outer tangents, the straight line parallel to the centres' join
    const Point2 v = left1 - left0;
    const double psi = std::atan2(v.y(), v.x());
    out.offer({L, S, L}, {mod2pi(psi), v.norm(), mod2pi(phi - psi)});
    const Point2 w = right1 - right0;
    const double chi = std::atan2(w.y(), w.x());
    out.offer({R, S, R}, {mod2pi(-chi), w.norm(), mod2pi(chi - phi)});
  }
  {  // LSR and RSL: inner tangents, which exist when the circles do not overlap
    const Point2 v = right1 - left0;
    if (const double d2 = v.squaredNorm(); d2 >= 4.0) {
      const double p = std::sqrt(d2 - 4.0);
      const double psi = std::atan2(v.y(), v.x()) + std::atan2(2.0, p);
      out.offer({L, S, R}, {mod2pi(psi), p, mod2pi(psi - phi)});
    }
    const Point2 w = left1 - right0;
    if (const double d2 = w.squaredNorm(); d2 >= 4.0) {
      const double p = std::sqrt(d2 - 4.0);
      const double psi = std::atan2(w.y(), w.x()) - std::atan2(2.0, p);
      out.offer({R, S, L}, {mod2pi(-psi), p, mod2pi(phi - psi)});
    }
  }
  // LRL and RLR: a third circle touching both end circles, on either side.
  for (const double side : {1.0, -1.0}) {
    const Point2 v = left1 - left0;
    if (const double d = v.norm(); d <= 4.0 && d > 0.0) {
      const double a = std::atan2(v.y(), v.x()) + side * std::acos(d / 4.0);
      const Point2 mid = left0 + 2.0 * Point2{std::cos(a), std::sin(a)};
      const Point2 u = 0.5 * (mid - left0), w = 0.5 * (mid - left1);
      const double psi1 = std::atan2(u.x(), -u.y()), psi2 = std::atan2(w.x(), -w.y());
      out.offer({L, R, L}, {mod2pi(psi1), mod2pi(psi1 - psi2), mod2pi(phi - psi2)});
    }
    const Point2 r = right1 - right0;
    if (const double d = r.norm(); d <= 4.0 && d > 0.0) {
      const double a = std::atan2(r.y(), r.x()) + side * std::acos(d / 4.0);
      const Point2 mid = right0 + 2.0 * Point2{std::cos(a), std::sin(a)};
      const Point2 u = 0.5 * (mid - right0), w = 0.5 * (mid - right1);
      const double psi1 = std::atan2(-u.x(), u.y()), psi2 = std::atan2(-w.x(), w.y());
      out.offer({R, L, R}, {mod2pi(-psi1), mod2pi(psi2 - psi1), mod2pi(psi2 - phi)});
    }
  }
}

// ---- Reeds-Shepp: the base formulas of Reeds and Shepp (1990), section 8 ----

bool lp_sp_lp(double x, double y, double phi, double& t, double& u, double& v) {
  polar(x - std::sin(phi), y - 1.0 + std::cos(phi), u, t);
  if (t < -kZero) return false;
  v = wrap_pi(phi - t);
  return v >= -kZero;
}

bool lp_sp_rp(double x, double y, double phi, double& t, double& u, double& v) {
  double u1, t1;
  polar(x + std::sin(phi), y - 1.0 - std::cos(phi), u1, t1);
  u1 = u1 * u1;
  if (u1 < 4.0) return false;
  u = std::sqrt(u1 - 4.0);
  const double theta = std::atan2(2.0, u);
  t = wrap_pi(t1 + theta);
  v = wrap_pi(t - phi);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_l(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x - std::sin(phi), eta = y - 1.0 + std::cos(phi);
  double u1, theta;
  polar(xi, eta, u1, theta);
  if (u1 > 4.0) return false;
  u = -2.0 * std::asin(0.25 * u1);
  t = wrap_pi(theta + 0.5 * u + kPi);
  v = wrap_pi(phi - t + u);
  return t >= -kZero && u <= kZero;
}

void tau_omega(double u, double v, double xi, double eta, double phi, double& tau, double& omega) {
  const double delta = wrap_pi(u - v);
  const double a = std::sin(u) - std::sin(delta), b = std::cos(u) - std::cos(delta) - 1.0;
  const double t1 = std::atan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2.0 * (std::cos(delta) - std::cos(v) - std::cos(u)) + 3.0;
  tau = t2 < 0.0 ? wrap_pi(t1 + kPi) : wrap_pi(t1);
  omega = wrap_pi(tau - u + v - phi);
}

bool lp_rup_lum_rm(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x + std::sin(phi), eta = y - 1.0 - std::cos(phi);
  const double rho = 0.25 * (2.0 + std::hypot(xi, eta));
  if (rho > 1.0) return false;
  u = std::acos(rho);
  tau_omega(u, -u, xi, eta, phi, t, v);
  return t >= -kZero && v <= kZero;
}

bool lp_rum_lum_rp(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x + std::sin(phi), eta = y - 1.0 - std::cos(phi);
  const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
  if (rho < 0.0 || rho > 1.0) return false;
  u = -std::acos(rho);
  if (u < -0.5 * kPi) return false;
  tau_omega(u, u, xi, eta, phi, t, v);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_sm_lm(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x - std::sin(phi), eta = y - 1.0 + std::cos(phi);
  double rho, theta;
  polar(xi, eta, rho, theta);
  if (rho < 2.0) return false;
  const double r = std::sqrt(rho * rho - 4.0);
  u = 2.0 - r;
  t = wrap_pi(theta + std::atan2(r, -2.0));
  v = wrap_pi(phi - 0.5 * kPi - t);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_sm_rm(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x + std::sin(phi), eta = y - 1.0 - std::cos(phi);
  double rho, theta;
  polar(-eta, xi, rho, theta);
  if (rho < 2.0) return false;
  t = theta;
  u = 2.0 - rho;
  v = wrap_pi(t + 0.5 * kPi - phi);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_s_lm_rp(double x, double y, double phi, double& t, double& u, double& v) {
  const double xi = x + std::sin(phi), eta = y - 1.0 - std::cos(phi);
  double rho, theta;
  polar(xi, eta, rho, theta);
  if (rho < 2.0) return false;
  u = 4.0 - std::sqrt(rho * rho - 4.0);
  if (u > kZero) return false;
  t = wrap_pi(std::atan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
  v = wrap_pi(t - phi);
  return t >= -kZero && v >= -kZero;
}

using Base = bool (*)(double, double, double, double&, double&, double&);

Steer mirror(Steer s) { return s == L ? R : s == R ? L : S; }

// A base formula in its four symmetric forms: as given, time-flipped (every
// piece reversed), reflected (left and right swapped) and both. `make` is
// called with (reflected, sign, t, u, v) for each form that applies: it
// offers its word with left and right swapped if reflected and every length
// times `sign`.
template <class Make>
void symmetric(Base base, double x, double y, double phi, Make make) {
  double t, u, v;
  if (base(x, y, phi, t, u, v)) make(false, 1.0, t, u, v);
  if (base(-x, y, -phi, t, u, v)) make(false, -1.0, t, u, v);
  if (base(x, -y, -phi, t, u, v)) make(true, 1.0, t, u, v);
  if (base(-x, -y, phi, t, u, v)) make(true, -1.0, t, u, v);
}

void reeds_shepp_words(Shortest& out) {
  const double x = out.x(), y = out.y(), phi = out.phi();
  const auto word = [&](std::initializer_list<Steer> steer, bool reflect, double sign,
                        std::initializer_list<double> lengths) {
    std::vector<Steer> s(steer);
    if (reflect)
      for (auto& e : s) e = mirror(e);
    std::vector<double> l(lengths);
    for (auto& e : l) e *= sign;
    switch (s.size()) {
      case 3:
        out.offer({s[0], s[1], s[2]}, {l[0], l[1], l[2]});
        break;
      case 4:
        out.offer({s[0], s[1], s[2], s[3]}, {l[0], l[1], l[2], l[3]});
        break;
      default:
        out.offer({s[0], s[1], s[2], s[3], s[4]}, {l[0], l[1], l[2], l[3], l[4]});
    }
  };
  const double half = 0.5 * kPi;
  // CSC
  symmetric(lp_sp_lp, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, S, L}, r, g, {t, u, v});
  });
  symmetric(lp_sp_rp, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, S, R}, r, g, {t, u, v});
  });
  // CCC, forwards and backwards (the goal seen from the start's end)
  const double xb = x * std::cos(phi) + y * std::sin(phi), yb = x * std::sin(phi) - y * std::cos(phi);
  symmetric(lp_rm_l, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, L}, r, g, {t, u, v});
  });
  symmetric(lp_rm_l, xb, yb, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, L}, r, g, {v, u, t});
  });
  // CCCC
  symmetric(lp_rup_lum_rm, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, L, R}, r, g, {t, u, -u, v});
  });
  symmetric(lp_rum_lum_rp, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, L, R}, r, g, {t, u, u, v});
  });
  // CCSC, forwards and backwards
  symmetric(lp_rm_sm_lm, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, S, L}, r, g, {t, -half, u, v});
  });
  symmetric(lp_rm_sm_rm, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, S, R}, r, g, {t, -half, u, v});
  });
  symmetric(lp_rm_sm_lm, xb, yb, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, S, R, L}, r, g, {v, u, -half, t});
  });
  symmetric(lp_rm_sm_rm, xb, yb, phi, [&](bool r, double g, double t, double u, double v) {
    word({R, S, R, L}, r, g, {v, u, -half, t});
  });
  // CCSCC
  symmetric(lp_rm_s_lm_rp, x, y, phi, [&](bool r, double g, double t, double u, double v) {
    word({L, R, S, L, R}, r, g, {t, -half, u, -half, v});
  });
}

template <class Words>
Curve shortest_curve(const Pose2& from, const Pose2& to, double radius, Words words) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw UsageError("curves: the turning radius must be positive");
  const double dx = to.x - from.x, dy = to.y - from.y, c = std::cos(from.theta), s = std::sin(from.theta);
  Shortest best((c * dx + s * dy) / radius, (-s * dx + c * dy) / radius, wrap_angle(to.theta - from.theta));
  words(best);
  Curve curve(from, radius);
  if (!best.found()) return curve;  // not finite input
  const Word& w = best.best();
  for (int i = 0; i < w.count; ++i)
    if (std::abs(w.length[static_cast<std::size_t>(i)]) > 1e-12)
      curve.add(w.steer[static_cast<std::size_t>(i)], w.length[static_cast<std::size_t>(i)] * radius);
  return curve;
}

}  // namespace

void Curve::add(Steer steer, double length) {
  if (count_ == static_cast<int>(pieces_.size())) throw UsageError("Curve: at most five pieces");
  pieces_[static_cast<std::size_t>(count_++)] = {steer, length};
}

double Curve::length() const {
  double s = 0.0;
  for (int i = 0; i < count_; ++i) s += std::abs(pieces_[static_cast<std::size_t>(i)].length);
  return s;
}

Pose2 drive(const Pose2& p, Steer steer, double length, double radius) {
  const Pose2 unit = drive_unit({0.0, 0.0, p.theta}, steer, length / radius);
  return {p.x + unit.x * radius, p.y + unit.y * radius, wrap_angle(unit.theta)};
}

Pose2 Curve::at(double s) const {
  Pose2 p = from_;
  for (int i = 0; i < count_ && s > 0.0; ++i) {
    const CurvePiece& piece = pieces_[static_cast<std::size_t>(i)];
    const double along = std::min(s, std::abs(piece.length));
    p = drive(p, piece.steer, std::copysign(along, piece.length), radius_);
    s -= along;
  }
  return p;
}

Curve dubins_curve(const Pose2& from, const Pose2& to, double radius) {
  return shortest_curve(from, to, radius, dubins_words);
}

Curve reeds_shepp_curve(const Pose2& from, const Pose2& to, double radius) {
  return shortest_curve(from, to, radius, reeds_shepp_words);
}

}  // namespace itplan::geometry
