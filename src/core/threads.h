// How many threads a `threads:` setting means: a positive count as given,
// 0 or less one per core (at least one).
#pragma once

#include <algorithm>
#include <thread>

namespace parkrl {

inline int resolve_threads(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace parkrl
