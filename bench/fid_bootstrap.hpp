// How far FID_g can be trusted on a bench this size: a paired bootstrap. Each draw resamples the
// motions (the same picks for every row, since row i of every set is the same edit or gap) and the
// reference windows, with replacement, and computes each row's Frechet distance again. Small sets
// bias FID upward, and resampling with repeats biases it further, so read the spread of differences
// and ratios, not the level of one draw.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bench {

// rows: one feature matrix per row of the table, all with the same number of samples (rows of the
// matrix). Returns [row][draw].
std::vector<std::vector<double>> bootstrap_fid(const std::vector<Eigen::MatrixXd>& rows,
                                               const Eigen::MatrixXd& reference, int draws, unsigned seed);

struct Interval {
  double low = 0, median = 0, high = 0;  // 5th, 50th and 95th percentiles
  double share_below = 0;                // fraction of draws below `threshold`
};
Interval interval(std::vector<double> values, double threshold);

// Per draw: a[i] - b[i], or a[i] / b[i].
std::vector<double> differences(const std::vector<double>& a, const std::vector<double>& b);
std::vector<double> ratios(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace bench
