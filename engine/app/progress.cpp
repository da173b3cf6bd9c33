#include "progress.hpp"

#include <unistd.h>

#include <csignal>

#include <string>

#include "core/world.hpp"

namespace polydem {
namespace {

std::string clock_text(double seconds) {
  const long long s = static_cast<long long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (g_signal != 0) {  // asked twice: stop now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
  g_signal = signal;
}

}  // namespace

void watch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int stop_signal() { return g_signal; }

bool ProgressMonitor::stop_requested() const { return g_signal != 0; }

ProgressMonitor::ProgressMonitor(bool quiet, std::string label)
    : quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      label_(label.empty() ? label : label + ": "),
      start_(Clock::now()),
      last_(start_) {}

void ProgressMonitor::step_done(const World& world, long long done, long long total) {
  if (quiet_ || (done % 16 != 0 && done != total)) return;  // reading the clock every step costs
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const double interval = terminal_ ? 0.25 : 5.0;
  if (since < interval && done != total) return;
  const double instant = since > 0 ? (done - last_done_) / since : 0;
  rate_ = rate_ > 0 ? 0.7 * rate_ + 0.3 * instant : instant;
  last_ = now;
  last_done_ = done;
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  const double eta = rate_ > 0 ? (total - done) / rate_ : 0;
  const std::size_t particles = world.bodies.mobile_count();
  if (terminal_) {
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s[%s%s] %3.0f%%  step %lld/%lld  %zu particles  %.3g steps/s  ETA %s ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), 100 * fraction, done,
                 total, particles, rate_, clock_text(eta).c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "polydem: %sstep %lld/%lld (%.0f%%), t = %.6g s, %zu particles, %.3g steps/s, ETA %s\n",
                 label_.c_str(), done, total, 100 * fraction, world.time, particles, rate_, clock_text(eta).c_str());
  }
  std::fflush(stderr);
}

void ProgressMonitor::end() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace polydem
