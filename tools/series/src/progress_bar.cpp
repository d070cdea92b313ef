#include "trot/series/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <utility>

namespace trot::series {

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  const long h = total / 3600;
  const long m = total / 60 % 60;
  const long s = total % 60;
  char text[32];
  if (h > 0) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", h, m, s);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", m, s);
  }
  return text;
}

ProgressBar::ProgressBar(std::ostream& out, bool interactive, std::string unit)
    : out_(out), interactive_(interactive), unit_(std::move(unit)) {}

ProgressBar ProgressBar::forStderr(std::string unit) {
  return ProgressBar(std::cerr, ::isatty(STDERR_FILENO) == 1, std::move(unit));
}

std::string ProgressBar::line(const Progress& progress, const std::string& unit, int width) {
  const double fraction =
      progress.total == 0 ? 1.0 : static_cast<double>(progress.done) / static_cast<double>(progress.total);
  const int filled = static_cast<int>(std::floor(fraction * width));
  std::ostringstream text;
  text << "[" << std::string(static_cast<std::size_t>(filled), '#')
       << std::string(static_cast<std::size_t>(width - filled), '.') << "]  " << progress.done << "/" << progress.total
       << " " << unit << "  " << formatDuration(progress.elapsedSeconds) << " elapsed";
  if (progress.remainingSeconds >= 0.0 && progress.done < progress.total) {
    text << "  ~" << formatDuration(progress.remainingSeconds) << " left";
  }
  if (progress.failed > 0) text << "  " << progress.failed << " failed";
  return text.str();
}

void ProgressBar::update(const Progress& progress) {
  if (interactive_) {
    // \033[K clears what a longer earlier line left behind.
    out_ << "\r" << line(progress, unit_) << "\033[K" << std::flush;
    drawn_ = true;
  } else if (!drawn_ || progress.done != last_.done) {
    out_ << line(progress, unit_) << "\n" << std::flush;
    drawn_ = true;
  }
  last_ = progress;
}

void ProgressBar::note(const std::string& text) {
  if (interactive_ && drawn_) out_ << "\r\033[K";
  out_ << text << "\n";
  if (interactive_ && drawn_) out_ << line(last_, unit_);
  out_ << std::flush;
}

void ProgressBar::finish() {
  if (interactive_ && drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

Observer ProgressBar::observer() {
  return Observer{[this](const Progress& p) { update(p); }, [this](const std::string& text) { note(text); }};
}

}  // namespace trot::series
