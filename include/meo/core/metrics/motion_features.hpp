// Motion-set metrics for the diffusion infill (docs/DIFFUSION.md, "Metrics"): FID_g over geometric
// (Mueller et al. 2005 style) boolean body-relation features, FID_k over kinetic features, and foot
// skating. All work on canonical motions (22 joints) at any frame rate.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// 32 boolean relations per frame (hands above the head, a foot in front of the body plane, knees
// bent, ...), averaged over the clip: the share of frames each holds. Feature names:
// geometric_feature_names().
constexpr int kGeometricFeatures = 32;
Eigen::VectorXd geometric_features(const Motion& canonical_motion);
const std::vector<const char*>& geometric_feature_names();

// Per joint: mean horizontal kinetic energy (1/2 |v_xz|^2), mean vertical kinetic energy (1/2 v_y^2)
// and mean power |a . v|, per unit mass. 22 joints x 3 = 66 values (the paper's 72 are for SMPL's 24
// joints; our body has 22).
constexpr int kKineticFeatures = 66;
Eigen::VectorXd kinetic_features(const Motion& canonical_motion);

// Frechet distance between Gaussians fitted to two feature sets (rows = samples):
// |mu1 - mu2|^2 + Tr(S1 + S2 - 2 (S1 S2)^(1/2)).
Expected<double> frechet_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// FID_g / FID_k of two motion sets.
Expected<double> fid_geometric(const std::vector<const Motion*>& a, const std::vector<const Motion*>& b);
Expected<double> fid_kinetic(const std::vector<const Motion*>& a, const std::vector<const Motion*>& b);

// Share of foot-contact frames (ankle or toe within 5 cm of the floor) whose contact point moves
// horizontally faster than `speed` m/s.
double foot_skating(const Motion& canonical_motion, double speed = 0.3);

}  // namespace meo
