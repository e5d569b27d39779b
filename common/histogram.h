#pragma once
// Histograms scaled as densities, to set beside the pdf their samples follow.
#include <cmath>
#include <span>
#include <vector>

namespace mc {

// ANCHOR: histogram
struct Histogram {
    std::vector<double> edges, density;  // bins + 1 edges, bins heights
};

// A histogram normalised as a density: count / (N * bin width). A sample
// outside [lo, hi) is in no bin but still counts in N.
inline Histogram histogram(std::span<const double> xs, double lo, double hi, int bins) {
    Histogram h;
    std::vector<double> counts(bins, 0.0);
    for (const double x : xs) {
        const int i = static_cast<int>(std::floor((x - lo) / (hi - lo) * bins));
        if (i >= 0 && i < bins) counts[i] += 1.0;
    }
    const double width = (hi - lo) / bins;
    for (int i = 0; i <= bins; ++i) h.edges.push_back(lo + i * width);
    for (const double c : counts) h.density.push_back(c / (xs.size() * width));
    return h;
}
// ANCHOR_END: histogram

}  // namespace mc
