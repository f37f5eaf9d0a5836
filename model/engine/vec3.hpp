#pragma once
// The one small vector type of the physics kernels.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace granular {

using Vec3 = Eigen::Vector3d;

}  // namespace granular
