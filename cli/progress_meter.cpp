#include "progress_meter.hpp"

#include <algorithm>
#include <cstdio>

namespace modopt::cli {
namespace {

constexpr double kRecentSeconds = 10;
constexpr double kRedrawSeconds = 0.2;

}  // namespace

void ProgressMeter::update(const search::Progress& p) {
  const bool last = p.done == p.total;
  if (!last && p.elapsed_s - last_draw_s_ < kRedrawSeconds) return;
  last_draw_s_ = p.elapsed_s;
  if (phase_width_ > 0) std::fprintf(stderr, "\r%*s", phase_width_, "");  // the rows replace a phase's line
  phase_width_ = 0;
  const long evaluated = p.done - p.resumed;
  recent_.push_back({p.elapsed_s, evaluated});
  while (recent_.size() > 2 && recent_[1].elapsed_s < p.elapsed_s - kRecentSeconds) recent_.pop_front();
  const Sample& from = recent_.front();
  const double span = p.elapsed_s - from.elapsed_s;
  const double rate = span > 0 ? (evaluated - from.evaluated) / span : 0;
  // "best -" until a configuration completed.
  char best[64] = "-";
  if (p.best_effort) std::snprintf(best, sizeof best, "%s %.6g", p.best_config.c_str(), *p.best_effort);
  if (rate > 0)
    std::fprintf(stderr, "\r%ld/%ld  %.1f cfg/s  %.0f s left  best %s   ", p.done, p.total, rate,
                 (p.total - p.done) / rate, best);
  else std::fprintf(stderr, "\r%ld/%ld  best %s   ", p.done, p.total, best);
  line_open_ = !last;
  if (last) std::fprintf(stderr, "\n");
}

void ProgressMeter::phase(const search::PhaseProgress& p) {
  const double fraction = p.total > 0 ? std::min(1.0, p.done / p.total) : 1.0;
  if (p.phase != phase_) phase_ = p.phase, phase_start_s_ = p.elapsed_s, phase_start_fraction_ = fraction;
  else if (p.elapsed_s - last_draw_s_ < kRedrawSeconds) return;
  last_draw_s_ = p.elapsed_s;
  const double span = p.elapsed_s - phase_start_s_, gained = fraction - phase_start_fraction_;
  const int width = span > 0 && gained > 0 ? std::fprintf(stderr, "\r%s %.0f%%  %.0f s left   ", p.phase,
                                                          100 * fraction, (1 - fraction) * span / gained)
                                           : std::fprintf(stderr, "\r%s %.0f%%   ", p.phase, 100 * fraction);
  phase_width_ = std::max(phase_width_, width - 1);  // without the \r
  line_open_ = true;
}

void ProgressMeter::finish() {
  if (line_open_) std::fprintf(stderr, "\n");
  line_open_ = false;
}

ProgressMeter::~ProgressMeter() { finish(); }

}  // namespace modopt::cli
