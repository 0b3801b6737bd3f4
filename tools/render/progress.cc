#include "tools/render/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fleet::render {

std::string progress_line(int64_t done, int64_t total, double elapsed_s, int bar_width) {
  const int64_t clamped = std::clamp<int64_t>(done, 0, std::max<int64_t>(total, 0));
  const double fraction = total > 0 ? static_cast<double>(clamped) / static_cast<double>(total) : 1.0;
  const int filled = static_cast<int>(std::floor(fraction * bar_width));
  std::string line = "[" + std::string(static_cast<size_t>(filled), '#') +
                     std::string(static_cast<size_t>(bar_width - filled), '-') + "]";
  char tail[128];
  if (clamped > 0 && elapsed_s > 0.0) {
    const double fps = static_cast<double>(clamped) / elapsed_s;
    const auto left_s = static_cast<int64_t>(std::llround(static_cast<double>(total - clamped) / fps));
    std::snprintf(tail, sizeof tail, " %lld/%lld frames %6.1f fps  ETA %lld:%02lld",
                  static_cast<long long>(clamped), static_cast<long long>(total), fps,
                  static_cast<long long>(left_s / 60), static_cast<long long>(left_s % 60));
  } else {
    std::snprintf(tail, sizeof tail, " %lld/%lld frames     -- fps  ETA --",
                  static_cast<long long>(clamped), static_cast<long long>(total));
  }
  return line + tail;
}

}  // namespace fleet::render
