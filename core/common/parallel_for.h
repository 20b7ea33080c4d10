// fn(i) for every i in [0, count) on `threads` workers (the caller's thread among them) that take
// indices from one shared counter, so uneven items balance. Callers write each i's result to its
// own slot, which keeps their output independent of the thread count. The first exception stops
// the other workers after their current item and is rethrown to the caller.
#pragma once
#include <functional>

namespace dtf {

void parallelFor(int count, int threads, const std::function<void(int)>& fn);

}  // namespace dtf
