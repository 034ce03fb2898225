#include "fid_bootstrap.hpp"

#include <algorithm>
#include <random>

#include "meo/core/metrics/motion_features.hpp"

namespace bench {

namespace {

Eigen::MatrixXd pick(const Eigen::MatrixXd& m, const std::vector<int>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
  return out;
}

std::vector<int> draw(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> any(0, n - 1);
  std::vector<int> v(static_cast<size_t>(n));
  for (int& x : v) x = any(rng);
  return v;
}

}  // namespace

std::vector<std::vector<double>> bootstrap_fid(const std::vector<Eigen::MatrixXd>& rows,
                                               const Eigen::MatrixXd& reference, int draws, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<double>> out(rows.size());
  if (rows.empty()) return out;
  const int n = static_cast<int>(rows[0].rows()), r = static_cast<int>(reference.rows());
  for (int d = 0; d < draws; ++d) {
    const auto picks = draw(rng, n);
    const Eigen::MatrixXd ref = pick(reference, draw(rng, r));
    for (size_t k = 0; k < rows.size(); ++k) {
      const auto f = meo::frechet_distance(pick(rows[k], picks), ref);
      out[k].push_back(f.ok() ? *f : 0.0);
    }
  }
  return out;
}

Interval interval(std::vector<double> v, double threshold) {
  Interval i;
  if (v.empty()) return i;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)]; };
  i.low = at(0.05);
  i.median = at(0.5);
  i.high = at(0.95);
  i.share_below =
      static_cast<double>(std::lower_bound(v.begin(), v.end(), threshold) - v.begin()) / static_cast<double>(v.size());
  return i;
}

std::vector<double> differences(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> v;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) v.push_back(a[i] - b[i]);
  return v;
}

std::vector<double> ratios(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> v;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) v.push_back(a[i] / std::max(1e-12, b[i]));
  return v;
}

}  // namespace bench
