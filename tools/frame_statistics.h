// Order statistics of per-frame timings, as `crowd render` and `crowd bench` report them.
#pragma once
#include <vector>

namespace crowd::tools {

// The value below which `fraction` of `values` lie (nearest rank); 0 for none.
double percentile(std::vector<double> values, double fraction);
// The middle value (the mean of the two middle ones for an even count); 0 for none.
double median(std::vector<double> values);

}  // namespace crowd::tools
