#include "modopt/static_feasibility.hpp"

#include "modopt/numbers_apart.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

namespace modopt {
namespace {

// A demand counts as beyond a bound only past rounding.
constexpr double kRelTol = 1e-9;
// Hover: no looser than the allocator's relative residual (allocation::Options::tolerance), so
// that a rotor limit the allocator refuses is reported as hover.
constexpr double kHoverRelTol = 1e-12;

bool exceeds(double asked, double available, double scale, double rel_tol = kRelTol) {
  return asked > available + rel_tol * scale;
}

// Three significant digits, as the messages print numbers ("0.172").
constexpr int kDigits = 3;
std::string num(double x) { return numbers_apart(x, x, kDigits).first; }
// Two numbers a message compares, with the digits that tell them apart.
std::pair<std::string, std::string> apart(double a, double b) { return numbers_apart(a, b, kDigits); }

// Which limit bounds a lateral force at an instant: the allocation box (|Fy_i| <= fy_max), the
// roll limit (|Fl_i| <= tan(phi_max) Fz_i) or the rotors' thrust (|F_i| <= fz_max).
enum class Limit { box, roll, thrust };
struct Bound {
  double value;
  Limit limit;
};

struct Peak {
  double value = 0;  // the largest |component| (or component, for signed peaks)
  double t_s = 0;
};

Peak peak_abs(const std::vector<DemandedWrench>& demand, int row) {
  Peak p;
  for (const DemandedWrench& d : demand)
    if (std::abs(d.wrench[row]) > p.value) p = {std::abs(d.wrench[row]), d.t_s};
  return p;
}

class Diagnosis {
 public:
  Diagnosis(const Structure& s, const std::vector<DemandedWrench>& demand, DemandKind kind, const Config* k,
            Bounds bounds)
      : s_(s), demand_(demand), trajectory_(kind == DemandKind::trajectory), plant_(bounds == Bounds::plant), k_(k),
        n_(s.size()), m_(s.total_mass_kg()), g_(s.params().gravity_m_s2), fy_(s.params().fy_max_n()),
        fz_(s.params().fz_max_n()), phi_(s.params().roll_limit_rad) {
    if (k && static_cast<int>(k->size()) != n_)
      throw std::invalid_argument("configuration has " + std::to_string(k->size()) + " modules, the structure " +
                                  std::to_string(n_));
  }

  std::vector<StaticShortfall> run() {
    const bool hover_fails = trajectory_ && hover();
    if (demand_.empty()) return out_;
    if (!hover_fails) vertical();
    const bool x_fails = lateral(0), y_fails = lateral(1);
    if (!x_fails && !y_fails && !(plant_ && lateral_sum()) && !k_) lateral_both();
    tilt(3);
    tilt(4);
    yaw();
    return out_;
  }

 private:
  // "at t = 2.3 s" or "wrench 3": where a peak is.
  std::string where(double t_s) const {
    return trajectory_ ? "at t = " + num(t_s) + " s" : "in wrench " + std::to_string(static_cast<long>(t_s));
  }
  std::string who() const { return k_ ? "configuration " + to_string(*k_) : std::string("the best configuration"); }
  std::string asks() const { return trajectory_ ? "the trajectory asks for " : "the wrench set asks for "; }
  // A trajectory's runs stop at the first instant beyond a bound, not at its peak: that instant
  // (the reason's at_s) and, when the peak is later, " (beyond the bound from t = 0 s)". A wrench
  // set's rows have no order in time: its peak row.
  template <class Beyond>
  double first_beyond(double peak_s, Beyond beyond) const {
    if (!trajectory_) return peak_s;
    for (const DemandedWrench& d : demand_)
      if (beyond(d.wrench)) return d.t_s;
    return peak_s;
  }
  std::string from(double first_s, double peak_s) const {
    return first_s < peak_s ? " (beyond the bound from t = " + num(first_s) + " s)" : std::string();
  }
  void add(std::string quantity, std::string unit, double asked, double available, double at_s, std::string message) {
    out_.push_back({std::move(quantity), std::move(unit), asked, available, at_s, std::move(message)});
  }

  // m g / (4n) per rotor against rotor_force_max_n.
  bool hover() {
    const double need = m_ * g_ / (4.0 * n_), f_max = s_.params().rotor_force_max_n;
    if (!exceeds(need, f_max, f_max, kHoverRelTol)) return false;
    const auto [need_text, f_max_text] = apart(need, f_max);
    add("hover", "N", need, f_max, std::numeric_limits<double>::quiet_NaN(),
        "hover needs " + need_text + " N per rotor (" + std::to_string(n_) + " modules, " + num(m_) +
            " kg); rotor_force_max_n is " + f_max_text + " N");
    return true;
  }

  // 0 ≤ Fz ≤ n fz_max for every configuration (the Fz columns do not depend on k).
  void vertical() {
    Peak up{-std::numeric_limits<double>::infinity(), 0}, down{std::numeric_limits<double>::infinity(), 0};
    for (const DemandedWrench& d : demand_) {
      if (d.wrench[2] > up.value) up = {d.wrench[2], d.t_s};
      if (d.wrench[2] < down.value) down = {d.wrench[2], d.t_s};
    }
    const double cap = n_ * fz_;
    if (exceeds(up.value, cap, cap)) {
      const double first = first_beyond(up.t_s, [&](const Vector6& w) { return exceeds(w[2], cap, cap); });
      if (trajectory_) {
        const auto [asked, available] = apart(up.value / m_ - g_, cap / m_ - g_);
        add("upward", "m/s^2", up.value / m_ - g_, cap / m_ - g_, first,
            asks() + asked + " m/s^2 upward " + where(up.t_s) + from(first, up.t_s) + "; the rotors can give at most " +
                available + " m/s^2 (every rotor at rotor_force_max_n)");
      } else {
        const auto [asked, available] = apart(up.value, cap);
        add("upward", "N", up.value, cap, up.t_s,
            asks() + "Fz = " + asked + " N " + where(up.t_s) + "; the rotors can give at most " + available + " N");
      }
    }
    if (exceeds(0.0, down.value, cap)) {
      const double first = first_beyond(down.t_s, [&](const Vector6& w) { return exceeds(0.0, w[2], cap); });
      if (trajectory_)
        add("downward", "m/s^2", g_ - down.value / m_, g_, first,
            asks() + num(g_ - down.value / m_) + " m/s^2 downward " + where(down.t_s) + from(first, down.t_s) +
                "; the rotors only push up, so at most g = " + num(g_) + " m/s^2");
      else
        add("downward", "N", down.value, 0.0, down.t_s,
            asks() + "Fz = " + num(down.value) + " N " + where(down.t_s) + "; the rotors only push up (Fz >= 0)");
    }
  }

  // Module i's lateral force lies along -x of S when k_i = 1, along +y when k_i = 0 (eq. 4-5).
  int pushing_along(int axis) const {
    if (!k_) return n_;
    int count = 0;
    for (std::uint8_t b : *k_) count += (axis == 0) == (b != 0);
    return count;
  }

  double force(double f) const { return trajectory_ ? f / m_ : f; }  // as the messages give it
  std::string unit() const { return trajectory_ ? "m/s^2" : "N"; }
  std::string thrust(double fz) const {
    return trajectory_ ? "Fz / m = " + num(fz / m_) + " m/s^2" : "Fz = " + num(fz) + " N";
  }

  // A module delivers (Fl_i, Fz_i) = t (sin th, cos th), 0 <= t <= fz_max, |th| <= phi_max (the
  // plant clamps the roll): |Fl_i| <= tan(phi_max) Fz_i (no limit from phi_max >= pi/2).
  double roll_cap(double fz) const {
    return phi_ >= M_PI / 2 ? std::numeric_limits<double>::infinity() : std::tan(phi_) * fz;
  }
  // What `group` modules' thrust circles (radius fz_max each) leave of one component when they
  // carry what `others` modules cannot of the other: the lateral force left with the thrust
  // `component` asked, or (the circle is symmetric) the thrust left with a lateral force.
  double circle_cap(double component, int group, int others) const {
    const double carried = std::max(0.0, component - others * fz_), radius = group * fz_;
    return std::sqrt(std::max(0.0, radius * radius - carried * carried));
  }
  // The tightest bound on |F| along one axis with the thrust fz asked: the box's n_x fy_max, and
  // at the plant the roll cone and the thrust circle (which are never looser than the box for the
  // best configuration, n modules along the axis).
  Bound axis_bound(double fz, int group, int others) const {
    Bound b{group * fy_, Limit::box};
    if (!plant_) return b;
    for (const Bound c : {Bound{roll_cap(fz), Limit::roll}, Bound{circle_cap(fz, group, others), Limit::thrust}})
      if (c.value < b.value) b = c;
    return b;
  }
  // The instants the lateral bounds of the plant look at: 0 <= Fz <= n fz_max (the others are
  // beyond the vertical bounds or hover, reported as such).
  bool lifts(const Vector6& w) const { return !plant_ || (w[2] >= 0 && w[2] <= n_ * fz_); }

  // A bound that varies with the instant: demand(w) gives what is asked and its bound (N). The
  // first instant beyond (a trajectory's runs stop there) and the one of largest excess, which the
  // message names (a wrench set: that row); of excesses equal but for rounding, the first.
  struct Beyond {
    double first_s;
    const DemandedWrench* peak;
    double asked;
    Bound bound;
  };
  // scale: the quantity's, for the tolerance (fz_max for forces).
  template <class Demand>
  std::optional<Beyond> scan(Demand demand, double scale) const {
    std::optional<Beyond> out;
    double largest = 0;
    for (const DemandedWrench& d : demand_) {
      if (!lifts(d.wrench)) continue;
      const auto [asked, bound] = demand(d.wrench);
      const double excess = asked - bound.value;
      if (!(excess > kRelTol * scale)) continue;
      if (!out) out = Beyond{d.t_s, &d, asked, bound};
      else if (!exceeds(excess, largest, scale)) continue;  // a later peak past rounding only
      out->peak = &d, out->asked = asked, out->bound = bound, largest = excess;
    }
    if (out && !trajectory_) out->first_s = out->peak->t_s;
    return out;
  }

  // "... can give 10.5 m/s^2 (all 6 modules pushing along x, 0.421 N each)", or what the roll
  // limit or the thrust leaves with the thrust asked then.
  std::string can_give(const Bound& b, const std::string& available, const std::string& along, int group,
                       double fz) const {
    const std::string amount = available + " " + unit(), whose = k_ ? who() + "'s " : std::string("the ");
    switch (b.limit) {
      case Limit::box:
        return who() + " can give " + amount + " (" +
               (k_ ? std::to_string(group) + " of " + std::to_string(n_) + " modules push"
                   : "all " + std::to_string(n_) + " modules pushing") +
               " " + along + ", " + num(fy_) + " N each)";
      case Limit::roll:
        return "within the roll limit of " + num(phi_) + " rad " + whose + "modules can give at most " + amount + " " +
               along + " with the thrust asked then (" + thrust(fz) + ")";
      case Limit::thrust: break;
    }
    return "with the thrust asked then (" + thrust(fz) + ") " + whose + "modules can give at most " + amount + " " +
           along + " (every rotor at rotor_force_max_n" +
           (k_ && group < n_ ? ", the other " + std::to_string(n_ - group) + " carrying what they can of the thrust"
                             : std::string()) +
           ")";
  }

  bool lateral(int axis) {
    const int group = pushing_along(axis);
    const std::optional<Beyond> b = scan(
        [&](const Vector6& w) {
          return std::pair{std::abs(w[axis]), axis_bound(w[2], group, n_ - group)};
        },
        fz_);
    if (!b) return false;
    const std::string name = axis == 0 ? "x" : "y";
    const auto [asked, available] = apart(force(b->asked), force(b->bound.value));
    add("lateral " + name, unit(), force(b->asked), force(b->bound.value), b->first_s,
        asks() + asked + " " + unit() + " along " + name + " " + where(b->peak->t_s) + from(b->first_s, b->peak->t_s) +
            "; " + can_give(b->bound, available, "along " + name, group, b->peak->wrench[2]));
    return true;
  }

  // Both axes at one instant, at the plant: sum_i |Fl_i| <= tan(phi_max) Fz, so |Fx| + |Fy| <=
  // tan(phi_max) Fz; and the thrust circles: for the best configuration (|Fx| + |Fy|, Fz) within
  // n fz_max, for configuration k the x and y groups' circles with some split of Fz, so Fz at most
  // sqrt((n_x fz_max)^2 - Fx^2) + sqrt((n_y fz_max)^2 - Fy^2).
  bool lateral_sum() {
    const int nx = pushing_along(0), ny = n_ - nx;
    const std::optional<Beyond> b = scan(
        [&](const Vector6& w) {
          const double sum = std::abs(w[0]) + std::abs(w[1]);
          const Bound roll{roll_cap(w[2]), Limit::roll};
          if (!k_) {
            const Bound circle{circle_cap(w[2], n_, 0), Limit::thrust};
            return std::pair{sum, circle.value < roll.value ? circle : roll};
          }
          const double carry = circle_cap(std::abs(w[0]), nx, 0) + circle_cap(std::abs(w[1]), ny, 0);
          return w[2] - carry > sum - roll.value ? std::pair{w[2], Bound{carry, Limit::thrust}} : std::pair{sum, roll};
        },
        fz_);
    if (!b) return false;
    const Vector6& w = b->peak->wrench;
    const std::string lateral = asks() + num(force(std::abs(w[0]))) + " " + unit() + " along x and " +
                                num(force(std::abs(w[1]))) + " " + unit() + " along y " + where(b->peak->t_s) +
                                from(b->first_s, b->peak->t_s);
    const auto [asked, available] = apart(force(b->asked), force(b->bound.value));
    std::string message;
    if (k_ && b->bound.limit == Limit::thrust)
      message = lateral + " with " + thrust(w[2]) + "; with those lateral forces the " + std::to_string(nx) +
                " modules along x and the " + std::to_string(ny) + " along y of " + who() + " can carry at most " +
                (trajectory_ ? "Fz / m = " + available + " m/s^2" : "Fz = " + available + " N") +
                " (every rotor at rotor_force_max_n)";
    else
      message = lateral + " (" + asked + " " + unit() + " together); " +
                can_give(b->bound, available, "along x and y together", n_, w[2]);
    add("lateral x+y", unit(), force(b->asked), force(b->bound.value), b->first_s, message);
    return true;
  }

  // One configuration for the whole task: ⌈peak_x / fy⌉ modules along x and ⌈peak_y / fy⌉ along y.
  // Along a trajectory every configuration is beyond its bound by the first instant at which the
  // peaks so far need more than n modules (each run stops there or before); a wrench set names
  // both peak rows, and its at_s is NaN (no one row is the reason). No lateral force at all at
  // phi_max = 0 (fy = 0): the single axes say so.
  void lateral_both() {
    if (!(fy_ > 0)) return;
    const Peak px = peak_abs(demand_, 0), py = peak_abs(demand_, 1);
    auto needed = [this](double f) { return static_cast<int>(std::ceil(f / fy_ - kRelTol)); };
    const int nx = needed(px.value), ny = needed(py.value);
    if (nx + ny <= n_) return;
    const double later_peak_s = std::max(px.t_s, py.t_s);
    double first = std::numeric_limits<double>::quiet_NaN();
    if (trajectory_) {
      double x_so_far = 0, y_so_far = 0;
      first = first_beyond(later_peak_s, [&](const Vector6& w) {
        x_so_far = std::max(x_so_far, std::abs(w[0])), y_so_far = std::max(y_so_far, std::abs(w[1]));
        return needed(x_so_far) + needed(y_so_far) > n_;
      });
    }
    const double scale = trajectory_ ? 1.0 / m_ : 1.0;
    const std::string unit = trajectory_ ? " m/s^2" : " N";
    add("lateral x+y", "modules", nx + ny, n_, first,
        asks() + num(px.value * scale) + unit + " along x " + where(px.t_s) + " and " + num(py.value * scale) + unit +
            " along y " + where(py.t_s) + (trajectory_ ? from(first, later_peak_s) : std::string()) + ": that takes " +
            std::to_string(nx) + " modules pushing along x and " + std::to_string(ny) + " along y (" + num(fy_) +
            " N each), and there are " + std::to_string(n_));
  }

  // Mx = Σ y_i Fz_i, My = -Σ x_i Fz_i with 0 ≤ Fz_i ≤ fz_max and Σ Fz_i = Fz(t): the extremes put
  // fz_max on the modules of largest (smallest) arm first.
  void tilt(int row) {
    std::vector<double> arms;
    for (const auto& r : s_.positions()) arms.push_back(row == 3 ? r.y() : -r.x());
    std::sort(arms.begin(), arms.end());
    auto extreme = [&](double fz_total, bool largest) {
      double left = fz_total, m = 0;
      for (int j = 0; j < n_ && left > 0; ++j) {
        const double f = std::min(fz_, left);
        m += f * arms[largest ? n_ - 1 - j : j];
        left -= f;
      }
      return m;
    };
    const double scale = n_ * fz_ * s_.spacing_m();
    // The instant reported: a trajectory's first beyond the bound (its runs stop there), a wrench
    // set's of largest excess; the largest excess is named too when it comes later.
    const DemandedWrench *worst = nullptr, *largest = nullptr;
    double worst_excess = 0, worst_lo = 0, worst_hi = 0, largest_excess = 0;
    for (const DemandedWrench& d : demand_) {
      const double fz_total = d.wrench[2];
      if (fz_total < 0 || fz_total > n_ * fz_) continue;  // reported as vertical
      const double lo = extreme(fz_total, false), hi = extreme(fz_total, true), m = d.wrench[row];
      const double excess = std::max(m - hi, lo - m);
      if (!(excess > kRelTol * scale)) continue;
      if (excess > largest_excess) largest = &d, largest_excess = excess;
      if (!worst || (!trajectory_ && excess > worst_excess))
        worst = &d, worst_excess = excess, worst_lo = lo, worst_hi = hi;
    }
    if (!worst) return;
    const std::string later = largest != worst
                                  ? "; the largest excess, " + num(largest_excess) + " N m, is " + where(largest->t_s)
                                  : std::string();
    const double m = worst->wrench[row], inertia = s_.inertia()(row - 3, row - 3);
    const char* name = row == 3 ? "Mx" : "My";
    const char* axis = row == 3 ? "x" : "y";
    add(name, "N m", m, m > worst_hi ? worst_hi : worst_lo, worst->t_s,
        asks() + "a moment " + name + " = " + num(m) + " N m" +
            (trajectory_ ? " (" + num(m / inertia) + " rad/s^2 about " + axis + ")" : std::string()) + " " +
            where(worst->t_s) + "; with the thrust asked then (Fz = " + num(worst->wrench[2]) +
            " N) the rotors can give " + name + " from " + num(worst_lo) + " to " + num(worst_hi) + " N m" + later);
  }

  // |Mz| <= sum_i a_i |Fl_i|, a_i the lever arm of module i's lateral force (k_i ? |y_i| : |x_i|;
  // the longer of the two for the best configuration). In the box |Fl_i| <= fy_max; at the plant
  // also |Fl_i| <= tan(phi_max) Fz_i with sum_i Fz_i = Fz, so the most puts the thrust asked on
  // the longest arms first, up to T cos(phi_max) each (where the cone reaches fy_max). box: the
  // box's fy_max sum_i a_i, the same at every instant.
  Bound yaw_bound(double fz, const std::vector<double>& arms, double box) const {
    if (!plant_ || phi_ >= M_PI / 2) return {box, Limit::box};
    const double each = fz_ * std::cos(phi_);
    double left = std::max(0.0, fz), cone = 0;
    for (double a : arms) {  // longest first
      const double share = std::min(each, left);
      cone += a * share, left -= share;
    }
    cone *= std::tan(phi_);
    return cone < box ? Bound{cone, Limit::roll} : Bound{box, Limit::box};
  }

  void yaw() {
    std::vector<double> arms(n_);
    for (int i = 0; i < n_; ++i) {
      const double x = std::abs(s_.positions()[i].x()), y = std::abs(s_.positions()[i].y());
      arms[i] = k_ ? ((*k_)[i] ? y : x) : std::max(x, y);
    }
    std::sort(arms.begin(), arms.end(), std::greater<>());
    double box = 0;
    for (double a : arms) box += fy_ * a;
    const std::optional<Beyond> b = scan(
        [&](const Vector6& w) {
          return std::pair{std::abs(w[5]), yaw_bound(w[2], arms, box)};
        },
        fy_ * s_.spacing_m());
    if (!b) return;
    const double inertia = s_.inertia()(2, 2);
    auto accel = [&](double m) { return trajectory_ ? " (" + num(m / inertia) + " rad/s^2)" : std::string(); };
    const auto [asked, available] = apart(b->asked, b->bound.value);
    const std::string gives = b->bound.limit == Limit::roll
                                  ? "within the roll limit of " + num(phi_) + " rad " +
                                        (k_ ? who() + "'s " : std::string("the ")) + "modules can give at most " +
                                        available + " N m" + accel(b->bound.value) + " with the thrust asked then (" +
                                        thrust(b->peak->wrench[2]) + ")"
                                  : who() + " can give " + available + " N m" + accel(b->bound.value) +
                                        (k_ ? std::string() : " (every module turned to its longer lever arm)");
    add("Mz", "N m", b->asked, b->bound.value, b->first_s,
        asks() + "a yaw moment of " + asked + " N m" + accel(b->asked) + " " + where(b->peak->t_s) +
            from(b->first_s, b->peak->t_s) + "; " + gives);
  }

  const Structure& s_;
  const std::vector<DemandedWrench>& demand_;
  bool trajectory_, plant_;
  const Config* k_;
  int n_;
  double m_, g_, fy_, fz_, phi_;
  std::vector<StaticShortfall> out_;
};

}  // namespace

std::vector<DemandedWrench> feed_forward_wrenches(const Structure& s, const ControllerGains& gains,
                                                  const Trajectory& trajectory, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) throw std::invalid_argument("the demand's time step must be positive");
  const double tf = trajectory.duration_s();
  dt_s = std::max(dt_s, tf / kMaxDemandSamples);
  std::vector<DemandedWrench> out;
  auto at = [&](double t) {
    const TrajectoryPoint ref = trajectory.sample(t);
    out.push_back({t, desired_wrench(s, gains, {ref.position, ref.velocity, ref.attitude, ref.angular_velocity}, ref)});
  };
  for (long j = 0; j * dt_s < tf; ++j) at(j * dt_s);
  at(tf);
  return out;
}

std::vector<DemandedWrench> wrench_set_demand(const std::vector<Vector6>& wrenches) {
  std::vector<DemandedWrench> out;
  for (std::size_t j = 0; j < wrenches.size(); ++j) out.push_back({static_cast<double>(j + 1), wrenches[j]});
  return out;
}

std::vector<StaticShortfall> static_shortfalls(const Structure& s, const std::vector<DemandedWrench>& demand,
                                               DemandKind kind, const Config* k, Bounds bounds) {
  return Diagnosis(s, demand, kind, k, bounds).run();
}

}  // namespace modopt
