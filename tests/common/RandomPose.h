#ifndef OMPL_IP_TESTS_RANDOM_POSE_
#define OMPL_IP_TESTS_RANDOM_POSE_

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace ompl_ip
{
    namespace test
    {
        /** \brief A random pose with its position uniform in the box [\e lower, \e upper]: in 2D (z = 0) turned about
            z by a uniform angle, in 3D by Eigen's uniform random rotation. The draws from \e random are the angle
            (2D), then x, y and (3D) z. */
        inline Eigen::Isometry3d randomPose(std::mt19937 &random, unsigned int dimension, const Eigen::Vector3d &lower,
                                            const Eigen::Vector3d &upper)
        {
            std::uniform_real_distribution<double> angle(-M_PI, M_PI);
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (dimension == 2)
                pose.linear() = Eigen::AngleAxisd(angle(random), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            else
                pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            for (unsigned int i = 0; i < dimension; ++i)
                pose.translation()[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(random);
            return pose;
        }
    }  // namespace test
}  // namespace ompl_ip

#endif
