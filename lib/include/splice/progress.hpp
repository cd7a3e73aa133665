#pragma once

#include <cstddef>
#include <functional>

namespace splice {

// How far a long computation is: `done` of `total` units of its work (cubics
// fitted, pieces offset), reported from the computing thread now and then.
// `total` may grow as the work finds more to do. An empty function reports
// nothing; a callback must be cheap and must not throw. The CLI draws it as
// the batch progress line (cmd/progress.hpp); lib/ only counts.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

}  // namespace splice
