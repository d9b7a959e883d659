#include "ompl_ip/geodesic/RegularGrid.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>

ompl_ip::RegularGrid ompl_ip::RegularGrid::covering(unsigned int dimension, const Eigen::Vector3d &lower,
                                                    const Eigen::Vector3d &upper, int resolution)
{
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A grid is 2D or 3D");
    OMPL_IP_REQUIRE(resolution >= 2, "A grid needs at least 2 nodes along its longest axis");
    const Eigen::Vector3d size = upper - lower;
    double longest = 0.0;
    for (unsigned int a = 0; a < dimension; ++a)
    {
        OMPL_IP_REQUIRE(size[a] > 0.0, "A grid needs a box with positive sides");
        longest = std::max(longest, size[a]);
    }
    RegularGrid grid;
    grid.dimension = dimension;
    grid.origin = lower;
    grid.spacing = longest / (resolution - 1);
    for (unsigned int a = 0; a < 3; ++a)
        grid.counts[a] =
            a < dimension ? std::max(2, static_cast<int>(std::ceil(size[a] / grid.spacing - 1e-9)) + 1) : 1;
    if (dimension == 2)
        grid.origin.z() = 0.0;
    return grid;
}
