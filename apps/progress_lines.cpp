#include "apps/progress_lines.hpp"

#include <chrono>
#include <cstdio>

#include "apps/cli_options.hpp"
#include "core/error.hpp"

namespace discern::apps {

ThrottledProgress::ThrottledProgress(std::string prefix, double period)
    : prefix_(std::move(prefix)), period_(period), enabled_(progressEnabled()) {}

void ThrottledProgress::operator()(const std::string& text, bool force) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const double now = watch_.seconds();
  if (!force && now - last_ < period_) return;
  last_ = now;
  std::fprintf(stderr, "[%s %7.1f s] %s\n", prefix_.c_str(), now, core::printableText(text).c_str());
}

Heartbeat::Heartbeat(std::string prefix, std::string status, double period)
    : prefix_(std::move(prefix)), status_(std::move(status)), period_(period) {
  if (progressEnabled()) thread_ = std::thread([this] { run(); });
}

Heartbeat::~Heartbeat() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::set(std::string status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  status_ = std::move(status);
}

void Heartbeat::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto period = std::chrono::duration<double>(period_);
  while (!wake_.wait_for(lock, period, [this] { return stop_; }))
    std::fprintf(stderr, "[%s %7.1f s] %s\n", prefix_.c_str(), watch_.seconds(),
                 core::printableText(status_).c_str());
}

}  // namespace discern::apps
