#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/AtomicFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

std::string ompl_ip::path_file::format(const ompl::geometric::PathGeometric &path, unsigned int dimension)
{
    std::ostringstream out;
    out << std::setprecision(17);
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const Eigen::Isometry3d pose = rigid_body::stateToPose(path.getState(i), dimension);
        const Eigen::Vector3d p = pose.translation();
        if (dimension == 2)
            out << p.x() << " " << p.y() << " " << rigid_body::yaw(pose) << "\n";
        else
        {
            const Eigen::Quaterniond q(pose.linear());
            out << p.x() << " " << p.y() << " " << p.z() << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w()
                << "\n";
        }
    }
    return out.str();
}

void ompl_ip::path_file::write(const std::string &file, const ompl::geometric::PathGeometric &path,
                               unsigned int dimension)
{
    writeFileAtomically(file, format(path, dimension));
}

ompl::geometric::PathGeometric ompl_ip::path_file::read(const std::string &file,
                                                        const ompl::base::SpaceInformationPtr &si,
                                                        unsigned int dimension)
{
    std::ifstream in(file);
    if (!in)
        throw InputError(file + ": cannot open the path file");
    const std::size_t expected = dimension == 2 ? 3 : 7;
    ompl::geometric::PathGeometric path(si);
    ompl::base::ScopedState<> state(si);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
    {
        std::istringstream fields(line);
        std::vector<double> v;
        std::string token;
        while (fields >> token)
        {
            char *end = nullptr;
            const double x = std::strtod(token.c_str(), &end);
            if (*end != '\0' || !std::isfinite(x))
                throw InputError(file + ":" + std::to_string(number) + ": \"" + token + "\" is not a finite number");
            v.push_back(x);
        }
        if (v.empty())
            continue;
        if (v.size() != expected)
            throw InputError(file + ":" + std::to_string(number) + ": expected " + std::to_string(expected) +
                             " numbers (" + (dimension == 2 ? "x y theta" : "x y z qx qy qz qw") + "), found " +
                             std::to_string(v.size()));
        Eigen::Isometry3d pose;
        if (dimension == 2)
            pose = rigid_body::planarPose(v[0], v[1], v[2]);
        else
        {
            const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
            if (q.norm() < 1e-9)
                throw InputError(file + ":" + std::to_string(number) + ": the quaternion is zero");
            pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
            pose.linear() = q.normalized().toRotationMatrix();
        }
        rigid_body::poseToState(pose, state.get(), dimension);
        path.append(state.get());
    }
    if (path.getStateCount() == 0)
        throw InputError(file + ": the path file holds no states");
    return path;
}
