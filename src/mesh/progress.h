#pragma once
// Progress reporting and cancellation for long operations (the window shows a progress bar).

#include <functional>

namespace vp {

/// Receives the fraction of work done, in [0, 1], now and then; returns false to cancel, after
/// which the operation throws CancelledError.
using ProgressCallback = std::function<bool(double fraction)>;

}  // namespace vp
