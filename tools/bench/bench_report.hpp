#pragma once
// Small pieces the benches' reports share.

#include <string>
#include <vector>

namespace lrodom::bench {

// The q-quantile of v (by rank, q in [0, 1]); NaN when v is empty.
double quantile(std::vector<double> v, double q);

// A number as JSON writes it: "null" where it is not finite (JSON has no NaN nor infinity).
std::string json_number(double v);

}  // namespace lrodom::bench
